#include "llmbt/eval/suite.hpp"

#include <filesystem>

#include "../common/yaml_file.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"

namespace llmbt::eval {
namespace fs = std::filesystem;

GoalSet goal_set(const std::vector<atl::Atom>& goals) {
  GoalSet s;
  for (const auto& g : goals) s.insert(g.text());
  return s;
}

namespace {

world::DisturbanceKind kind_of(const std::string& token, const std::string& path, int line) {
  for (auto k : {world::DisturbanceKind::Drop, world::DisturbanceKind::ObstacleOn,
                 world::DisturbanceKind::Cover, world::DisturbanceKind::Block,
                 world::DisturbanceKind::Close, world::DisturbanceKind::Move})
    if (world::to_string(k) == token) return k;
  throw InputError(path, line, "unknown disturbance kind '" + token + "'");
}

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

std::string scalar(const YAML::Node& n, const char* key, const std::string& path) {
  const YAML::Node v = n[key];
  if (!v || !v.IsScalar() || v.Scalar().empty())
    throw InputError(path, line_of(n), std::string("'") + key + "' must be a text");
  return v.Scalar();
}

}  // namespace

Suite load_suite(const std::string& path, const pipeline::Resources& resources) {
  return detail::yaml_errors_as_input(path, [&]() -> Suite {
    const YAML::Node root = detail::read_yaml_file(path);
    if (!root.IsMap()) throw InputError(path, 1, "a bench suite is a mapping");
    Suite s;
    s.name = fs::path(path).stem().string();
    s.map = map::read_map_file(resources.scene_path(scalar(root, "scene", path)));
    const atl::Library library = resources.library(s.map.robot.kind);
    const YAML::Node cases = root["cases"];
    if (!cases || !cases.IsSequence() || cases.size() == 0)
      throw InputError(path, line_of(root), "'cases' must be a list");
    for (const YAML::Node& cn : cases) {
      Case c;
      c.id = scalar(cn, "id", path);
      c.title = scalar(cn, "title", path);
      for (const std::string& k : detail::read_strings(cn, "disturbances", path))
        c.kinds.push_back(kind_of(k, path, line_of(cn["disturbances"])));
      const YAML::Node requests = cn["requests"];
      if (!requests || !requests.IsSequence() || requests.size() == 0)
        throw InputError(path, line_of(cn), "'requests' must be a list");
      for (const YAML::Node& rn : requests) {
        Request q;
        q.text = scalar(rn, "text", path);
        q.line = line_of(rn);
        for (const std::string& g : detail::read_strings(rn, "goals", path)) {
          const std::vector<atl::Atom> atoms = atl::parse_atoms(g, path, line_of(rn["goals"]));
          for (const auto& a : atoms) library.check_goal(a, &s.map, path, line_of(rn["goals"]));
          if (q.goal_sets.empty()) q.first_goals = atoms;
          q.goal_sets.push_back(goal_set(atoms));
        }
        if (q.goal_sets.empty()) throw InputError(path, q.line, "a request needs a goal set");
        c.requests.push_back(std::move(q));
      }
      s.cases.push_back(std::move(c));
    }
    return s;
  });
}

std::vector<std::string> suite_paths(const std::string& name,
                                     const pipeline::Resources& resources) {
  if (name == "all")
    return {resources.path("bench/cargo.yaml"), resources.path("bench/household.yaml")};
  if (name == "cargo" || name == "household") return {resources.path("bench/" + name + ".yaml")};
  if (name.ends_with(".yaml")) return {name};
  throw InputError("--suite", 0,
                   "'" + name + "' is no suite (cargo, household, all or a .yaml file)");
}

}  // namespace llmbt::eval
