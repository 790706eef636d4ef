// load_physics_config: data/world/mujoco.yaml and the robot files it names.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <filesystem>

#include "../common/config_reader.hpp"
#include "../common/read_file.hpp"
#include "../common/yaml_file.hpp"
#include "llmbt/physics/mujoco_world.hpp"

namespace llmbt::physics {

namespace {

constexpr std::array<std::pair<std::string_view, double PhysicsConfig::*>, 15> kNumbers{{
    {"timestep", &PhysicsConfig::timestep},
    {"tick_seconds", &PhysicsConfig::tick_seconds},
    {"joint_speed", &PhysicsConfig::joint_speed},
    {"tool_speed", &PhysicsConfig::tool_speed},
    {"ramp_seconds", &PhysicsConfig::ramp_seconds},
    {"finger_speed", &PhysicsConfig::finger_speed},
    {"base_speed", &PhysicsConfig::base_speed},
    {"door_speed", &PhysicsConfig::door_speed},
    {"door_open_angle", &PhysicsConfig::door_open_angle},
    {"approach", &PhysicsConfig::approach},
    {"release_height", &PhysicsConfig::release_height},
    {"density", &PhysicsConfig::density},
    {"friction", &PhysicsConfig::friction},
    {"settled_speed", &PhysicsConfig::settled_speed},
    {"max_skill_seconds", &PhysicsConfig::max_skill_seconds},
}};

using Reader = llmbt::detail::ConfigReader;

void read_entry(const Reader& r, const std::string& key, const YAML::Node& v, PhysicsConfig& c) {
  auto number =
      std::find_if(kNumbers.begin(), kNumbers.end(), [&](auto& k) { return k.first == key; });
  if (number != kNumbers.end())
    c.*(number->second) = r.positive(v, key);
  else if (key == "arm_file")
    c.arm_file = r.text(v, key);
  else if (key == "base_file")
    c.base_file = r.text(v, key);
  else if (key == "obstacles")
    c.obstacles = r.positive_int(v, key);
  else
    r.fail(v, "unknown setting '" + key + "'");
}

}  // namespace

PhysicsConfig load_physics_config(const std::string& path, const std::string& data_dir) {
  PhysicsConfig c = llmbt::detail::yaml_errors_as_input(path, [&]() -> PhysicsConfig {
    const YAML::Node root = llmbt::detail::read_yaml_file(path);
    PhysicsConfig out;
    if (root.IsNull()) return out;
    const Reader r(path);
    for (const auto& entry : r.mapping(root, "the physics settings"))
      read_entry(r, r.key(entry.first), entry.second, out);
    if (out.tick_seconds < out.timestep)
      r.fail(root["tick_seconds"] ? root["tick_seconds"] : root,
             "tick_seconds must be at least one timestep");
    return out;
  });
  const std::filesystem::path dir(data_dir);
  c.arm_file = (dir / c.arm_file).string();
  c.base_file = (dir / c.base_file).string();
  c.arm_xml = llmbt::detail::read_text_file(c.arm_file);
  c.base_xml = llmbt::detail::read_text_file(c.base_file);
  return c;
}

}  // namespace llmbt::physics
