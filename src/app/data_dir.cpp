#include "data_dir.hpp"

#include <cstdlib>
#include <filesystem>

#include "llmbt/error.hpp"

namespace llmbt::app {
namespace fs = std::filesystem;

std::string data_dir() {
  if (const char* env = std::getenv("LLMBT_DATA"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const fs::path& candidate :
         {exe.parent_path() / "../share/llmbt/data", exe.parent_path() / "../data"})
      if (fs::is_directory(candidate / "atl", ec)) return fs::weakly_canonical(candidate).string();
  }
  return "data";
}

std::string scene_path(const std::string& name) {
  std::error_code ec;
  if (fs::is_regular_file(name, ec)) return name;
  const fs::path scenes = fs::path(data_dir()) / "scenes";
  for (const std::string& file : {name, name + ".xml"})
    if (fs::is_regular_file(scenes / file, ec)) return (scenes / file).string();
  std::string known;
  for (const auto& entry : fs::directory_iterator(scenes, ec))
    if (entry.path().extension() == ".xml")
      known += (known.empty() ? "" : ", ") + entry.path().stem().string();
  throw InputError(
      "--scene", 0,
      "no scene or map file '" + name + "'" + (known.empty() ? "" : " (scenes: " + known + ")"));
}

std::string default_atl_path(const map::SemanticMap& map) {
  return (fs::path(data_dir()) / "atl" / (map::to_string(map.robot.kind) + ".yaml")).string();
}

std::string default_model_dir() { return (fs::path(data_dir()) / "models" / "parser").string(); }

map::ExtentRules default_extent_rules() {
  return map::load_extent_rules((fs::path(data_dir()) / "map" / "extents.yaml").string());
}

world::SimulatorConfig load_world_rules(const std::string& path) {
  world::SimulatorConfig rules = world::load_simulator_config(
      path.empty() ? (fs::path(data_dir()) / "world" / "simulator.yaml").string() : path);
  rules.extents = default_extent_rules();
  return rules;
}

}  // namespace llmbt::app
