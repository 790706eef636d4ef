#pragma once
// The loop going round in a circle: a condition fails again in a world exactly as it was when
// it failed before, with the goals in the same order. Every choice BTs Update makes depends on
// those and on what it has started (WorldView::started grounds a circle differently the second
// time), so a condition met a third time in the same world has had its ways tried.
//
//   Circles circles;
//   if (auto since = circles.visit(condition, world.observe(), order, tick))
//     ...  // the third visit; *since is the tick of the one before
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "llmbt/atl/atom.hpp"
#include "llmbt/map/semantic_map.hpp"

namespace llmbt::update {

class Circles {
 public:
  static constexpr int kMaxVisits = 3;

  // Counts a failure of `condition` in `world` under the goal `order`; the tick of the previous
  // such failure when this one is the kMaxVisits-th (or later), else nullopt.
  std::optional<std::uint64_t> visit(const atl::Atom& condition, const map::SemanticMap& world,
                                     const std::vector<int>& order, std::uint64_t tick);

 private:
  std::map<std::string, std::vector<std::uint64_t>> visits_;  // key -> ticks
};

// What a World's observe() says that actions change: where each object stands (to the
// millimetre) or who holds it, where the robot is, which containers are open. Names and sizes
// do not change, and a slot the world generated shows in the position of what stands on it.
std::string world_key(const map::SemanticMap& world);

}  // namespace llmbt::update
