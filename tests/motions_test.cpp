// Tests of how skills become motions (src/physics/motions.cpp), on a desk and a bar made up
// here: where the base stands and how high a level gripper lets go.

#include <gtest/gtest.h>

#include <algorithm>
#include <variant>

#include "../src/physics/motions.hpp"
#include "llmbt/physics/mujoco_world.hpp"

namespace {

using namespace llmbt;
using physics::detail::Footprint;
using physics::detail::Motion;
using physics::detail::Segment;
using physics::detail::Situation;

map::Object block(double x, double y, double z) {
  map::Object o;
  o.id = "block";
  o.position = {x, y, z};
  o.size = map::Vec3{0.05, 0.05, 0.05};
  return o;
}

// A mobile robot at the origin beside a desk 0.75 m high whose near edge is at x = -0.6.
struct Desk {
  map::SemanticMap before, after;
  Situation s;
  Desk(const map::Object& held, const map::Object& set_down) {
    before.robot.position = {0, 0, 0};
    after.robot.position = before.robot.position;
    before.objects = {held};
    before.objects[0].holder = "robot";
    after.objects = {set_down};
    after.objects[0].on = "desk_top";
    s.shoulder = {0, 0, 0.55};
    s.headroom = [](const map::Vec3&) { return 1e9; };
    s.reaches = [](const physics::detail::Pose&) { return true; };
    s.max_opening = 0.066;
    s.bodies = {Footprint{-1.8, -0.3, -0.6, 0.3, 0, 0.75}};
    s.held_from_side = true;
  }
  Motion plan() const {
    auto m = physics::detail::plan_motion(before, after, s, physics::PhysicsConfig{});
    EXPECT_TRUE(std::holds_alternative<Motion>(m));
    return std::holds_alternative<Motion>(m) ? std::get<Motion>(m) : Motion{};
  }
};

// The last line down before the gripper lets go.
double grip_over_when_letting_go(const Motion& m) {
  const auto release = std::find_if(
      m.begin(), m.end(), [](const Segment& s) { return s.kind == Segment::Kind::Release; });
  EXPECT_NE(release, m.begin());
  return release == m.begin() ? -1 : (release - 1)->grip_over;
}

// Set down level 0.11 m in from the desk's edge, the wrist, 0.09 to 0.13 m behind the grip site
// and hanging under it, comes over the desk: the grip site stays over it by the wrist's drop.
TEST(Motions, ALevelSetDownWhoseWristComesOverTheSupportLetsGoHigher) {
  const Desk far_in(block(-0.4, 0, 1.0), block(-0.71, 0, 0.775));
  EXPECT_GT(grip_over_when_letting_go(far_in.plan()), 0.05);
  const Desk at_edge(block(-0.4, 0, 1.0), block(-0.63, 0, 0.775));  // the wrist stays outside
  EXPECT_EQ(grip_over_when_letting_go(at_edge.plan()), 0);
}

}  // namespace
