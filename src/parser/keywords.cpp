#include "llmbt/parser/keywords.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "../common/text.hpp"
#include "../common/yaml_file.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/grounding.hpp"
#include "llmbt/parser/wordpiece.hpp"

namespace llmbt::parser {

namespace {
const std::vector<std::string> kRoles{"target", "destination", "location"};
}  // namespace

struct KeywordSpec {
  map::GroundingWords words;
  std::set<std::string> pronouns;         // the last target named
  std::set<std::string> plural_pronouns;  // the targets of the last step that named any
  std::vector<std::pair<std::string, std::vector<std::string>>> actions;  // lemma -> verbs
  std::map<std::string, atl::Atom> conditions;  // lemma -> condition over role names
  std::set<std::string> transient;
  std::vector<std::pair<std::string, std::string>> suffixes;  // "ing" -> "": placing -> place
  std::map<std::string, std::string> irregular;               // "took" -> "take"
  std::set<std::string> particles;                            // "up" of "pick up"
  std::set<std::string> sentence_ends;                        // ".", "!", "?"
  std::set<std::string> states;    // "is", "are": a verb of state, never an action
  std::set<std::string> subjects;  // "it", "there": a word after one narrates ("it sits")
};

namespace {

using detail::lower;

// A word with a letter or digit in it (not punctuation or a list marker's symbol).
bool has_alnum(const std::string& w) {
  return std::any_of(w.begin(), w.end(), [](unsigned char c) { return std::isalnum(c); });
}

bool starts_with_letter(const std::string& w) {
  return !w.empty() && std::isalpha(static_cast<unsigned char>(w[0]));
}

// The first word of a phrase, lower-cased.
std::string first_word(const std::string& phrase) {
  return lower(phrase.substr(0, phrase.find(' ')));
}

// Whether one of the forms is among the verbs of a lemma.
bool any_form_in(const std::vector<std::string>& forms, const std::vector<std::string>& verbs) {
  return std::any_of(forms.begin(), forms.end(), [&](const auto& f) {
    return std::find(verbs.begin(), verbs.end(), f) != verbs.end();
  });
}

std::vector<std::string> string_list(const YAML::Node& node, const std::string& key,
                                     const std::string& source, bool lower_case = true) {
  std::vector<std::string> out = detail::read_strings(node, key, source);
  if (lower_case)
    for (auto& w : out) w = lower(std::move(w));
  return out;
}

KeywordSpec read_spec(const std::string& path) {
  const YAML::Node root = detail::read_yaml_file(path);
  if (!root.IsMap()) throw InputError(path, 0, "the keyword spec must be a mapping");
  KeywordSpec spec;
  for (auto& w : string_list(root, "ignored", path)) spec.words.ignored.insert(w);
  for (auto& w : string_list(root, "relations", path)) spec.words.relations.insert(w);
  for (auto& w : string_list(root, "pronouns", path)) spec.pronouns.insert(w);
  for (auto& w : string_list(root, "plural_pronouns", path)) spec.plural_pronouns.insert(w);
  for (auto& p : string_list(root, "transient", path, false)) spec.transient.insert(p);
  for (auto& p : string_list(root, "particles", path)) spec.particles.insert(p);
  for (auto& w : string_list(root, "states", path)) spec.states.insert(w);
  for (auto& w : string_list(root, "sentence_ends", path)) spec.sentence_ends.insert(w);
  for (auto& w : string_list(root, "subjects", path)) spec.subjects.insert(w);
  for (const char* key : {"suffixes", "irregular"})
    if (!root[key] || !root[key].IsMap())
      throw InputError(path, root.Mark().line + 1, std::string("'") + key + "' must be a mapping");
  for (const auto& entry : root["suffixes"])
    spec.suffixes.emplace_back(lower(entry.first.as<std::string>()),
                               lower(entry.second.IsNull() ? "" : entry.second.as<std::string>()));
  for (const auto& entry : root["irregular"])
    spec.irregular[lower(entry.first.as<std::string>())] = lower(entry.second.as<std::string>());
  if (!root["actions"].IsMap() || !root["conditions"].IsMap())
    throw InputError(path, root.Mark().line + 1, "'actions' and 'conditions' must be mappings");
  for (const auto& entry : root["actions"])
    spec.actions.emplace_back(entry.first.as<std::string>(),
                              string_list(root["actions"], entry.first.as<std::string>(), path));
  for (const auto& entry : root["conditions"]) {
    const int line = entry.second.Mark().line + 1;
    atl::Atom c = atl::parse_atom(entry.second.as<std::string>(), path, line);
    for (const auto& arg : c.args)
      if (std::find(kRoles.begin(), kRoles.end(), arg) == kRoles.end())
        throw InputError(path, line, "'" + arg + "' is no role (target, destination, location)");
    spec.conditions[entry.first.as<std::string>()] = std::move(c);
  }
  for (const auto& [lemma, verbs] : spec.actions)
    if (!spec.conditions.count(lemma))
      throw InputError(path, 0, "action " + lemma + " has no entry under 'conditions'");
  return spec;
}

// One role span or action word, in order of the text; a span does not continue across lines.
// The tagger's span edges are its weakest point, so spans also join where a name plainly goes on:
//   "box / of / cookies" (B O B): "of" after a span, then a span of the same role;
//   "top of / the desk ," (B I O O): after a span ending in "of", the words up to punctuation;
//   "position / 2" (B B or B O): a number right after a span.
// `sentence_ends` (".", "|") end any span, whatever their label.
std::vector<Keyword> keywords_of(const std::vector<std::string>& words,
                                 const std::vector<Label>& labels, const std::vector<int>& lines,
                                 const std::set<std::string>& sentence_ends) {
  std::vector<Keyword> out;
  bool open = false;       // the last keyword is a span the previous word belongs to
  bool absorbing = false;  // ... and it ends in "of": it takes what follows
  const std::size_t n = std::min(words.size(), labels.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::string label = to_string(labels[i]);
    const int line = i < lines.size() ? lines[i] : 0;
    const std::string w = lower(words[i]);
    if (open && out.back().line != line) open = absorbing = false;
    const bool number =
        std::all_of(w.begin(), w.end(), [](unsigned char c) { return std::isdigit(c); });
    if (sentence_ends.count(w)) {
      open = absorbing = false;
      continue;
    }
    if (label == "O") {
      absorbing = open && has_alnum(w) &&
                  (absorbing || number || w == "of" || out.back().text.ends_with(" of"));
      if (absorbing) out.back().text += " " + words[i];
      open = absorbing;
      continue;
    }
    const std::string role = label.substr(2);
    const bool continues =
        open && role != "Action" &&
        (absorbing || number || w == "of" || (out.back().role == role && label[0] == 'I'));
    absorbing = continues && w == "of";  // "position 1 of" goes on
    if (continues) {
      out.back().text += " " + words[i];
    } else {
      out.push_back({words[i], role, line, i, false});
      open = role != "Action";  // an action is one word; I- after it starts nothing new
    }
  }
  return out;
}

struct StepKeywords {
  std::string verb;
  int line = 0;
  bool inferred = false;  // its action word was found by missed_actions
  std::size_t word = 0;   // index of its action word
  std::map<std::string, std::vector<std::string>> spans;  // role (lower case) -> phrases
};

// The word, then what it may be an inflection of: "places" -> place, "dropped" -> drop,
// "carries" -> carry, "took" -> take.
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

// Whether a word is (an inflection of) one of the spec's action words.
bool is_action_word(const std::string& word, const KeywordSpec& spec) {
  const auto forms = verb_forms(lower(word), spec);
  return std::any_of(spec.actions.begin(), spec.actions.end(),
                     [&](const auto& entry) { return any_form_in(forms, entry.second); });
}

// Whether the word is a verb of the spec as written, not only an inflection of one.
bool is_listed_verb(const std::string& word, const KeywordSpec& spec) {
  return std::any_of(spec.actions.begin(), spec.actions.end(),
                     [&](const auto& entry) { return any_form_in({word}, entry.second); });
}

// Every word of the map's ids, names, colors, shapes and categories, lower-cased.
std::set<std::string> map_words(const map::SemanticMap& map) {
  std::set<std::string> words;
  auto add = [&](const std::string& text) {
    for (auto& w : basic_tokenize(text)) words.insert(std::move(w));
  };
  for (const auto& o : map.objects) {
    for (const std::string* t : {&o.id, &o.name, &o.color, &o.shape}) add(*t);
    if (o.category) add(*o.category);
  }
  for (const auto& l : map.locations)
    for (const std::string* t : {&l.id, &l.name}) add(*t);
  return words;
}

std::string describe(const StepKeywords& step, std::size_t n) {
  return (step.line > 0 ? "line " + std::to_string(step.line) : "step " + std::to_string(n + 1)) +
         " (" + step.verb + ")";
}

}  // namespace

// The words after an action word up to the end of its clause, without particles ("up") and
// ignored words ("the"): what a step names when the tagger found no name in it.
std::string KeywordParser::untagged_object(const std::vector<std::string>& words,
                                           const std::vector<int>& lines, std::size_t verb) const {
  auto same_line = [&](std::size_t i) { return i >= lines.size() || lines[i] == lines[verb]; };
  // Only a verb that opens its clause: at the line's start (after a list marker) or after
  // punctuation, not one inside a sentence ("the ball goes up to the shelf").
  if (verb > 0 && same_line(verb - 1) && has_alnum(words[verb - 1])) return "";
  std::string out;
  for (std::size_t i = verb + 1; i < words.size(); ++i) {
    if (!same_line(i)) break;
    const std::string w = lower(words[i]);
    if (!has_alnum(w) || w == "to" || spec_->words.relations.count(w)) break;
    if (spec_->words.ignored.count(w) || (out.empty() && spec_->particles.count(w))) continue;
    out += (out.empty() ? "" : " ") + words[i];
  }
  return out;
}

// List items that ask for an action no spec verb means: a line that opens with a list marker,
// has no action word, and whose first word is a capitalised word that is no verb of the spec,
// followed by something the map has ("4. Close the fridge.", "- Polish it with the brush.").
std::vector<std::string> KeywordParser::unknown_imperatives(const std::vector<std::string>& words,
                                                            const std::vector<Label>& labels,
                                                            const std::vector<int>& lines,
                                                            const map::SemanticMap& map) const {
  std::vector<std::string> errors;
  for (std::size_t first = 0; first < words.size() && !lines.empty();) {
    std::size_t end = first;
    while (end < words.size() && lines[end] == lines[first]) ++end;
    std::size_t verb = first;
    while (verb < end && !starts_with_letter(words[verb])) ++verb;
    // "Step 2 —", "Task 3:": a word, a number and punctuation are a marker too.
    if (verb + 3 < end && std::isdigit(static_cast<unsigned char>(words[verb + 1][0])) &&
        !starts_with_letter(words[verb + 2]) &&
        !std::isdigit(static_cast<unsigned char>(words[verb + 2][0])))
      verb += 3;
    const bool marked = verb > first;  // "4 .", "-", "*", "•", "(b)" before the first word
    const bool any_action = std::any_of(labels.begin() + static_cast<long>(first),
                                        labels.begin() + static_cast<long>(end),
                                        [](Label l) { return l == Label::BAction; });
    if (marked && !any_action && verb + 1 < end &&
        std::isupper(static_cast<unsigned char>(words[verb][0])) &&
        !spec_->words.ignored.count(lower(words[verb])) && !is_action_word(words[verb], *spec_)) {
      // What follows names one thing of the map: "it", or the words up to some point of the
      // clause ("Push the brown box aside", "Swap the green ball and the yellow cylinder").
      bool names = is_pronoun(lower(words[verb + 1]));
      std::string rest;
      for (std::size_t i = verb + 1; i < end && starts_with_letter(words[i]) && !names; ++i) {
        rest += " " + words[i];
        names = map::ground(map, rest, spec_->words).size() == 1;
      }
      if (names)
        errors.push_back("line " + std::to_string(lines[first]) + " (" + lower(words[verb]) +
                         "): unknown action '" + lower(words[verb]) + "'");
    }
    first = end;
  }
  return errors;
}

// The action words the tagger missed: where a name on a line has no action
// before it, the nearest action word of the spec before it on that line is one
// ("Step two: fetch the candy" with only "candy" tagged). Names with no action word before
// them stay what they were: part of an explanation.
std::vector<bool> KeywordParser::missed_actions(const std::vector<std::string>& words,
                                                const std::vector<Label>& labels,
                                                const std::vector<int>& lines,
                                                const std::vector<bool>& names) const {
  std::vector<bool> missed(words.size(), false);
  auto line_of = [&](std::size_t i) { return i < lines.size() ? lines[i] : 0; };
  bool action_on_line = false;
  for (std::size_t i = 0; i < words.size() && i < labels.size(); ++i) {
    if (i > 0 && line_of(i) != line_of(i - 1)) action_on_line = false;
    if (labels[i] == Label::BAction) action_on_line = true;
    if (labels[i] == Label::O || labels[i] == Label::BAction || action_on_line) continue;
    for (std::size_t j = i; j-- > 0 && line_of(j) == line_of(i);)
      if (labels[j] == Label::O && !names[j] && is_action_word(words[j], *spec_)) {
        missed[j] = true;
        action_on_line = true;
        break;
      }
  }
  return missed;
}

bool KeywordParser::means_an_action(const std::string& word) const {
  return is_action_word(word, *spec_);
}
const map::GroundingWords& KeywordParser::grounding_words() const { return spec_->words; }

bool KeywordParser::is_pronoun(const std::string& word) const {
  return spec_->pronouns.count(word) > 0 || spec_->plural_pronouns.count(word) > 0;
}

KeywordParser::KeywordParser(const std::string& spec_path)
    : spec_(std::make_unique<KeywordSpec>(read_spec(spec_path))) {}
KeywordParser::~KeywordParser() = default;
KeywordParser::KeywordParser(KeywordParser&&) noexcept = default;
KeywordParser& KeywordParser::operator=(KeywordParser&&) noexcept = default;

ParseResult KeywordParser::parse(const std::vector<std::string>& words,
                                 const std::vector<Label>& labels, const map::SemanticMap& map,
                                 const atl::Library& library, const std::vector<int>& lines) const {
  ParseResult result;
  const std::set<std::string> known_words = map_words(map);
  // A word of the map's names followed by a number is that name, whatever the tagger says:
  // "position" in "position 2 is free", "layer" in "layer 1 holds the rest".
  std::vector<bool> names(words.size(), false);
  for (std::size_t i = 0; i + 1 < words.size(); ++i) {
    const auto forms = verb_forms(lower(words[i]), *spec_);
    names[i] = std::isdigit(static_cast<unsigned char>(words[i + 1].front())) &&
               std::any_of(forms.begin(), forms.end(),
                           [&](const auto& f) { return known_words.count(f) > 0; });
  }
  std::vector<Label> with_missed = labels;
  for (std::size_t i = 0; i < names.size() && i < labels.size(); ++i)
    if (names[i] && labels[i] == Label::BAction) with_missed[i] = Label::O;
  const std::vector<bool> missed = missed_actions(words, with_missed, lines, names);
  for (std::size_t i = 0; i < missed.size(); ++i)
    if (missed[i]) with_missed[i] = Label::BAction;
  result.keywords = keywords_of(words, with_missed, lines, spec_->sentence_ends);
  for (auto& k : result.keywords) k.inferred = missed[k.word];

  // "the milk on" -> "the milk", "on position 1" -> "position 1": a relation at a phrase's
  // edge, or an ignored word at its end, belongs to no name.
  auto trimmed = [&](std::string phrase) {
    for (std::size_t space; (space = phrase.rfind(' ')) != std::string::npos;) {
      const std::string last = lower(phrase.substr(space + 1));
      if (!spec_->words.relations.count(last) && !spec_->words.ignored.count(last)) break;
      phrase.erase(space);
    }
    for (std::size_t space; (space = phrase.find(' ')) != std::string::npos &&
                            spec_->words.relations.count(lower(phrase.substr(0, space)));)
      phrase.erase(0, space + 1);
    return phrase;
  };
  // A step ends with its sentence: "drop it on position 5. At the end the table is empty."
  std::vector<int> sentence(words.size(), 0);
  for (std::size_t i = 1; i < words.size(); ++i)
    sentence[i] = sentence[i - 1] + (spec_->sentence_ends.count(words[i - 1]) ? 1 : 0);
  std::vector<StepKeywords> steps;
  for (const Keyword& k : result.keywords) {
    if (k.role == "Action") {
      steps.push_back({lower(k.text), k.line, k.inferred, k.word, {}});
    } else if (steps.empty() || steps.back().line != k.line ||
               sentence[steps.back().word] != sentence[k.word]) {
      continue;  // a name in an explanation ("the cup is on the table"), not a step
    } else {
      // A name after the step's place ("put it on layer 2, next to the nut") says where, not
      // what: the thing a step acts on comes before its place.
      auto& spans = steps.back().spans;
      if (k.role == "Target" && (spans.count("destination") || spans.count("location"))) continue;
      const auto words_of_phrase = basic_tokenize(k.text);
      // "on", "the": words that name nothing are no phrase at all.
      if (std::all_of(words_of_phrase.begin(), words_of_phrase.end(), [&](const auto& w) {
            return spec_->words.relations.count(w) || spec_->words.ignored.count(w);
          }))
        continue;
      // A further phrase of a role that has not one word of the map's names is a word the
      // tagger took for a name ("put it on layer 2 until it is steady"); the first phrase of
      // a role always counts, so "grab the banana" is reported.
      auto& phrases = spans[lower(k.role)];
      if (phrases.empty() || std::any_of(words_of_phrase.begin(), words_of_phrase.end(),
                                         [&](const auto& w) { return known_words.count(w); }))
        phrases.push_back(k.text);
    }
  }

  const std::vector<std::string> never = library.unachievable_predicates();
  std::vector<std::string> last_targets;  // of the last step that named a target
  bool last_unknown = false;              // ... and it named something the map lacks
  // One step: its goals, or the errors that say why it gives none.
  auto parse_step = [&](StepKeywords& step, const std::string& where) {
    // Any later step ends a transient condition, even one that turns out faulty.
    std::erase_if(result.goals,
                  [&](const Goal& g) { return spec_->transient.count(g.condition.name); });
    // An action word with nothing tagged after it: a known verb followed by words ("grab the
    // banana", the tagger having no name for "banana") names what the map lacks; anything else
    // ("once it is holding", a dash the tagger took for a verb) is no step.
    if (step.spans.empty()) {
      const std::string rest = untagged_object(words, lines, step.word);
      if (!step.inferred && !rest.empty() && is_action_word(step.verb, *spec_))
        result.errors.push_back(where + ": the map has nothing called '" + rest + "'");
      return;
    }
    // No target tagged: "set it down" with "it" untagged names its pronoun; other words after
    // the verb ("grab the pizza that ...") are what the map lacks, if the verb wants a target.
    const std::string untagged =
        step.spans.count("target") ? "" : untagged_object(words, lines, step.word);
    if (is_pronoun(first_word(untagged))) step.spans["target"] = {first_word(untagged)};
    // The first lemma of the verb whose condition finds all its roles in the step.
    const atl::Atom* condition = nullptr;
    bool known = false;
    const std::vector<std::string> forms = verb_forms(step.verb, *spec_);
    // Destination and location are both places: a step that names one where its condition
    // wants the other ("head to the kitchen" tagged as a destination) fills it with it.
    for (int pass = 0; pass < 2 && !condition; ++pass)
      for (const auto& [lemma, verbs] : spec_->actions) {
        if (!any_form_in(forms, verbs)) continue;
        known = true;
        const atl::Atom& c = spec_->conditions.at(lemma);
        if (pass == 1) {
          for (const auto& [want, have] :
               {std::pair{"destination", "location"}, {"location", "destination"}})
            if (std::count(c.args.begin(), c.args.end(), want) && !step.spans.count(want) &&
                step.spans.count(have))
              step.spans[want] = step.spans.at(have);
          // "drop it onto position 5" with the place tagged as a second target.
          auto& targets = step.spans["target"];
          for (const char* want : {"destination", "location"})
            for (std::size_t i = 1; i < targets.size() && !step.spans.count(want); ++i) {
              const auto ids = map::ground(map, trimmed(targets[i]), spec_->words);
              if (std::count(c.args.begin(), c.args.end(), want) && ids.size() == 1 &&
                  !map.find_object(ids.front())) {
                step.spans[want] = {targets[i]};
                targets.erase(targets.begin() + static_cast<long>(i));
              }
            }
          if (targets.empty()) step.spans.erase("target");
        }
        if (std::all_of(c.args.begin(), c.args.end(),
                        [&](const auto& r) { return step.spans.count(r); })) {
          condition = &c;
          break;
        }
      }
    if (!known) {
      // "the table is empty", "it sits at the end": a state told, not an action asked for.
      // After "the" it is no verb at all ("the top layer").
      const std::string before =
          step.word > 0 && (lines.empty() || lines[step.word - 1] == step.line)
              ? lower(words[step.word - 1])
              : "";
      const bool tells = spec_->states.count(step.verb) || spec_->states.count(before) ||
                         spec_->subjects.count(before) || spec_->words.ignored.count(before);
      if (!tells) result.errors.push_back(where + ": unknown action '" + step.verb + "'");
      return;
    }
    if (!condition) {
      // A verb we supplied that finds no condition was a word of an explanation after all.
      if (step.inferred) return;
      if (!untagged.empty() && !step.spans.count("target")) {
        result.errors.push_back(where + ": the map has nothing called '" + untagged + "'");
        last_unknown = true;
      } else {
        result.errors.push_back(where + ": its keywords do not fill any of its conditions");
      }
      return;
    }

    // One id per phrase; a pronoun stands for the last target(s).
    auto ground = [&](const std::string& phrase, bool target) -> std::vector<std::string> {
      // "it flat", "them down": a pronoun and words that name nothing is the pronoun.
      const std::string word =
          is_pronoun(first_word(phrase)) && map::ground(map, phrase, spec_->words).empty()
              ? first_word(phrase)
              : lower(phrase);
      if (target && is_pronoun(word)) {
        if (last_unknown) {
          result.errors.push_back(where + ": '" + phrase + "' refers to what the map lacks");
          return {};
        }
        if (last_targets.empty())
          result.errors.push_back(where + ": '" + phrase + "' refers to nothing yet");
        if (last_targets.empty() || spec_->plural_pronouns.count(word)) return last_targets;
        return {last_targets.back()};
      }
      auto ids = map::ground(map, trimmed(phrase), spec_->words);
      // A place the condition does not use narrows an ambiguous target: "grasp the blue block
      // on layer 3" tagged as target "blue block" and location (or destination) "layer 3".
      const bool uses_destination =
          std::count(condition->args.begin(), condition->args.end(), "destination") > 0;
      for (const char* role : {"location", "destination"}) {
        if (!target || ids.size() <= 1 || !step.spans.count(role) ||
            (role == std::string("destination") && uses_destination))
          continue;
        auto narrowed =
            map::ground(map, trimmed(phrase) + " on " + step.spans.at(role).front(), spec_->words);
        if (narrowed.size() == 1) ids = std::move(narrowed);
      }
      if (ids.empty())
        result.errors.push_back(where + ": the map has nothing called '" + phrase + "'");
      else if (ids.size() > 1)
        result.errors.push_back(where + ": '" + phrase + "' is ambiguous (" +
                                std::to_string(ids.size()) + " matches)");
      return ids.size() == 1 ? ids : std::vector<std::string>{};
    };
    // Several targets ("the ball and the block") give one condition each.
    std::vector<std::string> targets;
    bool grounded = true;
    if (std::count(condition->args.begin(), condition->args.end(), "target")) {
      const auto& phrases = step.spans.at("target");
      for (std::size_t i = 0; i < phrases.size(); ++i) {
        // "grab the cup and hold it": a pronoun after a name of the same step is that name.
        if (i > 0 && is_pronoun(first_word(phrases[i]))) continue;
        // "take the juice out of the fridge": a further target of another kind (a place after
        // an object) is a place the tagger took for a target, not a second thing to act on.
        if (i > 0 && !targets.empty()) {
          const auto ids = map::ground(map, phrases[i], spec_->words);
          if (ids.size() == 1 && (map.find_object(ids.front()) == nullptr) !=
                                     (map.find_object(targets.front()) == nullptr))
            continue;
        }
        const auto ids = ground(phrases[i], true);
        grounded = grounded && !ids.empty();
        targets.insert(targets.end(), ids.begin(), ids.end());
      }
      if (grounded) last_targets = targets;
      last_unknown = !grounded;
    } else {
      targets.emplace_back();  // one condition, without a target
    }
    std::map<std::string, std::string> others;  // destination, location -> id
    for (const std::string& role : condition->args) {
      if (role == "target") continue;
      const auto ids = ground(step.spans.at(role).front(), false);
      if (ids.empty())
        grounded = false;
      else
        others[role] = ids.front();
    }
    if (!grounded) return;

    for (const std::string& target : targets) {
      Goal goal{{condition->name, {}}, {}, {}, {}};
      for (const std::string& role : condition->args) {
        const std::string& id = role == "target" ? target : others.at(role);
        goal.condition.args.push_back(id);
        (role == "target"        ? goal.target
         : role == "destination" ? goal.destination
                                 : goal.location) = id;
      }
      add_goal(std::move(goal), where, map, library, never, result);
    }
  };
  for (std::size_t n = 0; n < steps.size(); ++n) {
    StepKeywords step = steps[n];
    const std::size_t errors_before = result.errors.size();
    const auto targets_before = last_targets;
    const bool unknown_before = last_unknown;
    parse_step(step, describe(step, n));
    // A verb in another form than the spec's ("once it is holding the ball", "the robot got
    // the juice") narrates instead of asking: when such a step does not work out, it is no
    // step, not an error.
    const bool narrates = is_action_word(step.verb, *spec_) && !is_listed_verb(step.verb, *spec_);
    if (narrates && result.errors.size() > errors_before) {
      result.errors.resize(errors_before);
      last_targets = targets_before;
      last_unknown = unknown_before;
    }
  }
  for (auto& e : unknown_imperatives(words, with_missed, lines, map)) result.errors.push_back(e);
  return result;
}

// Checks a step's condition and adds it, dropping the goals it replaces or undoes.
void KeywordParser::add_goal(Goal goal, const std::string& where, const map::SemanticMap& map,
                             const atl::Library& library, const std::vector<std::string>& never,
                             ParseResult& result) const {
  try {
    library.check_goal(goal.condition, &map, where, 0);
  } catch (const InputError& e) {
    result.errors.push_back(e.what());
    return;
  }
  if (std::find(never.begin(), never.end(), goal.condition.name) != never.end()) {
    result.errors.push_back(where + ": no action of the ATL achieves " + goal.condition.name);
    return;
  }
  auto& goals = result.goals;
  // A later condition on the same thing replaces the earlier one (picking up what was placed).
  std::erase_if(goals, [&](const Goal& g) { return g.target && g.target == goal.target; });
  for (const atl::ActionTemplate& a : library.actions)
    for (const atl::Term& post : a.post) {
      if (post.name != goal.condition.name || post.args.size() != goal.condition.args.size())
        continue;
      std::map<std::string, std::string> binding;
      for (std::size_t i = 0; i < post.args.size(); ++i)
        binding[post.args[i]] = goal.condition.args[i];
      for (const atl::Term& del : a.del) {
        atl::Atom undone{del.name, {}};
        for (const auto& arg : del.args)
          if (binding.count(arg)) undone.args.push_back(binding[arg]);
        if (undone.args.size() != del.args.size()) continue;  // not all bound: unknown which
        std::erase_if(goals, [&](const Goal& g) { return g.condition == undone; });
      }
    }
  goals.push_back(std::move(goal));
}

}  // namespace llmbt::parser
