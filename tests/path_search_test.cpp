// Tests of the arm's path search (src/physics/path_search.cpp): it finds a way round what
// blocks the straight line, and gives up, bounded, when there is none.

#include <gtest/gtest.h>

#include <cmath>

#include "../src/physics/path_search.hpp"

namespace {

using llmbt::physics::detail::connect;
using llmbt::physics::detail::Joints;

// A wall across the first joint between -0.5 and 0.5 rad, for the second joint under 1 rad.
bool outside_wall(const Joints& q) { return !(std::abs(q[0]) < 0.5 && q[1] < 1.0); }

TEST(PathSearch, FindsAWayRoundAWallAndEveryPoseOnItIsClear) {
  const Joints from{-1, 0, 0, 0, 0, 0}, to{1, 0, 0, 0, 0, 0};
  const auto way = connect(from, to, outside_wall, 7);
  ASSERT_TRUE(way.has_value());
  EXPECT_EQ(way->front(), from);
  EXPECT_EQ(way->back(), to);
  for (std::size_t i = 1; i < way->size(); ++i)
    EXPECT_TRUE(llmbt::physics::detail::edge_clear((*way)[i - 1], (*way)[i], outside_wall, 0.02));
}

// Both ends shut in (nothing but the two poses themselves is clear): every step of both trees
// is trapped, so neither grows; the search ends by its bound on samples.
TEST(PathSearch, GivesUpWhenBothEndsAreShutIn) {
  const Joints from{-1, 0, 0, 0, 0, 0}, to{1, 0, 0, 0, 0, 0};
  auto only_the_ends = [&](const Joints& q) { return q == from || q == to; };
  EXPECT_FALSE(connect(from, to, only_the_ends, 7).has_value());
}

}  // namespace
