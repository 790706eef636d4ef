#include "llmbt/bt/node.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace llmbt::bt {
namespace {

bool is_identifier(std::string_view s) {
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  return !s.empty() && letter(s.front()) &&
         std::all_of(s.begin(), s.end(), [&](char c) { return letter(c) || digit(c) || c == '_'; });
}

// BehaviorTree.CPP reads a port value `{key}` (spaces around allowed) or `=` as a blackboard
// entry, not as text; control characters do not survive XML attribute normalisation.
bool is_literal(std::string_view value) {
  if (std::any_of(value.begin(), value.end(), [](char c) { return c >= 0 && c < 0x20; }))
    return false;
  const auto first = value.find_first_not_of(' ');
  const auto last = value.find_last_not_of(' ');
  if (first == std::string_view::npos) return true;
  const auto trimmed = value.substr(first, last - first + 1);
  if (trimmed == "=") return false;
  return !(trimmed.size() >= 3 && trimmed.front() == '{' && trimmed.back() == '}');
}

// Node IDs that BehaviorTree.CPP 4 registers itself (and Groot2 knows): a leaf with one of
// these types would clash with the built-in node when the XML is loaded.
constexpr std::array kBuiltinTypes = {"AlwaysFailure",
                                      "AlwaysSuccess",
                                      "Delay",
                                      "Fallback",
                                      "ForceFailure",
                                      "ForceSuccess",
                                      "IfThenElse",
                                      "Inverter",
                                      "KeepRunningUntilFailure",
                                      "LoopBool",
                                      "LoopDouble",
                                      "LoopInt",
                                      "LoopString",
                                      "ManualSelector",
                                      "Parallel",
                                      "ParallelAll",
                                      "Precondition",
                                      "ReactiveFallback",
                                      "ReactiveSequence",
                                      "Repeat",
                                      "RetryUntilSuccessful",
                                      "RunOnce",
                                      "Script",
                                      "ScriptCondition",
                                      "Sequence",
                                      "SequenceWithMemory",
                                      "SetBlackboard",
                                      "SkipUnlessUpdated",
                                      "Sleep",
                                      "SubTree",
                                      "Switch2",
                                      "Switch3",
                                      "Switch4",
                                      "Switch5",
                                      "Switch6",
                                      "Timeout",
                                      "TryCatch",
                                      "UnsetBlackboard",
                                      "WaitValueUpdate",
                                      "WasEntryUpdated",
                                      "WhileDoElse",
                                      "EntryUpdatedAction",
                                      "EntryUpdatedDecorator",
                                      "TestNode"};

}  // namespace

std::string_view to_string(NodeKind kind) {
  switch (kind) {
    case NodeKind::Sequence:
      return "Sequence";
    case NodeKind::Fallback:
      return "Fallback";
    case NodeKind::Condition:
      return "Condition";
    case NodeKind::Action:
      return "Action";
  }
  return "?";
}

Status Node::tick(TickContext& context) {
  status_ = on_tick(context);
  return status_;
}

void Node::halt() {
  if (status_ == Status::Idle) return;  // an Idle node has an Idle subtree: nothing runs there
  on_halt();
  for (auto& child : children_) child->halt();
  status_ = Status::Idle;
}

void Control::add(std::unique_ptr<Node> child) { insert_child(children_.size(), std::move(child)); }

void Control::insert_child(std::size_t position, std::unique_ptr<Node> child) {
  if (!child) throw std::invalid_argument("a control node cannot hold a null child");
  if (position > children_.size()) throw std::out_of_range("child position past the end");
  child->parent_ = this;
  children_.insert(children_.begin() + static_cast<std::ptrdiff_t>(position), std::move(child));
}

std::unique_ptr<Node> Control::take_child(std::size_t position) {
  auto child = std::move(children_.at(position));
  children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(position));
  child->parent_ = nullptr;
  return child;
}

Status Control::tick_until_not(Status go_on, TickContext& context) {
  for (std::size_t i = 0; i < children_.size(); ++i) {
    const Status s = children_[i]->tick(context);
    if (s != go_on) {
      halt_children_from(i + 1);
      return s;
    }
  }
  return go_on;
}

void Control::halt_children_from(std::size_t first) {
  for (std::size_t i = first; i < children_.size(); ++i) children_[i]->halt();
}

Leaf::Leaf(NodeKind kind, std::string type, std::vector<Port> ports)
    : Node(kind), type_(std::move(type)), ports_(std::move(ports)) {
  validate(type_, ports_);
}

void Leaf::validate(const std::string& type, const std::vector<Port>& ports) {
  if (!is_identifier(type))
    throw std::invalid_argument("leaf type '" + type +
                                "' must start with a letter and hold only letters, digits, _");
  if (std::find(kBuiltinTypes.begin(), kBuiltinTypes.end(), type) != kBuiltinTypes.end())
    throw std::invalid_argument("leaf type '" + type + "' is a built-in BehaviorTree.CPP node");
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const std::string& name = ports[i].name;
    if (!is_identifier(name) || name == "name" || name == "ID")
      throw std::invalid_argument("port '" + name + "' of " + type +
                                  ": a port name starts with a letter, holds only letters, "
                                  "digits and _, and is not 'name' or 'ID'");
    for (std::size_t j = 0; j < i; ++j)
      if (ports[j].name == name)
        throw std::invalid_argument("port '" + name + "' of " + type + " appears twice");
    if (!is_literal(ports[i].value))
      throw std::invalid_argument("port '" + name + "' of " + type + " has value '" +
                                  ports[i].value +
                                  "', which BehaviorTree.CPP would read as a blackboard entry "
                                  "or which holds a control character");
  }
}

const std::string* Leaf::port(std::string_view name) const {
  for (const Port& p : ports_)
    if (p.name == name) return &p.value;
  return nullptr;
}

std::string Leaf::label() const {
  std::string text = type_ + "(";
  for (std::size_t i = 0; i < ports_.size(); ++i) {
    if (i > 0) text += ", ";
    text += ports_[i].value;
  }
  return text + ")";
}

Status Condition::on_tick(TickContext& context) {
  if (context.executor.check(*this)) return Status::Success;
  context.last_failure = this;
  return Status::Failure;
}

Status Action::on_tick(TickContext& context) {
  const bool resuming = status() == Status::Running;
  if (!resuming) running_on_ = &context.executor;
  const Status s = resuming ? running_on_->resume(*this) : running_on_->start(*this);
  if (s == Status::Idle)
    throw std::logic_error("the executor of " + label() + " returned Idle from a tick");
  if (s == Status::Failure) context.last_failure = this;
  return s;
}

void Action::on_halt() {
  if (status() == Status::Running) running_on_->halt(*this);
}

const Condition* expanded_condition(const Node& node) {
  if (node.kind() != NodeKind::Fallback || !static_cast<const Fallback&>(node).is_expansion() ||
      node.children().empty() || node.children().front()->kind() != NodeKind::Condition)
    return nullptr;
  return static_cast<const Condition*>(node.children().front().get());
}

std::unique_ptr<Condition> condition(std::string type, std::vector<Port> ports) {
  return std::make_unique<Condition>(std::move(type), std::move(ports));
}

std::unique_ptr<Action> action(std::string type, std::vector<Port> ports) {
  return std::make_unique<Action>(std::move(type), std::move(ports));
}

}  // namespace llmbt::bt
