// llmbt::pipeline in-process: the data folder and its per-robot defaults, and a request going
// through reason -> parse -> run with a scripted step writer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/pipeline/pipeline.hpp"
#include "llmbt/pipeline/step_writers.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"

namespace {
using namespace llmbt;
namespace fs = std::filesystem;

// Answers each turn with the next of `answers`, the last one again when they run out.
class ScriptedWriter : public reasoning::StepWriter {
 public:
  explicit ScriptedWriter(std::vector<std::string> answers) : answers_(std::move(answers)) {}
  reasoning::Answer answer(const reasoning::Conversation& c, const map::SemanticMap&) override {
    asked.push_back(c.request);
    const std::size_t i = std::min(next_++, answers_.size() - 1);
    return {answers_[i], reasoning::AnswerFormat::Text, std::nullopt};
  }
  std::string describe() const override { return "scripted"; }
  std::vector<std::string> asked;

 private:
  std::vector<std::string> answers_;
  std::size_t next_ = 0;
};

TEST(Resources, EachRobotKindHasItsFilesInTheDataFolder) {
  const pipeline::Resources r(LLMBT_DATA);
  for (auto kind : {map::RobotKind::FixedManipulator, map::RobotKind::MobileManipulator}) {
    const pipeline::RobotDefaults& d = r.defaults(kind);
    for (const std::string& file : {d.atl, d.keywords, d.filter, d.offline_writer})
      EXPECT_TRUE(fs::is_regular_file(file)) << file;
    for (const std::string& dir : {d.parser_model, d.prompts, d.perception})
      EXPECT_TRUE(fs::is_directory(dir)) << dir;
  }
  EXPECT_NE(r.defaults(map::RobotKind::MobileManipulator).atl.find("mobile_manipulator.yaml"),
            std::string::npos);
  EXPECT_EQ(r.scene_path("cargo_sorting"), std::string(LLMBT_DATA) + "/scenes/cargo_sorting.xml");
  EXPECT_THROW(r.scene_path("no_such_scene"), InputError);
}

TEST(Resources, AFolderWithoutRobotsYamlOrWithAnUnknownKindIsBadInput) {
  const fs::path dir = fs::temp_directory_path() / ("llmbt_res_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  EXPECT_THROW(pipeline::Resources{dir.string()}, InputError);
  std::ofstream(dir / "robots.yaml") << "hexapod:\n  atl: atl/hexapod.yaml\n";
  try {
    pipeline::Resources{dir.string()};
    ADD_FAILURE() << "an unknown robot kind was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robots.yaml:1: 'hexapod' is no robot kind"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "robots.yaml") << "fixed_manipulator:\n  atl: atl/x.yaml\n";
  EXPECT_THROW(pipeline::Resources{dir.string()}, InputError);  // the other files are missing
  fs::remove_all(dir);
}

class PipelineRun : public ::testing::Test {
 protected:
  const pipeline::Resources resources_{LLMBT_DATA};
  const pipeline::Pipeline pipeline_{resources_,
                                     map::read_map_file(resources_.scene_path("cargo_sorting"))};
};

TEST_F(PipelineRun, StepsTheParserCannotReadAreAskedForAgain) {
  ScriptedWriter writer(
      {"1. Dance a little.", "1. Pick up the blue ball.\n2. Place it on layer 1."});
  const reasoning::Reasoning r = pipeline_.reason("blue ball to layer 1", writer);
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_EQ(r.answers.size(), 2u);
  EXPECT_EQ(r.steps.size(), 2u);
}

TEST_F(PipelineRun, AQuestionGoesToTheUserWhenSomeoneCanBeAsked) {
  ScriptedWriter writer(
      {"QUESTION: Which ball?", "1. Pick up the blue ball.\n2. Place it on layer 1."});
  std::string question;
  const reasoning::Reasoning r =
      pipeline_.reason("a ball to layer 1", writer, [&](const std::string& q) {
        question = q;
        return std::optional<std::string>("the blue one");
      });
  ASSERT_FALSE(r.failure) << *r.failure;
  EXPECT_EQ(question, "Which ball?");
  ScriptedWriter again({"QUESTION: Which ball?"});
  EXPECT_TRUE(pipeline_.reason("a ball to layer 1", again).failure);  // nobody to ask
}

TEST_F(PipelineRun, FromStepsToAVerdictWithADisturbanceOnTheRecord) {
  const parser::ParseResult parsed =
      pipeline_.parse("1. Pick up the blue ball.\n2. Place it on layer 1.\n");
  ASSERT_TRUE(parsed.errors.empty()) << parsed.errors.front();
  const std::vector<atl::Atom> goals = parser::goal_atoms(parsed);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].text(), "On(object_3, layer_1)");
  const auto drop = world::parse_disturbances("drop@start:PlaceIn", "test");
  world::KinematicSimulator sim(pipeline_.map(), resources_.simulator_config(), drop, 1);
  const pipeline::RunRecord record = pipeline_.run(goals, sim);
  EXPECT_TRUE(record.succeeded()) << record.result.reason;
  ASSERT_EQ(record.events.size(), 1u);
  EXPECT_EQ(record.events[0].event.kind, "drop");
  EXPECT_EQ(record.events[0].event.object, "object_3");  // the one it held, typed, not in text
  EXPECT_FALSE(record.events[0].event.place.empty());
  ASSERT_FALSE(record.updates.empty());
  EXPECT_EQ(record.updates[0].update.kind, update::TreeUpdate::Kind::Expanded);
  EXPECT_EQ(record.updates.back().nodes, record.tree.size());  // the last change made the tree
  EXPECT_GT(record.tree.size(), pipeline_.initial_tree(goals).size());
}

}  // namespace
