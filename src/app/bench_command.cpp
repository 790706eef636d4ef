// `llmbt bench --suite cargo|household|all`: the paper's Tables II and III on llmbt's own cases
// (data/bench/*.yaml) through llmbt::eval: every request through the whole pipeline with one
// random disturbance, each stage judged as the paper does, one after the other.
#include <unistd.h>

#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "llmbt/error.hpp"
#include "llmbt/eval/renderers.hpp"
#include "llmbt/eval/runner.hpp"
#include "llmbt/eval/suite.hpp"

namespace llmbt::app {
namespace {

struct BenchArgs {
  std::string suite = "all", csv, report, model;
  std::string world = "kinematic";  // or "mujoco"
  ReasoningArgs reasoning;
  std::uint64_t seed = 1;
  int runs = 1;
  bool json = false;
};

// A bar of the runs done on a terminal; nothing elsewhere.
class Progress {
 public:
  explicit Progress(int total) : total_(total), live_(isatty(STDERR_FILENO) != 0) {}
  void step(const std::string& what) {
    ++done_;
    if (!live_) return;
    const int width = 30, filled = total_ ? width * done_ / total_ : width;
    std::cerr << "\r\033[K [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << done_ << "/"
              << total_ << " " << what.substr(0, 40) << std::flush;
  }
  void finish() {
    if (live_) std::cerr << "\r\033[K" << std::flush;
  }

 private:
  int total_, done_ = 0;
  bool live_;
};

// A physics run ends by its ticks (5000: 250 simulated seconds), not by the wall time it took,
// which depends on the machine and its load: the figure is the same on any machine. The wall
// bound stays, far off, as a safety net.
update::Bounds bounds(const std::optional<physics::PhysicsConfig>& physics) {
  constexpr double kPhysicsSafetyNet = 1800;  // s
  update::Bounds b;
  if (physics) b.max_seconds = kPhysicsSafetyNet;
  return b;
}

std::vector<eval::SuiteResult> run_suites(const BenchArgs& args,
                                          const std::vector<eval::Suite>& suites) {
  int total = 0;
  for (const eval::Suite& suite : suites)
    for (const eval::Case& c : suite.cases)
      total += static_cast<int>(c.requests.size()) * args.runs;
  Progress progress(total);
  const world::SimulatorConfig rules = resources().simulator_config();
  std::optional<physics::PhysicsConfig> physics;
  if (args.world == "mujoco") physics = resources().physics_config();
  const pipeline::WriterSettings writing = writer_settings(args.reasoning);
  std::vector<eval::SuiteResult> results;
  for (const eval::Suite& suite : suites) {
    const pipeline::Pipeline pipeline(resources(), suite.map, {"", args.model});
    const eval::WriterFactory new_writer = [&] {
      return pipeline::make_step_writer(resources(), suite.map.robot.kind, writing,
                                        pipeline.parser());
    };
    eval::BenchSettings settings{args.seed, args.runs,
                                 [&](const std::string& what) { progress.step(what); }};
    results.push_back(eval::run_suite(
        suite, {pipeline, new_writer, rules, physics ? &*physics : nullptr, bounds(physics)},
        settings));
  }
  progress.finish();
  return results;
}

void bench(const BenchArgs& args) {
  if (args.runs < 1 || args.runs > 100) throw InputError("--runs", 0, "expected 1 to 100");
  if (args.world != "kinematic" && args.world != "mujoco")
    throw InputError("--world", 0, "'" + args.world + "' is not a world (kinematic or mujoco)");
  std::vector<eval::Suite> suites;
  for (const std::string& path : eval::suite_paths(args.suite, resources()))
    suites.push_back(eval::load_suite(path, resources()));
  const std::vector<eval::SuiteResult> results = run_suites(args, suites);
  if (!args.csv.empty()) write_file_atomically(args.csv, eval::to_csv(results));
  if (!args.report.empty())
    write_file_atomically(args.report, eval::to_html(results, resources().extent_rules()));
  if (args.json) {
    std::cout << eval::to_json(results);
    return;
  }
  for (const eval::SuiteResult& result : results) std::cout << eval::to_text(result);
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "The paper's Tables II and III: every request of data/bench/ through the pipeline");
  cmd->add_option("--suite", args->suite,
                  "cargo, household, all (data/bench/), or a cases file of the same form")
      ->capture_default_str();
  add_reasoning_options(cmd, args->reasoning);
  cmd->add_option("--seed", args->seed, "seed of the disturbances")->capture_default_str();
  cmd->add_option("--runs", args->runs, "runs per request, each with its own disturbance")
      ->capture_default_str();
  cmd->add_option("--model", args->model, "parser model directory (default: data/models/parser)");
  cmd->add_option("--world", args->world,
                  "what BTs Update acts in: kinematic (fast) or mujoco (the physics world)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print every run and the tables as JSON");
  cmd->add_option("--csv", args->csv, "also write one row per run to this CSV file");
  cmd->add_option("--report", args->report, "also write a self-contained HTML report");
  cmd->callback([args] { bench(*args); });
}

}  // namespace llmbt::app
