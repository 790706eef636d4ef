#include "llmbt/reasoning/offline_writer.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "../common/yaml_file.hpp"
#include "llmbt/error.hpp"

namespace llmbt::reasoning {

struct OfflineWords {
  std::vector<std::string> politeness, destination_words;
  std::vector<std::pair<std::string, std::vector<std::string>>> openings;  // kind -> phrases
  std::map<std::string, std::string> articles, steps, questions;
};

namespace {

const std::vector<std::string> kKinds{"deliver", "place", "pick", "open", "go"};

std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  for (const char c : text + " ") {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '\'' || c == '_') {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!word.empty()) {
      out.push_back(word);
      word.clear();
    }
  }
  return out;
}

std::string joined(const std::vector<std::string>& words, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t i = from; i < to; ++i) out += (out.empty() ? "" : " ") + words[i];
  return out;
}

// The number of words `phrase` takes at `at`, or 0 when the words there are not it.
std::size_t match(const std::vector<std::string>& words, std::size_t at,
                  const std::string& phrase) {
  const auto p = words_of(phrase);
  if (p.empty() || at + p.size() > words.size()) return 0;
  return std::equal(p.begin(), p.end(), words.begin() + static_cast<long>(at)) ? p.size() : 0;
}

// What a phrase names: one id, or (id empty) the question to ask about it.
struct Grounded {
  std::string id, question;
};

}  // namespace

OfflineStepWriter::OfflineStepWriter(const std::string& words_path, map::GroundingWords grounding,
                                     UserPlaces user_places)
    : words_(std::make_unique<OfflineWords>()),
      grounding_(std::move(grounding)),
      user_places_(std::move(user_places)) {
  const YAML::Node root = detail::read_yaml_file(words_path);
  auto fail = [&](const YAML::Node& at, const std::string& what) {
    throw InputError(words_path, at.Mark().line + 1, what);
  };
  if (!root.IsMap()) fail(root, "must be a mapping");
  auto list = [&](const YAML::Node& node, const std::string& key) {
    return detail::read_strings(node, key, words_path);
  };
  auto mapping = [&](const std::string& key, const std::vector<std::string>& required) {
    if (!root[key] || !root[key].IsMap()) fail(root, "'" + key + "' must be a mapping");
    auto m = root[key].as<std::map<std::string, std::string>>();
    for (const auto& r : required)
      if (!m.count(r)) fail(root[key], "'" + key + "' lacks '" + r + "'");
    return m;
  };
  words_->politeness = list(root, "politeness");
  words_->destination_words = list(root, "destination_words");
  if (!root["openings"] || !root["openings"].IsMap()) fail(root, "'openings' must be a mapping");
  for (const auto& kind : kKinds) words_->openings.emplace_back(kind, list(root["openings"], kind));
  words_->articles = mapping("articles", {});
  words_->steps = mapping("steps", {"pick", "place", "open", "go"});
  words_->questions = mapping("questions", {"unclear", "ambiguous", "missing", "nowhere"});
}

OfflineStepWriter::~OfflineStepWriter() = default;

std::string OfflineStepWriter::write(const Conversation& conversation,
                                     const map::SemanticMap& map) const {
  // The user's latest answer to a question is the request now.
  std::string request = conversation.request;
  for (const Turn& t : conversation.turns)
    if (t.kind == Turn::Kind::UserAnswer) request = t.text;
  const OfflineWords& w = *words_;
  const std::vector<std::string> words = words_of(request);

  auto question = [&](const std::string& key, const std::map<std::string, std::string>& values) {
    return "QUESTION: " + fill(w.questions.at(key), values);
  };
  // One object (objects) or one place (!objects) for a phrase, or the question to ask.
  auto ground = [&](const std::string& phrase, bool objects) -> Grounded {
    std::vector<std::string> ids = map::ground(map, phrase, grounding_);
    std::erase_if(ids, [&](const auto& id) { return (map.find_object(id) != nullptr) != objects; });
    if (ids.size() == 1) return {ids.front(), ""};
    if (ids.empty()) return {"", question("missing", {{"phrase", phrase}})};
    std::string options;
    for (const auto& id : ids) {
      const auto* o = map.find_object(id);
      const std::string name = o ? o->color + " " + o->name : map.find_location(id)->name;
      options += (options.empty() ? "" : ", ") + name + " (" + id + ")";
    }
    return {"", question("ambiguous", {{"options", options}})};
  };
  // A name that grounds to exactly `id` again, for the parser to read back.
  auto name_of = [&](const std::string& id) {
    std::vector<std::string> tries;
    if (const auto* o = map.find_object(id))
      tries = {"the " + o->name, "the " + o->color + " " + o->name};
    else if (const auto* l = map.find_location(id); l) {
      const auto article = w.articles.find(map::to_string(l->kind));
      tries = {(article != w.articles.end() ? article->second : "") + l->name};
    }
    for (const auto& t : tries)
      if (map::ground(map, t, grounding_) == std::vector<std::string>{id}) return t;
    std::string spaced = id;
    std::replace(spaced.begin(), spaced.end(), '_', ' ');
    return spaced;
  };
  auto steps =
      [&](const std::vector<std::pair<std::string, std::map<std::string, std::string>>>& lines) {
        std::string out;
        for (std::size_t i = 0; i < lines.size(); ++i)
          out += std::to_string(i + 1) + ". " + fill(w.steps.at(lines[i].first), lines[i].second) +
                 "\n";
        return out;
      };
  auto pick_and_place = [&](const std::string& target, const std::string& destination) {
    return steps({{"pick", {{"target", name_of(target)}}},
                  {"place", {{"destination", name_of(destination)}}}});
  };
  // "the red block on layer 2": the object, then where it goes, split at a destination word;
  // nothing when no split names a place.
  auto split_place = [&](std::size_t from) -> std::optional<std::string> {
    std::optional<std::string> first_question;
    for (std::size_t i = from + 1; i + 1 < words.size(); ++i) {
      if (std::find(w.destination_words.begin(), w.destination_words.end(), words[i]) ==
          w.destination_words.end())
        continue;
      const Grounded target = ground(joined(words, from, i), true);
      const Grounded destination = ground(joined(words, i + 1, words.size()), false);
      if (!target.id.empty() && !destination.id.empty())
        return pick_and_place(target.id, destination.id);
      if (!first_question)
        first_question = target.id.empty() ? target.question : destination.question;
    }
    return first_question;
  };

  std::size_t at = 0;
  for (bool more = true; more;) {  // "please could you ..."; each pass takes at least a word
    more = false;
    for (const auto& p : w.politeness)
      if (const std::size_t n = match(words, at, p)) {
        at += n;
        more = true;
        break;
      }
  }
  std::optional<std::string> nowhere;  // "put the milk": where to is asked unless a pick fits
  for (const auto& [kind, phrases] : w.openings)
    for (const auto& phrase : phrases) {
      const std::size_t n = match(words, at, phrase);
      if (n == 0 || at + n >= words.size()) continue;
      const std::size_t from = at + n;
      const Grounded whole =
          ground(joined(words, from, words.size()), kind != "go" && kind != "open");
      if (kind == "deliver" || kind == "place") {
        if (auto out = split_place(from)) return *out;
        const auto user = user_places_.find(map.scene);
        if (kind == "deliver" && user != user_places_.end())
          return whole.id.empty() ? whole.question : pick_and_place(whole.id, user->second);
        // No place named: a pick may fit ("take the milk"); else where to is asked.
        if (!nowhere)
          nowhere = whole.id.empty() ? whole.question
                                     : question("nowhere", {{"target", name_of(whole.id)}});
      } else {
        if (whole.id.empty()) return whole.question;
        return steps({{kind, {{kind == "go" ? "location" : "target", name_of(whole.id)}}}});
      }
    }
  return nowhere ? *nowhere : question("unclear", {});
}

}  // namespace llmbt::reasoning
