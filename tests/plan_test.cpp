// The reference planner (src/plan/): plans on both shipped scenes that replay to the goals on a
// fresh simulator, shortest plans, a proof that none exists on small impossible worlds, the
// bounds, and `llmbt plan` on the command line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "llmbt/atl/atl.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/plan/plan.hpp"
#include "llmbt/world/simulator.hpp"

namespace llmbt {
namespace {

std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

// A fixed arm before a table with three slots, boxes on the first two, and a second table out
// of the arm's reach.
constexpr const char* kTinyWorld = R"(<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="tiny" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.3" y="0" z="-0.7" size_x="0.3" size_y="0.5" size_z="0.7"/>
  <location id="slot_a" name="slot a" kind="slot" parent="table" x="0.3" y="0.15" z="0" size_x="0.1" size_y="0.1" size_z="0.1"/>
  <location id="slot_b" name="slot b" kind="slot" parent="table" x="0.3" y="0" z="0" size_x="0.1" size_y="0.1" size_z="0.1"/>
  <location id="slot_c" name="slot c" kind="slot" parent="table" x="0.3" y="-0.15" z="0" size_x="0.1" size_y="0.1" size_z="0.1"/>
  <location id="far_table" name="far table" kind="furniture" x="2" y="0" z="-0.7" size_x="0.3" size_y="0.3" size_z="0.7"/>
  <location id="far_slot" name="far slot" kind="slot" parent="far_table" x="2" y="0" z="0" size_x="0.1" size_y="0.1" size_z="0.1"/>
  <object id="box_1" name="box" color="red" shape="cube" x="0.3" y="0.15" z="0.025" size_x="0.05" size_y="0.05" size_z="0.05" on="slot_a"/>
  <object id="box_2" name="box" color="blue" shape="cube" x="0.3" y="0" z="0.025" size_x="0.05" size_y="0.05" size_z="0.05" on="slot_b"/>
</semantic_map>
)";

struct Scene {
  map::SemanticMap map;
  atl::Library library;
  world::SimulatorConfig config;

  world::KinematicSimulator world() const { return world::KinematicSimulator(map, config); }
};

Scene scene_of(map::SemanticMap m) {
  atl::Library library = atl::load_library(data("atl/" + map::to_string(m.robot.kind) + ".yaml"));
  return {std::move(m), std::move(library),
          world::load_simulator_config(data("world/simulator.yaml"))};
}

Scene shipped(const std::string& name) {
  return scene_of(map::read_map_file(data("scenes/" + name + ".xml")));
}

Scene tiny() { return scene_of(map::parse_map(kTinyWorld, "tiny")); }

std::vector<atl::Atom> goals(const std::string& text) { return atl::parse_atoms(text, "test", 0); }

std::vector<std::string> texts(const std::vector<atl::Atom>& atoms) {
  std::vector<std::string> out;
  for (const auto& a : atoms) out.push_back(a.text());
  return out;
}

// Runs the plan on a fresh simulator of the scene, each action's skill to its end; returns
// the first action that failed, or "" when the goals then hold.
std::string replay(const Scene& s, const std::vector<atl::Atom>& plan,
                   const std::vector<atl::Atom>& wanted) {
  world::KinematicSimulator sim = s.world();
  for (const atl::Atom& action : plan) {
    const atl::Atom skill{s.library.find_action(action.name)->skill, action.args};
    bt::Status status = sim.start(skill);
    for (int tick = 0; status == bt::Status::Running && tick < 1000; ++tick)
      status = sim.resume(skill);
    if (status != bt::Status::Success) return action.text() + ": " + sim.failure_reason();
  }
  for (const atl::Atom& g : wanted)
    if (!sim.holds(g)) return g.text() + " does not hold after the plan";
  return {};
}

plan::Result expect_found(const Scene& s, const std::string& goal_text,
                          const plan::Bounds& bounds = {}) {
  const plan::Result r = plan::search(s.library, s.world(), goals(goal_text), bounds);
  EXPECT_EQ(r.outcome, plan::Outcome::Found) << goal_text << ": " << r.bound;
  EXPECT_EQ(replay(s, r.plan, goals(goal_text)), "") << goal_text;
  return r;
}

TEST(Plan, CargoOneGoalTakesOneMoveAway) {
  // MoveAway carries whatever stands on a spot to a free one in one action: no plan is shorter.
  const plan::Result r = expect_found(shipped("cargo_sorting"), "On(object_1, position_12)");
  EXPECT_EQ(texts(r.plan),
            (std::vector<std::string>{"MoveAway(object_1, position_1, position_12)"}));
  EXPECT_GT(r.states, 2u);
  EXPECT_GE(r.generated, r.states - 1);
  EXPECT_EQ(texts(expect_found(shipped("cargo_sorting"), "Holding(object_1)").plan),
            (std::vector<std::string>{"Pick(object_1)"}));
}

TEST(Plan, CargoSeveralGoalsAndAnAreaReplayToTheGoals) {
  const Scene cargo = shipped("cargo_sorting");
  EXPECT_EQ(expect_found(cargo, "On(object_1, position_12); On(object_3, position_22)").plan.size(),
            2u);
  EXPECT_EQ(expect_found(cargo, "On(object_2, layer_3); Holding(object_1)").plan.size(), 2u);
}

TEST(Plan, HouseholdDrivesToTheMilkAndPicksIt) {
  const Scene house = shipped("household_service");
  const plan::Result r = expect_found(house, "Holding(milk)");
  ASSERT_EQ(r.plan.size(), 2u);
  EXPECT_EQ(r.plan[0].name, "MoveTo");
  EXPECT_EQ(r.plan[1].text(), "Pick(milk)");
  EXPECT_EQ(expect_found(house, "On(milk, desk)").plan.size(), 2u);
}

TEST(Plan, GoalsThatHoldAlreadyNeedNoAction) {
  const plan::Result r = expect_found(tiny(), "On(box_1, slot_a); HandEmpty()");
  EXPECT_TRUE(r.plan.empty());
  EXPECT_EQ(r.states, 1u);
}

TEST(Plan, ATakenSlotIsClearedFirst) {
  const plan::Result r = expect_found(tiny(), "On(box_1, slot_b)");
  EXPECT_EQ(texts(r.plan), (std::vector<std::string>{"MoveAway(box_2, slot_b, slot_c)",
                                                     "MoveAway(box_1, slot_a, slot_b)"}));
}

TEST(Plan, WithoutMoveAwayTheShortestPlanPicksAndPlacesTwice) {
  Scene s = tiny();
  std::erase_if(s.library.actions, [](const atl::ActionTemplate& t) {
    return t.name == "MoveAway" || t.name == "Unblock";
  });
  const plan::Result r = expect_found(s, "On(box_1, slot_b)");
  ASSERT_EQ(r.plan.size(), 4u) << testing::PrintToString(texts(r.plan));
  EXPECT_EQ(r.plan[0].text(), "Pick(box_2)");
  EXPECT_EQ(r.plan[2].text(), "Pick(box_1)");
}

TEST(Plan, TwoBoxesOnOneSlotIsProvenImpossible) {
  const Scene s = tiny();
  const plan::Result r =
      plan::search(s.library, s.world(), goals("On(box_1, slot_c); On(box_2, slot_c)"));
  EXPECT_EQ(r.outcome, plan::Outcome::NoPlan);
  EXPECT_TRUE(r.plan.empty());
  EXPECT_EQ(r.expanded, r.states);  // every state reached was expanded
  EXPECT_LT(r.states, 100u);
}

TEST(Plan, APlaceOutOfReachIsProvenImpossible) {
  const Scene s = tiny();
  EXPECT_EQ(plan::search(s.library, s.world(), goals("On(box_1, far_slot)")).outcome,
            plan::Outcome::NoPlan);
}

TEST(Plan, TheStateBoundStopsTheSearch) {
  const Scene cargo = shipped("cargo_sorting");
  plan::Bounds bounds;
  bounds.max_states = 5;
  const plan::Result r =
      plan::search(cargo.library, cargo.world(), goals("On(object_1, position_12)"), bounds);
  EXPECT_EQ(r.outcome, plan::Outcome::BoundReached);
  EXPECT_EQ(r.bound, "max_states");
  EXPECT_EQ(r.states, 5u);
}

TEST(Plan, TheDepthBoundLeavesDeeperPlansUnknown) {
  const Scene s = tiny();
  plan::Bounds bounds;
  bounds.max_depth = 1;
  const plan::Result r = plan::search(s.library, s.world(), goals("On(box_1, slot_b)"), bounds);
  EXPECT_EQ(r.outcome, plan::Outcome::BoundReached);
  EXPECT_EQ(r.bound, "max_depth");
  bounds.max_depth = 2;
  EXPECT_EQ(plan::search(s.library, s.world(), goals("On(box_1, slot_b)"), bounds).outcome,
            plan::Outcome::Found);
}

TEST(Plan, SearchLeavesTheStartAsItWas) {
  const Scene s = tiny();
  const world::KinematicSimulator start = s.world();
  const std::string before = plan::state_key(start.observe());
  expect_found(s, "On(box_1, slot_c)");
  plan::search(s.library, start, goals("On(box_1, slot_c)"));
  EXPECT_EQ(plan::state_key(start.observe()), before);
}

TEST(Plan, CandidatesAreTheGroundingsWhoseWhereAndPreHold) {
  const Scene s = tiny();
  world::KinematicSimulator sim = s.world();
  const std::vector<std::string> empty_hand = texts(plan::candidate_actions(s.library, sim));
  EXPECT_EQ(std::count(empty_hand.begin(), empty_hand.end(), "Pick(box_1)"), 1);
  EXPECT_EQ(std::count(empty_hand.begin(), empty_hand.end(), "MoveAway(box_2, slot_b, slot_c)"), 1);
  for (const std::string& a : empty_hand) {
    EXPECT_NE(a.rfind("Place", 0), 0u) << a;                // nothing is held
    EXPECT_EQ(a.find("far_slot"), std::string::npos) << a;  // out of reach
  }
  ASSERT_EQ(replay(s, {atl::parse_atom("Pick(box_1)", "", 0)}, {}), "");
}

TEST(Plan, StateKeyIgnoresHowAStateWasReached) {
  const Scene s = tiny();
  world::KinematicSimulator sim = s.world();
  const std::string start = plan::state_key(sim.observe());
  auto run = [&sim](const char* skill) {
    const atl::Atom a = atl::parse_atom(skill, "", 0);
    bt::Status status = sim.start(a);
    while (status == bt::Status::Running) status = sim.resume(a);
    ASSERT_EQ(status, bt::Status::Success) << sim.failure_reason();
  };
  run("Pick(box_1)");
  EXPECT_NE(plan::state_key(sim.observe()), start);
  run("Place(box_1, slot_a)");
  EXPECT_EQ(plan::state_key(sim.observe()), start);
}

class PlanCli : public llmbt_test::CliTest {};

TEST_F(PlanCli, PrintsTheStepsAndASummary) {
  const llmbt_test::Outcome r =
      run("plan --scene cargo_sorting --goals 'On(object_1, position_12); On(object_3, layer_3)'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(
      r.out.rfind("1. MoveAway(object_1, position_1, position_12)\n2. MoveAway(object_3, ", 0), 0u)
      << r.out;
  EXPECT_NE(r.out.find("\nplan: 2 actions (no shorter plan exists); "), std::string::npos) << r.out;
}

TEST_F(PlanCli, JsonSaysFoundOrNoPlan) {
  const llmbt_test::Outcome found =
      run("plan --scene cargo_sorting --goals 'Holding(object_1)' --json");
  EXPECT_EQ(found.exit_code, 0) << found.err;
  const auto j = nlohmann::json::parse(found.out);
  EXPECT_EQ(j["status"], "found");
  EXPECT_EQ(j["plan"], nlohmann::json({"Pick(object_1)"}));
  EXPECT_EQ(j["length"], 1);
  EXPECT_GE(j["states"].get<int>(), 2);
  EXPECT_EQ(j["bound"], nullptr);

  const std::string map = file("tiny.xml", kTinyWorld);
  const llmbt_test::Outcome none =
      run("plan --scene " + map + " --goals 'On(box_1, far_slot)' --json");
  EXPECT_EQ(none.exit_code, 1) << none.err;
  EXPECT_EQ(nlohmann::json::parse(none.out)["status"], "no_plan");
}

TEST_F(PlanCli, SaysWhenNoPlanExistsOrTheBoundCameFirst) {
  const std::string map = file("tiny.xml", kTinyWorld);
  const llmbt_test::Outcome none = run("plan --scene " + map + " --goals 'On(box_1, far_slot)'");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.out.find("no plan: the "), std::string::npos) << none.out;
  EXPECT_NE(none.out.find(" reachable states were searched and none satisfies the goals"),
            std::string::npos)
      << none.out;
  const llmbt_test::Outcome cut =
      run("plan --scene cargo_sorting --goals 'On(object_1, position_12)' --max-states 3");
  EXPECT_EQ(cut.exit_code, 1);
  EXPECT_EQ(cut.out, "no plan found within 3 states (bound reached)\n");
}

TEST_F(PlanCli, BadInputIsExitTwoWithOneLine) {
  for (const std::string& args :
       {std::string("plan --scene cargo_sorting --goals 'Fly(object_1)'"),
        std::string("plan --scene cargo_sorting --goals 'On(object_1, object_2)'"),
        std::string("plan --scene nowhere --goals 'HandEmpty()'"),
        std::string("plan --scene cargo_sorting --goals ''"),
        std::string("plan --scene cargo_sorting --goals 'HandEmpty()' --max-states 0")}) {
    const llmbt_test::Outcome r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  }
}

}  // namespace
}  // namespace llmbt
