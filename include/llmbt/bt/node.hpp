#pragma once
// The nodes of a behavior tree. One class per node type:
//
//   Sequence   reactive: ticks its children left to right at every tick; stops at the first
//              child that returns Running or Failure and returns that; Success when all succeed.
//   Fallback   reactive: ticks its children left to right at every tick; stops at the first
//              child that returns Running or Success and returns that; Failure when all fail.
//   Condition  a grounded check, `On(object_3, position_12)`: Success or Failure, never Running.
//   Action     a grounded action, `Pick(object_3)`, that may run over many ticks.
//
// Lifecycle. A node's status() is what it returned at the latest tick. Whenever a control
// node stops early at child i, it halts every child after i, so an action that was Running
// there stops (its executor is told) and every node that was not ticked reads Idle. Hence a
// higher-priority branch that starts running preempts whatever ran after it, and the statuses
// of a tree always picture exactly its latest tick.
//
// Leaves do not know how to check or act: a LeafExecutor (a world, a robot, a test script)
// passed to each tick does. Each node has an id, unique in its Tree and stable under the
// Tree's mutations; 0 until the node joins a tree.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/bt/status.hpp"

namespace llmbt::bt {

using NodeId = std::uint32_t;

enum class NodeKind { Sequence, Fallback, Condition, Action };

class Node;
class Leaf;
class Condition;
class Action;

/// Carries out leaves for a tree. An action's start() is called at the tick where it becomes
/// active, resume() at each later tick while it is Running, halt() when it is preempted.
class LeafExecutor {
 public:
  virtual ~LeafExecutor() = default;
  virtual bool check(const Condition& condition) = 0;
  virtual Status start(const Action& action) = 0;
  virtual Status resume(const Action& action) = 0;
  virtual void halt(const Action& action) = 0;
};

/// State shared by one tick of a tree.
struct TickContext {
  LeafExecutor& executor;
  /// The leaf that returned Failure most recently in this tick. When the root fails, this is
  /// the leaf whose Failure made it fail: a failing Sequence stops at its failing child and a
  /// failing Fallback has just seen its last child fail, so the cause is always the last leaf
  /// to fail.
  const Leaf* last_failure = nullptr;
};

class Node {
 public:
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  NodeKind kind() const { return kind_; }
  NodeId id() const { return id_; }
  Status status() const { return status_; }
  Node* parent() const { return parent_; }
  const std::vector<std::unique_ptr<Node>>& children() const { return children_; }
  bool is_leaf() const { return kind_ == NodeKind::Condition || kind_ == NodeKind::Action; }

  /// The optional instance name (BehaviorTree.CPP's `name` attribute), for display only.
  const std::string& name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }

  Status tick(TickContext& context);
  /// Stops this subtree: every Running action in it is halted, every node in it becomes Idle.
  void halt();

 protected:
  explicit Node(NodeKind kind) : kind_(kind) {}
  virtual Status on_tick(TickContext& context) = 0;
  virtual void on_halt() {}

  std::vector<std::unique_ptr<Node>> children_;

 private:
  friend class Tree;
  friend class Control;

  NodeKind kind_;
  NodeId id_ = 0;
  Status status_ = Status::Idle;
  Node* parent_ = nullptr;
  std::string name_;
};

/// Sequence and Fallback. Children are added at construction or through Tree's mutations.
class Control : public Node {
 public:
  void add(std::unique_ptr<Node> child);

 protected:
  using Node::Node;
  /// Ticks the children in order until one returns something other than `go_on`; halts the
  /// children after that one and returns its status, or `go_on` when every child returned it.
  Status tick_until_not(Status go_on, TickContext& context);
  void halt_children_from(std::size_t first);

 private:
  friend class Tree;
  void insert_child(std::size_t position, std::unique_ptr<Node> child);
  std::unique_ptr<Node> take_child(std::size_t position);
};

class Sequence final : public Control {
 public:
  Sequence() : Control(NodeKind::Sequence) {}

 private:
  Status on_tick(TickContext& context) override { return tick_until_not(Status::Success, context); }
};

/// An expansion is the Fallback(c, ways to achieve c) that BTs Update builds for a condition c,
/// its first child. The mark says so, so that a hand-written Fallback of that shape is not taken
/// for one; the XML keeps it as `_expansion="true"`, an attribute BehaviorTree.CPP stores and
/// ignores.
class Fallback final : public Control {
 public:
  enum class Role { Plain, Expansion };
  explicit Fallback(Role role = Role::Plain) : Control(NodeKind::Fallback), role_(role) {}
  bool is_expansion() const { return role_ == Role::Expansion; }

 private:
  Status on_tick(TickContext& context) override { return tick_until_not(Status::Failure, context); }

  Role role_;
};

/// The condition an expansion expands (its first child), or nullptr for any other node.
const Condition* expanded_condition(const Node& node);

/// A named input of a leaf: `object="object_3"`. Names start with a letter and contain only
/// letters, digits and `_` (BehaviorTree.CPP's rule, minus its reserved names).
struct Port {
  std::string name;
  std::string value;
  bool operator==(const Port&) const = default;
};

/// A grounded condition or action: a type (`On`, `Pick`) and its ports, in order.
class Leaf : public Node {
 public:
  const std::string& type() const { return type_; }
  const std::vector<Port>& ports() const { return ports_; }
  /// The value of the named port, or nullptr.
  const std::string* port(std::string_view name) const;
  /// `On(object_3, position_12)`: the type and the port values in order.
  std::string label() const;

  /// Throws std::invalid_argument unless `type` and every port name is one BehaviorTree.CPP
  /// and Groot2 accept (see node.cpp for the exact rule).
  static void validate(const std::string& type, const std::vector<Port>& ports);

 protected:
  Leaf(NodeKind kind, std::string type, std::vector<Port> ports);

 private:
  std::string type_;
  std::vector<Port> ports_;
};

class Condition final : public Leaf {
 public:
  Condition(std::string type, std::vector<Port> ports)
      : Leaf(NodeKind::Condition, std::move(type), std::move(ports)) {}

 private:
  Status on_tick(TickContext& context) override;
};

class Action final : public Leaf {
 public:
  Action(std::string type, std::vector<Port> ports)
      : Leaf(NodeKind::Action, std::move(type), std::move(ports)) {}

 private:
  Status on_tick(TickContext& context) override;
  void on_halt() override;

  LeafExecutor* running_on_ = nullptr;  ///< the executor that started the current run
};

/// Building idioms: sequence(condition("On", {{"object", "a"}, {"place", "p"}}), action(...)).
std::unique_ptr<Condition> condition(std::string type, std::vector<Port> ports = {});
std::unique_ptr<Action> action(std::string type, std::vector<Port> ports = {});

template <class ControlType, class... Children>
std::unique_ptr<ControlType> control(Children&&... children) {
  auto node = std::make_unique<ControlType>();
  (node->add(std::forward<Children>(children)), ...);
  return node;
}
template <class... Children>
std::unique_ptr<Sequence> sequence(Children&&... children) {
  return control<Sequence>(std::forward<Children>(children)...);
}
template <class... Children>
std::unique_ptr<Fallback> fallback(Children&&... children) {
  return control<Fallback>(std::forward<Children>(children)...);
}

std::string_view to_string(NodeKind kind);

}  // namespace llmbt::bt
