// The `llmbt` command line as users script it: exit 0 on success; on bad input exit 2 with
// one line on stderr that names the file (and line), and no output file touched.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

using llmbt_test::Outcome;
using llmbt_test::slurp;

class Cli : public llmbt_test::CliTest {
 protected:
  // Exit 2 with exactly one line on stderr that contains `needle`.
};

TEST_F(Cli, VersionAndHelp) {
  Outcome v = run("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out.rfind("llmbt ", 0), 0u);
  Outcome h = run("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("bt"), std::string::npos);
  EXPECT_NE(h.out.find("map"), std::string::npos);
  Outcome sub = run("bt render --help");
  EXPECT_EQ(sub.exit_code, 0);
  EXPECT_NE(sub.out.find("--output"), std::string::npos);
}

TEST_F(Cli, UsageErrorsExitTwoWithOneLine) {
  expect_bad_input(run(""), "subcommand");
  expect_bad_input(run("fly"), "fly");
  expect_bad_input(run("bt check"), "FILE");
  expect_bad_input(run("bt render a.xml --frobnicate"), "frobnicate");
}

TEST_F(Cli, BtCheckSummarisesAValidTree) {
  Outcome r = run("bt check " + data("trees/paper_hard_case.xml"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("valid BehaviorTree.CPP v4 tree"), std::string::npos);
  EXPECT_NE(r.out.find("MoveAway×1"), std::string::npos) << r.out;
}

TEST_F(Cli, BtCheckRejectsMalformedTreesWithFileAndLine) {
  const std::string bad = file("bad.xml",
                               "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n"
                               "<Sequence><X/></Sequence>\n</BehaviorTree>\n</root>\n");
  expect_bad_input(run("bt check " + bad), bad + ":3: <Sequence> is not reactive");
  expect_bad_input(run("bt check " + (dir_ / "missing.xml").string()), "missing.xml: no such file");
  expect_bad_input(run("bt check " + dir_.string()), "is a directory");
  expect_bad_input(run("bt check " + file("empty.xml", "")), "empty");
  expect_bad_input(run("bt check " + file("bin.xml", std::string("\x00\x01\x02<", 4))), "bin.xml");
}

TEST_F(Cli, BtRenderWritesEveryFormat) {
  const std::string tree = data("trees/paper_hard_case.xml");
  for (const char* ext : {"svg", "png", "dot", "xml", "txt"}) {
    const std::string out = (dir_ / (std::string("tree.") + ext)).string();
    Outcome r = run("bt render " + tree + " -o " + out);
    EXPECT_EQ(r.exit_code, 0) << ext << ": " << r.err;
    EXPECT_GT(fs::file_size(out), 50u) << ext;
  }
  EXPECT_NE(slurp(dir_ / "tree.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(slurp(dir_ / "tree.png").substr(1, 3), "PNG");
  EXPECT_NE(slurp(dir_ / "tree.dot").find("digraph"), std::string::npos);
  // .xml is the normalized form: rendering it again changes nothing.
  const std::string again = (dir_ / "again.xml").string();
  EXPECT_EQ(run("bt render " + (dir_ / "tree.xml").string() + " -o " + again).exit_code, 0);
  EXPECT_EQ(slurp(again), slurp(dir_ / "tree.xml"));
  EXPECT_EQ(slurp(dir_ / "tree.xml"), slurp(tree));  // the shipped file is normalized
}

TEST_F(Cli, BtRenderWithoutOutputPrintsText) {
  Outcome r = run("bt render " + data("trees/paper_hard_case.xml") + " --ids");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("[MoveAway(object_3, position_12)]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("#1"), std::string::npos);
  EXPECT_EQ(r.out.find("\033["), std::string::npos);  // not a terminal: no colors
}

TEST_F(Cli, BtRenderBadOutputKeepsExistingFiles) {
  const std::string tree = data("trees/paper_hard_case.xml");
  expect_bad_input(run("bt render " + tree + " -o " + (dir_ / "tree.gif").string()),
                   "unknown output format");
  expect_bad_input(run("bt render " + tree + " -o " + (dir_ / "no/such/dir/t.svg").string()),
                   "cannot write");
  const std::string keep = file("keep.svg", "precious");
  const std::string bad = file("bad.xml", "<root/>");
  expect_bad_input(run("bt render " + bad + " -o " + keep), "bad.xml:1:");
  EXPECT_EQ(slurp(keep), "precious");
}

TEST_F(Cli, MapCheckSummarisesTheShippedScenes) {
  for (const char* scene : {"scenes/cargo_sorting.xml", "scenes/household_service.xml"}) {
    Outcome r = run("map check " + data(scene));
    EXPECT_EQ(r.exit_code, 0) << scene << ": " << r.err;
    EXPECT_NE(r.out.find("valid semantic map"), std::string::npos) << r.out;
  }
}

TEST_F(Cli, MapCheckRejectsMalformedMapsWithFileAndLine) {
  const std::string bad = file(
      "map.xml",
      "<semantic_map version=\"1\" scene=\"s\" frame=\"world\" unit=\"m\">\n"
      "  <robot id=\"robot\" kind=\"fixed_manipulator\" x=\"0\" y=\"0\" z=\"0\"/>\n"
      "  <location id=\"table\" name=\"table\" kind=\"furniture\" x=\"0\" y=\"zero\" z=\"0\"/>\n"
      "</semantic_map>\n");
  expect_bad_input(run("map check " + bad), bad + ":3:");
  expect_bad_input(run("map check " + (dir_ / "none.xml").string()), "none.xml");
}

TEST_F(Cli, RunSolvesTheHardCaseAndWritesTraceTreesAndMap) {
  const std::string out = (dir_ / "run").string();
  Outcome r =
      run("run --scene cargo_sorting --goals \"On(object_1, position_12)\" "
          "--disturb obstacle_on:position_12@start:Place --out " +
          out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("inserted before Holding(object_1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdict: success"), std::string::npos) << r.out;
  EXPECT_NE(slurp(fs::path(out) / "trace.jsonl").find("\"event\":\"verdict\""), std::string::npos);
  int trees = 0;
  for (const auto& entry : fs::directory_iterator(out)) {
    if (entry.path().extension() != ".xml" || entry.path().stem() == "final_map") continue;
    ++trees;
    Outcome check = run("bt check " + entry.path().string());
    EXPECT_EQ(check.exit_code, 0) << entry.path();
    // No ReactiveSequence with two action children, which BehaviorTree.CPP 4 may refuse.
    EXPECT_EQ(check.out.find("warning"), std::string::npos) << check.out;
    EXPECT_TRUE(fs::exists(fs::path(entry.path()).replace_extension(".svg"))) << entry.path();
  }
  EXPECT_GE(trees, 5);  // the initial tree and one per update
  EXPECT_EQ(run("map check " + (fs::path(out) / "final_map.xml").string()).exit_code, 0);
  EXPECT_EQ(slurp(fs::path(out) / "final_tree.png").substr(1, 3), "PNG");
}

TEST_F(Cli, RunTakesTheSceneAsAnyMapFile) {
  const std::string map =
      file("mine.xml",
           "<semantic_map version=\"1\" scene=\"mine\" frame=\"world\" unit=\"m\">\n"
           "  <robot id=\"arm\" kind=\"fixed_manipulator\" x=\"0\" y=\"0\" z=\"0\"/>\n"
           "  <location id=\"pad_a\" name=\"pad a\" kind=\"slot\" x=\"0.3\" y=\"0.1\" z=\"0\" "
           "size_x=\"0.1\" size_y=\"0.1\" size_z=\"0.1\"/>\n"
           "  <location id=\"pad_b\" name=\"pad b\" kind=\"slot\" x=\"0.3\" y=\"-0.1\" z=\"0\" "
           "size_x=\"0.1\" size_y=\"0.1\" size_z=\"0.1\"/>\n"
           "  <object id=\"cube\" name=\"cube\" color=\"red\" shape=\"cube\" x=\"0.3\" y=\"0.1\" "
           "z=\"0.025\" size_x=\"0.05\" size_y=\"0.05\" size_z=\"0.05\" on=\"pad_a\"/>\n"
           "</semantic_map>\n");
  Outcome r = run("run --scene " + map + " --goals \"On(cube, pad_b)\" --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"status\":\"success\""), std::string::npos) << r.out;
}

TEST_F(Cli, RunJsonVerdict) {
  Outcome r = run(
      "run --scene household_service --goals \"On(milk, desk)\" --disturb random --seed 3 --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* field : {"\"status\":\"success\"", "\"ticks\":", "\"expansions\":",
                            "\"max_nodes\":", "\"trace\":null", "\"disturbances\":[\""})
    EXPECT_NE(r.out.find(field), std::string::npos) << field << " in " << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
}

TEST_F(Cli, RunEndsAnUnsolvableTaskWithTheCondition) {
  Outcome r =
      run("run --scene cargo_sorting --goals \"On(object_1, position_12)\" "
          "--disturb remove:object_1@start:Place");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("task failed: unachievable: "), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(Cli, RunRejectsBadInputWithOneLine) {
  const std::string scene = "run --scene cargo_sorting ";
  expect_bad_input(run(scene + "--goals \"Fly(object_1)\""), "--goals: unknown condition Fly");
  expect_bad_input(run(scene + "--goals \"On(object_1)\""), "takes 2 arguments");
  expect_bad_input(run(scene + "--goals \"On(object_77, position_12)\""), "no 'object_77'");
  expect_bad_input(run(scene + "--goals \"On(object_1,\""), "--goals");
  expect_bad_input(run(scene + "--goals \"On(object_1, position_12)\" --disturb quake@tick:1"),
                   "--disturb");
  expect_bad_input(run("run --scene atlantis --goals \"HandEmpty()\""),
                   "no scene or map file 'atlantis'");
  expect_bad_input(run(scene + "--goals \"HandEmpty()\" --atl " + file("bad.yaml", "domain: [")),
                   "bad.yaml:");
  expect_bad_input(run(scene + "--goals \"HandEmpty()\" --max-ticks lots"), "max-ticks");
}

TEST_F(Cli, AtlCheckListsWhatNoActionAchieves) {
  Outcome r = run("atl check " + data("atl/mobile_manipulator.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("valid ATL for mobile_manipulator"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("usable in `where` and `prefer` only): Blocks Aside OutOfWay Within"),
            std::string::npos)
      << r.out;
  expect_bad_input(
      run("atl check " +
          file("a.yaml", "domain: d\ntypes: {}\npredicates: {}\nactions:\n  X: {post: [Y()]}\n")),
      "a.yaml:5: unknown predicate Y");
}

}  // namespace
