#include "keyword_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>

#include "../common/text.hpp"
#include "../common/yaml_file.hpp"
#include "llmbt/error.hpp"

namespace llmbt::parser {
namespace {

using detail::lower;

const std::vector<std::string> kRoles{"target", "destination", "location"};

std::vector<std::string> string_list(const YAML::Node& node, const std::string& key,
                                     const std::string& source, bool lower_case = true) {
  std::vector<std::string> out = detail::read_strings(node, key, source);
  if (lower_case)
    for (auto& w : out) w = lower(std::move(w));
  return out;
}

// A list the spec may leave out (keys added after the first spec files were written).
std::vector<std::string> optional_list(const YAML::Node& root, const std::string& key,
                                       const std::string& source, bool lower_case = true) {
  return root[key] ? string_list(root, key, source, lower_case) : std::vector<std::string>{};
}

YAML::Node mapping(const YAML::Node& root, const char* key, const std::string& path,
                   bool required) {
  const YAML::Node node = root[key];
  if ((node || required) && !node.IsMap())
    throw InputError(path, (node ? node : root).Mark().line + 1,
                     std::string("'") + key + "' must be a mapping");
  return node;
}

void read_word_lists(const YAML::Node& root, const std::string& path, KeywordSpec& spec) {
  for (auto& w : string_list(root, "ignored", path)) spec.words.ignored.insert(w);
  for (auto& w : string_list(root, "relations", path)) spec.words.relations.insert(w);
  for (auto& w : string_list(root, "pronouns", path)) spec.pronouns.insert(w);
  for (auto& w : string_list(root, "plural_pronouns", path)) spec.plural_pronouns.insert(w);
  for (auto& p : string_list(root, "transient", path, false)) spec.transient.insert(p);
  for (auto& p : optional_list(root, "optional", path, false)) spec.optional.insert(p);
  for (auto& p : string_list(root, "particles", path)) spec.particles.insert(p);
  for (auto& w : optional_list(root, "articles", path)) spec.articles.insert(w);
  for (auto& w : string_list(root, "states", path)) spec.states.insert(w);
  for (auto& w : optional_list(root, "subordinators", path)) spec.subordinators.insert(w);
  for (auto& w : optional_list(root, "complements", path)) spec.complements.insert(w);
  for (auto& w : optional_list(root, "saying_verbs", path)) spec.saying_verbs.insert(w);
  for (auto& w : optional_list(root, "modals", path)) spec.modals.insert(w);
  spec.others = optional_list(root, "others", path);
  for (auto& w : optional_list(root, "not_corrections_before", path))
    spec.not_corrections_before.insert(w);
  for (auto& w : string_list(root, "sentence_ends", path)) spec.sentence_ends.insert(w);
  for (auto& w : string_list(root, "subjects", path)) spec.subjects.insert(w);
  for (auto& w : optional_list(root, "sources", path)) spec.sources.insert(w);
  for (auto& w : optional_list(root, "cell_ends", path)) spec.cell_ends.insert(w);
  for (auto& w : optional_list(root, "step_joiners", path)) spec.step_joiners.insert(w);
  for (auto& w : optional_list(root, "clause_joiners", path)) spec.clause_joiners.insert(w);
  for (auto& w : optional_list(root, "never_verbs", path)) spec.never_verbs.insert(w);
  for (auto& w : optional_list(root, "place_pronouns", path)) spec.place_pronouns.insert(w);
  for (auto& w : optional_list(root, "spot_words", path)) spec.spot_words.insert(w);
  for (auto& w : optional_list(root, "where_words", path)) spec.where_words.insert(w);
  for (auto& w : optional_list(root, "free_words", path)) spec.free_words.insert(w);
  spec.beside = optional_list(root, "beside", path);
  spec.above = optional_list(root, "above", path);
  spec.below = optional_list(root, "below", path);
  for (auto& w : optional_list(root, "spot_adverbs", path)) spec.spot_adverbs.insert(w);
  for (auto& w : optional_list(root, "list_words", path)) spec.list_words.insert(w);
  spec.politeness = optional_list(root, "politeness", path);
  spec.corrections = optional_list(root, "corrections", path);
  for (auto& w : optional_list(root, "rewordings", path)) spec.rewordings.insert(w);
  spec.repeats = optional_list(root, "repeats", path);
  for (auto& w : optional_list(root, "clause_marks", path)) spec.clause_marks.insert(w);
  spec.reasoning_labels = optional_list(root, "reasoning_labels", path);
  spec.question_markers = optional_list(root, "question_markers", path);
  if (const YAML::Node in_hand = root["in_hand"]) {
    if (!in_hand.IsScalar())
      throw InputError(path, in_hand.Mark().line + 1, "'in_hand' must be a predicate name");
    spec.in_hand = in_hand.as<std::string>();
  }
}

void read_inflections(const YAML::Node& root, const std::string& path, KeywordSpec& spec) {
  for (const auto& entry : mapping(root, "suffixes", path, true))
    spec.suffixes.emplace_back(lower(entry.first.as<std::string>()),
                               lower(entry.second.IsNull() ? "" : entry.second.as<std::string>()));
  for (const auto& entry : mapping(root, "irregular", path, true))
    spec.irregular[lower(entry.first.as<std::string>())] = lower(entry.second.as<std::string>());
  spec.participles = optional_list(root, "participles", path);
  if (const YAML::Node numbers = mapping(root, "number_words", path, false))
    for (const auto& entry : numbers)
      spec.number_words[lower(entry.first.as<std::string>())] = entry.second.as<std::string>();
  if (const YAML::Node abbreviations = mapping(root, "abbreviations", path, false))
    for (const auto& entry : abbreviations)
      spec.abbreviations[lower(entry.first.as<std::string>())] =
          lower(entry.second.as<std::string>());
}

void read_ordinals(const YAML::Node& root, const std::string& path, KeywordSpec& spec) {
  if (const YAML::Node ordinals = mapping(root, "ordinals", path, false))
    for (const auto& entry : ordinals) {
      int n = 0;
      if (!entry.second.IsScalar() || !YAML::convert<int>::decode(entry.second, n) || n < -1)
        throw InputError(path, entry.second.Mark().line + 1,
                         "an ordinal is a position from 1, -1 for the last or 0 for the middle");
      spec.ordinals[lower(entry.first.as<std::string>())] = n;
    }
  if (const YAML::Node groups = mapping(root, "group_words", path, false))
    for (const auto& entry : groups) {
      int n = 0;
      if (!entry.second.IsScalar() || !YAML::convert<int>::decode(entry.second, n) || n < 0)
        throw InputError(path, entry.second.Mark().line + 1,
                         "a group word gives how many things it names, 0 for any number");
      spec.group_words[lower(entry.first.as<std::string>())] = n;
    }
  if (const YAML::Node plurals = mapping(root, "plural_endings", path, false))
    for (const auto& entry : plurals)
      spec.plural_endings.emplace_back(
          lower(entry.first.as<std::string>()),
          lower(entry.second.IsNull() ? "" : entry.second.as<std::string>()));
  if (const YAML::Node extremes = mapping(root, "extremes", path, false))
    for (const auto& entry : extremes) {
      const std::string side = entry.second.IsScalar() ? entry.second.as<std::string>() : "";
      if (side != "highest" && side != "lowest")
        throw InputError(path, entry.second.Mark().line + 1, "an extreme is highest or lowest");
      spec.extremes[lower(entry.first.as<std::string>())] = side == "highest";
    }
}

// `{verb: V, <list>: [...]}` under `key`: a verb the text implies (a clause without one), which
// must be a verb under `actions`, and the words that mark such a clause.
void read_implied_verb(const YAML::Node& root, const std::string& key, const std::string& list,
                       const std::string& path, const KeywordSpec& spec, std::string& verb,
                       std::vector<std::string>& marks) {
  const YAML::Node node = root[key];
  if (!node) return;
  const int line = node.Mark().line + 1;
  if (!node.IsMap() || !node["verb"] || !node["verb"].IsScalar())
    throw InputError(path, line, "'" + key + "' must be {verb: V, " + list + ": [words]}");
  verb = lower(node["verb"].as<std::string>());
  if (!is_listed_verb(verb, spec))
    throw InputError(path, line, "'" + verb + "' is no verb under 'actions'");
  marks = string_list(node, list, path);
}

void read_actions(const YAML::Node& root, const std::string& path, KeywordSpec& spec) {
  const YAML::Node actions = mapping(root, "actions", path, true);
  const YAML::Node conditions = mapping(root, "conditions", path, true);
  for (const auto& entry : actions)
    spec.actions.emplace_back(entry.first.as<std::string>(),
                              string_list(actions, entry.first.as<std::string>(), path));
  for (const auto& entry : conditions) {
    const int line = entry.second.Mark().line + 1;
    atl::Atom c = atl::parse_atom(entry.second.as<std::string>(), path, line);
    for (const auto& arg : c.args)
      if (std::find(kRoles.begin(), kRoles.end(), arg) == kRoles.end())
        throw InputError(path, line, "'" + arg + "' is no role (target, destination, location)");
    spec.conditions[entry.first.as<std::string>()] = std::move(c);
  }
  for (const auto& [lemma, verbs] : spec.actions)
    if (!spec.conditions.count(lemma))
      throw InputError(path, actions.Mark().line + 1,
                       "action " + lemma + " has no entry under 'conditions'");
  std::vector<std::string> before;
  read_implied_verb(root, "elliptic_move", "before", path, spec, spec.elliptic_verb, before);
  spec.elliptic_before.insert(before.begin(), before.end());
  read_implied_verb(root, "arrow_place", "arrows", path, spec, spec.arrow_verb, spec.arrows);
}

}  // namespace

bool any_form_in(const std::vector<std::string>& forms, const std::vector<std::string>& verbs) {
  return std::any_of(forms.begin(), forms.end(), [&](const auto& f) {
    return std::find(verbs.begin(), verbs.end(), f) != verbs.end();
  });
}

KeywordSpec read_spec(const std::string& path) {
  return detail::yaml_errors_as_input(path, [&]() -> KeywordSpec {
    const YAML::Node root = detail::read_yaml_file(path);
    if (!root.IsMap()) throw InputError(path, 1, "the keyword spec must be a mapping");
    KeywordSpec spec;
    read_word_lists(root, path, spec);
    read_inflections(root, path, spec);
    read_ordinals(root, path, spec);
    read_actions(root, path, spec);
    return spec;
  });
}

std::vector<std::string> verb_forms(const std::string& word, const KeywordSpec& spec) {
  std::vector<std::string> forms{word};
  if (auto it = spec.irregular.find(word); it != spec.irregular.end()) forms.push_back(it->second);
  for (const auto& [suffix, replacement] : spec.suffixes) {
    if (word.size() <= suffix.size() + 1 || !word.ends_with(suffix)) continue;
    const std::string stem = word.substr(0, word.size() - suffix.size());
    forms.push_back(stem + replacement);
    forms.push_back(stem + "e");
    if (stem.size() > 2 && stem.back() == stem[stem.size() - 2])
      forms.push_back(stem.substr(0, stem.size() - 1));
  }
  return forms;
}

bool is_action_word(const std::string& word, const KeywordSpec& spec) {
  const auto forms = verb_forms(lower(word), spec);
  return std::any_of(spec.actions.begin(), spec.actions.end(),
                     [&](const auto& entry) { return any_form_in(forms, entry.second); });
}

bool verb_uses(const std::string& verb, const std::string& role, const KeywordSpec& spec) {
  const auto forms = verb_forms(lower(verb), spec);
  return std::any_of(spec.actions.begin(), spec.actions.end(), [&](const auto& entry) {
    const auto& args = spec.conditions.at(entry.first).args;
    return any_form_in(forms, entry.second) &&
           std::find(args.begin(), args.end(), role) != args.end();
  });
}

bool is_listed_verb(const std::string& word, const KeywordSpec& spec) {
  return std::any_of(spec.actions.begin(), spec.actions.end(),
                     [&](const auto& entry) { return any_form_in({word}, entry.second); });
}

bool is_pronoun(const std::string& word, const KeywordSpec& spec) {
  return spec.pronouns.count(word) > 0 || spec.plural_pronouns.count(word) > 0;
}

bool has_alnum(const std::string& w) {
  return std::any_of(w.begin(), w.end(), [](unsigned char c) { return std::isalnum(c); });
}

bool starts_with_letter(const std::string& w) {
  return !w.empty() && std::isalpha(static_cast<unsigned char>(w[0]));
}

bool is_number(const std::string& w) {
  return !w.empty() &&
         std::all_of(w.begin(), w.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::string first_word(const std::string& phrase) {
  return lower(phrase.substr(0, phrase.find(' ')));
}

}  // namespace llmbt::parser
