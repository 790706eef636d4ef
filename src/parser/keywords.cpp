#include "llmbt/parser/keywords.hpp"

#include <algorithm>
#include <sstream>

#include "../common/answer_text.hpp"
#include "keyword_spec.hpp"
#include "keyword_steps.hpp"
#include "llmbt/parser/wordpiece.hpp"
#include "step_reader.hpp"

namespace llmbt::parser {
namespace {

std::string describe(const StepKeywords& step, std::size_t n) {
  return (step.line > 0 ? "line " + std::to_string(step.line) : "step " + std::to_string(n + 1)) +
         " (" + step.verb + ")";
}

}  // namespace

KeywordParser::KeywordParser(const std::string& spec_path)
    : spec_(std::make_unique<KeywordSpec>(read_spec(spec_path))) {}
KeywordParser::~KeywordParser() = default;
KeywordParser::KeywordParser(KeywordParser&&) noexcept = default;
KeywordParser& KeywordParser::operator=(KeywordParser&&) noexcept = default;

// The passes: mend the tagger's labels, cut the spans, gather them into steps, take back what
// the answer corrects, then read the steps in order against the world as they leave it.
ParseResult KeywordParser::parse(const std::vector<std::string>& words,
                                 const std::vector<Label>& labels, const map::SemanticMap& map,
                                 const atl::Library& library, const std::vector<int>& lines) const {
  ParseResult result;
  const LabeledText text(words, lines, *spec_);
  // One label per word, whoever labeled them: the passes index both by word.
  std::vector<Label> given = labels;
  given.resize(words.size(), Label::O);
  std::vector<bool> inferred;
  const std::vector<Label> mended = mend_labels(text, given, map, *spec_, inferred);
  result.keywords = split_object_from_place(
      join_split_names(keywords_of(text, mended, *spec_), text, map), map, *spec_);
  for (auto& k : result.keywords) k.inferred = inferred[k.word];
  result.keywords = elliptic_moves(std::move(result.keywords), text, mended, map, *spec_);
  result.keywords = arrow_places(std::move(result.keywords), text, map, *spec_);
  std::vector<StepKeywords> steps = repeat_steps(
      take_back_corrections(gather_steps(result.keywords, text, map, *spec_), text, *spec_),
      *spec_);
  StepReader reader(*spec_, text, map, library, result);
  for (std::size_t n = 0; n < steps.size(); ++n) reader.read(steps[n], describe(steps[n], n));
  for (auto& e : unknown_imperatives(text, mended, map, *spec_)) result.errors.push_back(e);
  return result;
}

namespace {

// "(screwdriver_red)" -> "(screwdriver red)": the tagger reads words, and an id read with
// spaces grounds like a name. An id-like word the map lacks, opening with one of the map's
// words (a map with trays: "tray_9"), is read so too, so that it is reported as what the map
// lacks ('tray 9'); other underscores stay.
std::string spaced_ids(std::string text, const map::SemanticMap& map) {
  const std::set<std::string> known = map_words(map);
  auto id_like = [&](const std::string& word) {
    const std::size_t first = word.find('_');
    return first != std::string::npos && first > 0 && word.back() != '_' &&
           word.find("__") == std::string::npos &&
           known.count(detail::lower(word.substr(0, first)));
  };
  auto is_word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t i = 0; i < text.size();) {
    std::size_t end = i;
    while (end < text.size() && is_word(text[end])) ++end;
    if (end == i) {
      ++i;
      continue;
    }
    const std::string word = text.substr(i, end - i);
    if (word.find('_') != std::string::npos &&
        (map.find_object(word) || map.find_location(word) || id_like(word)))
      std::replace(text.begin() + static_cast<long>(i), text.begin() + static_cast<long>(end), '_',
                   ' ');
    i = end;
  }
  return text;
}

// "pos 34", "obj_5", "pos. 3" -> "position 34", "object 5", "position 3": a short form of
// `abbreviations` before a number is read in full.
std::string expanded(std::string text, const std::map<std::string, std::string>& abbreviations) {
  auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  for (std::size_t i = 0; i < text.size();) {
    std::size_t end = i;
    while (end < text.size() && letter(text[end])) ++end;
    if (end == i) {
      ++i;
      continue;
    }
    const auto full = abbreviations.find(detail::lower(text.substr(i, end - i)));
    std::size_t number = end;
    while (number < text.size() && number - end < 2 &&
           (text[number] == '.' || text[number] == '_' || text[number] == ' '))
      ++number;
    const bool starts_word = i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1]));
    if (full != abbreviations.end() && starts_word && number > end && number < text.size() &&
        std::isdigit(static_cast<unsigned char>(text[number]))) {
      text.replace(i, number - i, full->second + " ");
      end = i + full->second.size() + 1;
    }
    i = end;
  }
  return text;
}

// "1. open the cupboard 2. light the burner 3. grab the dish": a full stop before each inline
// item, so that "cupboard 2" is no name; lines keep their numbers.
std::string inline_items_ended(std::string text) {
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const auto starts =
        detail::inline_item_starts(std::string_view(text).substr(start, end - start));
    for (auto at = starts.rbegin(); at != starts.rend(); ++at)
      if (std::ispunct(static_cast<unsigned char>(text[start + *at - 1])) == 0) {
        text.insert(start + *at, ".");
        ++end;
      }
    start = end + 1;
  }
  return text;
}

// "go to desk one" -> "go to desk 1": a number in words after a word the map's names number
// things by.
std::string numbers_in_digits(std::string text, const map::SemanticMap& map,
                              const std::map<std::string, std::string>& number_words) {
  std::set<std::string> numbered;  // "desk" of "desk 1", "position" of "position 2 of ..."
  auto add = [&](std::string name) {
    std::replace(name.begin(), name.end(), '_', ' ');  // an id is words joined by _
    const auto words = basic_tokenize(name);
    for (std::size_t i = 1; i < words.size(); ++i)
      if (is_number(words[i])) numbered.insert(words[i - 1]);
  };
  for (const auto& l : map.locations)
    for (const std::string* name : {&l.name, &l.id}) add(*name);
  for (const auto& o : map.objects)
    for (const std::string* name : {&o.name, &o.id}) add(*name);
  auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  std::string last;  // the word before, lower case
  for (std::size_t i = 0; i < text.size();) {
    if (!letter(text[i])) {
      if (text[i] != ' ') last.clear();
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && letter(text[end])) ++end;
    const std::string word = detail::lower(text.substr(i, end - i));
    if (const auto n = number_words.find(word); n != number_words.end() && numbered.count(last)) {
      text.replace(i, end - i, n->second);
      end = i + n->second.size();
    }
    last = word;
    i = end;
  }
  return text;
}

// Whether a line of the text opens with a question marker ("**QUESTION:** Which ..."), in
// any case.
bool asks(const std::string& text, const std::vector<std::string>& markers) {
  std::istringstream lines(detail::lower(text));
  for (std::string line; std::getline(lines, line);) {
    const auto first = line.find_first_not_of(" \t*#>_-");
    if (first == std::string::npos) continue;
    for (const std::string& marker : markers)
      if (line.compare(first, marker.size(), detail::lower(marker)) == 0) return true;
  }
  return false;
}

}  // namespace

std::string KeywordParser::steps_text(std::string_view answer, const map::SemanticMap& map) const {
  const std::string text =
      detail::answer_text(answer, spec_->reasoning_labels, spec_->words.relations);
  return asks(text, spec_->question_markers)
             ? std::string()
             : numbers_in_digits(
                   expanded(spaced_ids(inline_items_ended(text), map), spec_->abbreviations), map,
                   spec_->number_words);
}

bool KeywordParser::means_an_action(const std::string& word) const {
  return is_action_word(word, *spec_);
}

const map::GroundingWords& KeywordParser::grounding_words() const { return spec_->words; }

}  // namespace llmbt::parser
