#pragma once
// The JSON answer of `--llm-format json`: the model is asked for one object under a schema,
//
//   {"steps": ["Go to the kitchen.", "Open the fridge."], "question": ""}
//   {"steps": [], "question": "Which block do you mean?"}
//
// Both properties are required and no other is allowed: the shape OpenAI's strict mode accepts
// (it wants every property required, additionalProperties false, and an object at the root, not
// a oneOf of two shapes). So the question is empty when there are steps, and the steps are
// empty when there is a question.
//
// The object is read back as what the text filter makes of a text answer: its steps (each
// without a list marker the model may have put in it), or its question.

#include <optional>
#include <string_view>

#include "llmbt/reasoning/language_model.hpp"
#include "llmbt/reasoning/text_filter.hpp"

namespace llmbt::reasoning {

/// The schema above, named "descriptive_steps", for Chat::json.
JsonFormat steps_format();

/// The question when it is not empty (as a "QUESTION:" line of a text answer wins over its
/// steps), else the steps, each through filter.step(). A ```json fence around the object is
/// stripped; either property may be missing, others are ignored. Nothing when `answer` is not
/// such an object.
std::optional<FilteredAnswer> read_json_answer(std::string_view answer, const TextFilter& filter);

}  // namespace llmbt::reasoning
