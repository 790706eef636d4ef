// Tests of the world module: the simulator's configuration, every condition on small hand-made
// maps and on both shipped scenes, every action (ticks, effect, infeasible starts, halting),
// observe(), and CallbackWorld. Disturbances are in disturbance_test.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "llmbt/atl/atom.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/world/callback_world.hpp"
#include "llmbt/world/simulator.hpp"

namespace {

using namespace llmbt;
using namespace llmbt::world;
using bt::Status;
using map::LocationKind;
using map::SemanticMap;
using map::Vec3;

const std::string kData = LLMBT_DATA;

SemanticMap scene(const std::string& name) {
  return map::read_map_file(kData + "/scenes/" + name + ".xml");
}

atl::Atom atom(std::string_view text) { return atl::parse_atom(text, "test", 0); }

struct Outcome {
  Status status;
  int ticks;
  std::string reason;
};

// Runs an action to its end, one tick per start/resume, advancing the world before each.
Outcome run(KinematicSimulator& sim, std::string_view action) {
  static std::uint64_t tick = 0;
  const atl::Atom a = atom(action);
  sim.advance(++tick);
  Status s = sim.start(a);
  int ticks = 1;
  while (s == Status::Running && ticks < 1000) {
    sim.advance(++tick);
    s = sim.resume(a);
    ++ticks;
  }
  return {s, ticks, sim.failure_reason()};
}

void expect_success(KinematicSimulator& sim, std::string_view action) {
  const Outcome o = run(sim, action);
  EXPECT_EQ(o.status, Status::Success) << action << ": " << o.reason;
}

bool holds(const World& w, std::string_view condition) { return w.holds(atom(condition)); }

void expect_valid(const World& w) { EXPECT_NO_THROW(map::validate(w.observe(), "observe")); }

map::Object object(const World& w, const std::string& id) {
  const SemanticMap m = w.observe();
  const map::Object* o = m.find_object(id);
  if (!o) throw std::runtime_error(id + " is not in the world");
  return *o;
}

map::Location location(std::string id, LocationKind kind, Vec3 at, std::optional<Vec3> size = {},
                       std::optional<std::string> parent = {}) {
  map::Location l;
  l.id = id;
  l.name = id;
  l.kind = kind;
  l.position = at;
  l.size = size;
  l.parent = std::move(parent);
  return l;
}

map::Object thing(std::string id, Vec3 at, Vec3 size, std::optional<std::string> on) {
  map::Object o;
  o.id = id;
  o.name = id;
  o.color = "white";
  o.shape = "cuboid";
  o.position = at;
  o.size = size;
  o.on = std::move(on);
  return o;
}

// A fixed arm at the origin; a table 0.4 x 0.6 whose top is at 0.7 (no slots); a tray without
// a size; a cup standing on the table in front of the arm.
SemanticMap small_map() {
  SemanticMap m;
  m.scene = "small";
  m.robot.id = "robot";
  m.locations = {location("table", LocationKind::Furniture, {0.5, 0, 0}, Vec3{0.4, 0.6, 0.7}),
                 location("tray", LocationKind::Surface, {0.2, 0.4, 0.5})};
  m.objects = {thing("cup", {0.5, 0, 0.75}, {0.06, 0.06, 0.1}, "table")};
  return m;
}

SemanticMap with(SemanticMap m, map::Object o) {
  m.objects.push_back(std::move(o));
  return m;
}

// --- configuration ---------------------------------------------------------------------------

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("llmbt_world_" + name);
  std::ofstream(path) << text;
  return path.string();
}

InputError config_error(const std::string& text) {
  try {
    load_simulator_config(write_temp("bad.yaml", text));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("none", 0, "none");
}

TEST(Config, ShippedFileEqualsTheDefaults) {
  EXPECT_EQ(load_simulator_config(kData + "/world/simulator.yaml"), SimulatorConfig{});
}

TEST(Config, KeysLeftOutKeepTheirDefaults) {
  const SimulatorConfig c = load_simulator_config(
      write_temp("part.yaml", "arm_reach: 1.5\nskill_ticks: {Pick: 7}\nobstacle: {color: red}\n"));
  SimulatorConfig expected;
  expected.arm_reach = 1.5;
  expected.skill_ticks["Pick"] = 7;
  expected.obstacle.color = "red";
  EXPECT_EQ(c, expected);
}

TEST(Config, ErrorsNameTheFileAndLine) {
  InputError e = config_error("arm_reach: 0.8\n\nspeed: 2\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.reason(), "unknown setting 'speed'");
  EXPECT_NE(std::string(e.what()).find("llmbt_world_bad.yaml:3: "), std::string::npos) << e.what();

  e = config_error("base_speed: -1\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.reason(), "base_speed: expected a positive number");
  e = config_error("skill_ticks:\n  Pick: 2\n  Fly: 3\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.reason(), "unknown skill 'Fly'");
  e = config_error("skill_ticks:\n  MoveTo: 3\n");
  EXPECT_EQ(e.reason(), "MoveTo's ticks come from base_speed");
  e = config_error("skill_ticks: {Pick: 1.5}\n");
  EXPECT_EQ(e.reason(), "Pick: expected a positive whole number");
  e = config_error("placement_margin: [0.1]\n");
  EXPECT_EQ(e.reason(), "placement_margin: expected a positive number");
  e = config_error("obstacle:\n  size: [0.1, 0.1, zero]\n");
  EXPECT_EQ(e.line(), 2);
  e = config_error("obstacle: {colour: red}\n");
  EXPECT_EQ(e.reason(), "unknown obstacle setting 'colour'");
  e = config_error("arm_reach: 0.4\nstandoff: 0.5\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.reason(), "standoff must be less than arm_reach");
  e = config_error("arm_reach: [1\n");
  EXPECT_GT(e.line(), 0);
  e = config_error("- 1\n- 2\n");
  EXPECT_EQ(e.reason(), "the simulator configuration: expected a mapping");
  EXPECT_THROW(load_simulator_config("/nonexistent/simulator.yaml"), InputError);
}

// --- conditions: the rules on a small map ----------------------------------------------------

TEST(Conditions, UnknownPredicatesAndWrongArityThrow) {
  KinematicSimulator sim(small_map());
  EXPECT_THROW(holds(sim, "Flying(cup)"), std::invalid_argument);
  EXPECT_THROW(holds(sim, "On(cup)"), std::invalid_argument);
  EXPECT_THROW(holds(sim, "HandEmpty(cup)"), std::invalid_argument);
}

TEST(Conditions, UnknownIdsMakeThemFalse) {
  KinematicSimulator sim(small_map());
  for (const char* c :
       {"On(ghost, table)", "On(cup, ghost)", "Clear(ghost)", "Holding(ghost)", "Reachable(ghost)",
        "Blocks(ghost, cup)", "Blocks(cup, ghost)", "Near(ghost)", "Open(ghost)",
        "Within(ghost, table)", "Within(cup, ghost)", "Clear(cup)", "On(cup, cup)"})
    EXPECT_FALSE(holds(sim, c)) << c;
}

TEST(Conditions, OnNeedsTheBottomAtTheSupportHeightAndTheCentreOverTheFootprint) {
  EXPECT_TRUE(holds(KinematicSimulator(small_map()), "On(cup, table)"));
  SemanticMap raised = small_map();
  raised.objects[0].position.z += 0.05;
  EXPECT_FALSE(holds(KinematicSimulator(raised), "On(cup, table)"));
  SemanticMap within_tolerance = small_map();
  within_tolerance.objects[0].position.z += 0.005;
  EXPECT_TRUE(holds(KinematicSimulator(within_tolerance), "On(cup, table)"));
  SemanticMap beside = small_map();
  beside.objects[0].position.x = 0.75;  // off the table's edge at 0.7
  EXPECT_FALSE(holds(KinematicSimulator(beside), "On(cup, table)"));
}

// A slot is taken by whatever stands on part of it, and that thing is on it: the slot that an
// obstacle set down across its edge keeps from being Clear is one MoveAway can clear.
TEST(Conditions, WhatStandsAcrossASlotsEdgeIsOnTheSlot) {
  SemanticMap m = small_map();
  m.objects.clear();
  m.locations.push_back(location("slot_a", LocationKind::Slot, {0.5, 0, 0.7}, Vec3{0.1, 0.1, 0.1}));
  m.locations.back().parent = "table";
  m.locations.push_back(
      location("slot_b", LocationKind::Slot, {0.5, 0.12, 0.7}, Vec3{0.1, 0.1, 0.1}));
  m.locations.back().parent = "table";
  // Centred 0.07 from slot_a, its 0.06 width reaches 0.04 from slot_a's centre: inside it.
  m.objects = {thing("box", {0.5, 0.07, 0.73}, {0.06, 0.06, 0.06}, "table")};
  const KinematicSimulator sim(m);
  EXPECT_FALSE(holds(sim, "Clear(slot_a)"));
  EXPECT_TRUE(holds(sim, "On(box, slot_a)"));
  EXPECT_TRUE(holds(sim, "On(box, slot_b)"));  // its centre is over slot_b
  SemanticMap apart = m;
  apart.objects[0].position.y = 0.12;  // on slot_b alone
  EXPECT_TRUE(holds(KinematicSimulator(apart), "Clear(slot_a)"));
  EXPECT_FALSE(holds(KinematicSimulator(apart), "On(box, slot_a)"));
}

TEST(Conditions, ALocationWithoutASizeGetsTheExtentOfItsKind) {
  const SemanticMap m =
      with(small_map(), thing("pen", {0.2, 0.4, 0.51}, {0.02, 0.02, 0.02}, "tray"));
  KinematicSimulator sim(m);
  const SemanticMap seen = sim.observe();
  const map::Location& tray = *seen.find_location("tray");
  ASSERT_TRUE(tray.size);
  EXPECT_EQ(*tray.size, (Vec3{0.6, 0.4, 0.4}));  // the surface default of data/map/extents.yaml
  EXPECT_TRUE(holds(sim, "On(pen, tray)"));
  EXPECT_EQ(object(sim, "pen").on, "tray_spot_1");  // a generated slot under it
  EXPECT_TRUE(holds(sim, "Clear(tray)"));           // and room for more
  // An object written 5 cm above the tray does not stand on it, whatever its on= says.
  KinematicSimulator floating(
      with(small_map(), thing("pen", {0.2, 0.4, 0.56}, {0.02, 0.02, 0.02}, "tray")));
  EXPECT_FALSE(holds(floating, "On(pen, tray)"));
  EXPECT_EQ(object(floating, "pen").on, "tray");
}

TEST(Conditions, ClearOnASurfaceWithoutSlotsLooksForAFreeSpot) {
  // The table (0.4 x 0.6) offers 2 x 4 spots of 0.2 x 0.15.
  SemanticMap m = small_map();
  m.objects.clear();
  KinematicSimulator empty(m);
  EXPECT_TRUE(holds(empty, "Clear(table)"));
  int n = 0;
  for (double x : {0.4, 0.6})
    for (double y : {-0.225, -0.075, 0.075, 0.225})
      m.objects.push_back(
          thing("box_" + std::to_string(++n), {x, y, 0.75}, {0.1, 0.1, 0.1}, "table"));
  EXPECT_FALSE(holds(KinematicSimulator(m), "Clear(table)"));
  m.objects.pop_back();
  EXPECT_TRUE(holds(KinematicSimulator(m), "Clear(table)"));
}

TEST(Conditions, SomethingInFrontOfAnObjectBlocksIt) {
  // The arm is at the origin, the cup at x = 0.5: "in front" is towards smaller x.
  const Vec3 book{0.06, 0.1, 0.1};
  KinematicSimulator front(with(small_map(), thing("book", {0.4, 0, 0.75}, book, "table")));
  EXPECT_FALSE(holds(front, "Reachable(cup)"));
  EXPECT_TRUE(holds(front, "Blocks(book, cup)"));
  EXPECT_FALSE(holds(front, "Blocks(cup, book)"));
  EXPECT_TRUE(holds(front, "Reachable(book)"));

  KinematicSimulator behind(with(small_map(), thing("book", {0.62, 0, 0.75}, book, "table")));
  EXPECT_TRUE(holds(behind, "Reachable(cup)"));
  EXPECT_TRUE(holds(behind, "Blocks(cup, book)"));
  KinematicSimulator aside(with(small_map(), thing("book", {0.4, 0.2, 0.75}, book, "table")));
  EXPECT_TRUE(holds(aside, "Reachable(cup)"));
  // A gap of 0.13 between the faces: more than front_gap (0.12).
  KinematicSimulator far(with(small_map(), thing("book", {0.31, 0, 0.75}, book, "table")));
  EXPECT_TRUE(holds(far, "Reachable(cup)"));
  // In line but higher than the cup: no overlap in height.
  KinematicSimulator above(with(small_map(), thing("book", {0.4, 0, 0.9}, book, {})));
  EXPECT_TRUE(holds(above, "Reachable(cup)"));
  // Lower than where the gripper closes on the cup (its centre, 0.75): the arm reaches over.
  KinematicSimulator low(
      with(small_map(), thing("coaster", {0.4, 0, 0.71}, {0.06, 0.1, 0.02}, "table")));
  EXPECT_TRUE(holds(low, "Reachable(cup)"));
  EXPECT_FALSE(holds(low, "Blocks(coaster, cup)"));
}

// Aside(o, s): set down on s, o would stand out of the way. The cup is at x = 0.5 in front of
// the arm; slots in line with it, before and behind, are not aside; one off to the side is.
TEST(Conditions, AsideMeansNothingInFrontAndInFrontOfNothing) {
  SemanticMap m = with(small_map(), thing("book", {0.5, 0.2, 0.75}, {0.06, 0.1, 0.1}, "table"));
  for (auto [id, x, y] :
       {std::tuple{"before", 0.4, 0.0}, {"behind", 0.6, 0.0}, {"side", 0.5, -0.2}})
    m.locations.push_back(
        location(id, LocationKind::Slot, {x, y, 0.7}, Vec3{0.08, 0.08, 0.1}, "table"));
  const KinematicSimulator sim(m);
  EXPECT_FALSE(holds(sim, "Aside(book, before)"));  // it would block the cup
  EXPECT_FALSE(holds(sim, "Aside(book, behind)"));  // the cup would block it
  EXPECT_TRUE(holds(sim, "Aside(book, side)"));
  EXPECT_TRUE(holds(sim, "Aside(cup, before)"));  // the cup itself is not in its own way
  m.objects.push_back(thing("can", {0.5, -0.2, 0.75}, {0.06, 0.06, 0.1}, "side"));
  EXPECT_FALSE(holds(KinematicSimulator(m), "Aside(book, side)"));  // taken: no free spot
}

// OutOfWay(b, o, p): set down on p, free or taken, b would no longer block o.
TEST(Conditions, OutOfWayMeansTheObstacleWouldNoLongerBlock) {
  SemanticMap m = with(small_map(), thing("book", {0.4, 0, 0.75}, {0.06, 0.1, 0.1}, "table"));
  for (auto [id, x, y] : {std::tuple{"in_line", 0.35, 0.0}, {"side", 0.5, -0.2}})
    m.locations.push_back(
        location(id, LocationKind::Slot, {x, y, 0.7}, Vec3{0.08, 0.08, 0.1}, "table"));
  m.objects.push_back(thing("can", {0.5, -0.2, 0.75}, {0.06, 0.06, 0.1}, "side"));
  const KinematicSimulator sim(m);
  EXPECT_TRUE(holds(sim, "Blocks(book, cup)"));
  EXPECT_FALSE(holds(sim, "OutOfWay(book, cup, in_line)"));  // still in front of the cup
  EXPECT_TRUE(holds(sim, "OutOfWay(book, cup, side)"));      // taken by the can, but aside
  EXPECT_FALSE(holds(sim, "OutOfWay(book, can, side)"));     // the can's own spot
}

TEST(Conditions, SomethingOnTopOfAnObjectBlocksIt) {
  KinematicSimulator sim(
      with(small_map(), thing("lid", {0.5, 0, 0.81}, {0.06, 0.06, 0.02}, "table")));
  EXPECT_FALSE(holds(sim, "Reachable(cup)"));
  EXPECT_TRUE(holds(sim, "Blocks(lid, cup)"));
  EXPECT_TRUE(holds(sim, "Reachable(lid)"));
  EXPECT_FALSE(holds(sim, "On(lid, table)"));
}

TEST(Conditions, AHeldObjectIsReachableAndBlocksNothing) {
  SemanticMap m = with(small_map(), thing("book", {0.4, 0, 0.75}, {0.06, 0.1, 0.1}, "table"));
  m.objects[0].on.reset();
  m.objects[0].holder = "robot";
  KinematicSimulator sim(m);
  EXPECT_TRUE(holds(sim, "Holding(cup)"));
  EXPECT_FALSE(holds(sim, "HandEmpty()"));
  EXPECT_TRUE(holds(sim, "Reachable(cup)"));
  EXPECT_FALSE(holds(sim, "Blocks(book, cup)"));
  EXPECT_FALSE(holds(sim, "On(cup, table)"));
}

TEST(Conditions, NearMeansWithinArmReachOfTheFootprint) {
  SemanticMap m = small_map();
  m.locations.push_back(location("rack", LocationKind::Furniture, {1.5, 0, 0}, Vec3{0.4, 0.4, 1}));
  m.objects.push_back(thing("far_cup", {1.5, 0, 1.05}, {0.06, 0.06, 0.1}, "rack"));
  KinematicSimulator sim(m);
  EXPECT_TRUE(holds(sim, "Near(table)"));
  EXPECT_TRUE(holds(sim, "Near(cup)"));
  EXPECT_TRUE(holds(sim, "Near(tray)"));
  EXPECT_FALSE(holds(sim, "Near(rack)"));  // 1.3 m from the base
  EXPECT_FALSE(holds(sim, "Near(far_cup)"));
}

TEST(Conditions, OpenAndWithinFollowTheContainersAround) {
  SemanticMap m = small_map();
  auto box =
      location("box", LocationKind::Container, {0.4, -0.2, 0.7}, Vec3{0.2, 0.2, 0.2}, "table");
  box.open = false;
  m.locations.push_back(box);
  m.locations.push_back(
      location("box_floor", LocationKind::Slot, {0.4, -0.2, 0.72}, Vec3{0.15, 0.15, 0.15}, "box"));
  m.objects.push_back(thing("ring", {0.4, -0.2, 0.73}, {0.02, 0.02, 0.02}, "box_floor"));
  KinematicSimulator sim(m);
  EXPECT_FALSE(holds(sim, "Open(ring)"));
  EXPECT_FALSE(holds(sim, "Open(box_floor)"));
  EXPECT_FALSE(holds(sim, "Open(box)"));
  EXPECT_TRUE(holds(sim, "Open(cup)"));
  EXPECT_TRUE(holds(sim, "Open(table)"));
  EXPECT_TRUE(holds(sim, "Within(ring, box)"));
  EXPECT_TRUE(holds(sim, "Within(box, box)"));
  EXPECT_FALSE(holds(sim, "Within(cup, box)"));
  EXPECT_TRUE(holds(sim, "Within(ring, table)"));  // any enclosing location
  EXPECT_TRUE(holds(sim, "Within(box_floor, box)"));
  EXPECT_FALSE(holds(sim, "Within(table, box)"));
  EXPECT_TRUE(holds(sim, "On(ring, box)"));
}

// --- conditions: the shipped scenes ----------------------------------------------------------

TEST(Conditions, CargoSortingInitially) {
  KinematicSimulator sim(scene("cargo_sorting"));
  EXPECT_TRUE(holds(sim, "HandEmpty()"));
  EXPECT_TRUE(holds(sim, "Clear(position_12)"));
  EXPECT_FALSE(holds(sim, "Clear(position_1)"));
  EXPECT_TRUE(holds(sim, "Clear(layer_1)"));  // some of its slots are free
  EXPECT_FALSE(holds(sim, "Clear(table)"));   // all three positions are taken
  EXPECT_TRUE(holds(sim, "On(object_1, position_1)"));
  EXPECT_FALSE(holds(sim, "On(object_1, position_2)"));
  EXPECT_TRUE(holds(sim, "On(object_1, table)"));
  EXPECT_TRUE(holds(sim, "On(object_5, layer_1)"));
  EXPECT_TRUE(holds(sim, "On(object_5, shelf)"));
  EXPECT_FALSE(holds(sim, "On(object_5, layer_2)"));
  const SemanticMap m = sim.observe();
  for (const auto& o : m.objects) {
    EXPECT_TRUE(holds(sim, "Reachable(" + o.id + ")")) << o.id;
    EXPECT_TRUE(holds(sim, "Near(" + o.id + ")")) << o.id;
    EXPECT_TRUE(holds(sim, "Open(" + o.id + ")")) << o.id;
    EXPECT_FALSE(holds(sim, "Holding(" + o.id + ")")) << o.id;
  }
  for (const auto& l : m.locations) EXPECT_TRUE(holds(sim, "Near(" + l.id + ")")) << l.id;
}

TEST(Conditions, HouseholdServiceInitially) {
  KinematicSimulator sim(scene("household_service"));
  EXPECT_FALSE(holds(sim, "Open(juice)"));  // the fridge is closed
  EXPECT_FALSE(holds(sim, "Open(fridge)"));
  EXPECT_FALSE(holds(sim, "Open(fridge_position_2)"));
  EXPECT_TRUE(holds(sim, "Open(milk)"));
  EXPECT_TRUE(holds(sim, "Within(juice, fridge)"));
  EXPECT_TRUE(holds(sim, "Within(fridge, fridge)"));
  EXPECT_FALSE(holds(sim, "Within(milk, fridge)"));
  EXPECT_TRUE(holds(sim, "Near(living_room)"));
  EXPECT_FALSE(holds(sim, "Near(kitchen)"));
  EXPECT_FALSE(holds(sim, "Near(milk)"));
  EXPECT_FALSE(holds(sim, "Near(fridge)"));
  EXPECT_TRUE(holds(sim, "On(milk, bar_position_4)"));
  EXPECT_TRUE(holds(sim, "On(milk, bar)"));
  EXPECT_TRUE(holds(sim, "On(milk, kitchen)"));
  EXPECT_TRUE(holds(sim, "On(juice, fridge)"));
  EXPECT_TRUE(holds(sim, "Clear(desk)"));
  EXPECT_TRUE(holds(sim, "Clear(bar_front_4)"));
  EXPECT_TRUE(holds(sim, "Clear(table)"));  // table_position_6 is free
  EXPECT_FALSE(holds(sim, "Clear(table_position_1)"));
  // From where the robot stands nothing hides anything.
  for (const auto& o : sim.observe().objects)
    EXPECT_TRUE(holds(sim, "Reachable(" + o.id + ")")) << o.id;
}

TEST(Conditions, AnObjectInTheBarsFrontSlotBlocksTheOneBehindIt) {
  SemanticMap m = scene("household_service");
  map::Object& box = *m.find_object("box");
  box.on = "bar_front_4";
  box.position.x = 3.4;
  box.position.y = -0.7;
  KinematicSimulator sim(m);
  EXPECT_FALSE(holds(sim, "Reachable(milk)"));
  EXPECT_TRUE(holds(sim, "Blocks(box, milk)"));
  EXPECT_TRUE(holds(sim, "Reachable(box)"));
}

// --- actions ---------------------------------------------------------------------------------

TEST(Actions, PickTakesItsTicksAndLiftsTheObject) {
  KinematicSimulator sim(scene("cargo_sorting"));
  const Outcome o = run(sim, "Pick(object_1)");
  EXPECT_EQ(o.status, Status::Success) << o.reason;
  EXPECT_EQ(o.ticks, 3);
  EXPECT_TRUE(holds(sim, "Holding(object_1)"));
  EXPECT_FALSE(holds(sim, "HandEmpty()"));
  EXPECT_FALSE(holds(sim, "On(object_1, position_1)"));
  EXPECT_TRUE(holds(sim, "Clear(position_1)"));
  const map::Object held = object(sim, "object_1");
  EXPECT_EQ(held.holder, "robot");
  EXPECT_FALSE(held.on);
  EXPECT_DOUBLE_EQ(held.position.z, 0.025 + 0.05);
  expect_valid(sim);
}

TEST(Actions, PlaceSetsTheObjectOnTheSlotCentre) {
  KinematicSimulator sim(scene("cargo_sorting"));
  expect_success(sim, "Pick(object_1)");
  const Outcome o = run(sim, "Place(object_1, position_12)");
  EXPECT_EQ(o.status, Status::Success) << o.reason;
  EXPECT_EQ(o.ticks, 3);
  EXPECT_TRUE(holds(sim, "On(object_1, position_12)"));
  EXPECT_TRUE(holds(sim, "On(object_1, layer_1)"));
  EXPECT_FALSE(holds(sim, "Clear(position_12)"));
  EXPECT_TRUE(holds(sim, "HandEmpty()"));
  const map::Object placed = object(sim, "object_1");
  EXPECT_EQ(placed.on, "position_12");
  EXPECT_FALSE(placed.holder);
  EXPECT_DOUBLE_EQ(placed.position.x, 0.6);
  EXPECT_DOUBLE_EQ(placed.position.y, -0.1);
  EXPECT_DOUBLE_EQ(placed.position.z, 0.3 + 0.025);
  expect_valid(sim);
}

TEST(Actions, PlaceOnALayerTakesItsFreeSlotNearestTheMiddle) {
  KinematicSimulator sim(scene("cargo_sorting"));
  expect_success(sim, "Pick(object_1)");
  expect_success(sim, "Place(object_1, layer_1)");
  EXPECT_EQ(object(sim, "object_1").on, "position_12");  // position_13 is taken
  EXPECT_TRUE(holds(sim, "On(object_1, layer_1)"));
}

TEST(Actions, PlaceOnTheDeskTakesAGeneratedSlotOnItsTop) {
  SemanticMap m = scene("household_service");
  KinematicSimulator sim(m);
  expect_success(sim, "MoveTo(milk)");
  expect_success(sim, "Pick(milk)");
  expect_success(sim, "MoveTo(desk_top)");
  expect_success(sim, "Place(milk, desk_top)");
  const map::Object milk = object(sim, "milk");
  const map::SemanticMap now = sim.observe();
  const map::Location& spot = *now.find_location(*milk.on);
  EXPECT_TRUE(spot.generated);
  EXPECT_EQ(spot.parent, "desk_top");
  EXPECT_DOUBLE_EQ(milk.position.x, spot.position.x);
  EXPECT_DOUBLE_EQ(milk.position.y, spot.position.y);
  EXPECT_DOUBLE_EQ(milk.position.z, 0.75 + 0.1);
  EXPECT_TRUE(holds(sim, "On(milk, desk)"));
  EXPECT_TRUE(holds(sim, "On(milk, desk_top)"));
  EXPECT_TRUE(holds(sim, "Clear(desk_top)"));  // a big desk has room for more

  expect_success(sim, "MoveTo(coke)");
  expect_success(sim, "Pick(coke)");
  expect_success(sim, "MoveTo(desk)");
  expect_success(sim, "Place(coke, desk_top)");
  EXPECT_TRUE(holds(sim, "On(coke, desk)"));
  EXPECT_NE(object(sim, "coke").on, object(sim, "milk").on);
  EXPECT_TRUE(holds(sim, "On(milk, desk)"));
  expect_valid(sim);
}

TEST(Actions, PlaceInSetsTheObjectOnASpotOfTheArea) {
  KinematicSimulator sim(scene("household_service"));
  expect_success(sim, "MoveTo(milk)");
  expect_success(sim, "Pick(milk)");
  expect_success(sim, "MoveTo(desk_top)");
  EXPECT_EQ(run(sim, "PlaceIn(milk, nowhere, desk_top)").reason,
            "PlaceIn(milk, nowhere, desk_top): nowhere is not a location in the world");
  const Outcome o = run(sim, "PlaceIn(milk, desk, desk_top)");
  EXPECT_EQ(o.status, Status::Success) << o.reason;
  EXPECT_EQ(o.ticks, 3);
  EXPECT_EQ(object(sim, "milk").on, "desk_top_spot_1");
  EXPECT_TRUE(holds(sim, "On(milk, desk)"));
  EXPECT_TRUE(holds(sim, "On(milk, desk_top)"));
  EXPECT_TRUE(holds(sim, "Within(desk_top, desk)"));
  EXPECT_TRUE(holds(sim, "Within(milk, living_room)"));
}

TEST(Actions, PutDownWorksLikePlace) {
  KinematicSimulator sim(scene("cargo_sorting"));
  expect_success(sim, "Pick(object_2)");
  const Outcome o = run(sim, "PutDown(object_2, position_22)");
  EXPECT_EQ(o.status, Status::Success) << o.reason;
  EXPECT_EQ(o.ticks, 3);
  EXPECT_TRUE(holds(sim, "On(object_2, position_22)"));
  EXPECT_TRUE(holds(sim, "HandEmpty()"));
}

TEST(Actions, MoveAwayAndUnblockCarryTheObstacleAsOneSkill) {
  KinematicSimulator sim(scene("cargo_sorting"));
  Outcome o = run(sim, "MoveAway(object_5, position_13, position_12)");
  EXPECT_EQ(o.status, Status::Success) << o.reason;
  EXPECT_EQ(o.ticks, 5);
  EXPECT_TRUE(holds(sim, "Clear(position_13)"));
  EXPECT_TRUE(holds(sim, "On(object_5, position_12)"));
  EXPECT_TRUE(holds(sim, "HandEmpty()"));

  o = run(sim, "Unblock(object_5, object_4, position_14)");
  EXPECT_EQ(o.status, Status::Success) << o.reason;
  EXPECT_EQ(o.ticks, 5);
  EXPECT_TRUE(holds(sim, "On(object_5, position_14)"));
  expect_valid(sim);
}

TEST(Actions, MoveToDrivesOnAStraightLineToAStandOffPoint) {
  KinematicSimulator sim(scene("household_service"));
  const Vec3 from = sim.observe().robot.position;
  const Outcome o = run(sim, "MoveTo(milk)");
  EXPECT_EQ(o.status, Status::Success) << o.reason;
  const SemanticMap after = sim.observe();
  const Vec3 to = after.robot.position;
  // The milk's footprint corner nearest the start is (3.565, -0.665); the point 0.5 short of
  // it on the line from the start is inside the bar's footprint grown by base_clearance (the
  // bar spans x 3.2 to 3.8), so the base stops at the grown footprint's nearest edge instead.
  const double nx = 3.565, ny = -0.665;
  const double k = 0.5 / std::hypot(from.x - nx, from.y - ny);
  const Vec3 on_line{nx + (from.x - nx) * k, ny + (from.y - ny) * k, 0};
  EXPECT_NEAR(to.x, 3.2 - 0.25, 1e-5);
  EXPECT_NEAR(to.y, on_line.y, 1e-9);
  const double driven = std::hypot(to.x - from.x, to.y - from.y);
  EXPECT_EQ(o.ticks, static_cast<int>(std::ceil(driven / 0.5)));
  EXPECT_EQ(after.robot.at, "kitchen");  // an object: the room it stands in
  EXPECT_TRUE(holds(sim, "Near(milk)"));
  EXPECT_TRUE(holds(sim, "Near(kitchen)"));
  EXPECT_FALSE(holds(sim, "Near(living_room)"));
  EXPECT_TRUE(holds(sim, "Reachable(milk)"));
  expect_valid(sim);
}

TEST(Actions, MoveToNeverStopsOnFurniture) {
  // Every object and piece of furniture of the household: the base stops base_clearance clear
  // of every footprint (it stood inside the table and the bar before).
  const SemanticMap m = scene("household_service");
  std::vector<std::string> targets;
  for (const auto& o : m.objects) targets.push_back(o.id);
  for (const auto& l : m.locations)
    if (l.kind == LocationKind::Furniture || l.kind == LocationKind::Container)
      targets.push_back(l.id);
  for (const std::string& t : targets) {
    KinematicSimulator sim(m);
    ASSERT_EQ(run(sim, "MoveTo(" + t + ")").status, Status::Success) << t;
    const Vec3 p = sim.observe().robot.position;
    for (const auto& l : m.locations) {
      if ((l.kind != LocationKind::Furniture && l.kind != LocationKind::Container) || !l.size)
        continue;
      EXPECT_FALSE(std::abs(p.x - l.position.x) < l.size->x / 2 + 0.25 - 1e-6 &&
                   std::abs(p.y - l.position.y) < l.size->y / 2 + 0.25 - 1e-6)
          << "MoveTo(" << t << ") stops in " << l.id;
    }
  }
}

TEST(Actions, MoveToCarriesTheHeldObjectAndSetsAt) {
  KinematicSimulator sim(scene("household_service"));
  expect_success(sim, "MoveTo(milk)");
  expect_success(sim, "Pick(milk)");
  const Vec3 base = sim.observe().robot.position;
  const Vec3 milk = object(sim, "milk").position;
  expect_success(sim, "MoveTo(desk)");
  const Vec3 base2 = sim.observe().robot.position;
  const Vec3 milk2 = object(sim, "milk").position;
  EXPECT_NEAR(milk2.x - milk.x, base2.x - base.x, 1e-9);
  EXPECT_NEAR(milk2.y - milk.y, base2.y - base.y, 1e-9);
  EXPECT_DOUBLE_EQ(milk2.z, milk.z);
  EXPECT_EQ(sim.observe().robot.at, "desk");
  EXPECT_TRUE(holds(sim, "Near(desk)"));
  EXPECT_TRUE(holds(sim, "Holding(milk)"));
  expect_valid(sim);
}

TEST(Actions, MoveToARoomDrivesToItsCentre) {
  KinematicSimulator sim(scene("household_service"));
  expect_success(sim, "MoveTo(kitchen)");
  EXPECT_EQ(sim.observe().robot.position, (Vec3{4.5, 0, 0}));
  EXPECT_EQ(sim.observe().robot.at, "kitchen");
  EXPECT_TRUE(holds(sim, "Near(kitchen)"));
  // Already there: one tick, no motion.
  const Outcome o = run(sim, "MoveTo(kitchen)");
  EXPECT_EQ(o.ticks, 1);
  EXPECT_EQ(sim.observe().robot.position, (Vec3{4.5, 0, 0}));
}

TEST(Actions, AFixedArmCannotDrive) {
  KinematicSimulator sim(scene("cargo_sorting"));
  const Outcome o = run(sim, "MoveTo(table)");
  EXPECT_EQ(o.status, Status::Failure);
  EXPECT_EQ(o.reason, "MoveTo(table): a fixed manipulator cannot drive its base");
}

TEST(Actions, OpenDoorOpensTheContainer) {
  KinematicSimulator sim(scene("household_service"));
  Outcome o = run(sim, "Pick(juice)");
  EXPECT_EQ(o.status, Status::Failure);
  expect_success(sim, "MoveTo(juice)");
  o = run(sim, "Pick(juice)");
  EXPECT_EQ(o.reason, "Pick(juice): juice is inside closed fridge");
  o = run(sim, "OpenDoor(juice, fridge)");
  EXPECT_EQ(o.status, Status::Success) << o.reason;
  EXPECT_EQ(o.ticks, 2);
  EXPECT_TRUE(holds(sim, "Open(juice)"));
  EXPECT_EQ(sim.observe().find_location("fridge")->open, true);
  expect_success(sim, "Pick(juice)");
  expect_valid(sim);
}

TEST(Actions, InfeasibleStartsFailWithAReason) {
  KinematicSimulator cargo(scene("cargo_sorting"));
  auto reason = [](KinematicSimulator& sim, std::string_view action) {
    const Outcome o = run(sim, action);
    EXPECT_EQ(o.status, Status::Failure) << action;
    EXPECT_EQ(o.ticks, 1) << action;
    return o.reason;
  };
  EXPECT_EQ(reason(cargo, "Fly(object_1)"), "the simulator has no skill Fly");
  EXPECT_EQ(reason(cargo, "Pick(object_1, table)"), "Pick(object_1, table): Pick takes 1 argument");
  EXPECT_EQ(reason(cargo, "Pick(ghost)"), "Pick(ghost): ghost is not in the world");
  EXPECT_EQ(reason(cargo, "Place(object_1, position_12)"),
            "Place(object_1, position_12): object_1 is not in the gripper");
  expect_success(cargo, "Pick(object_1)");
  EXPECT_EQ(reason(cargo, "Pick(object_2)"), "Pick(object_2): the hand holds object_1");
  EXPECT_EQ(reason(cargo, "Pick(object_1)"), "Pick(object_1): object_1 is already held");
  EXPECT_EQ(reason(cargo, "Place(object_1, position_13)"),
            "Place(object_1, position_13): position_13 is not clear");
  EXPECT_EQ(reason(cargo, "Place(object_1, nowhere)"),
            "Place(object_1, nowhere): nowhere is not a location in the world");
  EXPECT_EQ(reason(cargo, "MoveAway(object_5, position_13, position_12)"),
            "MoveAway(object_5, position_13, position_12): the hand holds object_1");
  EXPECT_EQ(reason(cargo, "OpenDoor(object_1, table)"),
            "OpenDoor(object_1, table): table is not a container in the world");

  KinematicSimulator home(scene("household_service"));
  EXPECT_EQ(reason(home, "Pick(milk)"), "Pick(milk): milk is out of reach");
  EXPECT_EQ(reason(home, "OpenDoor(juice, fridge)"),
            "OpenDoor(juice, fridge): fridge is out of reach");
  SemanticMap blocked = scene("household_service");
  blocked.find_object("box")->position = {3.4, -0.7, 1.2};
  blocked.find_object("box")->on = "bar_front_4";
  KinematicSimulator behind(blocked);
  expect_success(behind, "MoveTo(milk)");
  EXPECT_EQ(reason(behind, "Pick(milk)"), "Pick(milk): milk is blocked by box");
  EXPECT_EQ(reason(behind, "MoveAway(box, bar_front_4, bar_position_4)"),
            "MoveAway(box, bar_front_4, bar_position_4): bar_position_4 is not clear");
}

TEST(Actions, HaltAbandonsTheActionAndKeepsAHeldObject) {
  KinematicSimulator sim(scene("cargo_sorting"));
  expect_success(sim, "Pick(object_1)");
  const atl::Atom place = atom("Place(object_1, position_12)");
  EXPECT_EQ(sim.start(place), Status::Running);
  sim.halt(place);
  EXPECT_TRUE(holds(sim, "Holding(object_1)"));
  EXPECT_TRUE(holds(sim, "Clear(position_12)"));
  EXPECT_EQ(sim.resume(place), Status::Failure);
  EXPECT_EQ(sim.failure_reason(), "Place(object_1, position_12) is not running");
  // Starting again starts from the beginning.
  EXPECT_EQ(run(sim, "Place(object_1, position_12)").ticks, 3);
  EXPECT_TRUE(holds(sim, "On(object_1, position_12)"));
}

TEST(Actions, AHaltedDriveStopsWhereItIs) {
  KinematicSimulator sim(scene("household_service"));
  const atl::Atom go = atom("MoveTo(fridge)");
  const Vec3 from = sim.observe().robot.position;
  EXPECT_EQ(sim.start(go), Status::Running);
  EXPECT_EQ(sim.resume(go), Status::Running);
  sim.halt(go);
  const Vec3 at = sim.observe().robot.position;
  EXPECT_NEAR(std::hypot(at.x - from.x, at.y - from.y), 1.0, 1e-6);  // 2 ticks at 0.5 m
  EXPECT_EQ(sim.observe().robot.at, "living_room");
  expect_valid(sim);
}

TEST(Actions, ResumeOfAnotherActionFails) {
  KinematicSimulator sim(scene("cargo_sorting"));
  EXPECT_EQ(sim.start(atom("Pick(object_1)")), Status::Running);
  EXPECT_EQ(sim.resume(atom("Pick(object_2)")), Status::Failure);
  EXPECT_EQ(sim.failure_reason(), "Pick(object_2) is not running");
  EXPECT_EQ(sim.start(atom("Pick(object_2)")), Status::Running);  // a new start replaces it
  EXPECT_EQ(sim.failure_reason(), "");
}

TEST(Actions, SkillTicksComeFromTheConfig) {
  SimulatorConfig c;
  c.skill_ticks["Pick"] = 1;
  c.skill_ticks["Place"] = 4;
  KinematicSimulator sim(scene("cargo_sorting"), c);
  EXPECT_EQ(sim.start(atom("Pick(object_1)")), Status::Success);
  EXPECT_EQ(run(sim, "Place(object_1, position_12)").ticks, 4);
}

TEST(Actions, ThePapersHardCaseStepByStep) {
  // Holding object_1, position_12 taken by another object: set object_1 down, move the other
  // away, pick object_1 again, place it.
  SemanticMap m = scene("cargo_sorting");
  map::Object& o4 = *m.find_object("object_4");
  o4.on = "position_12";
  o4.position.y = -0.1;
  KinematicSimulator sim(m);
  expect_success(sim, "Pick(object_1)");
  EXPECT_FALSE(holds(sim, "Clear(position_12)"));
  EXPECT_EQ(run(sim, "MoveAway(object_4, position_12, position_14)").status, Status::Failure);
  expect_success(sim, "PutDown(object_1, position_1)");
  expect_success(sim, "MoveAway(object_4, position_12, position_14)");
  EXPECT_TRUE(holds(sim, "Clear(position_12)"));
  expect_success(sim, "Pick(object_1)");
  expect_success(sim, "Place(object_1, position_12)");
  EXPECT_TRUE(holds(sim, "On(object_1, position_12)"));
  EXPECT_TRUE(holds(sim, "On(object_4, position_14)"));
  expect_valid(sim);
}

TEST(Observe, IsAValidMapThroughAWholeTask) {
  KinematicSimulator sim(scene("household_service"));
  for (const char* a : {"MoveTo(fridge)", "OpenDoor(juice, fridge)", "MoveTo(juice)", "Pick(juice)",
                        "MoveTo(table)", "Place(juice, table)", "MoveTo(kitchen)"}) {
    expect_success(sim, a);
    expect_valid(sim);
  }
  EXPECT_EQ(object(sim, "juice").on, "table_position_9");  // the free slot nearest the middle
  EXPECT_TRUE(holds(sim, "On(juice, table)"));
  EXPECT_EQ(sim.observe().robot.at, "kitchen");
}

TEST(Observe, TheSameRunGivesTheSameState) {
  auto final_map = [] {
    KinematicSimulator sim(scene("household_service"));
    for (const char* a : {"MoveTo(milk)", "Pick(milk)", "MoveTo(desk)", "Place(milk, desk)"})
      expect_success(sim, a);
    return map::write_map(sim.observe());
  };
  EXPECT_EQ(final_map(), final_map());
}

TEST(Observe, KeepsWhatTheSimulatorDoesNotTouch) {
  const SemanticMap m = scene("cargo_sorting");
  KinematicSimulator sim(m);
  EXPECT_EQ(map::write_map(sim.observe()), map::write_map(m));
}

TEST(Simulator, RejectsAnInvalidMap) {
  SemanticMap m = small_map();
  m.objects[0].on = "nowhere";
  EXPECT_THROW(KinematicSimulator{m}, InputError);
}

TEST(Simulator, LocatesWhatItHasAndSearchesForNothingElse) {
  // A belief's missing object keeps its name but has no place: not Located, nothing to find.
  SemanticMap m = scene("household_service");
  m.missing.push_back(*m.find_object("tea"));
  std::erase_if(m.objects, [](const map::Object& o) { return o.id == "tea"; });
  KinematicSimulator sim(m, load_simulator_config(kData + "/world/simulator.yaml"));
  EXPECT_TRUE(holds(sim, "Located(milk)"));
  EXPECT_FALSE(holds(sim, "Located(tea)"));
  EXPECT_FALSE(holds(sim, "Near(tea)"));
  EXPECT_FALSE(holds(sim, "On(tea, bar)"));
  EXPECT_TRUE(holds(sim, "Clear(bar_position_3)")) << "a missing object takes no spot";
  expect_success(sim, "Search(milk)");
  const Outcome o = run(sim, "Search(tea)");
  EXPECT_EQ(o.status, Status::Failure);
  EXPECT_EQ(o.reason, "Search(tea): tea is not in the world");
}

TEST(Simulator, NamesItsSkills) {
  EXPECT_EQ(KinematicSimulator::skill_names(),
            (std::vector<std::string>{"Pick", "Place", "PlaceIn", "PutDown", "MoveAway", "Unblock",
                                      "MoveTo", "OpenDoor", "Search"}));
}

// --- CallbackWorld ---------------------------------------------------------------------------

TEST(CallbackWorld, CallsTheRegisteredFunctions) {
  bool door_open = false;
  int steps = 0;
  std::vector<std::string> log;
  CallbackWorld w;
  w.on_condition("Open", [&](const atl::Atom& c) { return door_open && c.args[0] == "door"; })
      .on_action(
          "OpenDoor",
          [&](const atl::Atom&) {
            steps = 0;
            return Status::Running;
          },
          [&](const atl::Atom&) {
            door_open = ++steps >= 2;
            return door_open ? Status::Success : Status::Running;
          },
          [&](const atl::Atom& a) { log.push_back("halt " + a.text()); })
      .on_action("Wave", [&](const atl::Atom&) { return Status::Success; })
      .on_observe([] {
        SemanticMap m;
        m.robot.id = "toy";
        return m;
      });
  EXPECT_FALSE(holds(w, "Open(door)"));
  const atl::Atom open = atom("OpenDoor(door)");
  EXPECT_EQ(w.start(open), Status::Running);
  EXPECT_EQ(w.resume(open), Status::Running);
  EXPECT_EQ(w.resume(open), Status::Success);
  EXPECT_TRUE(holds(w, "Open(door)"));
  w.halt(open);
  EXPECT_EQ(log, (std::vector<std::string>{"halt OpenDoor(door)"}));
  EXPECT_EQ(w.start(atom("Wave()")), Status::Success);
  EXPECT_EQ(w.resume(atom("Wave()")), Status::Success);
  w.halt(atom("Wave()"));  // nothing registered: nothing happens
  EXPECT_EQ(w.observe().robot.id, "toy");
}

TEST(CallbackWorld, UnregisteredNamesAndFailures) {
  CallbackWorld w;
  EXPECT_THROW(holds(w, "On(a, b)"), std::invalid_argument);
  EXPECT_EQ(w.start(atom("Pick(a)")), Status::Failure);
  EXPECT_EQ(w.failure_reason(), "no function registered for action Pick");
  EXPECT_THROW(w.observe(), std::logic_error);

  w.on_action("Pick", [](const atl::Atom&) { return Status::Failure; });
  EXPECT_EQ(w.start(atom("Pick(a)")), Status::Failure);
  EXPECT_EQ(w.failure_reason(), "Pick(a) failed");
  w.on_action("Pick", [&](const atl::Atom&) {
    w.set_failure_reason("the gripper is jammed");
    return Status::Failure;
  });
  EXPECT_EQ(w.start(atom("Pick(a)")), Status::Failure);
  EXPECT_EQ(w.failure_reason(), "the gripper is jammed");
  w.on_action("Pick", [](const atl::Atom&) { return Status::Success; });
  EXPECT_EQ(w.start(atom("Pick(a)")), Status::Success);
  EXPECT_EQ(w.failure_reason(), "");
}

}  // namespace
