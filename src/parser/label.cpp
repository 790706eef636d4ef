#include "llmbt/parser/label.hpp"

namespace llmbt::parser {

std::string to_string(Label label) {
  static const char* const names[] = {"O",          "B-Action",      "B-Target",
                                      "I-Target",   "B-Destination", "I-Destination",
                                      "B-Location", "I-Location"};
  return names[static_cast<int>(label)];
}

std::optional<Label> label_from_string(std::string_view token) {
  for (int i = 0; i <= static_cast<int>(Label::ILocation); ++i)
    if (to_string(static_cast<Label>(i)) == token) return static_cast<Label>(i);
  return std::nullopt;
}

}  // namespace llmbt::parser
