#pragma once
// MujocoWorld: a World whose arm really moves and whose objects really fall. It builds a MuJoCo
// model from any schema-v1 map (furniture as static geoms from their extents, objects as free
// bodies) and a robot model in data/robots/, and keeps a KinematicSimulator beside it as its
// rule book:
//
//   what a skill does   the kinematic simulator says (which spot, where the base stops); the
//                       physics carries it out with the arm: inverse kinematics, a joint
//                       trajectory of bounded speed and acceleration, fingers that close on the
//                       object and a weld that holds it, over many ticks
//   conditions          the kinematic rules on the state measured from the physics (every
//                       tick), so they mean what they mean in the kinematic world; On also
//                       needs the object settled
//   disturbances        the kinematic simulator decides what happens, the physics does it: a
//                       dropped object is let go and lands where it lands
//
//   PhysicsConfig config = load_physics_config("data/world/mujoco.yaml", "data");
//   MujocoWorld world(map::read_map_file("data/scenes/cargo_sorting.xml"), config,
//                     world::load_simulator_config("data/world/simulator.yaml"),
//                     world::parse_disturbances("drop@start:Place", "--disturb"), seed);
//
// src/physics/README.md has the rules.

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "llmbt/map/semantic_map.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"
#include "llmbt/world/world.hpp"

namespace llmbt::physics {

using atl::Atom;

/// Every number of the physics world; the defaults equal the shipped data/world/mujoco.yaml.
struct PhysicsConfig {
  double timestep = 0.002;        ///< seconds of one physics step
  double tick_seconds = 0.05;     ///< simulated seconds between two ticks of the tree
  double joint_speed = 1.2;       ///< rad/s, the fastest any arm joint turns
  double tool_speed = 0.3;        ///< m/s, the fastest the gripper moves along a straight line
  double ramp_seconds = 0.25;     ///< speeding up and slowing down: acceleration = speed / ramp
  double finger_speed = 0.1;      ///< m/s of each finger
  double base_speed = 0.5;        ///< m/s of the mobile base
  double door_speed = 1.5;        ///< rad/s of a door's hinge
  double door_open_angle = 1.75;  ///< rad: how far an opened door turns
  double approach = 0.12;         ///< m: the gripper comes this far in front of where it grasps
  double release_height = 0.004;  ///< m: a set-down object is let go this high over its support
  double density = 400;           ///< kg/m3 of the objects (their mass from their size)
  double friction = 1.0;
  double settled_speed = 0.03;    ///< m/s: an object slower than this is settled (On)
  double max_skill_seconds = 60;  ///< a skill that has not finished after this long fails
  std::string arm_file = "robots/ur_arm.xml";        ///< relative to the data folder
  std::string base_file = "robots/mobile_base.xml";  ///< the mobile manipulator's base
  int obstacles = 4;  ///< bodies kept aside for the obstacles disturbances bring in
  /// How things are painted in the pictures (the perception catalog's colors); missing: grey.
  std::map<std::string, std::array<std::uint8_t, 3>, std::less<>> colors;
  /// The shape word of an object to a MuJoCo shape: "box", "cylinder" or "sphere"; missing: box.
  std::map<std::string, std::string, std::less<>> shapes;
  /// Filled by load_physics_config: the robot files read.
  std::string arm_xml, base_xml;
};

/// Reads the settings and the robot files they name (relative to `data_dir`). Throws
/// InputError(path, line, reason).
PhysicsConfig load_physics_config(const std::string& path, const std::string& data_dir);

/// One rendered picture of the world.
struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< rows top to bottom
  std::vector<float> depth_m;     ///< view(): metres along the view axis, the same layout
};

class MujocoWorld : public world::World {
 public:
  /// Throws InputError when `initial` is not a valid map or the robot files are not MJCF that
  /// MuJoCo loads.
  MujocoWorld(map::SemanticMap initial, PhysicsConfig physics, world::SimulatorConfig rules = {},
              std::vector<world::Disturbance> disturbances = {}, std::uint64_t seed = 0);
  ~MujocoWorld() override;
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  bool holds(const Atom& condition) const override;
  bt::Status start(const Atom& action) override;
  bt::Status resume(const Atom& action) override;
  void halt(const Atom& action) override;
  std::string failure_reason() const override { return failure_; }
  /// The disturbances that are due, carried out in the physics, then tick_seconds of physics.
  std::vector<world::WorldEvent> advance(std::uint64_t tick) override;
  map::SemanticMap observe() const override;
  /// The kinematic simulator in the measured state, with no disturbances to come.
  std::unique_ptr<world::World> model() const override;

  std::vector<std::string> pending_disturbances() const;
  /// Simulated seconds so far.
  double time() const;
  /// A picture of the whole scene from the robot's side (OSMesa, off screen). Throws
  /// std::runtime_error when no GL context can be made.
  Picture picture(int width, int height) const;
  /// What a pinhole RGB-D camera at `eye` looking at `look_at` (the world's z up) sees, with a
  /// vertical field of view of `fov_y_deg`: colour and depth. Throws as picture() does.
  Picture view(const map::Vec3& eye, const map::Vec3& look_at, double fov_y_deg, int width,
               int height) const;

  /// The MJCF the world was built from, for `llmbt run --out` and for debugging.
  const std::string& model_xml() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
  std::string failure_;
};

}  // namespace llmbt::physics
