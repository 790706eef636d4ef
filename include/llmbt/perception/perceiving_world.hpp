#pragma once
// PerceivingWorld: BTs Update acting on what the robot sees. It wraps the World that does the
// acting (a simulator) and answers every condition from a belief built by the camera and the
// recognizer, not from the simulator's ground truth:
//
//   advance(tick)   the world's own disturbances, then a new frame every `every_ticks` ticks
//                   and whenever the gripper's state changed unasked; then what the frames
//                   since the last advance changed in the belief (an object missing, found
//                   again, a detection two missing objects fit), as events that are not
//                   disturbances
//   holds(c)        c evaluated on the belief (the simulator's geometry rules on the perceived
//                   map), so a dropped object is known dropped only once the camera shows it
//   start/resume    the action with each object id turned into the world's object at the place
//                   the belief gives (what a robot reaching there would grasp; a drive to an
//                   object the world has nowhere near there goes to the believed support); what
//                   the arm set down by the end of a skill is believed where the hand opened; a
//                   frame follows every action that ends
//   observe()       the belief
//   Search(x)       carried out here, not by the world: for an object the belief has missing,
//                   drive to each piece of furniture and container in turn (the one it was
//                   last seen on, then the others nearest its last place first), open a
//                   closed container when the hand is free, look, until the camera sees it
//                   again; else fail with "x not found after looking at ..."
//
//   PerceivingWorld eyes(sim, camera, recognizer, scene_file_map, {5, seed});

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "llmbt/perception/camera.hpp"
#include "llmbt/perception/recognizer.hpp"
#include "llmbt/perception/tracker.hpp"
#include "llmbt/world/simulator.hpp"
#include "llmbt/world/world.hpp"

namespace llmbt::perception {

using atl::Atom;

/// Where the frames of a look come from: the picture of `world` from `view`. Unset: the
/// camera's own ray caster over the world's map. A physics world that draws itself
/// (physics::MujocoWorld::view, through cloud_from_rgbd) sets it.
using FrameSource = std::function<PointCloud(const map::SemanticMap& world, const CameraPose& view,
                                             std::uint64_t seed)>;

struct LoopSettings {
  int every_ticks = 5;           ///< a frame at least this often
  std::uint64_t seed = 1;        ///< of the camera's noise; frame k uses seed + k
  double match_distance = 0.05;  ///< an action's object: the world's object this near the belief's
  /// The skill carried out here (one argument: the object), and the world's skills it uses:
  /// driving next to a target, and opening a container (target, container). The defaults are
  /// the simulator's names (src/world/README.md).
  std::string search_skill = "Search";
  std::string drive_skill = "MoveTo";
  std::string open_skill = "OpenDoor";
  FrameSource frames = {};
};

/// What the loop did, for the run's report.
struct LoopStats {
  int frames = 0;
  std::vector<double> recognition_ms;  ///< one per frame
  std::size_t last_objects = 0;        ///< objects in the latest frame
};

/// The belief after one look at `scene`, starting from `scene` itself as the prior (its missing
/// extents inferred by the recognizer's extent rules): the map a task is parsed against when the
/// robot looks before it acts.
map::SemanticMap first_look(const Camera& camera, const Recognizer& recognizer,
                            const map::SemanticMap& scene, std::uint64_t seed);

class PerceivingWorld : public world::World {
 public:
  /// `prior` is the belief before the first frame (the scene file); the first frame is taken
  /// here. `world` must outlive this object.
  PerceivingWorld(world::World& world, const Camera& camera, const Recognizer& recognizer,
                  map::SemanticMap prior, world::SimulatorConfig rules, LoopSettings settings);
  ~PerceivingWorld() override;

  bool holds(const Atom& condition) const override;
  bt::Status start(const Atom& action) override;
  bt::Status resume(const Atom& action) override;
  void halt(const Atom& action) override;
  std::string failure_reason() const override;
  std::vector<world::WorldEvent> advance(std::uint64_t tick) override;
  map::SemanticMap observe() const override { return tracker_.belief(); }
  /// The belief with the world's rules: BTs Update looks ahead in what the robot believes.
  std::unique_ptr<world::World> model() const override;

  /// The world's own id of a believed object (the last one an action reached for), or the id.
  std::string world_id(const std::string& id) const;
  /// An atom with its object ids turned into the world's.
  Atom in_world(const Atom& atom) const;
  const LoopStats& stats() const { return stats_; }

 private:
  void perceive();
  void note(const TrackerReport& r);
  void feel_gripper();
  bt::Status after(bt::Status status);
  Atom reach(const Atom& action, const map::SemanticMap& truth);
  Atom sent(const Atom& action) const;
  void note_handled();
  void handle(const Atom& action);
  // Search (perceiving_search.cpp).
  bt::Status start_search(const std::string& object);
  bt::Status resume_search();
  bt::Status search_from(bt::Status step);
  bt::Status not_found();
  bool searching(const Atom& action) const;

  struct Search {
    std::string object;
    std::vector<std::string> places;  ///< to look at, in order
    std::size_t next = 0;             ///< the next of them
    std::vector<std::string> looked;  ///< looked at so far
    std::optional<Atom> step;         ///< the world's skill running for it (a drive, an open)
    bool opened = false;              ///< the current place's door was asked open
  };

  world::World& world_;
  const Camera& camera_;
  const Recognizer& recognizer_;
  world::SimulatorConfig rules_;
  LoopSettings settings_;
  Tracker tracker_;
  std::unique_ptr<world::KinematicSimulator> belief_;         ///< the belief with the world's rules
  std::map<std::string, std::string, std::less<>> world_id_;  ///< believed id -> world id
  std::string held_;  ///< the world id the gripper holds, empty when none
  std::uint64_t last_frame_tick_ = 0;
  LoopStats stats_;
  std::vector<world::WorldEvent> notes_;       ///< of the looks since the last advance
  std::optional<std::pair<Atom, Atom>> sent_;  ///< the running action, and what the world got
  std::map<std::string, map::Vec3, std::less<>> handled_from_;  ///< its objects when it started
  std::optional<Search> search_;
  std::string failure_;  ///< why the last search failed, empty otherwise
};

}  // namespace llmbt::perception
