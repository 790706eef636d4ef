#pragma once
// The keyword roles the tagger gives each word (paper, section IV.C), in BIO form: an action
// word, and the first and following words of a target, a destination and a location.

#include <optional>
#include <string>
#include <string_view>

namespace llmbt::parser {

enum class Label { O, BAction, BTarget, ITarget, BDestination, IDestination, BLocation, ILocation };

/// "O", "B-Action", "I-Target", ...
std::string to_string(Label label);
/// The inverse; nullopt for an unknown token.
std::optional<Label> label_from_string(std::string_view token);

}  // namespace llmbt::parser
