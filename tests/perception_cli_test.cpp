// `llmbt camera`, `llmbt recognize`, `llmbt eval-recognition` and `llmbt run --perception
// camera`: files written and read back, bad clouds as one line with exit 2, the bar on
// random cargo scenes, and cargo tasks with disturbances done from what the camera sees.
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;

class PerceptionCli : public llmbt_test::CliTest {};

TEST_F(PerceptionCli, CameraThenRecognizeGivesTheSceneBack) {
  for (const char* ext : {".pcd", ".ply"}) {
    const std::string cloud = (dir_ / (std::string("cargo") + ext)).string();
    const auto shot = run("camera --scene cargo_sorting -o " + cloud);
    ASSERT_EQ(shot.exit_code, 0) << shot.err;
    EXPECT_NE(shot.out.find("320x240"), std::string::npos);
    const std::string map = (dir_ / "seen.xml").string();
    const auto seen = run("recognize " + cloud + " --places cargo_sorting -o " + map);
    ASSERT_EQ(seen.exit_code, 0) << seen.err;
    EXPECT_NE(seen.out.find("10 objects"), std::string::npos) << seen.out;
    const auto check = run("map check " + map);
    EXPECT_EQ(check.exit_code, 0) << check.err;
    const auto json = run("recognize " + cloud + " --places cargo_sorting --json");
    ASSERT_EQ(json.exit_code, 0) << json.err;
    const auto j = nlohmann::json::parse(json.out);
    ASSERT_EQ(j["objects"].size(), 10u);
    EXPECT_EQ(j["objects"][0]["name"], "block");
    EXPECT_EQ(j["objects"][0]["color"], "green");
    EXPECT_GT(j["ms"]["total"].get<double>(), 0.0);
  }
}

TEST_F(PerceptionCli, BadCloudsAreOneLineAndExitTwo) {
  expect_bad_input(run("recognize " + file("empty.pcd", "") + " --places cargo_sorting"),
                   "empty.pcd:1: the file is empty");
  expect_bad_input(run("recognize " +
                       file("trunc.pcd",
                            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                            "WIDTH 3\nHEIGHT 1\nDATA ascii\n1 2 3\n") +
                       " --places cargo_sorting"),
                   "trunc.pcd:8: the data ends after 1 of 3 points");
  expect_bad_input(run("recognize " + file("c.xyz", "1 2 3\n") + " --places cargo_sorting"),
                   "must end in .pcd or .ply");
  expect_bad_input(run("recognize " +
                       file("nan.pcd",
                            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                            "WIDTH 1\nHEIGHT 1\nDATA ascii\nnan nan nan\n") +
                       " --places cargo_sorting"),
                   "the cloud has no valid point");
  expect_bad_input(run("recognize " + (dir_ / "none.pcd").string() + " --places cargo_sorting"),
                   "no such file");
  expect_bad_input(run("camera --scene cargo_sorting -o " + (dir_ / "x.png").string()),
                   "must end in .pcd or .ply");
  expect_bad_input(run("run --scene cargo_sorting --goals \"On(object_1, position_12)\" "
                       "--perception radar"),
                   "'radar' is not a perception");
}

// Places written without extents (tests/data/perception/): the table's plane gives it one, so
// recognize finds what it finds with the true extents, and says what it could not place.
class PlacesWithoutExtents : public PerceptionCli {
 protected:
  std::string fixture(const std::string& name) {
    return std::string(LLMBT_TEST_DATA) + "/perception/" + name;
  }
  std::string cloud_of(const std::string& scene) {
    const std::string cloud = (dir_ / (scene + ".pcd")).string();
    const auto shot = run("camera --scene " + fixture(scene + ".xml") + " -o " + cloud);
    EXPECT_EQ(shot.exit_code, 0) << shot.err;
    return cloud;
  }
};

TEST_F(PlacesWithoutExtents, RecognizeFindsTheObjectsItFindsWithTheExtents) {
  const std::string cloud = cloud_of("table_six");
  const auto with = run("recognize " + cloud + " --places " + fixture("table_six.xml") + " --json");
  const auto without =
      run("recognize " + cloud + " --places " + fixture("table_no_extents.xml") + " --json");
  ASSERT_EQ(with.exit_code, 0) << with.err;
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_EQ(without.err, "");
  const auto a = nlohmann::json::parse(with.out), b = nlohmann::json::parse(without.out);
  ASSERT_EQ(a["objects"].size(), 6u);
  ASSERT_EQ(b["objects"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(b["objects"][i]["name"], a["objects"][i]["name"]);
    EXPECT_EQ(b["objects"][i]["color"], a["objects"][i]["color"]);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(b["objects"][i]["centre"][k].get<double>(),
                  a["objects"][i]["centre"][k].get<double>(), 0.003);
  }
}

TEST_F(PlacesWithoutExtents, ObjectsMatchingNoLocationAreOneWarningLineAndExitZero) {
  const std::string cloud = cloud_of("table_six"), out = (dir_ / "seen.xml").string();
  const auto r = run("recognize " + cloud + " --places " + fixture("far_table.xml") + " -o " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("0 objects"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("llmbt: warning: " + cloud + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(" points above a plane at z=0.42 near (0.50, 0.00) match no location of " +
                       fixture("far_table.xml")),
            std::string::npos)
      << r.err;
}

TEST_F(PlacesWithoutExtents, APlaneNoLocationExplainsIsANewSurfaceInTheMapAndOneNote) {
  const std::string cloud = cloud_of("side_table"), out = (dir_ / "seen.xml").string();
  const auto r =
      run("recognize " + cloud + " --places " + fixture("table_no_extents.xml") + " -o " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 objects"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("llmbt: note: " + cloud + ": a plane at z=0.50 near (0.55, 0.50)", 0), 0u)
      << r.err;
  EXPECT_NE(r.err.find("added as surface_1 (0.25 x 0.25 m, 1 object on it)"), std::string::npos)
      << r.err;
  const std::string seen = llmbt_test::slurp(out);
  EXPECT_NE(seen.find("<location id=\"surface_1\" name=\"surface 1\" kind=\"surface\""),
            std::string::npos)
      << seen;
  EXPECT_NE(seen.find("on=\"surface_1\""), std::string::npos) << seen;
  EXPECT_EQ(run("map check " + out).exit_code, 0);
}

// The bar: on random cargo scenes at 320x240, at least 98% of objects found with the
// right color and shape, centres within 1 cm at p95, no false objects. (Its speed, under 30 ms
// a frame, is measured by `llmbt eval-recognition`, not asserted here.)
TEST_F(PerceptionCli, RandomCargoScenesMeetTheBar) {
  const auto r = run("eval-recognition --frames 40 --seed 1000 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double objects = j["objects"].get<double>();
  ASSERT_GT(objects, 200);
  EXPECT_GE(j["found_color_and_shape"].get<double>() / objects, 0.98) << j["misses"].dump(1);
  EXPECT_LE(j["centre_error_m"]["p95"].get<double>(), 0.01);
  EXPECT_EQ(j["false_objects"], 0) << j["misses"].dump(1);
  EXPECT_GE(j["right_support"].get<double>() / objects, 0.98);
}

TEST_F(PerceptionCli, CargoTasksWithDisturbancesFinishFromWhatTheCameraSees) {
  const struct {
    std::string goals, disturb;
  } cases[] = {
      {"On(object_1, position_12)", "obstacle_on:position_12@start:Pick,drop@start:Place"},
      {"On(object_3, position_15)", "cover:object_3@tick:1"},
      {"On(object_2, position_22)", "block:object_2@tick:1"},
      {"On(object_7, position_3); On(object_4, position_25)", "move:object_4@done:Place"},
  };
  for (const auto& c : cases) {
    const std::string out = (dir_ / "run").string();
    const auto r = run("run --scene cargo_sorting --goals \"" + c.goals + "\" --disturb \"" +
                       c.disturb + "\" --perception camera --json --out " + out);
    ASSERT_EQ(r.exit_code, 0) << c.goals << " / " << c.disturb << ": " << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "success") << r.out;
    EXPECT_TRUE(j["not_applied"].empty()) << r.out;  // the disturbance happened
    EXPECT_GT(j["perception"]["frames"].get<int>(), 1);
    EXPECT_TRUE(fs::exists(dir_ / "run" / "perceived_map.xml"));
  }
}

TEST_F(PerceptionCli, RandomDisturbancesAreRecoveredFromThroughTheCamera) {
  for (int seed = 1; seed <= 6; ++seed) {
    const auto r =
        run("run --scene cargo_sorting --goals \"On(object_5, position_2); "
            "On(object_9, position_14)\" --disturb random --perception camera --json "
            "--seed " +
            std::to_string(seed));
    EXPECT_EQ(r.exit_code, 0) << "seed " << seed << ": " << r.out << r.err;
  }
}

TEST_F(PerceptionCli, AnObjectMovedOutOfViewIsSearchedForAndTheTaskDone) {
  // The tea leaves the bar for the counter while the robot drives to the bar: there it sees the
  // bar without it, and the tree's Located(tea) fails until the search has seen it again.
  const std::string out = (dir_ / "run").string();
  const auto r =
      run("run --scene household_service --goals \"On(tea, table_position_13)\" --disturb "
          "\"move:tea>counter_top@start:MoveTo\" --perception camera --json --out " +
          out);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "success") << r.out;
  std::ifstream trace(dir_ / "run" / "trace.jsonl");
  bool searched = false, found = false;
  for (std::string line; std::getline(trace, line);) {
    const auto e = nlohmann::json::parse(line);
    searched = searched || (e["event"] == "start" && e["action"] == "Search(tea)");
    found = found || (e["event"] == "perception" && e["kind"] == "found_again" &&
                      e["text"].get<std::string>().rfind("tea seen again on counter_top", 0) == 0);
  }
  EXPECT_TRUE(searched);
  EXPECT_TRUE(found);
}

TEST_F(PerceptionCli, ALidIsTakenOffWhatItCoversThroughTheCamera) {
  const struct {
    std::string goals, disturb, why;
  } cases[] = {
      // Level with the camera at the bar: no ray past the water's top tells that the lid left.
      // The skill that moved it does (before: Unblock until the expansion limit).
      {"On(water, layer_1)", "cover:water@tick:1", "the lid set aside"},
      // Hiding most of the chocolate, look after look the lid must stay on top of it in the
      // belief, so that Unblock takes it away before Pick.
      {"On(chocolate, position_32)", "cover:chocolate@tick:1", "the lid on a flat bar"},
  };
  for (const auto& c : cases) {
    const auto r = run("run --scene household_service --goals \"" + c.goals + "\" --disturb \"" +
                       c.disturb + "\" --perception camera --json");
    ASSERT_EQ(r.exit_code, 0) << c.why << ": " << r.out << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "success") << c.why << ": " << r.out;
  }
}

TEST_F(PerceptionCli, WhatTheArmSetDownOutOfViewIsBelievedWhereItLetGo) {
  // The cookie set down at the far end of the table is out of the next look's frames: the belief
  // has it where the hand opened, not where it was held (Pick was tried three times there).
  const auto r =
      run("run --scene household_service --goals \"On(object_1, position_32); On(object_2, bar); "
          "On(cookie, table_position_12)\" --disturb \"cover:object_2@tick:1\" --seed 816328 "
          "--perception camera --json");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "success") << r.out;
}

}  // namespace
