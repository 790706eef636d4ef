#include "llmbt/reasoning/json_answer.hpp"

#include <nlohmann/json.hpp>

namespace llmbt::reasoning {

JsonFormat steps_format() {
  const nlohmann::ordered_json schema = {
      {"type", "object"},
      {"properties",
       {{"steps", {{"type", "array"}, {"items", {{"type", "string"}}}}},
        {"question", {{"type", "string"}}}}},
      {"required", {"steps", "question"}},
      {"additionalProperties", false}};
  return {"descriptive_steps", schema.dump()};
}

}  // namespace llmbt::reasoning
