#pragma once
// The text filter of the paper's Reasoning module (section IV.B): keep the descriptive steps
// of a language model's answer and drop greetings, explanations and notes.
//
//   "Sure! Here is the plan:\n1. **Grab the milk.**\n   (it is on the bar)\n2. Put it on the
//    desk.\nEnjoy!"                                  -> ["Grab the milk.", "Put it on the desk."]
//
// Whatever the answer's shape:
//   list       items after any marker ("1.", "1)", "(1)", "[1]", "#1", "1.1", "a)", "iv.",
//              "Step 1:", "Step one ->", "### Step 1" over its line, bullets, table rows);
//              the lines around the list are chatter
//   prose      the sentences with an action word (the parser's verbs), unless they open as
//              chatter ("Sure, I can get that") or as a note ("Note: ...")
//   correction a line opening "Wait", "Actually", "Instead", ... with steps after it: only the
//              steps after the last such line count
//   markdown   emphasis, headers, quotes and code fences are dropped around the words
//   question   a line "QUESTION: ..." (what the prompt asks for when a request is unclear), or
//              no steps and a sentence ending in "?": the answer asks instead of telling
// The words (marker words, note labels, corrections, chatter) are data/reasoning/filter.yaml.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace llmbt::reasoning {

struct FilterWords;

struct FilteredAnswer {
  std::vector<std::string> steps;       ///< one descriptive step each, without its marker
  std::optional<std::string> question;  ///< set when the answer asks the user something
};

class TextFilter {
 public:
  /// `is_action_word` says whether a lower-case word is a verb of a step (in prose).
  TextFilter(const std::string& words_path, std::function<bool(const std::string&)> is_action_word);
  ~TextFilter();
  TextFilter(TextFilter&&) noexcept;
  TextFilter& operator=(TextFilter&&) noexcept;

  FilteredAnswer filter(std::string_view answer) const;
  /// One step given on its own (an item of a JSON answer) without its list marker ("1.",
  /// "Step 1:", "-") and markdown; "" for a note.
  std::string step(std::string_view item) const;

 private:
  std::unique_ptr<FilterWords> words_;
  std::function<bool(const std::string&)> is_action_word_;
};

/// "1. first\n2. second\n": the steps as the numbered list the parser reads.
std::string numbered(const std::vector<std::string>& steps);

}  // namespace llmbt::reasoning
