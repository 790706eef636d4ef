// `llmbt parse`, `llmbt run --steps` and `llmbt eval-parser` with the shipped model, as users
// script them: DESIGN.md's JSON, errors instead of guesses, exit 2 for bad input.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {
namespace fs = std::filesystem;

class ParserCli : public llmbt_test::CliTest {
 protected:
  static std::string scene(const std::string& name) { return data("scenes/" + name + ".xml"); }
};

TEST_F(ParserCli, ParseJsonHasGoalsWithRoleIdsKeywordsAndErrors) {
  const auto r = run("parse --map " + scene("cargo_sorting") + " --steps - --json",
                     "Sure! Here are the steps:\n1. Pick up the red ball.\n"
                     "2. Put it on position 2 of layer 1.\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["goals"].size(), 1u) << r.out;
  EXPECT_EQ(j["goals"][0]["condition"], "On");
  EXPECT_EQ(j["goals"][0]["target"], "object_9");
  EXPECT_EQ(j["goals"][0]["destination"], "position_12");
  EXPECT_TRUE(j["goals"][0]["location"].is_null());
  EXPECT_TRUE(j["errors"].empty());
  EXPECT_NE(std::find(j["keywords"].begin(), j["keywords"].end(),
                      nlohmann::json{{"text", "red ball"}, {"label", "Target"}}),
            j["keywords"].end())
      << r.out;
}

TEST_F(ParserCli, AStepAFixedArmCannotDoIsANoteNotAnError) {
  const auto r = run("parse --map " + scene("cargo_sorting") + " --steps - --json",
                     "1. Go to the table.\n2. Pick up the green block.\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["errors"].empty()) << r.out;
  ASSERT_EQ(j["notes"].size(), 1u) << r.out;
  EXPECT_NE(j["notes"][0].get<std::string>().find("line 1 (go)"), std::string::npos);
  EXPECT_EQ(j["goals"][0]["text"], "Holding(object_1)");
}

TEST_F(ParserCli, UnknownObjectsAndActionsAreReportedNotGuessed) {
  const auto r = run("parse --map " + scene("household_service") + " --json --steps " +
                     file("steps.txt",
                          "1. Go to the kitchen.\n2. Grab the banana.\n"
                          "3. Wipe the table.\n"));
  EXPECT_EQ(r.exit_code, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["goals"].empty()) << r.out;
  const std::string errors = j["errors"].dump();
  EXPECT_NE(errors.find("banana"), std::string::npos) << errors;
  EXPECT_NE(errors.find("unknown action 'wipe'"), std::string::npos) << errors;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(ParserCli, BadInputIsExitTwoWithOneLine) {
  for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
           {"parse --map " + scene("cargo_sorting") + " --steps " + file("empty.txt", "\n \n"),
            "no steps"},
           {"parse --map " + scene("cargo_sorting") + " --steps " + (dir_ / "none.txt").string(),
            "none.txt: no such file"},
           {"parse --map " + file("bad.xml", "<semantic_map") + " --steps -", "bad.xml:1"},
           {"parse --map " + scene("cargo_sorting") + " --steps - --model " + dir_.string(),
            "config.json: no such file"},
           {"run --scene cargo_sorting", "give the task as --request, --steps or --goals"},
       }) {
    const auto r = run(args, "1. Pick up the red ball.\n");
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST_F(ParserCli, AMalformedTrainingRecordIsBadInput) {
  const fs::path model = dir_ / "model";
  fs::copy(data("models/parser"), model);
  file("model/training.json", R"({"seed": "one", "corpus": {"train": 10}})");
  const auto r = run("eval-parser --model " + model.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("training.json: seed and corpus"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(ParserCli, RunFromStepsFinishesTheTaskInSimulation) {
  const auto r = run("run --scene household_service --json --disturb random --seed 3 --steps -",
                     "1. Go to the kitchen.\n2. Open the fridge.\n3. Take the juice.\n"
                     "4. Go back to the living room.\n5. Put the juice on the desk.\n");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "success") << r.out;
}

TEST_F(ParserCli, RunRefusesStepsWithProblems) {
  const auto r = run("run --scene cargo_sorting --steps -",
                     "1. Pick up the purple pyramid.\n2. Put it on layer 2.\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("the map has nothing called 'purple"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("cannot become a task"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("verdict"), std::string::npos) << "it ran anyway:\n" << r.out;
}

// A guard on the parser's figures (eval-parser): the generated test split nearly all right, and
// the hand-written development sets (A-D, 210 lists) not below where the parser stands (96.7%).
TEST_F(ParserCli, EvalParserFiguresDoNotFallBelowTheShippedModel) {
#if defined(__SANITIZE_ADDRESS__)
  // A figure, the same in every build; over 3 minutes of CI under the sanitizers, whose memory
  // checks of these code paths the parser's other tests give.
  GTEST_SKIP() << "figures are checked in the release build";
#endif
  const auto r = run("eval-parser --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  int right = 0, all = 0;
  for (const auto& set : j["hand_written"]) {
    right += set["exact"].get<int>();
    all += set["lists"].get<int>();
  }
  EXPECT_GE(all, 200);
  EXPECT_GE(right, 0.95 * all) << r.out;
  EXPECT_GE(j["test_split"]["exact"].get<int>(), 0.95 * j["test_split"]["answers"].get<int>());
  EXPECT_GT(j["test_split"]["labels"]["all"]["f1"].get<double>(), 0.95);
}

}  // namespace
