// settle_spots (geometry.hpp): the generated slots of free-space placement.
#include <algorithm>
#include <cmath>
#include <functional>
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

double tallest(const SemanticMap& m) {
  double h = 0;
  for (const Object& o : m.objects) h = std::max(h, size_of(o).z);
  return h;
}

// The object a generated slot is made for: the slot's footprint less the margin on each side,
// as tall as the tallest object.
Vec3 placed_object(const SemanticMap& m, const SimulatorConfig& c, const Vec3& slot_size) {
  return {slot_size.x - 2 * c.placement.margin, slot_size.y - 2 * c.placement.margin, tallest(m)};
}

std::string spot_id(const SemanticMap& m, const Location& place, int& n) {
  while (m.contains_id(place.id + "_spot_" + std::to_string(n))) ++n;
  return place.id + "_spot_" + std::to_string(n);
}

// Adds a generated slot of `place` with its base at `at`. Its room ends at a container's top:
// what stands on the bench above a drawer does not take the drawer's spots.
void add_spot(SemanticMap& m, const Location& place, const Vec3& at, const Vec3& size,
              double free_height) {
  if (place.kind == map::LocationKind::Container && place.size)
    free_height = std::min(free_height, std::max(place.position.z + place.size->z - at.z, 0.0));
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

// The free generated slots of `place`, in map order.
std::vector<std::size_t> free_spots(const SemanticMap& m, const Location& place) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < m.locations.size(); ++i) {
    const Location& s = m.locations[i];
    if (!s.generated || s.parent != place.id) continue;
    const Box room =
        box_around({s.position.x, s.position.y, s.position.z + s.size->z / 2}, *s.size);
    const bool taken = std::any_of(m.objects.begin(), m.objects.end(), [&](const Object& o) {
      return !o.holder &&
             (o.on == s.id || (overlap_xy(box_of(o), room) && overlap_z(box_of(o), room)));
    });
    if (!taken) out.push_back(i);
  }
  return out;
}

// Horizontal distance from the robot's base to a footprint.
double reach_to(const SemanticMap& m, const Vec3& centre, const Vec3& size) {
  const Box b = box_around(centre, size);
  const Vec3& base = m.robot.position;
  return std::hypot(std::max({b.lo.x - base.x, 0.0, base.x - b.hi.x}),
                    std::max({b.lo.y - base.y, 0.0, base.y - b.hi.y}));
}

// The room of a mobile robot: the one its base stands in, else the nearest (the base can stand
// between two rooms whose extents were inferred); nullptr for a fixed arm or a map without rooms.
const Location* robot_room(const SemanticMap& m) {
  if (m.robot.kind != map::RobotKind::MobileManipulator) return nullptr;
  const Location* best = nullptr;
  double best_gap = 0;
  for (const Location& l : m.locations) {
    if (l.kind != map::LocationKind::Room || !l.size) continue;
    const double gap = reach_to(m, l.position, *l.size);
    if (!best || gap < best_gap) best = &l, best_gap = gap;
  }
  return best;
}

// The robot's room keeps a free floor spot within reach of the base, so that it can always set
// down what it holds (to open a door, say): a free one left behind moves along. Returns whether
// the room has one now.
bool keep_floor_spot_in_reach(SemanticMap& m, const Location& room, const SimulatorConfig& c,
                              const Vec3& size) {
  const std::vector<std::size_t> free = free_spots(m, room);
  for (std::size_t i : free)
    if (reach_to(m, m.locations[i].position, *m.locations[i].size) <= c.arm_reach) return true;
  const Vec3 placed = placed_object(m, c, size);
  auto at = map::free_pose(m, room, placed.x, placed.y, c.placement);
  if (!at || reach_to(m, *at, size) > c.arm_reach || free.empty()) return false;
  m.locations[free.front()].position = *at;
  return true;
}

}  // namespace

// Whether an object of `size` with its bottom at `at` would stand in front of another object
// (in its approach corridor from the base), so that setting it there would block that one.
bool would_block(const SemanticMap& m, const Geometry& g, const Vec3& at, const Vec3& size) {
  Object there;
  there.id = "\n";  // no object's id
  there.position = {at.x, at.y, at.z + size.z / 2};
  there.size = size;
  return std::any_of(m.objects.begin(), m.objects.end(),
                     [&](const Object& o) { return g.in_front(there, o); });
}

namespace {

// A free pose for a new generated slot on `place`: on a top or a shelf, preferably one from
// which the object set down there would not block another (on a floor nothing is reached over).
std::optional<Vec3> spot_pose(const SemanticMap& m, const Location& place, const SimulatorConfig& c,
                              const Vec3& size) {
  const Layout layout(m);
  const Geometry g(m, layout, c);  // for in_front only, which needs no location index
  const Vec3 placed = placed_object(m, c, size);
  auto clear_of_others = [&](const Vec3& at) { return !would_block(m, g, at, placed); };
  const bool floor = place.kind == map::LocationKind::Room;
  return map::free_pose(m, place, placed.x, placed.y, c.placement,
                        floor ? std::function<bool(const Vec3&)>{} : clear_of_others);
}

// A free generated slot of a top or shelf that an object now stands behind (one set down
// after the slot was made, or an obstacle that appeared) moves to a pose that blocks nothing,
// when there is one: setting an obstacle down there would otherwise block that object again.
bool repose_blocking_spots(SemanticMap& m, const Location& place, const SimulatorConfig& c,
                           const Vec3& size) {
  if (place.kind == map::LocationKind::Room) return false;
  const Layout layout(m);
  const Geometry g(m, layout, c);
  const Vec3 placed = placed_object(m, c, size);
  bool moved = false;
  for (std::size_t i : free_spots(m, place)) {
    if (!would_block(m, g, m.locations[i].position, placed)) continue;
    SemanticMap without = m;  // the slot's own footprint is no obstacle to its new pose
    without.locations.erase(without.locations.begin() + static_cast<std::ptrdiff_t>(i));
    const auto at = spot_pose(without, place, c, size);
    if (!at || would_block(m, g, *at, placed)) continue;
    m.locations[i].position = *at;
    moved = true;
  }
  return moved;
}

}  // namespace

bool settle_spots(SemanticMap& m, const SimulatorConfig& c) {
  const Vec3 size = reserve(m, c);
  const double free_height = c.extents.by_kind.at(map::LocationKind::Slot).z;
  const std::size_t before = m.locations.size();
  const Location* room = robot_room(m);
  const std::string room_id = room ? room->id : "";
  bool moved = false;
  for (std::size_t i = 0; i < before; ++i) {
    if (!map::is_free_space(m, m.locations[i])) continue;
    const Location place = m.locations[i];  // a copy: add_spot grows the vector
    for (Object& o : m.objects) {
      if (o.on != place.id || !map::stands_on(o, place)) continue;
      add_spot(m, place, {o.position.x, o.position.y, o.position.z - size_of(o).z / 2}, size,
               free_height);
      o.on = m.locations.back().id;
    }
    if (place.id == room_id && keep_floor_spot_in_reach(m, place, c, size)) continue;
    if (!free_spots(m, place).empty()) {
      moved = repose_blocking_spots(m, place, c, size) || moved;
      continue;
    }
    if (auto at = spot_pose(m, place, c, size)) add_spot(m, place, *at, size, free_height);
  }
  return moved || m.locations.size() != before;
}

}  // namespace llmbt::world::detail
