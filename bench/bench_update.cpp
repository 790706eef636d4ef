// BTs Update as the task and the world grow: 1, 10, 100 goals in generated cargo scenes of 10
// and 1,000 objects, on the kinematic simulator.
//   UpdateRun:    a whole run to Success; counters: ticks, expansions, ticks per second,
//                 largest tree.
//   ExpandInsert: one Expand + Insert of the first failed goal, the tree already holding the
//                 other goals; time per call.
#include <benchmark/benchmark.h>

#include <string>

#include "llmbt/atl/atl.hpp"
#include "llmbt/update/update_loop.hpp"
#include "llmbt/world/simulator.hpp"

namespace {

using namespace llmbt;

// A table with a row of slots holding the objects and a shelf with as many empty slots; goal
// i moves object i to shelf slot i.
map::SemanticMap cargo_scene(int objects) {
  map::SemanticMap m;
  m.scene = "generated_cargo";
  m.robot.id = "robot";
  auto location = [&](std::string id, std::string parent, map::LocationKind kind, double x,
                      double y, double z, map::Vec3 size) {
    map::Location l;
    l.id = l.name = std::move(id);
    if (!parent.empty()) l.parent = std::move(parent);
    l.kind = kind;
    l.position = {x, y, z};
    l.size = size;
    m.locations.push_back(l);
  };
  const double width = 0.1 * objects;
  location("table", "", map::LocationKind::Furniture, 0.3, 0, 0, map::Vec3{0.2, width, 0.01});
  location("shelf", "", map::LocationKind::Furniture, 0.6, 0, 0, map::Vec3{0.2, width, 0.3});
  for (int i = 0; i < objects; ++i) {
    const double y = -width / 2 + 0.05 + 0.1 * i;
    const std::string n = std::to_string(i + 1);
    location("t" + n, "table", map::LocationKind::Slot, 0.3, y, 0, map::Vec3{0.1, 0.1, 0.1});
    location("s" + n, "shelf", map::LocationKind::Slot, 0.6, y, 0.3, map::Vec3{0.1, 0.1, 0.1});
    map::Object o;
    o.id = "o" + n;
    o.name = "block";
    o.color = "red";
    o.shape = "cube";
    o.position = {0.3, y, 0.025};
    o.size = map::Vec3{0.05, 0.05, 0.05};
    o.on = "t" + n;
    m.objects.push_back(o);
  }
  return m;
}

std::vector<atl::Atom> goals_for(int goals) {
  std::vector<atl::Atom> out;
  for (int i = 1; i <= goals; ++i)
    out.push_back({"On", {"o" + std::to_string(i), "s" + std::to_string(i)}});
  return out;
}

const atl::Library& library() {
  static const atl::Library lib =
      atl::load_library(std::string(LLMBT_DATA) + "/atl/fixed_manipulator.yaml");
  return lib;
}

world::SimulatorConfig config() {
  // A fixed arm that reaches every slot of the long generated shelf, and neighbours that do
  // not hide each other when seen from far along the row.
  world::SimulatorConfig c =
      world::load_simulator_config(std::string(LLMBT_DATA) + "/world/simulator.yaml");
  c.arm_reach = 1e6;
  c.front_gap = 0;
  return c;
}

// A whole run with `lookaheads` (the default 2: a dry run in the simulator's model first; 0: the
// paper's loop alone, the baseline).
void run_to_success(benchmark::State& state, int lookaheads) {
  const int goals = static_cast<int>(state.range(0));
  const int objects = static_cast<int>(state.range(1));
  const map::SemanticMap scene = cargo_scene(objects);
  const auto goal_atoms = goals_for(goals);
  update::Bounds bounds{100000, 1000000, 600};
  bounds.max_lookaheads = lookaheads;
  update::Result result;
  for (auto _ : state) {
    world::KinematicSimulator sim(scene, config());
    bt::Tree tree = update::initial_tree(library(), goal_atoms);
    result = update::run(tree, sim, {library(), goal_atoms}, bounds);
    if (result.verdict != update::Verdict::Success) state.SkipWithError(result.reason.c_str());
  }
  state.counters["ticks"] = static_cast<double>(result.ticks);
  state.counters["expansions"] = result.expansions;
  state.counters["max_nodes"] = static_cast<double>(result.max_nodes);
  state.counters["ticks_per_s"] = benchmark::Counter(static_cast<double>(result.ticks),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void UpdateRun(benchmark::State& state) { run_to_success(state, update::Bounds{}.max_lookaheads); }
void UpdateRunPaperLoop(benchmark::State& state) { run_to_success(state, 0); }

void ExpandInsert(benchmark::State& state) {
  const int goals = static_cast<int>(state.range(0));
  const int objects = static_cast<int>(state.range(1));
  const map::SemanticMap scene = cargo_scene(objects);
  const auto goal_atoms = goals_for(goals);
  world::KinematicSimulator sim(scene, config());
  const atl::WorldView view{scene, [&](const atl::Atom& a) { return sim.holds(a); }, {}, {}, {},
                            {}};
  for (auto _ : state) {
    state.PauseTiming();
    bt::Tree tree = update::initial_tree(library(), goal_atoms);
    struct Probe : bt::LeafExecutor {
      world::World& w;
      explicit Probe(world::World& w) : w(w) {}
      bool check(const bt::Condition& c) override { return w.holds(update::atom_of(c)); }
      bt::Status start(const bt::Action&) override { return bt::Status::Running; }
      bt::Status resume(const bt::Action&) override { return bt::Status::Running; }
      void halt(const bt::Action&) override {}
    } probe(sim);
    tree.tick(probe);
    const bt::Leaf* failed = update::failed_leaves(tree).front();
    state.ResumeTiming();
    const update::Expansion e = update::expand(library(), update::atom_of(*failed), view);
    benchmark::DoNotOptimize(update::insert(tree, library(), failed->id(), e));
  }
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (int objects : {10, 1000})
    for (int goals : {1, 10, 100})
      if (goals <= objects) b->Args({goals, objects});
}

BENCHMARK(UpdateRun)->Apply(Sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(UpdateRunPaperLoop)->Apply(Sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(ExpandInsert)->Apply(Sizes)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
