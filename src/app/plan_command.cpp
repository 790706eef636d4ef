// `llmbt plan --scene S --goals G [--json]`: the reference planner (src/plan/) on a scene: the
// shortest plan of grounded actions, or the proof that none exists within the bounds.
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/plan/plan.hpp"

namespace llmbt::app {
namespace {

struct PlanArgs {
  std::string scene, goals, atl, sim_config;
  bool json = false;
  plan::Bounds bounds;
  std::size_t max_depth = 0;  // 0: no depth bound
};

// The one line that ends the text output.
std::string summary(const plan::Result& r, const plan::Bounds& bounds) {
  std::ostringstream s;
  if (r.outcome == plan::Outcome::Found) {
    s << "plan: " << r.plan.size() << (r.plan.size() == 1 ? " action" : " actions")
      << (r.plan.empty() ? ": the goals hold already" : " (no shorter plan exists)") << "; "
      << r.states << " states, " << r.expanded << " expanded, " << std::round(r.seconds * 1000)
      << " ms";
  } else if (r.outcome == plan::Outcome::NoPlan) {
    s << "no plan: the " << r.states
      << " reachable states were searched and none satisfies the goals";
  } else if (r.bound == "max_states") {
    s << "no plan found within " << r.states << " states (bound reached)";
  } else if (r.bound == "max_depth") {
    s << "no plan of at most " << *bounds.max_depth
      << (*bounds.max_depth == 1 ? " action" : " actions") << " (bound reached, " << r.states
      << " states)";
  } else {
    s << "no plan found within " << bounds.max_seconds << " s (bound reached, " << r.states
      << " states)";
  }
  return s.str();
}

nlohmann::ordered_json to_json(const plan::Result& r) {
  nlohmann::ordered_json j;
  j["status"] = plan::to_string(r.outcome);
  j["plan"] = nlohmann::ordered_json::array();
  for (const atl::Atom& step : r.plan) j["plan"].push_back(step.text());
  j["length"] = r.plan.size();
  j["states"] = r.states;
  j["expanded"] = r.expanded;
  j["generated"] = r.generated;
  j["bound"] = r.bound.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.bound);
  j["seconds"] = std::round(r.seconds * 1000) / 1000;
  return j;
}

int plan_task(PlanArgs args) {
  if (args.bounds.max_states < 1) throw InputError("--max-states", 0, "expected at least 1");
  if (!(args.bounds.max_seconds > 0)) throw InputError("--max-seconds", 0, "expected > 0");
  if (args.max_depth > 0) args.bounds.max_depth = args.max_depth;
  const map::SemanticMap scene = map::read_map_file(resources().scene_path(args.scene));
  const atl::Library library =
      atl::load_library(!args.atl.empty() ? args.atl : resources().defaults(scene.robot.kind).atl);
  const std::vector<atl::Atom> goals = read_goals(args.goals, library, scene);
  const world::KinematicSimulator sim(scene, resources().simulator_config(args.sim_config));

  const plan::Result r = plan::search(library, sim, goals, args.bounds);
  if (args.json) {
    std::cout << to_json(r).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    for (std::size_t i = 0; i < r.plan.size(); ++i)
      std::cout << i + 1 << ". " << r.plan[i].text() << "\n";
    std::cout << summary(r, args.bounds) << "\n";
  }
  return r.outcome == plan::Outcome::Found ? 0 : 1;
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Search the shortest plan of ATL actions for goals (the oracle of BTs Update)");
  cmd->add_option("--scene", args->scene, "scene name in data/scenes/ or a semantic map file")
      ->required();
  cmd->add_option("--goals", args->goals, "goal conditions: \"On(OBJECT, PLACE); ...\"")
      ->required();
  cmd->add_option("--atl", args->atl, "ATL file (default: data/atl/<robot kind>.yaml)");
  cmd->add_option("--sim-config", args->sim_config,
                  "simulator settings (default: data/world/simulator.yaml)");
  cmd->add_flag("--json", args->json, "print a machine-readable result only");
  cmd->add_option("--max-states", args->bounds.max_states, "distinct states to search at most")
      ->capture_default_str();
  cmd->add_option("--max-depth", args->max_depth, "longest plan to look for (0: no bound)")
      ->capture_default_str();
  cmd->add_option("--max-seconds", args->bounds.max_seconds, "wall-time bound")
      ->capture_default_str();
  cmd->callback([args] {
    const int code = plan_task(*args);
    if (code != 0) throw TaskFailed{code};
  });
}

}  // namespace llmbt::app
