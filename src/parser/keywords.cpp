#include "llmbt/parser/keywords.hpp"

#include "../common/answer_text.hpp"
#include "keyword_spec.hpp"
#include "keyword_steps.hpp"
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
  std::vector<bool> inferred;
  const std::vector<Label> mended = mend_labels(text, labels, map, *spec_, inferred);
  result.keywords = keywords_of(text, mended, *spec_);
  for (auto& k : result.keywords) k.inferred = inferred[k.word];
  std::vector<StepKeywords> steps =
      take_back_corrections(gather_steps(result.keywords, text, map, *spec_), text, *spec_);
  StepReader reader(*spec_, text, map, library, result);
  for (std::size_t n = 0; n < steps.size(); ++n) reader.read(steps[n], describe(steps[n], n));
  for (auto& e : unknown_imperatives(text, mended, map, *spec_)) result.errors.push_back(e);
  return result;
}

std::string KeywordParser::steps_text(std::string_view answer) const {
  return detail::answer_text(answer, spec_->reasoning_labels);
}

bool KeywordParser::means_an_action(const std::string& word) const {
  return is_action_word(word, *spec_);
}

const map::GroundingWords& KeywordParser::grounding_words() const { return spec_->words; }

}  // namespace llmbt::parser
