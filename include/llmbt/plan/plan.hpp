#pragma once
// The reference planner: a breadth-first search over the states of a kinematic world for the
// shortest sequence of grounded ATL actions after which every goal holds. It is the oracle of
// BTs Update: it reads the same ATL and asks the same world, but shares none of BTs Update's
// code (no achievers, no tree). What an action does is what the simulator does when it runs
// the action's skill, so the planner cannot disagree with the world about an effect.
//
//   plan::Result r = plan::search(library, sim, goals);  // plan::Bounds: how far to look
//   if (r.outcome == plan::Outcome::Found)
//     for (const atl::Atom& step : r.plan) std::cout << step.text() << "\n";

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/atl/atom.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/world/simulator.hpp"
#include "llmbt/world/world.hpp"

namespace llmbt::plan {

struct Bounds {
  std::size_t max_states = 20000;        ///< distinct states kept, the start included
  double max_seconds = 30;               ///< a safety net: tests should meet max_states first
  std::optional<std::size_t> max_depth;  ///< the longest plan looked for, in actions
  int max_ticks_per_action = 1000;       ///< a skill still running after this many ticks fails
};

enum class Outcome {
  Found,         ///< `plan` reaches the goals, and no shorter plan does
  NoPlan,        ///< every reachable state was searched: no plan exists for this ATL and world
  BoundReached,  ///< a bound stopped the search first: unknown
};

/// "found", "no_plan", "bound".
std::string to_string(Outcome outcome);

struct Result {
  Outcome outcome = Outcome::BoundReached;
  /// The grounded actions in order, named as the ATL names them (`MakeRoomIn(...)`, not the
  /// skill it runs). Empty unless Found; empty too when the goals hold at the start.
  std::vector<atl::Atom> plan;
  std::size_t states = 0;     ///< distinct states reached, the start included
  std::size_t expanded = 0;   ///< states whose candidate actions were tried
  std::size_t generated = 0;  ///< actions that succeeded in simulation, duplicates included
  std::string bound;          ///< BoundReached: "max_states", "max_seconds" or "max_depth"
  double seconds = 0;
};

/// Searches from `start`'s current state; `start` itself is not changed. Its disturbances never
/// apply (the search never calls advance). An action is applicable in a state when every `where`
/// and `pre` term of its template holds there and its skill then runs to Success; the successor
/// is the simulator after that. Goals are grounded conditions the world can check (check them
/// against the ATL and the map first, as `llmbt plan` does); a condition the world does not
/// know throws std::invalid_argument.
Result search(const atl::Library& library, const world::KinematicSimulator& start,
              const std::vector<atl::Atom>& goals, const Bounds& bounds = {});

/// Every grounding of every template of `library` over the entities of `world.observe()` (each
/// parameter ranges over the entities of its type) whose `where` and `pre` terms hold in
/// `world`, in library order, then parameter by parameter in map order. Whether the skill runs
/// is not tried here.
std::vector<atl::Atom> candidate_actions(const atl::Library& library, const world::World& world);

/// What tells two states of a kinematic world apart: every object (by id) with its support and
/// its position to the millimetre, or that it is held; the robot's position (and `at` where a
/// room has no size, the only case a condition reads it); which containers are open. Generated
/// slots are left out: the world derives them from where the objects stand.
std::string state_key(const map::SemanticMap& state);

}  // namespace llmbt::plan
