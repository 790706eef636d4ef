#pragma once
// KinematicSimulator: a World over any schema-v1 semantic map. Conditions come from geometry
// (positions, sizes, support), actions run over several ticks, disturbances happen on their own,
// and observe() gives the state back as a valid semantic map. The rules are in
// src/world/README.md; every number is in SimulatorConfig (data/world/simulator.yaml).
//
//   KinematicSimulator sim(map::read_map_file("data/scenes/cargo_sorting.xml"),
//                          load_simulator_config("data/world/simulator.yaml"),
//                          parse_disturbances("drop@start:Place", "--disturb"), seed);

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "llmbt/map/extents.hpp"
#include "llmbt/map/free_space.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/world.hpp"

namespace llmbt::world {

namespace detail {
class Geometry;
class Layout;
struct Rest;
}  // namespace detail

/// What obstacle_on, cover and block put into the world.
struct ObstacleLook {
  std::string name = "obstacle";
  std::string color = "grey";
  std::string shape = "cuboid";
  std::string category = "obstacle";
  map::Vec3 size{0.06, 0.06, 0.06};
  double gap = 0.02;  ///< block: how far in front of the object it appears
  bool operator==(const ObstacleLook&) const = default;
};

/// Every tunable number of the simulator (metres, ticks). The defaults equal the shipped
/// data/world/simulator.yaml.
struct SimulatorConfig {
  /// Ticks each skill takes, counting the tick it starts on. MoveTo's come from base_speed.
  std::map<std::string, int, std::less<>> skill_ticks{
      {"Pick", 3},     {"Place", 3},   {"PlaceIn", 3}, {"PutDown", 3},
      {"MoveAway", 5}, {"Unblock", 5}, {"OpenDoor", 2}};
  double base_speed = 0.5;         ///< m per tick while driving
  double arm_reach = 0.9;          ///< Near: horizontal distance from the base to the target
  double standoff = 0.5;           ///< MoveTo stops this far from the target
  double base_clearance = 0.25;    ///< and at least this far outside any furniture's footprint
  double lift_height = 0.05;       ///< Pick lifts the object this much
  double height_tolerance = 0.01;  ///< On: |object bottom - support height|
  double front_gap = 0.12;         ///< Reachable: a gap this small in front of an object blocks it
  /// Setting objects down where a place has no slot (placement_margin, placement_grid).
  map::PlacementRules placement;
  ObstacleLook obstacle;
  /// Extents of the locations and objects the map gives none (data/map/extents.yaml; not read
  /// from the simulator's file).
  map::ExtentRules extents;
  /// Whether the simulator makes the generated slots of free-space placement (its own world
  /// does; a belief built from what a camera saw takes the world's and makes none).
  bool make_spots = true;
  bool operator==(const SimulatorConfig&) const = default;
};

/// Reads and validates a configuration file (YAML). Keys left out keep their defaults; unknown
/// keys, unknown skills and non-positive numbers are errors. Throws InputError(path, line, reason).
SimulatorConfig load_simulator_config(const std::string& path);

/// What a world that carries its objects out for real (a physics world) measured, for the
/// kinematic simulator that keeps its rules (KinematicSimulator::measure).
struct Measurement {
  struct Body {
    map::Vec3 centre;
    bool held = false;
    std::optional<map::Vec3> size;  ///< its extents now, when it turned (a quarter turn swaps x, y)
  };
  std::map<std::string, Body, std::less<>> objects;  ///< the objects measured; others stay
  map::Vec3 base;                                    ///< where the robot's base stands
  std::string at;  ///< the location the last drive went to; "": as it was, or the room driven into
  std::map<std::string, bool, std::less<>> open;  ///< containers with a door: open or not
};

class KinematicSimulator : public World {
 public:
  /// Throws InputError when `initial` is not a valid map. `seed` chooses the free place of a
  /// `move` disturbance that names none; nothing else is random.
  explicit KinematicSimulator(map::SemanticMap initial, SimulatorConfig config = {},
                              std::vector<Disturbance> disturbances = {}, std::uint64_t seed = 0);
  ~KinematicSimulator() override;

  /// On Clear Holding HandEmpty Reachable Blocks Near Open Within. An unknown name or a wrong
  /// number of arguments throws std::invalid_argument; an id not in the world makes it false.
  bool holds(const Atom& condition) const override;
  /// Pick Place PlaceIn PutDown MoveAway Unblock MoveTo OpenDoor (data/atl/*.yaml).
  bt::Status start(const Atom& action) override;
  bt::Status resume(const Atom& action) override;
  void halt(const Atom& action) override;
  std::string failure_reason() const override { return failure_; }
  /// Applies the disturbances that are due and can apply, in the order given.
  std::vector<WorldEvent> advance(std::uint64_t tick) override;
  map::SemanticMap observe() const override { return state_; }
  /// A copy with no disturbances left to apply.
  std::unique_ptr<World> model() const override;

  /// The disturbances not applied: "SPEC: its trigger did not come" or "SPEC: cannot apply: why".
  std::vector<std::string> pending_disturbances() const;
  /// Whether `d` could apply to the current state, whatever its trigger.
  bool can_apply(const Disturbance& d) const;

  /// Takes a measured state as the truth: each measured object where it was measured, held or
  /// resting on the location under its bottom (`support_below`: the rests-on rule then says
  /// whether it stands on it), the base where it stands, the doors as they are. For a physics
  /// world that keeps this simulator as its rule book (physics::MujocoWorld).
  void measure(const Measurement& m);
  /// A skill carried out elsewhere (by a physics world) started, or finished with success: for
  /// the start: and done: triggers of the disturbances.
  void record_started(const std::string& skill) { started_.insert(skill); }
  void record_finished(const std::string& skill) { finished_.insert(skill); }

  const SimulatorConfig& config() const { return config_; }
  /// What a driving skill (MoveTo) drives to: the id of its target; nullopt for other skills.
  std::optional<std::string> drive_target(const Atom& action) const;
  /// Where a driving skill to `target` (an object or a place) stops the base now: standoff from
  /// its footprint, clear of furniture; where the base is when it is that near already.
  map::Vec3 stand_off_point(std::string_view target) const;
  /// The action names the simulator can run.
  static std::vector<std::string> skill_names();

 private:
  struct Running {  // the action in progress
    Atom action;
    int ticks = 1;       ///< it takes in all
    int done = 0;        ///< ticks done so far
    map::Vec3 from, to;  ///< MoveTo: the base's path
  };
  struct Scheduled {
    Disturbance disturbance;
    bool applied = false;
  };

  detail::Geometry geometry() const;
  std::string why_infeasible(const Atom& action) const;
  bt::Status fail(std::string reason);
  bt::Status step();
  void finish(const Atom& action);
  void drive_base(const map::Vec3& to);
  bool due(const Trigger& trigger) const;
  WorldEvent apply(const Disturbance& d);
  std::string spawn_obstacle(const detail::Rest& rest, const map::Vec3& size);
  void settle();

  map::SemanticMap state_;
  SimulatorConfig config_;
  std::shared_ptr<const detail::Layout> layout_;  ///< how the locations nest; see settle()
  std::vector<Scheduled> disturbances_;
  std::uint64_t seed_;
  std::uint64_t tick_ = 0;
  std::set<std::string, std::less<>> started_, finished_;  ///< action names, for the triggers
  std::optional<Running> running_;
  std::string failure_;
};

}  // namespace llmbt::world
