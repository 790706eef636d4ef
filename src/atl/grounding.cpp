#include "llmbt/atl/grounding.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

namespace llmbt::atl {
namespace {

using Binding = std::map<std::string, std::string>;  // parameter -> entity id

// A search over candidate entities is bounded: beyond this many condition checks a template
// is rejected rather than slowing the tick loop down on a huge map.
constexpr int kMaxChecks = 200000;

// Above every penalty a WorldView gives: undoing what the tree relies on is worse than using a
// place a goal names.
constexpr int kUndoesKept = 1000;
constexpr int kUndoesForAWhile = 500;

std::optional<map::Vec3> position_of(const map::SemanticMap& m, const std::string& id) {
  if (const auto* o = m.find_object(id)) return o->position;
  if (const auto* l = m.find_location(id)) return l->position;
  return std::nullopt;
}

double distance(const map::Vec3& a, const map::Vec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
}

std::string term_text(const Term& t) {
  std::string out = t.name + "(";
  for (std::size_t i = 0; i < t.args.size(); ++i) out += (i ? ", " : "") + t.args[i];
  return out + ")";
}

Atom substitute(const Term& term, const Binding& binding) {
  Atom atom{term.name, {}};
  for (const auto& arg : term.args) atom.args.push_back(binding.at(arg));
  return atom;
}

class Grounder {
 public:
  Grounder(const Library& lib, const ActionTemplate& action, const WorldView& world)
      : lib_(lib), action_(action), world_(world) {}

  // Binds the free parameters in order by depth-first search; every `where` term is checked
  // as soon as all its parameters are bound.
  bool complete(Binding& binding, std::string& why) {
    for (const Parameter& p : action_.params) {
      const bool chosen =
          std::any_of(action_.where.begin(), action_.where.end(), [&](const Term& t) {
            return std::find(t.args.begin(), t.args.end(), p.name) != t.args.end();
          });
      if (!binding.count(p.name) && !chosen) {
        why = "nothing binds its " + p.name + " (neither the condition nor a where term)";
        return false;
      }
    }
    for (const Term& t : action_.where)
      if (bound(t, binding) && !world_.holds(substitute(t, binding))) {
        why = "where " + substitute(t, binding).text() + " does not hold";
        return false;
      }
    return search(binding, why);
  }

 private:
  bool bound(const Term& t, const Binding& b) const {
    return std::all_of(t.args.begin(), t.args.end(), [&](const auto& a) { return b.count(a); });
  }

  bool search(Binding& binding, std::string& why) {
    auto next = std::find_if(action_.params.begin(), action_.params.end(),
                             [&](const Parameter& p) { return !binding.count(p.name); });
    if (next == action_.params.end()) return true;
    const std::vector<std::string> candidates = ordered_candidates(*next, binding);
    Misses misses;
    for (const std::string& id : candidates) {
      binding[next->name] = id;
      if (where_holds_for(next->name, binding, misses) && search(binding, why)) return true;
      if (checks_ > kMaxChecks) break;
    }
    binding.erase(next->name);
    why = "no " + next->type + " for " + next->name + " satisfies its where conditions" +
          misses.text();
    return false;
  }

  // The candidates that passed every where term but one. The term that stopped the fewest of
  // them is the telling one: "(Clear(place) fails for desk_spot_1 and desk_spot_2)" says that
  // the desk is full, where the spots elsewhere that are not within it say nothing.
  struct Misses {
    std::map<std::string, std::vector<std::string>> by_term;  // term text -> candidate ids
    std::string text() const {
      if (by_term.empty()) return "";
      const auto& [term, ids] = *std::min_element(
          by_term.begin(), by_term.end(),
          [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
      std::string list;
      for (std::size_t i = 0; i < ids.size() && i < 4; ++i)
        list += (i == 0 ? "" : i + 1 == ids.size() ? " and " : ", ") + ids[i];
      if (ids.size() > 4) list += " and " + std::to_string(ids.size() - 4) + " more";
      return " (" + term + " fails for " + list + ")";
    }
  };

  bool where_holds_for(const std::string& param, const Binding& binding, Misses& misses) {
    std::optional<std::string> failed;
    for (const Term& t : action_.where) {
      if (std::find(t.args.begin(), t.args.end(), param) == t.args.end() || !bound(t, binding))
        continue;
      ++checks_;
      if (world_.holds(substitute(t, binding))) continue;
      if (failed) return false;  // two terms fail: not a near miss
      failed = term_text(t);
    }
    if (failed) misses.by_term[*failed].push_back(binding.at(param));
    return !failed;
  }

  // Entities of the parameter's type, in the order of the key of each (docs/atl.md): the least
  // started action first, then one whose `del` undoes no kept condition, lowest penalty, fewest
  // `prefer` terms left false, nearest to the first bound argument of the action (in parameter
  // order), then map order. Keys are computed once per entity while walking the map: lookups
  // by id are linear in the map's size.
  std::vector<std::string> ordered_candidates(const Parameter& param, const Binding& binding) {
    const TypeSpec& type = *lib_.find_type(param.type);
    const map::SemanticMap& m = world_.map;
    std::optional<map::Vec3> anchor;
    for (const Parameter& p : action_.params)
      if (binding.count(p.name) && (anchor = position_of(m, binding.at(p.name)))) break;

    struct Candidate {
      int started;  // how often the action it completes has started (0 when it completes none)
      int penalty;
      int unmet;  // prefer terms it leaves false
      double distance;
      std::string id;
    };
    std::vector<Candidate> candidates;
    Binding with = binding;  // `binding` and the candidate for `param`
    auto add = [&](const std::string& id, const map::Vec3& position) {
      with[param.name] = id;
      const auto penalty = world_.penalty.find(id);
      candidates.push_back(
          {times_started(with),
           std::max(undo_cost(param.name, with),
                    penalty == world_.penalty.end() ? 0 : penalty->second),
           unmet_preferences(param.name, with),
           anchor ? (world_.far_first ? -1 : 1) * distance(*anchor, position) : 0.0, id});
    };
    if (type.objects)
      for (const auto& o : m.objects) add(o.id, o.position);
    for (const auto& l : m.locations)
      if (std::find(type.locations.begin(), type.locations.end(), l.kind) != type.locations.end())
        add(l.id, l.position);
    std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
      return std::tuple{a.started, a.penalty, a.unmet, a.distance} <
             std::tuple{b.started, b.penalty, b.unmet, b.distance};
    });
    std::vector<std::string> ids;
    ids.reserve(candidates.size());
    for (auto& c : candidates) ids.push_back(std::move(c.id));
    return ids;
  }

  // The terms that the latest choice, of `param`, completes in `with`.
  auto completed_by(const std::string& param, const Binding& with) const {
    return [this, &param, &with](const Term& t) {
      return std::find(t.args.begin(), t.args.end(), param) != t.args.end() && bound(t, with);
    };
  }

  // How often the action `with` binds wholly has started; 0 while a parameter is still free.
  int times_started(const Binding& with) const {
    if (world_.started.empty() || with.size() < action_.params.size()) return 0;
    Atom action{action_.name, {}};
    for (const Parameter& p : action_.params) action.args.push_back(with.at(p.name));
    const auto it = world_.started.find(action);
    return it == world_.started.end() ? 0 : it->second;
  }

  // What it costs the tree that choosing `param` completes `del` terms naming kept conditions:
  // 0 for none, kUndoesForAWhile when each is a held goal and the action moves an object a goal
  // is about (it will be moved again), kUndoesKept otherwise.
  int undo_cost(const std::string& param, const Binding& with) const {
    const auto completed = completed_by(param, with);
    auto moves_goal_object = [&] {
      return std::any_of(with.begin(), with.end(), [&](const auto& bound) {
        return world_.goal_objects.count(bound.second) != 0;
      });
    };
    int cost = 0;
    for (const Term& t : action_.del) {
      if (!completed(t)) continue;
      const Atom undone = substitute(t, with);
      if (!world_.keep.count(undone)) continue;
      if (!world_.held_goals.count(undone) || !moves_goal_object()) return kUndoesKept;
      cost = kUndoesForAWhile;
    }
    return cost;
  }

  // The `prefer` terms that choosing `param` completes and that do not hold.
  int unmet_preferences(const std::string& param, const Binding& with) {
    const auto completed = completed_by(param, with);
    int unmet = 0;
    for (const Term& t : action_.prefer) {
      if (!completed(t)) continue;
      ++checks_;
      if (!world_.holds(substitute(t, with))) ++unmet;
    }
    return unmet;
  }

  const Library& lib_;
  const ActionTemplate& action_;
  const WorldView& world_;
  int checks_ = 0;
};

// Binds the parameters of `post` to the condition's arguments, or says why it cannot.
std::optional<Binding> bind_post(const Library& lib, const ActionTemplate& action, const Term& post,
                                 const Atom& condition, const WorldView& world, std::string& why) {
  Binding binding;
  for (std::size_t i = 0; i < post.args.size(); ++i) {
    const std::string& param = post.args[i];
    const std::string& value = condition.args[i];
    if (binding.count(param) && binding[param] != value) {
      why = "its post " + post.name + " repeats " + param;
      return std::nullopt;
    }
    const auto* p = &*std::find_if(action.params.begin(), action.params.end(),
                                   [&](const Parameter& q) { return q.name == param; });
    if (!world.map.contains_id(value)) {
      why = value + " is not in the world";
      return std::nullopt;
    }
    if (!lib.is_of_type(value, *lib.find_type(p->type), world.map)) {
      why = value + " is not a " + p->type;
      return std::nullopt;
    }
    binding[param] = value;
  }
  return binding;
}

// The held goal a grounded action's `del` makes false, if any.
std::optional<Atom> undone_goal(const GroundedAction& grounded, const WorldView& world) {
  for (const Term& t : grounded.source->del)
    if (Atom undone = grounded.source->ground(t, grounded.action); world.held_goals.count(undone))
      return undone;
  return std::nullopt;
}

// An alternative that would undo a held goal is left out while another is left: in a Fallback
// it would run as soon as its preconditions hold, before the others are expanded.
void drop_undoing(Achievers& found, const WorldView& world) {
  if (world.held_goals.empty()) return;
  std::vector<std::string> dropped;
  std::vector<Atom> spared;
  std::vector<GroundedAction> others;
  for (const GroundedAction& a : found.actions) {
    if (const auto undone = undone_goal(a, world)) {
      dropped.push_back(a.action.text() + " would undo " + undone->text());
      spared.push_back(*undone);
    } else {
      others.push_back(a);
    }
  }
  if (others.empty() || dropped.empty()) return;
  found.actions = std::move(others);
  found.rejected.insert(found.rejected.end(), dropped.begin(), dropped.end());
  found.spared = std::move(spared);
}

}  // namespace

Achievers achievers(const Library& library, const Atom& condition, const WorldView& world) {
  Achievers result;
  for (const ActionTemplate& action : library.actions) {
    for (const Term& post : action.post) {
      if (post.name != condition.name || post.args.size() != condition.args.size()) continue;
      std::string why;
      std::optional<Binding> binding = bind_post(library, action, post, condition, world, why);
      if (binding && Grounder(library, action, world).complete(*binding, why)) {
        GroundedAction grounded{&action, {action.name, {}}, {}, action.cost};
        for (const Parameter& p : action.params)
          grounded.action.args.push_back(binding->at(p.name));
        for (const Term& t : action.pre) grounded.pre.push_back(substitute(t, *binding));
        result.actions.push_back(std::move(grounded));
        break;  // one grounding per template
      }
      result.rejected.push_back(action.name + ": " + why);
    }
  }
  std::stable_sort(result.actions.begin(), result.actions.end(),
                   [](const auto& a, const auto& b) { return a.cost < b.cost; });
  drop_undoing(result, world);
  return result;
}

}  // namespace llmbt::atl
