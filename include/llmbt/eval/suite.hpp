#pragma once
// A bench suite (data/bench/*.yaml): a scene and its cases, each a few requests in plain
// language with the goal sets a right answer may have, and the disturbances a run may draw.

#include <set>
#include <string>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/pipeline/resources.hpp"
#include "llmbt/world/disturbance.hpp"

namespace llmbt::eval {

using GoalSet = std::set<std::string>;  ///< atoms as text, order-free

GoalSet goal_set(const std::vector<atl::Atom>& goals);

struct Request {
  std::string text;
  std::vector<GoalSet> goal_sets;      ///< each acceptable
  std::vector<atl::Atom> first_goals;  ///< the first set, in the file's order
  int line = 0;
};

struct Case {
  std::string id, title;
  std::vector<world::DisturbanceKind> kinds;  ///< the disturbances a run may draw
  std::vector<Request> requests;
};

struct Suite {
  std::string name;  ///< the file's stem: "cargo"
  map::SemanticMap map;
  std::vector<Case> cases;
};

/// Throws InputError(path, line, reason): unknown scene, kind, predicate or id. The goals are
/// checked against the ATL of the scene's robot.
Suite load_suite(const std::string& path, const pipeline::Resources& resources);

/// The files of `--suite`: "cargo", "household", "all" (both, from the data folder's bench/),
/// or a .yaml file. InputError naming --suite for anything else.
std::vector<std::string> suite_paths(const std::string& name, const pipeline::Resources& resources);

}  // namespace llmbt::eval
