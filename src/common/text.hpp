#pragma once
// Small text helpers shared by the modules that read words (parser, reasoning). Private to the
// library (not installed).

#include <cctype>
#include <string>
#include <string_view>

namespace llmbt::detail {

inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Without the white space at either end.
inline std::string trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

}  // namespace llmbt::detail
