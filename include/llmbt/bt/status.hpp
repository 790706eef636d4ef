#pragma once

#include <string_view>

namespace llmbt::bt {

/// What a node returned at its latest tick. `Idle` means not ticked since it was created or
/// halted; a node's status always describes the latest tick of the tree (see Node::halt).
enum class Status { Idle, Running, Success, Failure };

constexpr std::string_view to_string(Status s) {
  switch (s) {
    case Status::Idle:
      return "idle";
    case Status::Running:
      return "running";
    case Status::Success:
      return "success";
    case Status::Failure:
      return "failure";
  }
  return "?";
}

}  // namespace llmbt::bt
