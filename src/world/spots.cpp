// settle_spots (geometry.hpp): the generated slots of free-space placement.
#include <algorithm>
#include <string>

#include "geometry.hpp"
#include "llmbt/map/free_space.hpp"

namespace llmbt::world::detail {
namespace {

// The footprint every generated slot takes: the largest of the world's objects (and of the
// obstacles the simulator may add), plus the margin on each side.
Vec3 reserve(const SemanticMap& m, const SimulatorConfig& c) {
  Vec3 r{c.obstacle.size.x, c.obstacle.size.y, 0};
  for (const Object& o : m.objects) {
    r.x = std::max(r.x, size_of(o).x);
    r.y = std::max(r.y, size_of(o).y);
  }
  return {r.x + 2 * c.placement.margin, r.y + 2 * c.placement.margin, 0};
}

std::string spot_id(const SemanticMap& m, const Location& place, int& n) {
  while (m.contains_id(place.id + "_spot_" + std::to_string(n))) ++n;
  return place.id + "_spot_" + std::to_string(n);
}

// Adds a generated slot of `place` with its base at `at`.
void add_spot(SemanticMap& m, const Location& place, const Vec3& at, const Vec3& size,
              double free_height) {
  int n = 1;
  Location s;
  s.id = spot_id(m, place, n);
  s.name = "spot " + std::to_string(n) + " of " + place.name;
  s.kind = map::LocationKind::Slot;
  s.parent = place.id;
  s.position = at;
  s.size = Vec3{size.x, size.y, free_height};
  s.generated = true;
  m.locations.push_back(std::move(s));
}

bool has_free_spot(const SemanticMap& m, const Location& place) {
  return std::any_of(m.locations.begin(), m.locations.end(), [&](const Location& s) {
    if (!s.generated || s.parent != place.id) return false;
    const Box room =
        box_around({s.position.x, s.position.y, s.position.z + s.size->z / 2}, *s.size);
    return std::none_of(m.objects.begin(), m.objects.end(), [&](const Object& o) {
      return !o.holder &&
             (o.on == s.id || (overlap_xy(box_of(o), room) && overlap_z(box_of(o), room)));
    });
  });
}

}  // namespace

bool settle_spots(SemanticMap& m, const SimulatorConfig& c) {
  const Vec3 size = reserve(m, c);
  const double free_height = c.extents.by_kind.at(map::LocationKind::Slot).z;
  const std::size_t before = m.locations.size();
  for (std::size_t i = 0; i < before; ++i) {
    if (!map::is_free_space(m, m.locations[i])) continue;
    const Location place = m.locations[i];  // a copy: add_spot grows the vector
    for (Object& o : m.objects) {
      if (o.on != place.id || !map::stands_on(o, place)) continue;
      add_spot(m, place, {o.position.x, o.position.y, o.position.z - size_of(o).z / 2}, size,
               free_height);
      o.on = m.locations.back().id;
    }
    if (has_free_spot(m, place)) continue;
    const double fx = size.x - 2 * c.placement.margin, fy = size.y - 2 * c.placement.margin;
    if (auto at = map::free_pose(m, place, fx, fy, c.placement))
      add_spot(m, place, *at, size, free_height);
  }
  return m.locations.size() != before;
}

}  // namespace llmbt::world::detail
