// Recognition when the places map gives no extents (issue 13, item 4): the planes of the cloud
// give them, so the objects found are those found with the extents; a plane no location
// explains becomes a new surface, objects outside every location are reported, and the camera
// draws a map without sizes as the simulator completes it. Clouds are rendered from maps with
// the true sizes (tests/data/perception/), the places written without them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "llmbt/map/extents.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/perception/camera.hpp"
#include "llmbt/perception/perceiving_world.hpp"
#include "llmbt/perception/recognizer.hpp"
#include "llmbt/world/simulator.hpp"

namespace {

using namespace llmbt;
using namespace llmbt::perception;

std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

map::SemanticMap fixture(const std::string& name) {
  return map::read_map_file(std::string(LLMBT_TEST_DATA) + "/perception/" + name);
}

const map::ExtentRules& extents() {
  static const map::ExtentRules r = map::load_extent_rules(data("map/extents.yaml"));
  return r;
}
const Catalog& catalog() {
  static const Catalog c = load_catalog(data("perception/catalog.yaml"));
  return c;
}
const Camera& camera() {
  static const Camera c(load_camera_settings(data("perception/camera.yaml")), catalog(), extents());
  return c;
}
const Recognizer& recognizer() {
  static const Recognizer r(load_recognizer_settings(data("perception/recognizer.yaml")), catalog(),
                            extents());
  return r;
}

PointCloud shot(const map::SemanticMap& scene) {
  return camera().capture(scene, camera().pose_for(scene), 1);
}

double distance(const map::Vec3& a, const map::Vec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
}

// One cloud of `truth`, recognized with the true extents and with the places of `places`.
struct Both {
  map::SemanticMap truth;
  Recognition with, without;
};

Both recognized(const std::string& truth, const std::string& places) {
  Both b{fixture(truth), {}, {}};
  const PointCloud cloud = shot(b.truth);
  b.with = recognizer().recognize(cloud, b.truth);
  b.without = recognizer().recognize(cloud, fixture(places));
  return b;
}

// The same objects: count, and for each the nearest within 3 mm with its name, color and shape.
void expect_same_objects(const Recognition& with, const Recognition& without) {
  ASSERT_EQ(with.objects.size(), without.objects.size());
  for (const Detection& d : with.objects) {
    const auto nearest =
        std::min_element(without.objects.begin(), without.objects.end(),
                         [&](const Detection& a, const Detection& b) {
                           return distance(a.centre, d.centre) < distance(b.centre, d.centre);
                         });
    EXPECT_LT(distance(nearest->centre, d.centre), 0.003) << d.color << " " << d.name;
    EXPECT_EQ(nearest->name, d.name);
    EXPECT_EQ(nearest->color, d.color);
    EXPECT_EQ(nearest->shape, d.shape);
  }
}

const map::Location& location(const Recognition& r, const std::string& id) {
  const auto it = std::find_if(r.locations.begin(), r.locations.end(),
                               [&](const map::Location& l) { return l.id == id; });
  EXPECT_NE(it, r.locations.end()) << id;
  return *it;
}

// The footprint and top of `seen` within `tolerance` of the true location's.
void expect_extent(const map::Location& seen, const map::Location& truth, double tolerance) {
  ASSERT_TRUE(seen.size.has_value()) << seen.id;
  EXPECT_NEAR(seen.position.x, truth.position.x, tolerance) << seen.id;
  EXPECT_NEAR(seen.position.y, truth.position.y, tolerance) << seen.id;
  EXPECT_NEAR(seen.size->x, truth.size->x, 2 * tolerance) << seen.id;
  EXPECT_NEAR(seen.size->y, truth.size->y, 2 * tolerance) << seen.id;
  EXPECT_NEAR(map::support_height(seen), map::support_height(truth), 0.005) << seen.id;
}

TEST(RecognitionWithoutExtents, SixObjectsOnATableAreTheSixFoundWithItsExtent) {
  const Both b = recognized("table_six.xml", "table_no_extents.xml");
  EXPECT_EQ(b.with.objects.size(), b.truth.objects.size());
  expect_same_objects(b.with, b.without);
  for (const Detection& d : b.without.objects) EXPECT_EQ(d.support, "table");
  expect_extent(location(b.without, "table"), *b.truth.find_location("table"), 0.01);
  EXPECT_TRUE(b.without.new_surfaces.empty());
  EXPECT_TRUE(b.without.unmatched.empty());
}

TEST(RecognitionWithoutExtents, TwoTablesAtTwoHeightsEachGetTheirPlane) {
  const Both b = recognized("two_tables.xml", "two_tables_no_extents.xml");
  EXPECT_EQ(b.with.objects.size(), b.truth.objects.size());
  expect_same_objects(b.with, b.without);
  for (std::size_t i = 0; i < b.with.objects.size(); ++i)
    EXPECT_EQ(b.without.objects[i].support, b.with.objects[i].support);
  for (const char* id : {"table", "low_table"})
    expect_extent(location(b.without, id), *b.truth.find_location(id), 0.01);
  EXPECT_TRUE(b.without.new_surfaces.empty());
}

TEST(RecognitionWithoutExtents, AnObjectOnAPlaneNoLocationExplainsStandsOnANewSurface) {
  // The places know the table only; the side table's top is a plane of its own.
  const Both b = recognized("side_table.xml", "table_no_extents.xml");
  EXPECT_EQ(b.with.objects.size(), b.truth.objects.size());
  expect_same_objects(b.with, b.without);
  ASSERT_EQ(b.without.new_surfaces, std::vector<std::string>{"surface_1"});
  const map::Location& surface = location(b.without, "surface_1");
  EXPECT_EQ(surface.kind, map::LocationKind::Surface);
  expect_extent(surface, *b.truth.find_location("side_table"), 0.01);
  const auto on_it = std::count_if(b.without.objects.begin(), b.without.objects.end(),
                                   [](const Detection& d) { return d.support == "surface_1"; });
  EXPECT_EQ(on_it, 1);
  const map::SemanticMap seen = to_semantic_map(b.without, fixture("table_no_extents.xml"));
  EXPECT_NO_THROW(map::validate(seen, "seen"));
  EXPECT_NE(map::parse_map(map::write_map(seen), "seen").find_location("surface_1"), nullptr);
}

TEST(RecognitionWithoutExtents, AnEmptyTableHoldsNothingAndStillGetsItsExtent) {
  const Both b = recognized("empty_table.xml", "table_no_extents.xml");
  EXPECT_TRUE(b.with.objects.empty());
  EXPECT_TRUE(b.without.objects.empty());
  EXPECT_TRUE(b.without.new_surfaces.empty());
  EXPECT_TRUE(b.without.unmatched.empty());
  EXPECT_TRUE(b.with.unmatched.empty());
  expect_extent(location(b.without, "table"), *b.truth.find_location("table"), 0.01);
}

TEST(RecognitionWithoutExtents, ObjectsOutsideEveryLocationAreReportedNotSilentlyLost) {
  // The places give a desk, with its extent, where no table stands: nothing is found on it,
  // and the six objects on the plane of the real table are reported.
  const PointCloud cloud = shot(fixture("table_six.xml"));
  const Recognition r = recognizer().recognize(cloud, fixture("far_table.xml"));
  EXPECT_TRUE(r.objects.empty());
  EXPECT_TRUE(r.new_surfaces.empty());
  ASSERT_EQ(r.unmatched.size(), 1u);
  EXPECT_NEAR(r.unmatched[0].plane.centre.z, 0.42, 0.005);
  EXPECT_NEAR(r.unmatched[0].plane.centre.x, 0.5, 0.02);
  EXPECT_NEAR(r.unmatched[0].plane.centre.y, 0.0, 0.02);
  EXPECT_GT(r.unmatched[0].points, 300u);
}

TEST(CameraWithoutExtents, AMapWithoutSizesIsDrawnWithTheExtentsTheSimulatorGivesIt) {
  const map::SemanticMap hand = fixture("table_no_extents.xml");
  map::SemanticMap completed = hand;
  map::complete_extents(completed, extents());
  const PointCloud drawn = shot(hand);
  EXPECT_EQ(format_pcd(drawn), format_pcd(shot(completed)));
  // The simulator completes its map the same way: run --perception camera sees that table.
  world::SimulatorConfig rules;
  rules.extents = extents();
  const world::KinematicSimulator sim(hand, rules);
  EXPECT_EQ(format_pcd(drawn), format_pcd(shot(sim.observe())));
  const double top = map::support_height(*completed.find_location("table"));
  const auto on_top = std::count_if(drawn.points.begin(), drawn.points.end(), [&](const Point& p) {
    return p.valid() && std::abs(p.z - top) < 0.005;
  });
  EXPECT_GT(on_top, 1000) << "the table's top was not drawn";
  // The first look before a task believes the same extents.
  const map::SemanticMap belief = first_look(camera(), recognizer(), hand, 1);
  EXPECT_EQ(belief.find_location("table")->size, completed.find_location("table")->size);
}

}  // namespace
