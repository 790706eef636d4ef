#include "llmbt/world/disturbance.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <optional>
#include <stdexcept>

#include "geometry.hpp"
#include "llmbt/atl/grounding.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/free_space.hpp"
#include "llmbt/world/simulator.hpp"

namespace llmbt::world {
namespace {

struct KindInfo {
  DisturbanceKind kind;
  std::string_view name;
  std::string_view target;  // what TARGET names, for messages; empty: no target needed
};

constexpr std::array<KindInfo, 7> kKinds{{
    {DisturbanceKind::Drop, "drop", ""},
    {DisturbanceKind::ObstacleOn, "obstacle_on", "PLACE"},
    {DisturbanceKind::Cover, "cover", "OBJECT"},
    {DisturbanceKind::Block, "block", "OBJECT"},
    {DisturbanceKind::Close, "close", "CONTAINER"},
    {DisturbanceKind::Move, "move", "OBJECT"},
    {DisturbanceKind::Remove, "remove", "OBJECT"},
}};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_action_name(std::string_view s) {
  return !s.empty() && std::isalpha(static_cast<unsigned char>(s[0])) &&
         std::all_of(s.begin(), s.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
         });
}

std::string known_kinds() {
  std::string out;
  for (const KindInfo& k : kKinds) out += (out.empty() ? "" : ", ") + std::string(k.name);
  return out;
}

class ItemParser {
 public:
  ItemParser(std::string_view item, const std::string& source) : item_(item), source_(source) {}

  Disturbance parse() const {
    const std::size_t at = item_.find('@');
    if (at == std::string_view::npos) fail("missing '@TRIGGER' (e.g. @tick:5, @start:Place)");
    if (item_.find('@', at + 1) != std::string_view::npos) fail("more than one '@'");
    Disturbance d;
    d.trigger = trigger(trim(item_.substr(at + 1)));
    std::string_view what = trim(item_.substr(0, at));
    const std::size_t colon = what.find(':');
    const KindInfo& k = kind(trim(what.substr(0, colon)));
    d.kind = k.kind;
    if (colon == std::string_view::npos) {
      if (!k.target.empty()) fail(usage(k) + " needs a target");
      return d;
    }
    std::string_view target = trim(what.substr(colon + 1));
    if (const std::size_t arrow = target.find('>'); arrow != std::string_view::npos) {
      if (k.kind != DisturbanceKind::Move) fail("only move takes '>PLACE'");
      d.destination = id(trim(target.substr(arrow + 1)), "PLACE");
      target = trim(target.substr(0, arrow));
    }
    d.target = id(target, k.target.empty() ? "OBJECT" : k.target);
    return d;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(source_, 0, "'" + std::string(item_) + "': " + why);
  }

  static std::string usage(const KindInfo& k) {
    return std::string(k.name) + ":" + std::string(k.target);
  }

  const KindInfo& kind(std::string_view name) const {
    for (const KindInfo& k : kKinds)
      if (k.name == name) return k;
    fail("unknown kind '" + std::string(name) + "' (known: " + known_kinds() + ")");
  }

  std::string id(std::string_view text, std::string_view what) const {
    if (text.empty()) fail("missing " + std::string(what));
    if (!map::is_valid_id(text))
      fail(std::string(what) + " '" + std::string(text) + "' is not an id");
    return std::string(text);
  }

  Trigger trigger(std::string_view text) const {
    const std::size_t colon = text.find(':');
    const std::string_view name = text.substr(0, colon);
    const std::string_view value =
        colon == std::string_view::npos ? std::string_view() : trim(text.substr(colon + 1));
    const std::string bad =
        "bad trigger '" + std::string(text) + "': expected tick:N, start:ACTION or done:ACTION";
    if (name == "tick") {
      Trigger t{TriggerKind::Tick, 0, ""};
      auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), t.tick);
      if (value.empty() || ec != std::errc() || end != value.data() + value.size()) fail(bad);
      return t;
    }
    if ((name == "start" || name == "done") && is_action_name(value))
      return {name == "start" ? TriggerKind::Start : TriggerKind::Done, 0, std::string(value)};
    fail(bad);
  }

  std::string_view item_;
  const std::string& source_;
};

std::string to_string(const Trigger& t) {
  switch (t.kind) {
    case TriggerKind::Tick:
      return "tick:" + std::to_string(t.tick);
    case TriggerKind::Start:
      return "start:" + t.action;
    case TriggerKind::Done:
      return "done:" + t.action;
  }
  return {};
}

// --- random_disturbance -------------------------------------------------------------------------

Disturbance make(DisturbanceKind kind, std::string target, Trigger trigger) {
  return {kind, std::move(target), "", std::move(trigger)};
}

const Trigger kFirstTick{TriggerKind::Tick, 1, ""};

// True when the goal holds already, or when the simulator cannot evaluate it.
bool satisfied(const KinematicSimulator& sim, const atl::Atom& goal) {
  try {
    return sim.holds(goal);
  } catch (const std::invalid_argument&) {
    return true;
  }
}

// The first (cheapest) action of the ATL that achieves `condition` in the world as it is.
std::optional<atl::GroundedAction> first_achiever(const atl::Library& library,
                                                  const KinematicSimulator& sim,
                                                  const map::SemanticMap& m,
                                                  const atl::Atom& condition) {
  const atl::WorldView view{m, [&](const atl::Atom& a) { return satisfied(sim, a); }, {}, {}, {}};
  atl::Achievers found = atl::achievers(library, condition, view);
  if (found.actions.empty()) return std::nullopt;
  return found.actions.front();
}

// A predicate that says what the robot carries: about the robot, over an object, and used up
// by an action that needs it (Holding: Place needs it and ends it).
bool is_carried(const atl::Library& library, const atl::Atom& atom, const map::SemanticMap& m) {
  const atl::Predicate* p = library.find_predicate(atom.name);
  if (!p || !p->about_robot || atom.args.empty() || !m.find_object(atom.args[0])) return false;
  return std::any_of(library.actions.begin(), library.actions.end(), [&](const auto& t) {
    auto named = [&](const atl::Term& term) { return term.name == atom.name; };
    return std::any_of(t.pre.begin(), t.pre.end(), named) &&
           std::any_of(t.del.begin(), t.del.end(), named);
  });
}

// How the ATL reaches a goal, read from its actions: when the goal needs an object carried, the
// skill that takes it and the one that sets it down (none when holding it is the goal).
struct Route {
  std::string object;            // the object carried; empty: none
  std::string take;              // Pick, in the shipped ATLs
  std::string set_down;          // Place or PlaceIn; empty when the goal is holding the object
  std::vector<atl::Atom> needs;  // the preconditions of the actions on the way
};

std::optional<Route> route_of(const atl::Library& library, const KinematicSimulator& sim,
                              const map::SemanticMap& m, const atl::Atom& goal) {
  const auto reach = first_achiever(library, sim, m, goal);
  if (!reach) return std::nullopt;
  if (is_carried(library, goal, m))
    return Route{goal.args[0], reach->source->skill, "", reach->pre};
  Route r{"", "", "", reach->pre};
  for (const atl::Atom& pre : reach->pre) {
    if (!is_carried(library, pre, m)) continue;
    const auto take = first_achiever(library, sim, m, pre);
    if (!take) break;
    r = {pre.args[0], take->source->skill, reach->source->skill, reach->pre};
    r.needs.insert(r.needs.end(), take->pre.begin(), take->pre.end());
    break;
  }
  return r;
}

// The disturbances of the object the robot carries for goal i (none when it carries none).
std::vector<Disturbance> object_disturbances(const KinematicSimulator& sim,
                                             const std::vector<atl::Atom>& goals, std::size_t i,
                                             const Route& route) {
  const map::SemanticMap m = sim.observe();
  std::vector<Disturbance> out;
  if (route.object.empty()) return out;
  for (DisturbanceKind kind : {DisturbanceKind::Cover, DisturbanceKind::Block}) {
    Disturbance d = make(kind, route.object, kFirstTick);
    if (sim.can_apply(d)) out.push_back(d);
  }
  if (route.set_down.empty()) return out;
  out.push_back(make(DisturbanceKind::Drop, route.object, {TriggerKind::Start, 0, route.set_down}));
  // An obstacle lands where the object is to go: on the slot, or on the free generated slot of
  // a place without slots.
  for (const std::string& arg : goals[i].args) {
    const map::Location* place = m.find_location(arg);
    if (place && (place->kind == map::LocationKind::Slot || map::is_free_space(m, *place)))
      out.push_back(
          make(DisturbanceKind::ObstacleOn, place->id, {TriggerKind::Done, 0, route.take}));
  }
  // After the last goal is reached the run is over: a move needs a later goal still to do.
  const bool later_work =
      std::any_of(goals.begin() + static_cast<std::ptrdiff_t>(i) + 1, goals.end(),
                  [&](const atl::Atom& g) { return !satisfied(sim, g); });
  if (later_work)
    out.push_back(
        make(DisturbanceKind::Move, route.object, {TriggerKind::Done, 0, route.set_down}));
  return out;
}

// The skill that opens container `c` again once closed: the achiever of the first of the
// route's preconditions that closing `c` makes false. None when the ATL has none (a fixed arm's).
std::optional<std::string> reopening_skill(const atl::Library& library, const map::SemanticMap& m,
                                           const map::Location& c, const Route& route) {
  auto with_door = [&](bool open) {
    map::SemanticMap changed = m;
    changed.find_location(c.id)->open = open;
    return KinematicSimulator(changed);
  };
  const KinematicSimulator opened = with_door(true), closed = with_door(false);
  const map::SemanticMap closed_map = closed.observe();
  for (const atl::Atom& need : route.needs)
    if (satisfied(opened, need) && !satisfied(closed, need))
      if (const auto open = first_achiever(library, closed, closed_map, need))
        return open->source->skill;
  return std::nullopt;
}

// Closing a container that encloses something the goal names, when the ATL can open it again.
std::vector<Disturbance> door_disturbances(const atl::Library& library,
                                           const KinematicSimulator& sim, const atl::Atom& goal,
                                           const Route& route) {
  const map::SemanticMap m = sim.observe();
  std::vector<Disturbance> out;
  for (const std::string& x : goal.args) {
    for (const map::Location& c : m.locations) {
      if (c.kind != map::LocationKind::Container || !sim.holds({"Within", {x, c.id}})) continue;
      const auto reopen = reopening_skill(library, m, c, route);
      if (!reopen) continue;
      const bool closed = c.open == false;
      out.push_back(make(DisturbanceKind::Close, c.id,
                         closed ? Trigger{TriggerKind::Done, 0, *reopen} : kFirstTick));
    }
  }
  return out;
}

}  // namespace

// --- what each kind does to a state -------------------------------------------------------------

namespace detail {
namespace {

std::string missing(std::string_view id) { return std::string(id) + " is not in the world"; }

Plan cannot(std::string why) { return {std::move(why), {}, {}, {}}; }

// A person takes o to another piece of furniture when one has room: a slot whose nesting shares
// nothing but the room with o's support.
bool shares_furniture(const Geometry& g, const Location& slot, const Object& o) {
  const Location* support = o.on ? g.location(*o.on) : nullptr;
  if (!support) return false;
  for (const Location* a = &slot; a && a->kind != map::LocationKind::Room;
       a = a->parent ? g.location(*a->parent) : nullptr)
    if (g.nested_in(*support, *a)) return true;
  return false;
}

// The free slots a person could move o to: open, within reach of a fixed arm, elsewhere first.
std::vector<Spot> move_choices(const Geometry& g, const Object& o) {
  std::vector<Spot> elsewhere, beside;
  for (const Location& l : g.map().locations) {
    if (l.kind != map::LocationKind::Slot || !g.open(l.id)) continue;
    if (!g.mobile() && !g.near(l.id)) continue;
    if (auto s = g.free_spot(l)) (shares_furniture(g, l, o) ? beside : elsewhere).push_back(*s);
  }
  return elsewhere.empty() ? beside : elsewhere;
}

Plan plan_drop(const Geometry& g, const Disturbance& d) {
  const auto held = g.map().held_objects();
  const Object* o = d.target.empty() ? (held.empty() ? nullptr : held.front()) : g.object(d.target);
  if (!o) return cannot(d.target.empty() ? "nothing is held" : missing(d.target));
  if (!o->holder) return cannot(o->id + " is not held");
  auto rest = g.landing(*o);
  if (!rest) return cannot("there is nowhere for " + o->id + " to land");
  return {"", o->id, *rest, {}};
}

Plan plan_obstacle_on(const Geometry& g, const Disturbance& d) {
  const Location* p = g.location(d.target);
  if (!p) return cannot(d.target + " is not a location in the world");
  auto spot = g.free_spot(*p);
  if (!spot) return cannot(p->id + " has no free spot");
  const Vec3& size = g.config().obstacle.size;
  return {"", "", g.rest_on(size, *spot), size};
}

Plan plan_cover(const Geometry& g, const Disturbance& d) {
  const Object* o = g.object(d.target);
  if (!o) return cannot(missing(d.target));
  if (o->holder) return cannot(o->id + " is held");
  for (const Object& b : g.map().objects)
    if (g.on_top(b, *o)) return cannot(b.id + " already stands on top of " + o->id);
  const double top = o->position.z + size_of(*o).z / 2;
  const Vec3& size = g.config().obstacle.size;
  return {"", "", {{o->position.x, o->position.y, top + size.z / 2}, o->on}, size};
}

Plan plan_block(const Geometry& g, const Disturbance& d) {
  const Object* o = g.object(d.target);
  if (!o) return cannot(missing(d.target));
  if (o->holder) return cannot(o->id + " is held");
  // At least as tall as the object, so that it hides it.
  const ObstacleLook& look = g.config().obstacle;
  const Vec3 size{look.size.x, look.size.y, std::max(look.size.z, size_of(*o).z)};
  auto rest = g.in_front_of(*o, size, look.gap);
  if (!rest) return cannot("there is no room in front of " + o->id);
  return {"", "", *rest, size};
}

Plan plan_close(const Geometry& g, const Disturbance& d) {
  const Location* c = g.location(d.target);
  if (!c || c->kind != map::LocationKind::Container)
    return cannot(d.target + " is not a container in the world");
  if (c->open == false) return cannot(c->id + " is already closed");
  return {};
}

Plan plan_move(const Geometry& g, const Disturbance& d, std::uint64_t seed) {
  const Object* o = g.object(d.target);
  if (!o) return cannot(missing(d.target));
  if (o->holder) return cannot(o->id + " is held");
  const Vec3 size = size_of(*o);
  if (d.destination.empty()) {
    const auto choices = move_choices(g, *o);
    if (choices.empty()) return cannot("there is no free slot to move " + o->id + " to");
    const auto& spot = choices[seeded_hash(seed, to_string(d)) % choices.size()];
    return {"", o->id, g.rest_on(size, spot), {}};
  }
  const Location* p = g.location(d.destination);
  if (!p) return cannot(d.destination + " is not a location in the world");
  if (!g.open(p->id)) return cannot(p->id + " is closed");
  auto spot = g.free_spot(*p);
  if (!spot) return cannot(p->id + " has no free spot");
  return {"", o->id, g.rest_on(size, *spot), {}};
}

Plan plan_remove(const Geometry& g, const Disturbance& d) {
  return g.object(d.target) ? Plan{"", d.target, {}, {}} : cannot(missing(d.target));
}

}  // namespace

Plan plan(const Geometry& g, const Disturbance& d, std::uint64_t seed) {
  switch (d.kind) {
    case DisturbanceKind::Drop:
      return plan_drop(g, d);
    case DisturbanceKind::ObstacleOn:
      return plan_obstacle_on(g, d);
    case DisturbanceKind::Cover:
      return plan_cover(g, d);
    case DisturbanceKind::Block:
      return plan_block(g, d);
    case DisturbanceKind::Close:
      return plan_close(g, d);
    case DisturbanceKind::Move:
      return plan_move(g, d, seed);
    case DisturbanceKind::Remove:
      return plan_remove(g, d);
  }
  return cannot("unknown disturbance");
}

}  // namespace detail

std::string to_string(DisturbanceKind kind) {
  for (const KindInfo& k : kKinds)
    if (k.kind == kind) return std::string(k.name);
  return "unknown";
}

std::string to_string(const Disturbance& d) {
  std::string out = to_string(d.kind);
  if (!d.target.empty()) out += ":" + d.target;
  if (!d.destination.empty()) out += ">" + d.destination;
  return out + "@" + to_string(d.trigger);
}

std::vector<Disturbance> parse_disturbances(std::string_view spec, const std::string& source) {
  std::vector<Disturbance> out;
  std::size_t start = 0;
  while (start <= spec.size()) {
    std::size_t end = spec.find(',', start);
    if (end == std::string_view::npos) end = spec.size();
    const std::string_view item = trim(spec.substr(start, end - start));
    if (item.empty())
      throw InputError(source, 0, "an empty disturbance in '" + std::string(spec) + "'");
    out.push_back(ItemParser(item, source).parse());
    start = end + 1;
  }
  return out;
}

Disturbance random_disturbance(const map::SemanticMap& map, const atl::Library& library,
                               const std::vector<atl::Atom>& goals, std::uint64_t seed,
                               const std::vector<DisturbanceKind>& kinds) {
  const KinematicSimulator sim(map);
  std::vector<Disturbance> choices;
  auto offer = [&](const std::vector<Disturbance>& ds) {
    for (const Disturbance& d : ds)
      if (std::find(choices.begin(), choices.end(), d) == choices.end()) choices.push_back(d);
  };
  for (std::size_t i = 0; i < goals.size(); ++i) {
    if (satisfied(sim, goals[i])) continue;
    const auto route = route_of(library, sim, map, goals[i]);
    if (!route) continue;
    offer(object_disturbances(sim, goals, i, *route));
    offer(door_disturbances(library, sim, goals[i], *route));
  }
  if (choices.empty()) return make(DisturbanceKind::Drop, "", kFirstTick);
  std::vector<Disturbance> wanted;
  for (const Disturbance& d : choices)
    if (std::find(kinds.begin(), kinds.end(), d.kind) != kinds.end()) wanted.push_back(d);
  const std::vector<Disturbance>& from = wanted.empty() ? choices : wanted;
  return from[detail::seeded_hash(seed, "random_disturbance") % from.size()];
}

}  // namespace llmbt::world
