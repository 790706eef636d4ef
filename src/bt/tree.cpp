#include "llmbt/bt/tree.hpp"

#include <stdexcept>
#include <string>

namespace llmbt::bt {

void visit(const Node& root, const std::function<void(const Node&, int)>& visitor, int depth) {
  visitor(root, depth);
  for (const auto& child : root.children()) visit(*child, visitor, depth + 1);
}

Tree::Tree(std::unique_ptr<Node> root) : root_(std::move(root)) {
  if (!root_) throw std::invalid_argument("a tree needs a root");
  adopt(*root_);
}

Status Tree::tick(LeafExecutor& executor) {
  TickContext context{executor};
  const Status s = root_->tick(context);
  ++ticks_;
  failure_cause_ = s == Status::Failure ? context.last_failure : nullptr;
  return s;
}

const Node* Tree::find(NodeId id) const {
  auto it = index_.find(id);
  return it == index_.end() ? nullptr : it->second;
}

Node& Tree::mutable_node(NodeId id) {
  auto it = index_.find(id);
  if (it == index_.end())
    throw std::invalid_argument("no node with id " + std::to_string(id) + " in the tree");
  return *it->second;
}

const Node& Tree::replace(NodeId target, const Builder& build) {
  Node& old_node = mutable_node(target);
  old_node.halt();
  failure_cause_ = nullptr;  // it may point into the subtree being replaced
  disown(old_node);

  Control* parent = static_cast<Control*>(old_node.parent());
  std::size_t position = 0;
  std::unique_ptr<Node> old;
  if (parent) {
    while (parent->children()[position].get() != &old_node) ++position;
    old = parent->take_child(position);
  } else {
    old = std::move(root_);
  }

  std::unique_ptr<Node> fresh = build(std::move(old));
  if (!fresh) throw std::invalid_argument("the replacement of a node cannot be empty");
  Node& placed = *fresh;
  if (parent)
    parent->insert_child(position, std::move(fresh));
  else
    root_ = std::move(fresh);
  adopt(placed);
  return placed;
}

const Node& Tree::replace(NodeId target, std::unique_ptr<Node> subtree) {
  return replace(target, [&](std::unique_ptr<Node>) { return std::move(subtree); });
}

const Node& Tree::insert(NodeId parent_id, std::size_t position, std::unique_ptr<Node> subtree) {
  Node& parent = mutable_node(parent_id);
  if (parent.is_leaf())
    throw std::invalid_argument("cannot insert under leaf " + static_cast<Leaf&>(parent).label());
  if (!subtree) throw std::invalid_argument("cannot insert an empty subtree");
  Node& placed = *subtree;
  static_cast<Control&>(parent).insert_child(position, std::move(subtree));
  adopt(placed);
  return placed;
}

void Tree::remove(NodeId node_id) {
  Node& node = mutable_node(node_id);
  if (!node.parent()) throw std::invalid_argument("the root cannot be removed");
  node.halt();
  failure_cause_ = nullptr;
  disown(node);
  auto& parent = static_cast<Control&>(*node.parent());
  std::size_t at = 0;
  while (parent.children()[at].get() != &node) ++at;
  parent.take_child(at);
}

void Tree::visit(const std::function<void(const Node&, int)>& visitor) const {
  bt::visit(*root_, visitor);
}

void Tree::adopt(Node& subtree) {
  if (subtree.id_ == 0) {
    subtree.id_ = next_id_++;
  } else if (index_.count(subtree.id_) != 0) {
    throw std::invalid_argument("node id " + std::to_string(subtree.id_) +
                                " is already in the tree");
  } else if (subtree.id_ >= next_id_) {
    next_id_ = subtree.id_ + 1;
  }
  index_[subtree.id_] = &subtree;
  for (auto& child : subtree.children_) adopt(*child);
}

void Tree::disown(const Node& subtree) {
  index_.erase(subtree.id_);
  for (const auto& child : subtree.children()) disown(*child);
}

}  // namespace llmbt::bt
