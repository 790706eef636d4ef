#include "llmbt/reasoning/json_answer.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "../common/text.hpp"

namespace llmbt::reasoning {
namespace {

using detail::trim;

// "```json\n{...}\n```" -> "{...}"; anything else as it is, trimmed.
std::string unfenced(std::string_view answer) {
  std::string s = trim(answer);
  if (!s.starts_with("```") || s.find('\n') == std::string::npos) return s;
  s = trim(std::string_view(s).substr(s.find('\n') + 1));
  if (s.ends_with("```")) s = trim(std::string_view(s).substr(0, s.size() - 3));
  return s;
}

// One line of text: a step or question written over several lines is joined.
std::string one_line(std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return trim(text);
}

}  // namespace

JsonFormat steps_format() {
  const nlohmann::ordered_json schema = {
      {"type", "object"},
      {"properties",
       {{"steps", {{"type", "array"}, {"items", {{"type", "string"}}}}},
        {"question", {{"type", "string"}}}}},
      {"required", {"steps", "question"}},
      {"additionalProperties", false}};
  return {"descriptive_steps",
          schema.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)};
}

std::optional<FilteredAnswer> read_json_answer(std::string_view answer, const TextFilter& filter) {
  const auto j = nlohmann::json::parse(unfenced(answer), nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || (!j.contains("steps") && !j.contains("question"))) return std::nullopt;
  const nlohmann::json steps = j.value("steps", nlohmann::json::array());
  const nlohmann::json question = j.value("question", nlohmann::json(""));
  if (!steps.is_array() || !question.is_string() ||
      !std::all_of(steps.begin(), steps.end(), [](const auto& s) { return s.is_string(); }))
    return std::nullopt;
  FilteredAnswer out;
  if (std::string asked = one_line(question.get<std::string>()); !asked.empty()) {
    out.question = std::move(asked);
    return out;
  }
  for (const auto& step : steps)
    if (std::string text = filter.step(one_line(step.get<std::string>())); !text.empty())
      out.steps.push_back(std::move(text));
  return out;
}

}  // namespace llmbt::reasoning
