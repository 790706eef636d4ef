#include "llmbt/update/update_loop.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "circles.hpp"
#include "lookahead.hpp"
#include "world_executor.hpp"

namespace llmbt::update {
namespace {

// A grounded action that fails this many times in a run is given up on.
constexpr int kMaxActionFailures = 3;
// A goal undone this many times by the actions of another goal: the goals conflict.
constexpr int kMaxUndone = 2;
// An action started this many times while no more goals hold than before: branches that
// keep preempting each other.
constexpr int kMaxRestarts = 10;

// 60, 0.5, 0.001: as short as the number allows (std::to_string writes 0.001000).
std::string seconds_text(double seconds) {
  std::ostringstream out;
  out << seconds;
  return out.str();
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

// "conflicting goals: A and B undo each other", "... A, B and C ...".
std::string conflict_reason(const std::vector<atl::Atom>& goals) {
  std::string out;
  for (std::size_t i = 0; i < goals.size(); ++i)
    out += (i == 0 ? "" : i + 1 == goals.size() ? " and " : ", ") + goals[i].text();
  return "conflicting goals: " + out + " undo each other";
}

std::size_t goals_holding(const world::World& world, const std::vector<atl::Atom>& goals) {
  return static_cast<std::size_t>(std::count_if(
      goals.begin(), goals.end(), [&](const atl::Atom& g) { return world.holds(g); }));
}

// What every loop of a run shares: the tree it grows, the world, the bounds, where it reports.
struct Setting {
  bt::Tree& tree;
  world::World& world;
  const Bounds& bounds;
  Trace* trace;
  Observer* observer;
  std::chrono::steady_clock::time_point started;  // the run's start, for the time bound

  void write(std::uint64_t tick, const std::string& event,
             const std::vector<Trace::Field>& f) const {
    if (trace) trace->write(tick, event, f);
  }
};

// How a run ends when it does not succeed.
struct Stop {
  Verdict verdict;
  std::string reason;
  std::vector<atl::Atom> conflicting = {};  // the goals a conflict names
};

class Loop {
 public:
  // `so_far`: the ticks and expansions of the run before this loop, which the bounds count.
  // `ahead`, if given, is asked at the loop's first tick, after each disturbance and when the
  // run would first end without success (with that verdict in `so_far`, before it tries
  // again): a run that went on another way from here, which this loop then returns, or none,
  // and the loop goes on.
  enum class Moment { Start, Disturbance, GivingUp };
  using Ahead = std::function<std::optional<Result>(const Result& so_far, Moment moment)>;
  Loop(const Setting& setting, const Task& task, const Result& so_far, Ahead ahead = {})
      : setting_(setting),
        tree_(setting.tree),
        world_(setting.world),
        task_(task),
        bounds_(setting.bounds),
        observer_(setting.observer),
        executor_(setting.world, task.library, setting.trace),
        result_(so_far),
        ahead_(std::move(ahead)) {
    goal_held_.assign(task.goals.size(), false);
    undone_at_.assign(task.goals.size(), 0);
    ever_held_.assign(task.goals.size(), false);
    involved_.assign(task.goals.size(), false);
    order_goals_as_in(tree_);
  }

  Result run() {
    const std::uint64_t first_tick = result_.ticks + 1;
    for (std::uint64_t tick = first_tick; tick <= bounds_.max_ticks; ++tick) {
      result_.ticks = tick;
      const bool disturbed = apply_disturbances(tick);
      if (ahead_ && (disturbed || tick == first_tick))
        if (auto other = ahead_(result_, disturbed ? Moment::Disturbance : Moment::Start))
          return *other;
      executor_.begin_tick(tick);
      const bt::Status status = tree_.tick(executor_);
      result_.max_nodes = std::max(result_.max_nodes, tree_.size());
      write(tick, "tick",
            {Trace::text("status", std::string(bt::to_string(status))),
             executor_.running().empty() ? Trace::null("action")
                                         : Trace::text("action", executor_.running()),
             Trace::number("nodes", static_cast<long long>(tree_.size()))});
      if (observer_) observer_->on_tick(tick, tree_, executor_.running());

      track_progress(tick, disturbed);
      // The root's Success checked each goal when it was reached: a later branch may have
      // undone an earlier goal in the same tick (Holding(b) after On(b, p)). Then it goes on.
      if (status == bt::Status::Success &&
          std::count(goal_held_.begin(), goal_held_.end(), false) == 0)
        return finish(Verdict::Success,
                      "all " + std::to_string(task_.goals.size()) +
                          (task_.goals.size() == 1 ? " goal holds" : " goals hold"));
      std::optional<Stop> stop = track_order(tick, disturbed);
      if (!stop && reordered_) {  // the statuses of this tick no longer fit the tree
        reordered_ = false;
        continue;
      }
      if (const auto [label, starts] = executor_.most_restarted(); !stop && starts >= kMaxRestarts)
        stop = Stop{Verdict::NoProgress, "no progress: " + label + " started " +
                                             std::to_string(starts) +
                                             " times without more goals holding"};
      if (!stop && status == bt::Status::Failure) {
        if (result_.expansions >= bounds_.max_expansions)
          return bounded(Verdict::ExpansionLimit, "expansion limit (" +
                                                      std::to_string(bounds_.max_expansions) +
                                                      ") reached" + last_failure_suffix());
        if (stop = update(tick); stop && defer(tick)) stop.reset();
      }
      if (stop && ahead_ && attempt_ == 0 && !asked_before_giving_up_) {
        asked_before_giving_up_ = true;
        if (auto other = ahead_(finish(*stop), Moment::GivingUp)) return *other;
      }
      if (stop && !try_again(tick, *stop)) return finish(*stop);
      const std::chrono::duration<double> elapsed =
          std::chrono::steady_clock::now() - setting_.started;
      if (elapsed.count() > bounds_.max_seconds)
        return bounded(Verdict::TimeLimit, "time limit (" + seconds_text(bounds_.max_seconds) +
                                               " s) reached" + last_failure_suffix());
    }
    return bounded(Verdict::TickLimit, "tick limit (" + std::to_string(bounds_.max_ticks) +
                                           ") reached" + last_failure_suffix());
  }

 private:
  // Which goal each child of the root stands for, and so the goals' order (initial_tree puts
  // goals about the robot last). Goals the tree does not show come after, in the task's order.
  void order_goals_as_in(const bt::Tree& tree) {
    std::vector<bool> placed(task_.goals.size(), false);
    for (const auto& child : tree.root().children()) {
      const auto guard = guard_of(*child);
      for (std::size_t g = 0; guard && g < task_.goals.size(); ++g)
        if (!placed[g] && task_.goals[g] == *guard) {
          placed[g] = true;
          origin_[child->id()] = static_cast<int>(g);
          order_.push_back(static_cast<int>(g));
          break;
        }
    }
    for (std::size_t g = 0; g < task_.goals.size(); ++g)
      if (!placed[g]) order_.push_back(static_cast<int>(g));
    first_order_ = order_;
  }

  bool apply_disturbances(std::uint64_t tick) {
    // A perception note counts too: the belief changed, not by the loop's own action.
    const auto events = world_.advance(tick);
    for (const auto& e : events) {
      write(tick, e.type(), {Trace::text("kind", e.kind), Trace::text("text", e.text)});
      if (observer_) observer_->on_event(tick, e);
    }
    return !events.empty();
  }

  // One Expand + Insert for the first failed leaf that allows it; a reason to stop otherwise.
  std::optional<Stop> update(std::uint64_t tick) {
    const std::vector<const bt::Leaf*> failed = failed_leaves(tree_);
    std::optional<Stop> first_reason;
    for (const bt::Leaf* leaf : failed) {
      // An action that finished later in the tick made it true (Unblock took away what stood
      // on the place MoveAway was to clear): the next tick goes past it.
      if (leaf->kind() == bt::NodeKind::Condition && world_.holds(atom_of(*leaf)))
        return std::nullopt;
      const bt::Action* stale = stale_action_of(*leaf);
      std::optional<Stop> reason =
          leaf->kind() == bt::NodeKind::Action
              ? reground(tick, static_cast<const bt::Action&>(*leaf), !executor_.refused_stale())
          : stale ? reground(tick, *stale, false)
                  : expand_condition(tick, *leaf);
      if (!reason) return std::nullopt;
      if (!first_reason) first_reason = reason;
    }
    return first_reason ? *first_reason
                        : Stop{Verdict::Unachievable, "the tree failed with no failed leaf"};
  }

  // The action a failed precondition belongs to, when the world no longer fits the `where`
  // terms that chose its arguments (the free spot it was to use is taken): grounding it again
  // picks another spot, where expanding the precondition would clear the old one.
  const bt::Action* stale_action_of(const bt::Leaf& condition) const {
    const bt::Node* sequence = condition.parent();
    if (condition.kind() != bt::NodeKind::Condition || !sequence ||
        sequence->kind() != bt::NodeKind::Sequence)
      return nullptr;
    const bt::Node& last = *sequence->children().back();
    if (last.kind() != bt::NodeKind::Action) return nullptr;
    const auto& action = static_cast<const bt::Action&>(last);
    return executor_.stale_where(action).empty() ? nullptr : &action;
  }

  std::optional<Stop> expand_condition(std::uint64_t tick, const bt::Leaf& condition) {
    const bt::NodeId id = condition.id();
    const int origin = origin_of(condition);
    Expansion expansion;
    if (auto stop = expand_here(tick, condition, origin, "", expansion)) return stop;
    const Insertion insertion = insert(tree_, task_.library, id, expansion);
    origin_[insertion.subtree] = origin;
    if (insertion.mode == Insertion::Mode::InsertedBefore) helpers_.insert(insertion.subtree);
    after_insertion(tick, expansion, insertion, id);
    return std::nullopt;
  }

  // An action that failed, or went stale before it ran: ground the condition it serves again,
  // in case the world changed under its arguments. Give up after the world failed it
  // kMaxActionFailures times; a stale action (`failed` false, or refused by the executor) does
  // not count: its arguments, not the world, were wrong.
  std::optional<Stop> reground(std::uint64_t tick, const bt::Action& action, bool failed) {
    const std::string label = action.label();
    if (failed && ++failures_[label] >= kMaxActionFailures)
      return Stop{Verdict::Unachievable, "unachievable: " + label + " failed " +
                                             std::to_string(kMaxActionFailures) + " times (" +
                                             executor_.last_failure() + ")"};
    const bt::Node* fallback = action.parent();
    while (fallback && !bt::expanded_condition(*fallback)) fallback = fallback->parent();
    if (!fallback)
      return Stop{Verdict::Unachievable,
                  "action " + label + " failed: " + executor_.last_failure()};

    const bt::Leaf& served = *bt::expanded_condition(*fallback);
    if (world_.holds(atom_of(served))) return std::nullopt;  // as for a failed condition
    const int origin = origin_of(*fallback);
    const bool helper = helpers_.count(fallback->id()) != 0;
    Expansion expansion;
    if (auto stop =
            expand_here(tick, served, origin, failed ? executor_.last_failure() : "", expansion))
      return stop;
    auto fresh = std::make_unique<bt::Fallback>(bt::Fallback::Role::Expansion);
    fresh->add(make_condition(task_.library, expansion.condition));
    for (auto& alternative : expansion.alternatives(task_.library))
      fresh->add(std::move(alternative));
    const bt::Node& placed = tree_.replace(fallback->id(), std::move(fresh));
    origin_[placed.id()] = origin;
    if (helper) helpers_.insert(placed.id());
    after_insertion(tick, expansion, {Insertion::Mode::Replaced, placed.id(), {}, 0},
                    placed.children().front()->id());
    return std::nullopt;
  }

  // Expand `condition`, serving goal `origin`, in the world as it is into `out`. A Stop when the
  // loop has come round to it in a world seen before (`failure`: the action failure that
  // brought it back, if any) or when nothing achieves it.
  std::optional<Stop> expand_here(std::uint64_t tick, const bt::Leaf& condition, int origin,
                                  const std::string& failure, Expansion& out) {
    const atl::WorldView world = view(condition);
    if (const auto since = circles_.visit(atom_of(condition), map_, order_, tick))
      return went_round(*since, atom_of(condition), origin, failure);
    out = expand(task_.library, atom_of(condition), world);
    trace_expansion(tick, out, condition.id());
    if (out.actions.empty()) return unachievable(out);
    return std::nullopt;
  }

  static Stop unachievable(const Expansion& expansion) {
    const std::string why =
        expansion.rejected.empty() ? "no action achieves it" : join(expansion.rejected, "; ");
    return {Verdict::Unachievable,
            "unachievable: " + expansion.condition.text() + " (" + why + ")"};
  }

  // `condition`, serving goal `goal` (-1: none), failed for the third time in a world just as
  // it was at tick `since` (Circles): what was done since led back there. Goals that the loop's
  // actions undid on the way cannot hold together with `goal`; with none, the condition cannot
  // be achieved from this world. `failure`: the action failure that brought it back, if any.
  Stop went_round(std::uint64_t since, const atl::Atom& condition, int goal,
                  const std::string& failure) const {
    std::vector<int> undone;
    for (int g : order_)
      if (g == goal || undone_at_[static_cast<std::size_t>(g)] > since) undone.push_back(g);
    if (undone.size() >= 2) return conflict(involved_with(undone));
    return {Verdict::Unachievable, "unachievable: " + condition.text() +
                                       " (every way to achieve it led back to the world of tick " +
                                       std::to_string(since) +
                                       (failure.empty() ? "" : "; last failure: " + failure) + ")"};
  }

  void trace_expansion(std::uint64_t tick, const Expansion& expansion, bt::NodeId node) {
    for (const atl::Atom& goal : expansion.spared) involve(goal);
    std::vector<std::string> actions;
    for (const auto& a : expansion.actions) actions.push_back(a.action.text());
    write(tick, "expansion",
          {Trace::text("condition", expansion.condition.text()), Trace::number("node", node),
           Trace::list("actions", actions), Trace::list("rejected", expansion.rejected)});
  }

  // `failed`: the condition node expanded.
  void after_insertion(std::uint64_t tick, const Expansion& expansion, const Insertion& insertion,
                       bt::NodeId failed) {
    ++result_.expansions;
    std::vector<std::string> with;
    for (bt::NodeId id : insertion.conflicts)
      with.push_back(static_cast<const bt::Leaf*>(tree_.find(id))->label());
    if (!with.empty())
      write(tick, "conflict",
            {Trace::text("condition", expansion.condition.text()), Trace::list("with", with)});
    const bool before = insertion.mode == Insertion::Mode::InsertedBefore;
    write(tick, "insertion",
          {Trace::text("mode", before ? "before" : "replace"),
           Trace::number("subtree", insertion.subtree), Trace::list("conflicts", with),
           Trace::number("nodes", static_cast<long long>(tree_.size()))});
    result_.max_nodes = std::max(result_.max_nodes, tree_.size());
    if (observer_) {
      TreeUpdate update{TreeUpdate::Kind::Expanded, &expansion, &insertion};
      update.failed = failed;
      observer_->on_update(tick, tree_, update);
    }
  }

  // Progress: more goals hold than ever before in this run. A goal that stops holding in a
  // tick without a disturbance was undone by the loop's own action.
  void track_progress(std::uint64_t tick, bool disturbed) {
    for (std::size_t i = 0; i < task_.goals.size(); ++i) {
      const bool held = world_.holds(task_.goals[i]);
      if (goal_held_[i] && !held && !disturbed) undone_at_[i] = tick;
      goal_held_[i] = held;
      if (held) ever_held_[i] = true;
    }
    const auto holding =
        static_cast<std::size_t>(std::count(goal_held_.begin(), goal_held_.end(), true));
    if (holding > most_goals_held_) {
      most_goals_held_ = holding;
      executor_.reset_restarts();
    }
  }

  // The order of the goals. Each child of the root, and each branch Insert put before the
  // conditions it conflicted with, is guarded by a condition (a goal, or a precondition). A
  // guard that held and stops holding without a disturbance was undone by the action that just
  // ran. A branch Insert added, undone by another action of its own goal, is retired; a child
  // of the root undone by an action in a later child serving another goal says the two goals
  // are in an order that makes them fight (a later guard undone is not: the tree had not
  // reached it yet).
  std::optional<Stop> track_order(std::uint64_t tick, bool disturbed) {
    const bt::Node* culprit = tree_.find(executor_.last_effective_action());
    std::map<bt::NodeId, bool> held;
    auto undone = [&](const bt::Node& guarded, const atl::Atom& guard) {
      const bool holds = world_.holds(guard);
      held[guarded.id()] = holds;
      const auto before = guard_held_.find(guarded.id());
      return !holds && !disturbed && culprit && before != guard_held_.end() && before->second;
    };
    for (bt::NodeId id : helpers_) {
      const bt::Node* helper = tree_.find(id);
      const auto guard = helper ? guard_of(*helper) : std::nullopt;
      if (guard && undone(*helper, *guard) && !inside(*culprit, *helper) &&
          origin_of(*helper) == origin_of(*culprit))
        return retire(tick, *helper, *guard);
    }
    const auto& children = tree_.root().children();
    const std::size_t culprit_at = culprit ? root_child_of(*culprit) : children.size();
    for (std::size_t k = 0; k < children.size(); ++k) {
      const auto guard = guard_of(*children[k]);
      if (!guard || !undone(*children[k], *guard) || k >= culprit_at) continue;
      const int goal = origin_of(*children[k]), by = origin_of(*children[culprit_at]);
      if (goal >= 0 && by >= 0 && goal != by) return reorder(tick, goal, by);
    }
    guard_held_ = std::move(held);
    return std::nullopt;
  }

  static bool inside(const bt::Node& node, const bt::Node& subtree) {
    for (const bt::Node* n = &node; n; n = n->parent())
      if (n == &subtree) return true;
    return false;
  }

  // A branch Insert put before a conflict, to hold its condition for an action of the same
  // goal, lost it to another action of that goal: it did its part, and enforcing it now would
  // undo what was done (clear the slot MakeRoomIn just filled, set down the object just picked
  // again). The condition stays where Insert found it.
  std::optional<Stop> retire(std::uint64_t tick, const bt::Node& branch, const atl::Atom& guard) {
    const bt::NodeId id = branch.id();
    tree_.remove(id);
    helpers_.erase(id);
    guard_held_.clear();
    reordered_ = true;
    write(tick, "retire",
          {Trace::text("condition", guard.text()), Trace::number("subtree", id),
           Trace::number("nodes", static_cast<long long>(tree_.size()))});
    if (observer_) {
      TreeUpdate update{TreeUpdate::Kind::Retired};
      update.condition = guard;
      observer_->on_update(tick, tree_, update);
    }
    return std::nullopt;
  }

  // Goal `undone` lost a guard to an action serving `by`, which comes later. When Insert split
  // `undone` around `by` (part of it after `by`'s first branch), the tree is built again with
  // `undone` first; otherwise with `by` first. Each order of a pair is tried once; undone again,
  // the two cannot hold together.
  std::optional<Stop> reorder(std::uint64_t tick, int undone, int by) {
    const bool split = first_branch(undone, first_branch(by)) < tree_.root().children().size();
    // Not split, `undone` before `by` is the order that just failed.
    if (tried_orders_.insert({undone, by}).second && split) {
      rebuild(tick, undone, by);
    } else if (tried_orders_.insert({by, undone}).second) {
      rebuild(tick, by, undone);
    } else if (++undone_[{undone, by}] >= kMaxUndone) {
      return conflict(involved_with({undone, by}));
    }
    return std::nullopt;
  }

  // The index of the first child of the root at or after `from` that serves `goal`.
  std::size_t first_branch(int goal, std::size_t from = 0) const {
    const auto& children = tree_.root().children();
    for (std::size_t i = from; i < children.size(); ++i)
      if (origin_of(*children[i]) == goal) return i;
    return children.size();
  }

  std::size_t root_child_of(const bt::Node& node) const {
    const bt::Node* n = &node;
    while (n->parent() && n->parent()->parent()) n = n->parent();
    const auto& children = tree_.root().children();
    for (std::size_t i = 0; i < children.size(); ++i)
      if (children[i].get() == n) return i;
    return children.size();
  }

  // A child of the root is a goal's condition or an expansion of one.
  static std::optional<atl::Atom> guard_of(const bt::Node& child) {
    if (child.kind() == bt::NodeKind::Condition)
      return atom_of(static_cast<const bt::Leaf&>(child));
    if (const bt::Condition* c = bt::expanded_condition(child)) return atom_of(*c);
    return std::nullopt;
  }

  // A goal that no action achieves now may come true on the way to the others (picking the
  // object a goal holds clears its slot; a goal's object moved away frees a spot). Before the
  // run ends `unachievable`, the goal the first failed leaf serves goes last, once per goal.
  bool defer(std::uint64_t tick) {
    const std::vector<const bt::Leaf*> failed = failed_leaves(tree_);
    const int goal = failed.empty() ? -1 : origin_of(*failed.front());
    if (goal < 0 || order_.back() == goal || !deferred_.insert(goal).second) return false;
    rebuild(tick, goal, kLast);
    reordered_ = false;  // this tick is over: the next one runs the new tree as usual
    return true;
  }

  static constexpr int kLast = -1;  // rebuild: the goal goes to the end

  // The tree starts again from the goals alone, `goal` now directly before `before` or last (the
  // expansions are made again from the world as it is; what interleaved them is gone).
  void rebuild(std::uint64_t tick, int goal, int before) {
    order_.erase(std::find(order_.begin(), order_.end(), goal));
    order_.insert(before == kLast ? order_.end() : std::find(order_.begin(), order_.end(), before),
                  goal);
    const std::vector<atl::Atom> goals = build_from_order();
    write(tick, "reorder",
          {Trace::text("goal", goal_text(goal)),
           before == kLast ? Trace::null("before") : Trace::text("before", goal_text(before)),
           Trace::list("order", texts_of(goals)),
           Trace::number("nodes", static_cast<long long>(tree_.size()))});
    if (observer_) {
      TreeUpdate update{TreeUpdate::Kind::Reordered};
      update.goals = goals;
      observer_->on_update(tick, tree_, update);
    }
  }

  // The tree of the goals alone in `order_` (exactly that order: goal_sequence would put the
  // goals about the robot last); returns them in that order.
  std::vector<atl::Atom> build_from_order() {
    auto root = std::make_unique<bt::Sequence>();
    std::vector<atl::Atom> goals;
    for (int g : order_) {
      goals.push_back(task_.goals[static_cast<std::size_t>(g)]);
      root->add(make_condition(task_.library, goals.back()));
    }
    tree_.replace(tree_.root().id(), std::move(root));
    origin_.clear();
    helpers_.clear();
    for (std::size_t i = 0; i < order_.size(); ++i)
      origin_[tree_.root().children()[i]->id()] = order_[i];
    guard_held_.clear();
    reordered_ = true;
    executor_.reset_restarts();
    return goals;
  }

  // Before a run ends without success it tries again, from the world as it is: the goals in
  // their first order with free parameters chosen farthest first instead of nearest, then in
  // the reverse order; what the loop learnt of the earlier ways (orders tried, circles,
  // failures) is forgotten. The first way's choices are what most often led a solvable task
  // into a corner; a task that cannot be done ends the last time with the same kind of verdict.
  bool try_again(std::uint64_t tick, const Stop& stop) {
    if (attempt_ >= bounds_.max_retries) return false;
    ++attempt_;
    tried_again_for_ = stop;
    far_first_ = attempt_ == 1;
    order_ = first_order_;
    if (attempt_ == 2) std::reverse(order_.begin(), order_.end());
    circles_ = Circles{};
    tried_orders_.clear();
    undone_.clear();
    deferred_.clear();
    failures_.clear();  // undone_at_ stays: a conflict names the goals undone in every way
    const std::vector<atl::Atom> goals = build_from_order();
    reordered_ = false;  // this tick is over: the next one runs the new tree as usual
    write(tick, "retry",
          {Trace::text("verdict", to_string(stop.verdict)), Trace::text("reason", stop.reason),
           Trace::list("order", texts_of(goals)),
           Trace::number("nodes", static_cast<long long>(tree_.size()))});
    if (observer_) {
      TreeUpdate update{TreeUpdate::Kind::TriedAgain};
      update.reason = stop.reason;
      observer_->on_update(tick, tree_, update);
    }
    return true;
  }

  std::string goal_text(int goal) const {
    return task_.goals[static_cast<std::size_t>(goal)].text();
  }

  // The goals that fought, with every other goal the run could not keep out of the fight, in
  // the tree's order: a conflict may take a third goal (three objects for a layer with room for
  // two). Those are the goals an action undid, those that never held, and those an
  // alternative was left out for (kept, they made the others fight).
  std::vector<int> involved_with(const std::vector<int>& fought) const {
    std::vector<int> named;
    for (int g : order_) {
      const auto i = static_cast<std::size_t>(g);
      if (std::find(fought.begin(), fought.end(), g) != fought.end() || undone_at_[i] > 0 ||
          !ever_held_[i] || involved_[i])
        named.push_back(g);
    }
    return named;
  }

  void involve(const atl::Atom& goal) {
    for (std::size_t g = 0; g < task_.goals.size(); ++g)
      if (task_.goals[g] == goal) involved_[g] = true;
  }

  Stop conflict(const std::vector<int>& goals) const {
    std::vector<atl::Atom> named;
    named.reserve(goals.size());
    for (int g : goals) named.push_back(task_.goals[static_cast<std::size_t>(g)]);
    return {Verdict::ConflictingGoals, conflict_reason(named), named};
  }

  int origin_of(const bt::Node& node) const {
    for (const bt::Node* n = &node; n; n = n->parent())
      if (auto it = origin_.find(n->id()); it != origin_.end()) return it->second;
    return -1;
  }

  // Free parameters are chosen away from what the goals name and the spots their objects stand
  // on (penalty 2), and from the spots inside a goal's area (penalty 1): an obstacle set down on
  // layer_2 would fill the layer a goal needs, but PlaceIn on layer_2 should still take a spot no
  // goal names. What the expansion of `failed` must not undo is kept (see kept_for).
  atl::WorldView view(const bt::Node& failed) {
    map_ = world_.observe();
    atl::WorldView v{map_, [this](const atl::Atom& a) { return world_.holds(a); }, {}, {}, {}, {},
                     {}};
    v.far_first = far_first_;
    v.keep = kept_for(failed);
    v.started = executor_.starts();
    for (const atl::Atom& goal : task_.goals)
      for (const std::string& arg : goal.args)
        if (map_.find_object(arg)) v.goal_objects.insert(arg);
    for (std::size_t g = 0; g < task_.goals.size(); ++g)
      if (goal_held_[g]) {
        v.held_goals.insert(task_.goals[g]);
        v.keep.insert(task_.goals[g]);
      }
    for (const auto& goal : task_.goals)
      for (const auto& arg : goal.args) {
        v.penalty[arg] = 2;
        // The spot a goal's object stands on: MakeRoomIn should not empty it for another.
        if (const map::Object* o = map_.find_object(arg); o && o->on) v.penalty[*o->on] = 2;
      }
    for (const auto& l : map_.locations) {
      if (v.penalty.count(l.id)) continue;
      for (const map::Location* up : map::ancestors(map_, l))  // bounded: a World's map may loop
        if (auto it = v.penalty.find(up->id); it != v.penalty.end() && it->second == 2) {
          v.penalty[l.id] = 1;
          break;
        }
    }
    return v;
  }

  // The conditions an expansion of `failed` should leave as they are: those that held before
  // it in the last tick, and the `where` terms of the actions it serves, from the nearest up
  // (their free spot, say: taking it makes the action stale the moment it would start).
  std::set<atl::Atom> kept_for(const bt::Node& failed) const {
    std::set<atl::Atom> keep;
    for (const bt::Condition* c : higher_priority_holding(tree_, failed)) keep.insert(atom_of(*c));
    for (const bt::Node* n = failed.parent(); n; n = n->parent()) {
      if (n->kind() != bt::NodeKind::Sequence ||
          n->children().back()->kind() != bt::NodeKind::Action)
        continue;
      const auto& action = static_cast<const bt::Action&>(*n->children().back());
      const atl::ActionTemplate* t = task_.library.find_action(action.type());
      if (!t) continue;
      for (const atl::Term& term : t->where) keep.insert(t->ground(term, atom_of(action)));
    }
    return keep;
  }

  std::string last_failure_suffix() const {
    return executor_.last_failure().empty() ? "" : "; last failure: " + executor_.last_failure();
  }

  Result finish(const Stop& stop) {
    finish(stop.verdict, stop.reason);
    result_.conflicting = stop.conflicting;
    return result_;
  }

  // A bound reached after the run tried again ends it with what made it try again: that
  // verdict came from the world, the bound only from the ways tried since. The trace keeps
  // the bound.
  Result bounded(Verdict verdict, const std::string& reason) {
    if (!tried_again_for_) return finish(verdict, reason);
    write(result_.ticks, "retries_ended", {Trace::text("reason", reason)});
    return finish(*tried_again_for_);
  }

  Result finish(Verdict verdict, std::string reason) {
    result_.verdict = verdict;
    result_.goals_held = goals_holding(world_, task_.goals);
    result_.reason = std::move(reason);
    result_.conflicting.clear();
    // A bound can end the run while an action runs: stop it. Otherwise nothing runs, and the
    // statuses of the last tick stay for the pictures.
    if (tree_.status() == bt::Status::Running) tree_.halt();
    return result_;
  }

  void write(std::uint64_t tick, const std::string& event, const std::vector<Trace::Field>& f) {
    setting_.write(tick, event, f);
  }

  const Setting& setting_;
  bt::Tree& tree_;
  world::World& world_;
  const Task& task_;
  const Bounds& bounds_;
  Observer* observer_;
  WorldExecutor executor_;
  map::SemanticMap map_;
  Result result_;
  Ahead ahead_;                          // see the constructor
  bool asked_before_giving_up_ = false;  // ... once
  std::map<bt::NodeId, int> origin_;     // subtree root -> index of the goal it serves
  std::vector<bool> goal_held_;
  std::size_t most_goals_held_ = 0;
  std::map<bt::NodeId, bool> guard_held_;       // child of the root -> its guard held
  std::set<std::pair<int, int>> tried_orders_;  // (goal, goal) put first before the second
  std::map<std::pair<int, int>, int> undone_;   // (goal, by goal) -> undone in both orders
  std::vector<std::uint64_t> undone_at_;        // goal -> the last tick an action undid it, or 0
  std::vector<bool> ever_held_;                 // goal -> it held at some tick of the run
  std::vector<bool> involved_;  // goal -> an alternative was left out so as not to undo it
  Circles circles_;
  bool reordered_ = false;               // in this tick
  std::set<int> deferred_;               // goals put last once they were unachievable
  std::vector<int> order_;               // the goals' order in the tree
  std::vector<int> first_order_;         // ... at the start
  bool far_first_ = false;               // tried again: free choices farthest first
  int attempt_ = 0;                      // how often the run has tried again
  std::optional<Stop> tried_again_for_;  // ... the last time, for this reason
  std::set<bt::NodeId> helpers_;         // subtrees Insert put before a conflict
  std::map<std::string, int> failures_;  // action label -> failures so far
};

}  // namespace

std::string describe(const TreeUpdate& update, const bt::Tree& tree) {
  std::vector<std::string> goals = texts_of(update.goals);
  switch (update.kind) {
    case TreeUpdate::Kind::Expanded: {
      std::vector<std::string> actions, with;
      for (const auto& a : update.expansion->actions) actions.push_back(a.action.text());
      for (bt::NodeId id : update.insertion->conflicts)
        if (const bt::Node* n = tree.find(id); n && n->is_leaf())
          with.push_back(static_cast<const bt::Leaf*>(n)->label());
      const bool before = update.insertion->mode == Insertion::Mode::InsertedBefore;
      return update.expansion->condition.text() + " ← " + join(actions, " | ") +
             (before ? ", inserted before " + join(with, ", ") : ", replaced");
    }
    case TreeUpdate::Kind::Retired:
      return update.condition.text() + ": retired";
    case TreeUpdate::Kind::Reordered:
      return "goals in a new order: " + join(goals, "; ");
    case TreeUpdate::Kind::TriedAgain:
      return "tried again: " + update.reason;
    case TreeUpdate::Kind::SteppingStone:
      return "stepping stone first: " + join(goals, "; ");
    case TreeUpdate::Kind::GoalsAgain:
      return "the goals again after the stepping stones";
  }
  return "?";
}

std::string to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::Success:
      return "success";
    case Verdict::Unachievable:
      return "unachievable";
    case Verdict::ConflictingGoals:
      return "conflicting_goals";
    case Verdict::NoProgress:
      return "no_progress";
    case Verdict::ExpansionLimit:
      return "expansion_limit";
    case Verdict::TickLimit:
      return "tick_limit";
    case Verdict::TimeLimit:
      return "time_limit";
  }
  return "?";
}

namespace {

bool looks_ahead_after(Verdict v) {
  return v == Verdict::Unachievable || v == Verdict::ConflictingGoals || v == Verdict::NoProgress;
}

// A whole run: the loop, and the lookaheads it asks for (Loop::Ahead). At the start and after a
// disturbance, BTs Update first runs in the world's model; when it would not reach the goals
// there, or when the real run would first end without success, it looks for stepping stones
// (lookahead.hpp) and goes that way: each stone reached in turn as a goal of its own, then the
// goals again. A conflict the run ends with is checked in the model.
class Run {
 public:
  Run(bt::Tree& tree, world::World& world, const Task& task, const Bounds& bounds, Trace* trace,
      Observer* observer)
      : s_{tree, world, bounds, trace, observer, std::chrono::steady_clock::now()},
        task_(task),
        looks_(bounds.max_lookaheads > 0 && world.model()) {}

  Result run() {
    Result r = goals_loop(Result{});
    while (looks_ && looked_ < s_.bounds.max_lookaheads && looks_ahead_after(r.verdict)) {
      const auto other = via_stepping_stones(r, "verdict", r.reason);
      if (!other) break;
      r = *other;
    }
    if (looks_ && r.verdict == Verdict::ConflictingGoals) check_conflict(r);
    s_.write(r.ticks, "verdict",
             {Trace::text("status", to_string(r.verdict)), Trace::text("reason", r.reason),
              Trace::number("ticks", static_cast<long long>(r.ticks)),
              Trace::number("expansions", r.expansions),
              Trace::number("max_nodes", static_cast<long long>(r.max_nodes))});
    return r;
  }

 private:
  Result goals_loop(const Result& so_far) {
    Loop::Ahead ahead;
    if (looks_) ahead = [this](const Result& at, Loop::Moment m) { return look_ahead_at(at, m); };
    return Loop(s_, task_, so_far, ahead).run();
  }

  std::optional<Result> look_ahead_at(const Result& at, Loop::Moment moment) {
    if (looked_ >= s_.bounds.max_lookaheads) return std::nullopt;
    if (moment == Loop::Moment::GivingUp) return via_stepping_stones(at, "verdict", at.reason);
    const Bounds rollout = rollout_bounds(s_.bounds);
    const Result dry = in_model(s_.world, task_.library, task_.goals, rollout);
    // A bound of the short run says little, unless the run got no nearer the goals in it.
    const bool stuck =
        dry.verdict != Verdict::Success && dry.goals_held <= goals_holding(s_.world, task_.goals);
    if (!looks_ahead_after(dry.verdict) && !stuck) return std::nullopt;
    return via_stepping_stones(at, moment == Loop::Moment::Start ? "start" : "disturbance",
                               "in the model: " + dry.reason);
  }

  // Looks ahead from the world as it is; with stepping stones found, reaches each in turn
  // and then the goals again. `when` and `why` say why, for the trace.
  std::optional<Result> via_stepping_stones(Result r, const char* when, const std::string& why) {
    ++looked_;
    const Lookahead l = look_ahead(s_.world, task_, s_.bounds);
    s_.write(r.ticks, "lookahead",
             {Trace::text("when", when), Trace::text("reason", why),
              Trace::number("tried", l.tried), Trace::list("stones", texts_of(l.stones))});
    if (l.stones.empty()) return std::nullopt;
    for (const atl::Atom& stone : l.stones) {
      const Task to_stone{task_.library, {stone}};
      show(r.ticks, to_stone.goals, TreeUpdate::Kind::SteppingStone);
      r = Loop(s_, to_stone, r).run();
      s_.write(r.ticks, "stone",
               {Trace::text("stone", stone.text()), Trace::text("status", to_string(r.verdict)),
                Trace::text("reason", r.reason)});
    }
    show(r.ticks, task_.goals, TreeUpdate::Kind::GoalsAgain);
    return goals_loop(r);
  }

  void check_conflict(Result& r) {
    const std::vector<atl::Atom> named =
        verified_conflict(s_.world, task_, s_.bounds, r.conflicting);
    s_.write(
        r.ticks, "conflict_check",
        {Trace::list("named", texts_of(r.conflicting)), Trace::list("names", texts_of(named))});
    if (named == r.conflicting) return;
    r.conflicting = named;
    r.reason = conflict_reason(named);
  }

  // The tree becomes `goals` alone; the observer sees it.
  void show(std::uint64_t tick, const std::vector<atl::Atom>& goals, TreeUpdate::Kind kind) {
    s_.tree.replace(s_.tree.root().id(), goal_sequence(task_.library, goals));
    if (!s_.observer) return;
    TreeUpdate update{kind};
    update.goals = goals;
    s_.observer->on_update(tick, s_.tree, update);
  }

  Setting s_;
  const Task& task_;
  bool looks_;      // the world gives a model and the bounds allow looking ahead
  int looked_ = 0;  // lookaheads so far
};

}  // namespace

Result run(bt::Tree& tree, world::World& world, const Task& task, const Bounds& bounds,
           Trace* trace, Observer* observer) {
  return Run(tree, world, task, bounds, trace, observer).run();
}

}  // namespace llmbt::update
