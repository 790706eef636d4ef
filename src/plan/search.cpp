// plan::search (llmbt/plan/plan.hpp): breadth-first over the states of a kinematic world, the
// successors made by running each candidate action's skill on a copy of the world.
#include <algorithm>
#include <chrono>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_set>

#include "llmbt/plan/plan.hpp"

namespace llmbt::plan {
namespace {

using Clock = std::chrono::steady_clock;
using world::KinematicSimulator;

constexpr std::size_t kNoParent = std::numeric_limits<std::size_t>::max();

// How a state was first reached: the state it came from and the action taken there.
struct Step {
  std::size_t parent;
  atl::Atom action;
};

// A state still to expand. KinematicSimulator has no move constructor, so it lives on the heap.
struct Open {
  std::size_t step;
  std::size_t depth;
  std::unique_ptr<KinematicSimulator> world;
};

bool satisfies(const world::World& w, const std::vector<atl::Atom>& goals) {
  return std::all_of(goals.begin(), goals.end(), [&](const atl::Atom& g) { return w.holds(g); });
}

// What the world is asked to run for `action`: its template's skill with its arguments.
atl::Atom skill_of(const atl::Library& library, const atl::Atom& action) {
  return {library.find_action(action.name)->skill, action.args};
}

// The world after `action` ran to Success on a copy of `from`; nullptr when its skill failed
// (the action is not applicable there) or ran longer than `max_ticks`.
std::unique_ptr<KinematicSimulator> successor(const atl::Library& library,
                                              const KinematicSimulator& from,
                                              const atl::Atom& action, int max_ticks) {
  const atl::Atom skill = skill_of(library, action);
  auto next = std::make_unique<KinematicSimulator>(from);
  bt::Status status = next->start(skill);
  for (int tick = 1; status == bt::Status::Running && tick < max_ticks; ++tick)
    status = next->resume(skill);
  return status == bt::Status::Success ? std::move(next) : nullptr;
}

class Search {
 public:
  Search(const atl::Library& library, const std::vector<atl::Atom>& goals, const Bounds& bounds)
      : library_(library), goals_(goals), bounds_(bounds), began_(Clock::now()) {}

  Result run(const KinematicSimulator& start) {
    seen_.insert(state_key(start.observe()));
    steps_.push_back({kNoParent, {}});
    if (satisfies(start, goals_)) return found(0);
    open_.push_back({0, 0, std::make_unique<KinematicSimulator>(start)});
    bool cut_by_depth = false;
    while (!open_.empty()) {
      if (seconds() > bounds_.max_seconds) return bound_reached("max_seconds");
      if (bounds_.max_depth && open_.front().depth >= *bounds_.max_depth) {
        cut_by_depth = true;  // states beyond the depth bound stay unknown
      } else if (std::optional<Result> r = expand(open_.front())) {
        return *r;
      }
      open_.pop_front();
    }
    return cut_by_depth ? bound_reached("max_depth") : finish(Outcome::NoPlan);
  }

 private:
  // Tries every candidate action of `node`; a result when the goals hold in a successor or a
  // bound stops the search.
  std::optional<Result> expand(const Open& node) {
    ++expanded_;
    std::set<atl::Atom> skills_run;  // two templates may run one skill (MakeRoomIn, PlaceIn)
    for (const atl::Atom& action : candidate_actions(library_, *node.world)) {
      if (!skills_run.insert(skill_of(library_, action)).second) continue;
      auto next = successor(library_, *node.world, action, bounds_.max_ticks_per_action);
      if (!next) continue;
      ++generated_;
      std::string key = state_key(next->observe());
      if (seen_.count(key)) continue;
      if (seen_.size() >= bounds_.max_states) return bound_reached("max_states");
      seen_.insert(std::move(key));
      steps_.push_back({node.step, action});
      // Tested when generated: every state one action closer was tested before, so the first
      // hit is a shortest plan.
      if (satisfies(*next, goals_)) return found(steps_.size() - 1);
      open_.push_back({steps_.size() - 1, node.depth + 1, std::move(next)});
    }
    return std::nullopt;
  }

  Result found(std::size_t step) {
    Result r = finish(Outcome::Found);
    for (std::size_t s = step; steps_[s].parent != kNoParent; s = steps_[s].parent)
      r.plan.push_back(steps_[s].action);
    std::reverse(r.plan.begin(), r.plan.end());
    return r;
  }

  Result bound_reached(std::string bound) {
    Result r = finish(Outcome::BoundReached);
    r.bound = std::move(bound);
    return r;
  }

  Result finish(Outcome outcome) const {
    Result r;
    r.outcome = outcome;
    r.states = seen_.size();
    r.expanded = expanded_;
    r.generated = generated_;
    r.seconds = seconds();
    return r;
  }

  double seconds() const { return std::chrono::duration<double>(Clock::now() - began_).count(); }

  const atl::Library& library_;
  const std::vector<atl::Atom>& goals_;
  const Bounds& bounds_;
  const Clock::time_point began_;
  std::unordered_set<std::string> seen_;  // the keys of every state reached
  std::vector<Step> steps_;               // indexed like the states in the order reached
  std::deque<Open> open_;                 // breadth first: shallowest at the front
  std::size_t expanded_ = 0;
  std::size_t generated_ = 0;
};

}  // namespace

std::string to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::Found:
      return "found";
    case Outcome::NoPlan:
      return "no_plan";
    case Outcome::BoundReached:
      return "bound";
  }
  return "bound";
}

Result search(const atl::Library& library, const KinematicSimulator& start,
              const std::vector<atl::Atom>& goals, const Bounds& bounds) {
  return Search(library, goals, bounds).run(start);
}

}  // namespace llmbt::plan
