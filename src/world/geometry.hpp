#pragma once
// Private to the world module: the simulator's geometry (boxes, support heights, placement spots
// and the spatial relations the conditions are made of; geometry.cpp) and the plan of a
// disturbance (disturbance.cpp). src/world/README.md states the rules.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/map/semantic_map.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"

namespace llmbt::world::detail {

using map::Location;
using map::Object;
using map::SemanticMap;
using map::support_height;
using map::Vec3;

// An axis-aligned box.
struct Box {
  Vec3 lo, hi;
};

Vec3 size_of(const Object& o);  // zero when the map gives none
Box box_around(const Vec3& centre, const Vec3& size);
Box box_of(const Object& o);
bool overlap_xy(const Box& a, const Box& b);
bool overlap_z(const Box& a, const Box& b);

// A deterministic mix of a seed and a text (FNV-1a, then SplitMix64's finalizer): the only
// source of choice of the simulator and of random_disturbance.
std::uint64_t seeded_hash(std::uint64_t seed, std::string_view text);

// Where one object can be set down: a rectangle at the support height of a location.
struct Spot {
  std::size_t location = 0;  // index in SemanticMap::locations
  Vec3 centre;               // z is the support height
  double size_x = 0;
  double size_y = 0;
};

// Where an object comes to rest: its centre and what it stands on.
struct Rest {
  Vec3 position;
  std::optional<std::string> on;
};

// Free-space placement (spots.cpp): an object resting directly on a free-space place gets a
// generated slot under it, and every free-space place with room keeps one free generated slot
// for the next object. Every generated slot takes the largest footprint of the world's objects
// plus the placement margin, so any object fits any of them. Returns whether locations changed.
bool settle_spots(SemanticMap& m, const SimulatorConfig& c);

// How the locations nest, naming them by their index in SemanticMap::locations. Only
// settle_spots adds locations; the simulator builds a new layout when it does.
class Layout {
 public:
  explicit Layout(const SemanticMap& m);

  std::optional<std::size_t> index(std::string_view id) const;
  std::optional<std::size_t> parent(std::size_t i) const { return parent_[i]; }
  int depth(std::size_t i) const { return depth_[i]; }
  // i is `ancestor` or nested in it.
  bool inside(std::size_t i, std::size_t ancestor) const;
  // The slots nested in location i (not i itself), nearest to its base point first.
  const std::vector<std::size_t>& slots_in(std::size_t i) const { return slots_[i]; }

 private:
  std::map<std::string, std::size_t, std::less<>> index_;
  std::vector<std::optional<std::size_t>> parent_;
  std::vector<int> depth_;
  std::vector<std::vector<std::size_t>> slots_;
};

// Spatial queries on one state of the world; it refers to the map, so use it while the map
// stays as it is.
class Geometry {
 public:
  Geometry(const SemanticMap& m, const Layout& layout, const SimulatorConfig& c)
      : m_(m), layout_(layout), c_(c) {}

  const SemanticMap& map() const { return m_; }
  const SimulatorConfig& config() const { return c_; }
  const Location* location(std::string_view id) const;
  const Object* object(std::string_view id) const { return m_.find_object(id); }
  bool mobile() const { return m_.robot.kind == map::RobotKind::MobileManipulator; }

  // --- support and placement
  // The object is not held, its bottom is at l's support height and its centre over l's
  // footprint (l without a size: its `on` is l).
  bool rests_on(const Object& o, const Location& l) const;
  // On: rests on l or on a location nested in l.
  bool on(const Object& o, const Location& l) const;
  // The first free placement spot of l: a slot is one spot; another location offers the slots
  // nested in it (its generated ones included), nearest its base point first.
  // `accept`, when given, passes over the spots it rejects.
  std::optional<Spot> free_spot(const Location& l,
                                const std::function<bool(const Spot&)>& accept = {}) const;
  // Every placement spot of l, free or taken: a slot is one; another location offers the slots
  // nested in it.
  std::vector<Spot> spots(const Location& l) const;
  // Where an object of `size` stands on the spot.
  Rest rest_on(const Vec3& size, const Spot& s) const;
  // The object as it would stand set down on the spot, for asking what it would block there.
  Object set_down(const Object& o, const Spot& s) const;
  // Where a held object lands when it falls: on what is below it, else on the nearest free
  // spot; nullopt when there is no room anywhere.
  std::optional<Rest> landing(const Object& o) const;
  // The location with the highest support at or below `bottom` whose footprint is under it
  // (the most deeply nested on a tie); nullptr when none.
  const Location* support_below(const Vec3& bottom) const;
  // The box meets a non-held object other than `except`.
  bool collides(const Box& b, std::string_view except) const;

  // --- access
  bool on_top(const Object& b, const Object& o) const;  // b rests on o's top
  // b stands in o's approach corridor (from o towards the base, at most front_gap from o,
  // overlapping it sideways) and reaches the height where the gripper closes on o.
  bool in_front(const Object& b, const Object& o) const;
  bool blocks(const Object& b, const Object& o) const;
  const Object* blocker(const Object& o) const;  // the first that blocks o, nullptr when none
  // The unit direction from o towards the robot base in the xy plane; nullopt when the base
  // stands on o's centre.
  std::optional<Vec3> approach(const Object& o) const;
  // Where a box of `size` stands `gap` in front of o, wholly on what is there at o's support
  // height; nullopt when nothing is there to stand on or the room is taken.
  std::optional<Rest> in_front_of(const Object& o, const Vec3& size, double gap) const;

  // --- base and doors
  // Objects and locations: the base is within arm reach of their footprint; rooms: the base
  // stands inside.
  bool near(std::string_view id) const;
  // The locations that enclose id, innermost first: a location itself and its ancestors; an
  // object's support and its ancestors (nothing while it is held).
  std::vector<const Location*> enclosing(std::string_view id) const;
  bool open(std::string_view id) const;  // no enclosing container is closed
  // Where MoveTo drives: `standoff` short of the target's nearest point, on the straight line
  // from the base (the base itself when it is that close already), then out of any furniture's
  // footprint grown by base_clearance; a room: its centre.
  Vec3 stand_off_point(std::string_view target) const;
  Vec3 clear_of_furniture(Vec3 p) const;
  const Location* room_at(double x, double y) const;
  bool nested_in(const Location& l, const Location& ancestor) const;

 private:
  std::size_t index_of(const Location& l) const { return &l - m_.locations.data(); }
  bool free(const Spot& s) const;
  std::optional<Spot> nearest_free_spot(const Vec3& from) const;

  const SemanticMap& m_;
  const Layout& layout_;
  const SimulatorConfig& c_;
};

// What a disturbance does to the current state, worked out before it is done.
struct Plan {
  std::string why_not;  // why it cannot apply now; empty when it can
  std::string object;   // the object it drops, moves or removes
  Rest rest;            // where it puts that object or the new obstacle
  Vec3 size;            // the new obstacle's
};

Plan plan(const Geometry& g, const Disturbance& d, std::uint64_t seed);

}  // namespace llmbt::world::detail
