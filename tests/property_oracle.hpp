#pragma once
// The property of BTs Update that the reference planner decides, checked on one case
// (tests/random_world.hpp): run llmbt on the case, take the world as it was right after the
// disturbance (or at the start when none applied), and search it with plan::search for the same
// goals (and the hand free at the end, unless a goal is about the hand). Where the planner finds
// a plan, the run must end in success; where it proves there is
// none, the run must end `unachievable` or `conflicting_goals`, naming conditions that indeed
// cannot hold. A planner bound leaves the case unknown, but even then the run may not end by a
// bound of its own (no_progress, a tick, expansion or time limit): neither answer allows it.
//
//   llmbt_test::Oracle oracle(LLMBT_DATA);
//   const llmbt_test::RandomCase c = llmbt_test::random_case(kind, seed);
//   const llmbt_test::CaseResult r = oracle.check(c, bounds);
//   if (r.verdict_class == llmbt_test::CaseClass::Failure) std::cout << describe(c, r);

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/plan/plan.hpp"
#include "llmbt/update/update_loop.hpp"
#include "llmbt/world/simulator.hpp"
#include "random_world.hpp"

namespace llmbt_test {

enum class CaseClass {
  Solved,      // the planner found a plan and the run succeeded
  Impossible,  // the planner proved there is none and the run named conditions that cannot hold
  Unknown,     // a planner bound stopped the search, and the run ended with an answer: skipped
  Failure,     // the property does not hold
};

// How a verdict of an impossible task names its conditions.
enum class Naming {
  NotChecked,  // the case is not an impossible one with the right kind of verdict
  Right,       // the named conditions have no plan (alone, or the named goals together)
  // `unachievable: C` where C alone has a plan: C was judged where the run needed it (a spot
  // to clear when every other spot is taken), which the planner cannot check on its own.
  InContext,
  Unverified,  // a bound stopped the check, or the reason names an action that failed
  Wrong,       // conflicting goals that can hold together, or a reason that names nothing
};

struct CaseResult {
  CaseClass verdict_class = CaseClass::Unknown;
  // The kind of failure, for grouping ("solvable: no_progress", "success without the goals",
  // ...), then why; both empty unless Failure.
  std::string failure_kind, failure;
  Naming naming = Naming::NotChecked;
  std::optional<std::string> event;  // "tick 7: obstacle_1 appeared on table_slot_2"
  // Impossible cases: the task had a plan at the start and just before the disturbance, so
  // the disturbance made it impossible (not the run, nor the task itself).
  bool made_impossible_by_disturbance = false;
  plan::Result plan;  // from the world after the disturbance, or the start
  update::Result run;
  double seconds = 0;  // the whole check
};

class Oracle {
 public:
  // Loads data/atl/<robot kind>.yaml and data/world/simulator.yaml from `data_dir`.
  explicit Oracle(const std::string& data_dir);

  // Runs the case with update::Bounds{} and checks it against the planner (`bounds`). With
  // `trace`, the run's JSON-lines trace goes there.
  CaseResult check(const RandomCase& c, const plan::Bounds& bounds,
                   std::ostream* trace = nullptr) const;

  const atl::Library& library(map::RobotKind kind) const;
  const world::SimulatorConfig& config() const { return config_; }

  // The simulator of the case, as `llmbt run --scene MAP --disturb D --seed SEED` makes it.
  world::KinematicSimulator simulator(const RandomCase& c) const;

 private:
  void judge(const RandomCase& c, const world::KinematicSimulator& start,
             const world::KinematicSimulator& end, const plan::Bounds& bounds, CaseResult& r) const;
  void judge_impossible(const RandomCase& c, const world::KinematicSimulator& start,
                        const world::KinematicSimulator& end, const plan::Bounds& bounds,
                        CaseResult& r) const;
  Naming naming_of(const RandomCase& c, const world::KinematicSimulator& start,
                   const world::KinematicSimulator& end, const plan::Bounds& bounds,
                   const update::Result& run) const;
  bool solvable_just_before_disturbance(const RandomCase& c, const plan::Bounds& bounds) const;

  atl::Library fixed_, mobile_;
  world::SimulatorConfig config_;
};

// Runs `plan` on a copy of `start`, each action's skill to its end; "" when every action
// succeeds and the goals then hold, else what went wrong.
std::string replay(const atl::Library& library, const world::KinematicSimulator& start,
                   const std::vector<atl::Atom>& plan, const std::vector<atl::Atom>& goals);

// One line: seed, robot kind, goals, disturbance and when it applied, the planner's outcome
// and plan length, the verdict and its reason, and the failure when there is one.
std::string describe(const RandomCase& c, const CaseResult& r);

// The counts of a batch of cases, for the summary lines of the test and of the soak.
struct Tally {
  int cases = 0;
  int solvable = 0, succeeded = 0;        // the planner found a plan; the run succeeded too
  int impossible = 0, right_verdict = 0;  // it proved none; the run named what cannot hold
  int naming_in_context = 0;              // of the right verdicts: see Naming::InContext
  int naming_unverified = 0;              // of the right verdicts: a bound stopped the check
  int by_disturbance = 0;                 // impossible cases a disturbance made impossible
  int unknown = 0;                        // a planner bound: skipped
  std::map<std::string, int> failures;    // by failure kind
  std::vector<double> milliseconds;       // per case

  void add(const CaseResult& r);
  // "fixed: 300 cases | solvable 250, succeeded 248 | impossible 20, right verdict 19 (...) |
  // bound 30 skipped | failures 3: solvable: no_progress 2, ... | median 4.1 ms, max 80 ms"
  std::string summary(const std::string& label) const;
};

std::string to_string(CaseClass c);
std::string to_string(Naming n);

}  // namespace llmbt_test
