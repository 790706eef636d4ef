// The passes of keyword parsing that read clauses of a line: clauses without a verb ("then
// back to the kitchen", "the cup -> the desk") and verbs no action means. Private to the parser
// module; declared in keyword_steps.hpp.
#include <algorithm>
#include <cctype>
#include <optional>

#include "../common/text.hpp"
#include "keyword_steps.hpp"
#include "llmbt/map/grounding.hpp"
#include "llmbt/parser/wordpiece.hpp"

namespace llmbt::parser {

std::size_t after_marker(const LabeledText& text, std::size_t first, std::size_t end) {
  const auto& words = text.words;
  std::size_t verb = first;
  while (verb < end && !starts_with_letter(words[verb])) ++verb;
  // "Step 2 —", "Task 3:": a word, a number and punctuation are a marker too.
  if (verb + 3 < end && std::isdigit(static_cast<unsigned char>(words[verb + 1][0])) &&
      !starts_with_letter(words[verb + 2]) &&
      !std::isdigit(static_cast<unsigned char>(words[verb + 2][0]))) {
    verb += 3;
    while (verb < end && !starts_with_letter(words[verb])) ++verb;
  }
  return verb;
}

namespace {

// Whether the clause's words from `from` (up to a clause's end) name one thing of the map:
// "it" right after the verb, the words after it up to some point ("Push the brown box aside"),
// or those after a relation word or "to" in it ("Write the label on the green test tube with
// it", "Hang the bag next to bed 1").
bool clause_names_something(const LabeledText& text, std::size_t from, std::size_t end,
                            const map::SemanticMap& map, const KeywordSpec& spec) {
  const auto& words = text.words;
  bool label = false;  // "**Note:** ...": a label, not a verb
  while (from < end && (!has_alnum(words[from]) || spec.particles.count(text.lower(from)) ||
                        spec.words.relations.count(text.lower(from))))
    label = (words[from++] == ":") || label;
  if (label || from >= end) return false;
  if (is_pronoun(text.lower(from), spec)) return true;
  for (std::size_t i = from; i < end; ++i) {
    // "File the edges of the circuit board", "Print a label for the bag": a name may also
    // follow "of" or "for".
    const std::string before = i > from ? text.lower(i - 1) : "";
    if (i > from && !spec.words.relations.count(before) && before != "to" && before != "of" &&
        before != "for")
      continue;
    std::string run;
    for (std::size_t j = i; j < end && has_alnum(words[j]); ++j) {  // "parcel locker 2"
      run += " " + words[j];
      if (map::ground(map, run, spec.words).size() == 1) return true;
    }
  }
  return false;
}

// The number of words of the arrow of the spec that word `g` ends ("-" ">" for "->", "goes
// to"), or 0.
std::size_t arrow_ends_at(const LabeledText& text, std::size_t g, const KeywordSpec& spec) {
  std::string mark;
  for (std::size_t n = 0; n < 3 && n <= g && !has_alnum(text.words[g - n]); ++n) {
    mark = text.words[g - n] + mark;
    if (std::find(spec.arrows.begin(), spec.arrows.end(), mark) != spec.arrows.end()) return n + 1;
  }
  for (const std::string& arrow : spec.arrows) {
    const auto words = basic_tokenize(arrow);
    if (words.empty() || words.size() > g + 1 || !has_alnum(words.front())) continue;
    std::size_t n = 0;
    while (n < words.size() && text.lower(g + 1 - words.size() + n) == words[n]) ++n;
    if (n == words.size()) return n;
  }
  return 0;
}

// Where the clauses of a line begin: after its marker, and after each clause joiner (";",
// "&", "->", "then", "and") that follows an action word of its sentence ("pick up the cup -> turn
// it upside down", "bring it here & wash it"). The second of each pair tells whether the clause
// opens the line.
std::vector<std::pair<std::size_t, bool>> clause_starts(const LabeledText& text,
                                                        const std::vector<Label>& labels,
                                                        std::size_t first, std::size_t end,
                                                        const KeywordSpec& spec) {
  std::vector<std::pair<std::size_t, bool>> out{{after_marker(text, first, end), true}};
  int acting = -1;  // the sentence of the last action word
  for (std::size_t i = out.front().first; i + 1 < end; ++i) {
    if (labels[i] == Label::BAction) acting = text.sentences[i];
    const std::string w = text.lower(i);
    // "1. open the cupboard. 2. light the burner.": an inline item opens as a line's does.
    if (spec.sentence_ends.count(w) && i + 3 < end && is_number(text.words[i + 1]) &&
        text.words[i + 2] == "." && starts_with_letter(text.words[i + 3])) {
      out.emplace_back(i + 3, true);
      continue;
    }
    // "[item_23] soldering iron -> turn it on": after an arrow, with or without a verb before.
    if ((acting != text.sentences[i] && arrow_ends_at(text, i, spec) == 0) ||
        !spec.clause_joiners.count(w))
      continue;
    std::size_t next = i + 1;
    if (spec.step_joiners.count(text.lower(next)) && next + 1 < end) ++next;  // "and then"
    if (starts_with_letter(text.words[next])) out.emplace_back(next, false);
  }
  return out;
}

// The clause starting at `verb` ends at the next clause joiner, sentence end or line end.
std::size_t clause_end(const LabeledText& text, std::size_t verb, std::size_t end,
                       const KeywordSpec& spec) {
  std::size_t i = verb + 1;
  while (i < end && text.sentences[i] == text.sentences[verb] &&
         !spec.clause_joiners.count(text.lower(i)))
    ++i;
  return i;
}

}  // namespace

std::vector<Keyword> elliptic_moves(std::vector<Keyword> keywords, const LabeledText& text,
                                    const std::vector<Label>& labels, const map::SemanticMap& map,
                                    const KeywordSpec& spec) {
  if (spec.elliptic_verb.empty() || text.lines.empty()) return keywords;
  std::vector<Keyword> added;
  for (std::size_t first = 0; first < text.words.size();) {
    std::size_t end = first;
    while (end < text.words.size() && text.line_of(end) == text.line_of(first)) ++end;
    for (auto [start, opens_line] : clause_starts(text, labels, first, end, spec)) {
      std::size_t to = start;
      while (to < end &&
             (spec.step_joiners.count(text.lower(to)) || spec.particles.count(text.lower(to))))
        ++to;
      if (to >= end || !spec.elliptic_before.count(text.lower(to))) continue;
      const std::size_t stop = clause_end(text, to, end, spec);
      std::string place;
      for (std::size_t i = to + 1; i < stop; ++i)
        if (has_alnum(text.words[i])) place += (place.empty() ? "" : " ") + text.words[i];
      const auto ids = map::ground(map, place, spec.words);
      const bool acts = std::any_of(labels.begin() + static_cast<long>(start),
                                    labels.begin() + static_cast<long>(stop),
                                    [](Label l) { return l == Label::BAction; });
      if (ids.size() != 1 || map.find_object(ids.front()) || acts) continue;
      std::erase_if(keywords, [&](const Keyword& k) { return k.word > to && k.word < stop; });
      added.push_back({spec.elliptic_verb, "Action", text.line_of(to), to, true});
      added.push_back({place, "Location", text.line_of(to), to + 1, false});
    }
    first = end;
  }
  keywords.insert(keywords.end(), added.begin(), added.end());
  std::stable_sort(keywords.begin(), keywords.end(),
                   [](const Keyword& a, const Keyword& b) { return a.word < b.word; });
  return keywords;
}

namespace {

// Whether the arrow ending at `g` is made of words ("the blue block goes to ..."): it follows
// the thing itself, never an action ("go to the kitchen").
bool word_arrow_at(const LabeledText& text, std::size_t g) { return has_alnum(text.words[g]); }

// The keywords with a step of the arrow verb put in at arrow `g`, to the place after it, or
// nullopt when no place alone follows the arrow.
std::optional<std::vector<Keyword>> arrow_step(std::vector<Keyword> keywords, std::size_t g,
                                               std::size_t stop, std::size_t clause,
                                               const LabeledText& text, const map::SemanticMap& map,
                                               const KeywordSpec& spec) {
  // The place: the most words after the arrow that name one place ("take jeans -> drying
  // rack too", "-> mat position 4" with "done!" wrapped onto its line), misspelt or not.
  const std::set<std::string> known = map_words(map);
  std::string place;
  std::vector<std::string> ids;
  for (std::size_t to = stop; to > g + 1 && ids.size() != 1; --to) {
    place.clear();
    for (std::size_t i = g + 1; i < to; ++i)
      if (has_alnum(text.words[i])) place += (place.empty() ? "" : " ") + text.words[i];
    ids = map::ground(map, place, spec.words);
    if (ids.empty()) ids = map::ground(map, respelt(place, known), spec.words);
    if (ids.size() == 1) stop = to;
  }
  auto in = [&](std::size_t from, std::size_t to) {
    return [=](const Keyword& k) { return k.word >= from && k.word < to; };
  };
  auto is_action = [](const Keyword& k) { return k.role == "Action"; };
  // "the blue block goes to position 1": the arrow's own words are no action.
  const std::size_t arrow = g + 1 - arrow_ends_at(text, g, spec);
  const bool words = word_arrow_at(text, g);
  if (words) std::erase_if(keywords, [&](const Keyword& k) { return in(arrow, g + 1)(k); });
  const auto before = std::find_if(keywords.begin(), keywords.end(), in(clause, g));
  if (ids.size() != 1 || map.find_object(ids.front()) ||
      std::any_of(keywords.begin(), keywords.end(),
                  [&](const Keyword& k) { return in(g, stop)(k) && is_action(k); }))
    return std::nullopt;
  // The verb opens the clause when no action stands before the arrow: "red notebook -> ...".
  const bool acted = std::any_of(keywords.begin(), keywords.end(), [&](const Keyword& k) {
    return in(clause, g)(k) && is_action(k);
  });
  std::optional<Keyword> thing;  // the target of a clause without a verb
  if (!acted && before != keywords.end() && before->role == "Target") thing = *before;
  if (!acted && before == keywords.end()) {  // the tagger left it bare: "red notebook -> ..."
    const std::size_t first = after_marker(text, clause, g);
    std::string name;
    for (std::size_t i = first; i < g; ++i)
      if (has_alnum(text.words[i])) name += (name.empty() ? "" : " ") + text.words[i];
    const auto objects = map::ground(map, name, spec.words);
    if (objects.size() == 1 && map.find_object(objects.front()))
      thing = Keyword{name, "Target", text.line_of(first), first, false};
    if (thing) keywords.push_back(*thing);
  }
  // "both drinks on the table now, go to the desk": a relation or a mark between the thing
  // and a word arrow makes it no arrow ("the blue blok goes to": a misspelt word may stand).
  bool next_to_thing = thing.has_value();
  for (std::size_t i = thing ? thing->word + word_count(thing->text) : arrow; i < arrow; ++i)
    if (!starts_with_letter(text.words[i]) || spec.words.relations.count(text.lower(i)))
      next_to_thing = false;
  // "grab the pipette, it goes on the left tray": "it" right before a word arrow is what goes,
  // whatever acted before it.
  const auto pronoun = std::find_if(keywords.begin(), keywords.end(), [&](const Keyword& k) {
    return k.role == "Target" && k.word + word_count(k.text) == arrow &&
           is_pronoun(detail::lower(k.text), spec);
  });
  if (words && acted && pronoun != keywords.end()) {
    std::erase_if(keywords, in(g + 1, stop));
    keywords.push_back({spec.arrow_verb, "Action", text.line_of(g), pronoun->word, true});
    keywords.push_back({place, "Destination", text.line_of(g), g + 1, false});
    return keywords;
  }
  if ((!acted && !thing) || (words && (acted || !next_to_thing))) return std::nullopt;
  // "move object_5 -> position_23": a verb before the arrow that places things and names no
  // place yet takes the place itself.
  const auto last_action = std::find_if(keywords.rbegin(), keywords.rend(), [&](const Keyword& k) {
    return in(clause, g)(k) && is_action(k);
  });
  const bool placing =
      last_action != keywords.rend() && verb_uses(last_action->text, "destination", spec) &&
      std::none_of(keywords.begin(), keywords.end(), [&](const Keyword& k) {
        return in(last_action->word, g)(k) && (k.role == "Destination" || k.role == "Location");
      });
  const std::size_t verb = acted ? g : thing->word;
  std::erase_if(keywords, in(g + 1, stop));
  if (!placing) keywords.push_back({spec.arrow_verb, "Action", text.line_of(g), verb, true});
  keywords.push_back({place, "Destination", text.line_of(g), g + 1, false});
  return keywords;
}

}  // namespace

std::vector<Keyword> arrow_places(std::vector<Keyword> keywords, const LabeledText& text,
                                  const map::SemanticMap& map, const KeywordSpec& spec) {
  if (spec.arrow_verb.empty()) return keywords;
  std::size_t clause = 0;  // where the clause before the arrow begins
  for (std::size_t g = 0; g < text.words.size(); ++g) {
    if (g > 0 && text.line_of(g) != text.line_of(g - 1)) clause = g;
    if (!arrow_ends_at(text, g, spec)) continue;
    std::size_t stop = g + 1;
    while (stop < text.words.size() && text.sentences[stop] == text.sentences[g] &&
           !spec.clause_joiners.count(text.lower(stop)) && !arrow_ends_at(text, stop, spec))
      ++stop;
    if (auto with = arrow_step(keywords, g, stop, clause, text, map, spec)) keywords = *with;
    clause = g + 1;
  }
  // An action put in before a target at the same word comes first.
  std::stable_sort(keywords.begin(), keywords.end(), [](const Keyword& a, const Keyword& b) {
    return a.word != b.word ? a.word < b.word : a.role == "Action" && b.role != "Action";
  });
  return keywords;
}

namespace {

// A clause that may open with an unknown verb: its first word, where it stops, whether it
// opens its line and whether a step joiner stood before the word ("3. Then sweep ...").
struct Clause {
  std::size_t verb = 0, stop = 0;
  bool opens_line = false, joined = false;
};

// "4. Sort the blocks by color": after a word nothing knows opening an item, a name the
// tagger found counts, in any form (not in a table's header row, "| Step | Object |").
bool tagged_name_in(const LabeledText& text, const std::vector<Label>& labels, const Clause& c,
                    const KeywordSpec& spec) {
  auto words = [&](std::size_t from) { return text.words.begin() + static_cast<long>(from); };
  return c.verb + 1 < c.stop && text.words[c.verb + 1] != ":" &&
         !spec.list_words.count(text.lower(c.verb)) &&
         std::none_of(words(c.verb), words(c.stop),
                      [&](const auto& x) { return spec.cell_ends.count(x) > 0; }) &&
         std::any_of(labels.begin() + static_cast<long>(c.verb) + 1,
                     labels.begin() + static_cast<long>(std::min(c.stop, labels.size())),
                     [](Label l) { return l != Label::O && l != Label::BAction; });
}

// "5. Turn on the toaster.": a thing named with an article after the verb (and its particle).
bool article_after(const LabeledText& text, const Clause& c, const KeywordSpec& spec) {
  std::size_t object = c.verb + 1;
  while (object < c.stop && (spec.particles.count(text.lower(object)) ||
                             spec.words.relations.count(text.lower(object))))
    ++object;
  return object + 1 < c.stop && spec.words.ignored.count(text.lower(object)) &&
         starts_with_letter(text.words[object + 1]);
}

// Whether the clause opens with a verb the spec does not know, acting on something.
bool opens_with_unknown_verb(const LabeledText& text, const std::vector<Label>& labels,
                             const Clause& c, const std::set<std::string>& known,
                             const map::SemanticMap& map, const KeywordSpec& spec) {
  const std::string w = text.lower(c.verb);
  const bool capital = std::isupper(static_cast<unsigned char>(text.words[c.verb][0])) != 0;
  if (std::any_of(labels.begin() + static_cast<long>(c.verb),
                  labels.begin() + static_cast<long>(c.stop),
                  [](Label l) { return l == Label::BAction; }) ||
      !starts_with_letter(text.words[c.verb]) || spec.words.ignored.count(w) ||
      is_action_word(text.words[c.verb], spec) || spec.particles.count(w) ||
      spec.subjects.count(w) || is_pronoun(w, spec) || spec.ordinals.count(w) ||
      spec.words.relations.count(w))
    return false;
  // "- needed to write on the box": a verb's inflection opening a note is no imperative.
  constexpr std::size_t kShortestInflection = 6;  // "needed", "placing"; not "feed", "bring"
  if (c.opens_line && !capital && w.size() >= kShortestInflection &&
      std::any_of(spec.participles.begin(), spec.participles.end(),
                  [&](const auto& ending) { return w.ends_with(ending); }))
    return false;
  // "- currently on position 1 of layer 1": an adverb and where the thing is, no verb.
  constexpr std::size_t kShortestAdverb = 5;
  if (w.size() >= kShortestAdverb && w.ends_with("ly") && c.verb + 1 < c.stop &&
      spec.words.relations.count(text.lower(c.verb + 1)))
    return false;
  // Only a word that is nothing else the spec or the map knows is a verb, or one that opens
  // a list item in capitals ("4. Close the fridge"), or a name of the map opening an item
  // with an article after it ("3. stamp the registered letter").
  const bool bare = !known.count(w) && !spec.never_verbs.count(w);
  if (!bare &&
      !(c.opens_line && (c.joined || capital || spec.words.ignored.count(text.lower(c.verb + 1)))))
    return false;
  // "- **Nurse station**": a name of the map, not a verb and what it acts on.
  std::string words;
  for (std::size_t i = c.verb; i < c.stop; ++i)
    if (has_alnum(text.words[i])) words += " " + text.words[i];
  if (is_exact_name(map, words)) return false;
  // "- Everything is in place": a state told ("Tell the user that the juice is ready" tells
  // none: the state is the subordinate clause's).
  // ('Say "Your cookie is on the desk"': what stands in quotes is said, too).
  // "4) tell the user the blocks are sorted": a list item of saying is an action outside the
  // robot's, whatever it names.
  const bool says = spec.saying_verbs.count(w) > 0;
  if (says && c.opens_line && bare) return true;
  for (std::size_t i = c.verb; !says && i < c.stop && !spec.subordinators.count(text.lower(i)) &&
                               !spec.complements.count(text.lower(i)) && text.words[i] != "\"";
       ++i)
    if (spec.states.count(text.words[i])) return false;
  const bool item = bare && c.opens_line;
  return (item && tagged_name_in(text, labels, c, spec)) ||
         (item && capital && article_after(text, c, spec)) ||
         clause_names_something(text, c.verb + 1, c.stop, map, spec);
}

}  // namespace

std::vector<std::string> unknown_imperatives(const LabeledText& text,
                                             const std::vector<Label>& labels,
                                             const map::SemanticMap& map, const KeywordSpec& spec) {
  std::vector<std::string> errors;
  const std::set<std::string> known = map_words(map);
  for (std::size_t first = 0; first < text.words.size() && !text.lines.empty();) {
    std::size_t end = first;
    while (end < text.words.size() && text.line_of(end) == text.line_of(first)) ++end;
    const bool marked = after_marker(text, first, end) > first;  // "4 .", "-", "(b)" before it
    // "### 1. Water for the desk": a header is no list item.
    if (text.heading[first]) {
      first = end;
      continue;
    }
    for (auto [verb, opens_line] : clause_starts(text, labels, first, end, spec)) {
      if (opens_line && !marked) continue;  // a line of prose, not a list item
      // "3. Then sweep the bench": a joiner opening the item leaves the verb in lower case.
      // ... as does an adverb that opens no clause of its own ("2. now stack the ball ...").
      const bool joined = verb + 2 < end && (spec.step_joiners.count(text.lower(verb)) ||
                                             spec.never_verbs.count(text.lower(verb)));
      if (joined) ++verb;
      if (verb + 1 >= end) continue;
      const Clause c{verb, clause_end(text, verb, end, spec), opens_line, joined};
      if (opens_with_unknown_verb(text, labels, c, known, map, spec))
        errors.push_back("line " + std::to_string(text.line_of(first)) + " (" + text.lower(verb) +
                         "): unknown action '" + text.lower(verb) + "'");
    }
    first = end;
  }
  return errors;
}

}  // namespace llmbt::parser
