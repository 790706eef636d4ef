#pragma once
// The one error type every module throws for bad input (a file, a command-line value):
// it carries where the problem is, so the command line can print one line `file:line: reason`
// and exit 2. Programming errors use the standard exceptions instead.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace llmbt {

/// Every message llmbt prints is one line, and no value in it is longer than kLongestValue: a
/// reason may quote an id or a word of the input, and the input may be anything.
inline constexpr std::size_t kLongestValue = 80;

/// `value` cut to `most` characters, "..." marking the cut.
inline std::string clipped(const std::string& value, std::size_t most) {
  return value.size() <= most ? value : value.substr(0, most - 3) + "...";
}

/// `reason` on one line, each word or quoted value in it clipped to kLongestValue.
inline std::string one_line(const std::string& reason) {
  std::string out, run;
  auto flush = [&] {
    out += clipped(run, kLongestValue);
    run.clear();
  };
  char quote = 0;  ///< inside a '...' or "..." opened at a word's start, a value runs to its end
  for (char c : reason) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    if (c == ' ' && !quote && !out.empty() && out.back() == ' ' && run.empty()) continue;
    const bool opens = !quote && run.empty() && (c == '\'' || c == '"') &&
                       (out.empty() || out.back() == ' ' || out.back() == '(');
    if (opens || (quote && c == quote) || (!quote && c == ' ')) {
      flush();
      out += c;
      quote = opens ? c : 0;
    } else {
      run += c;
    }
  }
  flush();
  return clipped(out, kLongestValue * 6);
}

class InputError : public std::runtime_error {
 public:
  /// `source` is a file path or another name for the input ("<stdin>", "--goals"); `line` is
  /// 1-based, 0 when the input has no lines.
  InputError(std::string source, int line, const std::string& reason)
      : std::runtime_error(format(source, line, reason)),
        source_(std::move(source)),
        line_(line),
        reason_(reason) {}

  const std::string& source() const { return source_; }
  int line() const { return line_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string format(const std::string& source, int line, const std::string& reason) {
    const std::string where = clipped(source, kLongestValue * 2);
    const std::string why = one_line(reason);
    return line > 0 ? where + ":" + std::to_string(line) + ": " + why : where + ": " + why;
  }

  std::string source_;
  int line_;
  std::string reason_;
};

}  // namespace llmbt
