// candidate_actions and state_key (llmbt/plan/plan.hpp): which groundings of the ATL's
// templates the planner tries in a state, and when two states are the same.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "llmbt/plan/plan.hpp"

namespace llmbt::plan {
namespace {

// A `where` or `pre` term of a template with its arguments as indices into the template's
// parameters.
struct IndexedTerm {
  const atl::Term* term;
  std::vector<std::size_t> args;
};

// The terms of a template grouped by when they can be checked: checks[k] holds the terms whose
// arguments are all among the first k parameters and include parameter k - 1 (checks[0]: the
// terms without arguments), so that a term is checked as soon as its arguments are bound.
std::vector<std::vector<IndexedTerm>> check_order(const atl::ActionTemplate& t) {
  std::vector<std::vector<IndexedTerm>> checks(t.params.size() + 1);
  for (const auto* terms : {&t.where, &t.pre}) {
    for (const atl::Term& term : *terms) {
      IndexedTerm indexed{&term, {}};
      std::size_t last = 0;
      for (const std::string& arg : term.args) {
        auto p = std::find_if(t.params.begin(), t.params.end(),
                              [&](const atl::Parameter& q) { return q.name == arg; });
        indexed.args.push_back(static_cast<std::size_t>(p - t.params.begin()));
        last = std::max(last, indexed.args.back() + 1);
      }
      checks[last].push_back(std::move(indexed));
    }
  }
  return checks;
}

// Grounds every template against one state.
class Grounder {
 public:
  Grounder(const atl::Library& library, const world::World& world)
      : library_(library), world_(world), state_(world.observe()) {}

  std::vector<atl::Atom> all() {
    std::vector<atl::Atom> out;
    for (const atl::ActionTemplate& t : library_.actions) {
      const auto checks = check_order(t);
      std::vector<std::string> args(t.params.size());
      if (all_hold(checks[0], args)) bind(t, checks, 0, args, out);
    }
    return out;
  }

 private:
  // Binds parameter k and the ones after it, depth first, keeping the groundings whose terms
  // all hold.
  void bind(const atl::ActionTemplate& t, const std::vector<std::vector<IndexedTerm>>& checks,
            std::size_t k, std::vector<std::string>& args, std::vector<atl::Atom>& out) {
    if (k == t.params.size()) {
      out.push_back({t.name, args});
      return;
    }
    for (const std::string& candidate : entities(t.params[k].type)) {
      args[k] = candidate;
      if (all_hold(checks[k + 1], args)) bind(t, checks, k + 1, args, out);
    }
  }

  bool all_hold(const std::vector<IndexedTerm>& terms, const std::vector<std::string>& args) {
    return std::all_of(terms.begin(), terms.end(), [&](const IndexedTerm& t) {
      // One condition object, refilled: this runs for every partial grounding. (Remembering
      // answers costs more than asking the simulator again.)
      condition_.name = t.term->name;
      condition_.args.clear();
      for (std::size_t i : t.args) condition_.args.push_back(args[i]);
      return world_.holds(condition_);
    });
  }

  // The ids a parameter of `type` ranges over: the objects, then the locations of its kinds,
  // in map order.
  const std::vector<std::string>& entities(const std::string& type) {
    auto cached = entities_.find(type);
    if (cached != entities_.end()) return cached->second;
    const atl::TypeSpec& spec = *library_.find_type(type);
    std::vector<std::string> ids;
    if (spec.objects)
      for (const map::Object& o : state_.objects) ids.push_back(o.id);
    for (const map::Location& l : state_.locations)
      if (std::find(spec.locations.begin(), spec.locations.end(), l.kind) != spec.locations.end())
        ids.push_back(l.id);
    return entities_.emplace(type, std::move(ids)).first->second;
  }

  const atl::Library& library_;
  const world::World& world_;
  const map::SemanticMap state_;
  atl::Atom condition_;
  std::map<std::string, std::vector<std::string>> entities_;
};

// Appends " x,y,z" in whole millimetres.
void append_millimetres(std::string& key, const map::Vec3& v) {
  char text[64];
  char* end = text;
  for (double metres : {v.x, v.y, v.z}) {
    *end = end == text ? ' ' : ',';
    ++end;
    end = std::to_chars(end, text + sizeof text, std::lround(metres * 1000)).ptr;
  }
  key.append(text, end);
}

// Where an object is, for the key. A held object is only "held": no condition or skill reads
// where it is in the gripper (only a drop would, and the planner's world has no disturbance),
// and its position tells where it was picked from, which would split one state into many. A
// generated slot is named by its place, since the world numbers them in the order it made them.
void append_placement(std::string& key, const map::SemanticMap& m, const map::Object& o) {
  if (o.holder) {
    key += " held";
    return;
  }
  const map::Location* l = o.on ? m.find_location(*o.on) : nullptr;
  key += " on ";
  key += !l ? "-" : l->generated && l->parent ? *l->parent : l->id;
  append_millimetres(key, o.position);
}

}  // namespace

std::vector<atl::Atom> candidate_actions(const atl::Library& library, const world::World& world) {
  return Grounder(library, world).all();
}

std::string state_key(const map::SemanticMap& m) {
  std::string key = "robot";
  append_millimetres(key, m.robot.position);
  // Near(room) reads `at` only for a room without a size; otherwise no condition or skill
  // does, and keying on it would split one state into one per location driven to.
  const bool at_matters = std::any_of(m.locations.begin(), m.locations.end(), [](auto& l) {
    return l.kind == map::LocationKind::Room && !l.size;
  });
  if (at_matters && m.robot.at) key += " at " + *m.robot.at;
  for (const map::Location& l : m.locations)
    if (l.kind == map::LocationKind::Container)
      key += "; " + l.id + (l.open.value_or(true) ? " open" : " closed");
  std::vector<const map::Object*> objects;
  for (const map::Object& o : m.objects) objects.push_back(&o);
  std::sort(objects.begin(), objects.end(), [](auto* a, auto* b) { return a->id < b->id; });
  for (const map::Object* o : objects) {
    key += "; " + o->id;
    append_placement(key, m, *o);
  }
  return key;
}

}  // namespace llmbt::plan
