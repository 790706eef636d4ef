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

#include "llmbt/reasoning/language_model.hpp"

namespace llmbt::reasoning {

// The schema above, named "descriptive_steps", for Chat::json.
JsonFormat steps_format();

}  // namespace llmbt::reasoning
