// Property tests of BTs Update against the reference planner (issue 16): random worlds for both
// robot kinds, random goal sets and random disturbances (tests/random_world.hpp). Where the
// planner finds a plan from the world after the disturbance, the run must succeed; where it
// proves there is none, the run must end `unachievable` or `conflicting_goals` naming
// conditions that cannot hold (tests/property_oracle.hpp). Every failing case is printed with
// the command that reproduces it; bench/property_soak.cpp runs more cases.
//
// The cases BTs Update is known to fail are listed in tests/data/property_known_failures.txt
// (docs/verdicts.md says which kinds they are). The list only shrinks: a case not in it that
// fails, and a case in it that passes, both fail the test.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "llmbt/map/map_xml.hpp"
#include "llmbt/update/expand.hpp"
#include "property_oracle.hpp"
#include "random_world.hpp"

namespace llmbt_test {
namespace {

// The sanitizer build is some ten times slower: it runs a twenty-fifth of the cases (the
// release build all of them), which keeps CI under 40 minutes.
#if defined(__SANITIZE_ADDRESS__)
constexpr std::uint64_t kShare = 25;
#else
constexpr std::uint64_t kShare = 1;
#endif

const Oracle& oracle() {
  static const Oracle o(LLMBT_DATA);
  return o;
}

// Small enough for some 20 ms a fixed-arm case and 80 ms a mobile one, most of it spent
// proving that no plan exists or reaching the bound (a mobile robot's states are many: every
// MoveTo stops somewhere else). The soak looks further.
plan::Bounds planner_bounds(map::RobotKind kind) {
  plan::Bounds b;
  b.max_states = kind == map::RobotKind::MobileManipulator ? 1000 : 1500;
  return b;
}

// --- the generator ------------------------------------------------------------------------------

TEST(RandomWorld, GivesValidCasesThatRepeatForASeed) {
  for (map::RobotKind kind :
       {map::RobotKind::FixedManipulator, map::RobotKind::MobileManipulator}) {
    const atl::Library& atl = oracle().library(kind);
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
      const RandomCase c = random_case(kind, seed);
      const RandomCase again = random_case(kind, seed);
      EXPECT_EQ(map::write_map(c.map), map::write_map(again.map)) << seed;
      EXPECT_EQ(goals_text(c.goals), goals_text(again.goals)) << seed;
      EXPECT_EQ(disturbances_text(c.disturbances), disturbances_text(again.disturbances));
      // What `llmbt run --scene MAP --goals G` accepts.
      const map::SemanticMap reread = map::parse_map(map::write_map(c.map), "written");
      ASSERT_FALSE(c.goals.empty()) << seed;
      EXPECT_LE(c.goals.size(), 4u) << seed;
      for (const atl::Atom& g : c.goals) EXPECT_NO_THROW(atl.check_goal(g, &reread, "goals", 0));
      EXPECT_LE(c.disturbances.size(), 1u);
      EXPECT_NO_THROW(oracle().simulator(c)) << seed;
    }
  }
}

TEST(RandomWorld, FixedWorldsHideSomeObjectsAndPutSomeOutOfReach) {
  int hidden = 0, out_of_reach = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const RandomCase c = random_case(map::RobotKind::FixedManipulator, seed);
    const world::KinematicSimulator sim = oracle().simulator(c);
    for (const map::Object& o : c.map.objects) {
      hidden += !sim.holds({"Reachable", {o.id}});
      out_of_reach += !sim.holds({"Near", {o.id}});
    }
  }
  // Blocking and reach are what the worlds are for; both must occur, and not everywhere.
  EXPECT_GT(hidden, 20);
  EXPECT_GT(out_of_reach, 5);
  EXPECT_LT(hidden + out_of_reach, 300);
}

// --- the property -------------------------------------------------------------------------------

// "fixed 214" -> known to fail; '#' starts a comment.
const std::set<std::string>& known_failures() {
  static const std::set<std::string> known = [] {
    std::set<std::string> out;
    std::ifstream in(std::string(LLMBT_TEST_DATA) + "/property_known_failures.txt");
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream fields(line.substr(0, line.find('#')));
      std::string kind, seed;
      if (fields >> kind >> seed) out.insert(kind + " " + seed);
    }
    return out;
  }();
  return known;
}

struct Slice {
  map::RobotKind kind;
  std::uint64_t first_seed;
  std::uint64_t count;
};

void PrintTo(const Slice& s, std::ostream* os) {
  *os << kind_name(s.kind) << " seeds " << s.first_seed << " to " << s.first_seed + s.count - 1;
}

std::string slice_name(const testing::TestParamInfo<Slice>& info) {
  return kind_name(info.param.kind) + "_seeds_" + std::to_string(info.param.first_seed);
}

class Property : public testing::TestWithParam<Slice> {};

TEST_P(Property, RunsEndAsThePlannerSays) {
  const Slice s = GetParam();
  Tally tally;
  for (std::uint64_t seed = s.first_seed; seed < s.first_seed + s.count / kShare; ++seed) {
    const RandomCase c = random_case(s.kind, seed);
    const CaseResult r = oracle().check(c, planner_bounds(s.kind));
    tally.add(r);
    const bool known = known_failures().count(kind_name(s.kind) + " " + std::to_string(seed)) != 0;
    const std::string reproduce = "\n  reproduce: llmbt_property_soak " + std::to_string(seed) +
                                  " 1 --kind " + kind_name(s.kind) + " --max-states " +
                                  std::to_string(planner_bounds(s.kind).max_states) +
                                  " --out /tmp/llmbt_property";
    if (known)
      EXPECT_EQ(r.verdict_class, CaseClass::Failure)
          << describe(c, r) << "\n  now passes: remove it from property_known_failures.txt";
    else
      EXPECT_NE(r.verdict_class, CaseClass::Failure)
          << describe(c, r) << "\n  " << r.failure << reproduce;
  }
  std::cout << tally.summary(kind_name(s.kind) + " seeds " + std::to_string(s.first_seed) + "+")
            << std::endl;
}

std::vector<Slice> slices(map::RobotKind kind, int parts, std::uint64_t per_part) {
  std::vector<Slice> out;
  for (int i = 0; i < parts; ++i)
    out.push_back({kind, 1 + static_cast<std::uint64_t>(i) * per_part, per_part});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Fixed, Property,
                         testing::ValuesIn(slices(map::RobotKind::FixedManipulator, 12, 250)),
                         slice_name);
INSTANTIATE_TEST_SUITE_P(Mobile, Property,
                         testing::ValuesIn(slices(map::RobotKind::MobileManipulator, 8, 75)),
                         slice_name);

// --- Near(P) plus an On elsewhere, under every kind of disturbance ------------------------------

struct NearAndOn {
  std::string goals;
  std::string disturbance;
};

std::string near_and_on_name(const testing::TestParamInfo<NearAndOn>& info) {
  std::string name = std::to_string(info.index) + "_" + info.param.disturbance;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

void PrintTo(const NearAndOn& p, std::ostream* os) { *os << p.goals << " with " << p.disturbance; }

class NearPlusOn : public testing::TestWithParam<NearAndOn> {};

// Counts the disturbances that happened.
class EventCounter : public update::Observer {
 public:
  void on_event(std::uint64_t, const world::WorldEvent&) override { ++events; }
  int events = 0;
};

struct HouseholdRun {
  update::Result result;
  int disturbances = 0;
  std::vector<std::string> unmet;  // goals that do not hold at the end
};

HouseholdRun run_household(const std::string& goal_text, const std::string& disturbance) {
  const map::SemanticMap house =
      map::read_map_file(std::string(LLMBT_DATA) + "/scenes/household_service.xml");
  const atl::Library& atl = oracle().library(map::RobotKind::MobileManipulator);
  const std::vector<atl::Atom> goals = atl::parse_atoms(goal_text, "goals", 0);
  world::KinematicSimulator sim(house, oracle().config(),
                                world::parse_disturbances(disturbance, "disturb"), 1);
  bt::Tree tree = update::initial_tree(atl, goals);
  EventCounter events;
  HouseholdRun run;
  run.result = update::run(tree, sim, {atl, goals}, update::Bounds{}, nullptr, &events);
  run.disturbances = events.events;
  for (const atl::Atom& g : goals)
    if (!sim.holds(g)) run.unmet.push_back(g.text());
  return run;
}

TEST_P(NearPlusOn, Succeeds) {
  const HouseholdRun run = run_household(GetParam().goals, GetParam().disturbance);
  EXPECT_EQ(run.disturbances, 1) << "the disturbance did not happen";
  EXPECT_EQ(run.result.verdict, update::Verdict::Success) << run.result.reason;
  EXPECT_TRUE(run.unmet.empty()) << testing::PrintToString(run.unmet);
}

// The one kind no robot can undo.
TEST(NearPlusOnHousehold, ARemovedObjectEndsUnachievable) {
  for (const char* goals : {"Near(bar); On(milk, table)", "On(milk, table); Near(bar)"}) {
    const HouseholdRun run = run_household(goals, "remove:milk@done:Pick");
    EXPECT_EQ(run.disturbances, 1) << goals;
    EXPECT_EQ(run.result.verdict, update::Verdict::Unachievable)
        << goals << ": " << run.result.reason;
  }
}

// Each kind that can apply to these goals, at the moments that matter: before the pick, while
// carrying, at the set-down, after it (a person takes the milk away again) and at the door.
std::vector<NearAndOn> near_and_on_cases() {
  const std::vector<std::string> milk{
      "drop:milk@start:PlaceIn",     "drop@tick:1",
      "obstacle_on:table@done:Pick", "cover:milk@tick:1",
      "block:milk@tick:1",           "move:milk@tick:1",
      "move:milk@done:PlaceIn",      "move:milk>bar_position_4@done:PlaceIn"};
  const std::vector<std::string> juice{"close:fridge@done:OpenDoor", "drop:juice@start:PlaceIn",
                                       "block:juice@done:OpenDoor"};
  std::vector<NearAndOn> out;
  for (const std::string& d : milk) {
    out.push_back({"Near(bar); On(milk, table)", d});
    out.push_back({"On(milk, table); Near(bar)", d});
  }
  for (const std::string& d : juice) {
    out.push_back({"Near(bar); On(juice, table)", d});
    out.push_back({"On(juice, table); Near(bar)", d});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Household, NearPlusOn, testing::ValuesIn(near_and_on_cases()),
                         near_and_on_name);

}  // namespace
}  // namespace llmbt_test
