#include "random_world.hpp"

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <utility>

namespace llmbt_test {
namespace {

using map::Location;
using map::LocationKind;
using map::Object;
using map::SemanticMap;
using map::Vec3;

// Where an object may stand when the world starts: the location it is on and the point its
// bottom rests on; `free_height` bounds how tall it may be.
struct StartSpot {
  std::string on;
  Vec3 base;
  double free_height = 0.1;
};

std::size_t weighted(Rng& rng, std::initializer_list<int> weights) {
  int total = 0;
  for (int w : weights) total += w;
  int r = static_cast<int>(rng.below(static_cast<std::size_t>(total)));
  std::size_t i = 0;
  for (int w : weights) {
    if (r < w) return i;
    r -= w;
    ++i;
  }
  return 0;
}

template <typename T>
void shuffle(std::vector<T>& items, Rng& rng) {
  for (std::size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[rng.below(i)]);
}

Location location(std::string id, std::string name, LocationKind kind,
                  std::optional<std::string> parent, Vec3 position, Vec3 size) {
  Location l;
  l.id = std::move(id);
  l.name = std::move(name);
  l.kind = kind;
  l.parent = std::move(parent);
  l.position = position;
  l.size = size;
  return l;
}

// A slot of `parent` at `base`, with the footprint and free height given.
void add_slot(SemanticMap& m, std::vector<StartSpot>& spots, const std::string& parent, int n,
              Vec3 base, Vec3 size) {
  const std::string id = parent + "_slot_" + std::to_string(n);
  m.locations.push_back(location(id, "slot " + std::to_string(n) + " of the " + parent,
                                 LocationKind::Slot, parent, base, size));
  spots.push_back({id, base, size.z});
}

// --- fixed arm ----------------------------------------------------------------------------------

// The table's top is at the arm's height (z = 0). Its slots stand in a front row and a back
// row 0.15 m behind it, as seen from the base: an object in a front slot, taller than half the
// one behind it, stands in its approach corridor and hides it (Reachable fails); so does one in
// the next column of the front row, seen from the outer columns.
void add_fixed_table(SemanticMap& m, Rng& rng, std::vector<StartSpot>& spots) {
  m.locations.push_back(location("table", "table", LocationKind::Furniture, std::nullopt,
                                 {0.4, 0, -0.7}, {0.35, 0.7, 0.7}));
  std::vector<double> columns{-0.24, -0.12, 0, 0.12, 0.24};
  shuffle(columns, rng);
  const int front = rng.between(2, 4);
  const int back = std::max(3 - front, rng.between(0, std::min(2, front)));
  const Vec3 slot{0.1, 0.1, 0.12};
  int n = 0;
  for (int i = 0; i < front; ++i)
    add_slot(m, spots, "table", ++n, {0.32, columns[static_cast<std::size_t>(i)], 0}, slot);
  for (int i = 0; i < back; ++i)
    add_slot(m, spots, "table", ++n, {0.47, columns[static_cast<std::size_t>(i)], 0}, slot);
}

void add_fixed_shelf(SemanticMap& m, Rng& rng, std::vector<StartSpot>& spots) {
  m.locations.push_back(location("shelf", "shelf", LocationKind::Furniture, std::nullopt,
                                 {0.75, 0, 0}, {0.15, 0.6, 0.9}));
  m.locations.push_back(location("layer_1", "layer 1", LocationKind::Layer, "shelf", {0.75, 0, 0.3},
                                 {0.15, 0.6, 0.25}));
  const int slots = rng.between(2, 3);
  const double ys[] = {-0.2, 0.2, 0};
  for (int i = 0; i < slots; ++i)
    add_slot(m, spots, "layer_1", i + 1, {0.75, ys[i], 0.3}, {0.1, 0.1, 0.12});
}

// A tray beside the base without slots: objects are set down anywhere free on it.
void add_tray(SemanticMap& m, std::vector<StartSpot>& spots) {
  m.locations.push_back(location("tray", "tray", LocationKind::Surface, std::nullopt,
                                 {0.05, 0.45, 0}, {0.3, 0.2, 0.2}));
  spots.push_back({"tray", {-0.04, 0.45, 0}, 0.12});
  spots.push_back({"tray", {0.13, 0.45, 0}, 0.12});
}

// A table the arm cannot reach (1.5 m away; arm_reach is 0.9 m).
void add_far_table(SemanticMap& m, std::vector<StartSpot>& spots) {
  m.locations.push_back(location("far_table", "far table", LocationKind::Furniture, std::nullopt,
                                 {1.5, 0.3, -0.7}, {0.3, 0.3, 0.7}));
  add_slot(m, spots, "far_table", 1, {1.5, 0.3, 0}, {0.1, 0.1, 0.12});
}

// --- mobile manipulator -------------------------------------------------------------------------

struct Rooms {
  std::string living, kitchen;  // kitchen == living in a one-room world
};

Rooms add_rooms(SemanticMap& m, Rng& rng) {
  if (rng.chance(0.5)) {
    m.locations.push_back(location("living_room", "living room", LocationKind::Room, std::nullopt,
                                   {0, 0, 0}, {4, 4, 2.6}));
    m.locations.push_back(
        location("kitchen", "kitchen", LocationKind::Room, std::nullopt, {4, 0, 0}, {4, 4, 2.6}));
    return {"living_room", "kitchen"};
  }
  m.locations.push_back(location("living_room", "living room", LocationKind::Room, std::nullopt,
                                 {0.5, 0, 0}, {5, 4, 2.6}));
  return {"living_room", "living_room"};
}

// A row of 2-4 slots, sometimes a second row 0.17 m behind it: seen from the south, where the
// robot usually comes from, an object in the front row hides the one behind it.
void add_mobile_table(SemanticMap& m, Rng& rng, const Rooms& rooms, std::vector<StartSpot>& spots) {
  m.locations.push_back(location("table", "table", LocationKind::Furniture, rooms.living,
                                 {1.0, 1.2, 0}, {0.9, 0.6, 0.75}));
  const int front = rng.between(2, 4);
  const int back = rng.chance(0.4) ? rng.between(1, 2) : 0;
  int n = 0;
  for (int i = 0; i < front; ++i)
    add_slot(m, spots, "table", ++n, {0.7 + 0.2 * i, 1.1, 0.75}, {0.15, 0.15, 0.3});
  for (int i = 0; i < back; ++i)
    add_slot(m, spots, "table", ++n, {0.7 + 0.2 * i, 1.27, 0.75}, {0.15, 0.15, 0.3});
}

void add_counter(SemanticMap& m, const Rooms& rooms, std::vector<StartSpot>& spots) {
  const Vec3 at = rooms.kitchen == rooms.living ? Vec3{-1.4, 1.4, 0} : Vec3{3.2, 1.4, 0};
  m.locations.push_back(
      location("counter", "counter", LocationKind::Furniture, rooms.kitchen, at, {0.8, 0.5, 0.9}));
  m.locations.push_back(location("counter_top", "top of the counter", LocationKind::Surface,
                                 "counter", {at.x, at.y, 0.9}, {0.8, 0.5, 0.4}));
  spots.push_back({"counter_top", {at.x - 0.2, at.y, 0.9}, 0.3});
  spots.push_back({"counter_top", {at.x + 0.2, at.y, 0.9}, 0.3});
}

// A shelf with one layer: with two slots, or without (free space).
void add_mobile_shelf(SemanticMap& m, Rng& rng, const Rooms& rooms, std::vector<StartSpot>& spots) {
  m.locations.push_back(location("shelf", "shelf", LocationKind::Furniture, rooms.living,
                                 {-1.5, -1.2, 0}, {0.4, 0.9, 1.5}));
  m.locations.push_back(location("shelf_layer", "shelf layer", LocationKind::Layer, "shelf",
                                 {-1.5, -1.2, 0.8}, {0.4, 0.9, 0.3}));
  const bool slots = rng.chance(0.5);
  for (int i = 0; i < 2; ++i) {
    const Vec3 base{-1.5, -1.45 + 0.5 * i, 0.8};
    if (slots)
      add_slot(m, spots, "shelf_layer", i + 1, base, {0.15, 0.15, 0.3});
    else
      spots.push_back({"shelf_layer", base, 0.25});
  }
}

// A fridge with a door (often closed, as in data/scenes/household_service.xml) and one or two
// slots inside.
void add_fridge(SemanticMap& m, Rng& rng, const Rooms& rooms, std::vector<StartSpot>& spots) {
  const Vec3 at = rooms.kitchen == rooms.living ? Vec3{1.8, -1.4, 0} : Vec3{4.8, 1.3, 0};
  Location fridge =
      location("fridge", "fridge", LocationKind::Container, rooms.kitchen, at, {0.7, 0.7, 1.8});
  fridge.open = !rng.chance(0.6);
  m.locations.push_back(fridge);
  const int slots = rng.between(1, 2);
  for (int i = 0; i < slots; ++i)
    add_slot(m, spots, "fridge", i + 1, {at.x, at.y, 0.9 + 0.4 * i}, {0.5, 0.5, 0.35});
}

// --- objects ------------------------------------------------------------------------------------

const std::vector<std::string> kNames{"cup", "block", "can", "ball", "bottle", "box"};
const std::vector<std::string> kColors{"red", "green", "blue", "yellow", "white", "black"};
const std::vector<std::string> kShapes{"cube", "cylinder", "sphere", "cuboid"};

Object make_object(int n, Rng& rng, Vec3 size) {
  Object o;
  o.id = "item_" + std::to_string(n);
  o.name = rng.pick(kNames);
  o.color = rng.pick(kColors);
  o.shape = rng.pick(kShapes);
  o.size = size;
  return o;
}

Vec3 random_size(Rng& rng, const std::vector<double>& widths, std::vector<double> heights,
                 double max_height) {
  std::erase_if(heights, [&](double h) { return h > max_height; });
  const double w = rng.pick(widths);
  return {w, rng.pick(widths), rng.pick(heights)};
}

// Objects on distinct start spots; sometimes the last one stacked on top of another.
void place_objects(SemanticMap& m, Rng& rng, std::vector<StartSpot> spots, int count,
                   const std::vector<double>& widths, const std::vector<double>& heights,
                   bool may_stack) {
  shuffle(spots, rng);
  // Usually keep a spot free, so that most tasks can move things around.
  const int room = static_cast<int>(spots.size()) - (rng.chance(0.9) ? 1 : 0);
  count = std::min(count, room);
  const bool stack = may_stack && count >= 3 && rng.chance(0.15);
  for (int i = 0; i < count - (stack ? 1 : 0); ++i) {
    const StartSpot& s = spots[static_cast<std::size_t>(i)];
    Object o = make_object(i + 1, rng, random_size(rng, widths, heights, s.free_height));
    o.position = {s.base.x, s.base.y, s.base.z + o.size->z / 2};
    o.on = s.on;
    m.objects.push_back(o);
  }
  if (!stack) return;
  // As a cover disturbance does it: on top of the other, `on` naming the other's support.
  const Object& below = m.objects[rng.below(m.objects.size())];
  Object o = make_object(count, rng, random_size(rng, widths, {0.04, 0.05}, 0.05));
  const double top = below.position.z + below.size->z / 2;
  o.position = {below.position.x, below.position.y, top + o.size->z / 2};
  o.on = below.on;
  m.objects.push_back(o);
}

// --- goals --------------------------------------------------------------------------------------

std::vector<std::string> location_ids(const SemanticMap& m,
                                      std::initializer_list<LocationKind> kinds) {
  std::vector<std::string> out;
  for (const Location& l : m.locations)
    if (std::find(kinds.begin(), kinds.end(), l.kind) != kinds.end()) out.push_back(l.id);
  return out;
}

class GoalDrawer {
 public:
  GoalDrawer(const SemanticMap& m, Rng& rng) : rng_(rng) {
    mobile_ = m.robot.kind == map::RobotKind::MobileManipulator;
    for (const Object& o : m.objects) objects_.push_back(o.id);
    places_ = mobile_ ? location_ids(m, {LocationKind::Slot, LocationKind::Surface,
                                         LocationKind::Layer, LocationKind::Furniture,
                                         LocationKind::Container, LocationKind::Room})
                      : location_ids(m, {LocationKind::Slot, LocationKind::Surface,
                                         LocationKind::Layer, LocationKind::Furniture});
    spots_ = location_ids(m, {LocationKind::Slot, LocationKind::Surface});
    containers_ = location_ids(m, {LocationKind::Container});
    everything_ = objects_;
    for (const Location& l : m.locations) everything_.push_back(l.id);
  }

  atl::Atom draw() {
    const int near = mobile_ ? 15 : 0;
    const int open = mobile_ && !containers_.empty() ? 10 : 0;
    switch (weighted(rng_, {55, 10, 8, 12, near, open})) {
      case 0:
        return {"On", {object(), rng_.pick(places_)}};
      case 1:
        return {"Holding", {object()}};
      case 2:
        return {"HandEmpty", {}};
      case 3:
        return {"Clear", {rng_.pick(spots_)}};
      case 4:
        return {"Near", {rng_.pick(everything_)}};
      default:
        return {"Open", {rng_.pick(containers_)}};
    }
  }

 private:
  // Mostly an object no earlier goal moves, so that most goal sets can hold together.
  std::string object() {
    std::vector<std::string> unused;
    for (const std::string& o : objects_)
      if (std::find(used_.begin(), used_.end(), o) == used_.end()) unused.push_back(o);
    const std::string o =
        !unused.empty() && rng_.chance(0.85) ? rng_.pick(unused) : rng_.pick(objects_);
    used_.push_back(o);
    return o;
  }

  Rng& rng_;
  bool mobile_ = false;
  std::vector<std::string> objects_, places_, spots_, containers_, everything_, used_;
};

// --- disturbances -------------------------------------------------------------------------------

world::Trigger random_trigger(const SemanticMap& m, Rng& rng) {
  if (rng.chance(0.5))
    return {world::TriggerKind::Tick, static_cast<std::uint64_t>(rng.between(1, 25)), ""};
  std::vector<std::string> actions{"Pick", "Place", "PlaceIn", "PutDown", "MoveAway", "Unblock"};
  if (m.robot.kind == map::RobotKind::MobileManipulator) {
    actions.push_back("MoveTo");
    actions.push_back("OpenDoor");
  }
  const auto kind = rng.chance(0.5) ? world::TriggerKind::Start : world::TriggerKind::Done;
  return {kind, 0, rng.pick(actions)};
}

// An object a goal names (more often than not), else any object.
std::string disturbed_object(const SemanticMap& m, const std::vector<atl::Atom>& goals, Rng& rng) {
  std::vector<std::string> named;
  for (const atl::Atom& g : goals)
    for (const std::string& a : g.args)
      if (m.find_object(a)) named.push_back(a);
  if (!named.empty() && rng.chance(0.6)) return rng.pick(named);
  return m.objects[rng.below(m.objects.size())].id;
}

// Any kind, with a target drawn from the map and a random trigger; `remove` (the unsolvable
// one) now and then.
world::Disturbance own_disturbance(const SemanticMap& m, const std::vector<atl::Atom>& goals,
                                   Rng& rng) {
  using world::DisturbanceKind;
  const std::vector<std::string> containers = location_ids(m, {LocationKind::Container});
  const int close = containers.empty() ? 0 : 12;
  world::Disturbance d;
  d.trigger = random_trigger(m, rng);
  // The kinds that act on an object a goal names, in the order of their weights below.
  constexpr DisturbanceKind on_an_object[] = {DisturbanceKind::Cover, DisturbanceKind::Block,
                                              DisturbanceKind::Move, DisturbanceKind::Remove};
  const auto k = weighted(rng, {15, 15, 12, 12, 18, 8, close});
  if (k == 0) {
    d.kind = DisturbanceKind::Drop;
  } else if (k == 1) {
    d.kind = DisturbanceKind::ObstacleOn;
    d.target = rng.pick(location_ids(m, {LocationKind::Slot, LocationKind::Surface}));
  } else if (k <= 5) {
    d.kind = on_an_object[k - 2];
    d.target = disturbed_object(m, goals, rng);
  } else {
    d.kind = DisturbanceKind::Close;
    d.target = rng.pick(containers);
  }
  return d;
}

}  // namespace

std::uint64_t Rng::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::size_t Rng::below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

int Rng::between(int lo, int hi) {
  return lo + static_cast<int>(below(static_cast<std::size_t>(hi - lo + 1)));
}

bool Rng::chance(double p) { return static_cast<double>(next() >> 11) * 0x1.0p-53 < p; }

map::SemanticMap random_fixed_world(Rng& rng) {
  SemanticMap m;
  m.scene = "random_fixed";
  m.robot.id = "robot";
  m.robot.kind = map::RobotKind::FixedManipulator;
  std::vector<StartSpot> spots;
  add_fixed_table(m, rng, spots);
  if (rng.chance(0.5)) add_fixed_shelf(m, rng, spots);
  if (rng.chance(0.4)) add_tray(m, spots);
  if (rng.chance(0.25)) add_far_table(m, spots);
  place_objects(m, rng, spots, static_cast<int>(2 + weighted(rng, {30, 35, 25, 10})),
                {0.04, 0.05, 0.06}, {0.04, 0.05, 0.06, 0.08, 0.1}, true);
  return m;
}

map::SemanticMap random_mobile_world(Rng& rng) {
  SemanticMap m;
  m.scene = "random_mobile";
  const std::vector<Vec3> starts{{0, 0, 0}, {-0.8, 0.4, 0}, {0.5, -1.0, 0}};
  m.robot.id = "robot";
  m.robot.kind = map::RobotKind::MobileManipulator;
  m.robot.position = rng.pick(starts);
  const Rooms rooms = add_rooms(m, rng);
  m.robot.at = rooms.living;
  std::vector<StartSpot> spots;
  add_mobile_table(m, rng, rooms, spots);
  add_counter(m, rooms, spots);
  if (rng.chance(0.5)) add_mobile_shelf(m, rng, rooms, spots);
  if (rng.chance(0.8)) add_fridge(m, rng, rooms, spots);
  place_objects(m, rng, spots, rng.between(2, 4), {0.06, 0.07, 0.08}, {0.06, 0.1, 0.15, 0.2, 0.25},
                false);
  return m;
}

std::vector<atl::Atom> random_goals(const map::SemanticMap& m, Rng& rng) {
  GoalDrawer drawer(m, rng);
  const std::size_t wanted = 1 + weighted(rng, {35, 35, 20, 10});
  std::vector<atl::Atom> goals;
  for (int tries = 0; goals.size() < wanted && tries < 20; ++tries) {
    atl::Atom g = drawer.draw();
    if (std::find(goals.begin(), goals.end(), g) == goals.end()) goals.push_back(std::move(g));
  }
  return goals;
}

// The shipped ATL of the map's robot, read once.
const atl::Library& shipped_atl(map::RobotKind kind) {
  static const atl::Library fixed = atl::load_library(LLMBT_DATA "/atl/fixed_manipulator.yaml");
  static const atl::Library mobile = atl::load_library(LLMBT_DATA "/atl/mobile_manipulator.yaml");
  return kind == map::RobotKind::MobileManipulator ? mobile : fixed;
}

std::vector<world::Disturbance> random_disturbances(const map::SemanticMap& m,
                                                    const std::vector<atl::Atom>& goals,
                                                    std::uint64_t seed, Rng& rng) {
  switch (weighted(rng, {10, 70, 20})) {
    case 0:
      return {};
    case 1:
      return {world::random_disturbance(m, shipped_atl(m.robot.kind), goals, seed)};
    default:
      return {own_disturbance(m, goals, rng)};
  }
}

RandomCase random_case(map::RobotKind kind, std::uint64_t seed) {
  const bool mobile = kind == map::RobotKind::MobileManipulator;
  Rng rng(seed * 2 + (mobile ? 1 : 0));
  RandomCase c;
  c.kind = kind;
  c.seed = seed;
  c.map = mobile ? random_mobile_world(rng) : random_fixed_world(rng);
  map::validate(c.map, kind_name(kind) + " world " + std::to_string(seed));
  c.goals = random_goals(c.map, rng);
  c.disturbances = random_disturbances(c.map, c.goals, seed, rng);
  return c;
}

std::string goals_text(const std::vector<atl::Atom>& goals) {
  std::string out;
  for (const atl::Atom& g : goals) out += (out.empty() ? "" : "; ") + g.text();
  return out;
}

std::string disturbances_text(const std::vector<world::Disturbance>& disturbances) {
  std::string out;
  for (const world::Disturbance& d : disturbances)
    out += (out.empty() ? "" : ",") + world::to_string(d);
  return out;
}

std::string kind_name(map::RobotKind kind) {
  return kind == map::RobotKind::MobileManipulator ? "mobile" : "fixed";
}

}  // namespace llmbt_test
