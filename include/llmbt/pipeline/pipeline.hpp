#pragma once
// The paper's pipeline in one object: a request -> Reasoning's steps -> the Parser's goals ->
// the initial tree -> BTs Update in a world -> a run record. Each step can be called alone:
//
//   const auto resources = llmbt::pipeline::Resources::find();
//   llmbt::pipeline::Pipeline pipeline(resources, llmbt::map::read_map_file(path));
//   auto writer = make_step_writer(resources, pipeline.map().robot.kind, {}, pipeline.parser());
//   const auto thought = pipeline.reason("put the apple on the plate", *writer);
//   const auto parsed = pipeline.parse(llmbt::reasoning::numbered(thought.steps));
//   llmbt::world::KinematicSimulator sim(pipeline.map(), resources.simulator_config(), {}, 1);
//   const auto record = pipeline.run(llmbt::parser::goal_atoms(parsed), sim);

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/bt/tree.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/parser.hpp"
#include "llmbt/pipeline/resources.hpp"
#include "llmbt/reasoning/reasoner.hpp"
#include "llmbt/reasoning/text_filter.hpp"
#include "llmbt/update/update_loop.hpp"
#include "llmbt/world/world.hpp"

namespace llmbt::pipeline {

struct PipelineSettings {
  std::string atl;           ///< ATL file; empty: the map's robot kind's
  std::string parser_model;  ///< parser model folder; empty: the robot kind's
};

struct RunOptions {
  update::Bounds bounds;
  update::Trace* trace = nullptr;        ///< JSON lines of every tick and update, when given
  update::Observer* observer = nullptr;  ///< told of every tick, world event and tree update
};

/// What happened in one run of BTs Update.
struct RunRecord {
  struct Event {
    std::uint64_t tick = 0;
    world::WorldEvent event;
  };
  struct Update {
    std::uint64_t tick = 0;
    update::TreeUpdate update;
    std::size_t nodes = 0;  ///< the tree's size after it
  };
  std::vector<atl::Atom> goals;
  bt::Tree tree;  ///< as BTs Update left it
  update::Result result;
  std::vector<Event> events;    ///< what the world did (disturbances), in order
  std::vector<Update> updates;  ///< every change of the tree, in order
  bool succeeded() const { return result.verdict == update::Verdict::Success; }
};

/// The user's answer to a question of the model, or nothing when no one can be asked.
using AskUser = std::function<std::optional<std::string>(const std::string& question)>;

class Pipeline {
 public:
  /// Loads the ATL and the parser for `map`'s robot (or those `settings` name). Throws
  /// InputError for a file that is missing or malformed.
  Pipeline(const Resources& resources, map::SemanticMap map, const PipelineSettings& settings = {});
  Pipeline(const Pipeline&) = delete;  // the filter refers to the parser inside
  Pipeline& operator=(const Pipeline&) = delete;

  const map::SemanticMap& map() const { return map_; }
  const atl::Library& library() const { return library_; }
  const parser::Parser& parser() const { return parser_; }

  /// Reasoning: the steps `writer` gives for `request`, filtered and checked with the Parser
  /// (steps it cannot read are asked again). ModelError from the writer passes through.
  reasoning::Reasoning reason(const std::string& request, reasoning::StepWriter& writer,
                              const AskUser& ask = {}) const;
  /// The Parser on numbered steps. InputError when they are larger than the parser reads.
  parser::ParseResult parse(const std::string& steps, const std::string& source = "steps") const;
  /// The tree of the goals before BTs Update changes it (the paper's initial BT).
  bt::Tree initial_tree(const std::vector<atl::Atom>& goals) const;
  /// BTs Update from the initial tree of `goals` in `world` until a verdict.
  RunRecord run(const std::vector<atl::Atom>& goals, world::World& world,
                const RunOptions& options = {}) const;

 private:
  map::SemanticMap map_;
  atl::Library library_;
  parser::Parser parser_;
  reasoning::TextFilter filter_;
};

}  // namespace llmbt::pipeline
