#pragma once
// The steps of the BTs Update algorithm (paper, Algorithm 1), each usable on its own:
//
//   initial_tree     the goal conditions in one Sequence
//   failed_leaves    GetFailedNode: the leaves whose Failure failed the root, in the order to try
//   higher_priority_holding  HigherPriorityNodes: the conditions that held before c_f
//   expand           Expand(c_f): every action whose post holds c_f, grounded, cheapest first
//   insert           Insert: replace c_f by Fallback(c_f, alternatives), or, when a condition
//                    that holds with higher priority shares a conflict type with the new
//                    preconditions, put Fallback(copy of c_f, alternatives) before it
//
// update_loop.hpp runs them until the task succeeds or a bound ends it.

#include <memory>
#include <string>
#include <vector>

#include "llmbt/atl/grounding.hpp"
#include "llmbt/bt/tree.hpp"

namespace llmbt::update {

/// The bt leaf for a grounded condition or action; its ports are named after the ATL
/// parameters. Throws std::invalid_argument for a name the library does not know.
std::unique_ptr<bt::Condition> make_condition(const atl::Library& library, const atl::Atom& atom);
std::unique_ptr<bt::Action> make_action(const atl::Library& library, const atl::Atom& atom);
/// The grounded atom a leaf stands for: its type and its port values in order.
atl::Atom atom_of(const bt::Leaf& leaf);

/// The goals in one Sequence, those whose predicate is `about_robot` (Holding, Near) after the
/// others in their given order: the robot picks up or drives last, once the world is set.
bt::Tree initial_tree(const atl::Library& library, const std::vector<atl::Atom>& goals);
/// The root of that tree, to put in place of another's.
std::unique_ptr<bt::Node> goal_sequence(const atl::Library& library,
                                        const std::vector<atl::Atom>& goals);
/// Whether the goal's predicate is declared `robot: true` in the library.
bool about_robot(const atl::Library& library, const atl::Atom& goal);

/// GetFailedNode after a tick that returned Failure, read from the statuses of that tick:
/// a failed Sequence leads to its failed child; a failed Fallback that expands a condition
/// leads to its alternatives in order (cheapest first), never back to the expanded condition.
std::vector<const bt::Leaf*> failed_leaves(const bt::Tree& tree);

/// The conditions that returned Success before `failed` in the latest tick (depth-first order):
/// the higher-priority conditions of Algorithm 1's HigherPriorityNodes, which Insert checks for
/// conflicts and whose truth an expansion of `failed` should keep.
std::vector<const bt::Condition*> higher_priority_holding(const bt::Tree& tree,
                                                          const bt::Node& failed);

struct Expansion {
  atl::Atom condition;
  std::vector<atl::GroundedAction> actions;  ///< cheapest first; empty: unachievable
  std::vector<std::string> rejected;         ///< why other templates did not ground
  std::vector<atl::Atom> spared;             ///< held goals an alternative was left out for
  /// Fallback children after c_f: Sequence(pre..., action), or the action alone without pre.
  std::vector<std::unique_ptr<bt::Node>> alternatives(const atl::Library& library) const;
};

Expansion expand(const atl::Library& library, const atl::Atom& failed, const atl::WorldView& world);

struct Insertion {
  enum class Mode { Replaced, InsertedBefore } mode;
  bt::NodeId subtree = 0;             ///< the new Fallback
  std::vector<bt::NodeId> conflicts;  ///< the higher-priority conditions it went before
  bt::NodeId parent = 0;              ///< InsertedBefore: the Sequence it went into
};

/// Inserts the expansion of the condition node `failed` (which must be in `tree`).
Insertion insert(bt::Tree& tree, const atl::Library& library, bt::NodeId failed,
                 const Expansion& expansion);

}  // namespace llmbt::update
