#include "lookahead.hpp"

#include <algorithm>
#include <set>
#include <string>

namespace llmbt::update {
namespace {

// Groundings of one predicate beyond this many are not looked at: a bound for huge maps.
constexpr std::size_t kMaxCandidates = 4096;
// The bounds of one run inside a lookahead.
constexpr int kRolloutExpansions = 150;
constexpr std::uint64_t kRolloutTicks = 2000;
// The candidates a check of a conflict's goals looks ahead at (verified_conflict).
constexpr int kCheckRollouts = 16;

// The map's entities a parameter of `type` ranges over, in map order.
std::vector<std::string> entities_of(const atl::Library& library, const std::string& type,
                                     const map::SemanticMap& map) {
  std::vector<std::string> ids;
  const atl::TypeSpec* spec = library.find_type(type);
  if (!spec) return ids;
  for (const auto& o : map.objects)
    if (library.is_of_type(o.id, *spec, map)) ids.push_back(o.id);
  for (const auto& l : map.locations)
    if (library.is_of_type(l.id, *spec, map)) ids.push_back(l.id);
  return ids;
}

// Every grounding of `p` over the map, bounded by kMaxCandidates.
std::vector<atl::Atom> groundings(const atl::Library& library, const atl::Predicate& p,
                                  const map::SemanticMap& map) {
  std::vector<atl::Atom> out{atl::Atom{p.name, {}}};
  for (const atl::Parameter& param : p.params) {
    const std::vector<std::string> ids = entities_of(library, param.type, map);
    std::vector<atl::Atom> longer;
    for (const atl::Atom& partial : out)
      for (const std::string& id : ids) {
        if (longer.size() >= kMaxCandidates) break;
        atl::Atom a = partial;
        a.args.push_back(id);
        longer.push_back(std::move(a));
      }
    out = std::move(longer);
  }
  return out;
}

// Candidates about the goals' objects come first; then those on places that hold other places
// (a table, a layer), where BTs Update chooses the free spot itself, out of the way.
int rank(const atl::Atom& candidate, const std::set<std::string>& goal_args,
         const std::set<std::string>& parents) {
  int named = 0, areas = 0;
  for (const std::string& arg : candidate.args) {
    named += goal_args.count(arg) ? 1 : 0;
    areas += parents.count(arg) ? 1 : 0;
  }
  return named * 2 + (areas > 0 ? 1 : 0);
}

}  // namespace

Bounds rollout_bounds(const Bounds& bounds) {
  Bounds b = bounds;
  b.max_expansions = std::min(bounds.max_expansions, kRolloutExpansions);
  b.max_ticks = std::min(bounds.max_ticks, kRolloutTicks);
  b.max_lookaheads = 0;
  return b;
}

std::vector<atl::Atom> stepping_stones(const atl::Library& library, const map::SemanticMap& map,
                                       const std::vector<atl::Atom>& goals,
                                       const world::World& world) {
  std::set<std::string> goal_args, parents;
  for (const atl::Atom& g : goals) goal_args.insert(g.args.begin(), g.args.end());
  for (const auto& l : map.locations)
    if (l.parent) parents.insert(*l.parent);
  std::vector<std::pair<int, atl::Atom>> ranked;
  for (const atl::Predicate& p : library.predicates) {
    if (!p.stepping_stone) continue;
    for (atl::Atom& a : groundings(library, p, map))
      if (!world.holds(a)) ranked.emplace_back(rank(a, goal_args, parents), std::move(a));
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<atl::Atom> out;
  out.reserve(ranked.size());
  for (auto& [r, a] : ranked) out.push_back(std::move(a));
  return out;
}

namespace {

// A stone reached in a model, and the model as it is after it.
struct Reached {
  std::vector<atl::Atom> stones;
  std::unique_ptr<world::World> model;
};

// The stones one more step from `from` (a model). Of those with which every goal holds, the
// one that takes the fewest ticks in the model goes to `found` (a later rollout is bounded by
// the best so far); those reached without every goal are kept for the next depth.
std::vector<Reached> step(const Reached& from, const Task& task, Bounds rollout, int max_rollouts,
                          Lookahead& found, std::uint64_t& best_ticks) {
  std::vector<Reached> kept;
  for (const atl::Atom& stone :
       stepping_stones(task.library, from.model->observe(), task.goals, *from.model)) {
    if (found.tried >= max_rollouts) break;
    ++found.tried;
    rollout.max_ticks = std::min(rollout.max_ticks, best_ticks);
    Reached next{from.stones, from.model->model()};
    next.stones.push_back(stone);
    const Task first{task.library, {stone}};
    bt::Tree to_stone = initial_tree(task.library, first.goals);
    const Result reached = run(to_stone, *next.model, first, rollout);
    if (reached.verdict != Verdict::Success) continue;
    const std::unique_ptr<world::World> after = next.model->model();
    bt::Tree to_goals = initial_tree(task.library, task.goals);
    const Result goals = run(to_goals, *after, task, rollout);
    if (goals.verdict == Verdict::Success && reached.ticks + goals.ticks < best_ticks) {
      best_ticks = reached.ticks + goals.ticks;
      found.stones = next.stones;
    }
    if (goals.verdict != Verdict::Success) kept.push_back(std::move(next));
  }
  return kept;
}

}  // namespace

Lookahead look_ahead(const world::World& world, const Task& task, const Bounds& bounds) {
  const Bounds rollout = rollout_bounds(bounds);
  Lookahead found;
  std::uint64_t best_ticks = rollout.max_ticks + 1;
  std::vector<Reached> frontier;
  frontier.push_back({{}, world.model()});
  if (!frontier.front().model) return found;
  for (int depth = 0; depth < bounds.stones_in_a_row && !frontier.empty(); ++depth) {
    std::vector<Reached> next;
    for (const Reached& from : frontier) {
      std::vector<Reached> kept =
          step(from, task, rollout, bounds.lookahead_rollouts, found, best_ticks);
      for (Reached& r : kept) next.push_back(std::move(r));
    }
    if (!found.stones.empty()) return found;
    frontier = std::move(next);
  }
  return found;
}

Result in_model(const world::World& world, const atl::Library& library,
                const std::vector<atl::Atom>& goals, const Bounds& bounds) {
  const std::unique_ptr<world::World> model = world.model();
  if (!model) {
    Result none;
    none.verdict = Verdict::Unachievable;
    none.reason = "no model";
    return none;
  }
  const Task task{library, goals};
  bt::Tree tree = initial_tree(library, goals);
  return run(tree, *model, task, bounds);
}

std::vector<std::string> texts_of(const std::vector<atl::Atom>& atoms) {
  std::vector<std::string> out;
  out.reserve(atoms.size());
  for (const auto& a : atoms) out.push_back(a.text());
  return out;
}

std::vector<atl::Atom> verified_conflict(const world::World& world, const Task& task,
                                         const Bounds& bounds, std::vector<atl::Atom> named) {
  Bounds rollout = rollout_bounds(bounds);
  rollout.max_lookaheads = 1;
  rollout.stones_in_a_row = 1;
  rollout.lookahead_rollouts = kCheckRollouts;
  for (const atl::Atom& goal : task.goals) {
    if (std::find(named.begin(), named.end(), goal) != named.end()) continue;
    if (named.empty() || in_model(world, task.library, named, rollout).verdict != Verdict::Success)
      break;
    named.push_back(goal);
  }
  return named;
}

}  // namespace llmbt::update
