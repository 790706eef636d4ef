// Maps without slots or sizes: inferred extents (map/extents.hpp), the free-space placement rule
// (map/free_space.hpp), and whole runs on hand-written slotless maps (data/examples/) with the
// disturbances of a free-space place.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "llmbt/atl/atl.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/extents.hpp"
#include "llmbt/map/free_space.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/update/trace.hpp"
#include "llmbt/update/update_loop.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"

namespace llmbt {
namespace {

using map::Location;
using map::LocationKind;
using map::Object;
using map::SemanticMap;
using map::Vec3;

std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

Location place(std::string id, LocationKind kind, Vec3 at, std::optional<Vec3> size = {},
               std::optional<std::string> parent = {}) {
  Location l;
  l.id = id;
  l.name = id;
  l.kind = kind;
  l.position = at;
  l.size = size;
  l.parent = std::move(parent);
  return l;
}

Object thing(std::string id, Vec3 at, std::optional<Vec3> size, std::string on) {
  Object o;
  o.id = id;
  o.name = id;
  o.color = "red";
  o.shape = "cuboid";
  o.position = at;
  o.size = size;
  o.on = std::move(on);
  return o;
}

SemanticMap arm_at(std::vector<Location> places, std::vector<Object> objects) {
  SemanticMap m;
  m.robot.id = "arm";
  m.locations = std::move(places);
  m.objects = std::move(objects);
  return m;
}

// --- extents -----------------------------------------------------------------------------------

TEST(Extents, AMapWithEverySizeIsLeftAsItIs) {
  SemanticMap m = map::read_map_file(data("scenes/household_service.xml"));
  // The shipped scene gives every size but its shelf layers'.
  for (const map::Inference& i : map::complete_extents(m, {}))
    EXPECT_EQ(i.id.rfind("layer_", 0), 0u) << i.text;
  SemanticMap again = m;
  EXPECT_TRUE(map::complete_extents(again, {}).empty());
  EXPECT_EQ(map::write_map(again), map::write_map(m));
}

TEST(Extents, FurnitureTakesItsKindsDefaultGrownToCoverWhatStandsOnIt) {
  SemanticMap m = arm_at({place("desk", LocationKind::Furniture, {1, 0, 0})},
                         {thing("a", {1.2, 0, 0.8}, Vec3{0.1, 0.1, 0.1}, "desk"),
                          thing("b", {0.3, 0, 0.8}, Vec3{0.1, 0.1, 0.1}, "desk")});
  const auto notes = map::complete_extents(m, {});
  ASSERT_EQ(notes.size(), 1u);
  const Vec3 size = *m.locations[0].size;
  // b is 0.7 m from the position: 2 * (0.7 + 0.05 + 0.03 margin) across; y stays the default.
  EXPECT_NEAR(size.x, 1.56, 1e-9);
  EXPECT_NEAR(size.y, 0.5, 1e-9);
  EXPECT_NEAR(size.z, 0.75, 1e-9);  // the objects' bottoms
  EXPECT_EQ(notes[0].text,
            "desk: no extent, using 1.56 x 0.50 m around its position (the furniture default, "
            "grown to cover the 2 objects on it); top at 0.75 m (from the bottoms of the objects "
            "on it)");
}

TEST(Extents, ChildrenComeFirstAndGiveTheirUnion) {
  SemanticMap m =
      arm_at({place("shelf", LocationKind::Furniture, {0, 1, 0}),
              place("low", LocationKind::Layer, {0, 1, 0.3}, {}, "shelf"),
              place("high", LocationKind::Layer, {0, 1, 1.1}, Vec3{1.2, 0.4, 0.35}, "shelf")},
             {});
  map::complete_extents(m, {});
  EXPECT_EQ(*m.locations[1].size, (Vec3{0.8, 0.3, 0.3}));  // the layer default
  const Vec3 shelf = *m.locations[0].size;
  EXPECT_NEAR(shelf.x, 1.2, 1e-9);
  EXPECT_NEAR(shelf.y, 0.4, 1e-9);
  EXPECT_NEAR(shelf.z, 1.45, 1e-9);  // the high layer and its free height
}

TEST(Extents, ARecognizedPlaneGivesTheFootprintAndTheCentre) {
  SemanticMap m = arm_at({place("table", LocationKind::Furniture, {1, 0, 0}),
                          place("tray", LocationKind::Surface, {0, 1, 0.5})},
                         {thing("pen", {0, 1, 0.52}, {}, "tray")});
  const std::vector<map::SupportPlane> planes{{{1.1, 0.05, 0.72}, 1.4, 0.7},
                                              {{3, 3, 0.5}, 0.3, 0.3}};
  const auto notes = map::complete_extents(m, {}, planes);
  const Location& table = m.locations[0];
  EXPECT_NEAR(table.position.x, 1.1, 1e-9);
  EXPECT_NEAR(table.size->x, 1.4, 1e-9);
  EXPECT_NEAR(table.size->z, 0.72, 1e-9);
  EXPECT_EQ(*m.locations[1].size, (Vec3{0.6, 0.4, 0.4}));  // the far plane is not the tray's
  ASSERT_EQ(notes.size(), 3u);
  EXPECT_EQ(notes[2].text, "pen: no size, using 0.06 x 0.06 x 0.06 m");
}

TEST(Extents, RulesComeFromTheShippedFileWithErrorsNamingTheLine) {
  EXPECT_EQ(map::load_extent_rules(data("map/extents.yaml")), map::ExtentRules{});
  const std::string path = testing::TempDir() + "llmbt_extents.yaml";
  std::ofstream(path) << "margin: 0.02\nby_kind:\n  table: [1, 1, 1]\n";
  try {
    map::load_extent_rules(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.reason().find("unknown location kind 'table'"), std::string::npos) << e.reason();
  }
}

// --- the placement rule ------------------------------------------------------------------------

TEST(FreePose, NearestTheRobotAndClearOfWhatStandsThereByTheMargin) {
  SemanticMap m = arm_at({place("desk", LocationKind::Furniture, {1, 0, 0}, Vec3{0.6, 0.4, 0.7})},
                         {thing("cup", {0.75, 0, 0.75}, Vec3{0.1, 0.1, 0.1}, "desk")});
  const map::PlacementRules rules;
  auto pose = map::free_pose(m, m.locations[0], 0.1, 0.1, rules);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->z, 0.7, 1e-9);
  // The cup takes the edge nearest the arm: the pose is beside it, 0.12 apart at least.
  EXPECT_GE(std::max(std::abs(pose->x - 0.75), std::abs(pose->y)), 0.12 - 1e-9);
  EXPECT_LE(pose->x, 0.9);
  EXPECT_TRUE(map::is_free_space(m, m.locations[0]));
  // Too big for what is left, or for the desk at all.
  EXPECT_FALSE(map::free_pose(m, m.locations[0], 0.45, 0.35, rules));
  EXPECT_FALSE(map::free_pose(m, m.locations[0], 0.7, 0.1, rules));
}

TEST(FreePose, AHugePlaceIsSearchedOnABoundedGrid) {
  SemanticMap m = arm_at({place("hall", LocationKind::Room, {0, 0, 0}, Vec3{500, 500, 3})}, {});
  auto pose = map::free_pose(m, m.locations[0], 0.1, 0.1, {});
  ASSERT_TRUE(pose);
  EXPECT_LT(std::hypot(pose->x, pose->y), 2.0);  // near the robot, at a coarse pitch
}

TEST(FreeSpace, SlotsOfTheMapsOwnMakeAPlaceSlotted) {
  SemanticMap m = map::read_map_file(data("scenes/household_service.xml"));
  EXPECT_FALSE(map::is_free_space(m, *m.find_location("table")));  // 18 slots
  EXPECT_FALSE(map::is_free_space(m, *m.find_location("desk")));   // its top is a surface
  EXPECT_TRUE(map::is_free_space(m, *m.find_location("desk_top")));
  EXPECT_TRUE(map::is_free_space(m, *m.find_location("kitchen")));  // its floor
}

// --- whole runs on hand-written slotless maps ----------------------------------------------------

struct RunOutcome {
  update::Result result;
  SemanticMap final_map;
  std::string trace;
};

RunOutcome run_map(const SemanticMap& m, const std::string& goals_text,
                   const std::string& disturb = "", std::uint64_t seed = 7) {
  const atl::Library lib = atl::load_library(data("atl/" + map::to_string(m.robot.kind) + ".yaml"));
  const auto goals = atl::parse_atoms(goals_text, "goals", 0);
  std::vector<world::Disturbance> ds;
  if (disturb == "random")
    ds.push_back(world::random_disturbance(m, lib, goals, seed));
  else if (!disturb.empty())
    ds = world::parse_disturbances(disturb, "test");
  world::KinematicSimulator sim(m, world::load_simulator_config(data("world/simulator.yaml")), ds,
                                seed);
  bt::Tree tree = update::initial_tree(lib, goals);
  std::ostringstream trace_text;
  update::Trace trace(&trace_text);
  RunOutcome r{update::run(tree, sim, update::Task{lib, goals}, update::Bounds{}, &trace),
               sim.observe(), ""};
  r.trace = trace_text.str();
  return r;
}

SemanticMap example(const std::string& name) {
  return map::read_map_file(data("examples/" + name + ".xml"));
}

// No two objects standing on `place` overlap.
void expect_apart(const SemanticMap& m, const std::string& place) {
  std::vector<const Object*> on;
  for (const Object& o : m.objects)
    if (!o.holder && map::within(m, o.id, place)) on.push_back(&o);
  for (std::size_t i = 0; i < on.size(); ++i)
    for (std::size_t j = i + 1; j < on.size(); ++j) {
      const Object &a = *on[i], &b = *on[j];
      const bool apart = std::abs(a.position.x - b.position.x) >= (a.size->x + b.size->x) / 2 ||
                         std::abs(a.position.y - b.position.y) >= (a.size->y + b.size->y) / 2;
      EXPECT_TRUE(apart) << a.id << " overlaps " << b.id << " on " << place;
    }
}

TEST(SlotlessRuns, SeveralObjectsOnOneDeskInARowNeverOverlap) {
  const RunOutcome r = run_map(example("my_flat"),
                               "On(mug, desk); On(remote, desk); On(novel, desk); "
                               "On(apple, desk)");
  ASSERT_EQ(r.result.verdict, update::Verdict::Success) << r.result.reason;
  expect_apart(r.final_map, "desk");
  int spots = 0;
  for (const Location& l : r.final_map.locations) spots += l.generated && l.parent == "desk";
  EXPECT_GE(spots, 4);  // one for each object, and one free for the next when there is room
  EXPECT_NO_THROW(map::validate(r.final_map, "final"));
}

TEST(SlotlessRuns, AFixedArmSortsOntoTraysWithoutSlots) {
  const RunOutcome r =
      run_map(example("workbench"), "On(bolt_box, right_tray); On(red_cube, right_tray)");
  ASSERT_EQ(r.result.verdict, update::Verdict::Success) << r.result.reason;
  expect_apart(r.final_map, "right_tray");
}

TEST(SlotlessRuns, ADropOnTheWayIsPickedUpAgain) {
  const RunOutcome r = run_map(example("my_flat"), "On(juice, desk)", "drop:juice@start:MoveTo");
  EXPECT_EQ(r.result.verdict, update::Verdict::Success) << r.result.reason;
  EXPECT_NE(r.trace.find("\"kind\":\"drop\""), std::string::npos);
}

TEST(SlotlessRuns, AnObstacleOnTheChosenSpotIsMovedAway) {
  const RunOutcome r =
      run_map(example("workbench"), "On(red_cube, right_tray)", "obstacle_on:right_tray@done:Pick");
  ASSERT_EQ(r.result.verdict, update::Verdict::Success) << r.result.reason;
  EXPECT_NE(r.trace.find("appeared on right_tray"), std::string::npos);
  expect_apart(r.final_map, "right_tray");
}

TEST(SlotlessRuns, RandomDisturbancesOfFreeSpacePlacesAreRecovered) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const RunOutcome r =
        run_map(example("my_flat"), "On(remote, sofa); On(mug, desk)", "random", seed);
    EXPECT_EQ(r.result.verdict, update::Verdict::Success) << seed << ": " << r.result.reason;
  }
}

// The free slot nearest the arm was clear of a; an obstacle that appears in front of a stands
// right behind it. Setting something down there would block the obstacle, so the free slot
// moves aside (the table is wide enough) instead of making Unblock put one back in the way.
TEST(SlotlessRuns, AFreeSlotAnObjectNowStandsBehindMovesAside) {
  const SemanticMap m =
      arm_at({place("table", LocationKind::Surface, {0.75, 0, 0.7}, Vec3{0.3, 0.4, 0.3})},
             {thing("a", {0.85, 0, 0.73}, Vec3{0.06, 0.06, 0.06}, "table")});
  world::KinematicSimulator sim(m, world::load_simulator_config(data("world/simulator.yaml")),
                                world::parse_disturbances("block:a@tick:1", "test"));
  auto free_slot = [&sim] {
    const SemanticMap now = sim.observe();
    for (const Location& l : now.locations)
      if (l.generated && std::none_of(now.objects.begin(), now.objects.end(),
                                      [&](const Object& o) { return o.on == l.id; }))
        return l.position;
    return Vec3{0, 0, -1};
  };
  EXPECT_LE(std::abs(free_slot().y), 0.02);  // nearest the arm, in line with a
  ASSERT_EQ(sim.advance(1).size(), 1u);
  const SemanticMap after = sim.observe();  // alive while `obstacle` points into it
  const Object* obstacle = after.find_object("obstacle_1");
  ASSERT_NE(obstacle, nullptr);
  EXPECT_GE(std::abs(free_slot().y - obstacle->position.y), 0.06) << "still in front";
}

// A small stool that holds one cube: a second one needs MakeRoomIn, which moves the first away.
SemanticMap crowded_tray() {
  return arm_at({place("tray", LocationKind::Furniture, {0.5, 0, 0}, Vec3{0.12, 0.12, 0.7}),
                 place("table", LocationKind::Surface, {0, 0.5, 0.7}, Vec3{0.6, 0.4, 0.3})},
                {thing("a", {0.5, 0, 0.725}, Vec3{0.05, 0.05, 0.05}, "tray"),
                 thing("b", {0, 0.5, 0.725}, Vec3{0.05, 0.05, 0.05}, "table")});
}

TEST(SlotlessRuns, AFullSurfaceMakesRoomAndSaysWhy) {
  const RunOutcome r = run_map(crowded_tray(), "On(b, tray)");
  ASSERT_EQ(r.result.verdict, update::Verdict::Success) << r.result.reason;
  EXPECT_NE(r.trace.find("Clear(place) fails for tray_spot_1"), std::string::npos) << r.trace;
  EXPECT_NE(r.trace.find("\"action\":\"MakeRoomIn(b, tray, tray_spot_1)\""), std::string::npos);
  const RunOutcome both = run_map(crowded_tray(), "On(a, tray); On(b, tray)");
  EXPECT_EQ(both.result.verdict, update::Verdict::ConflictingGoals)
      << both.result.reason << both.trace;
}

TEST(SlotlessRuns, TheFinalMapKeepsItsGeneratedSlotsAcrossARoundTrip) {
  const RunOutcome r = run_map(example("workbench"), "On(red_cube, right_tray)");
  ASSERT_EQ(r.result.verdict, update::Verdict::Success);
  const SemanticMap again = map::parse_map(map::write_map(r.final_map), "final_map.xml");
  const Location& tray = *again.find_location("right_tray");
  EXPECT_TRUE(map::is_free_space(again, tray));
  const Object& cube = *again.find_object("red_cube");
  EXPECT_TRUE(again.find_location(*cube.on)->generated);
  const RunOutcome next = run_map(again, "On(bolt_box, right_tray)");
  EXPECT_EQ(next.result.verdict, update::Verdict::Success) << next.result.reason;
  expect_apart(next.final_map, "right_tray");
}

}  // namespace
}  // namespace llmbt
