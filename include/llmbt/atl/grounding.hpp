#pragma once
// Grounding action templates against the current world: which actions, with which arguments,
// would achieve a failed condition now.

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "llmbt/atl/atl.hpp"

namespace llmbt::atl {

/// What grounding reads from the world: its entities and the truth of conditions.
struct WorldView {
  const map::SemanticMap& map;
  std::function<bool(const Atom&)> holds;
  /// For parameters the condition does not bind, ids to choose late, by penalty (absent: 0):
  /// the task's goals name places and objects that a held object or an obstacle should not be
  /// set down on or taken from.
  std::map<std::string, int> penalty;
  /// Conditions that hold and that the tree relies on (the `where` terms of the actions the
  /// condition serves, say): a choice whose `del` would make one false comes after every other,
  /// so that PutDown does not take the free spot the MoveAway it makes room for is to use.
  std::set<Atom> keep;
  /// How often each grounded action has started since the goals last made progress: among
  /// choices that complete an action, the least started comes first, so that a choice that
  /// led round in a circle is not made again while another is left.
  std::map<Atom, int> started;
  /// Goals of the task that hold: an alternative whose `del` would make one false is left out
  /// while another is left (in a Fallback it would run as soon as its preconditions hold).
  std::set<Atom> held_goals = {};
  /// Objects the task's goals are about. A choice that sets one down where it undoes a held goal
  /// undoes that goal only for a while (the object will be moved again), which is better than
  /// taking the spot an action the tree waits for is to use.
  std::set<std::string> goal_objects = {};
  /// Free parameters farthest from the action's first bound argument first: another way of
  /// choosing, for a run that tries again.
  bool far_first = false;
};

struct GroundedAction {
  const ActionTemplate* source;
  Atom action;
  std::vector<Atom> pre;
  double cost;
};

struct Achievers {
  std::vector<GroundedAction> actions;  ///< cheapest first; ties keep the library's order
  std::vector<std::string> rejected;    ///< why each matching template did not ground
  std::vector<Atom> spared;             ///< held goals an alternative was left out for
};

/// Every action whose `post` contains `condition`, grounded: the condition binds some
/// parameters; each other parameter takes the first entity of its type (the least started
/// action first, then one whose `del` undoes a kept condition last, then lowest penalty first, then
/// nearest to the action's first bound argument, then in map order) for which every `where` term
/// holds. A template whose free parameters no entity satisfies is rejected with a reason.
Achievers achievers(const Library& library, const Atom& condition, const WorldView& world);

}  // namespace llmbt::atl
