#pragma once
// `llmbt run`: its options, the worlds of a run, and what it shows and writes (run_outputs.cpp).
// Private to the command line.

#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "llmbt/perception/perceiving_world.hpp"
#include "llmbt/pipeline/pipeline.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"
#include "report.hpp"
#include "run_display.hpp"

namespace llmbt::app {

struct RunArgs {
  std::string scene, goals, steps, model, atl, disturb, out, sim_config;
  std::string report;                       // an HTML file
  std::string perception = "ground-truth";  // or "camera"
  int perceive_every = 5;
  ReasoningArgs reasoning;  // --request and how its steps are written
  std::uint64_t seed = 1;
  bool json = false;
  update::Bounds bounds;
};

// The simulated world of the run, and the camera's view of it with --perception camera.
struct Worlds {
  std::vector<world::Disturbance> disturbances;
  world::SimulatorConfig rules;
  std::unique_ptr<world::KinematicSimulator> sim;
  std::unique_ptr<perception::PerceivingWorld> seeing;
  world::World& acting() const { return seeing ? static_cast<world::World&>(*seeing) : *sim; }
};

// reasoning.json in --out: who wrote the steps, every answer, what was asked.
void save_reasoning(const std::string& out, const reasoning::Reasoning& r);
// Before the run: the scene, the goals, the disturbances and the initial tree on the terminal,
// its files in --out, its picture in the report.
void announce(const RunArgs& args, const std::vector<atl::Atom>& goals,
              const map::SemanticMap& scene, const bt::Tree& initial, const Worlds& worlds,
              Display& display, RunReport& report);
// After it: the final tree as SVG and PNG, the final map (and the perceived one) in --out.
void save_outputs(const RunArgs& args, const pipeline::RunRecord& record, const Worlds& worlds);
void write_report(const std::string& path, const pipeline::RunRecord& record, const Worlds& worlds,
                  Display& display, RunReport& report);
// The verdict as a line (with what was not applied and the camera's figures), or as JSON.
void print_verdict(const RunArgs& args, const pipeline::RunRecord& record, const Worlds& worlds);

}  // namespace llmbt::app
