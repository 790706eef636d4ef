#include "llmbt/map/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace llmbt::map {
namespace {

constexpr double kEps = 1e-9;
constexpr int kMaxCells = 200;             // per axis: a 40,000-candidate bound on a huge place
constexpr double kHeightTolerance = 0.01;  // an object's bottom this close to the top stands on it

struct Rect {
  double lo_x, lo_y, hi_x, hi_y;
};

Rect footprint(const Vec3& centre, double size_x, double size_y, double grow) {
  return {centre.x - size_x / 2 - grow, centre.y - size_y / 2 - grow, centre.x + size_x / 2 + grow,
          centre.y + size_y / 2 + grow};
}

bool overlap(const Rect& a, const Rect& b) {
  return a.lo_x < b.hi_x - kEps && b.lo_x < a.hi_x - kEps && a.lo_y < b.hi_y - kEps &&
         b.lo_y < a.hi_y - kEps;
}

double gap(const Rect& a, const Rect& b) {  // 0 when they touch or overlap
  const double dx = std::max({a.lo_x - b.hi_x, b.lo_x - a.hi_x, 0.0});
  const double dy = std::max({a.lo_y - b.hi_y, b.lo_y - a.hi_y, 0.0});
  return std::hypot(dx, dy);
}

bool has_slot_of_its_own(const SemanticMap& m, const Location& l) {
  return std::any_of(m.locations.begin(), m.locations.end(), [&](const Location& s) {
    return s.kind == LocationKind::Slot && !s.generated && s.id != l.id && within(m, s.id, l.id);
  });
}

// The footprints of the objects that stand on l's top or in it at placement height h, grown by
// the margin, and of the generated slots of l (their extent has the margin in it already).
std::vector<Rect> taken(const SemanticMap& m, const Location& l, double h,
                        const PlacementRules& rules) {
  const double margin = rules.margin;
  const Rect area = footprint(l.position, l.size->x, l.size->y, 0);
  std::vector<Rect> out;
  if (l.kind == LocationKind::Room) {  // the floor: what stands on it, and the robot
    for (const Location* c : m.children(l.id))
      if (c->size && !c->generated)
        out.push_back(footprint(c->position, c->size->x, c->size->y, margin));
    const double r = rules.robot_clearance;
    out.push_back(footprint(m.robot.position, 2 * r, 2 * r, 0));
  }
  for (const Location& s : m.locations)
    if (s.generated && s.parent == l.id && s.size)
      out.push_back(footprint(s.position, s.size->x, s.size->y, 0));
  for (const Object& o : m.objects) {
    if (o.holder) continue;
    const Vec3 s = o.size.value_or(Vec3{});
    const Rect r = footprint(o.position, s.x, s.y, margin);
    const bool level = std::abs(o.position.z - s.z / 2 - h) <= kHeightTolerance;
    if (within(m, o.id, l.id) || (level && overlap(r, area))) out.push_back(r);
  }
  return out;
}

}  // namespace

bool is_free_space(const SemanticMap& m, const Location& l) {
  if (l.kind == LocationKind::Slot) return false;
  if (l.kind == LocationKind::Room) return true;
  const auto kids = m.children(l.id);
  const bool top_child = std::any_of(kids.begin(), kids.end(), [](const Location* c) {
    return c->kind == LocationKind::Surface || c->kind == LocationKind::Layer;
  });
  return !top_child && !has_slot_of_its_own(m, l);
}

double placement_height(const SemanticMap& m, const Location& l) {
  if (l.kind != LocationKind::Container) return support_height(l);
  double lowest = std::numeric_limits<double>::infinity();
  for (const Object& o : m.objects)
    if (!o.holder && within(m, o.id, l.id))
      lowest = std::min(lowest, o.position.z - o.size.value_or(Vec3{}).z / 2);
  return std::isfinite(lowest) ? lowest : l.position.z;
}

bool stands_on(const Object& o, const Location& l) {
  if (o.holder || !l.size) return false;
  const Vec3 s = o.size.value_or(Vec3{});
  const bool over = std::abs(o.position.x - l.position.x) <= l.size->x / 2 + kEps &&
                    std::abs(o.position.y - l.position.y) <= l.size->y / 2 + kEps;
  if (l.kind == LocationKind::Container)
    return over && o.position.z >= l.position.z && o.position.z <= l.position.z + l.size->z;
  return over && std::abs(o.position.z - s.z / 2 - support_height(l)) <= kHeightTolerance;
}

std::optional<Vec3> free_pose(const SemanticMap& m, const Location& l, double size_x, double size_y,
                              const PlacementRules& rules,
                              const std::function<bool(const Vec3&)>& preferred) {
  if (!l.size) return std::nullopt;
  const double h = placement_height(m, l);
  const std::vector<Rect> occupied = taken(m, l, h, rules);
  const double room_x = l.size->x - size_x - 2 * rules.margin;
  const double room_y = l.size->y - size_y - 2 * rules.margin;
  if (room_x < -kEps || room_y < -kEps) return std::nullopt;
  const double pitch = l.kind == LocationKind::Room ? rules.floor_grid : rules.grid;
  const int nx = std::min(kMaxCells, 1 + static_cast<int>(std::floor(room_x / pitch + kEps)));
  const int ny = std::min(kMaxCells, 1 + static_cast<int>(std::floor(room_y / pitch + kEps)));
  const double step_x = nx > 1 ? room_x / (nx - 1) : 0, step_y = ny > 1 ? room_y / (ny - 1) : 0;
  const Vec3& base = m.robot.position;

  std::optional<Vec3> best;
  double best_reach = 0, best_room = 0;
  bool best_preferred = false;
  for (int ix = 0; ix < nx; ++ix) {
    for (int iy = 0; iy < ny; ++iy) {
      const Vec3 c{l.position.x - room_x / 2 + ix * step_x, l.position.y - room_y / 2 + iy * step_y,
                   h};
      const Rect r = footprint(c, size_x, size_y, 0);
      double room = std::numeric_limits<double>::infinity();
      bool clear = true;
      for (const Rect& t : occupied) {
        clear = clear && !overlap(footprint(c, size_x, size_y, rules.margin), t);
        room = std::min(room, gap(r, t));
      }
      if (!clear) continue;
      const double reach = std::hypot(c.x - base.x, c.y - base.y);
      const bool liked = !preferred || preferred(c);
      if (best && best_preferred && !liked) continue;
      const bool nearer = !best || (liked && !best_preferred) || reach < best_reach - 1e-6;
      const bool roomier = best && std::abs(reach - best_reach) <= 1e-6 && room > best_room + 1e-6;
      if (nearer || roomier) best = c, best_reach = reach, best_room = room, best_preferred = liked;
    }
  }
  return best;
}

}  // namespace llmbt::map
