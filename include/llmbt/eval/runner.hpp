#pragma once
// The bench: every request of a suite through Reasoning, the Parser and BTs Update in simulation
// with one random disturbance of its case's kinds, each stage judged when the one before passed;
// and BTs Update once more on the request's expected goals (the paper's solvable runs).

#include <cstdint>
#include <functional>
#include <string>

#include "llmbt/eval/results.hpp"
#include "llmbt/eval/suite.hpp"
#include "llmbt/physics/mujoco_world.hpp"
#include "llmbt/pipeline/pipeline.hpp"
#include "llmbt/pipeline/step_writers.hpp"
#include "llmbt/world/simulator.hpp"

namespace llmbt::eval {

/// A fresh step writer for each request, so that one request's answers never feed another's.
using WriterFactory = std::function<pipeline::OwnedStepWriter()>;

struct Bench {
  const pipeline::Pipeline& pipeline;  ///< built on the suite's map
  const WriterFactory& new_writer;
  const world::SimulatorConfig& rules;
  /// Given: BTs Update acts in the physics world (physics::MujocoWorld) with these settings;
  /// null: in the kinematic simulator.
  const physics::PhysicsConfig* physics = nullptr;
  update::Bounds bounds{};  ///< of each run of BTs Update
};

/// Request `index` of `c` with `seed`. A language model's fault is the run's Reasoning failure.
RequestRun run_request(const Bench& bench, const Case& c, std::size_t index, std::uint64_t seed);

struct BenchSettings {
  std::uint64_t seed = 1;
  int runs = 1;  ///< per request, each with its own disturbance (seed + 1000 k + index)
  /// Called after each run with "case #request".
  std::function<void(const std::string&)> progress;
};

SuiteResult run_suite(const Suite& suite, const Bench& bench, const BenchSettings& settings);

}  // namespace llmbt::eval
