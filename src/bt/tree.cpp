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

// Everything that can throw is checked before the tree changes.
const Node& Tree::replace(NodeId target, std::unique_ptr<Node> subtree) {
  Node& old_node = mutable_node(target);
  if (!subtree) throw std::invalid_argument("the replacement of a node cannot be empty");
  check_new(*subtree);
  return put_in_place(old_node, std::move(subtree));
}

const Node& Tree::wrap(NodeId target, std::unique_ptr<Node> wrapper, std::size_t position) {
  Node& old_node = mutable_node(target);
  if (!wrapper || wrapper->is_leaf())
    throw std::invalid_argument("a node can only be wrapped in a control node");
  auto& control = static_cast<Control&>(*wrapper);
  if (position > control.children().size())
    throw std::invalid_argument("wrap: position " + std::to_string(position) +
                                " is past the wrapper's children");
  check_new(*wrapper);
  Control* parent = static_cast<Control*>(old_node.parent());
  const std::size_t at = parent ? position_in(*parent, old_node) : 0;
  old_node.halt();
  failure_cause_ = nullptr;  // it may point into the subtree being moved
  disown(old_node);          // adopt() indexes it again, with the wrapper
  std::unique_ptr<Node> old = parent ? parent->take_child(at) : std::move(root_);
  control.insert_child(position, std::move(old));
  Node& placed = *wrapper;
  if (parent)
    parent->insert_child(at, std::move(wrapper));
  else
    root_ = std::move(wrapper);
  adopt(placed);
  return placed;
}

std::size_t Tree::position_in(const Control& parent, const Node& child) {
  std::size_t at = 0;
  while (parent.children()[at].get() != &child) ++at;
  return at;
}

const Node& Tree::put_in_place(Node& old_node, std::unique_ptr<Node> subtree) {
  old_node.halt();
  failure_cause_ = nullptr;  // it may point into the subtree being replaced
  disown(old_node);
  Control* parent = static_cast<Control*>(old_node.parent());
  Node& placed = *subtree;
  if (parent) {
    const std::size_t at = position_in(*parent, old_node);
    parent->take_child(at);
    parent->insert_child(at, std::move(subtree));
  } else {
    root_ = std::move(subtree);
  }
  adopt(placed);
  return placed;
}

const Node& Tree::insert(NodeId parent_id, std::size_t position, std::unique_ptr<Node> subtree) {
  Node& parent = mutable_node(parent_id);
  if (parent.is_leaf())
    throw std::invalid_argument("cannot insert under leaf " + static_cast<Leaf&>(parent).label());
  if (!subtree) throw std::invalid_argument("cannot insert an empty subtree");
  check_new(*subtree);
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
  parent.take_child(position_in(parent, node));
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

void Tree::check_new(const Node& subtree) const {
  if (subtree.id_ != 0 && index_.count(subtree.id_) != 0)
    throw std::invalid_argument("node id " + std::to_string(subtree.id_) +
                                " is already in the tree");
  for (const auto& child : subtree.children()) check_new(*child);
}

void Tree::disown(const Node& subtree) {
  index_.erase(subtree.id_);
  for (const auto& child : subtree.children()) disown(*child);
}

}  // namespace llmbt::bt
