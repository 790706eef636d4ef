#pragma once
// `llmbt run`: its options, the worlds of a run, and what it shows and writes (run_outputs.cpp).
// Private to the command line.

#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "filmed_world.hpp"
#include "llmbt/perception/perceiving_world.hpp"
#include "llmbt/physics/mujoco_world.hpp"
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
  std::string world = "kinematic";          // or "mujoco"
  std::string physics_config;               // --physics-config
  int perceive_every = 5;
  std::string camera_frames = "raycast";
  ReasoningArgs reasoning;  // --request and how its steps are written
  std::uint64_t seed = 1;
  bool json = false;
  update::Bounds bounds;
};

// The simulated world of the run (kinematic, or physics with --world mujoco, then filmed for
// the report), and the camera's view of it with --perception camera.
struct Worlds {
  std::vector<world::Disturbance> disturbances;
  world::SimulatorConfig rules;
  std::unique_ptr<world::KinematicSimulator> kinematic;
  std::unique_ptr<physics::MujocoWorld> physical;
  std::unique_ptr<FilmedWorld> filmed;
  std::unique_ptr<perception::PerceivingWorld> seeing;

  // The world itself: what the goals must hold in.
  world::World& truth() const {
    return physical ? static_cast<world::World&>(*physical) : *kinematic;
  }
  // What BTs Update acts on.
  world::World& acting() const {
    if (seeing) return *seeing;
    return filmed ? static_cast<world::World&>(*filmed) : truth();
  }
  std::vector<std::string> pending_disturbances() const {
    return physical ? physical->pending_disturbances() : kinematic->pending_disturbances();
  }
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
