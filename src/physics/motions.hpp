#pragma once
// Private to the physics module: what the arm and the base do to carry out one skill
// (motions.cpp). The kinematic simulator says what the skill changes — which object is taken
// up, where one is set down, where the base stops, which door opens — and plan_motion turns
// that change into segments; MujocoWorld runs them one physics step at a time.

#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "arm.hpp"
#include "base_route.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "scene_model.hpp"

namespace llmbt::physics::detail {

struct Segment {
  enum class Kind {
    Swing,    // the arm to `pose` through joint space
    Line,     // the grip site to `pose` along a straight line
    Retreat,  // the grip site back along its approach by `distance`, up by `rise`
    Fingers,  // each finger to `opening`
    Grasp,    // close on `body` until both fingers touch it, then hold it
    Release,  // let `body` go
    Drive,    // the base to `base`
    Door,     // the door of `body` (a container) turns to `angle`; done when it is there
    Wait,     // `seconds` of nothing
  };
  Kind kind = Kind::Wait;
  Pose pose{};
  // Swing: when set, to these joint values instead (the first, the arm's turn, left as it is).
  std::optional<Joints> joints;
  // Swing, Line: when set, the held object goes here: the middle of its bottom `rise` over this
  // point, the gripper pointing as `pose` says (for a downward gripper, its fingers turned the
  // way they are now) and the grip site where that puts it (known once the object is grasped).
  std::optional<Vec3> carry_to;
  bool downward = false;
  // With carry_to: the grip site at least this far over it (a level wrist clear of the support).
  double grip_over = 0;
  double distance = 0, rise = 0;
  double opening = 0;
  std::string body;  // Grasp, Release, Door; Swing and Line: what the gripper may touch
  Vec3 base{};
  double angle = 0;
  double seconds = 0;
  std::string what;  // what it is for, in a failure's reason: "reaching milk"
};

using Motion = std::vector<Segment>;

// An object's narrowest side seen from above: the horizontal direction across it, its width.
struct Across {
  Vec3 fingers;
  double width = 0;
};

// What planning needs to know of the world as it is.
struct Situation {
  Vec3 shoulder;  // the arm's first joint
  // How much room there is straight up from a point to the furniture above it (a shelf's
  // board), or a large number: where the gripper can come from above.
  std::function<double(const Vec3&)> headroom;
  std::function<bool(const Pose&)> reaches;  // some arm pose puts the gripper there
  std::function<std::optional<Across>(const std::string&)> across_of;  // as the object is turned
  double max_opening = 0;  // of one finger (its joint's range)
  double lift = 0;         // how high Pick lifts (the simulator's lift_height)
  const std::vector<Door>* doors = nullptr;
  const std::vector<Opening>* openings = nullptr;
  // Where a driving skill's target is (an object or a place), when the skill drives.
  std::optional<Vec3> aim;
  double most_stand_off = 0;         // how far from it the base may stop (the rules' Near)
  std::vector<Footprint> furniture;  // where the base drives round (grown by its clearance)
  double route_spare = 0;            // how much more than the stand-off's clearance that is
  std::vector<Footprint> bodies;     // the furniture's own footprints
  // A mobile base: where it would stop for a target (an object, a place) as MoveTo does — where
  // it is when it is that near already. Empty for a fixed robot.
  std::function<Vec3(const std::string&)> stand_off;
  bool held_from_side = false;  // what the gripper holds, it took from the side
  Pose grip{};                  // where the gripper is
};

// The motion that takes the world from `before` to `after` (the kinematic simulator's outcome
// of the skill), or why there is none ("milk is too wide for the gripper").
std::variant<Motion, std::string> plan_motion(const map::SemanticMap& before,
                                              const map::SemanticMap& after, const Situation& s,
                                              const PhysicsConfig& c);

}  // namespace llmbt::physics::detail
