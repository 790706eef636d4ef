#include "llmbt/pipeline/pipeline.hpp"

#include "llmbt/error.hpp"
#include "llmbt/update/expand.hpp"

namespace llmbt::pipeline {

namespace {

// Keeps what the loop reports in the run record and passes it on to the user's observer.
class Recorder : public update::Observer {
 public:
  Recorder(RunRecord& record, update::Observer* next) : record_(record), next_(next) {}
  void on_tick(std::uint64_t tick, const bt::Tree& tree, const std::string& action) override {
    if (next_) next_->on_tick(tick, tree, action);
  }
  void on_event(std::uint64_t tick, const world::WorldEvent& event) override {
    record_.events.push_back({tick, event});
    if (next_) next_->on_event(tick, event);
  }
  void on_update(std::uint64_t tick, const bt::Tree& tree,
                 const update::TreeUpdate& update) override {
    record_.updates.push_back({tick, update, tree.size()});
    if (next_) next_->on_update(tick, tree, update);
  }

 private:
  RunRecord& record_;
  update::Observer* next_;
};

}  // namespace

Pipeline::Pipeline(const Resources& resources, map::SemanticMap map,
                   const PipelineSettings& settings)
    : map_(std::move(map)),
      library_(settings.atl.empty() ? resources.library(map_.robot.kind)
                                    : atl::load_library(settings.atl)),
      parser_(resources.parser(map_.robot.kind, settings.parser_model)),
      filter_(resources.filter(map_.robot.kind, parser_)) {}

reasoning::Reasoning Pipeline::reason(const std::string& request, reasoning::StepWriter& writer,
                                      const AskUser& ask) const {
  reasoning::ReasonHooks hooks;
  hooks.check = [this](const std::string& steps) -> std::optional<std::string> {
    parser::ParseResult parsed;
    try {
      parsed = parse(steps, "the model's steps");
    } catch (const InputError& e) {  // a reply too large to read is the model's fault, not input
      return e.what();
    }
    if (!parsed.errors.empty()) return parsed.errors.front();
    if (parsed.goals.empty()) return "the steps name no action the robot can do";
    return std::nullopt;
  };
  hooks.ask = [&ask](const std::string& q) { return ask ? ask(q) : std::optional<std::string>{}; };
  return reasoning::reason(writer, filter_, request, map_, hooks);
}

parser::ParseResult Pipeline::parse(const std::string& steps, const std::string& source) const {
  return parser_.parse(steps, map_, library_, source);
}

bt::Tree Pipeline::initial_tree(const std::vector<atl::Atom>& goals) const {
  return update::initial_tree(library_, goals);
}

RunRecord Pipeline::run(const std::vector<atl::Atom>& goals, world::World& world,
                        const RunOptions& options) const {
  RunRecord record{goals, initial_tree(goals), {}, {}, {}};
  Recorder recorder(record, options.observer);
  record.result = update::run(record.tree, world, update::Task{library_, goals}, options.bounds,
                              options.trace, &recorder);
  return record;
}

}  // namespace llmbt::pipeline
