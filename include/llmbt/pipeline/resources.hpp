#pragma once
// Where the pipeline's data lives: one data folder (scenes, ATLs, the parser's model, prompts,
// the filter's words, perception and simulator settings) and, in its robots.yaml, the files each
// robot kind uses unless told otherwise.

#include <map>
#include <string>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/extents.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/parser.hpp"
#include "llmbt/perception/camera.hpp"
#include "llmbt/perception/recognizer.hpp"
#include "llmbt/physics/mujoco_world.hpp"
#include "llmbt/reasoning/prompts.hpp"
#include "llmbt/reasoning/text_filter.hpp"
#include "llmbt/world/simulator.hpp"

namespace llmbt::pipeline {

/// The files one robot kind uses, as absolute paths (robots.yaml gives them relative to the data
/// folder).
struct RobotDefaults {
  std::string atl;             ///< the Action Template Library
  std::string parser_model;    ///< the keyword tagger's folder
  std::string keywords;        ///< the parser's word lists
  std::string prompts;         ///< the folder of the language model's prompts
  std::string filter;          ///< the text filter's words
  std::string offline_writer;  ///< the offline step writer's words
  std::string perception;      ///< the folder of camera.yaml, recognizer.yaml, catalog.yaml
};

/// The simulated camera and the recognizer, with one robot kind's settings.
struct Perception {
  perception::Camera camera;
  perception::Recognizer recognizer;
};

class Resources {
 public:
  /// Reads `data_dir`/robots.yaml. Throws InputError when it is missing or malformed.
  explicit Resources(std::string data_dir);
  /// The data folder a program finds by itself: $LLMBT_DATA, else beside the executable (an
  /// install: ../share/llmbt/data; a build tree: ../data), else ./data.
  static Resources find();

  const std::string& data_dir() const { return data_dir_; }
  /// `relative` inside the data folder.
  std::string path(const std::string& relative) const;
  /// `name` from scenes/ (with or without .xml), or the path of any map file. InputError naming
  /// --scene and listing the scenes when there is neither.
  std::string scene_path(const std::string& name) const;
  /// InputError when robots.yaml does not name the kind.
  const RobotDefaults& defaults(map::RobotKind kind) const;

  atl::Library library(map::RobotKind kind) const;
  /// The Parser with the kind's keywords and the model in `model_dir` (empty: the kind's).
  parser::Parser parser(map::RobotKind kind, const std::string& model_dir = "") const;
  /// The kind's text filter; `parser`, which must outlive it, tells which words mean an action.
  reasoning::TextFilter filter(map::RobotKind kind, const parser::Parser& parser) const;
  reasoning::Prompts prompts(map::RobotKind kind) const;
  /// scenes/users.yaml: where each person of the scenes is.
  reasoning::UserPlaces user_places() const;
  Perception perception(map::RobotKind kind) const;
  /// map/extents.yaml: the extents of locations and objects a map gives none.
  map::ExtentRules extent_rules() const;
  /// The simulator's settings from `path` (empty: world/simulator.yaml) with the extent rules.
  world::SimulatorConfig simulator_config(const std::string& path = "") const;
  /// The physics world's settings from `path` (empty: world/mujoco.yaml), its robot files, and
  /// the perception catalog's colors and shape words to paint and shape its bodies by.
  physics::PhysicsConfig physics_config(const std::string& path = "") const;

 private:
  std::string data_dir_;
  std::map<map::RobotKind, RobotDefaults> robots_;
};

}  // namespace llmbt::pipeline
