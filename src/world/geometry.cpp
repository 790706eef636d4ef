#include "geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace llmbt::world::detail {
namespace {

constexpr double kEps = 1e-9;  // touching is not overlapping

bool intervals_overlap(double a_lo, double a_hi, double b_lo, double b_hi) {
  return a_lo < b_hi - kEps && b_lo < a_hi - kEps;
}

// Half the extent of a footprint `size` along the unit direction (ux, uy).
double half_extent(const Vec3& size, double ux, double uy) {
  return (std::abs(ux) * size.x + std::abs(uy) * size.y) / 2;
}

bool over_footprint(const Location& l, double x, double y) {
  return l.size && std::abs(x - l.position.x) <= l.size->x / 2 + kEps &&
         std::abs(y - l.position.y) <= l.size->y / 2 + kEps;
}

// Horizontal distance from a point to a box's footprint (0 inside).
double xy_distance(const Box& b, const Vec3& p) {
  const double dx = std::max({b.lo.x - p.x, 0.0, p.x - b.hi.x});
  const double dy = std::max({b.lo.y - p.y, 0.0, p.y - b.hi.y});
  return std::hypot(dx, dy);
}

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

double bottom_of(const Object& o) { return o.position.z - size_of(o).z / 2; }

// For sorting by distance: equal distances (a symmetric grid) keep their order.
bool closer(double a, double b) { return a < b - kEps; }

// A footprint of `size` centred at (x, y) lies on l's footprint.
bool fits_on(const Location& l, double x, double y, const Vec3& size) {
  return l.size && std::abs(x - l.position.x) + size.x / 2 <= l.size->x / 2 + kEps &&
         std::abs(y - l.position.y) + size.y / 2 <= l.size->y / 2 + kEps;
}

}  // namespace

Vec3 size_of(const Object& o) { return o.size.value_or(Vec3{}); }

Box box_around(const Vec3& c, const Vec3& s) {
  return {{c.x - s.x / 2, c.y - s.y / 2, c.z - s.z / 2},
          {c.x + s.x / 2, c.y + s.y / 2, c.z + s.z / 2}};
}

Box box_of(const Object& o) { return box_around(o.position, size_of(o)); }

bool overlap_xy(const Box& a, const Box& b) {
  return intervals_overlap(a.lo.x, a.hi.x, b.lo.x, b.hi.x) &&
         intervals_overlap(a.lo.y, a.hi.y, b.lo.y, b.hi.y);
}

bool overlap_z(const Box& a, const Box& b) {
  return intervals_overlap(a.lo.z, a.hi.z, b.lo.z, b.hi.z);
}

std::uint64_t seeded_hash(std::uint64_t seed, std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  std::uint64_t z = h ^ (seed + 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// --- Layout -------------------------------------------------------------------------------------

Layout::Layout(const SemanticMap& m)
    : parent_(m.locations.size()), depth_(m.locations.size(), 0), slots_(m.locations.size()) {
  for (std::size_t i = 0; i < m.locations.size(); ++i) index_.emplace(m.locations[i].id, i);
  for (std::size_t i = 0; i < m.locations.size(); ++i)
    if (m.locations[i].parent) parent_[i] = index(*m.locations[i].parent);
  // The map is valid: parents exist and there is no cycle.
  for (std::size_t i = 0; i < m.locations.size(); ++i) {
    for (auto p = parent_[i]; p; p = parent_[*p]) {
      ++depth_[i];
      if (m.locations[i].kind == map::LocationKind::Slot) slots_[*p].push_back(i);
    }
  }
  for (std::size_t i = 0; i < m.locations.size(); ++i) {
    const Vec3& base = m.locations[i].position;
    std::stable_sort(slots_[i].begin(), slots_[i].end(), [&](std::size_t a, std::size_t b) {
      return closer(distance(m.locations[a].position, base),
                    distance(m.locations[b].position, base));
    });
  }
}

std::optional<std::size_t> Layout::index(std::string_view id) const {
  auto it = index_.find(id);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

bool Layout::inside(std::size_t i, std::size_t ancestor) const {
  for (std::optional<std::size_t> p = i; p; p = parent_[*p])
    if (*p == ancestor) return true;
  return false;
}

// --- Geometry: support and placement ------------------------------------------------------------

const Location* Geometry::location(std::string_view id) const {
  auto i = layout_.index(id);
  return i ? &m_.locations[*i] : nullptr;
}

bool Geometry::rests_on(const Object& o, const Location& l) const {
  if (o.holder) return false;
  if (!l.size) return o.on == l.id;
  if (std::abs(bottom_of(o) - support_height(l)) > c_.height_tolerance) return false;
  // Whatever stands on part of a slot is on it, as it takes the slot's room (free): MoveAway
  // can then clear the slot of an object that landed across its edge, or of an obstacle set
  // down in front of the object on the next one.
  if (l.generated || l.kind == map::LocationKind::Slot)
    return overlap_xy(box_of(o), box_around(l.position, {l.size->x, l.size->y, 0}));
  return over_footprint(l, o.position.x, o.position.y);
}

bool Geometry::on(const Object& o, const Location& l) const {
  for (std::size_t i = 0; i < m_.locations.size(); ++i)
    if (rests_on(o, m_.locations[i]) && layout_.inside(i, index_of(l))) return true;
  return false;
}

std::vector<Spot> Geometry::spots(const Location& l) const {
  auto spot_of = [&](std::size_t i) {
    const Location& s = m_.locations[i];
    return Spot{i, {s.position.x, s.position.y, support_height(s)}, s.size->x, s.size->y};
  };
  const std::size_t i = index_of(l);
  if (l.kind == map::LocationKind::Slot) return {spot_of(i)};
  std::vector<Spot> out;
  for (std::size_t slot : layout_.slots_in(i)) out.push_back(spot_of(slot));
  return out;
}

// Nothing that is set down occupies the spot's room: its footprint up to its free height.
bool Geometry::free(const Spot& s) const {
  const Location& l = m_.locations[s.location];
  const double height = l.size ? l.size->z : 0;
  const Box room{{s.centre.x - s.size_x / 2, s.centre.y - s.size_y / 2, s.centre.z},
                 {s.centre.x + s.size_x / 2, s.centre.y + s.size_y / 2, s.centre.z + height}};
  return std::none_of(m_.objects.begin(), m_.objects.end(), [&](const Object& o) {
    if (o.holder) return false;
    const Box b = box_of(o);
    return rests_on(o, l) || (overlap_xy(b, room) && overlap_z(b, room));
  });
}

std::optional<Spot> Geometry::free_spot(const Location& l,
                                        const std::function<bool(const Spot&)>& accept) const {
  for (const Spot& s : spots(l))
    if (free(s) && (!accept || accept(s))) return s;
  return std::nullopt;
}

Rest Geometry::rest_on(const Vec3& size, const Spot& s) const {
  return {{s.centre.x, s.centre.y, s.centre.z + size.z / 2}, m_.locations[s.location].id};
}

Object Geometry::set_down(const Object& o, const Spot& s) const {
  Object there = o;
  there.holder.reset();
  there.position = rest_on(size_of(o), s).position;
  return there;
}

std::optional<Spot> Geometry::nearest_free_spot(const Vec3& from) const {
  std::optional<Spot> best;
  for (const Location& l : m_.locations) {
    if (l.kind == map::LocationKind::Room || !open(l.id)) continue;
    auto s = free_spot(l);
    if (s && (!best || distance(s->centre, from) < distance(best->centre, from))) best = s;
  }
  return best;
}

const Location* Geometry::support_below(const Vec3& bottom) const {
  const Location* best = nullptr;
  double best_height = 0;
  for (std::size_t i = 0; i < m_.locations.size(); ++i) {
    const Location& l = m_.locations[i];
    const double h = support_height(l);
    if (!over_footprint(l, bottom.x, bottom.y) || h > bottom.z + c_.height_tolerance) continue;
    const bool higher = !best || h > best_height + kEps;
    const bool deeper = best && std::abs(h - best_height) <= kEps &&
                        layout_.depth(i) > layout_.depth(index_of(*best));
    if (higher || deeper) {
      best = &l;
      best_height = h;
    }
  }
  return best;
}

bool Geometry::collides(const Box& b, std::string_view except) const {
  return std::any_of(m_.objects.begin(), m_.objects.end(), [&](const Object& o) {
    return !o.holder && o.id != except && overlap_xy(box_of(o), b) && overlap_z(box_of(o), b);
  });
}

std::optional<Rest> Geometry::landing(const Object& o) const {
  const Vec3 size = size_of(o);
  if (const Location* below = support_below({o.position.x, o.position.y, bottom_of(o)})) {
    Rest r{{o.position.x, o.position.y, support_height(*below) + size.z / 2}, below->id};
    if (!collides(box_around(r.position, size), o.id)) return r;
  }
  if (auto s = nearest_free_spot(o.position)) return rest_on(size, *s);
  return std::nullopt;
}

// --- Geometry: access ---------------------------------------------------------------------------

bool Geometry::on_top(const Object& b, const Object& o) const {
  if (b.id == o.id || b.holder || o.holder) return false;
  const double top = o.position.z + size_of(o).z / 2;
  return std::abs(bottom_of(b) - top) <= c_.height_tolerance && overlap_xy(box_of(b), box_of(o));
}

std::optional<Vec3> Geometry::approach(const Object& o) const {
  const double dx = m_.robot.position.x - o.position.x;
  const double dy = m_.robot.position.y - o.position.y;
  const double length = std::hypot(dx, dy);
  if (length < kEps) return std::nullopt;
  return Vec3{dx / length, dy / length, 0};
}

bool Geometry::in_front(const Object& b, const Object& o) const {
  if (b.id == o.id || b.holder || o.holder) return false;
  const auto d = approach(o);
  if (!d) return false;
  const double vx = b.position.x - o.position.x, vy = b.position.y - o.position.y;
  const double along = vx * d->x + vy * d->y;
  if (along <= 0) return false;  // behind o, seen from the base
  const Vec3 sb = size_of(b), so = size_of(o);
  const double gap = along - half_extent(sb, d->x, d->y) - half_extent(so, d->x, d->y);
  const double lateral = std::abs(-vx * d->y + vy * d->x);
  const double width = half_extent(sb, -d->y, d->x) + half_extent(so, -d->y, d->x);
  // A gripper closes on o at its centre height and reaches over what stays below it.
  const Box bb = box_of(b);
  const bool reaches_grasp = bb.lo.z < o.position.z - kEps && bb.hi.z > o.position.z + kEps;
  return gap <= c_.front_gap && lateral < width - kEps && reaches_grasp;
}

std::optional<Rest> Geometry::in_front_of(const Object& o, const Vec3& size, double gap) const {
  const auto d = approach(o);
  if (!d || o.holder) return std::nullopt;
  const double along = half_extent(size_of(o), d->x, d->y) + half_extent(size, d->x, d->y) + gap;
  const Vec3 bottom{o.position.x + d->x * along, o.position.y + d->y * along, bottom_of(o)};
  const Location* support = support_below(bottom);
  if (!support || std::abs(support_height(*support) - bottom.z) > c_.height_tolerance ||
      !fits_on(*support, bottom.x, bottom.y, size))
    return std::nullopt;
  Rest r{{bottom.x, bottom.y, support_height(*support) + size.z / 2}, support->id};
  if (collides(box_around(r.position, size), "")) return std::nullopt;
  return r;
}

bool Geometry::blocks(const Object& b, const Object& o) const {
  return on_top(b, o) || in_front(b, o);
}

const Object* Geometry::blocker(const Object& o) const {
  for (const Object& b : m_.objects)
    if (blocks(b, o)) return &b;
  return nullptr;
}

// --- Geometry: base and doors -------------------------------------------------------------------

bool Geometry::near(std::string_view id) const {
  const Vec3& base = m_.robot.position;
  if (const Object* o = object(id)) return xy_distance(box_of(*o), base) <= c_.arm_reach;
  const Location* l = location(id);
  if (!l) return false;
  if (l->kind == map::LocationKind::Room)
    return l->size ? over_footprint(*l, base.x, base.y) : m_.robot.at == l->id;
  const Vec3 footprint = l->size ? Vec3{l->size->x, l->size->y, 0} : Vec3{};
  return xy_distance(box_around(l->position, footprint), base) <= c_.arm_reach;
}

std::vector<const Location*> Geometry::enclosing(std::string_view id) const {
  std::optional<std::size_t> start;
  if (const Object* o = object(id)) {
    if (o->holder || !o->on) return {};
    start = layout_.index(*o->on);
  } else {
    start = layout_.index(id);
  }
  std::vector<const Location*> out;
  for (auto i = start; i; i = layout_.parent(*i)) out.push_back(&m_.locations[*i]);
  return out;
}

bool Geometry::open(std::string_view id) const {
  for (const Location* l : enclosing(id))
    if (l->kind == map::LocationKind::Container && l->open == false) return false;
  return true;
}

Vec3 Geometry::stand_off_point(std::string_view target) const {
  const Vec3& base = m_.robot.position;
  Box area;
  if (const Object* o = object(target)) {
    area = box_of(*o);
  } else if (const Location* l = location(target)) {
    if (l->kind == map::LocationKind::Room)
      return near(target) ? base : Vec3{l->position.x, l->position.y, base.z};
    area = box_around(l->position, l->size ? Vec3{l->size->x, l->size->y, 0} : Vec3{});
  } else {
    return base;
  }
  const double nx = std::clamp(base.x, area.lo.x, area.hi.x);
  const double ny = std::clamp(base.y, area.lo.y, area.hi.y);
  const double d = std::hypot(base.x - nx, base.y - ny);
  if (d <= c_.standoff) return base;
  const double k = c_.standoff / d;
  return clear_of_furniture({nx + (base.x - nx) * k, ny + (base.y - ny) * k, base.z});
}

// A point inside a piece of furniture's footprint grown by base_clearance goes to the nearest
// point on that grown footprint's edge that no other one holds (else the nearest edge point,
// and on from there), so that the base never stands in a table. At most as many moves as
// there are locations.
Vec3 Geometry::clear_of_furniture(Vec3 p) const {
  auto holder = [&](const Vec3& q) -> const Location* {
    for (const Location& l : m_.locations)
      if ((l.kind == map::LocationKind::Furniture || l.kind == map::LocationKind::Container) &&
          l.size && std::abs(q.x - l.position.x) < l.size->x / 2 + c_.base_clearance &&
          std::abs(q.y - l.position.y) < l.size->y / 2 + c_.base_clearance)
        return &l;
    return nullptr;
  };
  for (std::size_t moves = 0; moves <= m_.locations.size(); ++moves) {
    const Location* inside = holder(p);
    if (!inside) return p;
    const double hx = inside->size->x / 2 + c_.base_clearance + 1e-6;
    const double hy = inside->size->y / 2 + c_.base_clearance + 1e-6;
    const Vec3& c = inside->position;
    std::array<Vec3, 4> edges{
        {{c.x - hx, p.y, p.z}, {c.x + hx, p.y, p.z}, {p.x, c.y - hy, p.z}, {p.x, c.y + hy, p.z}}};
    std::sort(edges.begin(), edges.end(), [&](const Vec3& a, const Vec3& b) {
      return std::hypot(a.x - p.x, a.y - p.y) < std::hypot(b.x - p.x, b.y - p.y);
    });
    auto free = std::find_if(edges.begin(), edges.end(), [&](const Vec3& e) { return !holder(e); });
    p = free != edges.end() ? *free : edges.front();
  }
  return p;
}

const Location* Geometry::room_at(double x, double y) const {
  for (const Location& l : m_.locations)
    if (l.kind == map::LocationKind::Room && over_footprint(l, x, y)) return &l;
  return nullptr;
}

bool Geometry::nested_in(const Location& l, const Location& ancestor) const {
  return layout_.inside(index_of(l), index_of(ancestor));
}

}  // namespace llmbt::world::detail
