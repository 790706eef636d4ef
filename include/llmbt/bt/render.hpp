#pragma once
// Pictures of a tree. Every renderer draws the statuses of the latest tick:
//   Sequence: a box "→"   Fallback: a box "?"   Condition: an ellipse   Action: a rectangle
//   green = success, red = failure, yellow = running, grey = idle (not ticked).

#include <functional>
#include <string>

#include "llmbt/bt/tree.hpp"

namespace llmbt::bt {

struct RenderOptions {
  /// The text of a leaf; by default Leaf::label(), e.g. `Pick(object_3)`. A caller that knows
  /// the semantic map can show names instead of ids.
  std::function<std::string(const Leaf&)> label;
  /// Marked nodes get a thick blue outline (the failed condition, an inserted subtree's root).
  std::function<bool(const Node&)> highlight;
  bool show_ids = false;  ///< append `#id` to every node
  bool color = false;     ///< text only: ANSI colors for statuses
};

/// Graphviz DOT, as text: llmbt/render/graphviz.hpp lays it out (the render component).
std::string to_dot(const Tree& tree, const RenderOptions& options = {});

/// A compact rendering for terminals, one node a line:
///   → ✗
///   ├─ ? ✗
///   │  ├─ On(object_1, position_12) ✗
///   │  └─ [Place(object_1, position_12)]
std::string to_text(const Tree& tree, const RenderOptions& options = {});

}  // namespace llmbt::bt
