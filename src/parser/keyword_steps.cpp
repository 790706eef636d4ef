#include "keyword_steps.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <optional>
#include <utility>

#include "../common/text.hpp"
#include "llmbt/map/grounding.hpp"
#include "llmbt/parser/wordpiece.hpp"

namespace llmbt::parser {
namespace {

constexpr std::size_t kLongestApposition = 12;  // words between brackets after a phrase

bool opens_bracket(const std::string& w) { return w == "(" || w == "["; }
bool closes_bracket(const std::string& w) { return w == ")" || w == "]"; }

// What stands in brackets right after word `end` ("(object 4)"), or "".
std::string apposition_at(const LabeledText& text, std::size_t end) {
  if (end >= text.words.size() || !opens_bracket(text.words[end])) return "";
  std::string inner;
  for (std::size_t i = end + 1; i < text.words.size() && i - end <= kLongestApposition; ++i) {
    if (text.line_of(i) != text.line_of(end)) break;
    if (closes_bracket(text.words[i])) return inner;
    inner += (inner.empty() ? "" : " ") + text.words[i];
  }
  return "";  // never closed: no apposition
}

}  // namespace

std::size_t word_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), ' ')) + 1;
}

constexpr std::size_t kHeaderMarkerWords = 6;  // words of "### Step 1:", where a number may be

LabeledText::LabeledText(const std::vector<std::string>& w, const std::vector<int>& l,
                         const KeywordSpec& spec)
    : words(w),
      lines(l),
      sentences(w.size(), 0),
      bracketed(w.size(), false),
      heading(w.size(), false) {
  for (std::size_t i = 1; i < words.size(); ++i)
    sentences[i] = sentences[i - 1] +
                   (spec.sentence_ends.count(words[i - 1]) || line_of(i) != line_of(i - 1) ? 1 : 0);
  // "## Re-potting prep", "**1. Potting soil**": a line that opens with "##" (one "#" may be a
  // marker: "# ii: Rotate ..."), or is bold from its first word to its last, with no action
  // word of the spec in it, is a heading ("### 1. Go to the shelf" is a step).
  for (std::size_t first = 0; first < words.size();) {
    std::size_t end = first;
    while (end < words.size() && line_of(end) == line_of(first)) ++end;
    // "- **Phase 1: clear the table**": a bullet before the bold, and a label with a colon in
    // it, make a heading whatever verb it has.
    std::size_t open = first;
    if (open < end && (words[open] == "-" || words[open] == "•")) ++open;
    // "**Step 1:** Pick up the **clear bottle**" is bold twice, not from first to last.
    std::size_t stars = 0;
    for (std::size_t i = open; i + 1 < end; ++i)
      if (words[i] == "*" && words[i + 1] == "*") ++stars, ++i;
    const bool bold = end - open > 4 && stars == 2 && words[open] == "*" &&
                      words[open + 1] == "*" && words[end - 1] == "*" && words[end - 2] == "*";
    const bool labeled = bold && std::find(words.begin() + static_cast<long>(open) + 2,
                                           words.begin() + static_cast<long>(end) - 3,
                                           ":") != words.begin() + static_cast<long>(end) - 3;
    const bool acts = std::any_of(words.begin() + static_cast<long>(first),
                                  words.begin() + static_cast<long>(end),
                                  [&](const auto& x) { return is_action_word(x, spec); });
    // "### Task: move the balls to layer 1" is a title: a "##" line acts only when numbered;
    // so is "# Swap the tape rolls" ("# ii: Rotate ...", "# 1. Pick ..." are markers).
    const bool header =
        end - first > 2 && words[first] == "#" &&
        (words[first + 1] == "#" ||
         (end - first > 3 && starts_with_letter(words[first + 1]) && has_alnum(words[first + 2])));
    const bool numbered =
        std::any_of(words.begin() + static_cast<long>(first),
                    words.begin() + static_cast<long>(std::min(end, first + kHeaderMarkerWords)),
                    [](const auto& x) { return is_number(x); });
    if ((header && (!acts || !numbered)) || (bold && (!acts || labeled)))
      std::fill(heading.begin() + static_cast<long>(first),
                heading.begin() + static_cast<long>(end), true);
    first = end;
  }
  // Only a bracket closed on its line holds words: "(a" and "[ b ." are list markers.
  std::vector<std::pair<std::size_t, bool>> open;  // where, whether it holds a note
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0 && line_of(i) != line_of(i - 1)) open.clear();
    // '["Pick up ...", ...]': a JSON array of steps is no note.
    const bool json = words[i] == "[" && i + 1 < words.size() && words[i + 1] == "\"";
    if (opens_bracket(words[i])) open.emplace_back(i, !json && !names_in_bracket(i, spec));
    if (closes_bracket(words[i]) && !open.empty()) {
      if (open.back().second)
        std::fill(bracketed.begin() + static_cast<long>(open.back().first) + 1,
                  bracketed.begin() + static_cast<long>(i), true);
      open.pop_back();
    }
  }
}

// "place(object_5, position_22)", "take [object_2] off the table", "put it on [position_22]":
// a bracket right after a verb, its particle, a relation or an article holds the step's own
// names, not a note about the phrase before it.
bool LabeledText::names_in_bracket(std::size_t i, const KeywordSpec& spec) const {
  if (i == 0 || line_of(i - 1) != line_of(i)) return false;
  const std::string before = lower(i - 1);
  return is_action_word(before, spec) || spec.particles.count(before) ||
         spec.words.relations.count(before) || spec.words.ignored.count(before) || before == "to";
}

std::string LabeledText::lower(std::size_t i) const { return detail::lower(words[i]); }

// Whether `word` stands right before word `i`, determiners and brackets aside.
bool preceded_by(const LabeledText& text, std::size_t i, const KeywordSpec& spec,
                 const std::string& word) {
  while (i > 0 && (spec.words.ignored.count(text.lower(i - 1)) || opens_bracket(text.words[i - 1])))
    --i;
  return i > 0 && text.lower(i - 1) == word;
}

// A span does not continue across lines or sentences, or into brackets. The tagger's span
// edges are its weakest point, so spans also join where a name plainly goes on:
//   "box / of / cookies" (B O B): "of" after a span, then a span of the same role;
//   "top of / the desk ," (B I O O): after a span ending in "of", the words up to punctuation;
//   "position / 2" (B B or B O): a number right after a span.
std::vector<Keyword> keywords_of(const LabeledText& text, const std::vector<Label>& labels,
                                 const KeywordSpec& spec) {
  std::vector<Keyword> out;
  bool open = false;       // the last keyword is a span the previous word belongs to
  bool absorbing = false;  // ... and it ends in "of": it takes what follows
  const std::size_t n = std::min(text.words.size(), labels.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::string label = to_string(labels[i]);
    const int line = text.line_of(i);
    const std::string w = text.lower(i);
    if (open && out.back().line != line) open = absorbing = false;
    if (spec.sentence_ends.count(w) || spec.cell_ends.count(w) || opens_bracket(w) ||
        closes_bracket(w)) {
      open = absorbing = false;
      continue;
    }
    if (label == "O") {
      absorbing = open && has_alnum(w) &&
                  (absorbing || is_number(w) || w == "of" || out.back().text.ends_with(" of"));
      if (absorbing) out.back().text += " " + text.words[i];
      open = absorbing;
      continue;
    }
    const std::string role = label.substr(2);
    const bool continues =
        open && role != "Action" &&
        (absorbing || is_number(w) || w == "of" || (out.back().role == role && label[0] == 'I'));
    // "position 1 of", "position 1 of the" and "the third" go on
    absorbing = (continues && (w == "of" || (absorbing && spec.words.ignored.count(w)))) ||
                spec.ordinals.count(w) || spec.extremes.count(w);
    if (continues) {
      out.back().text += " " + text.words[i];
    } else {
      out.push_back({text.words[i], role, line, i, false});
      open = role != "Action";  // an action is one word; I- after it starts nothing new
    }
  }
  return out;
}

namespace {

// "the second / position of layer 3", "the second position of / layer 2": an ordinal the
// tagger left out, with the noun and "of" after it, is part of the name.
void extend_by_ordinal(const LabeledText& text, StepPhrase& p, const KeywordSpec& spec) {
  auto ordinal = [&](std::size_t i) {
    return spec.ordinals.count(text.lower(i)) || spec.extremes.count(text.lower(i));
  };
  std::size_t at = p.first;
  if (at > 0 && ordinal(at - 1)) {
    at -= 1;
  } else {
    std::size_t i = at;
    while (i > 0 && spec.words.ignored.count(text.lower(i - 1))) --i;
    if (i < 3 || text.lower(i - 1) != "of" || !starts_with_letter(text.words[i - 2]) ||
        !ordinal(i - 3))
      return;
    at = i - 3;
  }
  if (text.sentences[at] != text.sentences[p.first]) return;
  std::string words;
  for (std::size_t i = at; i < p.first; ++i) words += text.words[i] + " ";
  p.text = words + p.text;
  p.first = at;
}

// "the red soda / can (soda_can_red)": map words between a phrase and a bracket after it are
// part of the phrase the bracket says more about.
void extend_to_bracket(const LabeledText& text, StepPhrase& p, const std::set<std::string>& known) {
  constexpr std::size_t kGap = 2;
  for (std::size_t i = p.end; i < text.words.size() && i - p.end <= kGap; ++i) {
    if (text.sentences[i] != text.sentences[p.first]) return;
    if (opens_bracket(text.words[i])) {
      for (std::size_t j = p.end; j < i; ++j) p.text += " " + text.words[j];
      p.end = i;
      return;
    }
    if (!known.count(text.lower(i))) return;
  }
}

// "Move the yellow / block and the red block": map words right before a phrase that the
// tagger left out are part of it when they narrow what it names.
void extend_by_modifiers(const LabeledText& text, StepPhrase& p,
                         const std::set<std::size_t>& tagged, const std::set<std::string>& known,
                         const map::SemanticMap& map, const KeywordSpec& spec) {
  std::size_t at = p.first;
  auto modifier = [&](std::size_t i) {
    return !tagged.count(i) && known.count(text.lower(i)) &&
           !spec.words.ignored.count(text.lower(i)) &&
           text.sentences[i] == text.sentences[p.first] && starts_with_letter(text.words[i]);
  };
  for (;;) {
    if (at > 0 && modifier(at - 1)) {
      --at;
    } else if (at > 1 && text.words[at - 1] == "-" && modifier(at - 2)) {  // "hand-over hatch"
      at -= 2;
    } else {
      break;
    }
  }
  if (at == p.first) return;
  std::string words;
  for (std::size_t i = at; i < p.first; ++i) words += text.words[i] + " ";
  const std::size_t now = map::ground(map, p.text, spec.words).size(),
                    wider = map::ground(map, words + p.text, spec.words).size();
  // ... or when they make it a name of the map word for word ("hand-over / hatch").
  if (wider == 0 || (now > 0 && wider >= now && !is_exact_name(map, words + p.text))) return;
  p.text = words + p.text;
  p.first = at;
}

// "move the blue / cylindr": misspelt words right after a phrase that the tagger left out are
// part of it when, read as the map's words, they narrow what it names.
void extend_by_misspelt_words(const LabeledText& text, StepPhrase& p,
                              const std::set<std::size_t>& tagged,
                              const std::set<std::string>& known, const map::SemanticMap& map,
                              const KeywordSpec& spec) {
  std::size_t end = p.end;
  while (end < text.words.size() && !tagged.count(end) &&
         text.sentences[end] == text.sentences[p.first] && starts_with_letter(text.words[end]) &&
         !known.count(text.lower(end)) && respelt(text.lower(end), known) != text.lower(end))
    ++end;
  if (end == p.end) return;
  std::string words;
  for (std::size_t i = p.end; i < end; ++i) words += " " + text.words[i];
  const std::size_t now = map::ground(map, p.text, spec.words).size(),
                    wider =
                        map::ground(map, respelt(detail::lower(p.text + words), known), spec.words)
                            .size();
  if (wider == 0 || (now > 0 && wider >= now)) return;
  p.text += words;
  p.end = end;
}

}  // namespace

std::vector<Keyword> join_split_names(std::vector<Keyword> keywords, const LabeledText& text,
                                      const map::SemanticMap& map) {
  const std::set<std::string> known = map_words(map);
  // "the yelow / block": a first span that names nothing, with the next one a name once its
  // misspelt words are read as the map's.
  auto misspelt_half = [&](const Keyword& first, const Keyword& k) {
    return k.role == first.role && map::ground(map, first.text, {}).empty() &&
           map::ground(map, respelt(first.text + " " + k.text, known), {}).size() == 1;
  };
  std::vector<Keyword> out;
  for (Keyword& k : keywords) {
    // "the teacher / ' / s desk": an apostrophe between the two belongs to the name.
    const std::size_t end = out.empty() ? 0 : out.back().word + word_count(out.back().text);
    const std::string gap = !out.empty() && k.word == end + 1 && text.words[end] == "'" ? " '" : "";
    if (!out.empty() && k.role != "Action" && out.back().role != "Action" &&
        k.line == out.back().line && (k.word == end || !gap.empty()) &&
        (is_exact_name(map, out.back().text + gap + " " + k.text) ||
         (gap.empty() && misspelt_half(out.back(), k)))) {
      Keyword& first = out.back();
      first.text += gap + " " + k.text;
      const auto ids = map::ground(map, first.text, {});
      if (!ids.empty()) first.role = map.find_object(ids.front()) ? "Target" : "Destination";
      continue;
    }
    out.push_back(std::move(k));
  }
  return out;
}

std::vector<Keyword> split_object_from_place(std::vector<Keyword> keywords,
                                             const map::SemanticMap& map, const KeywordSpec& spec) {
  auto names = [&](const std::vector<std::string>& words, std::size_t from, std::size_t to,
                   bool objects) {
    std::string phrase;
    for (std::size_t i = from; i < to; ++i) phrase += " " + words[i];
    const auto ids = map::ground(map, phrase, spec.words);
    return !ids.empty() && std::all_of(ids.begin(), ids.end(), [&](const auto& id) {
      return (map.find_object(id) != nullptr) == objects;
    });
  };
  std::vector<Keyword> out;
  for (Keyword& k : keywords) {
    const auto words = basic_tokenize(k.text);
    std::size_t at = 0;  // the relation word between the object and the place, if any
    if (k.role == "Destination" && !names(words, 0, words.size(), true) &&
        !names(words, 0, words.size(), false))
      for (std::size_t r = 1; r + 1 < words.size() && at == 0; ++r)
        if (spec.words.relations.count(words[r]) && names(words, 0, r, true) &&
            names(words, r + 1, words.size(), false))
          at = r;
    if (at == 0) {
      out.push_back(std::move(k));
      continue;
    }
    auto join = [&](std::size_t from, std::size_t to) {
      std::string text;
      for (std::size_t i = from; i < to; ++i) text += (text.empty() ? "" : " ") + words[i];
      return text;
    };
    out.push_back({join(0, at), "Target", k.line, k.word, false});
    out.push_back({join(at + 1, words.size()), "Destination", k.line, k.word + at + 1, false});
  }
  return out;
}

namespace {

// "| Place | purple box of gloves | position 3 of the top layer |" with the object tagged as
// the place and the place, after it, as the target: each becomes what it names. True when
// the target keyword `k` took the place's role.
bool crossed_roles(const Keyword& k, std::map<std::string, std::vector<StepPhrase>>& spans,
                   const map::SemanticMap& map, const KeywordSpec& spec) {
  auto place = spans.find("destination");
  if (spans.count("target") || place == spans.end() || place->second.size() != 1) return false;
  auto only = [&](const std::string& phrase, bool objects) {
    const auto ids = map::ground(map, phrase, spec.words);
    return !ids.empty() && std::all_of(ids.begin(), ids.end(), [&](const auto& id) {
      return (map.find_object(id) != nullptr) == objects;
    });
  };
  if (!only(place->second.front().text, true) || !only(k.text, false)) return false;
  spans["target"] = std::move(place->second);
  place->second = {StepPhrase{k.text, k.word, k.word + word_count(k.text), {}}};
  return true;
}

// A correction that stands for one step with a new phrase in it: where the words after the
// correction begin, and the list item it names ("Correction: step 5 should be position 16"),
// 0 for the step before it.
struct Rewording {
  std::size_t asks = 0;
  int item = 0;
};

// The rewording the phrase of keyword `k` makes when it stands alone in a correction
// ("Actually, make that the lower tray instead.", "... on position 1 - wait, no, position 3
// is better"), else {0, 0}: a correction after the step at word `step` and before the phrase,
// and only rewording words, map words and punctuation between them (after the list item it
// may name); after the phrase, up to the next punctuation, only rewording words and verbs of
// state.
Rewording rewording_at(const LabeledText& text, const Keyword& k, std::size_t step,
                       const KeywordSpec& spec, const std::set<std::string>& known) {
  std::size_t first = k.word, n = 0;
  while (first > step + 1 && n == 0) n = correction_at(text, --first, spec);
  if (n == 0) return {};
  auto filler = [&](std::size_t i) {  // "no wait, to the ledge of easel 2"
    const std::string w = text.lower(i);
    return spec.rewordings.count(w) || spec.words.ignored.count(w) ||
           spec.words.relations.count(w) || w == "to";
  };
  Rewording r{first + n, 0};
  while (r.asks < k.word && !has_alnum(text.words[r.asks])) ++r.asks;
  if (const std::size_t item = item_named_after(text, r.asks, spec); item < k.word) r.asks = item;
  std::size_t clause = r.asks;
  if (spec.list_words.count(text.lower(r.asks)) && (r.item = item_number_at(text, r.asks, spec))) {
    while (clause < k.word && !is_number(text.words[clause])) ++clause;
    if (clause >= k.word) return {};  // the phrase is the item's number
    ++clause;                         // past "step 5"
  }
  // "no wait, slot 1 has the bag, use slot 2", "- no wait, position 1 has the juice. position
  // 2": the reason before the last clause mark or sentence end asks nothing; the clause of the
  // phrase holds only fillers.
  for (std::size_t i = clause; i < k.word; ++i)
    if (spec.clause_marks.count(text.words[i]) || spec.sentence_ends.count(text.words[i]))
      clause = i + 1;
  for (std::size_t i = clause; i < k.word; ++i)
    if (has_alnum(text.words[i]) && !filler(i) && !known.count(text.lower(i))) return {};
  for (std::size_t i = k.word + word_count(k.text);
       i < text.words.size() && text.sentences[i] == text.sentences[k.word] &&
       has_alnum(text.words[i]);
       ++i)
    if (!filler(i) && !spec.states.count(text.lower(i))) return {};
  return r;
}

// "put it on slot 1 of the pickup tray - no wait, use slot 2": a correcting phrase that names
// several things is read within what the phrase it replaces is part of.
std::string in_place_of(const std::string& phrase, const std::vector<StepPhrase>& old,
                        const map::SemanticMap& map, const KeywordSpec& spec) {
  // "put it in the fridge on position 1 - no wait, position 2": within the fridge, even
  // where the phrase alone names one place too ("layer 2, position 3 - no wait, position 2").
  for (const StepPhrase& was_phrase : old) {
    const auto was = map::ground(map, was_phrase.text, spec.words);
    const map::Location* place = was.size() == 1 ? map.find_location(was.front()) : nullptr;
    for (int up = 0; place && up < 2; ++up) {
      std::string within = phrase + " of " + place->name;
      if (map::ground(map, within, spec.words).size() == 1) return within;
      place = place->parent ? map.find_location(*place->parent) : nullptr;
    }
  }
  return phrase;  // the phrase alone, as it names what it names
}

// The role a correcting phrase takes in the step it rewords: a place's (the step's own place
// role) when it names places, the target when it names objects, else the tagger's.
std::string reworded_role(const Keyword& k, const StepKeywords& step, const map::SemanticMap& map,
                          const KeywordSpec& spec) {
  std::string words;  // "the second slot of ...": the ordinal names no entity
  for (const auto& w : basic_tokenize(k.text))
    if (!spec.ordinals.count(w) && !spec.extremes.count(w)) words += " " + w;
  const auto ids = map::ground(map, words, spec.words);
  const auto objects = std::count_if(
      ids.begin(), ids.end(), [&](const auto& id) { return map.find_object(id) != nullptr; });
  if (!ids.empty() && objects == 0)
    return step.spans.count("location") && !step.spans.count("destination") ? "location"
                                                                            : "destination";
  if (!ids.empty() && objects == static_cast<long>(ids.size())) return "target";
  return detail::lower(k.role);
}

}  // namespace

namespace {

// Whether the bracket word `i` stands in holds only map words, numbers and punctuation.
bool names_only_in_bracket(const LabeledText& text, std::size_t i,
                           const std::set<std::string>& known) {
  std::size_t open = i;
  while (open > 0 && text.bracketed[open - 1]) --open;
  for (std::size_t j = open; j < text.words.size() && text.bracketed[j]; ++j)
    if (starts_with_letter(text.words[j]) && !known.count(text.lower(j))) return false;
  return true;
}

// Whether the bracket word `i` stands in opens with an action word: "(open it first)", not
// "(Position 1 already holds the juice.)".
bool opens_bracket_with_verb(const LabeledText& text, std::size_t i,
                             const std::set<std::size_t>& actions) {
  std::size_t open = i;
  while (open > 0 && text.bracketed[open - 1]) --open;
  while (open < i && !has_alnum(text.words[open])) ++open;
  return actions.count(open) > 0;
}

}  // namespace

namespace {

// Whether words [from, to) say nothing of what a thing does: no verb of state or action
// outside brackets ("the red one on layer 1 [object_1], put it", not "position 2 has the
// bread on it - put it").
bool no_verb_between(const LabeledText& text, std::size_t from, std::size_t to,
                     const KeywordSpec& spec) {
  for (std::size_t i = from; i < to && i < text.words.size(); ++i)
    if (!text.bracketed[i] &&
        (spec.states.count(text.lower(i)) || is_action_word(text.words[i], spec)))
      return false;
  return true;
}

// Whether a phrase names places of the map and no object.
bool names_places(const map::SemanticMap& map, const std::string& phrase, const KeywordSpec& spec) {
  const auto ids = map::ground(map, phrase, spec.words);
  return !ids.empty() &&
         std::none_of(ids.begin(), ids.end(), [&](const auto& id) { return map.find_object(id); });
}

}  // namespace

namespace {

// Gathers the keywords into steps, one keyword at a time: an action opens a step, a
// correcting phrase repeats the step before, a name fills a role of the current step.
class StepGatherer {
 public:
  StepGatherer(const std::vector<Keyword>& keywords, const LabeledText& text,
               const map::SemanticMap& map, const KeywordSpec& spec)
      : text_(text), map_(map), spec_(spec), known_(map_words(map)) {
    for (const Keyword& k : keywords) {
      if (k.role == "Action") actions_.insert(k.word);
      for (std::size_t i = k.word; i < k.word + word_count(k.text); ++i) tagged_.insert(i);
    }
  }

  std::vector<StepKeywords> gather(const std::vector<Keyword>& keywords) {
    for (const Keyword& k : keywords) {
      if (passed_over(k)) continue;
      if (k.role == "Action") {
        open_step(k);
      } else if (!reword(k)) {
        note_topic(k);
        add_phrase(k);
      }
    }
    return std::move(steps_);
  }

 private:
  StepPhrase phrase_of(const Keyword& k) {
    StepPhrase p{k.text, k.word, k.word + word_count(k.text), {}};
    extend_by_ordinal(text_, p, spec_);
    extend_by_modifiers(text_, p, tagged_, known_, map_, spec_);
    extend_by_misspelt_words(text_, p, tagged_, known_, map_, spec_);
    extend_to_bracket(text_, p, known_);
    // "the yellow one (the block)", "the drawer below (drawer 2 of desk 1)": one untagged word
    // may stand between the phrase and the bracket that says which.
    std::size_t at = p.end;
    if (at + 1 < text_.words.size() && !tagged_.count(at) && starts_with_letter(text_.words[at]) &&
        !spec_.words.relations.count(text_.lower(at)) && text_.lower(at) != "to" &&
        opens_bracket(text_.words[at + 1]) && text_.line_of(at) == text_.line_of(p.first))
      ++at;
    p.apposition = apposition_at(text_, at);
    // "take the milk to the desk (put it on desk_top)": a bracket opening with a verb is a step.
    if (!p.apposition.empty() && opens_bracket_with_verb(text_, at + 1, actions_))
      p.apposition.clear();
    if (!p.apposition.empty()) bracket_end_ = at + word_count(p.apposition) + 2;
    return p;
  }

  // "(Someone can take it from there.)": what stands in brackets is a note, or says which
  // thing a phrase means (`apposition_at` reads that from the words), never a step, unless it
  // opens with a verb ("(open it first)"); "put it on the spot right above that one (layer 2,
  // position 3)": a bracket of names only is the place of a step that names none. Nor is a
  // heading ("## Re-potting prep on the patio").
  bool passed_over(const Keyword& k) const {
    if (text_.heading[k.word]) return true;
    if (!text_.bracketed[k.word] || opens_bracket_with_verb(text_, k.word, actions_)) return false;
    auto places_outside = [&](const StepKeywords& step) {
      for (const char* role : {"destination", "location"})
        if (const auto it = step.spans.find(role); it != step.spans.end())
          for (const StepPhrase& p : it->second)
            if (!text_.bracketed[p.first]) return true;
      return false;
    };
    const bool place_in_bracket = (k.role == "Destination" || k.role == "Location") &&
                                  !steps_.empty() && !places_outside(steps_.back()) &&
                                  steps_.back().line == k.line && k.word >= bracket_end_ &&
                                  names_only_in_bracket(text_, k.word, known_);
    return !place_in_bracket;
  }

  void open_step(const Keyword& k) {
    steps_.push_back({detail::lower(k.text), k.line, k.inferred, k.word, {}, false, {}});
    // "2. Then the glass [glass]: grab it", not "position 2 has the bread on it - put it".
    if (topic_line_ != k.line || (topic_ && !no_verb_between(text_, topic_->end, k.word, spec_)))
      topic_.reset();
    // "then the red one on layer 1 [object_1], put it ...": brackets before the action say
    // which thing the topic is.
    for (std::size_t i = topic_ ? topic_->end : k.word; i < k.word && topic_->apposition.empty();
         ++i)
      topic_->apposition = apposition_at(text_, i);
    topic_line_ = -1;
  }

  // A copy of the step before with the new phrase in the role of what it names, where a
  // correction asks for it ("Actually, make that the lower tray"); the correction takes back
  // the old one. False when `k` is no such phrase.
  bool reword(const Keyword& k) {
    if (steps_.empty()) return false;
    const Rewording r = rewording_at(text_, k, steps_.back().word, spec_, known_);
    const StepKeywords* reworded = r.item > 0 ? last_step_of_item(r.item) : &steps_.back();
    if (r.asks == 0 || !reworded) return false;
    StepKeywords again = *reworded;
    again.rewords = reworded->word;
    again.word = r.asks;
    again.line = k.line;
    again.corrects = true;
    const std::string role = reworded_role(k, again, map_, spec_);
    StepPhrase phrase = phrase_of(k);
    if (const auto old = again.spans.find(role); old != again.spans.end())
      phrase.text = in_place_of(phrase.text, old->second, map_, spec_);
    again.spans[role] = {phrase};
    steps_.push_back(std::move(again));
    return true;
  }

  const StepKeywords* last_step_of_item(int item) {
    if (item_numbers_.empty()) item_numbers_ = item_numbers(text_, spec_);
    for (auto s = steps_.rbegin(); s != steps_.rend(); ++s)
      if (const auto number = item_numbers_.find(s->line);
          number != item_numbers_.end() && number->second == item)
        return &*s;
    return nullptr;
  }

  // "2. Then the glass [glass]: grab it": a thing named before the line's first action is
  // what the pronoun of that action means.
  void note_topic(const Keyword& k) {
    const bool before_first_action = steps_.empty() || steps_.back().line != k.line;
    if (before_first_action && k.role == "Target" && k.word >= bracket_end_ && !topic_) {
      topic_ = StepPhrase{k.text, k.word, k.word + word_count(k.text), {}};
      topic_->apposition = apposition_at(text_, topic_->end);
      topic_line_ = k.line;
    }
  }

  // The role a name takes in the current step, or "" when it takes none.
  std::string role_in_step(const Keyword& k) {
    auto& spans = steps_.back().spans;
    // A name after the step's place ("put it on layer 2, next to the nut") says where, not
    // what: the thing a step acts on comes before its place.
    if (k.role == "Target" && crossed_roles(k, spans, map_, spec_)) return "";
    // "Grab the green ball from layer 2 and the blue ball from the table": after where the
    // first came from, "and" joins a second thing to take.
    const bool joined_thing = k.role == "Target" && spans.count("location") &&
                              !spans.count("destination") &&
                              preceded_by(text_, k.word, spec_, "and");
    // "move [x] from [a] to [b]" with a tagged as where it goes: after "from", where it is.
    const bool after_source =
        std::any_of(spec_.sources.begin(), spec_.sources.end(),
                    [&](const auto& w) { return preceded_by(text_, k.word, spec_, w); });
    if (k.role == "Destination" && after_source && spans.count("target") &&
        !spans.count("location"))
      return "location";
    // ... with b tagged as a thing: after "to", a place is where it goes.
    if (k.role == "Target" && spans.count("location") && !spans.count("destination") &&
        preceded_by(text_, k.word, spec_, "to") && names_places(map_, k.text, spec_))
      return "destination";
    // "... to where the fan was": a thing that says where it goes (things_that_say_where).
    const bool says_where =
        std::any_of(spec_.where_words.begin(), spec_.where_words.end(),
                    [&](const auto& w) { return preceded_by(text_, k.word, spec_, w); });
    if (k.role == "Target" && (spans.count("destination") || spans.count("location")) &&
        !joined_thing && !(says_where && spans.count("target")))
      return "";
    const auto words = basic_tokenize(k.text);
    // "on", "the": words that name nothing are no phrase at all.
    if (std::all_of(words.begin(), words.end(), [&](const auto& w) {
          return spec_.words.relations.count(w) || spec_.words.ignored.count(w);
        }))
      return "";
    // "the chips (potato_chips) / on position 6": a further target opening with a relation,
    // or following one that ends in a relation ("the ball on / the table"), says where the
    // first one stands.
    const bool after_relation = spans.count("target") && [&] {
      const auto last = basic_tokenize(spans.at("target").back().text);
      return !last.empty() && spec_.words.relations.count(last.back()) &&
             std::all_of(text_.words.begin() + static_cast<long>(spans.at("target").back().end),
                         text_.words.begin() + static_cast<long>(k.word), [&](const auto& w) {
                           return spec_.words.ignored.count(detail::lower(w)) > 0;
                         });
    }();
    // "the block sitting on / position 1" with the place tagged as a second thing: after a
    // participle or a verb of state and a relation.
    std::size_t relation = k.word;
    while (relation > 0 && spec_.words.ignored.count(text_.lower(relation - 1))) --relation;
    const bool place_after_relation =
        relation > 1 && spec_.words.relations.count(text_.lower(relation - 1)) &&
        (spec_.states.count(text_.lower(relation - 2)) ||
         std::any_of(spec_.participles.begin(), spec_.participles.end(),
                     [&](const auto& e) { return text_.lower(relation - 2).ends_with(e); })) &&
        names_places(map_, k.text, spec_);
    if (k.role == "Target" && spans.count("target") && !spans.count("location") &&
        (spec_.words.relations.count(words.front()) || after_relation || place_after_relation))
      return "location";
    return detail::lower(k.role);
  }

  void add_phrase(const Keyword& k) {
    // A name in an explanation ("the cup is on the table") is no part of a step, nor is what
    // stands in brackets after a phrase: that says which thing the phrase means.
    if (steps_.empty() || text_.sentences[steps_.back().word] != text_.sentences[k.word] ||
        k.word < bracket_end_)
      return;
    const std::string role = role_in_step(k);
    if (role.empty()) return;
    auto& phrases = steps_.back().spans[role];
    // A further phrase of a role without one word of the map's names is a word the tagger
    // took for a name ("put it on layer 2 until it is steady"); the first phrase of a role
    // always counts, so "grab the banana" is reported.
    const auto words = basic_tokenize(k.text);
    if (!phrases.empty() &&
        std::none_of(words.begin(), words.end(), [&](const auto& w) { return known_.count(w); }))
      return;
    if (topic_ && role == "target" && phrases.empty() && is_pronoun(words.front(), spec_)) {
      phrases.push_back(*std::exchange(topic_, std::nullopt));
      return;
    }
    topic_.reset();
    phrases.push_back(phrase_of(k));
  }

  const LabeledText& text_;
  const map::SemanticMap& map_;
  const KeywordSpec& spec_;
  const std::set<std::string> known_;
  std::set<std::size_t> actions_;  // the words of the action keywords
  std::set<std::size_t> tagged_;   // the words of any keyword
  std::vector<StepKeywords> steps_;
  std::size_t bracket_end_ = 0;  // words before this are the last phrase's apposition
  std::optional<StepPhrase> topic_;
  int topic_line_ = -1;
  std::map<int, int> item_numbers_;  // the list number opening each line, read when needed
};

}  // namespace

std::vector<StepKeywords> gather_steps(const std::vector<Keyword>& keywords,
                                       const LabeledText& text, const map::SemanticMap& map,
                                       const KeywordSpec& spec) {
  return StepGatherer(keywords, text, map, spec).gather(keywords);
}

std::string untagged_object(const LabeledText& text, std::size_t verb, const KeywordSpec& spec) {
  auto same_line = [&](std::size_t i) { return text.line_of(i) == text.line_of(verb); };
  // Only a verb that opens its clause: at the line's start (after a list marker), after
  // punctuation or a step joiner ("then get the ketchup"), not one inside a sentence ("the
  // ball goes up to the shelf").
  if (verb > 0 && same_line(verb - 1) && has_alnum(text.words[verb - 1]) &&
      !spec.step_joiners.count(text.lower(verb - 1)))
    return "";
  std::string out;
  for (std::size_t i = verb + 1; i < text.words.size(); ++i) {
    if (!same_line(i)) break;
    const std::string w = text.lower(i);
    if (out.empty() && w == "to") continue;  // "go to the hallway"
    // "pick [phone_charger]": the names in a bracket after the verb, an id's words.
    if ((out.empty() && opens_bracket(w)) || (!out.empty() && w == "_")) continue;
    // "the roll of labels": a verb right after an article is a name's noun.
    const bool after_article = spec.words.ignored.count(text.lower(i - 1)) > 0;
    if (!has_alnum(w) || w == "to" || spec.words.relations.count(w) || spec.step_joiners.count(w) ||
        (is_action_word(w, spec) && !after_article))
      break;
    if (spec.words.ignored.count(w) || (out.empty() && spec.particles.count(w))) continue;
    out += (out.empty() ? "" : " ") + text.words[i];
  }
  return out;
}

std::vector<StepKeywords> repeat_steps(std::vector<StepKeywords> steps, const KeywordSpec& spec) {
  std::set<std::string> verbs;  // the last word of each phrase
  for (const std::string& phrase : spec.repeats)
    if (const auto words = basic_tokenize(phrase); !words.empty()) verbs.insert(words.back());
  for (std::size_t s = 1; s < steps.size(); ++s) {
    if (!verbs.count(steps[s].verb) || !steps[s].spans.count("target")) continue;
    StepKeywords again = steps[s - 1];
    // Where the earlier thing came from says nothing of where the new one is.
    if (again.spans.count("target")) again.spans.erase("location");
    for (const auto& [role, phrases] : steps[s].spans) again.spans[role] = phrases;
    again.line = steps[s].line;
    again.word = steps[s].word;
    again.inferred = false;
    again.corrects = steps[s].corrects;
    again.rewords.reset();
    steps[s] = std::move(again);
  }
  return steps;
}

}  // namespace llmbt::parser
