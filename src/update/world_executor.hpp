#pragma once
// The leaf executor of BTs Update (private to src/update): conditions are asked of the world,
// actions run on it as their ATL skill, and every action start, end and halt goes to the trace.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/bt/tree.hpp"
#include "llmbt/update/expand.hpp"
#include "llmbt/update/trace.hpp"
#include "llmbt/world/world.hpp"

namespace llmbt::update {

// Leaves run on the world; every action start, end and halt goes to the trace.
class WorldExecutor : public bt::LeafExecutor {
 public:
  WorldExecutor(world::World& world, const atl::Library& library, Trace* trace)
      : world_(world), library_(library), trace_(trace) {}

  void begin_tick(std::uint64_t tick) {
    tick_ = tick;
    running_.clear();
    finished_ = 0;
  }
  const std::string& running() const { return running_; }
  // The action that most likely changed the world in this tick: the last one to finish with
  // Success, else the last one ticked.
  bt::NodeId last_effective_action() const { return finished_ ? finished_ : last_action_; }
  const std::string& last_failure() const { return last_failure_; }
  // Whether the latest failure was the executor's refusal of a stale action, not the world's.
  bool refused_stale() const { return !world_reason_.empty(); }

  // The most restarted action since reset_restarts(), and how often it started.
  std::pair<std::string, int> most_restarted() const {
    std::pair<std::string, int> most{"", 0};
    for (const auto& [action, n] : starts_)
      if (n > most.second) most = {action.text(), n};
    return most;
  }
  void reset_restarts() { starts_.clear(); }
  // How often each action has started since reset_restarts().
  const std::map<atl::Atom, int>& starts() const { return starts_; }

  bool check(const bt::Condition& c) override { return world_.holds(atom_of(c)); }
  // The `where` terms that chose the action's arguments are checked again before it starts:
  // an action grounded earlier (MoveAway of what stood on a place) fails, and is grounded
  // again, once the world no longer fits it.
  bt::Status start(const bt::Action& a) override {
    ++starts_[atom_of(a)];
    log("start", a, {});
    if (const std::string stale = stale_where(a); !stale.empty()) {
      world_reason_ = "where " + stale + " no longer holds";
      return after(a, bt::Status::Failure);
    }
    world_reason_.clear();
    return after(a, world_.start(skill_of(a)));
  }
  bt::Status resume(const bt::Action& a) override {
    world_reason_.clear();
    return after(a, world_.resume(skill_of(a)));
  }
  void halt(const bt::Action& a) override {
    world_.halt(skill_of(a));
    log("halt", a, {});
  }

  // The first `where` term of a's template that no longer holds for its arguments; "" if none.
  std::string stale_where(const bt::Action& a) const {
    const atl::ActionTemplate* t = library_.find_action(a.type());
    if (!t) return {};
    const atl::Atom atom = atom_of(a);
    for (const atl::Term& term : t->where) {
      const atl::Atom bound = t->ground(term, atom);
      if (!world_.holds(bound)) return bound.text();
    }
    return {};
  }

 private:
  std::string failure_reason() const {
    return world_reason_.empty() ? world_.failure_reason() : world_reason_;
  }

  // The world carries out the template's skill with the action's arguments.
  atl::Atom skill_of(const bt::Action& a) const {
    atl::Atom atom = atom_of(a);
    if (const atl::ActionTemplate* t = library_.find_action(atom.name)) atom.name = t->skill;
    return atom;
  }

  bt::Status after(const bt::Action& a, bt::Status s) {
    last_action_ = a.id();
    if (s == bt::Status::Running) {
      running_ = a.label();
      return s;
    }
    if (s == bt::Status::Success) finished_ = a.id();
    std::vector<Trace::Field> fields{Trace::text("status", std::string(bt::to_string(s)))};
    if (s == bt::Status::Failure) {
      // A world may name the action itself ("Pick(cup): cup is blocked by box"): once is enough.
      const std::string prefix = a.label() + ": ", why = failure_reason();
      last_failure_ = why.rfind(prefix, 0) == 0 ? why : prefix + why;
      fields.push_back(Trace::text("why", failure_reason()));
    }
    log("finish", a, fields);
    return s;
  }
  void log(const char* event, const bt::Action& a, std::vector<Trace::Field> more) {
    if (!trace_) return;
    more.insert(more.begin(), {Trace::text("action", a.label()), Trace::number("node", a.id())});
    trace_->write(tick_, event, more);
  }

  world::World& world_;
  const atl::Library& library_;
  Trace* trace_;
  std::uint64_t tick_ = 0;
  std::string running_;
  bt::NodeId last_action_ = 0;
  bt::NodeId finished_ = 0;
  std::string last_failure_;
  std::map<atl::Atom, int> starts_;
  std::string world_reason_;  // set when the executor itself refused to start an action
};

}  // namespace llmbt::update
