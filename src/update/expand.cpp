#include "llmbt/update/expand.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace llmbt::update {
namespace {

template <class Params>
std::vector<bt::Port> ports_for(const Params& params, const atl::Atom& atom, const char* what) {
  if (params.size() != atom.args.size())
    throw std::invalid_argument(atom.text() + ": the " + what + " takes " +
                                std::to_string(params.size()) + " arguments");
  std::vector<bt::Port> ports;
  for (std::size_t i = 0; i < params.size(); ++i) ports.push_back({params[i].name, atom.args[i]});
  return ports;
}

void collect_failed(const bt::Node& node, std::vector<const bt::Leaf*>& out) {
  if (node.status() != bt::Status::Failure) return;
  if (node.is_leaf()) {
    out.push_back(static_cast<const bt::Leaf*>(&node));
    return;
  }
  const auto& children = node.children();
  if (node.kind() == bt::NodeKind::Sequence) {
    // After a Failure at child i the later children were halted: one child failed.
    for (const auto& child : children)
      if (child->status() == bt::Status::Failure) return collect_failed(*child, out);
    return;
  }
  // An expansion's first child is the condition it expands, expanded already.
  const bool expands = bt::expanded_condition(node) && children.size() > 1;
  for (std::size_t i = expands ? 1 : 0; i < children.size(); ++i) collect_failed(*children[i], out);
}

std::vector<const bt::Node*> ancestors_of(const bt::Node& node) {
  std::vector<const bt::Node*> chain;
  for (const bt::Node* n = &node; n; n = n->parent()) chain.push_back(n);
  return chain;  // node first, root last
}

// The lowest common ancestor of a and b, and its child that contains a.
std::pair<const bt::Node*, const bt::Node*> common_ancestor(const bt::Node& a, const bt::Node& b) {
  const auto up_a = ancestors_of(a);
  const auto up_b = ancestors_of(b);
  const std::set<const bt::Node*> of_b(up_b.begin(), up_b.end());
  for (std::size_t i = 1; i < up_a.size(); ++i)
    if (of_b.count(up_a[i])) return {up_a[i], up_a[i - 1]};
  return {nullptr, nullptr};
}

}  // namespace

std::unique_ptr<bt::Condition> make_condition(const atl::Library& library, const atl::Atom& atom) {
  const atl::Predicate* p = library.find_predicate(atom.name);
  if (!p) throw std::invalid_argument("unknown predicate " + atom.name);
  return bt::condition(atom.name, ports_for(p->params, atom, "predicate"));
}

std::unique_ptr<bt::Action> make_action(const atl::Library& library, const atl::Atom& atom) {
  const atl::ActionTemplate* a = library.find_action(atom.name);
  if (!a) throw std::invalid_argument("unknown action " + atom.name);
  return bt::action(atom.name, ports_for(a->params, atom, "action"));
}

atl::Atom atom_of(const bt::Leaf& leaf) {
  atl::Atom atom{leaf.type(), {}};
  for (const auto& port : leaf.ports()) atom.args.push_back(port.value);
  return atom;
}

bool about_robot(const atl::Library& library, const atl::Atom& goal) {
  const atl::Predicate* p = library.find_predicate(goal.name);
  return p && p->about_robot;
}

std::unique_ptr<bt::Node> goal_sequence(const atl::Library& library,
                                        const std::vector<atl::Atom>& goals) {
  if (goals.empty()) throw std::invalid_argument("a task needs at least one goal");
  auto root = std::make_unique<bt::Sequence>();
  for (bool robot : {false, true})
    for (const auto& goal : goals)
      if (about_robot(library, goal) == robot) root->add(make_condition(library, goal));
  return root;
}

bt::Tree initial_tree(const atl::Library& library, const std::vector<atl::Atom>& goals) {
  return bt::Tree(goal_sequence(library, goals));
}

std::vector<const bt::Condition*> higher_priority_holding(const bt::Tree& tree,
                                                          const bt::Node& failed) {
  std::vector<const bt::Condition*> out;
  bool reached = false;
  tree.visit([&](const bt::Node& n, int) {
    if (&n == &failed) reached = true;
    if (!reached && n.kind() == bt::NodeKind::Condition && n.status() == bt::Status::Success)
      out.push_back(static_cast<const bt::Condition*>(&n));
  });
  return out;
}

std::vector<const bt::Leaf*> failed_leaves(const bt::Tree& tree) {
  std::vector<const bt::Leaf*> out;
  collect_failed(tree.root(), out);
  return out;
}

std::vector<std::unique_ptr<bt::Node>> Expansion::alternatives(const atl::Library& library) const {
  std::vector<std::unique_ptr<bt::Node>> out;
  for (const auto& grounded : actions) {
    auto act = make_action(library, grounded.action);
    if (grounded.pre.empty()) {
      out.push_back(std::move(act));
      continue;
    }
    auto seq = std::make_unique<bt::Sequence>();
    for (const auto& pre : grounded.pre) seq->add(make_condition(library, pre));
    seq->add(std::move(act));
    out.push_back(std::move(seq));
  }
  return out;
}

Expansion expand(const atl::Library& library, const atl::Atom& failed,
                 const atl::WorldView& world) {
  atl::Achievers found = atl::achievers(library, failed, world);
  return Expansion{failed, std::move(found.actions), std::move(found.rejected),
                   std::move(found.spared)};
}

Insertion insert(bt::Tree& tree, const atl::Library& library, bt::NodeId failed_id,
                 const Expansion& expansion) {
  const bt::Node* failed = tree.find(failed_id);
  if (!failed || failed->kind() != bt::NodeKind::Condition)
    throw std::invalid_argument("insert: node " + std::to_string(failed_id) + " is no condition");
  if (expansion.actions.empty())
    throw std::invalid_argument("insert: " + expansion.condition.text() + " has no alternatives");

  std::set<std::string> new_types;
  for (const auto& grounded : expansion.actions)
    for (const auto& pre : grounded.pre) new_types.insert(library.find_predicate(pre.name)->type);

  // C_t: higher-priority conditions that hold and share a type with the new preconditions,
  // where they come first in a Sequence (a Fallback would not reach c_f while they hold).
  std::vector<const bt::Condition*> conflicts;
  for (const bt::Condition* h : higher_priority_holding(tree, *failed)) {
    const auto [ancestor, branch] = common_ancestor(*h, *failed);
    if (ancestor && ancestor->kind() == bt::NodeKind::Sequence &&
        new_types.count(library.find_predicate(h->type())->type))
      conflicts.push_back(h);
  }

  if (conflicts.empty()) {
    auto fallback = std::make_unique<bt::Fallback>(bt::Fallback::Role::Expansion);
    for (auto& alternative : expansion.alternatives(library)) fallback->add(std::move(alternative));
    const bt::Node& placed = tree.wrap(failed_id, std::move(fallback), 0);
    return {Insertion::Mode::Replaced, placed.id(), {}, 0};
  }

  // Before the earliest conflict, in the Sequence that holds it and c_f; c_f stays in place.
  const auto [sequence, branch] = common_ancestor(*conflicts.front(), *failed);
  const auto& siblings = sequence->children();
  std::size_t position = 0;
  while (siblings[position].get() != branch) ++position;
  auto fallback = std::make_unique<bt::Fallback>(bt::Fallback::Role::Expansion);
  fallback->add(make_condition(library, expansion.condition));
  for (auto& alternative : expansion.alternatives(library)) fallback->add(std::move(alternative));
  const bt::Node& placed = tree.insert(sequence->id(), position, std::move(fallback));
  Insertion result{Insertion::Mode::InsertedBefore, placed.id(), {}, sequence->id()};
  for (const auto* c : conflicts) result.conflicts.push_back(c->id());
  return result;
}

}  // namespace llmbt::update
