// A program that uses the core component alone: it runs BTs Update on the shipped cargo scene
// in the kinematic simulator, with the object dropped once on the way. Its link line holds no
// PCL, VTK, curl or Graphviz (scripts/test.sh checks).
#include <iostream>
#include <string>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/update/update_loop.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"

int main() {
  const std::string data = LLMBT_DATA_DIR;
  const llmbt::atl::Library atl = llmbt::atl::load_library(data + "/atl/fixed_manipulator.yaml");
  const llmbt::map::SemanticMap map = llmbt::map::read_map_file(data + "/scenes/cargo_sorting.xml");
  const auto goals = llmbt::atl::parse_atoms("On(object_1, position_12)", "goals", 0);
  llmbt::world::KinematicSimulator world(
      map, llmbt::world::load_simulator_config(data + "/world/simulator.yaml"),
      llmbt::world::parse_disturbances("drop@start:Place", "consumer"), 1);
  llmbt::bt::Tree tree = llmbt::update::initial_tree(atl, goals);
  const llmbt::update::Result result = llmbt::update::run(tree, world, {atl, goals}, {});
  std::cout << llmbt::update::to_string(result.verdict) << ": " << result.reason << "\n";
  return result.verdict == llmbt::update::Verdict::Success ? 0 : 1;
}
