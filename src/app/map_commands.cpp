// `llmbt map check FILE`.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "data_dir.hpp"
#include "llmbt/map/extents.hpp"
#include "llmbt/map/map_xml.hpp"

namespace llmbt::app {

void add_map_commands(CLI::App& app) {
  CLI::App* map = app.add_subcommand("map", "Semantic maps (schema v1 XML)");
  map->require_subcommand(1);
  auto* check_cmd = map->add_subcommand(
      "check", "Validate a semantic map, summarise it and say what extents are inferred");
  auto path = std::make_shared<std::string>();
  check_cmd->add_option("FILE", *path, "semantic map XML file")->required();
  check_cmd->callback([path] {
    map::SemanticMap m = map::read_map_file(*path);
    std::cout << *path << ": valid semantic map v1\n" << map::summarize(m);
    // Notes, not errors: what a world or camera will assume where the map says nothing.
    for (const map::Inference& i : map::complete_extents(m, default_extent_rules()))
      std::cout << "note: " << i.text << "\n";
  });
}

}  // namespace llmbt::app
