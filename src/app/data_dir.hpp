#pragma once
// Where llmbt finds data/ (scenes, ATLs, simulator settings): $LLMBT_DATA, else beside the
// executable (an install: ../share/llmbt/data; the build tree: ../data), else ./data.

#include <string>

#include "llmbt/map/extents.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/world/simulator.hpp"

namespace llmbt::app {

std::string data_dir();
// `name` from data/scenes/ (with or without .xml), or the path of any schema-v1 map.
std::string scene_path(const std::string& name);
// data/atl/<robot kind>.yaml for the map's robot.
std::string default_atl_path(const map::SemanticMap& map);
// data/models/parser: the shipped keyword tagger.
std::string default_model_dir();
// data/map/extents.yaml: the extents of locations and objects a map gives none.
map::ExtentRules default_extent_rules();
// The simulator's settings from `path` (empty: data/world/simulator.yaml) with the extent rules.
world::SimulatorConfig load_world_rules(const std::string& path = "");

}  // namespace llmbt::app
