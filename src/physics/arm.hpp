#pragma once
// Private to the physics module: the arm of a MuJoCo model (arm.cpp) — its joints, inverse
// kinematics of the grip site, and trajectories of bounded speed and acceleration.

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "llmbt/map/semantic_map.hpp"
#include "llmbt/physics/mujoco_world.hpp"

namespace llmbt::physics::detail {

using map::Vec3;
using Joints = std::array<double, 6>;

// Where the gripper is: the grip site's position and its frame's axes in the world (z: the
// direction it approaches along, y: the direction the fingers open).
struct Pose {
  Vec3 position;
  std::array<Vec3, 3> axes;
};

// A gripper pointing along the horizontal unit direction `d`, fingers opening sideways.
Pose horizontal_grip(const Vec3& at, const Vec3& d);

// Nominal time along a path of `total` nominal seconds at real time t: speeding up over `ramp`
// seconds, cruising, slowing down over `ramp` (a trapezoidal speed profile); the real duration
// is total + min(ramp, total).
double ramped(double t, double total, double ramp);

// Joint values over time: waypoints at nominal times, speeded up and slowed down over `ramp`
// seconds at its ends (a trapezoidal profile along the path).
class Trajectory {
 public:
  Trajectory(std::vector<Joints> points, const PhysicsConfig& c,
             const std::vector<double>& lengths);
  double seconds() const;     // real duration
  Joints at(double t) const;  // t in real seconds from its start
  const Joints& end() const { return points_.back(); }

 private:
  std::vector<Joints> points_;
  std::vector<double> times_;  // nominal, cumulative
  double ramp_ = 0;
};

// The robot's geoms sunk deeper than `depth` into something else: (robot geom, other geom).
// The body `carried` (what the gripper holds), if any, counts as the robot's.
using Touches = std::set<std::pair<int, int>>;
// A body on a free joint: an object the physics moves (not furniture, not the robot).
bool free_body(const mjModel* m, int body);
Touches touches(const mjModel* m, const mjData* d, double depth, int carried = -1);

class Arm {
 public:
  // Finds the arm's parts by the names data/robots/ur_arm.xml documents. Throws InputError
  // (arm_file) when one is missing.
  Arm(const mjModel* m, const std::string& arm_file);
  ~Arm();
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;

  Joints joints(const mjData* d) const;
  void set(mjData* d, const Joints& q) const;  // positions, velocities zero
  void set_fingers(mjData* d, const std::array<double, 2>& opening) const;
  // Each finger's joint range: closed and open (its pad's distance from the gripper's axis).
  std::array<double, 2> finger_range() const;
  Pose grip(const mjData* d) const;
  // The arm's base point (the shoulder joint) in the world, in the state d.
  Vec3 shoulder(const mjData* d) const;

  // Joint values that put the grip site at `target` (within a millimetre and a hundredth of a
  // radian), from several tries, nearest to `from` first.
  std::vector<Joints> solutions(const mjData* d, const Pose& target, const Joints& from) const;
  // A straight line of the grip site from where `from` puts it to `to` (orientation turned
  // along the way); nullopt when some point of it cannot be reached.
  std::optional<Trajectory> line(const mjData* d, const Joints& from, const Pose& to,
                                 const PhysicsConfig& c) const;
  // A move in joint space from `from` to joint values that reach `to`, along which the robot
  // touches nothing but the body `except` (planned in the state d), and, given `then`, from
  // which the straight line on to `then` touches nothing either; nullopt when there is none,
  // and `why`: "no arm pose reaches", or what stopped it.
  std::optional<Trajectory> swing(const mjData* d, const Joints& from, const Pose& to,
                                  const PhysicsConfig& c, int except,
                                  const std::optional<Pose>& then, std::string& why) const;
  // The same to the joint values `goal`; `seed` seeds the search.
  std::optional<Trajectory> swing_to(const mjData* d, const Joints& from, const Joints& goal,
                                     const PhysicsConfig& c, int except, std::uint64_t seed) const;

  // What the gripper holds (-1: nothing), planned as a part of the arm that must not run into
  // anything either; it stays as it is held in the state d.
  void carry(const mjData* d, int body);

  int gripper_body() const { return gripper_; }
  const std::array<int, 2>& finger_geoms() const { return finger_geom_; }

 private:
  std::optional<Joints> descend(const Pose& target, Joints q) const;
  std::optional<std::vector<Joints>> line_points(const Joints& from, const Pose& to) const;
  // The robot in pose q comes no nearer than -depth to anything but `except` and what it
  // touched already (sinks no deeper than depth, when positive).
  bool clear(const Joints& q, int except, const Touches& already, double depth) const;
  // The first (robot geom, other geom) pair that breaks clear(), if any.
  std::optional<std::pair<int, int>> first_touch(const Joints& q, int except,
                                                 const Touches& already, double depth) const;
  std::string describe(const std::pair<int, int>& touch) const;  // "the robot's palm against shelf"
  static std::vector<Joints> between(const Joints& a, const Joints& b);
  Pose forward(const Joints& q) const;
  void place(const Joints& q) const;  // the scratch state at q, the carried body in the gripper

  const mjModel* m_;
  mjData* scratch_;  // inverse kinematics works here, never on the world's data
  std::array<int, 6> qpos_{}, dof_{};
  std::array<int, 2> finger_qpos_{}, finger_dof_{}, finger_geom_{};
  int finger_joint_ = -1;
  int site_ = -1, gripper_ = -1, shoulder_body_ = -1;
  std::set<int> moving_;  // the geoms the arm's joints move
  int carried_ = -1;
  std::array<double, 3> carried_pos_{};   // in the gripper's frame
  std::array<double, 4> carried_quat_{};  // relative to the gripper's
};

}  // namespace llmbt::physics::detail
