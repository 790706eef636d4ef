#pragma once
// Private to the physics module: the way the mobile base drives between two points around the
// furniture (base_route.cpp): the shortest path through the corners of the furniture's
// footprints, each grown by the base's clearance (a visibility graph).

#include <vector>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::physics::detail {

struct Footprint {
  double x_lo, y_lo, x_hi, y_hi;
  double z_lo = 0, z_hi = 0;             // the furniture's bottom and top
  bool over(const map::Vec3& p) const {  // p is over its floor area (its height left aside)
    return p.x > x_lo && p.x < x_hi && p.y > y_lo && p.y < y_hi;
  }
};

// The footprints of the map's furniture and containers, grown by `clearance`.
std::vector<Footprint> furniture_footprints(const map::SemanticMap& m, double clearance);

// The points the base passes, `to` last (`from` left out); just `to` when the straight line is
// free or when no way round is found (the drive then meets what is in the way). A footprint
// that holds `from` or `to` is driven round `spare` closer, and not at all when it still does.
std::vector<map::Vec3> base_route(const map::Vec3& from, const map::Vec3& to,
                                  const std::vector<Footprint>& around, double spare);

}  // namespace llmbt::physics::detail
