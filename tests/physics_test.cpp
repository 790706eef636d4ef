// Tests of the physics world (src/physics): the MuJoCo model built from maps (the shipped scenes
// and users' maps without slots or sizes), skills carried out by the arm, conditions measured
// from the physics, disturbances as physics, halting, determinism, and the settings file.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "llmbt/atl/atom.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/perception/camera.hpp"
#include "llmbt/perception/catalog.hpp"
#include "llmbt/perception/recognizer.hpp"
#include "llmbt/physics/mujoco_world.hpp"
#include "llmbt/world/disturbance.hpp"

namespace {

using namespace llmbt;
using bt::Status;

const std::string kData = LLMBT_DATA;

physics::PhysicsConfig settings() {
  return physics::load_physics_config(kData + "/world/mujoco.yaml", kData);
}
world::SimulatorConfig rules() {
  return world::load_simulator_config(kData + "/world/simulator.yaml");
}
map::SemanticMap scene(const std::string& name) {
  return map::read_map_file(kData + "/scenes/" + name + ".xml");
}
atl::Atom atom(std::string_view text) { return atl::parse_atom(text, "test", 0); }

struct Ended {
  Status status;
  std::string reason;
};

// The action from start to its end, a tick at a time as BTs Update drives it (at most 2000).
Ended carry_out(physics::MujocoWorld& w, const std::string& action, std::uint64_t& tick) {
  const atl::Atom a = atom(action);
  w.advance(++tick);
  Status s = w.start(a);
  for (int i = 0; s == Status::Running && i < 2000; ++i) {
    w.advance(++tick);
    s = w.resume(a);
  }
  return {s, w.failure_reason()};
}

const map::Object& object(const physics::MujocoWorld& w, const std::string& id,
                          map::SemanticMap& keep) {
  keep = w.observe();
  return *keep.find_object(id);
}

TEST(MujocoWorld, BuildsEveryShippedSceneAndTheObjectsStayWhereTheyStand) {
  for (const char* name : {"cargo_sorting", "household_service"}) {
    physics::MujocoWorld w(scene(name), settings(), rules());
    const map::SemanticMap before = w.observe();
    for (std::uint64_t t = 1; t <= 20; ++t) w.advance(t);  // a simulated second
    const map::SemanticMap after = w.observe();
    for (const map::Object& o : after.objects) {
      const map::Object& was = *before.find_object(o.id);
      EXPECT_LT(std::abs(o.position.z - was.position.z), 0.003) << name << " " << o.id;
      EXPECT_TRUE(w.holds(atom("On(" + o.id + ", " + *was.on + ")")))
          << name << " " << o.id << " on " << *was.on;
    }
    EXPECT_NEAR(w.time(), 1.0, 1e-9);
  }
}

TEST(MujocoWorld, BuildsUsersMapsWithoutSlotsOrSizes) {
  for (const auto& entry : std::filesystem::directory_iterator(LLMBT_TEST_DATA "/maps")) {
    if (entry.path().extension() != ".xml") continue;
    map::SemanticMap m;
    try {
      m = map::read_map_file(entry.path().string());
    } catch (const InputError&) {
      continue;  // the maps made to be refused
    }
    physics::MujocoWorld w(m, settings(), rules());
    w.advance(1);
    EXPECT_FALSE(w.observe().objects.empty()) << entry.path();
  }
}

TEST(MujocoWorld, PicksWithTheArmAndPlacesOnAShelfSlot) {
  physics::MujocoWorld w(scene("cargo_sorting"), settings(), rules());
  std::uint64_t tick = 0;
  EXPECT_TRUE(w.holds(atom("HandEmpty()")));
  const Ended pick = carry_out(w, "Pick(object_1)", tick);
  ASSERT_EQ(pick.status, Status::Success) << pick.reason;
  EXPECT_GT(tick, 20u) << "a motion over many ticks";
  EXPECT_TRUE(w.holds(atom("Holding(object_1)")));
  map::SemanticMap keep;
  EXPECT_GT(object(w, "object_1", keep).position.z, 0.05) << "lifted off the table";
  const Ended place = carry_out(w, "Place(object_1, position_12)", tick);
  ASSERT_EQ(place.status, Status::Success) << place.reason;
  for (int i = 0; i < 10; ++i) w.advance(++tick);
  EXPECT_TRUE(w.holds(atom("On(object_1, position_12)")));
  EXPECT_TRUE(w.holds(atom("HandEmpty()")));
  const map::Object& o = object(w, "object_1", keep);
  EXPECT_NEAR(o.position.x, 0.6, 0.01);
  EXPECT_NEAR(o.position.y, -0.1, 0.01);
}

TEST(MujocoWorld, ADroppedObjectFallsAndTheCarryFails) {
  physics::MujocoWorld w(scene("cargo_sorting"), settings(), rules(),
                         world::parse_disturbances("drop@start:Place", "test"), 1);
  std::uint64_t tick = 0;
  ASSERT_EQ(carry_out(w, "Pick(object_1)", tick).status, Status::Success);
  const Ended place = carry_out(w, "Place(object_1, position_12)", tick);
  EXPECT_EQ(place.status, Status::Failure);
  EXPECT_NE(place.reason.find("object_1 is not in the gripper"), std::string::npos) << place.reason;
  for (int i = 0; i < 40; ++i) w.advance(++tick);  // two seconds to land
  EXPECT_TRUE(w.holds(atom("HandEmpty()")));
  map::SemanticMap keep;
  const map::Object& o = object(w, "object_1", keep);
  EXPECT_LT(o.position.z, 0.05) << "back down on the table";
  EXPECT_TRUE(w.holds(atom("On(object_1, table)")));
  EXPECT_TRUE(w.pending_disturbances().empty());
}

// The tea stands 0.4 m in from the front of the 1.05 m bar and 0.2 m from its back: the arm
// cannot reach over the front to it (its upper arm meets the bar), so the base stands at the
// back; carried away, the tea does not knock over the milk 30 cm beside it.
TEST(MujocoWorld, TakesWhatStandsDeepOnAHighTopFromItsNearerSideAndCarriesItClearOfTheRest) {
  physics::MujocoWorld w(scene("household_service"), settings(), rules());
  std::uint64_t tick = 0;
  map::SemanticMap keep;
  const map::Vec3 milk = object(w, "milk", keep).position;
  ASSERT_EQ(carry_out(w, "MoveTo(tea)", tick).status, Status::Success);
  EXPECT_GT(w.observe().robot.position.x, 3.8) << "behind the bar (its back is at x 3.8)";
  const Ended pick = carry_out(w, "Pick(tea)", tick);
  ASSERT_EQ(pick.status, Status::Success) << pick.reason;
  ASSERT_EQ(carry_out(w, "MoveTo(table_position_8)", tick).status, Status::Success);
  const map::Vec3 now = object(w, "milk", keep).position;
  EXPECT_LT(std::hypot(now.x - milk.x, now.y - milk.y, now.z - milk.z), 0.01) << "untouched";
}

// A block dropped as the arm leaves the shelf lands on the floor just before the shelf's front;
// the base backs off before taking it from above, so the forearm stays clear of the shelf.
TEST(MujocoWorld, TakesABlockDroppedBeforeTheShelfFromTheFloor) {
  physics::MujocoWorld w(scene("household_service"), settings(), rules(),
                         world::parse_disturbances("drop:object_4@start:Place", "test"), 7);
  std::uint64_t tick = 0;
  ASSERT_EQ(carry_out(w, "MoveTo(object_4)", tick).status, Status::Success);
  ASSERT_EQ(carry_out(w, "Pick(object_4)", tick).status, Status::Success);
  EXPECT_EQ(carry_out(w, "Place(object_4, position_13)", tick).status, Status::Failure);
  for (int i = 0; i < 40; ++i) w.advance(++tick);  // two seconds to land
  map::SemanticMap keep;
  const map::Object& fallen = object(w, "object_4", keep);
  ASSERT_LT(fallen.position.z, 0.05) << "on the floor";
  ASSERT_LT(fallen.position.x, -1.8) << "before the shelf's front (x -2.0)";
  const Ended again = carry_out(w, "Pick(object_4)", tick);
  EXPECT_EQ(again.status, Status::Success) << again.reason;
}

TEST(MujocoWorld, AnObstacleIsABodyThatSettlesWhereTheRulesPutIt) {
  physics::MujocoWorld w(scene("cargo_sorting"), settings(), rules(),
                         world::parse_disturbances("obstacle_on:position_12@tick:2", "test"), 1);
  std::uint64_t tick = 0;
  std::vector<world::WorldEvent> events;
  for (; tick < 30; ++tick)
    for (auto& e : w.advance(tick + 1)) events.push_back(e);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(w.holds(atom("On(" + events[0].object + ", position_12)")));
  EXPECT_FALSE(w.holds(atom("Clear(position_12)")));
}

TEST(MujocoWorld, HaltingStopsTheArmAndKeepsWhatItHolds) {
  physics::MujocoWorld w(scene("cargo_sorting"), settings(), rules());
  std::uint64_t tick = 0;
  const atl::Atom pick = atom("Pick(object_2)");
  w.advance(++tick);
  ASSERT_EQ(w.start(pick), Status::Running);
  for (int i = 0; i < 10; ++i) {
    w.advance(++tick);
    ASSERT_EQ(w.resume(pick), Status::Running);
  }
  w.halt(pick);
  EXPECT_EQ(w.resume(pick), Status::Failure);
  EXPECT_TRUE(w.holds(atom("HandEmpty()")));
  // The next skill starts from where the arm stopped.
  EXPECT_EQ(carry_out(w, "Pick(object_2)", tick).status, Status::Success);
}

TEST(MujocoWorld, TheSameCallsGiveTheSameWorld) {
  auto run = [] {
    physics::MujocoWorld w(scene("cargo_sorting"), settings(), rules(),
                           world::parse_disturbances("drop@start:Place", "test"), 3);
    std::uint64_t tick = 0;
    carry_out(w, "Pick(object_3)", tick);
    carry_out(w, "Place(object_3, position_22)", tick);
    for (int i = 0; i < 20; ++i) w.advance(++tick);
    return map::write_map(w.observe());
  };
  EXPECT_EQ(run(), run());
}

TEST(MujocoWorld, ASkillTheGripperCannotDoFailsWithAReason) {
  map::SemanticMap m = scene("cargo_sorting");
  std::erase_if(m.objects, [](const map::Object& o) { return o.id == "object_2"; });
  m.find_object("object_1")->size = map::Vec3{0.2, 0.2, 0.05};  // wider than the fingers open
  physics::MujocoWorld w(m, settings(), rules());
  std::uint64_t tick = 0;
  const Ended pick = carry_out(w, "Pick(object_1)", tick);
  EXPECT_EQ(pick.status, Status::Failure);
  EXPECT_NE(pick.reason.find("too wide for the gripper"), std::string::npos) << pick.reason;
}

TEST(MujocoWorld, TheFridgeDoorTurnsOpenAndSwingsShut) {
  physics::MujocoWorld w(scene("household_service"), settings(), rules(),
                         world::parse_disturbances("close:fridge@done:OpenDoor", "test"), 1);
  std::uint64_t tick = 0;
  ASSERT_EQ(carry_out(w, "MoveTo(fridge)", tick).status, Status::Success);
  EXPECT_FALSE(w.holds(atom("Open(juice)")));
  const Ended open = carry_out(w, "OpenDoor(fridge, fridge)", tick);
  ASSERT_EQ(open.status, Status::Success) << open.reason;
  EXPECT_TRUE(w.holds(atom("Open(juice)")));
  for (int i = 0; i < 40; ++i) w.advance(++tick);  // the door swings shut over a second
  EXPECT_FALSE(w.holds(atom("Open(juice)")));
}

// Item 5 of the physics world: its camera frames (MuJoCo's renderer, RGB-D) become the cloud
// the recognizer reads, and it finds every object of the scene there by its colour and shape,
// and nothing of the robot, which filters itself out.
TEST(MujocoWorld, ItsRenderedCameraFramesAreRecognizedAsTheScene) {
  const perception::Catalog catalog = perception::load_catalog(kData + "/perception/catalog.yaml");
  physics::PhysicsConfig c = settings();
  for (const perception::ColorEntry& e : catalog.colors) c.colors[e.name] = e.rgb;
  for (const auto& [word, shape] : catalog.shapes) c.shapes[word] = perception::to_string(shape);
  physics::MujocoWorld w(scene("cargo_sorting"), c, rules());
  for (std::uint64_t t = 1; t <= 10; ++t) w.advance(t);
  const auto s = perception::load_camera_settings(kData + "/perception/camera.yaml");
  const perception::Camera camera(s, catalog);
  const map::SemanticMap now = w.observe();
  const perception::CameraPose pose = camera.pose_for(now);
  physics::Picture p = w.view(pose.position, pose.look_at, s.fov_y_deg, s.width, s.height);
  const perception::Recognizer recognizer(
      perception::load_recognizer_settings(kData + "/perception/recognizer.yaml"), catalog);
  const perception::Recognition r = recognizer.recognize(
      perception::cloud_from_rgbd({p.width, p.height, p.rgb, p.depth_m}, pose, s, 1), now);
  EXPECT_EQ(r.objects.size(), now.objects.size()) << "each object once, nothing else";
  for (const map::Object& o : now.objects) {
    const auto seen = std::find_if(r.objects.begin(), r.objects.end(), [&](const auto& d) {
      return std::hypot(d.centre.x - o.position.x, d.centre.y - o.position.y,
                        d.centre.z - o.position.z) < 0.03;
    });
    ASSERT_NE(seen, r.objects.end()) << o.id;
    EXPECT_EQ(seen->color, o.color) << o.id;
  }
}

TEST(PhysicsConfig, AnUnknownSettingIsAnErrorWithItsLine) {
  const std::string path = ::testing::TempDir() + "/mujoco_bad.yaml";
  std::ofstream(path) << "timestep: 0.002\nspeed_of_light: 3\n";
  try {
    physics::load_physics_config(path, kData);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("speed_of_light"), std::string::npos);
  }
}

TEST(PhysicsConfig, ARobotFileThatIsNotMjcfIsAnError) {
  const std::string dir = ::testing::TempDir() + "/physics_data";
  std::filesystem::create_directories(dir + "/robots");
  std::ofstream(dir + "/robots/arm.xml") << "<robot/>";
  std::ofstream(dir + "/robots/base.xml") << "<robot/>";
  std::ofstream(dir + "/mujoco.yaml") << "arm_file: robots/arm.xml\nbase_file: robots/base.xml\n";
  const physics::PhysicsConfig c = physics::load_physics_config(dir + "/mujoco.yaml", dir);
  EXPECT_THROW(physics::MujocoWorld(scene("cargo_sorting"), c, rules()), InputError);
}

}  // namespace
