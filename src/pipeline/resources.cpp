#include "llmbt/pipeline/resources.hpp"

#include <cstdlib>
#include <filesystem>

#include "../common/yaml_file.hpp"
#include "llmbt/error.hpp"
#include "llmbt/perception/catalog.hpp"

namespace llmbt::pipeline {
namespace fs = std::filesystem;

namespace {

RobotDefaults read_defaults(const YAML::Node& node, const std::string& data_dir,
                            const std::string& path) {
  auto file = [&](const char* key) {
    const YAML::Node v = node[key];
    if (!v || !v.IsScalar() || v.Scalar().empty())
      throw InputError(path, node.Mark().line + 1, std::string("'") + key + "' must be a path");
    return (fs::path(data_dir) / v.Scalar()).string();
  };
  return {file("atl"),    file("parser_model"),   file("keywords"),  file("prompts"),
          file("filter"), file("offline_writer"), file("perception")};
}

}  // namespace

Resources::Resources(std::string data_dir) : data_dir_(std::move(data_dir)) {
  const std::string path = this->path("robots.yaml");
  detail::yaml_errors_as_input(path, [&] {
    const YAML::Node root = detail::read_yaml_file(path);
    if (!root.IsMap()) throw InputError(path, 1, "expected a mapping of robot kinds");
    for (const auto& entry : root) {
      const std::string name = entry.first.as<std::string>();
      const std::optional<map::RobotKind> kind = map::robot_kind_from_string(name);
      if (!kind)
        throw InputError(path, entry.first.Mark().line + 1,
                         "'" + name + "' is no robot kind (fixed_manipulator, mobile_manipulator)");
      robots_[*kind] = read_defaults(entry.second, data_dir_, path);
    }
    return 0;
  });
}

Resources Resources::find() {
  if (const char* env = std::getenv("LLMBT_DATA"); env && *env) return Resources(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (const fs::path& candidate :
         {exe.parent_path() / "../share/llmbt/data", exe.parent_path() / "../data"})
      if (fs::is_regular_file(candidate / "robots.yaml", ec))
        return Resources(fs::weakly_canonical(candidate).string());
  return Resources("data");
}

std::string Resources::path(const std::string& relative) const {
  return (fs::path(data_dir_) / relative).string();
}

std::string Resources::scene_path(const std::string& name) const {
  std::error_code ec;
  if (fs::is_regular_file(name, ec)) return name;
  const fs::path scenes = path("scenes");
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

const RobotDefaults& Resources::defaults(map::RobotKind kind) const {
  const auto it = robots_.find(kind);
  if (it == robots_.end())
    throw InputError(path("robots.yaml"), 0, "no defaults for a " + map::to_string(kind));
  return it->second;
}

atl::Library Resources::library(map::RobotKind kind) const {
  return atl::load_library(defaults(kind).atl);
}

parser::Parser Resources::parser(map::RobotKind kind, const std::string& model_dir) const {
  const RobotDefaults& d = defaults(kind);
  return parser::Parser(parser::Tagger::load(model_dir.empty() ? d.parser_model : model_dir),
                        parser::KeywordParser(d.keywords));
}

reasoning::TextFilter Resources::filter(map::RobotKind kind, const parser::Parser& parser) const {
  const parser::KeywordParser* words = &parser.keywords();
  return reasoning::TextFilter(defaults(kind).filter,
                               [words](const std::string& w) { return words->means_an_action(w); });
}

reasoning::Prompts Resources::prompts(map::RobotKind kind) const {
  reasoning::Prompts prompts = reasoning::load_prompts(defaults(kind).prompts);
  prompts.user_places = user_places();
  return prompts;
}

reasoning::UserPlaces Resources::user_places() const {
  return reasoning::load_user_places(path("scenes/users.yaml"));
}

Perception Resources::perception(map::RobotKind kind) const {
  const fs::path dir = defaults(kind).perception;
  const perception::Catalog catalog = perception::load_catalog((dir / "catalog.yaml").string());
  const map::ExtentRules extents = extent_rules();
  return {perception::Camera(perception::load_camera_settings((dir / "camera.yaml").string()),
                             catalog, extents),
          perception::Recognizer(
              perception::load_recognizer_settings((dir / "recognizer.yaml").string()), catalog,
              extents)};
}

map::ExtentRules Resources::extent_rules() const {
  return map::load_extent_rules(path("map/extents.yaml"));
}

world::SimulatorConfig Resources::simulator_config(const std::string& file) const {
  world::SimulatorConfig rules =
      world::load_simulator_config(file.empty() ? path("world/simulator.yaml") : file);
  rules.extents = extent_rules();
  return rules;
}

physics::PhysicsConfig Resources::physics_config(const std::string& file) const {
  physics::PhysicsConfig c =
      physics::load_physics_config(file.empty() ? path("world/mujoco.yaml") : file, data_dir_);
  const perception::Catalog catalog = perception::load_catalog(path("perception/catalog.yaml"));
  for (const perception::ColorEntry& e : catalog.colors) c.colors[e.name] = e.rgb;
  for (const auto& [word, shape] : catalog.shapes) c.shapes[word] = perception::to_string(shape);
  return c;
}

}  // namespace llmbt::pipeline
