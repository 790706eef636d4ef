// Whole runs on the kinematic simulator of both scenes: every disturbance kind is recovered
// from by the tree alone, the unsolvable one ends in a clear failure within the bounds, and
// random disturbances over many seeds end in Success.
#include <gtest/gtest.h>

#include <sstream>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/update/update_loop.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"

namespace llmbt {
namespace {

std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

struct Outcome {
  update::Result result;
  std::vector<std::string> not_applied;
  map::SemanticMap final_map;
};

Outcome run_map(const map::SemanticMap& m, const std::string& goals_text,
                const std::vector<world::Disturbance>& disturbances,
                const update::Bounds& bounds = {}, update::Trace* trace = nullptr) {
  const atl::Library lib = atl::load_library(data("atl/" + map::to_string(m.robot.kind) + ".yaml"));
  const auto goals = atl::parse_atoms(goals_text, "goals", 0);
  world::KinematicSimulator sim(m, world::load_simulator_config(data("world/simulator.yaml")),
                                disturbances, 7);
  bt::Tree tree = update::initial_tree(lib, goals);
  Outcome out{update::run(tree, sim, update::Task{lib, goals}, bounds, trace), {}, {}};
  out.not_applied = sim.pending_disturbances();
  out.final_map = sim.observe();
  return out;
}

Outcome run_scene(const std::string& scene, const std::string& goals_text,
                  const std::vector<world::Disturbance>& disturbances) {
  return run_map(map::read_map_file(data("scenes/" + scene + ".xml")), goals_text, disturbances);
}

struct Case {
  const char* scene;
  const char* goals;
  const char* disturbance;
};

class Recovers : public ::testing::TestWithParam<Case> {};

TEST_P(Recovers, FromTheDisturbance) {
  const Case& c = GetParam();
  const Outcome out = run_scene(c.scene, c.goals, world::parse_disturbances(c.disturbance, "test"));
  EXPECT_EQ(out.result.verdict, update::Verdict::Success) << out.result.reason;
  EXPECT_TRUE(out.not_applied.empty()) << out.not_applied.front();
  EXPECT_NO_THROW(map::validate(out.final_map, "final"));
}

constexpr const char* kCargoGoals = "On(object_1, position_12); On(object_3, position_22)";
constexpr const char* kHouseGoals = "On(milk, desk); On(juice, desk)";

INSTANTIATE_TEST_SUITE_P(
    Scenes, Recovers,
    ::testing::Values(
        Case{"cargo_sorting", kCargoGoals, "drop@start:Place"},
        Case{"cargo_sorting", "On(object_1, position_12)", "obstacle_on:position_12@start:Place"},
        Case{"cargo_sorting", kCargoGoals, "cover:object_3@tick:1"},
        Case{"cargo_sorting", kCargoGoals, "block:object_3@tick:1"},
        Case{"cargo_sorting", kCargoGoals, "move:object_1@done:Place"},
        Case{"cargo_sorting", kCargoGoals, "drop@start:Place,obstacle_on:position_22@start:Pick"},
        Case{"household_service", kHouseGoals, "drop@start:MoveTo"},
        Case{"household_service", kHouseGoals, "block:milk@tick:1"},
        Case{"household_service", kHouseGoals, "cover:milk@tick:1"},
        Case{"household_service", kHouseGoals, "close:fridge@done:OpenDoor"},
        Case{"household_service", kHouseGoals, "move:milk@done:PlaceIn"},
        Case{"household_service", "On(milk, table_position_6)",
             "obstacle_on:table_position_6@start:Pick"}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string name = std::string(info.param.scene) + "_" + info.param.disturbance;
      for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

TEST(Unsolvable, ARemovedObjectEndsTheTaskNamingTheCondition) {
  for (const auto& [scene, goals, spec] :
       {Case{"cargo_sorting", "On(object_1, position_12)", "remove:object_1@start:Place"},
        Case{"household_service", "On(milk, desk)", "remove:milk@tick:1"}}) {
    const Outcome out = run_scene(scene, goals, world::parse_disturbances(spec, "test"));
    EXPECT_EQ(out.result.verdict, update::Verdict::Unachievable)
        << scene << ": " << out.result.reason;
    EXPECT_EQ(out.result.reason.rfind("unachievable: ", 0), 0u) << out.result.reason;
    EXPECT_NE(out.result.reason.find("is not in the world"), std::string::npos)
        << out.result.reason;
    EXPECT_LT(out.result.ticks, 100u);
  }
}

// Random disturbances: many seeds, each drawing one disturbance that fits the goals.
TEST(RandomDisturbances, AreRecoveredFromOverManySeeds) {
  for (const auto& [scene, goals] :
       {std::pair{"cargo_sorting", kCargoGoals}, std::pair{"household_service", kHouseGoals}}) {
    const map::SemanticMap m = map::read_map_file(data(std::string("scenes/") + scene + ".xml"));
    const auto goal_atoms = atl::parse_atoms(goals, "goals", 0);
    const atl::Library lib =
        atl::load_library(data("atl/" + map::to_string(m.robot.kind) + ".yaml"));
    for (std::uint64_t seed = 1; seed <= 25; ++seed) {
      const world::Disturbance d = world::random_disturbance(m, lib, goal_atoms, seed);
      const Outcome out = run_scene(scene, goals, {d});
      EXPECT_EQ(out.result.verdict, update::Verdict::Success)
          << scene << " seed " << seed << " " << world::to_string(d) << ": " << out.result.reason;
    }
  }
}

// A fixed arm at the origin and a table in front of it holding `body`: slots and objects.
map::SemanticMap table_with(const std::string& body) {
  return map::parse_map(
      R"(<semantic_map version="1" scene="table" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.4" y="0" z="-0.7" size_x="0.35" size_y="0.7" size_z="0.7"/>
)" + body +
          "</semantic_map>\n",
      "table.xml");
}

std::string slot(const std::string& id, double x, double y) {
  return "  <location id=\"" + id + "\" name=\"" + id + "\" kind=\"slot\" parent=\"table\" x=\"" +
         std::to_string(x) + "\" y=\"" + std::to_string(y) +
         "\" z=\"0\" size_x=\"0.1\" size_y=\"0.1\" size_z=\"0.12\"/>\n";
}

// Four slots in two rows, seen from the arm: what stands in the front row blocks the object
// behind it. With three objects on it, each choice of where to set one down decides whether
// the run ends or goes round in a circle.
map::SemanticMap two_rows(const std::string& objects) {
  return table_with(slot("front_left", 0.32, -0.24) + slot("front_right", 0.32, 0.24) +
                    slot("back_left", 0.47, -0.24) + slot("back_right", 0.47, 0.24) + objects);
}

// An object of size x, y, z standing on a slot at (x, y).
std::string thing(const std::string& id, const std::string& slot, double x, double y,
                  const char* size) {
  return "  <object id=\"" + id + "\" name=\"" + id + "\" color=\"red\" shape=\"cube\" x=\"" +
         std::to_string(x) + "\" y=\"" + std::to_string(y) + "\" " + size + " on=\"" + slot +
         "\"/>\n";
}

// The goal's slot is the only free one, and the object to put there stands behind another: the
// blocker has to go to the goal's slot first, then elsewhere. Setting the held object down on
// the spot that MoveAway is to use, or behind the blocker's next spot, went round in a circle.
TEST(SetDown, ASwapThroughTheOnlyFreeSlotEnds) {
  const char* tall = R"(z="0.05" size_x="0.04" size_y="0.05" size_z="0.1")";
  const map::SemanticMap m =
      two_rows(thing("filler", "front_left", 0.32, -0.24, tall) +
               thing("blocker", "front_right", 0.32, 0.24, tall) +
               thing("target", "back_right", 0.47, 0.24,
                     R"(z="0.02" size_x="0.05" size_y="0.06" size_z="0.04")"));
  const Outcome calm = run_map(m, "HandEmpty(); On(target, back_left)", {});
  EXPECT_EQ(calm.result.verdict, update::Verdict::Success) << calm.result.reason;
  const Outcome dropped = run_map(m, "HandEmpty(); On(target, back_left)",
                                  world::parse_disturbances("drop@done:PutDown", "test"));
  EXPECT_EQ(dropped.result.verdict, update::Verdict::Success) << dropped.result.reason;
}

// With the cover set aside there is no free slot left to move `a` to, so Clear(front_left)
// cannot be achieved first; it comes true on the way to Holding(a), which goes first then.
TEST(GoalOrder, AGoalNoActionAchievesIsTriedAgainAfterTheOthers) {
  const char* tall = R"(z="0.05" size_x="0.04" size_y="0.05" size_z="0.1")";
  const map::SemanticMap m = two_rows(thing("a", "front_left", 0.32, -0.24, tall) +
                                      thing("b", "front_right", 0.32, 0.24, tall) +
                                      thing("c", "back_right", 0.47, 0.24, tall));
  const Outcome out = run_map(m, "Clear(front_left); Holding(a)",
                              world::parse_disturbances("cover:a@tick:1", "test"));
  EXPECT_EQ(out.result.verdict, update::Verdict::Success) << out.result.reason;
  // Asked for alone, it still says why it cannot be done.
  const Outcome alone =
      run_map(m, "Clear(front_left)", world::parse_disturbances("cover:a@tick:1", "test"));
  EXPECT_EQ(alone.result.verdict, update::Verdict::Unachievable) << alone.result.reason;
}

// The arm reaches `back` across a front row of four slots; from both free ones the front object
// would still block it. Unblock must not set it down there (it would go back and forth): room
// is made first on a slot out of the way, by moving what stands there to a free one.
TEST(Unblock, MakesRoomOutOfTheWayWhenEveryFreeSpotStillBlocks) {
  const map::SemanticMap m = table_with(
      slot("s1", 0.32, -0.24) + slot("s2", 0.32, 0.12) + slot("s3", 0.32, 0.24) +
      slot("s4", 0.32, -0.12) + slot("back", 0.47, -0.24) +
      thing("front", "s1", 0.32, -0.24, R"(z="0.05" size_x="0.06" size_y="0.05" size_z="0.1")") +
      thing("b", "s2", 0.32, 0.12, R"(z="0.03" size_x="0.04" size_y="0.06" size_z="0.06")") +
      thing("c", "s3", 0.32, 0.24, R"(z="0.02" size_x="0.04" size_y="0.04" size_z="0.04")") +
      thing("target", "back", 0.47, -0.24,
            R"(z="0.03" size_x="0.05" size_y="0.05" size_z="0.06")"));
  const Outcome out = run_map(m, "On(b, s2); On(c, table); Clear(back)", {});
  EXPECT_EQ(out.result.verdict, update::Verdict::Success) << out.result.reason;
  EXPECT_GE(out.result.expansions, 4);  // MoveAway, MakeRoomToUnblock, its MoveAway, ...
}

// A drawer under the table's top, closed, holding a pen; a mat lies on the top right above it.
// The arm opens the drawer to take the pen out and to put the box in; the mat above takes none
// of the drawer's room, and a drawer that shuts again is opened again.
TEST(FixedArm, OpensADrawerWithinReach) {
  const map::SemanticMap m = table_with(
      slot("s1", 0.32, -0.24) + slot("s2", 0.47, -0.24) +
      R"(  <location id="drawer" name="drawer" kind="container" parent="table" x="0.4" y="0.2" z="-0.2" size_x="0.3" size_y="0.3" size_z="0.15" open="false"/>
)" + thing("pen", "drawer", 0.4, 0.2, R"(z="-0.19" size_x="0.12" size_y="0.02" size_z="0.02")") +
      thing("mat", "table", 0.4, 0.2, R"(z="0.01" size_x="0.32" size_y="0.32" size_z="0.02")") +
      thing("box", "s1", 0.32, -0.24, R"(z="0.03" size_x="0.05" size_y="0.05" size_z="0.06")"));
  for (const char* disturbance : {"", "close:drawer@done:OpenDoor"}) {
    const Outcome out = run_map(m, "On(pen, s2); On(box, drawer)",
                                *disturbance ? world::parse_disturbances(disturbance, "test")
                                             : std::vector<world::Disturbance>{});
    EXPECT_EQ(out.result.verdict, update::Verdict::Success) << disturbance << out.result.reason;
    EXPECT_EQ(out.final_map.find_object("mat")->on, std::optional<std::string>("table"));
  }
}

// The cup to hold stands behind the plate's goal spot. Placed first, the plate blocks the cup;
// held first, the cup keeps the hand from the plate: the paper's loop ends with the two goals
// conflicting, in both orders. Looking ahead in the simulator's model, BTs Update sets the cup
// down out of the plate's way first (a stepping stone), then reaches both goals.
TEST(Lookahead, SetsAnObjectDownOutOfTheWayFirstWhenTheGoalsWouldFight) {
  const char* size = R"(z="0.03" size_x="0.06" size_y="0.06" size_z="0.06")";
  const map::SemanticMap m =
      table_with(slot("front", 0.32, -0.12) + slot("back", 0.47, -0.12) + slot("side", 0.32, 0.24) +
                 slot("side_back", 0.47, 0.24) + thing("cup", "back", 0.47, -0.12, size) +
                 thing("plate", "side", 0.32, 0.24, size));
  const char* goals = "Holding(cup); On(plate, front)";
  update::Bounds paper;
  paper.max_lookaheads = 0;
  const Outcome alone = run_map(m, goals, {}, paper);
  EXPECT_EQ(alone.result.verdict, update::Verdict::ConflictingGoals) << alone.result.reason;

  std::ostringstream lines;
  update::Trace trace(&lines);
  const Outcome ahead = run_map(m, goals, {}, {}, &trace);
  EXPECT_EQ(ahead.result.verdict, update::Verdict::Success) << ahead.result.reason;
  EXPECT_NE(lines.str().find(R"("event":"lookahead","when":"start")"), std::string::npos);
  EXPECT_NE(lines.str().find(R"("event":"stone","stone":"On(cup, )"), std::string::npos)
      << lines.str();
}

// A task that is done as the paper's loop does it is not changed by looking ahead: the model
// reaches the goals at the start, and the run never looks for stones.
TEST(Lookahead, LeavesARunTheLoopCompletesAsItIs) {
  const map::SemanticMap m = map::read_map_file(data("scenes/cargo_sorting.xml"));
  const auto drop = world::parse_disturbances("drop@start:Place", "test");
  update::Bounds paper;
  paper.max_lookaheads = 0;
  const Outcome alone = run_map(m, kCargoGoals, drop, paper);
  std::ostringstream lines;
  update::Trace trace(&lines);
  const Outcome ahead = run_map(m, kCargoGoals, drop, {}, &trace);
  EXPECT_EQ(ahead.result.verdict, update::Verdict::Success) << ahead.result.reason;
  EXPECT_EQ(ahead.result.ticks, alone.result.ticks);
  EXPECT_EQ(ahead.result.expansions, alone.result.expansions);
  EXPECT_EQ(lines.str().find(R"("event":"lookahead")"), std::string::npos) << lines.str();
}

// A full table (found by the property soak, seed 3033): the cup is held when an obstacle
// appears on its goal spot, behind the can; the box to go to s2 stands behind the ball.
// The paper's loop shuffles objects between the free spots without end, and so does the
// dry run in the model until its expansion bound. A bound of the short run usually says only
// that it was short, but here the model got no nearer the goals: that too is a reason to look
// for stepping stones.
map::SemanticMap full_table() {
  return map::read_map_file(std::string(LLMBT_TEST_DATA) + "/maps/full_table.xml");
}
constexpr const char* kFullTableGoals = "On(cup, s5); On(box, s2)";

TEST(Lookahead, LooksForStonesWhenTheModelGetsNoNearerTheGoals) {
  const auto obstacle = world::parse_disturbances("obstacle_on:s5@done:Pick", "test");
  update::Bounds paper;
  paper.max_lookaheads = 0;
  const Outcome alone = run_map(full_table(), kFullTableGoals, obstacle, paper);
  EXPECT_NE(alone.result.verdict, update::Verdict::Success) << alone.result.reason;

  std::ostringstream lines;
  update::Trace trace(&lines);
  const Outcome ahead = run_map(full_table(), kFullTableGoals, obstacle, {}, &trace);
  EXPECT_EQ(ahead.result.verdict, update::Verdict::Success) << ahead.result.reason;
  EXPECT_EQ(ahead.result.goals_held, 2U);
  EXPECT_NE(lines.str().find(R"("event":"lookahead","when":"disturbance","reason":"in the )"
                             R"(model: expansion limit)"),
            std::string::npos)
      << lines.str();
}

// The same task, with room for the first attempt and not for the ways tried after it: the run
// ends with the verdict that made it try again, not with the bound, which the trace keeps.
TEST(Retry, ABoundReachedAfterTryingAgainEndsWithTheVerdictBeforeIt) {
  const auto obstacle = world::parse_disturbances("obstacle_on:s5@done:Pick", "test");
  update::Bounds paper;
  paper.max_lookaheads = 0;
  std::ostringstream lines;
  update::Trace trace(&lines);
  const Outcome first = run_map(full_table(), kFullTableGoals, obstacle, paper, &trace);
  const std::size_t retry = lines.str().find(R"("event":"retry","verdict":")");
  ASSERT_NE(retry, std::string::npos) << lines.str();
  const std::string before = lines.str().substr(0, retry);
  int expansions = 0;
  for (std::size_t at = before.find(R"("event":"expansion")"); at != std::string::npos;
       at = before.find(R"("event":"expansion")", at + 1))
    ++expansions;
  const std::string verdict =
      lines.str().substr(retry + std::string(R"("event":"retry","verdict":")").size(), 40);

  paper.max_expansions = expansions + 3;
  lines.str("");
  const Outcome bounded = run_map(full_table(), kFullTableGoals, obstacle, paper, &trace);
  EXPECT_EQ(verdict.substr(0, update::to_string(bounded.result.verdict).size()),
            update::to_string(bounded.result.verdict))
      << verdict << " / " << bounded.result.reason;
  EXPECT_NE(bounded.result.verdict, update::Verdict::ExpansionLimit);
  EXPECT_NE(lines.str().find(R"("event":"retries_ended","reason":"expansion limit ()" +
                             std::to_string(paper.max_expansions) + ") reached"),
            std::string::npos)
      << lines.str();
  EXPECT_NE(first.result.verdict, update::Verdict::Success);
}

}  // namespace
}  // namespace llmbt
