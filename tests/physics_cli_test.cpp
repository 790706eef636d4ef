// `llmbt run --world mujoco` as a user runs it: the paper's hard case in the physics world, the
// report with the pictures of what the arm did, and a world that is not one.

#include <gtest/gtest.h>

#include <filesystem>

#include "cli_fixture.hpp"

namespace {

using llmbt_test::CliTest;

using PhysicsCli = CliTest;

TEST_F(PhysicsCli, TheHardCaseSucceedsAndTheReportShowsTheArm) {
  const std::string report = (dir_ / "run.html").string(), out = (dir_ / "out").string();
  const auto r =
      run("run --scene cargo_sorting --goals \"On(object_1, position_12)\" --world mujoco "
          "--disturb obstacle_on:position_12@done:Pick --report " +
          report + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("obstacle_1 appeared on position_12"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdict: success"), std::string::npos) << r.out;
  const std::string html = llmbt_test::slurp(report);
  std::size_t frames = 0;
  for (std::size_t at = html.find("data:image/png;base64,"); at != std::string::npos;
       at = html.find("data:image/png;base64,", at + 1))
    ++frames;
  EXPECT_GE(frames, 6u) << "a picture at each action's start and end and at the disturbance";
  EXPECT_NE(html.find("Pick(object_1) starts"), std::string::npos);
  EXPECT_NE(html.find("obstacle_1 appeared on position_12"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / "frames" / "frame_001.png"));
}

TEST_F(PhysicsCli, TheCameraSeesThePhysicsWorld) {
  const auto r =
      run("run --scene cargo_sorting --goals \"On(object_1, position_12)\" --world mujoco "
          "--perception camera --disturb obstacle_on:position_12@done:Pick");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("perception: camera"), std::string::npos) << r.out;
}

TEST_F(PhysicsCli, AWorldThatIsNotOneIsBadInput) {
  expect_bad_input(
      run("run --scene cargo_sorting --goals \"On(object_1, position_12)\" --world ode"),
      "--world");
  expect_bad_input(run("bench --suite cargo --llm offline --world ode"), "--world");
  expect_bad_input(run("run --scene cargo_sorting --goals \"Holding(object_1)\" --perception "
                       "camera --camera-frames render"),
                   "--camera-frames");
}

}  // namespace
