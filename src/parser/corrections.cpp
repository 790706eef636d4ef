// take_back_corrections: which steps an answer takes back when it corrects itself.
#include <algorithm>
#include <cstdlib>
#include <set>

#include "../common/text.hpp"
#include "keyword_steps.hpp"

namespace llmbt::parser {
namespace {

constexpr std::size_t kMarkerWords = 4;  // words a list marker may take ("**Step 3:**")

// The index of the first word with a letter or digit from `i` on its line, or the line's end.
std::size_t first_word_from(const LabeledText& text, std::size_t i) {
  const int line = text.line_of(i);
  while (i < text.words.size() && text.line_of(i) == line && !has_alnum(text.words[i])) ++i;
  return i;
}

}  // namespace

std::size_t item_named_after(const LabeledText& text, std::size_t i, const KeywordSpec& spec) {
  constexpr std::size_t kWordsBefore = 4;  // "one fix: in step 4"
  for (std::size_t j = i;
       j < text.words.size() && j < i + kWordsBefore && text.sentences[j] == text.sentences[i] &&
       !is_action_word(text.words[j], spec);
       ++j)
    if (spec.list_words.count(text.lower(j)) && item_number_at(text, j, spec) > 0) return j;
  return text.words.size();
}

int item_number_at(const LabeledText& text, std::size_t i, const KeywordSpec& spec) {
  const std::size_t n = text.words.size();
  const bool named = i < n && spec.list_words.count(text.lower(i)) > 0;  // "step 2 should be"
  if (named) i = first_word_from(text, i + 1);
  if (i >= n || !is_number(text.words[i]) || text.words[i].size() > 3) return 0;
  const bool marker_ends = named || i + 1 >= n || text.line_of(i + 1) != text.line_of(i) ||
                           !has_alnum(text.words[i + 1]);
  return marker_ends ? std::atoi(text.words[i].c_str()) : 0;
}

std::map<int, int> item_numbers(const LabeledText& text, const KeywordSpec& spec) {
  std::map<int, int> numbers;
  for (std::size_t i = 0; i < text.words.size(); ++i)
    if (i == 0 || text.line_of(i) != text.line_of(i - 1)) {
      const std::size_t first = first_word_from(text, i);
      if (first < text.words.size() && first - i < kMarkerWords)
        numbers[text.line_of(i)] = item_number_at(text, first, spec);
    }
  return numbers;
}

namespace {

// Whether the words from `i` open their sentence: only markers and punctuation before them.
bool opens_sentence(const LabeledText& text, std::size_t i) {
  for (std::size_t j = i; j-- > 0 && text.sentences[j] == text.sentences[i];)
    if (starts_with_letter(text.words[j]) &&
        (j == 0 || text.line_of(j) != text.line_of(j - 1) || j + 1 != i))
      return false;
  return true;
}

// The number of words of the first phrase of `corrections` at word `i` ("no wait": 2), or 0.
std::size_t correction_words_at(const LabeledText& text, std::size_t i, const KeywordSpec& spec) {
  for (const std::string& phrase : spec.corrections) {
    std::size_t n = 0, at = 0;
    for (; at <= phrase.size() && i + n < text.words.size(); ++n) {
      const std::size_t space = std::min(phrase.find(' ', at), phrase.size());
      if (text.lower(i + n) != phrase.substr(at, space - at)) break;
      at = space + 1;
    }
    if (at > phrase.size()) return n;  // every word matched
  }
  return 0;
}

}  // namespace

std::size_t correction_at(const LabeledText& text, std::size_t i, const KeywordSpec& spec) {
  // "... on position 1 — wait, ...": after a dash or a comma a correction opens its clause.
  const bool after_mark = i > 0 && text.line_of(i - 1) == text.line_of(i) &&
                          spec.clause_marks.count(text.words[i - 1]) > 0;
  if (!starts_with_letter(text.words[i]) || !(opens_sentence(text, i) || after_mark)) return 0;
  const std::size_t n = correction_words_at(text, i, spec);
  if (n == 0) return 0;
  const std::size_t next = i + n;
  if (next >= text.words.size() || text.line_of(next) != text.line_of(i)) return n;
  if (spec.not_corrections_before.count(text.lower(next))) return 0;
  // "no wait, ...", "sorry, i mean ...": one correction after another is one correction.
  std::size_t after = next;
  while (after < text.words.size() && text.line_of(after) == text.line_of(i) &&
         !has_alnum(text.words[after]))
    ++after;
  if (const std::size_t another =
          after < text.words.size() && text.line_of(after) == text.line_of(i)
              ? correction_words_at(text, after, spec)
              : 0;
      another > 0)
    return after - i + another;
  // "..., I mean the ball bin": a correction of several words needs nothing after it.
  if (!has_alnum(text.words[next]) || is_action_word(text.words[next], spec) || n > 1 ||
      spec.rewordings.count(text.lower(next)))  // "-- actually make that position 6"
    return n;
  return 0;
}

namespace {

struct Correction {
  std::size_t word = 0;        // where it starts
  std::size_t asks = 0;        // the first word after it: a step there is the corrected one
  int names_item = 0;          // "Correction: step 2 ...": the list item it replaces
  bool restarts_list = false;  // a list begun again at 1 follows it
};

std::vector<Correction> corrections_of(const LabeledText& text, const KeywordSpec& spec,
                                       const std::map<int, int>& numbers) {
  std::vector<Correction> out;
  for (std::size_t i = 0; i < text.words.size(); ++i) {
    const std::size_t n = correction_at(text, i, spec);
    if (n == 0) continue;
    Correction c{i, first_word_from(text, i + n), 0, false};
    if (c.asks < text.words.size()) {
      const std::size_t item = item_named_after(text, c.asks, spec);
      if (item < text.words.size()) c.asks = item;
      c.names_item = item_number_at(text, c.asks, spec);
    }
    const auto next_item = std::find_if(numbers.upper_bound(text.line_of(i)), numbers.end(),
                                        [](const auto& entry) { return entry.second > 0; });
    c.restarts_list = next_item != numbers.end() && next_item->second == 1;
    out.push_back(c);
    i += n - 1;
  }
  return out;
}

// The steps on the line of list item `item` before word `before`.
std::vector<std::size_t> steps_of_item(const std::vector<StepKeywords>& steps, int item,
                                       std::size_t before, const std::map<int, int>& numbers) {
  std::vector<std::size_t> out;
  for (std::size_t s = 0; s < steps.size() && steps[s].word < before; ++s) {
    const auto number = numbers.find(steps[s].line);
    if (number != numbers.end() && number->second == item) out.push_back(s);
  }
  return out;
}

// The new steps of each list item a correction names, by item: "Correction: step 2 should be
// ..., and step 4 should be ...": the steps on its line from `first` on, each under the last
// item named before it.
std::vector<std::pair<int, std::vector<std::size_t>>> named_items(
    const std::vector<StepKeywords>& steps, std::size_t first, const Correction& c,
    const LabeledText& text, const KeywordSpec& spec, const std::vector<bool>& kept) {
  std::vector<std::pair<int, std::vector<std::size_t>>> items{{c.names_item, {}}};
  std::size_t word = c.asks;
  for (std::size_t s = first; s < steps.size() && steps[s].line == text.line_of(c.word); ++s) {
    for (; word < steps[s].word; ++word)
      if (const int item =
              spec.list_words.count(text.lower(word)) ? item_number_at(text, word, spec) : 0;
          item > 0 && word > c.asks)
        items.push_back({item, {}});
    if (kept[s]) items.back().second.push_back(s);
  }
  return items;
}

// "Put them on the mat. Actually, put the red marker on the tray instead": a correction that
// names one thing of a step acting on several takes back that thing's part alone, which the
// later step replaces anyway; the others stay where the step put them.
bool corrects_a_part(const StepKeywords& taken, const StepKeywords& correcting,
                     const KeywordSpec& spec) {
  const auto was = taken.spans.find("target"), now = correcting.spans.find("target");
  if (was == taken.spans.end() || now == correcting.spans.end() || now->second.size() != 1 ||
      is_pronoun(first_word(now->second.front().text), spec))
    return false;
  return was->second.size() > 1 ||
         spec.plural_pronouns.count(detail::lower(first_word(was->second.front().text)));
}

}  // namespace

std::vector<StepKeywords> take_back_corrections(std::vector<StepKeywords> steps,
                                                const LabeledText& text, const KeywordSpec& spec) {
  const std::map<int, int> numbers = item_numbers(text, spec);
  std::vector<bool> kept(steps.size(), true);
  std::vector<std::pair<std::size_t, std::vector<std::size_t>>> moves;  // to, steps moved
  std::size_t last_taken_back_by = 0;  // the correction that took back a step, +1
  for (const Correction& c : corrections_of(text, spec, numbers)) {
    const auto after =
        std::find_if(steps.begin(), steps.end(), [&](const auto& s) { return s.word > c.word; });
    if (after == steps.end()) break;  // nothing follows: nothing is taken back
    // In the correction's own sentence only the step right after it, or after a clause's
    // punctuation, asks for something: "Wait, position 2 holds the bread." says why, "...
    // holds the bread - put it on 9 instead" asks, as does one after a step joiner ("-- sorry,
    // the silver tray -- and put it on ..."). One that names a list item is followed by that
    // item's new words.
    for (std::size_t s = 0; s < steps.size() && c.names_item == 0; ++s)
      if (steps[s].word > c.word && text.sentences[steps[s].word] == text.sentences[c.word] &&
          steps[s].word != c.asks && has_alnum(text.words[steps[s].word - 1]) &&
          !spec.step_joiners.count(text.lower(steps[s].word - 1)))
        kept[s] = false;
    const auto before = static_cast<std::size_t>(after - steps.begin());
    if (c.restarts_list) {
      std::fill(kept.begin(), kept.begin() + static_cast<long>(before), false);
    } else if (c.names_item > 0) {
      for (const auto& [item, replacement] : named_items(steps, before, c, text, spec, kept)) {
        auto replaced = steps_of_item(steps, item, c.word, numbers);
        // "step 2 should be position 2 of layer 2": a new phrase replaces the one step of the
        // item it rewords.
        std::set<std::size_t> reworded;
        for (const std::size_t s : replacement)
          if (steps[s].rewords) reworded.insert(*steps[s].rewords);
        if (!reworded.empty())
          std::erase_if(replaced, [&](std::size_t s) { return !reworded.count(steps[s].word); });
        for (const std::size_t s : replaced) kept[s] = false;
        if (!replaced.empty()) moves.emplace_back(replaced.front(), replacement);
      }
    } else {
      // One correction or a run of them ("Wait - ... Instead: ...") takes back the last step.
      bool step_since = false;  // a step still standing since the last correction
      for (std::size_t s = 0; s < before; ++s)
        step_since = step_since || (kept[s] && steps[s].word > last_taken_back_by);
      for (std::size_t s = before; s-- > 0 && (last_taken_back_by == 0 || step_since);)
        if (kept[s]) {
          kept[s] = corrects_a_part(steps[s], steps[before], spec);
          steps[before].corrects = true;  // below the list, it is still no closing remark
          break;
        }
    }
    last_taken_back_by = c.word + 1;
  }
  std::vector<StepKeywords> out;
  std::vector<bool> moved(steps.size(), false);
  for (const auto& [to, from] : moves)
    for (const std::size_t s : from) moved[s] = true;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    for (const auto& [to, from] : moves)
      if (to == s)
        for (const std::size_t m : from) {
          out.push_back(steps[m]);
          out.back().corrects = true;
        }
    if (kept[s] && !moved[s]) out.push_back(steps[s]);
  }
  return out;
}

}  // namespace llmbt::parser
