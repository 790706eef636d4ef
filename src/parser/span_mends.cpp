// Label mends over spans and list items: names widened to the map's, spots between two names,
// nouns after articles, subordinate clauses, the verbs and corrections of list items. The
// passes that fix single labels are in label_mends.cpp, which runs them all (mend_labels).
#include <algorithm>
#include <cctype>

#include "../common/text.hpp"
#include "keyword_steps.hpp"
#include "label_mends.hpp"
#include "llmbt/map/grounding.hpp"
#include "llmbt/parser/wordpiece.hpp"

namespace llmbt::parser::mends {

// The widest phrase around a span [first, end) that names the map more exactly than the span
// alone: "pantry / shelf" (O B), "white / cup" (B O), "kitchen / counter" (B B), "bread / bin"
// (B O). Words taken in are the map's words, untagged or of another name span, in the span's
// sentence. {first, end} when none does.
std::pair<std::size_t, std::size_t> widened(const LabeledText& text,
                                            const std::vector<Label>& labels, std::size_t first,
                                            std::size_t end, const map::SemanticMap& map,
                                            const std::set<std::string>& known,
                                            const KeywordSpec& spec) {
  constexpr std::size_t kWiden = 3;  // words taken in on either side
  auto can_take = [&](std::size_t i) {
    const std::string w = text.lower(i);
    // "shelf / A", "shelf_a": a letter the map names things by is no article.
    const bool letter = text.words[i].size() == 1;
    return i < labels.size() && labels[i] != Label::BAction &&
           text.sentences[i] == text.sentences[first] && known.count(w) &&
           (letter || !spec.words.ignored.count(w)) && !spec.words.relations.count(w) &&
           w != "of" && !is_pronoun(w, spec);
  };
  std::size_t before = 0, after = 0;
  while (before < kWiden && first > before && can_take(first - before - 1)) ++before;
  while (after < kWiden && end + after < text.words.size() && can_take(end + after)) ++after;
  // "the last slot of rack / A": an ordinal's place is named by the words after it.
  auto fitting = [&](std::size_t from, std::size_t to) {
    if (from < to &&
        (spec.ordinals.count(text.lower(from)) || spec.extremes.count(text.lower(from))))
      ++from;
    return map::ground(map, words_between(text, from, to), spec.words).size();
  };
  const std::size_t alone = fitting(first, end);
  std::pair<std::size_t, std::size_t> best{first, end};
  std::size_t fewest = alone == 0 ? SIZE_MAX : alone;
  // "position of the pickup / counter": a phrase ends where a name of the map ends, of a
  // place for a place's span ("position of the beaker / tray", though "beaker" ends a thing's).
  const bool place = labels[first] != Label::BTarget && labels[first] != Label::ITarget;
  std::set<std::string> last_words;
  for (const auto& l : map.locations)
    if (const auto w = basic_tokenize(l.name); !w.empty() && place) last_words.insert(w.back());
  for (const auto& o : map.objects)
    if (const auto w = basic_tokenize(o.name); !w.empty() && !place) last_words.insert(w.back());
  auto ends_a_name = [&](std::size_t to) { return last_words.count(text.lower(to - 1)) > 0; };
  for (std::size_t b = 0; b <= before; ++b)
    for (std::size_t a = 0; a <= after; ++a) {
      if (a == 0 && b == 0) continue;
      const std::string phrase = words_between(text, first - b, end + a);
      const std::size_t fits = fitting(first - b, end + a);
      if (fits == 0) continue;
      const bool ends_now = ends_a_name(end + a) && !ends_a_name(best.second);
      // "potting / bench slot 4": taking in a span the tagger split off explains its words.
      bool takes_span = false;
      for (std::size_t j = first - b; j < end + a; ++j)
        takes_span = takes_span || ((j < first || j >= end) && is_name_label(labels[j]));
      if (fits < fewest ||
          (fits == fewest && (is_exact_name(map, phrase) || ends_now || takes_span))) {
        best = {first - b, end + a};
        fewest = fits;
      }
    }
  return best;
}

// "the blue / bottle" where no bottle is blue: the thing's words right after a span of colors
// say what the color is of, so the map is seen to lack it ("nothing called 'blue bottle'")
// instead of the color alone finding the blue cup. The end of the span so taken in.
std::size_t thing_after_colors(const LabeledText& text, const std::vector<Label>& labels,
                               std::size_t first, std::size_t end, const map::SemanticMap& map,
                               const KeywordSpec& spec) {
  std::set<std::string> colors;
  for (const auto& o : map.objects)
    for (auto& w : basic_tokenize(o.color)) colors.insert(std::move(w));
  for (std::size_t i = first; i < end; ++i)
    if (!colors.count(text.lower(i))) return end;
  const std::set<std::string> naming = naming_words(map);
  std::size_t to = end;
  while (to < labels.size() && to < text.words.size() && to - end < 3 && labels[to] == Label::O &&
         text.sentences[to] == text.sentences[first] && naming.count(text.lower(to)) &&
         !spec.words.relations.count(text.lower(to)) && !spec.words.ignored.count(text.lower(to)) &&
         !is_action_word(text.words[to], spec))
    ++to;
  return to;
}

void widen_to_map_names(const LabeledText& text, const map::SemanticMap& map,
                        const KeywordSpec& spec, std::vector<Label>& labels) {
  const std::set<std::string> known = map_words(map);
  for (std::size_t i = 0; i < labels.size() && i < text.words.size();) {
    if (!is_name_label(labels[i])) {
      ++i;
      continue;
    }
    const Label begin = labels[i] == Label::ITarget        ? Label::BTarget
                        : labels[i] == Label::IDestination ? Label::BDestination
                        : labels[i] == Label::ILocation    ? Label::BLocation
                                                           : labels[i];
    std::size_t end = i + 1;
    while (end < labels.size() && labels[end] == inside(begin) &&
           text.sentences[end] == text.sentences[i])
      ++end;
    auto [from, to] = widened(text, labels, i, end, map, known, spec);
    if (from == i && to == end) to = thing_after_colors(text, labels, i, end, map, spec);
    for (std::size_t j = from; j < to; ++j) labels[j] = j == from ? begin : inside(begin);
    i = std::max(to, end);
  }
}

// "the walk/B-Target - in fridge/B-Location": a name the tagger began, whose words with the
// ones after it (a hyphen between words too) are exactly a name of the map, is that one name.
void names_across_spans(const LabeledText& text, const map::SemanticMap& map,
                        const std::set<std::string>& known, std::vector<Label>& labels) {
  for (std::size_t i = 0; i < labels.size() && i < text.words.size(); ++i) {
    if (labels[i] != Label::BTarget && labels[i] != Label::BDestination &&
        labels[i] != Label::BLocation)
      continue;
    auto same = [&](std::size_t j) {
      return j < text.words.size() && j < labels.size() && text.sentences[j] == text.sentences[i] &&
             labels[j] != Label::BAction && (known.count(text.lower(j)) || text.words[j] == "-");
    };
    std::size_t best = i;
    for (std::size_t to = i + 2; to - i <= kLongestName && same(to - 1); ++to)
      if (is_exact_name(map, words_between(text, i, to))) best = to;
    bool split = false;  // the tagger's labels are not already this one span
    for (std::size_t j = i + 1; j < best; ++j) split = split || labels[j] != inside(labels[i]);
    if (best == i || !split) continue;
    const auto ids = map::ground(map, words_between(text, i, best), {});
    const Label begin = !ids.empty() && map.find_object(ids.front()) ? Label::BTarget
                        : labels[i] == Label::BLocation              ? Label::BLocation
                                                                     : Label::BDestination;
    for (std::size_t j = i; j < best; ++j) labels[j] = j == i ? begin : inside(begin);
    i = best - 1;
  }
}

// "Go to the book / return / bin" with "return" tagged as the verb it also is: an action word
// inside words that are, together, exactly a name of the map is part of that name.
void verbs_inside_names(const LabeledText& text, const map::SemanticMap& map,
                        const std::set<std::string>& known, std::vector<Label>& labels) {
  for (std::size_t i = 0; i < labels.size() && i < text.words.size(); ++i) {
    if (labels[i] != Label::BAction || !known.count(text.lower(i))) continue;
    auto same = [&](std::size_t j) {
      return j < text.words.size() && text.sentences[j] == text.sentences[i] &&
             known.count(text.lower(j));
    };
    std::size_t best_from = i, best_to = i;
    for (std::size_t from = i; from + kLongestName > i && same(from); --from) {
      for (std::size_t to = i + 1; to - from <= kLongestName && same(to - 1); ++to)
        if (to - from >= 2 && to - from > best_to - best_from &&
            is_exact_name(map, words_between(text, from, to))) {
          best_from = from;
          best_to = to;
        }
      if (from == 0) break;
    }
    if (best_to == best_from) continue;
    const auto ids = map::ground(map, words_between(text, best_from, best_to), {});
    const Label begin =
        !ids.empty() && map.find_object(ids.front()) ? Label::BTarget : Label::BDestination;
    for (std::size_t j = best_from; j < best_to; ++j)
      labels[j] = j == best_from ? begin : inside(begin);
    i = best_to - 1;
  }
}

// The number of words of the first of `phrases` ("next to") that stands at word `i`, or 0.
std::size_t words_of_phrase_at(const LabeledText& text, std::size_t i,
                               const std::vector<std::string>& phrases) {
  for (const std::string& phrase : phrases) {
    const auto words = basic_tokenize(phrase);
    std::size_t n = 0;
    while (n < words.size() && i + n < text.words.size() && text.lower(i + n) == words[n]) ++n;
    if (!words.empty() && n == words.size()) return n;
  }
  return 0;
}

// "drop it in the free spot / between / the yellow block / and / the red block on layer 1",
// "set it down in the free spot next to / the box of cookies": a spot word before "between"
// (with two things after it) or a `beside` phrase (with one) in a step's sentence is one
// destination (the reader finds the spot).
void spots_between(const LabeledText& text, const map::SemanticMap& map, const KeywordSpec& spec,
                   std::vector<Label>& labels) {
  const std::set<std::string> known = map_words(map);
  std::set<std::string> spots = spec.spot_words;
  for (const auto& l : map.locations)
    for (auto& w : basic_tokenize(l.name)) spots.insert(std::move(w));
  constexpr std::size_t kAdjectives = 2;  // "the empty / free slot"
  int acting = -1;                        // the sentence of the last action word
  for (std::size_t b = 1; b + 1 < text.words.size() && b < labels.size(); ++b) {
    if (labels[b - 1] == Label::BAction) acting = text.sentences[b - 1];
    const std::size_t next_to = words_of_phrase_at(text, b, spec.beside);
    const std::size_t beside = std::max({next_to, words_of_phrase_at(text, b, spec.above),
                                         words_of_phrase_at(text, b, spec.below)});
    std::size_t spot = b - 1;  // "the spot right above": the spot word before its adverbs
    while (spot > 0 && spec.spot_adverbs.count(text.lower(spot))) --spot;
    // "pick up the drink between the water and the milk": a thing named by the things beside
    // it is one target ("hold the ball above the table" says where to hold it).
    const bool thing = (labels[spot] == Label::BTarget || labels[spot] == Label::ITarget) &&
                       !spots.count(text.lower(spot)) &&
                       (next_to > 0 || text.lower(b) == "between");
    if ((text.lower(b) != "between" && beside == 0) || acting != text.sentences[b] ||
        (!spots.count(text.lower(spot)) && !thing))
      continue;
    std::size_t start = spot;
    while (start > 0 && spot - start < kAdjectives && text.sentences[start - 1] == acting &&
           starts_with_letter(text.words[start - 1]) && labels[start - 1] != Label::BAction &&
           !spec.words.relations.count(text.lower(start - 1)) &&
           !spec.words.ignored.count(text.lower(start - 1)) &&
           !is_pronoun(text.lower(start - 1), spec))
      --start;
    // The second thing ends where the words stop naming: a word that is no name or map word,
    // no "of", relation or determiner before one.
    std::size_t end = b + std::max<std::size_t>(beside, 1);
    bool second = beside > 0;  // one thing after "next to", two after "between"
    bool named = false;        // "the spot right above that one" names nothing after it
    for (; end < text.words.size() && text.sentences[end] == acting; ++end) {
      const std::string w = text.lower(end);
      if (w == "and" && !second) {
        second = true;
        continue;
      }
      if (!is_name_label(labels[end]) && !known.count(w) && !spec.words.ignored.count(w) &&
          !spec.words.relations.count(w) && w != "of" && !is_number(w))
        break;
      named = named || is_name_label(labels[end]) || known.count(w);
    }
    if (!second || !named) continue;
    const Label begin = thing ? Label::BTarget : Label::BDestination;
    for (std::size_t i = start; i < end; ++i) labels[i] = i == start ? begin : inside(begin);
    b = end;
  }
}

// "turn it to the coldest setting": a word the map does not know tagged as an action right
// after an article, or after an article and one untagged word that is no verb, is a noun.
// So is a map word after an ordinal ("first position").
void nouns_after_articles(const LabeledText& text, const std::set<std::string>& known,
                          const KeywordSpec& spec, std::vector<Label>& labels) {
  // Not one opening its line: "[a] Go back to the fridge", "a) Pick up ..." are markers.
  auto article = [&](std::size_t i) {
    std::size_t first = i;
    while (first > 0 && text.line_of(first - 1) == text.line_of(i) &&
           !starts_with_letter(text.words[first - 1]))
      --first;
    const bool opens_line = first == 0 || text.line_of(first - 1) != text.line_of(i);
    return spec.articles.count(text.lower(i)) && !opens_line &&
           text.sentences[i] == text.sentences[i + 1];
  };
  for (std::size_t i = 1; i < labels.size() && i < text.words.size(); ++i) {
    // An ordinal begins a name (ordinals_tagged_as_actions): "the second slot".
    if (labels[i] != Label::BAction || known.count(text.lower(i)) ||
        spec.ordinals.count(text.lower(i)) || spec.extremes.count(text.lower(i)))
      continue;
    // "grab the milk an put it on ...": a verb before "it" or an article acts, a typo before it.
    if (i + 1 < text.words.size() &&
        (is_pronoun(text.lower(i + 1), spec) || spec.articles.count(text.lower(i + 1))))
      continue;
    const bool after_one = article(i - 1);
    const bool after_two = i > 1 && article(i - 2) && labels[i - 1] == Label::O &&
                           starts_with_letter(text.words[i - 1]) &&
                           !is_action_word(text.words[i - 1], spec);
    if (after_one || after_two) labels[i] = Label::O;
  }
  // "on the top layer, first position": a map word tagged as an action after an ordinal is a
  // place's name, the ordinal its first word.
  for (std::size_t i = 1; i < labels.size() && i < text.words.size(); ++i)
    if (labels[i] == Label::BAction && known.count(text.lower(i)) && labels[i - 1] == Label::O &&
        text.sentences[i - 1] == text.sentences[i] &&
        (spec.ordinals.count(text.lower(i - 1)) || spec.extremes.count(text.lower(i - 1)))) {
      labels[i - 1] = Label::BDestination;
      labels[i] = Label::IDestination;
    }
}

// "Wait until the user takes the milk", "hold it until told otherwise": after a subordinator,
// to the end of its clause, no word acts, unless a modal says it asks ("so the arm can grab").
void subordinate_clauses(const LabeledText& text, const KeywordSpec& spec,
                         std::vector<Label>& labels) {
  for (std::size_t i = 0; i < text.words.size() && i < labels.size(); ++i) {
    // Not "So, pick up the cup" (opening the sentence) nor "ok so first pick ...": inside the
    // sentence, before the subject of its own clause ("so it faces", "until the user").
    std::size_t opening = i;
    while (opening > 0 && text.sentences[opening - 1] == text.sentences[i]) --opening;
    while (opening < i && !starts_with_letter(text.words[opening])) ++opening;
    const std::string next = i + 1 < text.words.size() ? text.lower(i + 1) : "";
    if (!spec.subordinators.count(text.lower(i)) || opening == i ||
        !(spec.subjects.count(next) || spec.words.ignored.count(next)))
      continue;
    auto in_clause = [&](std::size_t j) {
      return j < labels.size() && text.sentences[j] == text.sentences[i] &&
             !spec.clause_joiners.count(text.lower(j));
    };
    std::size_t j = i + 1;
    bool asks = false;
    for (; in_clause(j); ++j) asks = asks || spec.modals.count(text.lower(j));
    for (std::size_t k = i + 1; !asks && k < j; ++k)
      if (labels[k] == Label::BAction) labels[k] = Label::O;
    i = j - 1;
  }
}

// "2. Do the same with the candy.", "... then same for object 4": a `repeats` phrase opening a
// clause stands for the step before it; its last word is labeled the action (repeat_steps
// reads it), so that the names after it are read too.
void repeat_openings(const LabeledText& text, std::vector<Label>& labels,
                     std::vector<bool>& inferred, const KeywordSpec& spec) {
  for (std::size_t i = 0; i < text.words.size() && i < labels.size(); ++i) {
    std::size_t before = i;
    while (before > 0 && text.line_of(before - 1) == text.line_of(i) &&
           !starts_with_letter(text.words[before - 1]) &&
           !spec.sentence_ends.count(text.words[before - 1]) &&
           !spec.clause_joiners.count(text.words[before - 1]))
      --before;
    std::size_t line = i, line_end = i;  // "step 3: same with the pepper grinder"
    while (line > 0 && text.line_of(line - 1) == text.line_of(i)) --line;
    while (line_end < text.words.size() && text.line_of(line_end) == text.line_of(i)) ++line_end;
    const bool opens = after_marker(text, line, line_end) == i || before == 0 ||
                       text.line_of(before - 1) != text.line_of(i) ||
                       spec.sentence_ends.count(text.words[before - 1]) ||
                       spec.clause_joiners.count(text.lower(before - 1)) ||
                       spec.step_joiners.count(text.lower(before - 1));
    const std::size_t n = opens ? words_of_phrase_at(text, i, spec.repeats) : 0;
    if (n == 0 || i + n > labels.size()) continue;
    // "Same for the blue ball: take it ... and put it ...": steps of its own clause say what
    // is done; the thing named is what their "it" means.
    bool acted = false;
    for (std::size_t j = i + n; j < labels.size() && text.sentences[j] == text.sentences[i] &&
                                !spec.clause_joiners.count(text.lower(j));
         ++j)
      acted = acted || labels[j] == Label::BAction;
    if (acted) continue;
    for (std::size_t j = i; j < i + n; ++j) labels[j] = Label::O;
    labels[i + n - 1] = Label::BAction;
    inferred[i + n - 1] = true;
    i += n - 1;
  }
}

// The action words the tagger missed: where a name on a line has no action before it (since
// the line's start or a step joiner), the nearest action word of the spec before it on that
// line is one ("Step two: fetch the candy" with only "candy" tagged, "go to the table and hand
// it over"). Names with no action word before them stay what they
// were: part of an explanation.
std::vector<bool> missed_actions(const LabeledText& text, const std::vector<Label>& labels,
                                 const std::vector<bool>& names, const KeywordSpec& spec) {
  std::vector<bool> missed(text.words.size(), false);
  bool action_on_line = false;  // since the line's start or a step joiner ("and", ",")
  for (std::size_t i = 0; i < text.words.size() && i < labels.size(); ++i) {
    if (i > 0 && (text.line_of(i) != text.line_of(i - 1) || spec.step_joiners.count(text.lower(i))))
      action_on_line = false;
    if (labels[i] == Label::BAction) action_on_line = true;
    if (labels[i] == Label::O || labels[i] == Label::BAction || action_on_line) continue;
    for (std::size_t j = i; j-- > 0 && text.line_of(j) == text.line_of(i);)
      if (labels[j] == Label::O && !names[j] && is_action_word(text.words[j], spec)) {
        missed[j] = true;
        action_on_line = true;
        break;
      }
  }
  return missed;
}

// A list item whose words the tagger left all untagged ("5. Place the sponge on the kitchen
// counter. (That's where ...)"): a verb of the spec opening it is its action.
void list_item_verbs(const LabeledText& text, std::vector<Label>& labels,
                     std::vector<bool>& inferred, const KeywordSpec& spec) {
  for (std::size_t first = 0; first < text.words.size() && first < labels.size();) {
    std::size_t end = first;
    while (end < text.words.size() && text.line_of(end) == text.line_of(first)) ++end;
    std::size_t verb = first;
    while (verb < end && !starts_with_letter(text.words[verb])) ++verb;
    const bool marked = verb > first;
    const bool tagged =
        std::any_of(labels.begin() + static_cast<long>(first),
                    labels.begin() + static_cast<long>(std::min(end, labels.size())),
                    [](Label l) { return l != Label::O; });
    // "4. both apples on display, go back to the stockroom", "3. Both are ready to go out
    // now. Go to the dish pit.": or right after a clause mark or a sentence's end.
    if (marked && !tagged && verb < end && !is_listed_verb(text.lower(verb), spec))
      for (std::size_t i = verb + 1; i + 1 < end; ++i)
        if ((spec.clause_marks.count(text.words[i]) || spec.sentence_ends.count(text.words[i])) &&
            is_listed_verb(text.lower(i + 1), spec)) {
          verb = i + 1;
          break;
        }
    // "- position 3 was freed in step 1": a word before a number names a place.
    const bool numbered = verb + 1 < end && is_number(text.words[verb + 1]);
    if (marked && !tagged && verb < end && is_listed_verb(text.lower(verb), spec) && !numbered) {
      labels[verb] = Label::BAction;
      inferred[verb] = true;
    }
    first = end;
  }
}

// "1. pik up the yelow block", "... and opne it": an untagged word opening a list item or
// following a step joiner that the map does not know and that is a misspelt spec verb is an
// action (read as the verb later).
void misspelt_item_verbs(const LabeledText& text, const std::set<std::string>& known,
                         std::vector<Label>& labels, std::vector<bool>& inferred,
                         const KeywordSpec& spec) {
  std::set<std::string> verbs;
  for (const auto& [lemma, forms] : spec.actions)
    for (const std::string& form : forms) verbs.insert(form);
  for (std::size_t first = 0; first < text.words.size() && first < labels.size();) {
    std::size_t end = first;
    while (end < text.words.size() && text.line_of(end) == text.line_of(first)) ++end;
    std::size_t verb = first;
    while (verb < end && !starts_with_letter(text.words[verb])) ++verb;
    auto misspelt = [&](std::size_t i) {
      const std::string w = text.lower(i);
      return labels[i] == Label::O && !known.count(w) && !is_action_word(w, spec) &&
             verbs.count(respelt(w, verbs)) > 0;
    };
    if (verb > first && verb < end && misspelt(verb)) {
      labels[verb] = Label::BAction;
      inferred[verb] = true;
    }
    // "go to the cooler and opne it": after a step joiner, before what it acts on.
    for (std::size_t i = verb + 1; i + 1 < end; ++i)
      if (spec.step_joiners.count(text.lower(i - 1)) && misspelt(i) &&
          (is_pronoun(text.lower(i + 1), spec) || spec.words.ignored.count(text.lower(i + 1)))) {
        labels[i] = Label::BAction;
        inferred[i] = true;
      }
    first = end;
  }
}

// 'Correction: step 8 should be "Go to the storage room." so the robot is ready to fetch more':
// after the quote that closes the new step, the words on its line say why.
void reason_after_quote(const LabeledText& text, std::size_t item, std::vector<Label>& labels) {
  std::size_t open = item;
  while (open < labels.size() && text.line_of(open) == text.line_of(item) &&
         text.words[open] != "\"")
    ++open;
  std::size_t close = open + 1;
  while (close < labels.size() && text.line_of(close) == text.line_of(item) &&
         text.words[close] != "\"")
    ++close;
  for (std::size_t j = close + 1; j < labels.size() && text.line_of(j) == text.line_of(item) &&
                                  !(j + 1 < text.words.size() && is_number(text.words[j + 1]) &&
                                    text.lower(j) == text.lower(item));  // "and step 4 ..."
       ++j)
    labels[j] = Label::O;
}

// Whether word `i` is the list word of "step N" that a correction opening its sentence names
// ("Correction: step 2 should be ...").
bool corrected_item_at(const LabeledText& text, std::size_t i, const KeywordSpec& spec) {
  if (i + 2 >= text.words.size() || !spec.list_words.count(text.lower(i)) ||
      !is_number(text.words[i + 1]))
    return false;
  std::size_t start = i;
  while (start > 0 && text.sentences[start - 1] == text.sentences[i]) --start;
  while (start < i && !has_alnum(text.words[start])) ++start;
  return start != i && correction_at(text, start, spec) > 0;
}

// "Correction: step 2 should be Place the ...", "Actually, step 4 should be: Place ...": the
// first spec verb after a list item a correction names is the new item's action, which the
// tagger, reading prose, often leaves bare. With no verb in its clause, the first name there
// is the item's new phrase ("step 5 should be position 16 of the table - position 2 is
// taken"), which the tagger often leaves untagged too.
void corrected_items(const LabeledText& text, const map::SemanticMap& map,
                     const std::set<std::string>& known, std::vector<Label>& labels,
                     std::vector<bool>& inferred, const KeywordSpec& spec) {
  const std::set<std::string> naming = naming_words(map);
  for (std::size_t i = 0; i + 2 < labels.size(); ++i) {
    if (!corrected_item_at(text, i, spec)) continue;
    auto in_clause = [&](std::size_t j) {
      return j < labels.size() && text.line_of(j) == text.line_of(i) &&
             !spec.clause_marks.count(text.words[j]);
    };
    std::size_t j = i + 2;
    for (; in_clause(j); ++j) {
      if (labels[j] == Label::BAction) break;
      // "step 5 should be position 16": a map word names, it does not act.
      if (labels[j] == Label::O && is_listed_verb(text.lower(j), spec) &&
          !known.count(text.lower(j))) {
        labels[j] = Label::BAction;
        inferred[j] = true;
        break;
      }
    }
    if (in_clause(j)) continue;  // it has a verb
    for (j = i + 2;
         in_clause(j) && text.sentences[j] == text.sentences[i] && !is_name_label(labels[j]); ++j)
      if (const std::size_t n = untagged_name_at(text, labels, j, map, naming, spec); n > 0) {
        label_as_named(text, map, spec, j, n, labels);
        break;
      }
  }
}

}  // namespace llmbt::parser::mends
