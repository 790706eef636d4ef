#include "llmbt/reasoning/record_replay.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../common/read_file.hpp"
#include "llmbt/error.hpp"

namespace llmbt::reasoning {
namespace {

nlohmann::ordered_json chat_json(const Chat& chat) {
  nlohmann::ordered_json j;
  j["model"] = chat.model;
  j["messages"] = nlohmann::ordered_json::array();
  for (const auto& m : chat.messages)
    j["messages"].push_back({{"role", m.role}, {"content", m.content}});
  j["temperature"] = chat.temperature;
  // Only a JSON chat says its format, so the keys of text chats recorded before stay the same.
  if (chat.json)
    j["json_schema"] = {{"name", chat.json->name},
                        {"schema", nlohmann::ordered_json::parse(chat.json->schema)}};
  return j;
}

}  // namespace

std::string chat_key(const Chat& chat) {
  // FNV-1a, 64 bits, over the chat's canonical JSON: stable across runs and machines.
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c :
       chat_json(chat).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

RecordingModel::RecordingModel(LanguageModel& inner, std::string path)
    : inner_(inner), path_(std::move(path)) {
  if (!std::ofstream(path_, std::ios::app))
    throw ModelError("cannot write the record file " + path_);
}

Reply RecordingModel::reply(const Chat& chat) {
  Reply answer = inner_.reply(chat);
  nlohmann::ordered_json line;
  line["key"] = chat_key(chat);
  line["chat"] = chat_json(chat);
  line["reply"] = answer.content;
  if (answer.note) line["note"] = *answer.note;
  std::ofstream out(path_, std::ios::app);
  out << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  if (!out) throw ModelError("cannot write the record file " + path_);
  return answer;
}

std::string RecordingModel::describe() const {
  return inner_.describe() + ", recorded to " + path_;
}

ReplayModel::ReplayModel(const std::string& path) : path_(path) {
  const std::string text = detail::read_text_file(path);
  int line_number = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      Reply& reply = replies_[j.at("key").get<std::string>()];
      reply.content = j.at("reply").get<std::string>();
      reply.note = j.contains("note") ? std::optional(j["note"].get<std::string>()) : std::nullopt;
    } catch (const nlohmann::json::exception&) {
      throw InputError(path, line_number,
                       "not a recorded exchange (JSON with \"key\" and \"reply\")");
    }
  }
}

Reply ReplayModel::reply(const Chat& chat) {
  const std::string key = chat_key(chat);
  const auto it = replies_.find(key);
  if (it == replies_.end())
    throw ModelError("the replay file " + path_ + " has no reply for this chat (key " + key +
                     "): the prompt, map or request differs from the recorded run");
  return it->second;
}

std::string ReplayModel::describe() const { return "replay of " + path_; }

}  // namespace llmbt::reasoning
