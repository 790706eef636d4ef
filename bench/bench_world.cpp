// The worlds BTs Update acts in, on the paper's hard case (cargo: On(object_1, position_12)
// with an obstacle appearing on position_12 once the object is taken; household: the juice
// from the closed fridge onto the table, dropped on the way), in the kinematic simulator and in the
// physics world.
//   Task/kinematic/... and Task/mujoco/...: a whole run to Success; time per task; counters:
//   ticks, simulated seconds (physics), simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/physics/mujoco_world.hpp"
#include "llmbt/update/update_loop.hpp"
#include "llmbt/world/simulator.hpp"

namespace {

using namespace llmbt;

const std::string kData = LLMBT_DATA;

struct Task {
  const char* scene;
  const char* atl;
  const char* goals;
  const char* disturbance;
};

const Task kTasks[] = {
    {"cargo_sorting", "fixed_manipulator", "On(object_1, position_12)",
     "obstacle_on:position_12@done:Pick"},
    {"household_service", "mobile_manipulator", "On(juice, table)", "drop@start:Place"},
};

template <typename World>
void run_task(benchmark::State& state, const Task& task, World& (*make)(const Task&)) {
  const atl::Library library = atl::load_library(kData + "/atl/" + task.atl + ".yaml");
  const std::vector<atl::Atom> goals = atl::parse_atoms(task.goals, "bench", 0);
  update::Result result;
  double simulated = 0;
  for (auto _ : state) {
    World& world = make(task);
    bt::Tree tree = update::initial_tree(library, goals);
    result = update::run(tree, world, {library, goals}, update::Bounds{});
    if (result.verdict != update::Verdict::Success) state.SkipWithError(result.reason.c_str());
    if constexpr (std::is_same_v<World, physics::MujocoWorld>) simulated = world.time();
  }
  state.counters["ticks"] = static_cast<double>(result.ticks);
  if (simulated > 0) {
    state.counters["sim_s"] = simulated;
    state.counters["sim_s_per_s"] =
        benchmark::Counter(simulated, benchmark::Counter::kIsIterationInvariantRate);
  }
}

world::SimulatorConfig rules() {
  return world::load_simulator_config(kData + "/world/simulator.yaml");
}
map::SemanticMap scene(const Task& t) {
  return map::read_map_file(kData + "/scenes/" + t.scene + ".xml");
}

// The world of the latest iteration (one at a time: each replaces the one before).
world::KinematicSimulator& kinematic(const Task& t) {
  static std::unique_ptr<world::KinematicSimulator> w;
  w = std::make_unique<world::KinematicSimulator>(
      scene(t), rules(), world::parse_disturbances(t.disturbance, "bench"), 1);
  return *w;
}

physics::MujocoWorld& mujoco(const Task& t) {
  static const physics::PhysicsConfig settings =
      physics::load_physics_config(kData + "/world/mujoco.yaml", kData);
  static std::unique_ptr<physics::MujocoWorld> w;
  w.reset();
  w = std::make_unique<physics::MujocoWorld>(scene(t), settings, rules(),
                                             world::parse_disturbances(t.disturbance, "bench"), 1);
  return *w;
}

void Kinematic(benchmark::State& state) {
  run_task<world::KinematicSimulator>(state, kTasks[state.range(0)], kinematic);
}
void Mujoco(benchmark::State& state) {
  run_task<physics::MujocoWorld>(state, kTasks[state.range(0)], mujoco);
}

// 0: cargo, 1: household.
BENCHMARK(Kinematic)->Name("Task/kinematic")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(Mujoco)
    ->Name("Task/mujoco")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
