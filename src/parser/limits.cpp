// check_steps: the size of the answers the parser reads, bounded before any of it is tagged.
#include <algorithm>
#include <string>

#include "llmbt/error.hpp"
#include "llmbt/parser/parser.hpp"

namespace llmbt::parser {

void check_steps(std::string_view steps, const std::string& source) {
  if (steps.size() > kMostStepBytes)
    throw InputError(source, 0,
                     "more than " + std::to_string(kMostStepBytes >> 20) + " MiB of steps");
  int line = 1;
  std::size_t line_start = 0;
  // Up to the last line: a final newline opens no line of its own.
  const std::size_t end = !steps.empty() && steps.back() == '\n' ? steps.size() - 1 : steps.size();
  for (std::size_t i = 0; i <= end; ++i) {
    if (i < end && steps[i] != '\n') continue;
    if (i - line_start > kMostLineBytes)
      throw InputError(source, line,
                       "a line of " + std::to_string(i - line_start) + " characters (at most " +
                           std::to_string(kMostLineBytes) + " are read)");
    if (line > kMostLines)
      throw InputError(source, line, "more than " + std::to_string(kMostLines) + " lines of steps");
    ++line;
    line_start = i + 1;
  }
}

}  // namespace llmbt::parser
