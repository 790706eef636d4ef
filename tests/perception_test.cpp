// The perception module: cloud files, the simulated camera, the recognizer on clouds of known
// scenes (touching objects, a half-hidden object, a stack, an empty table), the tracker, and
// PerceivingWorld's search for an object seen gone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/perception/camera.hpp"
#include "llmbt/perception/perceiving_world.hpp"
#include "llmbt/perception/recognizer.hpp"
#include "llmbt/perception/tracker.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"

namespace {

using namespace llmbt;
using namespace llmbt::perception;

std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

const Catalog& catalog() {
  static const Catalog c = load_catalog(data("perception/catalog.yaml"));
  return c;
}
const Camera& camera() {
  static const Camera c(load_camera_settings(data("perception/camera.yaml")), catalog());
  return c;
}
const Recognizer& recognizer() {
  static const Recognizer r(load_recognizer_settings(data("perception/recognizer.yaml")),
                            catalog());
  return r;
}

map::SemanticMap cargo() { return map::read_map_file(data("scenes/cargo_sorting.xml")); }

Recognition look(const map::SemanticMap& scene, std::uint64_t seed = 1) {
  return recognizer().recognize(camera().capture(scene, camera().pose_for(scene), seed), scene);
}

double distance(const map::Vec3& a, const map::Vec3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

// The detection nearest to `o`'s centre, nullptr when none is within 2 cm.
const Detection* seen_as(const Recognition& r, const map::Object& o) {
  const Detection* best = nullptr;
  for (const Detection& d : r.objects)
    if (distance(d.centre, o.position) < 0.02 &&
        (!best || distance(d.centre, o.position) < distance(best->centre, o.position)))
      best = &d;
  return best;
}

map::Object cube(std::string id, std::string color, map::Vec3 centre, double side, std::string on) {
  map::Object o;
  o.id = std::move(id);
  o.name = "block";
  o.color = std::move(color);
  o.shape = "cube";
  o.position = centre;
  o.size = map::Vec3{side, side, side};
  o.on = std::move(on);
  return o;
}

// --- cloud files --------------------------------------------------------------------------------

TEST(CloudFiles, PcdAndPlyRoundTripThePoints) {
  PointCloud c;
  c.width = 2;
  c.height = 2;
  c.origin = {-0.4, 0.1, 1.0};
  c.orientation[0] = 0.5, c.orientation[1] = -0.5, c.orientation[2] = 0.5, c.orientation[3] = -0.5;
  c.points = {{0.1f, 0.2f, 0.3f, 255, 0, 7}, {}, {1.5f, -2.25f, 0.125f, 1, 2, 3}, {}};
  const float nan = std::nanf("");
  c.points[1].x = c.points[1].y = c.points[1].z = nan;
  c.points[3] = {-1, -1, -1, 200, 100, 50};

  const PointCloud pcd = parse_pcd(format_pcd(c), "t.pcd");
  ASSERT_EQ(pcd.points.size(), 4u);
  EXPECT_EQ(pcd.width, 2u);
  EXPECT_EQ(pcd.height, 2u);
  EXPECT_FALSE(pcd.points[1].valid());
  EXPECT_FLOAT_EQ(pcd.points[2].y, -2.25f);
  EXPECT_EQ(pcd.points[3].g, 100);
  EXPECT_EQ(pcd.points[0].b, 7);
  EXPECT_DOUBLE_EQ(pcd.origin.x, -0.4);
  EXPECT_DOUBLE_EQ(pcd.orientation[3], -0.5);

  const PointCloud ply = parse_ply(format_ply(c), "t.ply");
  ASSERT_EQ(ply.points.size(), 3u);  // PLY leaves out the pixels without a return
  EXPECT_FLOAT_EQ(ply.points[1].x, 1.5f);
  EXPECT_EQ(ply.points[2].r, 200);
}

TEST(CloudFiles, AsciiPcdAndPlyAsOtherToolsWriteThem) {
  // PCL writes rgb as the float whose bits are 0x00RRGGBB, here (64, 64, 64).
  const std::uint32_t packed = 0x404040;
  float rgb;
  std::memcpy(&rgb, &packed, 4);
  char value[32];
  std::snprintf(value, sizeof value, "%.9g", static_cast<double>(rgb));
  const PointCloud pcd = parse_pcd(
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
      "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
      "0.5 0.25 1 " +
          std::string(value) + "\nnan nan nan 0\n",
      "a.pcd");
  ASSERT_EQ(pcd.points.size(), 2u);
  EXPECT_FLOAT_EQ(pcd.points[0].y, 0.25f);
  EXPECT_EQ(pcd.points[0].r, 64);
  EXPECT_FALSE(pcd.points[1].valid());

  const PointCloud ply = parse_ply(
      "ply\nformat ascii 1.0\ncomment by hand\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nproperty float nx\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nelement face 0\n"
      "property list uchar int vertex_indices\nend_header\n1 2 3 0 10 20 30\n4 5 6 0 40 50 60\n",
      "a.ply");
  ASSERT_EQ(ply.points.size(), 2u);
  EXPECT_FLOAT_EQ(ply.points[1].z, 6.0f);
  EXPECT_EQ(ply.points[1].b, 60);
}

// Found by fuzz_cloud: an ascii rgb past 32 bits was cast to one (undefined behaviour), and so
// was a coordinate past float's range.
TEST(CloudFiles, ValuesBeyondTheirTypeAreRefusedOrNoPoint) {
  const std::string header =
      "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 2\n"
      "HEIGHT 1\nPOINTS 2\nDATA ascii\n";
  try {
    parse_pcd(header + "0.5 0.1 0.75 0\n0.5 0.1 0.75 7156711680\n", "big.pcd");
    ADD_FAILURE() << "a 33-bit color was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 11) << e.what();
    EXPECT_NE(e.reason().find("no packed color"), std::string::npos) << e.what();
  }
  const PointCloud far = parse_pcd(header + "1e300 0 0 0\n0.5 0.1 0.75 255\n", "far.pcd");
  ASSERT_EQ(far.points.size(), 2u);
  EXPECT_FALSE(far.points[0].valid());
  EXPECT_TRUE(far.points[1].valid());
}

struct Malformed {
  std::string text;
  int line;
  std::string says;
};

// Each case is refused with its line and a reason that says what is wrong.
template <typename Parse>
void expect_refused(const std::vector<Malformed>& cases, Parse parse) {
  for (const auto& c : cases) {
    try {
      parse(c.text);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.reason().find(c.says), std::string::npos) << e.what();
    }
  }
}

TEST(CloudFiles, MalformedFilesNameTheLine) {
  const std::string head =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n";
  expect_refused(
      {
          {"VERSION 0.7\nFIELDS x y z\n", 2, "no DATA"},
          {"VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nDATA ascii\n1 2\n", 2,
           "no field 'z'"},
          {"VERSION 0.7\nFIELDS x y z\nSIZE 4 4\n", 3, "SIZE has 2 values"},
          {"VERSION 0.7\nFIELDS x y z\nTYPE F F Q\n", 3, "unknown TYPE 'Q'"},
          {"VERSION 0.7\nWIDTH many\n", 2, "not a number: 'many'"},
          {"VERSION 0.7\nCOLOR red\n", 2, "unknown PCD header line 'COLOR'"},
          {head + "POINTS 3\nDATA ascii\n", 9, "POINTS 3 is not WIDTH x HEIGHT"},
          {head + "DATA binary_compressed\n", 8, "binary_compressed is not read"},
          {head + "DATA ascii\n1 2 3\n", 9, "ends after 1 of 2 points"},
          {head + "DATA ascii\n1 2 3\n1 2\n", 10, "a point has 2 values"},
          {head + "DATA ascii\n1 2 3\n1 x 3\n", 10, "not a number: 'x'"},
          {head + "DATA binary\n0123456789", 8, "holds 0 of 2 points"},
          // found by fuzz_cloud: a 1-byte float read 4 bytes past the last record
          {"VERSION 0.7\nFIELDS x y z rgb\nSIZE 1 1 1 1\nWIDTH 2\nDATA binary\n12345678", 2,
           "field 'x' is TYPE F of SIZE 1"},
      },
      [](const std::string& text) { parse_pcd(text, "bad.pcd"); });
  expect_refused(
      {
          {"solid cube\n", 1, "does not begin with 'ply'"},
          {"ply\nformat binary_big_endian 1.0\n", 2, "binary_big_endian is not read"},
          {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", 4, "no end_header"},
          {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
           "property float z\nend_header\n1 2\n",
           8, "a vertex has 2 values"},
          {"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\n", 4,
           "unknown property type"},
      },
      [](const std::string& text) { parse_ply(text, "bad.ply"); });
}

// --- camera -------------------------------------------------------------------------------------

// A 4 x 2 frame looking along +x from 1 m up, every pixel 2 m deep but one beyond the range.
TEST(RgbdFrames, EachPixelBecomesThePointAtItsDepthAndOneOutOfRangeNone) {
  CameraSettings s;
  s.width = 4, s.height = 2, s.fov_y_deg = 90, s.depth_noise = 0, s.max_range = 5;
  RgbdFrame f{4, 2, std::vector<std::uint8_t>(24), std::vector<float>(8, 2.0F)};
  for (std::size_t i = 0; i < 8; ++i)
    f.rgb[3 * i] = 10, f.rgb[3 * i + 1] = 20, f.rgb[3 * i + 2] = 30;
  f.depth_m[5] = 9;  // past max_range
  const PointCloud c = cloud_from_rgbd(f, {{0, 0, 1}, {1, 0, 1}}, s, 1);
  ASSERT_EQ(c.points.size(), 8u);
  EXPECT_EQ(c.width, 4u);
  EXPECT_EQ(c.height, 2u);
  EXPECT_FALSE(c.points[5].valid());
  for (std::size_t i : {0u, 1u, 2u, 3u, 4u, 6u, 7u}) {
    ASSERT_TRUE(c.points[i].valid()) << i;
    EXPECT_NEAR(c.points[i].x, 2.0, 1e-5) << "depth is along the view axis";
    EXPECT_EQ(c.points[i].g, 20);
  }
  // The top-left pixel is above the camera and to its left (+y when looking along +x).
  EXPECT_GT(c.points[0].z, 1);
  EXPECT_GT(c.points[0].y, 0);
  EXPECT_LT(c.points[7].z, 1);
  EXPECT_LT(c.points[7].y, 0);
  // 90 degrees up and down over 2 pixels: the centre of the top row is half way to the edge.
  EXPECT_NEAR(c.points[0].z, 1 + 2 * 0.5, 1e-5);
  f.depth_m.pop_back();
  EXPECT_THROW(cloud_from_rgbd(f, {{0, 0, 1}, {1, 0, 1}}, s, 1), std::invalid_argument);
}

TEST(Camera, TheSameSeedGivesTheSameCloudAndAnotherSeedOtherNoise) {
  const map::SemanticMap scene = cargo();
  const PointCloud a = camera().capture(scene, camera().pose_for(scene), 7);
  const PointCloud b = camera().capture(scene, camera().pose_for(scene), 7);
  const PointCloud c = camera().capture(scene, camera().pose_for(scene), 8);
  EXPECT_EQ(format_pcd(a), format_pcd(b));
  EXPECT_NE(format_pcd(a), format_pcd(c));
  EXPECT_EQ(a.width, 320u);
  EXPECT_EQ(a.height, 240u);
  EXPECT_GT(a.valid_points(), a.points.size() / 2);
}

TEST(Camera, TheRangeLimitDropsFarReturns) {
  CameraSettings s = load_camera_settings(data("perception/camera.yaml"));
  s.max_range = 0.9;  // the table is nearer than that, the shelf and floor farther
  const Camera near(s, catalog());
  const map::SemanticMap scene = cargo();
  const PointCloud cloud = near.capture(scene, near.pose_for(scene), 1);
  for (const Point& p : cloud.points) {
    if (!p.valid()) continue;
    const double r = std::sqrt((p.x - cloud.origin.x) * (p.x - cloud.origin.x) +
                               (p.y - cloud.origin.y) * (p.y - cloud.origin.y) +
                               (p.z - cloud.origin.z) * (p.z - cloud.origin.z));
    ASSERT_LE(r, 0.9 + 0.01);
  }
  EXPECT_LT(cloud.valid_points(), camera().capture(scene, near.pose_for(scene), 1).valid_points());
}

TEST(Camera, AHeldObjectAndAnUnpaintableColor) {
  map::SemanticMap scene = cargo();
  const std::size_t all = look(scene).objects.size();
  scene.objects[0].on.reset();
  scene.objects[0].holder = "robot";  // in the gripper: not drawn
  EXPECT_EQ(look(scene).objects.size(), all - 1);
  scene.objects[1].color = "chartreuse";
  try {
    camera().capture(scene, camera().pose_for(scene), 1, "s.xml");
    ADD_FAILURE() << "painted an unknown color";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "s.xml");
    EXPECT_NE(e.reason().find("chartreuse"), std::string::npos);
  }
}

// --- recognizer ---------------------------------------------------------------------------------

TEST(Recognizer, TheCargoSceneIsSeenAsItIs) {
  const map::SemanticMap scene = cargo();
  const Recognition r = look(scene);
  ASSERT_EQ(r.objects.size(), scene.objects.size());
  for (const map::Object& o : scene.objects) {
    const Detection* d = seen_as(r, o);
    ASSERT_NE(d, nullptr) << o.id;
    EXPECT_LT(distance(d->centre, o.position), 0.01) << o.id;
    EXPECT_EQ(d->color, o.color) << o.id;
    EXPECT_EQ(catalog().shape_class(o.shape), d->shape_class) << o.id;
    EXPECT_EQ(d->support, *o.on) << o.id;
    EXPECT_EQ(d->name, o.name) << o.id;
  }
  EXPECT_EQ(r.support_planes, 5);  // the table top, three layers and the shelf top
}

TEST(Recognizer, TouchingObjectsOfTwoColorsComeApart) {
  map::SemanticMap scene = cargo();
  scene.objects.clear();
  scene.objects.push_back(cube("object_1", "red", {0.3, 0.025, 0.025}, 0.05, "position_2"));
  scene.objects.push_back(cube("object_2", "blue", {0.3, -0.025, 0.025}, 0.05, "position_2"));
  const Recognition r = look(scene);
  ASSERT_EQ(r.objects.size(), 2u);
  for (const map::Object& o : scene.objects) {
    const Detection* d = seen_as(r, o);
    ASSERT_NE(d, nullptr) << o.id;
    EXPECT_EQ(d->color, o.color);
    EXPECT_EQ(d->shape_class, ShapeClass::Box);
    EXPECT_LT(distance(d->centre, o.position), 0.01);
  }
}

TEST(Recognizer, AnObjectHalfHiddenBehindATallerOneIsStillFound) {
  map::SemanticMap scene = cargo();
  scene.objects.clear();
  // The camera looks along +x: the tall cylinder at x 0.25 hides the front of the cube.
  map::Object front = cube("object_1", "yellow", {0.25, 0.0, 0.06}, 0.05, "position_2");
  front.shape = "cylinder";
  front.size = map::Vec3{0.05, 0.05, 0.12};
  scene.objects.push_back(front);
  scene.objects.push_back(cube("object_2", "green", {0.33, 0.0, 0.025}, 0.05, "position_2"));
  const Recognition r = look(scene);
  ASSERT_EQ(r.objects.size(), 2u);
  const Detection* hidden = nullptr;
  for (const Detection& d : r.objects)
    if (d.color == "green") hidden = &d;
  ASSERT_NE(hidden, nullptr);
  EXPECT_EQ(hidden->shape_class, ShapeClass::Box);
  EXPECT_LT(distance(hidden->centre, scene.objects[1].position), 0.02);
}

TEST(Recognizer, AnEmptyTableHoldsNothing) {
  map::SemanticMap scene = cargo();
  scene.objects.clear();
  const Recognition r = look(scene);
  EXPECT_TRUE(r.objects.empty());
  EXPECT_EQ(r.support_planes, 5);
}

TEST(Recognizer, AnObstacleOnTopStandsOnTheObjectBelow) {
  map::SemanticMap scene = cargo();
  map::Object lid = cube("obstacle_1", "grey", {0.3, 0.1, 0.08}, 0.06, "position_1");
  lid.name = "obstacle";
  lid.shape = "cuboid";
  scene.objects.push_back(lid);
  const Recognition r = look(scene);
  const Detection* top = nullptr;
  for (const Detection& d : r.objects)
    if (d.color == "grey") top = &d;
  ASSERT_NE(top, nullptr);
  EXPECT_EQ(top->name, "obstacle");
  ASSERT_TRUE(top->on.has_value());
  EXPECT_EQ(r.objects[*top->on].color, "green");  // object_1, the green block
  // The map's rule: the obstacle's bottom is the block's top.
  const Detection& below = r.objects[*top->on];
  EXPECT_NEAR(top->centre.z - top->size.z / 2, below.centre.z + below.size.z / 2, 1e-9);
  EXPECT_NEAR(top->centre.z, 0.08, 0.01);
}

TEST(Recognizer, TheSemanticMapIsValidSchemaV1) {
  const map::SemanticMap scene = cargo();
  const map::SemanticMap m = to_semantic_map(look(scene), scene);
  EXPECT_NO_THROW(map::validate(m, "perceived"));
  EXPECT_EQ(map::parse_map(map::write_map(m), "perceived").objects.size(), scene.objects.size());
  EXPECT_EQ(m.objects.front().id, "object_1");
}

// --- catalog ------------------------------------------------------------------------------------

TEST(Catalog, PaintedColorsAreNamedBackAndObjectsByShapeColorAndSize) {
  for (const ColorEntry& c : catalog().colors) EXPECT_EQ(catalog().color_name(c.rgb), c.name);
  const KnownObject* k = catalog().identify(ShapeClass::Box, "grey", {0.06, 0.06, 0.06});
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->name, "obstacle");
  EXPECT_EQ(catalog().identify(ShapeClass::Sphere, "red", {0.05, 0.05, 0.05})->name, "ball");
  EXPECT_EQ(catalog().identify(ShapeClass::Cylinder, "red", {0.066, 0.066, 0.12})->name, "coke");
  EXPECT_EQ(catalog().identify(ShapeClass::Sphere, "pink", {0.5, 0.5, 0.5}), nullptr);
}

// --- tracker ------------------------------------------------------------------------------------

TEST(Tracker, IdsFollowObjectsThatMoveAndGoAway) {
  map::SemanticMap scene = cargo();
  Tracker tracker(scene, catalog());
  map::SemanticMap moved = scene;
  // object_3 (blue ball) to an empty slot far off; object_1 (green block) removed.
  map::Object& ball = *moved.find_object("object_3");
  ball.position = {0.6, 0.1, 0.325};
  ball.on = "position_14";
  moved.objects.erase(moved.objects.begin());
  const PointCloud cloud = camera().capture(moved, camera().pose_for(moved), 3);
  tracker.update(recognizer().recognize(cloud, scene), cloud);
  const map::SemanticMap& b = tracker.belief();
  ASSERT_NE(b.find_object("object_3"), nullptr);
  EXPECT_EQ(*b.find_object("object_3")->on, "position_14");
  EXPECT_EQ(b.find_object("object_1"), nullptr);  // its place was seen empty
  EXPECT_EQ(b.objects.size(), scene.objects.size() - 1);
}

TEST(Tracker, AnObjectOutOfSightIsKeptAndAReleasedOneIsFoundAgain) {
  map::SemanticMap scene = cargo();
  Tracker tracker(scene, catalog());
  tracker.set_held("object_2", {0.3, 0.0, 0.08});
  EXPECT_EQ(tracker.belief().find_object("object_2")->holder, "robot");
  // The hand sets it down on position_14; the camera sees it there. object_10 is outside a
  // narrow camera's view and is kept as believed.
  map::SemanticMap world = scene;
  map::Object& cyl = *world.find_object("object_2");
  cyl.position = {0.6, 0.1, 0.33};
  cyl.on = "position_14";
  tracker.set_held(std::nullopt);
  CameraSettings s = load_camera_settings(data("perception/camera.yaml"));
  s.fov_y_deg = 30;
  const Camera narrow(s, catalog());
  const PointCloud cloud = narrow.capture(world, narrow.pose_for(world), 4);
  tracker.update(recognizer().recognize(cloud, scene), cloud);
  const map::SemanticMap& b = tracker.belief();
  ASSERT_NE(b.find_object("object_2"), nullptr);
  EXPECT_FALSE(b.find_object("object_2")->holder.has_value());
  EXPECT_EQ(*b.find_object("object_2")->on, "position_14");
  ASSERT_NE(b.find_object("object_10"), nullptr);
  EXPECT_EQ(b.objects.size(), scene.objects.size());
}

// Re-identification: cargo with a second green block (object_11) on position_12; the camera's
// frame of `world` folded into `tracker`.
map::SemanticMap cargo_with_twin() {
  map::SemanticMap scene = cargo();
  scene.objects.push_back(cube("object_11", "green", {0.6, -0.1, 0.325}, 0.05, "position_12"));
  return scene;
}

void see(Tracker& tracker, const map::SemanticMap& world, const map::SemanticMap& places,
         std::uint64_t seed) {
  const PointCloud cloud = camera().capture(world, camera().pose_for(world), seed);
  tracker.update(recognizer().recognize(cloud, places), cloud);
}

map::SemanticMap without(map::SemanticMap m, const std::vector<std::string>& ids) {
  std::erase_if(m.objects, [&](const map::Object& o) {
    return std::find(ids.begin(), ids.end(), o.id) != ids.end();
  });
  return m;
}

map::Object green_block_on_15() {
  return cube("moved", "green", {0.6, 0.2, 0.325}, 0.05, "position_15");
}

TEST(Tracker, AnObjectSeenGoneIsFoundAgainElsewhereUnderItsId) {
  const map::SemanticMap scene = cargo();
  Tracker tracker(scene, catalog());
  map::SemanticMap world = without(scene, {"object_1"});  // taken away out of view
  see(tracker, world, scene, 5);
  EXPECT_EQ(tracker.belief().find_object("object_1"), nullptr);
  EXPECT_EQ(tracker.report().missing, std::vector<std::string>{"object_1"});
  ASSERT_EQ(tracker.missing().size(), 1u);
  world.objects.push_back(green_block_on_15());  // and set down where the camera sees it
  see(tracker, world, scene, 6);
  const map::Object* found = tracker.belief().find_object("object_1");
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(*found->on, "position_15");
  EXPECT_EQ(tracker.report().found_again, std::vector<std::string>{"object_1"});
  EXPECT_TRUE(tracker.missing().empty());
  EXPECT_EQ(tracker.belief().objects.size(), scene.objects.size());
}

// While the arm takes object_1 up (the skill still runs, so the world has it on its place), a
// frame sees it lifted in the fingers, and another not at all: neither is news. Once the skill
// has ended, a place seen empty is.
TEST(Tracker, WhatTheArmIsHandlingIsNotMissingUntilItsSkillEnds) {
  const map::SemanticMap scene = cargo();
  Tracker tracker(scene, catalog());
  tracker.set_handling({"object_1"});
  map::SemanticMap lifted = scene;
  lifted.find_object("object_1")->position.z += 0.05;
  lifted.find_object("object_1")->on.reset();
  see(tracker, lifted, scene, 5);
  see(tracker, without(scene, {"object_1"}), scene, 6);
  const map::Object* kept = tracker.belief().find_object("object_1");
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(kept->on, scene.find_object("object_1")->on);
  EXPECT_TRUE(tracker.missing().empty());
  EXPECT_EQ(tracker.belief().objects.size(), scene.objects.size());
  tracker.set_handling({});
  see(tracker, without(scene, {"object_1"}), scene, 7);
  EXPECT_EQ(tracker.report().missing, std::vector<std::string>{"object_1"});
}

TEST(Tracker, ADetectionTwoMissingObjectsFitEquallyIsKeptApartAndReported) {
  const map::SemanticMap scene = cargo_with_twin();
  Tracker tracker(scene, catalog());
  map::SemanticMap world = without(scene, {"object_1", "object_11"});
  see(tracker, world, scene, 7);
  EXPECT_EQ(tracker.missing().size(), 2u);
  world.objects.push_back(green_block_on_15());  // one of the two comes back: which?
  see(tracker, world, scene, 8);
  const TrackerReport& r = tracker.report();
  ASSERT_EQ(r.ambiguous.size(), 1u);
  EXPECT_EQ(r.ambiguous[0].id, "object_12");  // fresh: past every id in use or missing
  EXPECT_EQ(r.ambiguous[0].candidates, (std::vector<std::string>{"object_1", "object_11"}));
  EXPECT_TRUE(r.found_again.empty());
  EXPECT_EQ(tracker.missing().size(), 2u);
  ASSERT_NE(tracker.belief().find_object("object_12"), nullptr);
  EXPECT_EQ(*tracker.belief().find_object("object_12")->on, "position_15");
}

TEST(Tracker, OfTwoIdenticalObjectsTheOneMovedInViewKeepsItsId) {
  const map::SemanticMap scene = cargo_with_twin();
  Tracker tracker(scene, catalog());
  map::SemanticMap world = without(scene, {"object_1"});
  world.objects.push_back(green_block_on_15());
  see(tracker, world, scene, 9);
  const map::SemanticMap& b = tracker.belief();
  ASSERT_NE(b.find_object("object_1"), nullptr);
  EXPECT_EQ(*b.find_object("object_1")->on, "position_15");
  ASSERT_NE(b.find_object("object_11"), nullptr);
  EXPECT_EQ(*b.find_object("object_11")->on, "position_12");
  EXPECT_TRUE(tracker.report().missing.empty());
  EXPECT_TRUE(tracker.report().ambiguous.empty());
}

TEST(Tracker, AMissingObjectOfAnotherSizeIsNotTheOneSeen) {
  const map::SemanticMap scene = cargo();
  Tracker tracker(scene, catalog());
  map::SemanticMap world = without(scene, {"object_1"});
  see(tracker, world, scene, 10);
  map::Object bigger = green_block_on_15();
  bigger.size = map::Vec3{0.08, 0.08, 0.08};
  bigger.position.z = 0.34;
  world.objects.push_back(bigger);
  see(tracker, world, scene, 11);
  EXPECT_EQ(tracker.belief().find_object("object_1"), nullptr);
  EXPECT_TRUE(tracker.report().found_again.empty());
  EXPECT_EQ(tracker.missing().size(), 1u);
}

// A detection as the recognizer gives it, for looks made up by hand (an empty cloud: no place is
// seen through).
Detection detection(std::string name, std::string color, ShapeClass shape, map::Vec3 centre,
                    map::Vec3 size, std::string support) {
  Detection d;
  d.name = std::move(name);
  d.color = std::move(color);
  d.shape_class = shape;
  d.shape = shape == ShapeClass::Cylinder ? "cylinder" : "box";
  d.centre = centre;
  d.size = size;
  d.support = std::move(support);
  return d;
}

void see_only(Tracker& tracker, std::vector<Detection> seen) {
  Recognition r;
  r.objects = std::move(seen);
  tracker.update(r, PointCloud{});
}

// The top of the cargo slot the one-object scenes below stand their object on.
double slot_top() {
  static const double top = map::support_height(*cargo().find_location("position_15"));
  return top;
}

// A scene of the cargo places with one object, named as its id, resting on position_15.
map::SemanticMap with_only(const std::string& id, const std::string& color,
                           const std::string& shape, map::Vec3 size) {
  map::SemanticMap scene = cargo();
  map::Object o = cube(id, color, {0.6, 0.2, slot_top() + size.z / 2}, size.x, "position_15");
  o.name = id;
  o.shape = shape;
  o.size = size;
  scene.objects = {o};
  return scene;
}

TEST(Tracker, AFreshIdThatTurnsOutToBeAMissingObjectGivesWayToIt) {
  // A bottle seen in part far from where the belief has it gets an id of its own; then its place
  // is taken by something else (it is missing), and the part-seen one, seen whole now, fits it.
  const map::SemanticMap scene = with_only("water", "blue", "cylinder", {0.07, 0.07, 0.25});
  const map::Object& water = scene.objects.front();
  Tracker tracker(scene, catalog());
  const map::Vec3 far{0.3, -0.3, 0.45};
  see_only(tracker,
           {detection("unknown", "blue", ShapeClass::Box, far, {0.07, 0.07, 0.07}, "position_1")});
  ASSERT_EQ(tracker.belief().objects.size(), 2u);
  const std::string made = tracker.belief().objects.back().id;
  EXPECT_NE(made, "water");
  see_only(
      tracker,
      {detection("box", "red", ShapeClass::Box, water.position, {0.1, 0.1, 0.25}, "position_15"),
       detection("water", "blue", ShapeClass::Cylinder, far, {0.07, 0.07, 0.25}, "position_1")});
  const map::Object* back = tracker.belief().find_object("water");
  ASSERT_NE(back, nullptr) << "the made id kept the bottle";
  EXPECT_NEAR(back->position.x, far.x, 1e-9);
  EXPECT_NEAR(back->position.y, far.y, 1e-9);
  EXPECT_EQ(tracker.belief().find_object(made), nullptr);
  EXPECT_TRUE(tracker.missing().empty());
  EXPECT_EQ(tracker.report().found_again, std::vector<std::string>{"water"});
}

TEST(Tracker, AnUnnamedDetectionOfAnotherShapeClassMayStillBeTheMissingOne) {
  // A carton seen edge-on reads as a cylinder, and so as nothing the catalog names.
  const map::SemanticMap scene = with_only("milk", "white", "cuboid", {0.07, 0.07, 0.2});
  const map::Object& milk = scene.objects.front();
  Tracker tracker(scene, catalog());
  see_only(tracker, {detection("box", "red", ShapeClass::Box, milk.position, {0.1, 0.1, 0.2},
                               "position_15")});
  ASSERT_EQ(tracker.missing().size(), 1u);
  const map::Vec3 elsewhere{0.3, -0.3, 0.425};
  see_only(tracker, {detection("unknown", "white", ShapeClass::Cylinder, elsewhere,
                               {0.08, 0.08, 0.2}, "position_1")});
  EXPECT_EQ(tracker.report().found_again, std::vector<std::string>{"milk"});
  ASSERT_NE(tracker.belief().find_object("milk"), nullptr);
  EXPECT_NEAR(tracker.belief().find_object("milk")->position.x, elsewhere.x, 1e-9);
  EXPECT_NEAR(tracker.belief().find_object("milk")->position.y, elsewhere.y, 1e-9);
}

TEST(Tracker, OfAMissingObjectAndAnIdOfTheTrackersOwnThatFitTheOlderIsTaken) {
  const map::SemanticMap scene = with_only("water", "blue", "cylinder", {0.07, 0.07, 0.25});
  const map::Object& water = scene.objects.front();
  Tracker tracker(scene, catalog());
  const map::Vec3 far{0.3, -0.3, 0.45}, elsewhere{0.3, 0.3, 0.45};
  const map::Vec3 bottle{0.07, 0.07, 0.25};
  see_only(tracker,
           {detection("unknown", "blue", ShapeClass::Cylinder, far, bottle, "position_1")});
  const std::string made = tracker.belief().objects.back().id;
  see_only(tracker,
           {detection("box", "red", ShapeClass::Box, water.position, bottle, "position_15"),
            detection("box", "red", ShapeClass::Box, far, bottle, "position_1")});
  ASSERT_EQ(tracker.missing().size(), 2u);
  see_only(tracker,
           {detection("unknown", "blue", ShapeClass::Cylinder, elsewhere, bottle, "position_2")});
  EXPECT_EQ(tracker.report().found_again, std::vector<std::string>{"water"});
  EXPECT_TRUE(tracker.report().ambiguous.empty());
  ASSERT_EQ(tracker.missing().size(), 1u);
  EXPECT_EQ(tracker.missing().front().id, made);
}

TEST(Tracker, AThingSeenTwiceOverItselfIsNotStoodOnItself) {
  // A loaf and a second, narrower detection of the same loaf beside it: one does not stand on
  // the other (only something flat of another color is taken to be under a box).
  const map::SemanticMap scene = with_only("bread", "yellow", "cuboid", {0.18, 0.1, 0.1});
  const map::Object& bread = scene.objects.front();
  const double top = slot_top();
  Tracker tracker(scene, catalog());
  see_only(tracker, {detection("bread", "yellow", ShapeClass::Box, bread.position, *bread.size,
                               "position_15"),
                     detection("unknown", "yellow", ShapeClass::Cylinder, {0.55, 0.22, top + 0.04},
                               {0.084, 0.084, 0.08}, "position_15")});
  ASSERT_NE(tracker.belief().find_object("bread"), nullptr);
  const map::Object& seen = *tracker.belief().find_object("bread");
  EXPECT_DOUBLE_EQ(seen.size->z, 0.1);
  EXPECT_NEAR(seen.position.z - seen.size->z / 2, top, 1e-9) << "it rests on its slot";
}

TEST(Tracker, AnObjectSeenInPartStillRestsOnItsSupport) {
  // Only the lower half of a carton shows (over a fridge's door edge, say): it keeps its size
  // and stands on its slot, not sunk half into what is under the slot.
  const map::SemanticMap scene = with_only("milk", "white", "cuboid", {0.07, 0.07, 0.2});
  const double top = slot_top();
  Tracker tracker(scene, catalog());
  see_only(tracker, {detection("unknown", "white", ShapeClass::Box, {0.61, 0.2, top + 0.05},
                               {0.07, 0.07, 0.1}, "position_15")});
  const map::Object& seen = *tracker.belief().find_object("milk");
  EXPECT_DOUBLE_EQ(seen.size->z, 0.2);
  EXPECT_NEAR(seen.position.z, top + 0.1, 1e-9);
  EXPECT_NEAR(seen.position.x, 0.61, 1e-9);
}

TEST(Tracker, ABoxSeenFaceOnMayLookShallowerButNotLarger) {
  // The recognizer gives a box seen from its front the depth of its width.
  const map::SemanticMap scene = with_only("cookie_box", "blue", "cuboid", {0.12, 0.08, 0.06});
  const map::Object& box = scene.objects.front();
  const double top = slot_top();
  for (const double depth : {0.08, 0.2}) {
    Tracker tracker(scene, catalog());
    see_only(tracker,
             {detection("box", "red", ShapeClass::Box, box.position, *box.size, "position_15")});
    ASSERT_EQ(tracker.missing().size(), 1u);
    see_only(tracker, {detection("unknown", "blue", ShapeClass::Box, {0.3, -0.3, top + 0.03},
                                 {depth, 0.08, 0.06}, "position_1")});
    EXPECT_EQ(tracker.report().found_again.size(), depth < 0.12 ? 1u : 0u) << depth;
  }
}

TEST(Tracker, ASliverIsNoObjectAndTakesNoOnesPlace) {
  // The edge of a bottle seen past a panel: 2 mm across. It neither becomes an object nor
  // crowds the bottle out of its place.
  map::SemanticMap scene = cargo();
  Tracker tracker(scene, catalog());
  const map::Object& o = scene.objects.front();
  see_only(tracker,
           {detection("unknown", "grey", ShapeClass::Box, o.position, {0.002, 0.02, 0.04}, *o.on)});
  EXPECT_EQ(tracker.belief().objects.size(), scene.objects.size());
  EXPECT_TRUE(tracker.missing().empty());
}

// --- a mobile robot's look: several views at one moment -------------------------------------

map::SemanticMap household_at(double x, double y, const std::string& room) {
  map::SemanticMap scene = map::read_map_file(data("scenes/household_service.xml"));
  scene.robot.position = {x, y, 0};
  scene.robot.at = room;
  return scene;
}

// `m` with object `id` set down at `centre` on `on`.
map::SemanticMap moved(map::SemanticMap m, const std::string& id, map::Vec3 centre,
                       const std::string& on) {
  map::Object& o = *m.find_object(id);
  o.position = centre;
  o.on = on;
  return m;
}

struct Look {
  std::vector<PointCloud> clouds;
  std::vector<Recognition> frames;
};

Look look_around(const map::SemanticMap& world, const map::SemanticMap& belief) {
  Look l;
  std::uint64_t seed = 11;
  for (const CameraPose& view : camera().views_for(world)) {
    l.clouds.push_back(camera().capture(world, view, seed++));
    l.frames.push_back(recognizer().recognize(l.clouds.back(), belief));
  }
  return l;
}

TEST(MobileCamera, EveryLayerOfTheShelfBesideTheRobotIsLookedAtUnderTheBoardAbove) {
  // Next to the shelf's end, a block set down on layer 1, under the board of layer 2.
  map::SemanticMap world = household_at(-1.87, -0.78, "living_room");
  world.objects.push_back(cube("obstacle_1", "grey", {-2.2, -1.0, 0.43}, 0.06, "position_14"));
  const std::vector<CameraPose> views = camera().views_for(world);
  ASSERT_GE(views.size(), 3u);
  for (int layer = 0; layer < 3; ++layer) {  // the shelf is nearest: its levels come first
    EXPECT_NEAR(views[layer].look_at.z, 0.4 * (layer + 1), 1e-9);
    EXPECT_LT(views[layer].position.z, 0.4 * (layer + 2) - 0.02) << "above the board over it";
  }
  const Look l = look_around(world, world);
  const map::Object& placed = world.objects.back();
  bool found = false;
  for (const Recognition& r : l.frames)
    if (const Detection* d = seen_as(r, placed)) found = found || d->support == "position_14";
  EXPECT_TRUE(found) << "the block under layer 2 was not seen on position_14";
}

TEST(MobileCamera, AnObjectMovedBetweenTwoViewsOfOneLookKeepsItsId) {
  // In front of the shelf: object_3 (blue block) goes from layer 2 to layer 1. The view of
  // layer 1 comes first; folded one frame at a time it would be a new object there and then
  // gone from layer 2.
  const map::SemanticMap before = household_at(-1.6, -1.2, "living_room");
  Tracker tracker(before, catalog());
  const Look l = look_around(moved(before, "object_3", {-2.2, -1.2, 0.425}, "position_13"), before);
  tracker.update(l.frames, l.clouds);
  const map::Object* seen = tracker.belief().find_object("object_3");
  ASSERT_NE(seen, nullptr);
  EXPECT_EQ(*seen->on, "position_13");
  EXPECT_EQ(tracker.belief().objects.size(), before.objects.size()) << "a new id was made";
}

TEST(MobileCamera, AHalfHiddenObjectKeepsItsSize) {
  // At the bar, a box set down just in front of the water hides part of the bottle.
  map::SemanticMap world = household_at(3.105, -1.07, "kitchen");
  map::Object box = cube("obstacle_1", "grey", {3.4, -1.3, 1.175}, 0.06, "bar_front_2");
  box.size = map::Vec3{0.06, 0.06, 0.25};
  world.objects.push_back(box);
  const map::Object water = *world.find_object("water");
  Tracker tracker(world, catalog());
  const Look l = look_around(world, world);
  double widest = 0;  // of the water's detections
  for (const Recognition& r : l.frames)
    if (const Detection* d = seen_as(r, water)) widest = std::max(widest, d->size.x);
  ASSERT_GT(widest, 0) << "the water was not seen";
  EXPECT_LT(widest, water.size->x - 0.01) << "the view was not partial; the test shows nothing";
  tracker.update(l.frames, l.clouds);
  EXPECT_EQ(tracker.belief().find_object("water")->size->x, water.size->x);
}

TEST(MobileCamera, APlaceOnTheFarEdgeWithNothingBehindItIsSeenEmpty) {
  // At the bar the tea's slot is seen from above; past it the rays leave the counter and
  // return nothing, so only the bare top tells that the tea is gone.
  const map::SemanticMap before = household_at(3.105, -1.07, "kitchen");
  Tracker tracker(before, catalog());
  const Look l = look_around(without(before, {"tea"}), before);
  tracker.update(l.frames, l.clouds);
  EXPECT_EQ(tracker.belief().find_object("tea"), nullptr);
  EXPECT_EQ(tracker.report().missing, std::vector<std::string>{"tea"});
  ASSERT_NE(tracker.belief().find_missing("tea"), nullptr);
}

TEST(MobileCamera, ANamedObjectSeenElsewhereWhileItsPlaceIsOutOfViewWasMovedThere) {
  // The robot at the desk sees the milk on it; the bar, where the belief has the milk, is in
  // the kitchen, out of view. One milk, moved, not a second one.
  const map::SemanticMap before = household_at(-1.6, 0.7, "living_room");
  Tracker tracker(before, catalog());
  const Look l = look_around(moved(before, "milk", {-1.8, 1.4, 0.85}, "desk_top"), before);
  tracker.update(l.frames, l.clouds);
  const map::Object* seen = tracker.belief().find_object("milk");
  ASSERT_NE(seen, nullptr);
  EXPECT_EQ(*seen->on, "desk_top");
  const auto milks = std::count_if(tracker.belief().objects.begin(), tracker.belief().objects.end(),
                                   [](const map::Object& o) { return o.name == "milk"; });
  EXPECT_EQ(milks, 1) << "a second milk was made";
}

const world::SimulatorConfig& rules() {
  static const world::SimulatorConfig r =
      world::load_simulator_config(data("world/simulator.yaml"));
  return r;
}

TEST(MobileCamera, ABoxSetOnAFlatBarStandsOnItInTheBelief) {
  // The box hides most of the chocolate under it; its points reach down to the table. The
  // belief has it on top of the chocolate, as the world has it, so Pick knows it is blocked.
  const map::SemanticMap before = household_at(-0.3, 0.7, "living_room");
  map::SemanticMap world = before;
  map::Object lid = cube("obstacle_1", "grey", {0.5, 0.7, 0.80}, 0.06, "table_position_1");
  lid.name = "obstacle";
  lid.shape = "cuboid";
  world.objects.push_back(lid);
  Tracker tracker(before, catalog());
  const Look l = look_around(world, before);
  tracker.update(l.frames, l.clouds);
  const map::SemanticMap& b = tracker.belief();
  const auto grey = std::find_if(b.objects.begin(), b.objects.end(),
                                 [](const map::Object& o) { return o.color == "grey"; });
  ASSERT_NE(grey, b.objects.end());
  const map::Object* chocolate = b.find_object("chocolate");
  ASSERT_NE(chocolate, nullptr);
  EXPECT_NEAR(grey->position.z - grey->size->z / 2, chocolate->position.z + chocolate->size->z / 2,
              1e-9);
  const world::KinematicSimulator model(b, rules());
  EXPECT_TRUE(model.holds({"Blocks", {grey->id, "chocolate"}}));
  EXPECT_FALSE(model.holds({"Reachable", {"chocolate"}}));
}

// --- PerceivingWorld's Search --------------------------------------------------------------------

// `action` from its start to its end, at most `most` ticks.
bt::Status carry_out(world::World& w, const atl::Atom& action, int most = 500) {
  bt::Status status = w.start(action);
  for (int tick = 0; tick < most && status == bt::Status::Running; ++tick)
    status = w.resume(action);
  return status;
}

// The robot at the bar, where the belief (the scene) has the tea; in the world a person has
// moved it by `disturbance` (or taken it away: "") before the first look.
struct AtTheBar {
  explicit AtTheBar(const std::string& disturbance, const std::string& away = "")
      : scene(household_at(3.105, -1.07, "kitchen")),
        sim(away.empty() ? scene : without(scene, {away}), rules(),
            disturbance.empty() ? std::vector<world::Disturbance>{}
                                : world::parse_disturbances(disturbance, "test"),
            1) {
    sim.advance(1);
    eyes = std::make_unique<PerceivingWorld>(sim, camera(), recognizer(), scene, rules(),
                                             LoopSettings{});
  }
  // Search(object) from start to its end, at most 500 ticks.
  bt::Status search(const std::string& object) { return carry_out(*eyes, {"Search", {object}}); }
  map::SemanticMap scene;
  world::KinematicSimulator sim;
  std::unique_ptr<PerceivingWorld> eyes;
};

TEST(PerceivingSearch, ADriveToAnObjectGoesWhereTheBeliefHasIt) {
  // In the living room: the tea went from the bar to the counter unseen. MoveTo(tea) takes the
  // robot to the bar, where it believes the tea is, and there it sees the tea gone.
  const map::SemanticMap scene = household_at(-0.8, 0.6, "living_room");
  world::KinematicSimulator sim(scene, rules(),
                                world::parse_disturbances("move:tea>counter_top@tick:1", "t"), 1);
  sim.advance(1);
  PerceivingWorld eyes(sim, camera(), recognizer(), scene, rules(), LoopSettings{});
  ASSERT_EQ(carry_out(eyes, {"MoveTo", {"tea"}}), bt::Status::Success) << eyes.failure_reason();
  EXPECT_TRUE(sim.holds({"Near", {"bar_position_3"}}));
  EXPECT_FALSE(sim.holds({"Near", {"tea"}})) << "it drove to the tea the world has";
  EXPECT_FALSE(eyes.holds({"Located", {"tea"}}));
}

TEST(PerceivingSearch, AnObjectMovedOntoOtherFurnitureOutOfViewIsFound) {
  AtTheBar at("move:tea>counter_top@tick:1");
  ASSERT_FALSE(at.eyes->holds({"Located", {"tea"}})) << "the bar was not seen without the tea";
  EXPECT_EQ(at.search("tea"), bt::Status::Success) << at.eyes->failure_reason();
  EXPECT_TRUE(at.eyes->holds({"Located", {"tea"}}));
  EXPECT_TRUE(at.eyes->holds({"On", {"tea", "counter"}}));
  EXPECT_TRUE(at.eyes->holds({"Near", {"tea"}})) << "the search ends where it saw the tea";
}

TEST(PerceivingSearch, ASearchOpensAClosedContainerToLookInside) {
  // The fridge is closed in the scene: the tea goes into it while it is open for a moment.
  map::SemanticMap scene = household_at(3.105, -1.07, "kitchen");
  scene.find_location("fridge")->open = true;
  world::KinematicSimulator sim(
      scene, rules(),
      world::parse_disturbances("move:tea>fridge_position_2@tick:1,close:fridge@tick:2", "t"), 1);
  sim.advance(1);
  sim.advance(2);
  ASSERT_EQ(sim.observe().find_location("fridge")->open, false);
  PerceivingWorld eyes(sim, camera(), recognizer(), scene, rules(), LoopSettings{});
  EXPECT_EQ(carry_out(eyes, {"Search", {"tea"}}), bt::Status::Success) << eyes.failure_reason();
  EXPECT_EQ(sim.observe().find_location("fridge")->open, true);
  EXPECT_TRUE(eyes.holds({"On", {"tea", "fridge"}}));
}

TEST(PerceivingSearch, AnObjectNowhereIsNotFoundAfterLookingAtEveryPlaceInOrder) {
  AtTheBar at("", "tea");  // gone from the world altogether
  EXPECT_EQ(at.search("tea"), bt::Status::Failure);
  // Where it was last seen first, then the nearest to it first.
  EXPECT_EQ(at.eyes->failure_reason(),
            "Search(tea): tea not found after looking at bar, counter, fridge, table, shelf and "
            "desk");
  EXPECT_FALSE(at.eyes->holds({"Located", {"tea"}}));
}

TEST(PerceivingSearch, AnObjectWhereTheBeliefHasItNeedsNoSearchAndAnUnknownOneFails) {
  AtTheBar at("");
  EXPECT_EQ(at.search("water"), bt::Status::Success);
  EXPECT_EQ(at.search("teapot"), bt::Status::Failure);
  EXPECT_EQ(at.eyes->failure_reason(), "Search(teapot): teapot is not in the world");
}

}  // namespace
