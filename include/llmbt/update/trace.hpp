#pragma once
// The event trace of a run: one JSON object per line, each with "tick" and "event":
//   tick         {"status", "action" (the running action or null), "nodes"}
//   start/halt/finish  an action started, was preempted, or ended: {"action", "node", "status"}
//   disturbance  {"kind", "text"}
//   expansion    {"condition", "node", "actions": [...], "rejected": [...]}
//   insertion    {"mode": "replace"|"before", "subtree", "conflicts": [...], "nodes"}
//   conflict     {"condition", "with": [...]}  (a conflict Insert resolved)
//   verdict      {"status", "reason", "ticks", "expansions", "max_nodes"}
// A report replays a run from it; tests read it to check what happened.

#include <iosfwd>
#include <string>
#include <vector>

namespace llmbt::update {

class Trace {
 public:
  explicit Trace(std::ostream* out) : out_(out) {}

  /// Plain text fields are JSON strings, `nodes`/`node` numbers; `null_action` writes null.
  struct Field {
    std::string name;
    std::string text;
    long long number = 0;
    enum class Kind { Text, Number, Null, TextList } kind = Kind::Text;
    std::vector<std::string> list;
  };
  static Field text(std::string name, std::string value);
  static Field number(std::string name, long long value);
  static Field null(std::string name);
  static Field list(std::string name, std::vector<std::string> values);

  void write(unsigned long long tick, const std::string& event, const std::vector<Field>& fields);

 private:
  std::ostream* out_;
};

}  // namespace llmbt::update
