#include "property_oracle.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "llmbt/error.hpp"
#include "llmbt/update/expand.hpp"

namespace llmbt_test {
namespace {

using world::KinematicSimulator;

// Keeps a copy of the world each time a disturbance is reported: the world right after it.
class AfterDisturbance : public update::Observer {
 public:
  explicit AfterDisturbance(const KinematicSimulator& world) : world_(world) {}

  void on_event(std::uint64_t tick, const world::WorldEvent& e) override {
    after_.reset();
    after_.emplace(world_);
    event_ = "tick " + std::to_string(tick) + ": " + e.text;
  }
  const std::optional<KinematicSimulator>& after() const { return after_; }
  const std::optional<std::string>& event() const { return event_; }

 private:
  const KinematicSimulator& world_;
  std::optional<KinematicSimulator> after_;
  std::optional<std::string> event_;
};

// Keeps a copy of the world after every tick until the first disturbance: then it is the world
// just before it (disturbances happen at the start of the next tick).
class BeforeDisturbance : public update::Observer {
 public:
  explicit BeforeDisturbance(const KinematicSimulator& world) : world_(world), before_(world) {}

  void on_tick(std::uint64_t, const bt::Tree&, const std::string&) override {
    if (disturbed_) return;
    before_.reset();
    before_.emplace(world_);
  }
  void on_event(std::uint64_t, const world::WorldEvent&) override { disturbed_ = true; }
  const KinematicSimulator& before() const { return *before_; }

 private:
  const KinematicSimulator& world_;
  std::optional<KinematicSimulator> before_;
  bool disturbed_ = false;
};

bool all_hold(const world::World& w, const std::vector<atl::Atom>& goals) {
  return std::all_of(goals.begin(), goals.end(), [&](const atl::Atom& g) { return w.holds(g); });
}

// The verdicts that end a run by a bound rather than by an answer.
bool is_bound(update::Verdict v) {
  return v == update::Verdict::NoProgress || v == update::Verdict::ExpansionLimit ||
         v == update::Verdict::TickLimit || v == update::Verdict::TimeLimit;
}

void fail(CaseResult& r, std::string kind, std::string why) {
  r.verdict_class = CaseClass::Failure;
  r.failure_kind = std::move(kind);
  r.failure = std::move(why);
}

// What the planner searches for: the conditions, and the hand free at the end unless one of
// them is about the hand. A robot that is done holds nothing it was not asked to hold; and no
// ATL action makes a place clear by keeping its object in the hand, so such a plan says nothing
// about BTs Update.
std::vector<atl::Atom> with_free_hand(std::vector<atl::Atom> conditions) {
  const bool about_hand = std::any_of(conditions.begin(), conditions.end(), [](const auto& a) {
    return a.name == "Holding" || a.name == "HandEmpty";
  });
  if (!about_hand) conditions.push_back({"HandEmpty", {}});
  return conditions;
}

// plan::search's outcome; BoundReached for a condition the world does not know.
plan::Outcome outcome_of(const atl::Library& library, const KinematicSimulator& from,
                         const std::vector<atl::Atom>& goals, const plan::Bounds& bounds) {
  try {
    return plan::search(library, from, with_free_hand(goals), bounds).outcome;
  } catch (const std::invalid_argument&) {
    return plan::Outcome::BoundReached;
  }
}

// The outcome of searching for `goals` from either world: NoPlan when one of them has none,
// Found when both have one, else BoundReached.
plan::Outcome joint_outcome(const atl::Library& library, const KinematicSimulator& a,
                            const KinematicSimulator& b, const std::vector<atl::Atom>& goals,
                            const plan::Bounds& bounds) {
  const plan::Outcome first = outcome_of(library, a, goals, bounds);
  if (first == plan::Outcome::NoPlan) return first;
  const plan::Outcome second = outcome_of(library, b, goals, bounds);
  if (second == plan::Outcome::NoPlan) return second;
  return first == plan::Outcome::Found && second == plan::Outcome::Found
             ? plan::Outcome::Found
             : plan::Outcome::BoundReached;
}

// Every goal is among `atoms`.
bool covers(const std::vector<atl::Atom>& atoms, const std::vector<atl::Atom>& goals) {
  return std::all_of(goals.begin(), goals.end(), [&](const atl::Atom& g) {
    return std::find(atoms.begin(), atoms.end(), g) != atoms.end();
  });
}

Naming naming_from(plan::Outcome outcome) {
  switch (outcome) {
    case plan::Outcome::NoPlan:
      return Naming::Right;
    case plan::Outcome::Found:
      return Naming::Wrong;
    case plan::Outcome::BoundReached:
      return Naming::Unverified;
  }
  return Naming::Unverified;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// "conflicting goals: A, B and C undo each other" -> {A, B, C}; empty when it does not read so.
std::vector<atl::Atom> conflicting_goals(const std::string& reason) {
  const std::string head = "conflicting goals: ", tail = " undo each other";
  if (!starts_with(reason, head) || reason.size() < head.size() + tail.size() ||
      reason.compare(reason.size() - tail.size(), tail.size(), tail))
    return {};
  const std::string list = reason.substr(head.size(), reason.size() - tail.size() - head.size());
  // Split at ", " and " and " outside the brackets of a condition.
  std::vector<std::string> parts;
  std::size_t from = 0;
  int depth = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    depth += list[i] == '(' ? 1 : list[i] == ')' ? -1 : 0;
    for (const std::string sep : {", ", " and "})
      if (depth == 0 && list.compare(i, sep.size(), sep) == 0) {
        parts.push_back(list.substr(from, i - from));
        from = i + sep.size();
      }
  }
  parts.push_back(list.substr(from));
  std::vector<atl::Atom> goals;
  try {
    for (const std::string& part : parts) goals.push_back(atl::parse_atom(part, "reason", 0));
  } catch (const InputError&) {
    return {};
  }
  return goals.size() >= 2 ? goals : std::vector<atl::Atom>{};
}

// "unachievable: C (why)" -> C; nullopt when it names no atom. `action` tells the form
// "unachievable: A failed 3 times (...)", which names an action rather than a condition.
std::optional<atl::Atom> unachievable_atom(const std::string& reason, bool& action) {
  const std::string head = "unachievable: ";
  const std::size_t close = reason.find(')');
  if (!starts_with(reason, head) || close == std::string::npos) return std::nullopt;
  action = reason.compare(close + 1, 8, " failed ") == 0;
  try {
    return atl::parse_atom(reason.substr(head.size(), close + 1 - head.size()), "reason", 0);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

std::string one_decimal(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", x);
  return text;
}

std::string texts(const std::vector<atl::Atom>& atoms) {
  std::string out;
  for (const atl::Atom& a : atoms) out += (out.empty() ? "" : ", ") + a.text();
  return out;
}

}  // namespace

Oracle::Oracle(const std::string& data_dir)
    : fixed_(atl::load_library(data_dir + "/atl/fixed_manipulator.yaml")),
      mobile_(atl::load_library(data_dir + "/atl/mobile_manipulator.yaml")),
      config_(world::load_simulator_config(data_dir + "/world/simulator.yaml")) {}

const atl::Library& Oracle::library(map::RobotKind kind) const {
  return kind == map::RobotKind::MobileManipulator ? mobile_ : fixed_;
}

KinematicSimulator Oracle::simulator(const RandomCase& c) const {
  return KinematicSimulator(c.map, config_, c.disturbances, c.seed);
}

CaseResult Oracle::check(const RandomCase& c, const plan::Bounds& bounds,
                         std::ostream* trace) const {
  const auto began = std::chrono::steady_clock::now();
  const atl::Library& atl = library(c.kind);
  KinematicSimulator sim = simulator(c);
  const KinematicSimulator initial = sim;
  AfterDisturbance watcher(sim);
  bt::Tree tree = update::initial_tree(atl, c.goals);
  update::Trace tracer(trace);
  CaseResult r;
  r.run =
      update::run(tree, sim, {atl, c.goals}, update::Bounds{}, trace ? &tracer : nullptr, &watcher);
  r.event = watcher.event();
  judge(c, watcher.after() ? *watcher.after() : initial, sim, bounds, r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return r;
}

void Oracle::judge(const RandomCase& c, const KinematicSimulator& start,
                   const KinematicSimulator& end, const plan::Bounds& bounds, CaseResult& r) const {
  const atl::Library& atl = library(c.kind);
  r.plan = plan::search(atl, start, with_free_hand(c.goals), bounds);
  const bool success = r.run.verdict == update::Verdict::Success;
  if (success && !all_hold(end, c.goals)) {
    fail(r, "success without the goals", "the run succeeded but not every goal holds");
    return;
  }
  switch (r.plan.outcome) {
    case plan::Outcome::Found:
      if (std::string why = replay(atl, start, r.plan.plan, c.goals); !why.empty())
        fail(r, "planner: plan does not replay", why);
      else if (!success)
        fail(r, "solvable: " + update::to_string(r.run.verdict),
             "the planner found a plan, the run did not succeed");
      else
        r.verdict_class = CaseClass::Solved;
      return;
    case plan::Outcome::NoPlan:
      judge_impossible(c, start, end, bounds, r);
      return;
    case plan::Outcome::BoundReached:
      // Solvable or not, a run may not end by a bound: it must succeed or say why it cannot.
      if (is_bound(r.run.verdict))
        fail(r, "unknown: " + update::to_string(r.run.verdict),
             "the planner could not decide, but no task may end by a bound");
      else
        r.verdict_class = CaseClass::Unknown;
      return;
  }
}

void Oracle::judge_impossible(const RandomCase& c, const KinematicSimulator& start,
                              const KinematicSimulator& end, const plan::Bounds& bounds,
                              CaseResult& r) const {
  const update::Verdict v = r.run.verdict;
  if (v == update::Verdict::Success) {
    fail(r, "impossible: success", "the planner proved there is no plan, yet the run succeeded");
    return;
  }
  if (v != update::Verdict::Unachievable && v != update::Verdict::ConflictingGoals) {
    fail(r, "impossible: " + update::to_string(v),
         "no plan exists: the verdict should be unachievable or conflicting_goals");
    return;
  }
  r.naming = naming_of(c, start, end, bounds, r.run);
  if (r.naming == Naming::Wrong) {
    fail(r, "impossible: " + update::to_string(v) + " names goals that can hold together",
         "the reason names no goals, or goals with a plan from the world after the disturbance "
         "and from the last one");
    return;
  }
  r.verdict_class = CaseClass::Impossible;
  if (!r.event) return;
  // Impossible after a disturbance: was it the disturbance, or had the run spoilt the task
  // before it? Only the second is a failure.
  const atl::Library& atl = library(c.kind);
  if (outcome_of(atl, simulator(c), c.goals, bounds) != plan::Outcome::Found) return;
  r.made_impossible_by_disturbance = solvable_just_before_disturbance(c, bounds);
  if (!r.made_impossible_by_disturbance)
    fail(r, "solvable at the start: the run spoilt it",
         "the goals had a plan at the start but none just before the disturbance");
}

Naming Oracle::naming_of(const RandomCase& c, const KinematicSimulator& start,
                         const KinematicSimulator& end, const plan::Bounds& bounds,
                         const update::Result& run) const {
  // Conditions that are all the goals need no search: the planner has just proved them
  // impossible together.
  const atl::Library& atl = library(c.kind);
  if (run.verdict == update::Verdict::ConflictingGoals) {
    const std::vector<atl::Atom> named = conflicting_goals(run.reason);
    if (named.empty()) return Naming::Wrong;
    if (covers(named, c.goals)) return Naming::Right;
    return naming_from(joint_outcome(atl, start, end, named, bounds));
  }
  bool action = false;
  const std::optional<atl::Atom> named = unachievable_atom(run.reason, action);
  if (!named) return Naming::Wrong;
  if (action) return Naming::Unverified;
  if (covers({*named}, c.goals)) return Naming::Right;
  const plan::Outcome alone = outcome_of(atl, start, {*named}, bounds);
  return alone == plan::Outcome::Found ? Naming::InContext : naming_from(alone);
}

// Runs the case again (it is deterministic) and searches from the world just before the
// disturbance; BoundReached counts as solvable, since nothing shows the run spoilt it.
bool Oracle::solvable_just_before_disturbance(const RandomCase& c,
                                              const plan::Bounds& bounds) const {
  const atl::Library& atl = library(c.kind);
  KinematicSimulator sim = simulator(c);
  BeforeDisturbance watcher(sim);
  bt::Tree tree = update::initial_tree(atl, c.goals);
  update::run(tree, sim, {atl, c.goals}, update::Bounds{}, nullptr, &watcher);
  return outcome_of(atl, watcher.before(), c.goals, bounds) != plan::Outcome::NoPlan;
}

std::string replay(const atl::Library& library, const KinematicSimulator& start,
                   const std::vector<atl::Atom>& plan, const std::vector<atl::Atom>& goals) {
  KinematicSimulator sim = start;
  for (const atl::Atom& action : plan) {
    const atl::Atom skill{library.find_action(action.name)->skill, action.args};
    bt::Status status = sim.start(skill);
    for (int tick = 0; status == bt::Status::Running && tick < 1000; ++tick)
      status = sim.resume(skill);
    if (status != bt::Status::Success) return action.text() + ": " + sim.failure_reason();
  }
  for (const atl::Atom& g : goals)
    if (!sim.holds(g)) return g.text() + " does not hold after the plan";
  return {};
}

std::string describe(const RandomCase& c, const CaseResult& r) {
  std::string line = "seed " + std::to_string(c.seed) + " " + kind_name(c.kind) + " | goals " +
                     goals_text(c.goals) + " | disturb ";
  const std::string d = disturbances_text(c.disturbances);
  line += d.empty() ? "none" : d;
  line += r.event ? " (" + *r.event + ")" : c.disturbances.empty() ? "" : " (did not apply)";
  line += " | planner " + plan::to_string(r.plan.outcome);
  if (r.plan.outcome == plan::Outcome::Found)
    line += ", " + std::to_string(r.plan.plan.size()) + " actions: " + texts(r.plan.plan);
  line += " | " + update::to_string(r.run.verdict) + ": " + r.run.reason;
  if (r.verdict_class == CaseClass::Failure) line += " | FAIL " + r.failure_kind;
  return line;
}

void Tally::add(const CaseResult& r) {
  ++cases;
  milliseconds.push_back(r.seconds * 1000);
  switch (r.plan.outcome) {
    case plan::Outcome::Found:
      ++solvable;
      break;
    case plan::Outcome::NoPlan:
      ++impossible;
      break;
    case plan::Outcome::BoundReached:
      ++unknown;
      break;
  }
  if (r.verdict_class == CaseClass::Solved) ++succeeded;
  if (r.verdict_class == CaseClass::Impossible) {
    ++right_verdict;
    if (r.naming == Naming::InContext) ++naming_in_context;
    if (r.naming == Naming::Unverified) ++naming_unverified;
    if (r.made_impossible_by_disturbance) ++by_disturbance;
  }
  if (r.verdict_class == CaseClass::Failure) ++failures[r.failure_kind];
}

std::string Tally::summary(const std::string& label) const {
  std::vector<double> ms = milliseconds;
  std::sort(ms.begin(), ms.end());
  int failed = 0;
  std::string kinds;
  for (const auto& [kind, n] : failures) {
    failed += n;
    kinds += (kinds.empty() ? ": " : ", ") + kind + " " + std::to_string(n);
  }
  return label + ": " + std::to_string(cases) + " cases | solvable " + std::to_string(solvable) +
         ", succeeded " + std::to_string(succeeded) + " | impossible " +
         std::to_string(impossible) + ", right verdict " + std::to_string(right_verdict) + " (" +
         std::to_string(naming_in_context) + " unachievable in context, " +
         std::to_string(naming_unverified) + " naming unverified, " +
         std::to_string(by_disturbance) + " made impossible by the disturbance) | bound " +
         std::to_string(unknown) + " skipped | failures " + std::to_string(failed) + kinds +
         " | median " + (ms.empty() ? "-" : one_decimal(ms[ms.size() / 2])) + " ms, max " +
         (ms.empty() ? "-" : one_decimal(ms.back())) + " ms";
}

std::string to_string(CaseClass c) {
  switch (c) {
    case CaseClass::Solved:
      return "solved";
    case CaseClass::Impossible:
      return "impossible";
    case CaseClass::Unknown:
      return "unknown";
    case CaseClass::Failure:
      return "failure";
  }
  return "?";
}

std::string to_string(Naming n) {
  switch (n) {
    case Naming::NotChecked:
      return "not checked";
    case Naming::Right:
      return "right";
    case Naming::InContext:
      return "in context";
    case Naming::Unverified:
      return "unverified";
    case Naming::Wrong:
      return "wrong";
  }
  return "?";
}

}  // namespace llmbt_test
