// Tests of disturbances: the spec grammar and its errors, every kind in both scenes (what it
// changes, when its trigger fires, why it waits), and random_disturbance.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "llmbt/atl/atom.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"

namespace {

using namespace llmbt;
using namespace llmbt::world;
using bt::Status;
using map::SemanticMap;

const std::string kData = LLMBT_DATA;

SemanticMap scene(const std::string& name) {
  return map::read_map_file(kData + "/scenes/" + name + ".xml");
}

atl::Atom atom(std::string_view text) { return atl::parse_atom(text, "test", 0); }

// A simulator ticked like the update loop does: advance(tick) before every start/resume.
struct Session {
  KinematicSimulator sim;
  std::uint64_t tick = 0;
  std::vector<WorldEvent> events;

  Session(const std::string& scene_name, const std::string& spec, std::uint64_t seed = 0)
      : sim(scene(scene_name), {}, parse_disturbances(spec, "test"), seed) {}

  void advance() {
    for (auto& e : sim.advance(++tick)) events.push_back(e);
  }
  // Runs an action to its end; returns its final status.
  Status act(std::string_view action) {
    const atl::Atom a = atom(action);
    advance();
    Status s = sim.start(a);
    while (s == Status::Running) {
      advance();
      s = sim.resume(a);
    }
    return s;
  }
  void expect(std::string_view action) {
    EXPECT_EQ(act(action), Status::Success) << action << ": " << sim.failure_reason();
  }
  bool holds(std::string_view condition) const { return sim.holds(atom(condition)); }
  map::Object object(const std::string& id) const { return *sim.observe().find_object(id); }
  void expect_valid() const { EXPECT_NO_THROW(map::validate(sim.observe(), "observe")); }
};

std::string parse_error(const std::string& spec) {
  try {
    parse_disturbances(spec, "--disturb");
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--disturb");
    return e.reason();
  }
  ADD_FAILURE() << "no InputError for " << spec;
  return {};
}

// --- the grammar -----------------------------------------------------------------------------

TEST(DisturbanceSpec, ParsesEveryKindAndTrigger) {
  const auto ds = parse_disturbances(
      "drop@tick:7, obstacle_on:position_12@start:Place,cover:object_3@done:Pick,"
      "block:milk@tick:0,close:fridge@done:OpenDoor,move:milk>desk@done:Place,move:coke@tick:2,"
      "remove:milk@start:MoveTo,drop:milk@start:MoveTo",
      "test");
  ASSERT_EQ(ds.size(), 9u);
  EXPECT_EQ(ds[0], (Disturbance{DisturbanceKind::Drop, "", "", {TriggerKind::Tick, 7, ""}}));
  EXPECT_EQ(ds[1],
            (Disturbance{
                DisturbanceKind::ObstacleOn, "position_12", "", {TriggerKind::Start, 0, "Place"}}));
  EXPECT_EQ(ds[2].kind, DisturbanceKind::Cover);
  EXPECT_EQ(ds[2].trigger, (Trigger{TriggerKind::Done, 0, "Pick"}));
  EXPECT_EQ(ds[3].kind, DisturbanceKind::Block);
  EXPECT_EQ(ds[4].kind, DisturbanceKind::Close);
  EXPECT_EQ(ds[5],
            (Disturbance{DisturbanceKind::Move, "milk", "desk", {TriggerKind::Done, 0, "Place"}}));
  EXPECT_EQ(ds[6].destination, "");
  EXPECT_EQ(ds[7].kind, DisturbanceKind::Remove);
  EXPECT_EQ(ds[8].target, "milk");
  for (const Disturbance& d : ds)
    EXPECT_EQ(parse_disturbances(to_string(d), "again"), std::vector{d});
  EXPECT_EQ(to_string(ds[5]), "move:milk>desk@done:Place");
  EXPECT_EQ(to_string(ds[0]), "drop@tick:7");
}

TEST(DisturbanceSpec, ErrorsSayWhatIsWrong) {
  EXPECT_EQ(parse_error("explode:milk@tick:1"),
            "'explode:milk@tick:1': unknown kind 'explode' (known: drop, obstacle_on, cover, "
            "block, close, move, remove)");
  EXPECT_EQ(parse_error("cover@tick:1"), "'cover@tick:1': cover:OBJECT needs a target");
  EXPECT_EQ(parse_error("obstacle_on:@tick:1"), "'obstacle_on:@tick:1': missing PLACE");
  EXPECT_EQ(parse_error("drop"), "'drop': missing '@TRIGGER' (e.g. @tick:5, @start:Place)");
  EXPECT_EQ(parse_error("drop@tick:x"),
            "'drop@tick:x': bad trigger 'tick:x': expected tick:N, start:ACTION or done:ACTION");
  EXPECT_NE(parse_error("drop@tick:-1").find("bad trigger"), std::string::npos);
  EXPECT_NE(parse_error("drop@start:"), "");
  EXPECT_NE(parse_error("drop@soon:Pick"), "");
  EXPECT_NE(parse_error("drop@tick"), "");
  EXPECT_EQ(parse_error("drop@tick:1@tick:2"), "'drop@tick:1@tick:2': more than one '@'");
  EXPECT_EQ(parse_error("cover:Milk@tick:1"), "'cover:Milk@tick:1': OBJECT 'Milk' is not an id");
  EXPECT_EQ(parse_error("cover:milk>desk@tick:1"),
            "'cover:milk>desk@tick:1': only move takes '>PLACE'");
  EXPECT_EQ(parse_error("move:milk>@tick:1"), "'move:milk>@tick:1': missing PLACE");
  EXPECT_EQ(parse_error("drop@tick:1,,cover:a@tick:2"),
            "an empty disturbance in 'drop@tick:1,,cover:a@tick:2'");
  EXPECT_NE(parse_error(""), "");
}

// --- triggers --------------------------------------------------------------------------------

TEST(Triggers, TickAppliesAtTheFirstTickFromN) {
  Session r("cargo_sorting", "obstacle_on:position_12@tick:3");
  r.advance();
  r.advance();
  EXPECT_TRUE(r.events.empty());
  EXPECT_EQ(r.sim.pending_disturbances(),
            std::vector<std::string>{"obstacle_on:position_12@tick:3: its trigger did not come"});
  r.advance();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, "obstacle_on");
  EXPECT_EQ(r.events[0].text, "obstacle_1 appeared on position_12");
  EXPECT_TRUE(r.sim.pending_disturbances().empty());
  r.advance();
  EXPECT_EQ(r.events.size(), 1u);  // once
}

TEST(Triggers, ADisturbanceWaitsUntilItCanApply) {
  Session r("cargo_sorting", "drop@tick:1");
  r.advance();
  EXPECT_TRUE(r.events.empty());
  EXPECT_EQ(r.sim.pending_disturbances(),
            std::vector<std::string>{"drop@tick:1: cannot apply: nothing is held"});
  r.expect("Pick(object_1)");
  r.advance();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].text, "object_1 dropped onto position_1");
}

TEST(Triggers, StartAndDoneFollowTheActions) {
  Session r("cargo_sorting", "cover:object_2@done:Pick,obstacle_on:position_14@start:Place");
  r.advance();
  EXPECT_TRUE(r.events.empty());
  const atl::Atom pick = atom("Pick(object_1)");
  EXPECT_EQ(r.sim.start(pick), Status::Running);
  r.advance();
  EXPECT_TRUE(r.events.empty());  // Pick started, not done
  r.sim.resume(pick);
  EXPECT_EQ(r.sim.resume(pick), Status::Success);
  r.advance();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, "cover");
  EXPECT_EQ(r.sim.start(atom("Place(object_1, position_12)")), Status::Running);
  r.advance();
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[1].text, "obstacle_2 appeared on position_14");
}

TEST(Triggers, AFailedStartIsNoStart) {
  Session r("cargo_sorting", "obstacle_on:position_14@start:Place");
  EXPECT_EQ(r.act("Place(object_1, position_12)"), Status::Failure);  // not held
  r.advance();
  EXPECT_TRUE(r.events.empty());
}

// --- each kind, in both scenes ---------------------------------------------------------------

TEST(Drop, TheObjectFallsBackOntoTheSlotBelowIt) {
  Session r("cargo_sorting", "drop@start:Place");
  r.expect("Pick(object_1)");
  const atl::Atom place = atom("Place(object_1, position_12)");
  r.advance();
  EXPECT_EQ(r.sim.start(place), Status::Running);
  r.advance();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, "drop");
  EXPECT_EQ(r.sim.resume(place), Status::Failure);
  EXPECT_EQ(r.sim.failure_reason(), "Place(object_1, position_12): object_1 is not in the gripper");
  EXPECT_TRUE(r.holds("HandEmpty()"));
  EXPECT_TRUE(r.holds("On(object_1, position_1)"));
  EXPECT_DOUBLE_EQ(r.object("object_1").position.z, 0.025);
  EXPECT_TRUE(r.holds("Reachable(object_1)"));
  r.expect_valid();
}

TEST(Drop, WhileDrivingTheObjectFallsOnTheFloor) {
  Session r("household_service", "drop:milk@start:MoveTo");
  r.expect("MoveTo(milk)");  // starts a MoveTo, but nothing is held yet
  EXPECT_TRUE(r.events.empty());
  r.expect("Pick(milk)");
  const atl::Atom go = atom("MoveTo(desk)");
  EXPECT_EQ(r.sim.start(go), Status::Running);
  r.advance();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].text, "milk dropped onto kitchen");
  EXPECT_TRUE(r.holds("On(milk, kitchen)"));
  EXPECT_DOUBLE_EQ(r.object("milk").position.z, 0.1);
  EXPECT_TRUE(r.holds("HandEmpty()"));
  r.sim.halt(go);
  r.expect("MoveTo(milk)");
  r.expect("Pick(milk)");
  r.expect_valid();
}

TEST(Drop, OnlyTheNamedObject) {
  Session r("cargo_sorting", "drop:object_2@tick:1");
  r.expect("Pick(object_1)");
  r.advance();
  EXPECT_TRUE(r.events.empty());
  EXPECT_EQ(r.sim.pending_disturbances(),
            std::vector<std::string>{"drop:object_2@tick:1: cannot apply: object_2 is not held"});
}

TEST(ObstacleOn, TakesTheSlot) {
  Session r("cargo_sorting", "obstacle_on:position_12@tick:1");
  r.advance();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_FALSE(r.holds("Clear(position_12)"));
  EXPECT_TRUE(r.holds("On(obstacle_1, position_12)"));
  EXPECT_TRUE(r.holds("Reachable(obstacle_1)"));
  const map::Object o = r.object("obstacle_1");
  const ObstacleLook look;
  EXPECT_EQ(o.name, look.name);
  EXPECT_EQ(o.color, look.color);
  EXPECT_EQ(o.category, look.category);
  EXPECT_EQ(o.size, look.size);
  EXPECT_EQ(o.on, "position_12");
  EXPECT_DOUBLE_EQ(o.position.z, 0.3 + 0.03);
  r.expect_valid();
  // The paper's recovery: move it away.
  r.expect("MoveAway(obstacle_1, position_12, position_14)");
  EXPECT_TRUE(r.holds("Clear(position_12)"));
}

TEST(ObstacleOn, InTheHousehold) {
  Session r("household_service",
            "obstacle_on:table_position_8@tick:1,obstacle_on:bar_front_4@tick:1");
  r.advance();
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_TRUE(r.holds("On(obstacle_1, table_position_8)"));
  EXPECT_TRUE(r.holds("On(obstacle_2, bar_front_4)"));
  EXPECT_FALSE(r.holds("Clear(table_position_8)"));
  EXPECT_FALSE(r.holds("Clear(bar_front_4)"));
  r.expect_valid();
}

TEST(ObstacleOn, WaitsForAFreeSpotAndSkipsTakenIds) {
  SemanticMap m = scene("cargo_sorting");
  m.find_object("object_10")->id = "obstacle_1";
  KinematicSimulator sim(m, {}, parse_disturbances("obstacle_on:position_1@tick:1", "test"));
  EXPECT_TRUE(sim.advance(1).empty());
  EXPECT_EQ(sim.pending_disturbances(),
            std::vector<std::string>{
                "obstacle_on:position_1@tick:1: cannot apply: position_1 has no free spot"});
  sim.start(atom("MoveAway(object_1, position_1, position_12)"));
  for (int i = 0; i < 4; ++i) sim.resume(atom("MoveAway(object_1, position_1, position_12)"));
  const auto events = sim.advance(2);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].text, "obstacle_2 appeared on position_1");
}

TEST(Cover, AnObstacleOnTopOfTheObject) {
  for (const auto& [scene_name, target] :
       {std::pair{"cargo_sorting", "object_1"}, std::pair{"household_service", "milk"}}) {
    SCOPED_TRACE(scene_name);
    const std::string t = target;
    Session r(scene_name, "cover:" + t + "@tick:1");
    r.advance();
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_EQ(r.events[0].text, "obstacle_1 appeared on top of " + t);
    EXPECT_FALSE(r.holds("Reachable(" + t + ")"));
    EXPECT_TRUE(r.holds("Blocks(obstacle_1, " + t + ")"));
    EXPECT_TRUE(r.holds("Reachable(obstacle_1)"));
    const map::Object o = r.object(t), lid = r.object("obstacle_1");
    EXPECT_DOUBLE_EQ(lid.position.z - lid.size->z / 2, o.position.z + o.size->z / 2);
    r.expect_valid();
  }
  Session r("cargo_sorting", "cover:object_1@tick:1");
  EXPECT_EQ(r.act("Pick(object_1)"), Status::Failure);
  EXPECT_EQ(r.sim.failure_reason(), "Pick(object_1): object_1 is blocked by obstacle_1");
  r.expect("Unblock(obstacle_1, object_1, position_12)");
  EXPECT_TRUE(r.holds("Reachable(object_1)"));
  r.expect("Pick(object_1)");
}

TEST(Block, AnObstacleInFrontOfTheMilk) {
  Session r("household_service", "block:milk@tick:1");
  r.advance();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, "block");
  EXPECT_EQ(r.events[0].text, "obstacle_1 appeared in front of milk");
  EXPECT_FALSE(r.holds("Reachable(milk)"));
  EXPECT_TRUE(r.holds("Blocks(obstacle_1, milk)"));
  EXPECT_TRUE(r.holds("On(obstacle_1, bar)"));
  EXPECT_DOUBLE_EQ(r.object("obstacle_1").size->z, r.object("milk").size->z);  // hides it
  r.expect_valid();
  // The paper's Fig. 11: drive there, move the obstacle away, pick the milk.
  r.expect("MoveTo(milk)");
  EXPECT_FALSE(r.holds("Reachable(milk)"));
  EXPECT_EQ(r.act("Pick(milk)"), Status::Failure);
  r.expect("Unblock(obstacle_1, milk, bar_front_1)");
  EXPECT_TRUE(r.holds("Reachable(milk)"));
  r.expect("Pick(milk)");
}

TEST(Block, OnTheCargoTableButNotOnTheShelfEdge) {
  Session r("cargo_sorting", "block:object_1@tick:1,block:object_5@tick:1");
  r.advance();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_FALSE(r.holds("Reachable(object_1)"));
  EXPECT_TRUE(r.holds("On(obstacle_1, table)"));
  // Nothing to stand on in front of the shelf's slots.
  EXPECT_EQ(r.sim.pending_disturbances(),
            std::vector<std::string>{
                "block:object_5@tick:1: cannot apply: there is no room in front of object_5"});
}

TEST(Close, TheFridgeDoorClosesAgain) {
  Session r("household_service", "close:fridge@done:OpenDoor");
  EXPECT_FALSE(r.holds("Open(juice)"));
  r.expect("MoveTo(fridge)");
  r.expect("OpenDoor(juice, fridge)");
  EXPECT_TRUE(r.holds("Open(juice)"));
  r.advance();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].text, "the door of fridge closed");
  EXPECT_FALSE(r.holds("Open(juice)"));
  EXPECT_EQ(r.sim.observe().find_location("fridge")->open, false);
  r.expect("OpenDoor(juice, fridge)");
  EXPECT_TRUE(r.holds("Open(juice)"));
}

TEST(Close, WaitsWhileClosedAndNeedsAContainer) {
  Session home("household_service", "close:fridge@tick:1");
  home.advance();
  EXPECT_EQ(
      home.sim.pending_disturbances(),
      std::vector<std::string>{"close:fridge@tick:1: cannot apply: fridge is already closed"});
  Session cargo("cargo_sorting", "close:table@tick:1");
  cargo.advance();
  EXPECT_EQ(cargo.sim.pending_disturbances(),
            std::vector<std::string>{
                "close:table@tick:1: cannot apply: table is not a container in the world"});
}

TEST(Move, APersonMovesTheObjectToTheGivenPlace) {
  Session r("household_service", "move:milk>desk@tick:1");
  r.advance();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].text, "a person moved milk to desk_top_spot_1");
  EXPECT_TRUE(r.holds("On(milk, desk)"));
  EXPECT_TRUE(r.holds("Clear(bar_position_4)"));
  r.expect_valid();
  Session taken("cargo_sorting", "move:object_1>position_2@tick:1");
  taken.advance();
  EXPECT_EQ(taken.sim.pending_disturbances(),
            std::vector<std::string>{
                "move:object_1>position_2@tick:1: cannot apply: position_2 has no free spot"});
}

TEST(Move, APlacedObjectGoesToAnotherPieceOfFurnitureChosenByTheSeed) {
  std::set<std::string> places;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Session r("cargo_sorting", "move:object_1@done:Place", seed);
    r.expect("Pick(object_1)");
    r.expect("Place(object_1, position_12)");
    r.advance();
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_FALSE(r.holds("On(object_1, position_12)"));
    EXPECT_FALSE(r.holds("On(object_1, shelf)"));  // the table has a free slot now
    EXPECT_TRUE(r.holds("On(object_1, table)"));
    places.insert(*r.object("object_1").on);
    r.expect_valid();
  }
  EXPECT_EQ(places, (std::set<std::string>{"position_1"}));

  // In the household, any free slot away from the table; different seeds, different slots.
  places.clear();
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Session r("household_service", "move:bread@tick:1", seed);
    r.advance();
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_FALSE(r.holds("On(bread, table)"));
    EXPECT_TRUE(r.holds("Open(bread)"));
    places.insert(*r.object("bread").on);
  }
  EXPECT_GE(places.size(), 3u);
  Session a("household_service", "move:bread@tick:1", 7),
      b("household_service", "move:bread@tick:1", 7);
  a.advance();
  b.advance();
  EXPECT_EQ(a.object("bread").on, b.object("bread").on);
}

TEST(Move, NotWhileHeld) {
  Session r("cargo_sorting", "move:object_1@tick:1");
  r.sim.start(atom("Pick(object_1)"));
  r.sim.resume(atom("Pick(object_1)"));
  r.sim.resume(atom("Pick(object_1)"));
  r.advance();
  EXPECT_TRUE(r.events.empty());
  EXPECT_EQ(r.sim.pending_disturbances(),
            std::vector<std::string>{"move:object_1@tick:1: cannot apply: object_1 is held"});
}

TEST(Remove, TheObjectVanishes) {
  for (const auto& [scene_name, target] :
       {std::pair{"cargo_sorting", "object_1"}, std::pair{"household_service", "milk"}}) {
    SCOPED_TRACE(scene_name);
    const std::string t = target;
    Session r(scene_name, "remove:" + t + "@tick:1");
    r.advance();
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_EQ(r.events[0].text, t + " vanished from the world");
    EXPECT_EQ(r.sim.observe().find_object(t), nullptr);
    EXPECT_FALSE(r.holds("Reachable(" + t + ")"));
    EXPECT_FALSE(r.holds("Holding(" + t + ")"));
    EXPECT_EQ(r.act("Pick(" + t + ")"), Status::Failure);
    EXPECT_EQ(r.sim.failure_reason(), "Pick(" + t + "): " + t + " is not in the world");
    r.expect_valid();
  }
}

TEST(Remove, DuringAnActionFailsIt) {
  Session r("cargo_sorting", "remove:object_1@start:Pick");
  const atl::Atom pick = atom("Pick(object_1)");
  r.advance();
  EXPECT_EQ(r.sim.start(pick), Status::Running);
  r.advance();
  EXPECT_EQ(r.sim.resume(pick), Status::Failure);
  EXPECT_EQ(r.sim.failure_reason(), "Pick(object_1): object_1 is not in the world");
  EXPECT_TRUE(r.holds("HandEmpty()"));
}

TEST(Remove, AHeldObjectLeavesTheGripper) {
  Session r("cargo_sorting", "remove:object_1@done:Pick");
  r.expect("Pick(object_1)");
  r.advance();
  EXPECT_TRUE(r.holds("HandEmpty()"));
  r.expect_valid();
}

TEST(CanApply, IgnoresTheTrigger) {
  KinematicSimulator sim(scene("household_service"));
  EXPECT_TRUE(sim.can_apply(parse_disturbances("block:milk@tick:99", "t")[0]));
  EXPECT_FALSE(sim.can_apply(parse_disturbances("drop@tick:1", "t")[0]));
  EXPECT_FALSE(sim.can_apply(parse_disturbances("remove:ghost@tick:1", "t")[0]));
}

// --- random_disturbance ----------------------------------------------------------------------

std::vector<atl::Atom> goals(std::string_view text) { return atl::parse_atoms(text, "goals", 0); }

atl::Library shipped_atl(const SemanticMap& m) {
  return atl::load_library(kData + "/atl/" + map::to_string(m.robot.kind) + ".yaml");
}

std::set<std::string> drawn(const SemanticMap& m, const atl::Library& library,
                            std::string_view goal_text) {
  std::set<std::string> out;
  for (std::uint64_t seed = 0; seed < 200; ++seed)
    out.insert(to_string(random_disturbance(m, library, goals(goal_text), seed)));
  return out;
}

std::set<std::string> drawn(const std::string& scene_name, std::string_view goal_text) {
  const SemanticMap m = scene(scene_name);
  return drawn(m, shipped_atl(m), goal_text);
}

TEST(RandomDisturbance, IsDeterministicForASeed) {
  const SemanticMap m = scene("household_service");
  const atl::Library lib = shipped_atl(m);
  const auto g = goals("On(milk, desk); On(juice, table)");
  for (std::uint64_t seed = 0; seed < 50; ++seed)
    EXPECT_EQ(random_disturbance(m, lib, g, seed), random_disturbance(m, lib, g, seed)) << seed;
}

// The skills come from the ATL, not from names the C++ knows: a user's ATL that calls its
// actions otherwise, each mapped to the simulator's skill, draws the same disturbances; one
// with no action to open a door draws no closing.
TEST(RandomDisturbance, ReadsTheSkillsFromTheAtl) {
  const SemanticMap m = scene("household_service");
  const atl::Library shipped = shipped_atl(m);
  atl::Library renamed = shipped;
  for (atl::ActionTemplate& a : renamed.actions) a.name = "My" + a.name;
  const char* goal_text = "On(juice, desk); On(milk, fridge_position_2); Holding(water)";
  const auto expected = drawn(m, shipped, goal_text);
  EXPECT_TRUE(expected.count("close:fridge@done:OpenDoor"));
  EXPECT_EQ(drawn(m, renamed, goal_text), expected);

  atl::Library no_doors = shipped;
  std::erase_if(no_doors.actions,
                [](const atl::ActionTemplate& a) { return a.skill == "OpenDoor"; });
  for (const std::string& spec : drawn(m, no_doors, goal_text))
    EXPECT_EQ(spec.find("close:"), std::string::npos) << spec;
}

TEST(RandomDisturbance, CargoOffersTheHardCaseAndNeverRemove) {
  EXPECT_EQ(
      drawn("cargo_sorting", "On(object_1, position_12)"),
      (std::set<std::string>{"cover:object_1@tick:1", "block:object_1@tick:1",
                             "drop:object_1@start:Place", "obstacle_on:position_12@done:Pick"}));
  // A shelf object has no room in front: no block. A later goal to do: a move.
  EXPECT_EQ(drawn("cargo_sorting", "On(object_5, position_2); On(object_4, layer_3)"),
            (std::set<std::string>{"cover:object_5@tick:1", "drop:object_5@start:Place",
                                   "obstacle_on:position_2@done:Pick", "move:object_5@done:Place",
                                   "cover:object_4@tick:1", "drop:object_4@start:PlaceIn"}));
}

TEST(RandomDisturbance, HouseholdClosesTheFridgeAGoalNeeds) {
  const auto kinds = drawn("household_service", "On(juice, desk)");
  EXPECT_EQ(kinds,
            (std::set<std::string>{"cover:juice@tick:1", "block:juice@tick:1",
                                   "drop:juice@start:PlaceIn", "close:fridge@done:OpenDoor"}));
  const auto milk = drawn("household_service", "On(milk, fridge_position_2); Near(desk)");
  EXPECT_TRUE(milk.count("close:fridge@done:OpenDoor"));
  EXPECT_TRUE(milk.count("obstacle_on:fridge_position_2@done:Pick"));
  EXPECT_TRUE(milk.count("block:milk@tick:1"));
}

TEST(RandomDisturbance, NeverRemoveAndAlwaysParsesBack) {
  for (const auto& [scene_name, goal_text] :
       {std::pair{"cargo_sorting", "On(object_1, position_12); On(object_3, layer_2)"},
        std::pair{"household_service", "On(milk, desk); On(coke, desk); Holding(water)"},
        std::pair{"household_service", "Near(kitchen)"}}) {
    for (const std::string& spec : drawn(scene_name, goal_text)) {
      EXPECT_EQ(spec.find("remove"), std::string::npos) << spec;
      EXPECT_EQ(to_string(parse_disturbances(spec, "t")[0]), spec);
    }
  }
}

TEST(RandomDisturbance, GoalsThatHoldOrOfferNothingGiveADrop) {
  EXPECT_EQ(drawn("cargo_sorting", "On(object_1, position_1)"),
            std::set<std::string>{"drop@tick:1"});
  EXPECT_EQ(drawn("household_service", "Near(kitchen)"), std::set<std::string>{"drop@tick:1"});
  EXPECT_EQ(drawn("household_service", ""), std::set<std::string>{"drop@tick:1"});
}

}  // namespace
