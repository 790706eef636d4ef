// Reading and checking corpus.yaml, and naming every map entity with the phrase templates.
#include "spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>

#include "../common/yaml_file.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"

namespace llmbt::parser {
namespace {

const std::set<std::string> kStepPlaceholders{"verb", "target", "destination", "location"};
const std::set<std::string> kPhrasePlaceholders{"det",      "name", "color",  "shape",
                                                "category", "id",   "support"};
const std::set<std::string> kEntityKinds{"object", "objects", "held", "support"};

std::vector<Segment> split_template(std::string_view text) {
  std::vector<Segment> segments;
  while (!text.empty()) {
    const std::size_t open = text.find('{');
    if (open == std::string_view::npos) {
      segments.push_back({false, std::string(text)});
      break;
    }
    if (open > 0) segments.push_back({false, std::string(text.substr(0, open))});
    const std::size_t close = text.find('}', open);
    if (close == std::string_view::npos) throw std::invalid_argument("unclosed '{'");
    segments.push_back({true, std::string(text.substr(open + 1, close - open - 1))});
    text.remove_prefix(close + 1);
  }
  return segments;
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& reason) const {
    throw InputError(source_, at.Mark().line + 1, reason);
  }
  YAML::Node get(const YAML::Node& node, const std::string& key) const {
    const YAML::Node value = node[key];
    if (!value) fail(node, "missing key '" + key + "'");
    return value;
  }
  std::string scalar(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar() || node.as<std::string>().empty())
      fail(node, what + " must be a non-empty text");
    return node.as<std::string>();
  }
  std::vector<std::string> strings(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || node.size() == 0) fail(node, what + " must be a non-empty list");
    std::vector<std::string> out;
    for (const auto& item : node) out.push_back(scalar(item, "an entry of " + what));
    return out;
  }
  // Splits a template and checks its placeholder names.
  std::vector<Segment> segments(const YAML::Node& node, const std::set<std::string>& names,
                                const std::string& what) const {
    std::vector<Segment> out;
    try {
      out = split_template(scalar(node, what));
    } catch (const std::invalid_argument& e) {
      fail(node, what + ": " + e.what());
    }
    for (const auto& s : out)
      if (s.placeholder && !names.count(s.text))
        fail(node, what + ": unknown placeholder {" + s.text + "}");
    return out;
  }
  bool held_out(const YAML::Node& node) const {
    const YAML::Node flag = node["held_out"];
    return flag && flag.as<bool>();
  }

 private:
  std::string source_;
};

std::vector<std::vector<Segment>> phrase_list(const Reader& reader, const YAML::Node& node,
                                              const std::string& what) {
  if (!node.IsSequence() || node.size() == 0) reader.fail(node, what + " must be a non-empty list");
  std::vector<std::vector<Segment>> phrases;
  for (const auto& item : node) {
    auto segments = reader.segments(item, kPhrasePlaceholders, "a phrase of " + what);
    for (std::size_t i = 1; i < segments.size(); ++i)
      if (segments[i].placeholder && segments[i].text == "det")
        reader.fail(item, "{det} must open the phrase (it is labeled O)");
    phrases.push_back(std::move(segments));
  }
  return phrases;
}

ActionSpec read_action(const Reader& reader, const std::string& id, const YAML::Node& node) {
  const std::string lemma = node["lemma"] ? reader.scalar(node["lemma"], "lemma") : id;
  ActionSpec action{id, lemma, reader.strings(reader.get(node, "verbs"), "verbs"), {}, {}};
  for (const auto& entry : reader.get(node, "roles")) {
    const auto role = role_from_string(entry.first.as<std::string>());
    if (!role) reader.fail(entry.first, "unknown role " + entry.first.as<std::string>());
    auto kinds = reader.strings(entry.second, "the kinds of a role");
    for (const auto& kind : kinds)
      if (!kEntityKinds.count(kind) && !map::location_kind_from_string(kind))
        reader.fail(entry.second, "unknown entity kind " + kind);
    if (kEntityKinds.count(kinds.front()) && kinds.size() > 1)
      reader.fail(entry.second, kinds.front() + " must stand alone");
    action.roles[*role] = std::move(kinds);
  }
  for (const auto& item : reader.get(node, "templates")) {
    StepTemplate t{reader.scalar(reader.get(item, "id"), "a template id"),
                   reader.segments(reader.get(item, "text"), kStepPlaceholders, "a template"),
                   reader.held_out(item)};
    bool has_verb = false;
    for (const auto& s : t.segments) {
      if (!s.placeholder) continue;
      if (s.text == "verb")
        has_verb = true;
      else if (!action.roles.count(*role_from_string(s.text)))
        reader.fail(item, "template " + t.id + " uses {" + s.text + "}, not a role of " + id);
    }
    if (!has_verb) reader.fail(item, "template " + t.id + " has no {verb}");
    action.templates.push_back(std::move(t));
  }
  if (std::none_of(action.templates.begin(), action.templates.end(),
                   [](const auto& t) { return !t.held_out; }))
    reader.fail(node, "action " + id + " needs a template that is not held out");
  if (std::none_of(action.templates.begin(), action.templates.end(), [](const auto& t) {
        return !t.held_out && t.segments.front().placeholder && t.segments.front().text == "verb";
      }))
    reader.fail(node, "action " + id + " needs a template that starts with {verb} (for prose)");
  return action;
}

// The fields a phrase can name an entity by; empty when the entity has none.
using Fields = std::map<std::string, std::string>;

std::string spaced_id(std::string id) {
  std::replace(id.begin(), id.end(), '_', ' ');
  return id;
}

// Renders the words of a phrase (without the determiner); nullopt when a field is missing.
std::optional<std::string> render(const std::vector<Segment>& phrase, const Fields& fields) {
  std::string words;
  for (const auto& s : phrase) {
    if (!s.placeholder) {
      words += s.text;
    } else if (s.text != "det") {
      const auto it = fields.find(s.text);
      if (it == fields.end() || it->second.empty()) return std::nullopt;
      words += it->second;
    }
  }
  const auto first = words.find_first_not_of(' ');
  return first == std::string::npos ? std::nullopt : std::optional(words.substr(first));
}

struct Entity {
  std::string id;
  Fields fields;
  const std::vector<std::vector<Segment>>* phrases;
};

// Every phrase that names exactly one entity of the map; the id when none does.
std::map<std::string, std::vector<Phrase>> scene_phrases(
    const std::vector<Entity>& entities, const std::vector<std::string>& determiners) {
  std::map<std::string, std::set<std::string>> named;  // words -> entity ids
  for (const auto& e : entities)
    for (const auto& p : *e.phrases)
      if (const auto words = render(p, e.fields)) named[*words].insert(e.id);
  std::map<std::string, std::vector<Phrase>> phrases;
  for (const auto& e : entities) {
    auto& list = phrases[e.id];
    for (const auto& p : *e.phrases) {
      const auto words = render(p, e.fields);
      if (!words || named[*words].size() > 1) continue;
      const bool det = p.front().placeholder && p.front().text == "det";
      for (const auto& d : det ? determiners : std::vector<std::string>{""})
        list.push_back({d, *words});
    }
    if (list.empty()) list.push_back({"", e.fields.at("id")});
  }
  return phrases;
}

SceneSpec read_scene(
    const std::string& path, const std::vector<std::string>& determiners,
    const std::vector<std::vector<Segment>>& object_phrases,
    const std::map<std::string, std::vector<std::vector<Segment>>>& location_phrases) {
  SceneSpec scene{map::read_map_file(path), {}, {}};
  std::vector<Entity> entities;
  for (const auto& o : scene.map.objects) {
    const map::Location* support = o.on ? scene.map.find_location(*o.on) : nullptr;
    entities.push_back({o.id,
                        {{"name", o.name},
                         {"color", o.color},
                         {"shape", o.shape},
                         {"category", o.category.value_or("")},
                         {"id", spaced_id(o.id)},
                         {"support", support ? support->name : ""}},
                        &object_phrases});
  }
  for (const auto& l : scene.map.locations) {
    const auto kind = location_phrases.find(map::to_string(l.kind));
    entities.push_back(
        {l.id,
         {{"name", l.name}, {"id", spaced_id(l.id)}},
         &(kind != location_phrases.end() ? kind->second : location_phrases.at("default"))});
  }
  scene.phrases = scene_phrases(entities, determiners);
  return scene;
}

}  // namespace

std::optional<Role> role_from_string(std::string_view token) {
  if (token == "target") return Role::Target;
  if (token == "destination") return Role::Destination;
  if (token == "location") return Role::Location;
  return std::nullopt;
}

const ActionSpec& CorpusSpec::action(const std::string& id) const {
  for (const auto& a : actions)
    if (a.id == id) return a;
  throw std::logic_error("no action " + id);
}

CorpusSpec read_corpus_spec(const std::string& path, const std::string& data_dir) {
  return detail::yaml_errors_as_input(path, [&]() -> CorpusSpec {
    const YAML::Node root = detail::read_yaml_file(path);
    if (!root.IsMap()) throw InputError(path, 0, "expected a mapping at the top");
    const Reader r(path);
    CorpusSpec spec;
    auto words = [&](const YAML::Node& node, const char* key) {
      return r.strings(r.get(node, key), key);
    };
    auto templates = [&](const char* key, const std::set<std::string>& names,
                         const std::string& what) {
      std::vector<std::vector<Segment>> out;
      for (const auto& item : r.get(root, key)) out.push_back(r.segments(item, names, what));
      return out;
    };
    spec.determiners = words(root, "determiners");
    spec.pronouns = words(root, "pronouns");
    spec.plural_pronouns = words(root, "plural_pronouns");
    spec.conjunctions = words(root, "conjunctions");
    spec.joiners = words(root, "step_joiners");
    spec.connectors = words(root, "prose_connectors");
    spec.asides = templates("asides", {"object"}, "an aside");
    spec.explanations = templates("explanations", {"object", "location"}, "an explanation");
    spec.subjects = words(root, "prose_subjects");
    spec.step_endings = words(root, "step_endings");
    spec.unknown_verbs = words(root, "unknown_verbs");
    spec.unknown_objects = words(root, "unknown_objects");
    spec.preambles = words(root, "preambles");
    spec.closings = words(root, "closings");
    for (const auto& item : r.get(root, "list_markers")) {
      const YAML::Node text_node = r.get(item, "text");
      spec.markers.push_back({r.scalar(text_node, "a list marker"),
                              r.segments(text_node, {"n"}, "a list marker"), r.held_out(item)});
    }
    const YAML::Node composed = r.get(root, "composed_markers");
    spec.marker_openings = words(composed, "openings");
    spec.marker_closings = words(composed, "closings");
    spec.bullets = words(composed, "bullets");
    spec.number_words = words(composed, "number_words");
    spec.step_prefixes = words(root, "step_prefixes");
    spec.gerund_openers = words(root, "gerund_openers");
    spec.gerund_connectors = words(root, "gerund_connectors");
    spec.header_markers = templates("header_markers", {"n"}, "a header marker");
    const auto object_phrases = phrase_list(r, r.get(root, "object_phrases"), "object_phrases");
    std::map<std::string, std::vector<std::vector<Segment>>> location_phrases;
    for (const auto& entry : r.get(root, "location_phrases")) {
      const std::string kind = entry.first.as<std::string>();
      if (kind != "default" && !map::location_kind_from_string(kind))
        r.fail(entry.first, "unknown location kind " + kind);
      location_phrases[kind] = phrase_list(r, entry.second, "location_phrases." + kind);
    }
    if (!location_phrases.count("default"))
      r.fail(root["location_phrases"], "location_phrases needs a `default` list");
    for (const auto& entry : r.get(root, "actions"))
      spec.actions.push_back(read_action(r, entry.first.as<std::string>(), entry.second));
    spec.max_tasks = r.get(root, "max_tasks").as<int>();
    if (spec.max_tasks < 1) r.fail(root["max_tasks"], "max_tasks must be at least 1");
    const YAML::Node plans = r.get(root, "plans");
    for (const auto& item : r.get(root, "scenes")) {
      SceneSpec scene = read_scene(data_dir + "/" + r.scalar(item, "a scene"), spec.determiners,
                                   object_phrases, location_phrases);
      const YAML::Node kind_plans = plans[map::to_string(scene.map.robot.kind)];
      if (!kind_plans)
        r.fail(plans, "no plans for robot kind " + map::to_string(scene.map.robot.kind));
      for (const auto& plan : kind_plans) {
        scene.plans.push_back(r.strings(plan, "a plan"));
        for (const auto& id : scene.plans.back())
          if (std::none_of(spec.actions.begin(), spec.actions.end(),
                           [&](const auto& a) { return a.id == id; }))
            r.fail(plan, "unknown action " + id + " in a plan");
      }
      spec.scenes.push_back(std::move(scene));
    }
    return spec;
  });
}

}  // namespace llmbt::parser
