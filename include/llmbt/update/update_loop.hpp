#pragma once
// BTs Update (paper, Algorithm 1): tick the tree against the world; whenever it fails, find
// the failed condition, Expand it and Insert the result; stop at Success or at a bound.
//
//   while R != Success:  R <- Execute(T)
//                        if R = Failure: c_f <- GetFailedNode(T); T <- Insert(T, Expand(c_f))
//
// Beyond the paper:
// - an action whose `where` terms no longer hold when it would start, or that fails, is
//   grounded again (its arguments may no longer fit the world);
// - a condition no action can achieve ends the task ("unachievable: c");
// - goals whose actions undo each other are tried in the other order, and end the task when
//   they undo each other in both ("conflicting goals: a and b");
// - a condition that fails a third time in a world just as it was before has had its ways
//   tried: the task ends naming it, or the goals undone on the way round;
// - a branch Insert added is removed once its own goal undid its condition;
// - a run that would end without success tries again twice from the world as it is, each time
//   choosing another way (a bound that ends those tries ends the run with the verdict before);
// - in a world that gives a model (World::model()), it looks ahead: at the start, after a
//   disturbance and before it gives up, for stepping stones that lead to every goal in the
//   model (an object set down out of the way first), and it checks there the goals a conflict
//   names;
// - branches that keep preempting each other end it ("no progress: Water(fern) started 10 times
//   without more goals holding");
// - expansions, ticks and wall time are bounded, each bound ending the run with its reason.
// docs/verdicts.md says what each verdict means.

#include <cstdint>
#include <string>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/bt/tree.hpp"
#include "llmbt/update/expand.hpp"
#include "llmbt/update/trace.hpp"
#include "llmbt/world/world.hpp"

namespace llmbt::update {

struct Bounds {
  int max_expansions = 500;
  std::uint64_t max_ticks = 5000;
  double max_seconds = 60;  ///< a safety net: deterministic runs end by ticks or expansions first
  /// A run that would end without success tries again this many times, each a different way.
  int max_retries = 2;
  /// Looking ahead, in a world that gives a model (World::model()), before a run ends
  /// unachievable, conflicting or without progress: at most this many times in a run, each time
  /// for up to `stones_in_a_row` stepping stones among at most `lookahead_rollouts` candidates
  /// tried in the model (src/update/README.md). 0 lookaheads: the paper's loop alone.
  int max_lookaheads = 2;
  int stones_in_a_row = 2;
  int lookahead_rollouts = 64;
};

enum class Verdict {
  Success,
  Unachievable,
  ConflictingGoals,
  NoProgress,
  ExpansionLimit,
  TickLimit,
  TimeLimit
};
std::string to_string(Verdict verdict);

struct Result {
  Verdict verdict = Verdict::TickLimit;
  std::string reason;  ///< one line: "all 2 goals hold", "unachievable: Clear(position_12) — ..."
  std::vector<atl::Atom> conflicting;  ///< conflicting_goals: the goals named, in the tree's order
  std::uint64_t ticks = 0;
  int expansions = 0;
  std::size_t max_nodes = 0;
  std::size_t goals_held = 0;  ///< how many of the goals held when the run ended
};

/// What changed the tree, as an observer receives it: the pieces, not a line of text.
struct TreeUpdate {
  enum class Kind {
    Expanded,       ///< Expand + Insert for a failed condition: `expansion`, `insertion`, `failed`
    Retired,        ///< a branch Insert put before a conflict was removed: `condition`, its guard
    Reordered,      ///< the tree built again from the goals, in the order of `goals`
    TriedAgain,     ///< the run tries again from the world as it is: `reason`, why it would end
    SteppingStone,  ///< the tree is `goals`, one stepping stone, alone
    GoalsAgain,     ///< the tree is the goals again, after the stepping stones
  };
  Kind kind;
  const Expansion* expansion = nullptr;  ///< Expanded
  const Insertion* insertion = nullptr;  ///< Expanded
  /// Expanded: the failed condition's node. It keeps its id: Replaced wraps it in the new
  /// Fallback, InsertedBefore leaves it where it was and the new Fallback holds a copy.
  bt::NodeId failed = 0;
  std::vector<atl::Atom> goals = {};  ///< Reordered, SteppingStone, GoalsAgain
  atl::Atom condition = {};           ///< Retired
  std::string reason = {};            ///< TriedAgain
};

/// One line for `update` of `tree` (just after it): "Clear(position_12) ← MoveAway(...),
/// inserted before Holding(object_1)", "goals in a new order: On(a, p); On(b, q)",
/// "HandEmpty(): retired", "tried again: ...", "stepping stone first: On(cup, side)".
std::string describe(const TreeUpdate& update, const bt::Tree& tree);

/// Hooks for a live display; every method has a do-nothing default.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_tick(std::uint64_t /*tick*/, const bt::Tree& /*tree*/,
                       const std::string& /*running_action*/) {}
  virtual void on_event(std::uint64_t /*tick*/, const world::WorldEvent& /*event*/) {}
  /// After each change of the tree, with what changed it (describe() gives it as one line).
  virtual void on_update(std::uint64_t /*tick*/, const bt::Tree& /*tree*/,
                         const TreeUpdate& /*update*/) {}
};

struct Task {
  const atl::Library& library;
  std::vector<atl::Atom> goals;  ///< the conditions of the initial tree, for conflict tracking
};

/// Runs the loop on `tree` (usually initial_tree(library, goals)) until a verdict.
Result run(bt::Tree& tree, world::World& world, const Task& task, const Bounds& bounds,
           Trace* trace = nullptr, Observer* observer = nullptr);

}  // namespace llmbt::update
