#pragma once
// What of a language model's answer is meant as the answer, before anyone reads its steps:
// the parser (keyword parsing) and the reasoning text filter both start here. Private to the
// library (not installed).
//
//   <think> ... </think>        a reasoning model's thoughts: blanked, line breaks kept
//   Reasoning: ... (to a list)  a paragraph opened by a reasoning label: blanked the same way
//   ["Pick up ...", ...]         a JSON list of steps (strings, or objects of an action and
//                               its names), or {"steps": [...]}, alone or fenced: one
//                               numbered line per step

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "text.hpp"

namespace llmbt::detail {

inline constexpr std::size_t kMaxJsonSteps = 200;

// Spaces for every character but line breaks: what was there no longer counts, and every
// line keeps its number.
inline void blank(std::string& text, std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to && i < text.size(); ++i)
    if (text[i] != '\n') text[i] = ' ';
}

inline std::string without_think_blocks(std::string text) {
  for (const char* tag : {"think", "thinking", "reasoning"}) {
    const std::string open = std::string("<") + tag + ">", close = std::string("</") + tag + ">";
    const std::string low = lower(text);  // blanking keeps every position
    for (std::size_t at = 0; (at = low.find(open, at)) != std::string::npos;) {
      const std::size_t end = low.find(close, at);
      if (end == std::string::npos) break;  // never closed: the rest may be the answer
      blank(text, at, end + close.size());
      at = end + close.size();
    }
  }
  return text;
}

// Whether a line opens a list item: a number, a bullet or a marker word before it.
inline bool opens_list_item(std::string_view line) {
  const std::string s = trim(line);
  if (s.empty()) return false;
  const unsigned char c = static_cast<unsigned char>(s[0]);
  return std::isdigit(c) || c == '-' || c == '*' || c == '#' || c == '|' || c >= 0x80 ||
         lower(s.substr(0, 5)) == "step ";
}

// Where the inline items of a line begin ("1. open the cupboard 2. light the burner 3. grab
// the dish"): the offsets of the spaces before " 2.", " 3.", ..., when the line opens with
// item 1 and holds items 2 and 3 at least (one number alone may end a name: "position 2.");
// none otherwise.
inline std::vector<std::size_t> inline_item_starts(std::string_view line) {
  std::vector<std::size_t> starts;
  const std::size_t first = line.find_first_not_of(" \t*#-");
  if (first == std::string_view::npos || line.substr(first, 2) != "1.") return starts;
  for (std::size_t at = first + 2;;) {
    const std::string mark = " " + std::to_string(starts.size() + 2) + ". ";
    const std::size_t next = line.find(mark, at);
    if (next == std::string_view::npos) break;
    starts.push_back(next);
    at = next + mark.size() - 1;
  }
  if (starts.size() < 2) starts.clear();
  return starts;
}

// A paragraph that opens with "Reasoning:" (a label of `labels`, then ":") up to the first
// list item or blank line, when a list follows it ("Plan: pick up the cup, then ..." alone is
// the answer).
inline std::string without_reasoning_paragraphs(std::string text,
                                                const std::vector<std::string>& labels) {
  std::size_t last_item = 0;  // where the last list item's line starts, +1
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if (opens_list_item(lower(trim(std::string_view(text).substr(start, end - start)))))
      last_item = start + 1;
    start = end + 1;
  }
  bool blanking = false;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = lower(trim(std::string_view(text).substr(start, end - start)));
    std::string bare = line;
    std::erase_if(bare, [](char ch) { return ch == '*' || ch == '#' || ch == '_'; });
    bare = trim(bare);
    // "Plan:" alone on its line before "Step 1 - ...": a heading of the list, no thoughts.
    std::size_t next = end + 1;
    while (next < text.size() && (text[next] == '\n' || text[next] == ' ')) ++next;
    const std::size_t next_end = std::min(text.find('\n', next), text.size());
    const bool heads_list =
        next < text.size() && opens_list_item(std::string_view(text).substr(next, next_end - next));
    for (const auto& label : labels)
      if (bare.starts_with(label) && bare.size() > label.size() && bare[label.size()] == ':' &&
          start + 1 < last_item && !(bare.size() == label.size() + 1 && heads_list))
        blanking = true;
    if (line.empty() || (opens_list_item(line) && !bare.starts_with("step"))) blanking = false;
    if (blanking) blank(text, start, end);
    start = end + 1;
  }
  return text;
}

// One step of a JSON list written as an object ({"action": "place", "object": "the cup",
// "place": "the desk"}): its string values in order, a value under a relation key ("from",
// "on", "to") after that key, any other third value or later after "to": "place the cup to
// the desk". Numbers ("step": 1) are no part of it.
inline std::string json_step_line(const nlohmann::ordered_json& step,
                                  const std::set<std::string>& relations) {
  std::string line;
  int values = 0;
  for (const auto& [key, value] : step.items()) {
    if (!value.is_string()) continue;
    const std::string k = lower(key);
    const std::string before = k == "to" || relations.count(k) ? k : values >= 2 ? "to" : "";
    for (const std::string& w : {before, value.get<std::string>()})
      if (!w.empty()) line += (line.empty() ? "" : " ") + w;
    ++values;
  }
  return line;
}

// The steps of a JSON answer, one numbered line each; nullopt when it is not one. The JSON
// may stand alone or in a fenced block, with words around the block ("Here is the plan as
// JSON:").
inline std::optional<std::string> json_steps(std::string_view answer,
                                             const std::set<std::string>& relations) {
  std::string body = trim(answer);
  if (const std::size_t fence = body.find("```"); fence != std::string::npos) {  // ```json
    const std::size_t first = body.find('\n', fence), last = body.find("```", fence + 3);
    if (first == std::string::npos || last == std::string::npos || last <= first)
      return std::nullopt;
    body = trim(std::string_view(body).substr(first + 1, last - first - 1));
  }
  if (body.empty() || (body.front() != '[' && body.front() != '{')) return std::nullopt;
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(body, nullptr, false);
  const nlohmann::ordered_json* steps = &j;
  if (j.is_object() && j.contains("steps")) steps = &j["steps"];
  if (!steps->is_array() || steps->empty() || steps->size() > kMaxJsonSteps) return std::nullopt;
  std::string out;
  int n = 0;
  for (const auto& step : *steps) {
    if (!step.is_string() && !step.is_object()) return std::nullopt;
    std::string line = step.is_string() ? step.get<std::string>() : json_step_line(step, relations);
    if (line.empty()) return std::nullopt;
    std::replace(line.begin(), line.end(), '\n', ' ');
    out += std::to_string(++n) + ". " + line + "\n";
  }
  return out;
}

// `relations`: the words a JSON step's key may be to say where its value stands ("from").
inline std::string answer_text(std::string_view answer, const std::vector<std::string>& labels,
                               const std::set<std::string>& relations = {}) {
  std::string text =
      without_reasoning_paragraphs(without_think_blocks(std::string(answer)), labels);
  if (auto steps = json_steps(text, relations)) return *steps;
  return text;
}

}  // namespace llmbt::detail
