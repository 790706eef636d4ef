#pragma once
// Disturbances: what happens to a simulated world on its own (paper, section V: an object drops
// from the gripper, an obstacle appears, a door closes, a person moves something).
//
// Spec grammar (the `--disturb` value), several separated by `,`:
//
//   KIND[:TARGET]@TRIGGER
//   KIND     drop[:OBJECT]          the held object (or only OBJECT) falls
//            obstacle_on:PLACE      a new obstacle appears on the place
//            cover:OBJECT           a new obstacle appears on top of the object
//            block:OBJECT           a new obstacle appears in front of the object
//            close:CONTAINER        its door closes
//            move:OBJECT[>PLACE]    a person moves the object (to PLACE, or a free place)
//            remove:OBJECT          the object vanishes (the unsolvable one)
//   TRIGGER  tick:N                 at the first tick >= N where it can apply
//            start:ACTION           once an action of that name has started
//            done:ACTION            once one has finished with Success
//
// A disturbance applies once, at the first advance() after its trigger where it can apply
// (drop waits until something is held). KinematicSimulator applies them.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/semantic_map.hpp"

namespace llmbt::world {

enum class DisturbanceKind { Drop, ObstacleOn, Cover, Block, Close, Move, Remove };
enum class TriggerKind { Tick, Start, Done };

struct Trigger {
  TriggerKind kind = TriggerKind::Tick;
  std::uint64_t tick = 0;  ///< TriggerKind::Tick
  std::string action;      ///< TriggerKind::Start and Done: an action name
  bool operator==(const Trigger&) const = default;
};

struct Disturbance {
  DisturbanceKind kind = DisturbanceKind::Drop;
  std::string target;       ///< an id; empty only for a drop of whatever is held
  std::string destination;  ///< move only; empty: a free place chosen by the simulator's seed
  Trigger trigger;
  bool operator==(const Disturbance&) const = default;
};

/// The spec token: "drop", "obstacle_on", ...
std::string to_string(DisturbanceKind kind);
/// The spec form: `move:milk>desk@done:Place`.
std::string to_string(const Disturbance& disturbance);

/// Parses a spec (see above); empty entries are not allowed. Throws InputError(source, 0,
/// "'ITEM': reason") for an unknown kind, a missing or malformed target, or a bad trigger.
std::vector<Disturbance> parse_disturbances(std::string_view spec, const std::string& source);

/// One solvable disturbance that makes sense for the goals, deterministic for a seed. Which
/// skills take, set down and open come from `library`: for a goal whose cheapest achiever needs
/// an object carried (a precondition about the robot and an object that an action needs and
/// uses up, Holding in the shipped ATLs), a drop of that object at the start of the skill that
/// sets it down, an obstacle on the slot it goes to once the skill that takes it is done (the
/// paper's hard case), a cover or block of it, a move of it after it was set down (when a later
/// goal still needs work); and the closing of a container around something the goal names,
/// when the ATL has an action that opens it again. Never `remove`. Only what can apply in this
/// scene (checked against a simulator with the default configuration); `drop@tick:1` when the
/// goals offer nothing. `kinds`, when given, are the kinds to draw from; when none of them can
/// apply, any kind is drawn.
Disturbance random_disturbance(const map::SemanticMap& map, const atl::Library& library,
                               const std::vector<atl::Atom>& goals, std::uint64_t seed,
                               const std::vector<DisturbanceKind>& kinds = {});

}  // namespace llmbt::world
