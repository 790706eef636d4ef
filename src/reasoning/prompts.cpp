#include "llmbt/reasoning/prompts.hpp"

#include <filesystem>
#include <set>

#include "../common/read_file.hpp"
#include "../common/yaml_file.hpp"
#include "llmbt/error.hpp"

namespace llmbt::reasoning {
namespace {
namespace fs = std::filesystem;

// Every "{name}" of a template must be one the code fills: a typo is caught at load, not
// sent to the model.
void check_placeholders(const std::string& text, const std::set<std::string>& allowed,
                        const std::string& file, int line) {
  for (std::size_t open = text.find('{'); open != std::string::npos;
       open = text.find('{', open + 1)) {
    const std::size_t close = text.find('}', open);
    if (close == std::string::npos) return;
    const std::string name = text.substr(open + 1, close - open - 1);
    if (!allowed.count(name)) throw InputError(file, line, "unknown placeholder {" + name + "}");
  }
}

std::string required(const YAML::Node& root, const std::string& key, const std::string& file) {
  const YAML::Node node = root[key];
  if (!node || !node.IsScalar())
    throw InputError(file, root.Mark().line + 1, "'" + key + "' must be text");
  return node.as<std::string>();
}

}  // namespace

std::string fill(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t open = text.find('{', pos);
    const std::size_t close = open == std::string::npos ? open : text.find('}', open);
    if (close == std::string::npos) {
      out += text.substr(pos);
      break;
    }
    out += text.substr(pos, open - pos);
    const auto it = values.find(text.substr(open + 1, close - open - 1));
    out += it != values.end() ? it->second : text.substr(open, close - open + 1);
    pos = close + 1;
  }
  return out;
}

UserPlaces load_user_places(const std::string& path) {
  return detail::yaml_errors_as_input(path, [&]() -> UserPlaces {
    const YAML::Node root = detail::read_yaml_file(path);
    UserPlaces places;
    if (!root.IsMap()) throw InputError(path, root.Mark().line + 1, "must be a mapping");
    for (const auto& entry : root) {
      if (!entry.second.IsScalar() || entry.second.Scalar().empty())
        throw InputError(path, entry.second.Mark().line + 1,
                         "'" + entry.first.as<std::string>() + "' must name a location id");
      places[entry.first.as<std::string>()] = entry.second.Scalar();
    }
    return places;
  });
}

Prompts load_prompts(const std::string& dir) {
  Prompts p;
  const std::string system_file = (fs::path(dir) / "system.md").string();
  p.system = detail::read_text_file(system_file);
  p.json_answer = detail::read_text_file((fs::path(dir) / "json.md").string());

  const std::string map_file = (fs::path(dir) / "map.yaml").string();
  const YAML::Node map_yaml = detail::read_yaml_file(map_file);
  if (!map_yaml.IsMap()) throw InputError(map_file, 1, "must be a mapping");
  const std::map<std::string, std::set<std::string>> map_keys{
      {"text", {"scene", "robot", "robot_at", "user_at", "locations", "objects"}},
      {"robot_at", {"at"}},
      {"user_at", {"at"}},
      {"location", {"name", "id", "kind", "parent", "open"}},
      {"location_parent", {"parent"}},
      {"object", {"color", "shape", "name", "id", "category", "where"}},
      {"object_category", {"category"}},
      {"object_on", {"on"}},
      {"object_held", {}}};
  for (const auto& [key, allowed] : map_keys) {
    p.map_text[key] = required(map_yaml, key, map_file);
    check_placeholders(p.map_text[key], allowed, map_file, map_yaml[key].Mark().line + 1);
  }
  for (const char* key : {"location_open", "robot_kinds"}) {
    const YAML::Node node = map_yaml[key];
    if (!node || !node.IsMap())
      throw InputError(map_file, map_yaml.Mark().line + 1,
                       std::string("'") + key + "' must be a mapping");
    for (const auto& entry : node)
      p.map_text[std::string(key) + "." + entry.first.as<std::string>()] =
          entry.second.as<std::string>();
  }

  const std::string turns_file = (fs::path(dir) / "turns.yaml").string();
  const YAML::Node turns = detail::read_yaml_file(turns_file);
  if (!turns.IsMap()) throw InputError(turns_file, 1, "must be a mapping");
  p.request = required(turns, "request", turns_file);
  p.repair = required(turns, "repair", turns_file);
  p.answer = required(turns, "answer", turns_file);
  check_placeholders(p.request, {"map", "request"}, turns_file, turns["request"].Mark().line + 1);
  check_placeholders(p.repair, {"problem"}, turns_file, turns["repair"].Mark().line + 1);
  check_placeholders(p.answer, {"answer"}, turns_file, turns["answer"].Mark().line + 1);

  const std::string examples_file = (fs::path(dir) / "examples.yaml").string();
  const YAML::Node examples = detail::read_yaml_file(examples_file);
  if (!examples.IsSequence()) throw InputError(examples_file, 1, "must be a list of turns");
  for (const auto& turn : examples) {
    p.examples.push_back({"user", required(turn, "user", examples_file)});
    p.examples.push_back({"assistant", required(turn, "assistant", examples_file)});
  }
  return p;
}

std::string Prompts::render_map(const map::SemanticMap& map) const {
  auto name_of = [&](const std::string& id) {
    if (const auto* l = map.find_location(id)) return l->name;
    return id;
  };
  std::string locations, objects;
  for (const auto& l : map.locations) {
    const std::string open =
        l.open ? map_text.at(std::string("location_open.") + (*l.open ? "true" : "false")) : "";
    const std::string parent =
        l.parent ? fill(map_text.at("location_parent"), {{"parent", name_of(*l.parent)}}) : "";
    locations += (locations.empty() ? "" : "\n") +
                 fill(map_text.at("location"), {{"name", l.name},
                                                {"id", l.id},
                                                {"kind", map::to_string(l.kind)},
                                                {"parent", parent},
                                                {"open", open}});
  }
  for (const auto& o : map.objects) {
    const std::string where = o.holder ? map_text.at("object_held")
                              : o.on   ? fill(map_text.at("object_on"), {{"on", name_of(*o.on)}})
                                       : "";
    const std::string category =
        o.category ? fill(map_text.at("object_category"), {{"category", *o.category}}) : "";
    objects += (objects.empty() ? "" : "\n") + fill(map_text.at("object"), {{"color", o.color},
                                                                            {"shape", o.shape},
                                                                            {"name", o.name},
                                                                            {"id", o.id},
                                                                            {"category", category},
                                                                            {"where", where}});
  }
  const std::string kind = map::to_string(map.robot.kind);
  const auto user = user_places.find(map.scene);
  const auto robot = map_text.find("robot_kinds." + kind);
  return fill(
      map_text.at("text"),
      {{"scene", map.scene},
       {"robot", robot != map_text.end() ? robot->second : kind},
       {"robot_at",
        map.robot.at ? fill(map_text.at("robot_at"), {{"at", name_of(*map.robot.at)}}) : ""},
       {"user_at", user != user_places.end()
                       ? fill(map_text.at("user_at"), {{"at", name_of(user->second)}})
                       : ""},
       {"locations", locations},
       {"objects", objects}});
}

Chat Prompts::first_chat(const map::SemanticMap& map, const std::string& request) const {
  Chat chat;
  chat.messages.push_back({"system", system});
  chat.messages.insert(chat.messages.end(), examples.begin(), examples.end());
  chat.messages.push_back(
      {"user", fill(this->request, {{"map", render_map(map)}, {"request", request}})});
  return chat;
}

}  // namespace llmbt::reasoning
