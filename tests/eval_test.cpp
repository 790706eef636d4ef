// llmbt::eval in-process: the judge of Reasoning's steps and the Parser's goals, the paper's
// counting rule, suites with bad input, and the renderers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "llmbt/error.hpp"
#include "llmbt/eval/judge.hpp"
#include "llmbt/eval/renderers.hpp"
#include "llmbt/eval/results.hpp"
#include "llmbt/eval/suite.hpp"
#include "llmbt/map/map_xml.hpp"

namespace {
using namespace llmbt;
using eval::GoalSet;

map::SemanticMap scene(const std::string& name) {
  return map::read_map_file(std::string(LLMBT_DATA) + "/scenes/" + name + ".xml");
}

TEST(Judge, StepsNameAnObjectByItsColorAndShapeNotByAnAmbiguousName) {
  const map::SemanticMap cargo = scene("cargo_sorting");  // three balls: blue, green, red
  const GoalSet goal{"On(object_3, layer_1)"};
  EXPECT_EQ(
      eval::first_unmentioned("1. Pick up the blue ball.\n2. Place it on layer 1.\n", cargo, goal),
      "");
  EXPECT_EQ(eval::first_unmentioned("1. Pick up the blue sphere.\n2. Place it on layer 1.\n", cargo,
                                    goal),
            "");
  EXPECT_EQ(eval::first_unmentioned("1. Pick up the ball.\n2. Place it on layer 1.\n", cargo, goal),
            "object_3");
  EXPECT_EQ(eval::first_unmentioned("1. Pick up the blue ball.\n2. Place it on the shelf.\n", cargo,
                                    goal),
            "layer_1");
  // A part of the place names it: the steps chose the slot.
  EXPECT_EQ(eval::first_unmentioned("1. Pick up the blue ball.\n2. Place it on position 2 of "
                                    "layer 1.\n",
                                    cargo, goal),
            "");
}

TEST(Judge, GoalsMeetTheExpectedSetInAPartOfThePlaceAndNowhereElse) {
  const map::SemanticMap cargo = scene("cargo_sorting");
  const GoalSet expected{"On(object_3, layer_1)"};
  EXPECT_TRUE(eval::right_goals({"On(object_3, layer_1)"}, expected, cargo));
  EXPECT_TRUE(eval::right_goals({"On(object_3, position_12)"}, expected, cargo));
  EXPECT_FALSE(eval::right_goals({"On(object_3, position_22)"}, expected, cargo));
  EXPECT_FALSE(eval::right_goals({"On(object_9, layer_1)"}, expected, cargo));
  EXPECT_FALSE(eval::right_goals({}, expected, cargo));
  // A goal nobody asked for is wrong...
  EXPECT_FALSE(
      eval::right_goals({"On(object_3, layer_1)", "On(object_9, layer_2)"}, expected, cargo));
}

TEST(Judge, OpeningTheContainerAnExpectedObjectGoesIntoIsAllowed) {
  const map::SemanticMap home = scene("household_service");
  const GoalSet expected{"On(coke, fridge_position_1)"};
  EXPECT_TRUE(eval::right_goals({"Open(fridge)", "On(coke, fridge_position_1)"}, expected, home));
  EXPECT_FALSE(eval::right_goals({"Open(fridge)", "On(coke, table_position_8)"},
                                 {"On(coke, table_position_8)"}, home));
}

TEST(Judge, TheCausesNameWhatIsMissingAndWhatWasExpected) {
  const map::SemanticMap cargo = scene("cargo_sorting");
  eval::Request q;
  q.text = "the blue ball to layer 1";
  q.goal_sets = {{"On(object_3, layer_1)"}};
  EXPECT_EQ(eval::judge_steps("1. Pick up the blue ball.\n", cargo, q),
            "the steps do not name layer_1");
  EXPECT_EQ(eval::judge_steps("1. Put the blue ball on layer 1.\n", cargo, q), std::nullopt);
  EXPECT_EQ(eval::judge_goals({}, cargo, q), "goals (none), expected On(object_3, layer_1)");
  EXPECT_EQ(eval::judge_goals({atl::parse_atom("On(object_3, position_13)", "t", 0)}, cargo, q),
            std::nullopt);
}

eval::RequestRun run_that(bool reasoning, bool parser, bool update, bool expected) {
  eval::RequestRun r;
  r.reasoning_ok = reasoning;
  r.parser_ok = parser;
  r.update_ok = update;
  r.expected_ok = expected;
  return r;
}

// A stage's ALL is the previous stage's S; Overall and BTs Update* count every run.
TEST(StageCounts, EachStageIsCountedOverTheRunsThePreviousOnePassed) {
  eval::StageCounts counts;
  counts.add(run_that(false, false, false, true));
  counts.add(run_that(true, false, false, true));
  counts.add(run_that(true, true, false, false));
  counts.add(run_that(true, true, true, true));
  EXPECT_EQ(counts.reasoning().text(), "3/4");
  EXPECT_EQ(counts.parser().text(), "2/3");
  EXPECT_EQ(counts.update().text(), "1/2");
  EXPECT_EQ(counts.overall().text(), "1/4");
  EXPECT_EQ(counts.expected().text(), "3/4");
  EXPECT_DOUBLE_EQ(counts.update().share(), 0.5);
  EXPECT_DOUBLE_EQ(eval::StageCounts().parser().share(), 0.0);  // nothing to count: no division
}

eval::SuiteResult small_result() {
  eval::SuiteResult s;
  s.suite = "mine";
  s.title = "Table II: mine";
  eval::RequestRun bad = run_that(true, false, false, true);
  bad.text = "say \"hi\", then go";
  bad.stage = "parser";
  bad.cause = "goals (none), expected On(a, b)";
  s.cases.push_back({"greet", "Greet", {bad, run_that(true, true, true, true)}});
  return s;
}

TEST(Renderers, TextJsonAndCsvCountTheSameWay) {
  const eval::SuiteResult s = small_result();
  const std::string text = eval::to_text(s);
  EXPECT_NE(text.find("Greet"), std::string::npos) << text;
  EXPECT_NE(text.find("greet #1 \"say \"hi\", then go\": parser: goals (none)"), std::string::npos)
      << text;
  const auto j = nlohmann::json::parse(eval::to_json({s}));
  EXPECT_EQ(j["cases"][0]["parser"]["s"], 1);
  EXPECT_EQ(j["cases"][0]["parser"]["all"], 2);
  EXPECT_EQ(j["cases"][0]["update"]["all"], 1);
  const std::string csv = eval::to_csv({s});
  EXPECT_NE(csv.find("\"say \"\"hi\"\", then go\""), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // the header and two runs
}

class SuiteFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("llmbt_suite_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(path_) << text;
    return path_.string();
  }
  void TearDown() override { std::filesystem::remove(path_); }
  const pipeline::Resources resources_{LLMBT_DATA};
  std::filesystem::path path_;
};

TEST_F(SuiteFile, AGoodSuiteLoadsWithItsGoalSets) {
  const eval::Suite s = eval::load_suite(write(R"yaml(scene: cargo_sorting
cases:
  - id: one
    title: One
    disturbances: [drop]
    requests:
      - text: "blue ball to layer 1"
        goals: ["On(object_3, layer_1)", "On(object_3, position_12)"]
)yaml"),
                                         resources_);
  ASSERT_EQ(s.cases.size(), 1u);
  EXPECT_EQ(s.cases[0].requests[0].goal_sets.size(), 2u);
  EXPECT_EQ(s.cases[0].requests[0].first_goals.at(0).text(), "On(object_3, layer_1)");
}

TEST_F(SuiteFile, BadInputNamesTheFileAndTheLine) {
  const std::string kinds = write(R"yaml(scene: cargo_sorting
cases:
  - id: one
    title: One
    disturbances: [earthquake]
    requests:
      - text: "x"
        goals: ["On(object_3, layer_1)"]
)yaml");
  try {
    eval::load_suite(kinds, resources_);
    FAIL() << "an unknown disturbance kind was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":5: unknown disturbance kind 'earthquake'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(eval::load_suite(write("scene: cargo_sorting\ncases:\n  - id: one\n    title: One\n"
                                      "    disturbances: []\n    requests:\n      - text: x\n"
                                      "        goals: [\"On(object_3, nowhere)\"]\n"),
                                resources_),
               InputError);
  EXPECT_THROW(eval::suite_paths("everything", resources_), InputError);
}

}  // namespace
