// `llmbt bench` and `llmbt run --report`: the paper's tables from data/bench/ with the offline
// step writer, each stage judged in turn, the BTs Update column on the expected goals, bad
// case files as one line, and the HTML reports.
#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/reasoning/prompts.hpp"
#include "llmbt/reasoning/record_replay.hpp"

namespace {

namespace fs = std::filesystem;

class BenchCli : public llmbt_test::CliTest {};

TEST_F(BenchCli, BothTablesWithTheOfflineWriter) {
  const auto r = run("bench --suite all --llm offline");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* text : {"Table II: cargo_sorting", "Table III: household_service",
                           "Reasoning by offline step writer", "BTs Update*", "Sort by color",
                           "Go somewhere", "failures:"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

// The stages are judged one after the other, and BTs Update on the expected goals of every
// request is at least the paper's (87 of 88 solvable runs in cargo, 77 of 77 in household).
TEST_F(BenchCli, StagesAreJudgedInTurnAndBtsUpdateSolvesTheExpectedGoals) {
  for (const char* suite : {"cargo", "household"}) {
    const auto r = run(std::string("bench --suite ") + suite + " --llm offline --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["cases"].size(), 5u);
    int solved = 0, all = 0;
    for (const auto& c : j["cases"]) {
      EXPECT_EQ(c["reasoning"]["all"], 20);
      EXPECT_EQ(c["parser"]["all"], c["reasoning"]["s"]);
      EXPECT_EQ(c["update"]["all"], c["parser"]["s"]);
      EXPECT_EQ(c["overall"]["s"], c["update"]["s"]);
      solved += c["update_on_expected_goals"]["s"].get<int>();
      all += c["update_on_expected_goals"]["all"].get<int>();
      for (const auto& run : c["runs"]) {
        if (!run["update"].get<bool>()) {
          EXPECT_FALSE(run["cause"].get<std::string>().empty());
        }
        if (!run["reasoning"].get<bool>()) {
          EXPECT_EQ(run["stage"], "reasoning");
        }
      }
    }
    EXPECT_EQ(all, 100);
    EXPECT_GE(solved, 99) << suite;
  }
}

TEST_F(BenchCli, CsvAndHtmlReport) {
  const std::string csv = (dir_ / "runs.csv").string(), html = (dir_ / "bench.html").string();
  const auto r = run("bench --suite household --llm offline --csv " + csv + " --report " + html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string rows = llmbt_test::slurp(csv);
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 101);  // a header and 100 runs
  const std::string page = llmbt_test::slurp(html);
  for (const char* text : {"<!DOCTYPE html>", "Table III", "<table", "<svg", "Bring one item"})
    EXPECT_NE(page.find(text), std::string::npos) << text;
  EXPECT_EQ(page.find("http://"), page.find("http://www.w3.org/2000/svg"));  // nothing fetched
  EXPECT_EQ(page.find("<script"), std::string::npos);
}

TEST_F(BenchCli, BadCaseFilesAreOneLine) {
  const std::string bad = file("bad.yaml",
                               "scene: cargo_sorting\ncases:\n  - id: x\n    title: X\n"
                               "    disturbances: [drop]\n    requests:\n"
                               "      - text: \"put it away\"\n"
                               "        goals: [\"On(object_99, layer_1)\"]\n");
  const auto r = run("bench --suite " + bad + " --llm offline");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:8:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("object_99"), std::string::npos) << r.err;
  const auto kind = run("bench --suite " +
                        file("kind.yaml",
                             "scene: cargo_sorting\ncases:\n  - id: x\n    title: X\n"
                             "    disturbances: [earthquake]\n    requests: []\n") +
                        " --llm offline");
  EXPECT_EQ(kind.exit_code, 2);
  EXPECT_NE(kind.err.find("unknown disturbance kind 'earthquake'"), std::string::npos) << kind.err;
  EXPECT_EQ(run("bench --suite nowhere --llm offline").exit_code, 2);
}

// The shipped cassette (answers of a Claude agent, data/bench/README.md) still fits the prompts
// and maps: every chat is answered from it, and the tables stay where they were recorded.
TEST_F(BenchCli, TheShippedCassetteReplaysBothTables) {
  const auto r =
      run("bench --suite all --json --replay " + data("bench/cassette_claude_agent.jsonl"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("has no reply for this chat"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  for (const auto& table : j) {
    EXPECT_NE(table["writer"].get<std::string>().find("replay of"), std::string::npos);
    int overall = 0, update = 0, parsed = 0;
    for (const auto& c : table["cases"]) {
      overall += c["overall"]["s"].get<int>();
      update += c["update"]["s"].get<int>();
      parsed += c["update"]["all"].get<int>();
    }
    EXPECT_GE(overall, 95) << table["scene"];
    EXPECT_EQ(update, parsed) << table["scene"] << ": BTs Update failed a run";
  }
}

// How the Parser's goals are judged, on replies written here for a small case of the household
// scene: a slot of the expected place is right, an opening the plan needs is right, any other
// goal is wrong, and steps that name less than the expected place fail Reasoning.
class BenchJudge : public BenchCli {
 protected:
  // A one-case suite of (request, expected goal) pairs, and a cassette answering each request.
  std::string suite(const std::vector<std::array<std::string, 3>>& requests) {
    const std::string scene = "household_service";
    llmbt::reasoning::Prompts prompts = llmbt::reasoning::load_prompts(data("prompts"));
    prompts.user_places = llmbt::reasoning::load_user_places(data("scenes/users.yaml"));
    const llmbt::map::SemanticMap map = llmbt::map::read_map_file(data("scenes/" + scene + ".xml"));
    std::string yaml = "scene: " + scene +
                       "\ncases:\n  - id: judge\n    title: Judge\n    disturbances: [drop]\n"
                       "    requests:\n";
    std::string cassette;
    for (const auto& [text, goal, reply] : requests) {
      yaml += "      - text: \"" + text + "\"\n        goals: [\"" + goal + "\"]\n";
      const nlohmann::json line = {
          {"key", llmbt::reasoning::chat_key(prompts.first_chat(map, text))}, {"reply", reply}};
      cassette += line.dump() + "\n";
    }
    cassette_ = file("judge.jsonl", cassette);
    return file("judge.yaml", yaml);
  }
  std::string cassette_;
};

TEST_F(BenchJudge, ASlotOfTheExpectedPlaceAndANeededOpeningAreRightAnythingElseIsNot) {
  const std::string cases = suite({
      {"Put the candy on layer 2.", "On(candy, layer_2)",
       "1. Pick up the candy.\n2. Place the candy on position 2 of layer 2."},
      {"Bring me the juice.", "On(juice, desk_top)",
       "1. Go to the kitchen.\n2. Open the fridge.\n3. Pick up the juice.\n4. Go to the living "
       "room.\n5. Place the juice on the top of the desk."},
      {"Put the candy on position 2 of layer 2.", "On(candy, position_22)",
       "1. Pick up the candy.\n2. Place the candy on layer 2."},
      {"Bring me the milk.", "On(milk, desk_top)",
       "1. Go to the kitchen.\n2. Open the fridge.\n3. Pick up the milk.\n4. Go to the living "
       "room.\n5. Place the milk on the top of the desk."},
  });
  const auto r = run("bench --suite " + cases + " --json --replay " + cassette_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto runs = nlohmann::json::parse(r.out)["cases"][0]["runs"];
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_TRUE(runs[0]["parser"].get<bool>()) << runs[0];
  EXPECT_TRUE(runs[1]["parser"].get<bool>()) << runs[1];
  // Less than the user asked: the steps do not name the slot.
  EXPECT_EQ(runs[2]["stage"], "reasoning") << runs[2];
  EXPECT_NE(runs[2]["cause"].get<std::string>().find("position_22"), std::string::npos);
  // The milk is not in the fridge: opening it is a goal nobody asked for.
  EXPECT_TRUE(runs[3]["reasoning"].get<bool>()) << runs[3];
  EXPECT_FALSE(runs[3]["parser"].get<bool>()) << runs[3];
  EXPECT_NE(runs[3]["cause"].get<std::string>().find("Open(fridge)"), std::string::npos);
}

// The speed suite (bench/speed.cpp) runs the Google Benchmark targets built beside it (times are
// not asserted).
TEST_F(BenchCli, TheSpeedSuiteReportsMedians) {
#if !LLMBT_HAVE_BENCHMARKS
  GTEST_SKIP() << "configured without -DLLMBT_BUILD_BENCHMARKS=ON";
#else
  const auto r =
      run_program(LLMBT_SPEED_EXE " --filter 'AllConditionsTrue/10$|ExpandInsert/1/10$'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("AllConditionsTrue/10 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("per_node="), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ExpandInsert/1/10 "), std::string::npos) << r.out;
#endif
}

// Away from the targets it runs, the speed suite says which one is missing, in one line.
TEST_F(BenchCli, TheSpeedSuiteNamesATargetThatIsNotBuilt) {
#if !LLMBT_HAVE_BENCHMARKS
  GTEST_SKIP() << "configured without -DLLMBT_BUILD_BENCHMARKS=ON";
#else
  const fs::path alone = dir_ / "llmbt_speed";
  fs::copy_file(LLMBT_SPEED_EXE, alone);
  const auto r = run_program(alone.string());
  expect_bad_input(r, "llmbt_bench_tick: not built beside llmbt_speed");
#endif
}

TEST_F(BenchCli, RunReportShowsTheTaskTheUpdatesAndTheDisturbance) {
  const std::string html = (dir_ / "run.html").string();
  const auto r =
      run("run --scene household_service --request \"Please bring me the milk.\" --llm offline "
          "--disturb block:milk@tick:1 --report " +
          html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = llmbt_test::slurp(html);
  for (const char* text :
       {"Please bring me the milk.", "offline step writer", "Pick up the milk.", "kw-Action",
        "On(milk, desk_top)", "Update 1 at tick", "block", "success", "class=\"timeline\""})
    EXPECT_NE(page.find(text), std::string::npos) << text;
  EXPECT_GE(std::count(page.begin(), page.end(), '<'), 100);
  // Graphviz's pictures are inline, with the nodes an update added outlined.
  EXPECT_NE(page.find("<svg"), std::string::npos);
  EXPECT_EQ(page.find("<?xml"), std::string::npos);
}

}  // namespace
