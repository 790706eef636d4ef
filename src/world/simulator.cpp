#include "llmbt/world/simulator.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <stdexcept>

#include "../common/config_reader.hpp"
#include "../common/yaml_file.hpp"
#include "geometry.hpp"
#include "llmbt/error.hpp"

namespace llmbt::world {

using detail::Geometry;
using detail::Rest;
using map::Location;
using map::Object;
using map::Vec3;

namespace {

// --- the configuration file ---------------------------------------------------------------------

constexpr std::array<std::pair<std::string_view, double SimulatorConfig::*>, 7> kNumbers{{
    {"base_speed", &SimulatorConfig::base_speed},
    {"arm_reach", &SimulatorConfig::arm_reach},
    {"standoff", &SimulatorConfig::standoff},
    {"base_clearance", &SimulatorConfig::base_clearance},
    {"lift_height", &SimulatorConfig::lift_height},
    {"height_tolerance", &SimulatorConfig::height_tolerance},
    {"front_gap", &SimulatorConfig::front_gap},
}};

constexpr std::array<std::pair<std::string_view, std::string ObstacleLook::*>, 4> kLooks{{
    {"name", &ObstacleLook::name},
    {"color", &ObstacleLook::color},
    {"shape", &ObstacleLook::shape},
    {"category", &ObstacleLook::category},
}};

using ConfigReader = llmbt::detail::ConfigReader;

bool drives(std::string_view skill);  // its ticks come from base_speed (see kSkills)

void read_skill_ticks(const ConfigReader& r, const YAML::Node& n, SimulatorConfig& c) {
  const std::vector<std::string> skills = KinematicSimulator::skill_names();
  for (const auto& entry : r.mapping(n, "skill_ticks")) {
    const std::string skill = r.key(entry.first);
    if (drives(skill)) r.fail(entry.first, skill + "'s ticks come from base_speed");
    if (std::find(skills.begin(), skills.end(), skill) == skills.end())
      r.fail(entry.first, "unknown skill '" + skill + "'");
    c.skill_ticks[skill] = r.positive_int(entry.second, skill);
  }
}

void read_obstacle(const ConfigReader& r, const YAML::Node& n, ObstacleLook& look) {
  for (const auto& entry : r.mapping(n, "obstacle")) {
    const std::string key = r.key(entry.first);
    auto text = std::find_if(kLooks.begin(), kLooks.end(), [&](auto& k) { return k.first == key; });
    if (text != kLooks.end()) {
      look.*(text->second) = r.text(entry.second, key);
    } else if (key == "size") {
      auto v = r.lengths(entry.second, "obstacle size", 3);
      look.size = {v[0], v[1], v[2]};
    } else if (key == "gap") {
      look.gap = r.positive(entry.second, "obstacle gap");
    } else {
      r.fail(entry.first, "unknown obstacle setting '" + key + "'");
    }
  }
}

// --- conditions ---------------------------------------------------------------------------------

bool exists(const Geometry& g, std::string_view id) { return g.object(id) || g.location(id); }

bool holds_on(const Geometry& g, const Atom& a) {
  const Object* o = g.object(a.args[0]);
  const Location* p = g.location(a.args[1]);
  return o && p && g.on(*o, *p);
}

bool holds_clear(const Geometry& g, const Atom& a) {
  const Location* p = g.location(a.args[0]);
  return p && g.free_spot(*p);
}

bool holds_holding(const Geometry& g, const Atom& a) {
  const Object* o = g.object(a.args[0]);
  return o && o->holder;
}

bool holds_hand_empty(const Geometry& g, const Atom&) { return g.map().held_objects().empty(); }

bool holds_reachable(const Geometry& g, const Atom& a) {
  const Object* o = g.object(a.args[0]);
  return o && !g.blocker(*o);
}

bool holds_blocks(const Geometry& g, const Atom& a) {
  const Object* b = g.object(a.args[0]);
  const Object* o = g.object(a.args[1]);
  return b && o && g.blocks(*b, *o);
}

bool holds_near(const Geometry& g, const Atom& a) { return g.near(a.args[0]); }

// The world knows where an object is when it has it (a belief's missing objects it has not).
bool holds_located(const Geometry& g, const Atom& a) { return g.object(a.args[0]) != nullptr; }

bool holds_open(const Geometry& g, const Atom& a) {
  return exists(g, a.args[0]) && g.open(a.args[0]);
}

bool holds_within(const Geometry& g, const Atom& a) {
  const Location* l = g.location(a.args[1]);
  const auto enclosing = g.enclosing(a.args[0]);
  return l && std::find(enclosing.begin(), enclosing.end(), l) != enclosing.end();
}

// Set down on the first free spot of the place, the object would stand out of the way: nothing
// stands in front of it there, and it stands in front of no other object.
bool holds_aside(const Geometry& g, const Atom& a) {
  const Object* o = g.object(a.args[0]);
  const Location* p = g.location(a.args[1]);
  const auto spot = p ? g.free_spot(*p) : std::nullopt;
  if (!o || !spot) return false;
  const Object there = g.set_down(*o, *spot);
  return std::none_of(g.map().objects.begin(), g.map().objects.end(), [&](const Object& other) {
    return other.id != o->id && (g.in_front(other, there) || g.in_front(there, other));
  });
}

// Set down on a spot of the place, free or taken, the obstacle would no longer block the object.
// Not a spot the object itself stands on: it would have to go first.
bool holds_out_of_way(const Geometry& g, const Atom& a) {
  const Object* b = g.object(a.args[0]);
  const Object* o = g.object(a.args[1]);
  const Location* to = g.location(a.args[2]);
  if (!b || !o || !to) return false;
  const auto spots = g.spots(*to);
  return std::any_of(spots.begin(), spots.end(), [&](const detail::Spot& s) {
    if (g.map().locations[s.location].id == o->on) return false;
    return !g.blocks(g.set_down(*b, s), *o);
  });
}

struct Predicate {
  std::string_view name;
  std::size_t arity;
  bool (*holds)(const Geometry&, const Atom&);
};

constexpr std::array<Predicate, 12> kPredicates{{
    {"On", 2, holds_on},
    {"Clear", 1, holds_clear},
    {"Holding", 1, holds_holding},
    {"HandEmpty", 0, holds_hand_empty},
    {"Reachable", 1, holds_reachable},
    {"Blocks", 2, holds_blocks},
    {"Near", 1, holds_near},
    {"Open", 1, holds_open},
    {"Within", 2, holds_within},
    {"Aside", 2, holds_aside},
    {"OutOfWay", 3, holds_out_of_way},
    {"Located", 1, holds_located},
}};

std::string arity_text(std::string_view name, std::size_t arity) {
  return std::string(name) + " takes " + std::to_string(arity) +
         (arity == 1 ? " argument" : " arguments");
}

// --- skills: why one cannot run now ("" when it can) -------------------------------------------

std::string first_of(std::initializer_list<std::string> reasons) {
  for (const auto& r : reasons)
    if (!r.empty()) return r;
  return {};
}

std::string missing(std::string_view id) { return std::string(id) + " is not in the world"; }

std::string hand_busy(const Geometry& g) {
  const auto held = g.map().held_objects();
  return held.empty() ? "" : "the hand holds " + held.front()->id;
}

std::string out_of_reach(const Geometry& g, const std::string& id) {
  return g.near(id) ? "" : id + " is out of reach";
}

std::string closed(const Geometry& g, const std::string& id) {
  for (const Location* l : g.enclosing(id))
    if (l->kind == map::LocationKind::Container && l->open == false)
      return l->id == id ? id + " is closed" : id + " is inside closed " + l->id;
  return {};
}

std::string blocked(const Geometry& g, const Object& o) {
  const Object* b = g.blocker(o);
  return b ? o.id + " is blocked by " + b->id : "";
}

std::string not_clear(const Geometry& g, const Location& p) {
  return g.free_spot(p) ? "" : p.id + " is not clear";
}

std::string why_not_pick(const Geometry& g, const Atom& a) {
  const Object* o = g.object(a.args[0]);
  if (!o) return missing(a.args[0]);
  if (o->holder) return o->id + " is already held";
  return first_of({hand_busy(g), closed(g, o->id), out_of_reach(g, o->id), blocked(g, *o)});
}

std::string why_not_set_down(const Geometry& g, const std::string& object,
                             const std::string& place) {
  const Object* o = g.object(object);
  if (!o) return missing(object);
  if (!o->holder) return o->id + " is not in the gripper";
  const Location* p = g.location(place);
  if (!p) return place + " is not a location in the world";
  return first_of({closed(g, p->id), out_of_reach(g, p->id), not_clear(g, *p)});
}

// Place(object, place) and PutDown(object, place).
std::string why_not_place(const Geometry& g, const Atom& a) {
  return why_not_set_down(g, a.args[0], a.args[1]);
}

// PlaceIn(object, area, place): Place on a spot of the area.
std::string why_not_place_in(const Geometry& g, const Atom& a) {
  if (!g.location(a.args[1])) return a.args[1] + " is not a location in the world";
  return why_not_set_down(g, a.args[0], a.args[2]);
}

// MoveAway(obstacle, place, to) and Unblock(obstacle, object, to): one compound skill that
// carries the obstacle to `to` and leaves the hand empty. A fixed arm can only reach so far.
std::string why_not_relocate(const Geometry& g, const Atom& a) {
  const Object* b = g.object(a.args[0]);
  if (!b) return missing(a.args[0]);
  if (b->holder) return b->id + " is held";
  const Location* to = g.location(a.args[2]);
  if (!to) return a.args[2] + " is not a location in the world";
  return first_of({hand_busy(g), closed(g, b->id), out_of_reach(g, b->id), blocked(g, *b),
                   closed(g, to->id), g.mobile() ? "" : out_of_reach(g, to->id),
                   not_clear(g, *to)});
}

std::string why_not_move_to(const Geometry& g, const Atom& a) {
  if (!g.mobile()) return "a fixed manipulator cannot drive its base";
  return exists(g, a.args[0]) ? "" : missing(a.args[0]);
}

// The simulator knows where its objects are: a search finds one it has where it is.
std::string why_not_search(const Geometry& g, const Atom& a) {
  return g.object(a.args[0]) ? "" : missing(a.args[0]);
}

std::string why_not_open_door(const Geometry& g, const Atom& a) {
  const Location* c = g.location(a.args[1]);
  if (!c || c->kind != map::LocationKind::Container)
    return a.args[1] + " is not a container in the world";
  return first_of({hand_busy(g), out_of_reach(g, c->id)});
}

// What a skill does: at its last tick, and for Drive at every tick.
enum class Motion {
  PickUp,    // the first argument into the hand
  SetDown,   // the first argument onto a free spot of argument `at`
  SetAside,  // ... one from which it no longer blocks the second argument
  Drive,     // the base to argument `at`, base_speed metres a tick
  Open,      // the container `at`
  Look,      // nothing moves
};

// The simulator's skills: an ATL action names one with `skill` (atl.md).
struct Skill {
  std::string_view name;
  std::size_t arity;
  std::string (*why_not)(const Geometry&, const Atom&);
  Motion motion;
  std::size_t at = 0;  // the argument naming the place the skill acts on
};

constexpr std::array<Skill, 9> kSkills{{
    {"Pick", 1, why_not_pick, Motion::PickUp},
    {"Place", 2, why_not_place, Motion::SetDown, 1},
    {"PlaceIn", 3, why_not_place_in, Motion::SetDown, 2},
    {"PutDown", 2, why_not_place, Motion::SetDown, 1},
    {"MoveAway", 3, why_not_relocate, Motion::SetDown, 2},
    {"Unblock", 3, why_not_relocate, Motion::SetAside, 2},
    {"MoveTo", 1, why_not_move_to, Motion::Drive, 0},
    {"OpenDoor", 2, why_not_open_door, Motion::Open, 1},
    {"Search", 1, why_not_search, Motion::Look},
}};

template <typename Table>
auto find_named(const Table& table, std::string_view name) {
  auto it = std::find_if(table.begin(), table.end(), [&](auto& e) { return e.name == name; });
  return it == table.end() ? nullptr : &*it;
}

bool drives(std::string_view skill) {
  const Skill* s = find_named(kSkills, skill);
  return s && s->motion == Motion::Drive;
}

// Where Unblock sets the obstacle down on `to`: a free spot from which it no longer blocks the
// object, else the first free one.
std::optional<detail::Spot> clear_of(const Geometry& g, const Object& obstacle,
                                     const std::string& object, const Location& to) {
  const Object* o = g.object(object);
  auto moved_away = [&](const detail::Spot& s) {
    return !o || !g.blocks(g.set_down(obstacle, s), *o);
  };
  auto spot = g.free_spot(to, moved_away);
  return spot ? spot : g.free_spot(to);
}

void put(Object& o, const Rest& r) {
  o.position = r.position;
  o.on = r.on;
  o.holder.reset();
}

}  // namespace

SimulatorConfig load_simulator_config(const std::string& path) {
  return llmbt::detail::yaml_errors_as_input(path, [&]() -> SimulatorConfig {
    const YAML::Node root = llmbt::detail::read_yaml_file(path);
    SimulatorConfig c;
    if (root.IsNull()) return c;
    const ConfigReader r(path);
    for (const auto& entry : r.mapping(root, "the simulator configuration")) {
      const std::string key = r.key(entry.first);
      auto number =
          std::find_if(kNumbers.begin(), kNumbers.end(), [&](auto& k) { return k.first == key; });
      if (number != kNumbers.end()) {
        c.*(number->second) = r.positive(entry.second, key);
      } else if (key == "skill_ticks") {
        read_skill_ticks(r, entry.second, c);
      } else if (key == "placement_margin") {
        c.placement.margin = r.positive(entry.second, key);
      } else if (key == "placement_grid") {
        c.placement.grid = r.positive(entry.second, key);
      } else if (key == "obstacle") {
        read_obstacle(r, entry.second, c.obstacle);
      } else {
        r.fail(entry.first, "unknown setting '" + key + "'");
      }
    }
    // MoveTo must end within reach, or Near could never become true.
    const YAML::Node& settings = root;  // const: looking a key up must not add it
    if (c.standoff >= c.arm_reach)
      r.fail(settings["standoff"] ? settings["standoff"] : settings,
             "standoff must be less than arm_reach");
    return c;
  });
}

// --- KinematicSimulator -------------------------------------------------------------------------

KinematicSimulator::KinematicSimulator(map::SemanticMap initial, SimulatorConfig config,
                                       std::vector<Disturbance> disturbances, std::uint64_t seed)
    : state_(std::move(initial)), config_(std::move(config)), seed_(seed) {
  map::validate(state_, "the simulator's initial map");
  map::complete_extents(state_, config_.extents);
  settle();
  for (auto& d : disturbances) disturbances_.push_back({std::move(d)});
}

KinematicSimulator::~KinematicSimulator() = default;

std::vector<std::string> KinematicSimulator::skill_names() {
  std::vector<std::string> names;
  names.reserve(kSkills.size());
  for (const Skill& s : kSkills) names.emplace_back(s.name);
  return names;
}

std::optional<std::string> KinematicSimulator::drive_target(const Atom& action) const {
  const Skill* s = find_named(kSkills, action.name);
  if (!s || s->motion != Motion::Drive || action.args.size() != s->arity) return std::nullopt;
  return action.args[s->at];
}

map::Vec3 KinematicSimulator::stand_off_point(std::string_view target) const {
  return geometry().stand_off_point(target);
}

Geometry KinematicSimulator::geometry() const { return Geometry(state_, *layout_, config_); }

bool KinematicSimulator::holds(const Atom& condition) const {
  const Predicate* p = find_named(kPredicates, condition.name);
  if (!p) throw std::invalid_argument("the simulator has no condition " + condition.name);
  if (condition.args.size() != p->arity)
    throw std::invalid_argument(condition.text() + ": " + arity_text(p->name, p->arity));
  return p->holds(geometry(), condition);
}

std::string KinematicSimulator::why_infeasible(const Atom& action) const {
  const Skill* s = find_named(kSkills, action.name);
  if (!s) return "the simulator has no skill " + action.name;
  if (action.args.size() != s->arity) return action.text() + ": " + arity_text(s->name, s->arity);
  const std::string why = s->why_not(geometry(), action);
  return why.empty() ? "" : action.text() + ": " + why;
}

bt::Status KinematicSimulator::fail(std::string reason) {
  failure_ = std::move(reason);
  return bt::Status::Failure;
}

bt::Status KinematicSimulator::start(const Atom& action) {
  running_.reset();
  failure_.clear();
  if (auto why = why_infeasible(action); !why.empty()) return fail(why);
  Running r{action, 1, 0, {}, {}};
  if (const Skill& s = *find_named(kSkills, action.name); s.motion == Motion::Drive) {
    r.from = state_.robot.position;
    r.to = geometry().stand_off_point(action.args[s.at]);
    const double length = std::hypot(r.to.x - r.from.x, r.to.y - r.from.y);
    r.ticks = std::max(1, static_cast<int>(std::ceil(length / config_.base_speed - 1e-9)));
  } else {
    auto ticks = config_.skill_ticks.find(action.name);
    r.ticks = ticks == config_.skill_ticks.end() ? 1 : ticks->second;
  }
  running_ = r;
  started_.insert(action.name);
  return step();
}

bt::Status KinematicSimulator::resume(const Atom& action) {
  failure_.clear();
  if (!running_ || running_->action != action) return fail(action.text() + " is not running");
  if (auto why = why_infeasible(action); !why.empty()) {
    running_.reset();
    return fail(why);
  }
  return step();
}

void KinematicSimulator::halt(const Atom& action) {
  if (running_ && running_->action == action) running_.reset();
}

bt::Status KinematicSimulator::step() {
  Running& r = *running_;
  ++r.done;
  if (drives(r.action.name)) {  // base_speed metres a tick, the rest at the last one
    const double length = std::hypot(r.to.x - r.from.x, r.to.y - r.from.y);
    const double k = length > 0 ? std::min(1.0, r.done * config_.base_speed / length) : 1.0;
    drive_base({r.from.x + (r.to.x - r.from.x) * k, r.from.y + (r.to.y - r.from.y) * k, r.from.z});
  }
  if (r.done < r.ticks) return bt::Status::Running;
  const Atom action = r.action;
  running_.reset();
  finish(action);
  settle();
  finished_.insert(action.name);
  return bt::Status::Success;
}

// The effect of a skill at its last tick; why_infeasible has just said it can run.
void KinematicSimulator::finish(const Atom& action) {
  const auto& args = action.args;
  const Geometry g = geometry();
  const Skill& s = *find_named(kSkills, action.name);
  switch (s.motion) {
    case Motion::SetDown:
    case Motion::SetAside: {
      Object& o = *state_.find_object(args[0]);
      const Location& to = *g.location(args[s.at]);
      auto spot = s.motion == Motion::SetAside ? clear_of(g, o, args[1], to) : g.free_spot(to);
      put(o, g.rest_on(detail::size_of(o), *spot));
      break;
    }
    case Motion::PickUp: {
      Object& o = *state_.find_object(args[0]);
      o.on.reset();
      o.holder = state_.robot.id;
      o.position.z += config_.lift_height;
      break;
    }
    case Motion::Drive:
      if (g.location(args[s.at])) state_.robot.at = args[s.at];
      break;
    case Motion::Open:
      state_.find_location(args[s.at])->open = true;
      break;
    case Motion::Look:
      break;
  }
}

// Moves the base and whatever it holds; `at` becomes the room it stands in.
void KinematicSimulator::drive_base(const Vec3& to) {
  const Vec3 from = state_.robot.position;
  state_.robot.position = to;
  for (Object& o : state_.objects) {
    if (!o.holder) continue;
    o.position.x += to.x - from.x;
    o.position.y += to.y - from.y;
  }
  if (const Location* room = geometry().room_at(to.x, to.y)) state_.robot.at = room->id;
}

void KinematicSimulator::measure(const Measurement& m) {
  const Vec3& base = state_.robot.position;
  if (std::hypot(m.base.x - base.x, m.base.y - base.y) > 1e-9)
    drive_base({m.base.x, m.base.y, base.z});
  if (!m.at.empty() && state_.contains_id(m.at)) state_.robot.at = m.at;
  for (Object& o : state_.objects) {
    auto it = m.objects.find(o.id);
    if (it == m.objects.end()) continue;
    o.position = it->second.centre;
    if (it->second.size) o.size = it->second.size;
    if (it->second.held) {
      o.holder = state_.robot.id;
      o.on.reset();
      continue;
    }
    o.holder.reset();
    const Vec3 bottom{o.position.x, o.position.y, o.position.z - detail::size_of(o).z / 2};
    if (const Location* below = geometry().support_below(bottom)) o.on = below->id;
    if (!o.on) o.on = state_.locations.front().id;  // fell below every support: keep a valid map
  }
  for (const auto& [id, open] : m.open)
    if (Location* l = state_.find_location(id)) l->open = open;
  settle();
}

// --- disturbances -------------------------------------------------------------------------------

bool KinematicSimulator::due(const Trigger& t) const {
  switch (t.kind) {
    case TriggerKind::Tick:
      return tick_ >= t.tick;
    case TriggerKind::Start:
      return started_.count(t.action) > 0;
    case TriggerKind::Done:
      return finished_.count(t.action) > 0;
  }
  return false;
}

bool KinematicSimulator::can_apply(const Disturbance& d) const {
  return detail::plan(geometry(), d, seed_).why_not.empty();
}

std::vector<WorldEvent> KinematicSimulator::advance(std::uint64_t tick) {
  tick_ = tick;
  settle();  // the base may have stopped mid-drive: its room's floor spot follows
  std::vector<WorldEvent> events;
  for (Scheduled& s : disturbances_) {
    if (s.applied || !due(s.disturbance.trigger) || !can_apply(s.disturbance)) continue;
    events.push_back(apply(s.disturbance));
    settle();
    s.applied = true;
  }
  return events;
}

WorldEvent KinematicSimulator::apply(const Disturbance& d) {
  const detail::Plan p = detail::plan(geometry(), d, seed_);
  const std::string kind = to_string(d.kind);
  switch (d.kind) {
    case DisturbanceKind::Drop:
      put(*state_.find_object(p.object), p.rest);
      return {kind, p.object + " dropped onto " + *p.rest.on, p.object, *p.rest.on};
    case DisturbanceKind::Move:
      put(*state_.find_object(p.object), p.rest);
      return {kind, "a person moved " + p.object + " to " + *p.rest.on, p.object, *p.rest.on};
    case DisturbanceKind::ObstacleOn: {
      const std::string obstacle = spawn_obstacle(p.rest, p.size);
      return {kind, obstacle + " appeared on " + d.target, obstacle, d.target};
    }
    case DisturbanceKind::Cover: {
      const std::string obstacle = spawn_obstacle(p.rest, p.size);
      return {kind, obstacle + " appeared on top of " + d.target, obstacle, d.target};
    }
    case DisturbanceKind::Block: {
      const std::string obstacle = spawn_obstacle(p.rest, p.size);
      return {kind, obstacle + " appeared in front of " + d.target, obstacle, d.target};
    }
    case DisturbanceKind::Close:
      state_.find_location(d.target)->open = false;
      return {kind, "the door of " + d.target + " closed", "", d.target};
    case DisturbanceKind::Remove:
      std::erase_if(state_.objects, [&](const Object& o) { return o.id == d.target; });
      return {kind, d.target + " vanished from the world", d.target, ""};
  }
  return {kind, "", "", ""};
}

std::string KinematicSimulator::spawn_obstacle(const detail::Rest& rest, const Vec3& size) {
  int n = 1;
  while (state_.contains_id("obstacle_" + std::to_string(n))) ++n;
  const ObstacleLook& look = config_.obstacle;
  Object o;
  o.id = "obstacle_" + std::to_string(n);
  o.name = look.name;
  o.color = look.color;
  o.shape = look.shape;
  o.category = look.category;
  o.position = rest.position;
  o.size = size;
  o.on = rest.on;
  state_.objects.push_back(o);
  return o.id;
}

// Free-space places keep their generated slots up to date; the layout follows the locations.
void KinematicSimulator::settle() {
  const bool changed = config_.make_spots && detail::settle_spots(state_, config_);
  if (changed || !layout_) layout_ = std::make_shared<const detail::Layout>(state_);
}

std::unique_ptr<World> KinematicSimulator::model() const {
  auto copy = std::make_unique<KinematicSimulator>(*this);
  copy->disturbances_.clear();
  return copy;
}

std::vector<std::string> KinematicSimulator::pending_disturbances() const {
  std::vector<std::string> out;
  for (const Scheduled& s : disturbances_) {
    if (s.applied) continue;
    const std::string spec = to_string(s.disturbance);
    if (!due(s.disturbance.trigger)) {
      out.push_back(spec + ": its trigger did not come");
      continue;
    }
    const std::string why = detail::plan(geometry(), s.disturbance, seed_).why_not;
    out.push_back(spec + (why.empty() ? ": due at the next tick" : ": cannot apply: " + why));
  }
  return out;
}

}  // namespace llmbt::world
