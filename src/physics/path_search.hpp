#pragma once
// Private to the physics module: a collision-free way through joint space (path_search.cpp),
// by RRT-Connect (Kuffner and LaValle, 2000): two trees of joint poses grow from both ends
// towards random poses and towards each other until they meet; the path found is then
// shortened. Seeded: the same question gives the same path.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace llmbt::physics::detail {

using Joints = std::array<double, 6>;

struct SearchLimits {
  double step = 0.2;                 // rad: the longest edge of a tree, in the widest joint
  double check_step = 0.02;          // rad: poses checked along an edge (the shoulder turning this
                                     // moves the gripper about 2 cm)
  int most_nodes = 8000;             // per tree: past this the search gives up
  int most_samples = 2000;           // random poses drawn: past this too (both trees trapped)
  double lo = -3.1416, hi = 3.1416;  // the range random poses are drawn from, every joint
};

// Points from `from` to `to` (both included), each edge checked with `clear` every check_step;
// nullopt when the trees did not meet within most_nodes or most_samples.
std::optional<std::vector<Joints>> connect(const Joints& from, const Joints& to,
                                           const std::function<bool(const Joints&)>& clear,
                                           std::uint64_t seed, const SearchLimits& limits = {});

// Whether every pose from a to b, check_step apart, is clear.
bool edge_clear(const Joints& a, const Joints& b, const std::function<bool(const Joints&)>& clear,
                double check_step);

}  // namespace llmbt::physics::detail
