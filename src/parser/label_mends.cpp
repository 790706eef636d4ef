// Label mends: what keyword parsing repairs in the tagger's labels before it reads spans
// ("Pick up the pick/B-Action", "the yellow / block", a name the tagger left untagged). Private to
// the parser module; `mend_labels` runs the passes in order. The passes over spans and list
// items are in span_mends.cpp (label_mends.hpp).
#include <algorithm>
#include <cctype>

#include "../common/text.hpp"
#include "keyword_steps.hpp"
#include "label_mends.hpp"
#include "llmbt/map/grounding.hpp"
#include "llmbt/parser/wordpiece.hpp"

namespace llmbt::parser {
namespace mends {

bool is_name_label(Label l) { return l != Label::O && l != Label::BAction; }

// Words of the map that name a thing by what it is (names, ids, shapes, categories), not only
// by its color.
std::set<std::string> naming_words(const map::SemanticMap& map) {
  std::set<std::string> words;
  auto add = [&](const std::string& text) {
    for (auto& w : basic_tokenize(text)) words.insert(std::move(w));
  };
  for (const auto& o : map.objects) {
    for (const std::string* t : {&o.id, &o.name, &o.shape}) add(*t);
    if (o.category) add(*o.category);
  }
  for (const auto& l : map.locations)
    for (const std::string* t : {&l.id, &l.name}) add(*t);
  return words;
}

// "position" in "position 2 is free": a map word before a number is a name, not a verb.
void names_before_numbers(const LabeledText& text, const std::set<std::string>& known,
                          const KeywordSpec& spec, std::vector<Label>& labels,
                          std::vector<bool>& names) {
  for (std::size_t i = 0; i + 1 < text.words.size() && i < labels.size(); ++i) {
    const auto forms = verb_forms(text.lower(i), spec);
    names[i] =
        std::isdigit(static_cast<unsigned char>(text.words[i + 1].front())) &&
        std::any_of(forms.begin(), forms.end(), [&](const auto& f) { return known.count(f) > 0; });
    if (names[i] && labels[i] == Label::BAction) labels[i] = Label::O;
  }
}

// The number of words from `i` that name something of the map the tagger left untagged
// ("the can", "the hot sauce": names it has never seen), 0 when none do. The longest run of
// untagged words that grounds wins; a run before an action word is a modal ("can place").
std::size_t untagged_name_at(const LabeledText& text, const std::vector<Label>& labels,
                             std::size_t i, const map::SemanticMap& map,
                             const std::set<std::string>& naming, const KeywordSpec& spec) {
  const std::string first = text.lower(i);
  // "position 7": a verb of the spec before a number is a name (names_before_numbers).
  const bool numbered = i + 1 < text.words.size() && is_number(text.words[i + 1]);
  // After a span or its "of", the words belong to that span (keywords_of joins them).
  std::size_t before = i;
  while (before > 0 && spec.words.ignored.count(text.lower(before - 1))) --before;
  const bool continues_span = before > 0 && text.sentences[before - 1] == text.sentences[i] &&
                              (is_name_label(labels[before - 1]) || text.lower(before - 1) == "of");
  if (labels[i] != Label::O || !starts_with_letter(first) || first == "of" || continues_span ||
      spec.words.ignored.count(first) || spec.words.relations.count(first) ||
      is_pronoun(first, spec) || (is_action_word(first, spec) && !numbered) || !naming.count(first))
    return 0;
  std::size_t best = 0;
  std::string phrase;
  for (std::size_t j = i; j < text.words.size() && j < labels.size() && j - i < kLongestName; ++j) {
    if (labels[j] != Label::O || text.sentences[j] != text.sentences[i] ||
        !has_alnum(text.words[j]) || (j > i && spec.words.relations.count(text.lower(j))))
      break;
    phrase += " " + text.words[j];
    const bool before_verb = j + 1 < text.words.size() && is_action_word(text.words[j + 1], spec);
    if (!before_verb && !map::ground(map, phrase, spec.words).empty()) best = j + 1 - i;
  }
  return best;
}

// Labels the n words from `i` as the name they are: a target when they name objects, a
// destination when they name places. False (nothing labeled) when they name both.
bool label_as_named(const LabeledText& text, const map::SemanticMap& map, const KeywordSpec& spec,
                    std::size_t i, std::size_t n, std::vector<Label>& labels) {
  std::string phrase;
  for (std::size_t j = i; j < i + n; ++j) phrase += " " + text.words[j];
  const auto ids = map::ground(map, phrase, spec.words);
  const bool objects =
      std::all_of(ids.begin(), ids.end(), [&](const auto& id) { return map.find_object(id); });
  const bool places =
      std::none_of(ids.begin(), ids.end(), [&](const auto& id) { return map.find_object(id); });
  if (!objects && !places) return false;
  for (std::size_t j = i; j < i + n; ++j)
    labels[j] = objects ? (j == i ? Label::BTarget : Label::ITarget)
                        : (j == i ? Label::BDestination : Label::IDestination);
  return true;
}

// Only in a sentence with an action word before the name, or right before "<name>: <action>"
// or "<name>, <action>" ("2. then the capacitor: move it ..."): elsewhere a name is part of an
// explanation ("a good place for the sphere").
void label_untagged_names(const LabeledText& text, const map::SemanticMap& map,
                          const KeywordSpec& spec, std::vector<Label>& labels) {
  const std::set<std::string> naming = naming_words(map);
  int acting = -1;  // the sentence of the last action word
  for (std::size_t i = 0; i < labels.size() && i < text.words.size(); ++i) {
    if (labels[i] == Label::BAction) acting = text.sentences[i];
    const std::size_t n = untagged_name_at(text, labels, i, map, naming, spec);
    if (n == 0) continue;
    std::size_t after = i + n;  // "the bunch of tulips too, take them": words in passing aside
    while (after < text.words.size() && std::find(spec.politeness.begin(), spec.politeness.end(),
                                                  text.lower(after)) != spec.politeness.end())
      ++after;
    // "the blue ball [object_3]: take it": past the bracket that says which one.
    if (after < text.words.size() && (text.words[after] == "[" || text.words[after] == "(")) {
      std::size_t close = after + 1;
      while (close < text.words.size() && close - after <= kLongestName &&
             text.line_of(close) == text.line_of(i) && text.words[close] != "]" &&
             text.words[close] != ")")
        ++close;
      if (close < text.words.size() && (text.words[close] == "]" || text.words[close] == ")"))
        after = close + 1;
    }
    const bool topic = after + 1 < labels.size() && after + 1 < text.words.size() &&
                       (text.words[after] == ":" || text.words[after] == ",") &&
                       labels[after + 1] == Label::BAction &&
                       text.line_of(after + 1) == text.line_of(i);
    if (acting != text.sentences[i] && !topic) continue;
    if (!label_as_named(text, map, spec, i, n, labels)) continue;
    i += n - 1;
  }
}

Label inside(Label begin) {
  return begin == Label::BTarget        ? Label::ITarget
         : begin == Label::BDestination ? Label::IDestination
                                        : Label::ILocation;
}

Label begin_of(Label l) {
  return l == Label::ITarget        ? Label::BTarget
         : l == Label::IDestination ? Label::BDestination
         : l == Label::ILocation    ? Label::BLocation
                                    : l;
}

// Whether word `i` opens a list item in capitals: after a marker ("7.", "-") on its line.
bool opens_item_in_capitals(const LabeledText& text, std::size_t i) {
  if (i == 0 || text.line_of(i - 1) != text.line_of(i) ||
      !std::isupper(static_cast<unsigned char>(text.words[i][0])))
    return false;
  std::size_t j = i;
  while (j > 0 && text.line_of(j - 1) == text.line_of(i) && !starts_with_letter(text.words[j - 1]))
    --j;
  return j == 0 || text.line_of(j - 1) != text.line_of(i);
}

// "step 3 - take the tape ...": a list word and its number opening a line are the item's
// marker, never a name (the tagger sometimes takes the number for one).
void markers_tagged_as_names(const LabeledText& text, const KeywordSpec& spec,
                             std::vector<Label>& labels) {
  for (std::size_t i = 0; i + 1 < text.words.size() && i + 1 < labels.size(); ++i) {
    const bool opens_line = i == 0 || text.line_of(i - 1) != text.line_of(i);
    if (!opens_line || !spec.list_words.count(text.lower(i)) || !is_number(text.words[i + 1]) ||
        text.line_of(i + 1) != text.line_of(i))
      continue;
    labels[i] = Label::O;
    labels[i + 1] = Label::O;
  }
}

// "... since position 1 of the fridge already holds the juice": a verb in another form than
// the spec's right after a name or a verb of state (an adverb or two between) tells what that
// thing does or what was done; it asks for nothing.
void states_of_named_things(const LabeledText& text, const std::set<std::string>& known,
                            const KeywordSpec& spec, std::vector<Label>& labels) {
  constexpr std::size_t kAdverbs = 2;  // "already", "still"
  for (std::size_t i = 1; i < labels.size() && i < text.words.size(); ++i) {
    if (labels[i] != Label::BAction || is_listed_verb(text.lower(i), spec)) continue;
    std::size_t j = i, skipped = 0;
    auto adverb = [&](std::size_t k) {
      const std::string w = text.lower(k);
      return labels[k] == Label::O && starts_with_letter(w) && !known.count(w) &&
             !spec.words.ignored.count(w) && !spec.step_joiners.count(w) &&
             !spec.subjects.count(w) && !spec.states.count(w) &&
             text.sentences[k] == text.sentences[i];
    };
    while (j > 0 && skipped < kAdverbs && adverb(j - 1)) {
      --j;
      ++skipped;
    }
    // ... and so does one after a verb of state ("position 2 is taken by the yogurt").
    const bool after_state = j > 0 && spec.states.count(text.lower(j - 1)) > 0;
    if (j > 0 && text.sentences[j - 1] == text.sentences[i] &&
        ((labels[j - 1] != Label::O && labels[j - 1] != Label::BAction) || after_state))
      labels[i] = Label::O;
  }
}

// "Pick up the mint / plant", "go to the dining / room": a word right before a name that
// neither the map nor the spec knows is part of the name, so that the map is seen to lack it
// ("nothing called 'mint plant'") instead of the name being read as one it has.
void unknown_modifiers(const LabeledText& text, const std::set<std::string>& known,
                       const KeywordSpec& spec, std::vector<Label>& labels) {
  for (std::size_t i = 1; i < text.words.size() && i < labels.size(); ++i) {
    const Label l = labels[i];
    if (l != Label::BTarget && l != Label::BDestination && l != Label::BLocation) continue;
    const std::string w = text.lower(i - 1);
    const bool modifier =
        labels[i - 1] == Label::O && starts_with_letter(w) && !known.count(w) &&
        text.sentences[i - 1] == text.sentences[i] && !text.bracketed[i - 1] &&
        !spec.words.ignored.count(w) && !spec.words.relations.count(w) &&
        !spec.particles.count(w) && !is_pronoun(w, spec) && !is_action_word(w, spec) &&
        !spec.states.count(w) && !spec.subjects.count(w) && !spec.step_joiners.count(w) &&
        !spec.never_verbs.count(w) && !spec.ordinals.count(w) && !spec.extremes.count(w) &&
        !spec.list_words.count(w) && !spec.sources.count(w) && !spec.rewordings.count(w) &&
        std::find(spec.corrections.begin(), spec.corrections.end(), w) ==
            spec.corrections.end() &&  // "no actually / slot 2 of rack B"
        !opens_item_in_capitals(text, i - 1) &&
        w != "to" && w != "of";
    if (!modifier) continue;
    labels[i - 1] = l;
    labels[i] = inside(l);
  }
}

// "sorry, I mean / position 18 of the table" with "mean" tagged as the name's first word: a
// word of `rewordings` or of `corrections` ("no wait/B-Destination, to the ledge") the map does
// not know opens no name, nor does a word it does not know opening a list item in capitals
// ("7. Lock / parcel locker 2": an action, if one at all).
void words_tagged_as_names(const LabeledText& text, const std::set<std::string>& known,
                           const KeywordSpec& spec, std::vector<Label>& labels) {
  for (std::size_t i = 0; i < text.words.size() && i < labels.size(); ++i) {
    const Label l = labels[i];
    const std::string w = text.lower(i);
    const bool more = i + 1 < labels.size() && labels[i + 1] == inside(l);
    const bool correction =
        std::find(spec.corrections.begin(), spec.corrections.end(), w) != spec.corrections.end();
    // "set it down where the red block was/B-Destination": a verb of state names nothing.
    const bool state = spec.states.count(w) > 0;
    if ((l != Label::BTarget && l != Label::BDestination && l != Label::BLocation) ||
        known.count(w) || is_pronoun(w, spec) ||
        !(correction || state ||
          (more && (spec.rewordings.count(w) || opens_item_in_capitals(text, i)))))
      continue;
    labels[i] = Label::O;
    if (more) labels[i + 1] = l;
  }
}

// "it should position / the milk on top of the desk" with the verb tagged as a place: a spec
// verb tagged as a name of one word, right before a determiner, is the action.
void verbs_tagged_as_names(const LabeledText& text, const KeywordSpec& spec,
                           std::vector<Label>& labels) {
  for (std::size_t i = 0; i + 1 < text.words.size() && i + 1 < labels.size(); ++i) {
    const Label l = labels[i];
    if ((l != Label::BTarget && l != Label::BDestination && l != Label::BLocation) ||
        labels[i + 1] == inside(l) || !is_listed_verb(text.lower(i), spec) ||
        !spec.words.ignored.count(text.lower(i + 1)) || text.sentences[i + 1] != text.sentences[i])
      continue;
    labels[i] = Label::BAction;
  }
}

// "the / second / slot of the middle shelf" with the ordinal tagged as an action: an ordinal
// right before a name begins it.
void ordinals_tagged_as_actions(const LabeledText& text, const KeywordSpec& spec,
                                std::vector<Label>& labels) {
  for (std::size_t i = 0; i + 1 < text.words.size() && i + 1 < labels.size(); ++i) {
    const std::string w = text.lower(i);
    if (labels[i] != Label::BAction || !is_name_label(labels[i + 1]) ||
        (!spec.ordinals.count(w) && !spec.extremes.count(w)) ||
        text.sentences[i + 1] != text.sentences[i])
      continue;
    labels[i] = begin_of(labels[i + 1]);
    labels[i + 1] = inside(labels[i]);
  }
}

// "position" in "the first position / of the top layer": a map word tagged as an action right
// before a name span that opens with "of" begins that span (a verb takes no "of" after it).
void names_before_of(const LabeledText& text, const std::set<std::string>& known,
                     std::vector<Label>& labels) {
  for (std::size_t i = 0; i + 1 < text.words.size() && i + 1 < labels.size(); ++i) {
    if (labels[i] != Label::BAction || !is_name_label(labels[i + 1]) ||
        !known.count(text.lower(i)) || text.lower(i + 1) != "of" ||
        text.line_of(i + 1) != text.line_of(i))
      continue;
    labels[i] = begin_of(labels[i + 1]);
    labels[i + 1] = inside(labels[i]);
  }
}

// "carry it to the workbench" with "workbench" tagged as an action: a map word that is no verb
// of the spec names something; after "to" it is where a thing goes, after "from" where it is.
void names_tagged_as_actions(const LabeledText& text, const std::set<std::string>& known,
                             const KeywordSpec& spec, std::vector<Label>& labels) {
  for (std::size_t i = 1; i < text.words.size() && i < labels.size(); ++i) {
    // "Pick up the pick": a verb of the spec right after an article is a name too.
    if (labels[i] != Label::BAction || !known.count(text.lower(i)) ||
        (is_action_word(text.words[i], spec) && !spec.words.ignored.count(text.lower(i - 1))) ||
        text.line_of(i - 1) != text.line_of(i))
      continue;
    const std::string before =
        text.lower(i - 1) == "the" && i > 1 ? text.lower(i - 2) : text.lower(i - 1);
    labels[i] = before == "from" || before == "at"                     ? Label::BLocation
                : spec.words.relations.count(before) || before == "to" ? Label::BDestination
                                                                       : Label::BTarget;
  }
}

}  // namespace mends

using namespace mends;

bool is_exact_name(const map::SemanticMap& map, const std::string& phrase) {
  const auto words = basic_tokenize(phrase);
  auto same = [&](std::string name) {
    std::replace(name.begin(), name.end(), '_', ' ');  // an id read with spaces: "position 14"
    return basic_tokenize(name) == words;
  };
  return std::any_of(map.objects.begin(), map.objects.end(),
                     [&](const auto& o) { return same(o.name) || same(o.id); }) ||
         std::any_of(map.locations.begin(), map.locations.end(),
                     [&](const auto& l) { return same(l.name) || same(l.id); });
}

std::string words_between(const LabeledText& text, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t i = from; i < to; ++i) out += (out.empty() ? "" : " ") + text.lower(i);
  return out;
}

std::set<std::string> map_words(const map::SemanticMap& map) {
  std::set<std::string> words = naming_words(map);
  for (const auto& o : map.objects)
    for (auto& w : basic_tokenize(o.color)) words.insert(std::move(w));
  return words;
}

std::vector<Label> mend_labels(const LabeledText& text, const std::vector<Label>& labels,
                               const map::SemanticMap& map, const KeywordSpec& spec,
                               std::vector<bool>& inferred) {
  std::vector<Label> mended = labels;
  std::vector<bool> names(text.words.size(), false);
  const std::set<std::string> known = map_words(map);
  names_before_numbers(text, known, spec, mended, names);
  nouns_after_articles(text, known, spec, mended);
  // "Plan: the candy is ...", "Note: ...": a word right before a colon labels what follows.
  for (std::size_t i = 0; i + 1 < text.words.size() && i < mended.size(); ++i)
    if (mended[i] == Label::BAction && text.words[i + 1] == ":") mended[i] = Label::O;
  names_before_of(text, known, mended);
  names_tagged_as_actions(text, known, spec, mended);
  verbs_inside_names(text, map, known, mended);
  names_across_spans(text, map, known, mended);
  inferred = missed_actions(text, mended, names, spec);
  for (std::size_t i = 0; i < inferred.size() && i < mended.size(); ++i)
    if (inferred[i]) mended[i] = Label::BAction;
  list_item_verbs(text, mended, inferred, spec);
  misspelt_item_verbs(text, known, mended, inferred, spec);
  corrected_items(text, map, known, mended, inferred, spec);
  repeat_openings(text, mended, inferred, spec);
  widen_to_map_names(text, map, spec, mended);
  label_untagged_names(text, map, spec, mended);
  // "pick seed packet then place on rack slot 13": the actions before names found just now.
  const std::vector<bool> more = missed_actions(text, mended, names, spec);
  for (std::size_t i = 0; i < more.size() && i < mended.size(); ++i)
    if (more[i]) {
      mended[i] = Label::BAction;
      inferred[i] = true;
    }
  spots_between(text, map, spec, mended);
  ordinals_tagged_as_actions(text, spec, mended);  // after the names the tagger missed
  verbs_tagged_as_names(text, spec, mended);
  markers_tagged_as_names(text, spec, mended);
  words_tagged_as_names(text, known, spec, mended);
  unknown_modifiers(text, known, spec, mended);
  states_of_named_things(text, known, spec, mended);  // after every pass that finds verbs
  subordinate_clauses(text, spec, mended);
  // After every pass that labels names: the reason after a quoted new step stays a reason.
  for (std::size_t i = 0; i < mended.size(); ++i)
    if (corrected_item_at(text, i, spec)) reason_after_quote(text, i, mended);
  return mended;
}

}  // namespace llmbt::parser
