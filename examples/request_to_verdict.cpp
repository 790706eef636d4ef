// From a request in plain language to a verdict through llmbt::pipeline: Reasoning writes the
// steps, the Parser turns them into goals, and BTs Update runs the tree in the kinematic
// simulator while the world drops or covers something once.
//
//   build/examples/llmbt_example_request_to_verdict DATA_DIR SCENE "REQUEST" [SEED]
//
// Without LLMBT_LLM_URL in the environment the offline step writer answers (direct requests
// only); with it, the language model behind that server does.
#include <iostream>
#include <string>

#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/pipeline/pipeline.hpp"
#include "llmbt/pipeline/step_writers.hpp"
#include "llmbt/reasoning/language_model.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"

namespace {

// Prints what each stage gave; returns the exit status.
int run(const std::string& data_dir, const std::string& scene, const std::string& request,
        std::uint64_t seed) {
  using namespace llmbt;
  const pipeline::Resources resources(data_dir);
  const pipeline::Pipeline pipeline(resources, map::read_map_file(resources.scene_path(scene)));

  const pipeline::OwnedStepWriter writer =
      pipeline::make_step_writer(resources, pipeline.map().robot.kind, {}, pipeline.parser());
  const reasoning::Reasoning thought = pipeline.reason(request, *writer);
  if (thought.failure) {
    std::cerr << "reasoning: " << *thought.failure << "\n";
    return 1;
  }
  const std::string steps = reasoning::numbered(thought.steps);
  std::cout << "steps by " << writer->describe() << ":\n" << steps;

  const parser::ParseResult parsed = pipeline.parse(steps);
  if (!parsed.errors.empty() || parsed.goals.empty()) {
    std::cerr << "parser: " << (parsed.errors.empty() ? "no goal" : parsed.errors.front()) << "\n";
    return 1;
  }
  const std::vector<atl::Atom> goals = parser::goal_atoms(parsed);
  std::cout << "goals:";
  for (const atl::Atom& g : goals) std::cout << " " << g.text();
  std::cout << "\n";

  const world::Disturbance disturbance =
      world::random_disturbance(pipeline.map(), pipeline.library(), goals, seed);
  world::KinematicSimulator sim(pipeline.map(), resources.simulator_config(), {disturbance}, seed);
  const pipeline::RunRecord record = pipeline.run(goals, sim);
  for (const auto& e : record.events)
    std::cout << "tick " << e.tick << ": " << e.event.kind << ": " << e.event.text << "\n";
  std::cout << record.updates.size() << " updates of the tree, " << record.tree.size()
            << " nodes at the end\nverdict: " << update::to_string(record.result.verdict) << ": "
            << record.result.reason << "\n";
  return record.succeeded() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::cerr << "usage: " << argv[0] << " DATA_DIR SCENE \"REQUEST\" [SEED]\n";
    return 2;
  }
  try {
    return run(argv[1], argv[2], argv[3], argc == 5 ? std::stoull(argv[4]) : 1);
  } catch (const llmbt::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const llmbt::reasoning::ModelError& e) {
    std::cerr << "language model: " << e.what() << "\n";
    return 1;
  }
}
