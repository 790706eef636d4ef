#include "llmbt/reasoning/text_filter.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "../common/answer_text.hpp"
#include "../common/text.hpp"
#include "../common/yaml_file.hpp"
#include "llmbt/error.hpp"

namespace llmbt::reasoning {

struct FilterWords {
  std::set<std::string> marker_words, number_words;
  std::vector<std::string> bullets, note_labels, corrections, chatter, question_markers,
      reasoning_labels;
};

namespace {

using detail::lower;
using detail::trim;

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Whether `text` opens with `phrase` as whole words (case-insensitive).
bool opens_with(std::string_view text, std::string_view phrase) {
  if (text.size() < phrase.size()) return false;
  for (std::size_t i = 0; i < phrase.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(text[i])) !=
        std::tolower(static_cast<unsigned char>(phrase[i])))
      return false;
  return text.size() == phrase.size() || !is_letter(text[phrase.size()]) ||
         !is_letter(phrase.back());
}

bool opens_with_any(std::string_view text, const std::vector<std::string>& phrases) {
  return std::any_of(phrases.begin(), phrases.end(),
                     [&](const auto& p) { return opens_with(text, p); });
}

// "> **Grab** the `milk`" -> "Grab the milk": quotes, headers and emphasis go; a leading "* "
// stays, it is a bullet.
std::string strip_markdown(std::string_view raw) {
  std::string s = trim(raw);
  // "> quoted", "### Header" (a "#" before a space or another "#"), but "#2" is a marker.
  while (!s.empty() &&
         (s.front() == '>' || (s.front() == '#' && s.size() > 1 && (s[1] == '#' || s[1] == ' '))))
    s = trim(s.substr(1));
  const bool bullet = s.size() > 1 && s[0] == '*' && s[1] == ' ';
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "**") == 0 || s.compare(i, 2, "__") == 0) {
      ++i;
      continue;
    }
    if (s[i] == '`' || (s[i] == '*' && !(bullet && i == 0))) continue;
    out += s[i];
  }
  return trim(out);
}

// Skips the punctuation that ends a marker ("1." "1)" "Step 1:" "Step 1 ->" "Step 1 —").
std::size_t skip_marker_end(std::string_view s, std::size_t i) {
  static const std::vector<std::string_view> ends{"->", "→", "—", "–", ":", ".", ")", "-", ">"};
  for (bool more = true; more && i < s.size();) {
    more = false;
    while (i < s.size() && is_space(s[i])) ++i;
    for (auto e : ends)
      if (s.substr(i).starts_with(e)) {
        i += e.size();
        more = true;
        break;
      }
  }
  return i;
}

}  // namespace

TextFilter::TextFilter(const std::string& words_path,
                       std::function<bool(const std::string&)> is_action_word)
    : words_(std::make_unique<FilterWords>()), is_action_word_(std::move(is_action_word)) {
  const YAML::Node root = detail::read_yaml_file(words_path);
  auto list = [&](const char* key) { return detail::read_strings(root, key, words_path); };
  for (auto& w : list("marker_words")) words_->marker_words.insert(lower(w));
  for (auto& w : list("number_words")) words_->number_words.insert(lower(w));
  words_->bullets = list("bullets");
  words_->note_labels = list("note_labels");
  words_->corrections = list("corrections");
  words_->reasoning_labels = list("reasoning_labels");
  words_->chatter = list("chatter");
  words_->question_markers = list("question_markers");
}
TextFilter::~TextFilter() = default;
TextFilter::TextFilter(TextFilter&&) noexcept = default;
TextFilter& TextFilter::operator=(TextFilter&&) noexcept = default;

namespace {

std::size_t word_end(const std::string& s, std::size_t from) {
  while (from < s.size() && (is_letter(s[from]) || is_digit(s[from]))) ++from;
  return from;
}

// Where the text after "Step 1:" / "Task two ->" starts, `end` being the end of the marker
// word; nothing when no number follows it.
std::optional<std::size_t> after_step_number(const std::string& s, std::size_t end,
                                             const FilterWords& w) {
  while (end < s.size() && is_space(s[end])) ++end;
  const std::size_t number_end = word_end(s, end);
  const std::string number = lower(s.substr(end, number_end - end));
  if (number.empty() || !(is_digit(number[0]) || w.number_words.count(number))) return std::nullopt;
  return skip_marker_end(s, number_end);
}

// Where the text after "(1)", "[1]", "#1", "1.", "1)", "1.2", "a)", "iv." starts.
std::optional<std::size_t> after_numeral(const std::string& s) {
  const char open = !s.empty() && (s[0] == '(' || s[0] == '[' || s[0] == '#') ? s[0] : '\0';
  const std::size_t i = open ? 1 : 0;
  std::size_t end = i;
  bool digits = false, inner_dot = false;
  if (end < s.size() && is_digit(s[end])) {
    digits = true;
    for (; end < s.size(); ++end) {
      if (s[end] == '.' && end + 1 < s.size() && is_digit(s[end + 1]))
        inner_dot = true;  // "1.2"
      else if (!is_digit(s[end]))
        break;
    }
  } else {
    while (end < s.size() && std::string_view("ivxlcIVXLC").find(s[end]) != std::string::npos)
      ++end;
    if (end - i > 5) return std::nullopt;
    if (end == i && end < s.size() && is_letter(s[end])) ++end;  // "a)" "B."
  }
  if (end == i || (open == '#' && !digits)) return std::nullopt;
  const char close = end < s.size() ? s[end] : '\0';
  bool closed = close == '.' || close == ')' || close == ':';
  if (open == '(' || open == '[') {
    if (close != (open == '(' ? ')' : ']')) return std::nullopt;
    closed = true;
  }
  if (closed)
    ++end;
  else if (open != '#' && !inner_dot)
    return std::nullopt;
  // "1.2 Pick ..." numbers a step; "3.5 kg is ..." is a number in a sentence.
  if (!closed && inner_dot &&
      !(end + 1 < s.size() && std::isupper(static_cast<unsigned char>(s[end + 1]))))
    return std::nullopt;
  if (end < s.size() && !is_space(s[end])) return std::nullopt;  // "I'll", "3.5kg", "a.m."
  return end;
}

// The text of a list item after its marker ("" for a marker alone, as "### Step 1" over its
// step), or nothing when the line is no list item.
std::optional<std::string> list_item(const std::string& s, const FilterWords& w) {
  for (const auto& b : w.bullets)
    if (s.starts_with(b + " ")) return trim(std::string_view(s).substr(b.size()));
  // A line opening with a marker word is a "Step 1:" item or no item at all.
  const std::size_t first = word_end(s, 0);
  const std::optional<std::size_t> start = w.marker_words.count(lower(s.substr(0, first)))
                                               ? after_step_number(s, first, w)
                                               : after_numeral(s);
  if (!start) return std::nullopt;
  return trim(std::string_view(s).substr(*start));
}

// The cells of a markdown table row that say something ("| 2 | Grab the milk | bar |" -> "Grab
// the milk bar"); nothing for a separator row ("|---|:--:|").
std::optional<std::string> table_row(const std::string& s) {
  std::string text;
  bool separator = true;
  for (std::size_t start = 1; start < s.size();) {
    const std::size_t bar = std::min(s.find('|', start), s.size());
    const std::string cell = trim(std::string_view(s).substr(start, bar - start));
    if (cell.find_first_not_of("-: ") != std::string::npos) separator = false;
    if (std::any_of(cell.begin(), cell.end(), is_letter)) text += (text.empty() ? "" : " ") + cell;
    start = bar + 1;
  }
  if (separator) return std::nullopt;
  return text;
}

// "First, grab it. Then put it down!" -> the two sentences.
std::vector<std::string> sentences(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i)
    if ((text[i] == '.' || text[i] == '!' || text[i] == '?') &&
        (i + 1 == text.size() || is_space(text[i + 1]))) {
      if (auto s = trim(std::string_view(text).substr(start, i + 1 - start)); !s.empty())
        out.push_back(std::move(s));
      start = i + 1;
    }
  if (auto s = trim(std::string_view(text).substr(start)); !s.empty()) out.push_back(std::move(s));
  return out;
}

// "Note: ...", "Tip - ...": a labeled note.
bool is_note(const std::string& text, const FilterWords& w) {
  for (const auto& label : w.note_labels)
    if (opens_with(text, label)) {
      const std::string rest = trim(std::string_view(text).substr(label.size()));
      if (!rest.empty() && (rest[0] == ':' || rest[0] == '-' || rest.starts_with("—"))) return true;
    }
  return false;
}

struct Unit {
  bool item;  // a list item or table row, not prose
  std::string text;
};

// The answer's lines, markdown stripped and code fences dropped, after <think> blocks and
// "Reasoning:" paragraphs went and a JSON list became numbered lines.
std::vector<std::string> answer_lines(std::string_view raw_answer, const FilterWords& w) {
  const std::string text = detail::answer_text(raw_answer, w.reasoning_labels);
  const std::string_view answer = text;
  std::vector<std::string> lines;
  for (std::size_t start = 0; start <= answer.size();) {
    std::size_t end = answer.find('\n', start);
    if (end == std::string_view::npos) end = answer.size();
    const std::string_view raw = answer.substr(start, end - start);
    if (!trim(raw).starts_with("```")) lines.push_back(strip_markdown(raw));
    start = end + 1;
  }
  return lines;
}

// The question of a line that opens with a question marker ("QUESTION:").
std::optional<std::string> marked_question(const std::vector<std::string>& lines,
                                           const FilterWords& w) {
  for (const auto& line : lines)
    for (const auto& marker : w.question_markers)
      if (opens_with(line, marker)) return trim(std::string_view(line).substr(marker.size()));
  return std::nullopt;
}

// The lines as list items, table rows and prose; a table's header row and a list marker alone
// on its line ("1." over its step) are folded away.
std::vector<Unit> units_of(const std::vector<std::string>& lines, const FilterWords& w) {
  std::vector<Unit> units;
  bool in_table = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.empty()) continue;
    if (line[0] == '|') {
      auto row = table_row(line);
      if (!row && in_table && !units.empty()) units.pop_back();  // the header over a separator
      if (row) units.push_back({true, *row});
      in_table = true;
      continue;
    }
    in_table = false;
    std::optional<std::string> item = list_item(line, w);
    if (item && item->empty()) {  // a marker over its step
      std::size_t next = i + 1;
      while (next < lines.size() && lines[next].empty()) ++next;
      if (next == lines.size() || list_item(lines[next], w)) continue;
      i = next;
      item = lines[i];
    }
    units.push_back(item ? Unit{true, *item} : Unit{false, line});
  }
  return units;
}

bool has_action(const std::string& text, const std::function<bool(const std::string&)>& is_action) {
  std::string word;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && (is_letter(text[i]) || text[i] == '\'')) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
    } else if (!word.empty()) {
      if (is_action(word)) return true;
      word.clear();
    }
  }
  return false;
}

// The sentences of prose that read as steps: no question, chatter or note, and an action word.
std::vector<std::string> prose_steps(const std::string& text, const FilterWords& w,
                                     const std::function<bool(const std::string&)>& is_action) {
  std::vector<std::string> steps;
  for (auto& s : sentences(text))
    if (s.back() != '?' && !opens_with_any(s, w.chatter) && !is_note(s, w) &&
        has_action(s, is_action))
      steps.push_back(std::move(s));
  return steps;
}

// A correction takes back what came before it, if steps follow it (from the end, so each unit
// is looked at once).
void drop_before_correction(std::vector<Unit>& units, const FilterWords& w,
                            const std::function<bool(const std::string&)>& is_action) {
  bool steps_after = false;
  for (std::size_t k = units.size(); k-- > 0;) {
    steps_after = steps_after || units[k].item || !prose_steps(units[k].text, w, is_action).empty();
    if (units[k].item || !steps_after || !opens_with_any(units[k].text, w.corrections)) continue;
    units.erase(units.begin(), units.begin() + static_cast<long>(k));
    // "Wait - instead, put it on layer 2.": the words after the correction may be a step.
    const std::size_t cut = units[0].text.find_first_of(",:—-");
    units[0].text = cut == std::string::npos ? "" : trim(units[0].text.substr(cut + 1));
    return;
  }
}

}  // namespace

FilteredAnswer TextFilter::filter(std::string_view raw_answer) const {
  const FilterWords& w = *words_;
  const std::vector<std::string> lines = answer_lines(raw_answer, w);
  FilteredAnswer out;
  if (auto question = marked_question(lines, w)) {
    out.question = *question;
    return out;
  }
  std::vector<Unit> units = units_of(lines, w);
  drop_before_correction(units, w, is_action_word_);
  // A list, when there is one, holds the steps; prose around it is talk.
  const bool listed = std::any_of(units.begin(), units.end(), [](const Unit& u) { return u.item; });
  for (const Unit& u : units) {
    if (listed) {
      if (u.item && !is_note(u.text, w)) out.steps.push_back(u.text);
    } else {
      for (auto& s : prose_steps(u.text, w, is_action_word_)) out.steps.push_back(std::move(s));
    }
  }
  if (out.steps.empty())
    for (const Unit& u : units)
      for (auto& s : sentences(u.text))
        if (s.back() == '?' && !opens_with_any(s, w.chatter)) out.question = s;
  return out;
}

std::string TextFilter::step(std::string_view item) const {
  std::string s = strip_markdown(item);
  if (auto text = list_item(s, *words_)) s = std::move(*text);
  return is_note(s, *words_) ? "" : s;
}

std::string numbered(const std::vector<std::string>& steps) {
  std::string out;
  for (std::size_t i = 0; i < steps.size(); ++i)
    out += std::to_string(i + 1) + ". " + steps[i] + "\n";
  return out;
}

}  // namespace llmbt::reasoning
