#pragma once
// A behavior tree: the root, the ids of its nodes, ticking, failure attribution and the
// mutations the BTs Update algorithm needs (replace a node by a subtree, insert a subtree).
//
// Identity. Every node gets an id when it joins the tree; ids are never reused, and a
// mutation leaves the ids of every node it does not create untouched — also of a node it
// moves, like the failed condition that Expand wraps into a new Fallback.

#include <cstdint>
#include <functional>
#include <memory>
#include <unordered_map>

#include "llmbt/bt/node.hpp"

namespace llmbt::bt {

class Tree {
 public:
  explicit Tree(std::unique_ptr<Node> root);

  const Node& root() const { return *root_; }
  std::size_t size() const { return index_.size(); }

  /// One tick from the root. Returns the root's status.
  Status tick(LeafExecutor& executor);
  Status status() const { return root_->status(); }
  std::uint64_t tick_count() const { return ticks_; }
  /// After a tick that returned Failure: the leaf whose Failure made the root fail (a
  /// Condition, or an Action that failed). nullptr after any other tick.
  const Leaf* failure_cause() const { return failure_cause_; }

  /// Halts every running action; the whole tree becomes Idle.
  void halt() { root_->halt(); }

  const Node* find(NodeId id) const;

  /// Puts `subtree`, built beforehand, in the place of the node `target`, which is halted and
  /// dropped with its ids. Returns the new subtree's root. Throws std::invalid_argument for an
  /// unknown id or a null subtree, and then the tree is as it was.
  const Node& replace(NodeId target, std::unique_ptr<Node> subtree);
  /// Puts the control node `wrapper`, built beforehand, in the place of `target`, and `target`
  /// (halted, keeping its id) in `wrapper` as child number `position`: Expand's
  /// Fallback(c_f, ...). Returns the wrapper. Throws std::invalid_argument for an unknown id, a
  /// null or leaf wrapper, or a position past its children, and then the tree is as it was.
  const Node& wrap(NodeId target, std::unique_ptr<Node> wrapper, std::size_t position = 0);

  /// Inserts `subtree` as child number `position` of the control node `parent` (position ==
  /// number of children appends). Nothing is halted: if the new subtree runs, the reactive
  /// parent halts what ran after it at that tick.
  const Node& insert(NodeId parent, std::size_t position, std::unique_ptr<Node> subtree);

  /// Removes the subtree `node` (halted first) and forgets its ids. Throws
  /// std::invalid_argument for an unknown id or the root.
  void remove(NodeId node);

  /// Lowest-level access for visitors and renderers: every node in depth-first pre-order.
  void visit(const std::function<void(const Node&, int depth)>& visitor) const;

 private:
  void adopt(Node& subtree);  ///< gives ids to new nodes and indexes the subtree
  void disown(const Node& subtree);
  void check_new(const Node& subtree) const;  ///< throws when one of its ids is in the tree
  const Node& put_in_place(Node& old_node, std::unique_ptr<Node> subtree);
  static std::size_t position_in(const Control& parent, const Node& child);
  Node& mutable_node(NodeId id);

  std::unique_ptr<Node> root_;
  std::unordered_map<NodeId, Node*> index_;
  NodeId next_id_ = 1;
  std::uint64_t ticks_ = 0;
  const Leaf* failure_cause_ = nullptr;
};

/// Depth-first pre-order walk of a subtree, for code that holds a node but not its tree.
void visit(const Node& root, const std::function<void(const Node&, int depth)>& visitor,
           int depth = 0);

}  // namespace llmbt::bt
