#pragma once
// Free-space placement: where an object can be set down on a place that has no slot for it.
// The rule (docs/semantic-map.md, "Placing in free space") is pure geometry on a map whose
// extents are complete (extents.hpp), so a simulator, a real robot's world and a report can
// all ask it and get the same pose.
//
//   if (map::is_free_space(m, desk)) {
//     auto pose = map::free_pose(m, desk, size_x, size_y, rules);   // nullopt: no room
//   }

#include <functional>
#include <optional>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::map {

struct PlacementRules {
  double margin = 0.02;  ///< kept free between a placed footprint and anything standing there
  double grid = 0.02;    ///< candidate centres lie on a grid of this pitch over the place's top
  double robot_clearance = 0.3;  ///< on a room's floor: kept free around the robot's base
  double floor_grid = 0.1;       ///< the grid's pitch on a room's floor (metres of it to search)
  bool operator==(const PlacementRules&) const = default;
};

/// Whether objects are set down anywhere free on l's top rather than on slots: a surface,
/// furniture, layer or container with no slot of the map's own nested in it (generated slots do
/// not count) and no surface or layer child (those are its top); a room's floor, clear of the
/// locations standing in it and of the robot's base.
bool is_free_space(const SemanticMap& m, const Location& l);

/// The height an object's bottom has when it is set down in free space on l: the top of
/// furniture, the z of a surface, layer or room, and inside a container the lowest bottom of
/// what already stands in it, else its z (its inner floor).
double placement_height(const SemanticMap& m, const Location& l);

/// Whether o, not held, stands on l itself: its centre inside a container's box; for any other
/// location its bottom within 1 cm of l's support height and its centre over l's footprint. l
/// must have a size.
bool stands_on(const Object& o, const Location& l);

/// The centre (z: the placement height) of a free footprint of `size_x` x `size_y` on l, or
/// nullopt when l's free area cannot take it. Candidates lie on the grid over l's extent with
/// the footprint and the margin inside it, clear by the margin of every object standing within
/// l and clear of l's generated slots (so that they never overlap), on a floor also of the
/// locations standing there and of `robot_clearance` around the base. The chosen one is, first,
/// one that `preferred` accepts when it is given and accepts any (a world passes "would not
/// stand in front of another object"); then the nearest the robot's base, then the farthest
/// from the other objects, then the first in grid order. l must have a size.
std::optional<Vec3> free_pose(const SemanticMap& m, const Location& l, double size_x, double size_y,
                              const PlacementRules& rules,
                              const std::function<bool(const Vec3&)>& preferred = {});

}  // namespace llmbt::map
