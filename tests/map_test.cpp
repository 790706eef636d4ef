// Tests of the map module: the shipped scenes, the XML round trip, validation messages with
// their line numbers, lookups and the summary.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/map/semantic_map.hpp"

namespace {

using llmbt::InputError;
using namespace llmbt::map;

const std::string kScenes = std::string(LLMBT_DATA) + "/scenes/";
const std::string kMaps = std::string(LLMBT_TEST_DATA) + "/maps/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A document whose first three lines are the declaration, the root and a fixed robot, so the
// n-th string of `body` is on line n + 4.
std::string doc(const std::vector<std::string>& body) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<semantic_map version=\"1\" scene=\"test\">\n"
      "  <robot id=\"robot\" kind=\"fixed_manipulator\" x=\"0\" y=\"0\" z=\"0\"/>\n";
  for (const auto& line : body) out += "  " + line + "\n";
  out += "</semantic_map>\n";
  return out;
}

// The InputError parse_map throws (fails the test when none is thrown).
InputError parse_error(const std::string& xml) {
  try {
    parse_map(xml, "test.xml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << xml;
  return InputError("none", 0, "none");
}

const std::string kTable =
    R"(<location id="table" name="table" kind="furniture" x="1" y="0" z="0"/>)";
const std::string kSlot =
    R"(<location id="slot_1" name="slot 1" kind="slot" parent="table" x="1" y="0" z="0.7"/>)";

// --- the shipped scenes ----------------------------------------------------------------------

TEST(Scenes, CargoSortingParsesAndHasTheExperimentLayout) {
  SemanticMap m = read_map_file(kScenes + "cargo_sorting.xml");
  EXPECT_EQ(m.scene, "cargo_sorting");
  EXPECT_EQ(m.frame, "world");
  EXPECT_EQ(m.unit, "m");
  EXPECT_EQ(m.robot.kind, RobotKind::FixedManipulator);
  EXPECT_EQ(m.robot.position, (Vec3{0, 0, 0}));

  const Location* table = m.find_location("table");
  const Location* shelf = m.find_location("shelf");
  ASSERT_NE(table, nullptr);
  ASSERT_NE(shelf, nullptr);
  EXPECT_EQ(table->kind, LocationKind::Furniture);
  EXPECT_EQ(shelf->kind, LocationKind::Furniture);
  for (int i = 1; i <= 3; ++i) {
    const Location* p = m.find_location("position_" + std::to_string(i));
    ASSERT_NE(p, nullptr) << i;
    EXPECT_EQ(p->kind, LocationKind::Slot);
    EXPECT_EQ(p->parent, "table");
  }
  double previous_z = 0;
  for (int layer = 1; layer <= 3; ++layer) {
    const Location* l = m.find_location("layer_" + std::to_string(layer));
    ASSERT_NE(l, nullptr) << layer;
    EXPECT_EQ(l->kind, LocationKind::Layer);
    EXPECT_EQ(l->parent, "shelf");
    EXPECT_GT(l->position.z, previous_z);
    previous_z = l->position.z;
    EXPECT_EQ(m.children(l->id).size(), 5u);
    for (int j = 1; j <= 5; ++j) {
      std::string id = "position_" + std::to_string(layer) + std::to_string(j);
      const Location* p = m.find_location(id);
      ASSERT_NE(p, nullptr) << id;
      EXPECT_EQ(p->kind, LocationKind::Slot);
      EXPECT_EQ(p->parent, l->id);
      EXPECT_EQ(p->name, "position " + std::to_string(j) + " of layer " + std::to_string(layer));
      EXPECT_DOUBLE_EQ(p->position.z, l->position.z);
    }
  }

  ASSERT_EQ(m.objects.size(), 10u);
  std::set<std::string> colors, shapes;
  for (int i = 1; i <= 10; ++i) {
    const Object* o = m.find_object("object_" + std::to_string(i));
    ASSERT_NE(o, nullptr) << i;
    EXPECT_EQ(o->category, "cargo");
    ASSERT_TRUE(o->size.has_value());
    EXPECT_GE(o->size->z, 0.04);
    EXPECT_LE(o->size->z, 0.06);
    ASSERT_TRUE(o->on.has_value());
    EXPECT_EQ(m.find_location(*o->on)->kind, LocationKind::Slot);
    colors.insert(o->color);
    shapes.insert(o->shape);
  }
  EXPECT_EQ(colors, (std::set<std::string>{"blue", "green", "red", "yellow"}));
  EXPECT_EQ(shapes, (std::set<std::string>{"cube", "cylinder", "sphere"}));
  // The worked example of DESIGN.md places object_1 on position_12: it starts free.
  EXPECT_TRUE(m.objects_on("position_12").empty());
}

TEST(Scenes, HouseholdServiceParsesAndHasTheExperimentLayout) {
  SemanticMap m = read_map_file(kScenes + "household_service.xml");
  EXPECT_EQ(m.scene, "household_service");
  EXPECT_EQ(m.robot.kind, RobotKind::MobileManipulator);
  ASSERT_TRUE(m.robot.at.has_value());
  ASSERT_NE(m.find_location(*m.robot.at), nullptr);

  for (const char* room : {"kitchen", "living_room"}) {
    const Location* l = m.find_location(room);
    ASSERT_NE(l, nullptr) << room;
    EXPECT_EQ(l->kind, LocationKind::Room);
  }
  for (const char* furniture : {"table", "bar", "shelf", "desk"}) {
    const Location* l = m.find_location(furniture);
    ASSERT_NE(l, nullptr) << furniture;
    EXPECT_EQ(l->kind, LocationKind::Furniture);
  }

  // The support chain of an object up to its furniture or container.
  auto furniture_of = [&](const Object& o) {
    const Location* l = m.find_location(o.on.value());
    while (l && l->kind != LocationKind::Furniture && l->kind != LocationKind::Container)
      l = l->parent ? m.find_location(*l->parent) : nullptr;
    return l ? l->id : std::string();
  };
  for (const char* snack : {"chocolate", "bread", "cookie", "nut", "candy"}) {
    const Object* o = m.find_object(snack);
    ASSERT_NE(o, nullptr) << snack;
    EXPECT_EQ(furniture_of(*o), "table") << snack;
    ASSERT_TRUE(o->category.has_value());
    EXPECT_TRUE(*o->category == "snack" || *o->category == "food") << snack;
  }
  for (const char* drink : {"coke", "water", "tea", "milk"}) {
    const Object* o = m.find_object(drink);
    ASSERT_NE(o, nullptr) << drink;
    EXPECT_EQ(furniture_of(*o), "bar") << drink;
    EXPECT_EQ(o->category, "drink");
  }
  const Location* fridge = m.find_location("fridge");
  ASSERT_NE(fridge, nullptr);
  EXPECT_EQ(fridge->kind, LocationKind::Container);
  EXPECT_EQ(fridge->open, false);
  const Object* juice = m.find_object("juice");
  ASSERT_NE(juice, nullptr);
  EXPECT_EQ(furniture_of(*juice), "fridge");
  EXPECT_EQ(juice->category, "drink");

  // Something can later stand in front of the milk: a free slot nearer the room, and an
  // obstacle to put there.
  const Location* milk_slot = m.find_location(m.find_object("milk")->on.value());
  const Location* front = m.find_location("bar_front_4");
  ASSERT_NE(front, nullptr);
  EXPECT_TRUE(m.objects_on("bar_front_4").empty());
  EXPECT_DOUBLE_EQ(front->position.y, milk_slot->position.y);
  EXPECT_LT(front->position.x, milk_slot->position.x);
  EXPECT_NE(m.find_object("box"), nullptr);

  // A shelf with 3 layers of colored cargo blocks.
  std::set<std::string> block_colors;
  for (int layer = 1; layer <= 3; ++layer) {
    std::string id = "layer_" + std::to_string(layer);
    ASSERT_NE(m.find_location(id), nullptr);
    EXPECT_EQ(m.children(id).size(), 5u);
    int blocks = 0;
    for (const Location* slot : m.children(id)) {
      for (const Object* o : m.objects_on(slot->id)) {
        EXPECT_EQ(o->category, "cargo");
        block_colors.insert(o->color);
        ++blocks;
      }
    }
    EXPECT_GT(blocks, 0) << id;
  }
  EXPECT_GE(block_colors.size(), 3u);
}

TEST(Scenes, ObjectsRestOnTheirSupportAndEverySlotHasASize) {
  for (const char* scene : {"cargo_sorting.xml", "household_service.xml"}) {
    SCOPED_TRACE(scene);
    SemanticMap m = read_map_file(kScenes + scene);
    for (const Location& l : m.locations) {
      if (l.kind == LocationKind::Slot) {
        EXPECT_TRUE(l.size.has_value()) << l.id;
      }
    }
    std::set<std::string> occupied;
    for (const Object& o : m.objects) {
      ASSERT_TRUE(o.on && o.size) << o.id;
      const Location* support = m.find_location(*o.on);
      EXPECT_NEAR(o.position.z, support->position.z + o.size->z / 2, 1e-9) << o.id;
      if (support->size) {
        EXPECT_LE(std::abs(o.position.x - support->position.x), support->size->x / 2) << o.id;
        EXPECT_LE(std::abs(o.position.y - support->position.y), support->size->y / 2) << o.id;
        EXPECT_LE(o.size->x, support->size->x) << o.id;
        EXPECT_LE(o.size->y, support->size->y) << o.id;
        EXPECT_LE(o.size->z, support->size->z) << o.id;
      }
      if (support->kind == LocationKind::Slot) {
        EXPECT_TRUE(occupied.insert(support->id).second) << "two objects on " << support->id;
      }
    }
  }
}

TEST(Scenes, AreStoredInCanonicalForm) {
  for (const char* scene : {"cargo_sorting.xml", "household_service.xml"}) {
    std::string text = slurp(kScenes + scene);
    EXPECT_EQ(write_map(parse_map(text, scene)), text) << scene;
  }
}

// --- writing and the round trip --------------------------------------------------------------

TEST(Write, CanonicalFormOfACodeBuiltMap) {
  SemanticMap m;
  m.scene = "demo";
  m.robot = Robot{"arm", RobotKind::MobileManipulator, {0.1 + 0.2, -0.0, 1e-7}, "room_1", {}, 0};
  Location room;
  room.id = "room_1";
  room.name = "room";
  room.kind = LocationKind::Room;
  room.position = {2, 3, 0};
  Location box;
  box.id = "box_1";
  box.name = "toy box";
  box.kind = LocationKind::Container;
  box.parent = "room_1";
  box.position = {2.5, 3.25, 0};
  box.size = Vec3{0.4, 0.3, 0.25};
  box.open = true;
  box.unknown_attributes = {{"material", "wood"}};
  m.locations = {room, box};
  Object ball;
  ball.id = "ball";
  ball.name = "ball \"Bob\" <1> & co";
  ball.color = "red";
  ball.shape = "sphere";
  ball.position = {0.3, 0, 0.5};
  ball.holder = "arm";
  m.objects = {ball};
  ASSERT_NO_THROW(validate(m, "code"));

  EXPECT_EQ(write_map(m),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<semantic_map version=\"1\" scene=\"demo\" frame=\"world\" unit=\"m\">\n"
            "  <robot id=\"arm\" kind=\"mobile_manipulator\" x=\"0.30000000000000004\" y=\"0\" "
            "z=\"1e-07\" at=\"room_1\"/>\n"
            "  <location id=\"room_1\" name=\"room\" kind=\"room\" x=\"2\" y=\"3\" z=\"0\"/>\n"
            "  <location id=\"box_1\" name=\"toy box\" kind=\"container\" parent=\"room_1\" "
            "x=\"2.5\" y=\"3.25\" z=\"0\" size_x=\"0.4\" size_y=\"0.3\" size_z=\"0.25\" "
            "open=\"true\" material=\"wood\"/>\n"
            "  <object id=\"ball\" name=\"ball &quot;Bob&quot; &lt;1&gt; &amp; co\" "
            "color=\"red\" shape=\"sphere\" x=\"0.3\" y=\"0\" z=\"0.5\" holder=\"arm\"/>\n"
            "</semantic_map>\n");

  // Numbers come back exactly, escaped text comes back unescaped.
  SemanticMap back = parse_map(write_map(m), "written");
  EXPECT_EQ(back.robot.position, m.robot.position);
  EXPECT_EQ(back.objects[0].name, ball.name);
  EXPECT_EQ(write_map(back), write_map(m));
}

TEST(Write, AMissingObjectIsWrittenAfterTheOthersAndReadBackAsMissing) {
  SemanticMap m = read_map_file(kScenes + "household_service.xml");
  m.missing.push_back(*m.find_object("tea"));
  std::erase_if(m.objects, [](const Object& o) { return o.id == "tea"; });
  const std::string text = write_map(m);
  EXPECT_NE(text.find("on=\"bar_position_3\" missing=\"true\"/>\n</semantic_map>"),
            std::string::npos);
  const SemanticMap back = parse_map(text, "written");
  EXPECT_EQ(back.find_object("tea"), nullptr);
  ASSERT_NE(back.find_missing("tea"), nullptr);
  EXPECT_TRUE(back.contains_id("tea"));
  EXPECT_EQ(write_map(back), text);
  EXPECT_THROW(
      parse_map(std::string(text).replace(text.find("missing=\"true\""), 14, "missing=\"yes\""),
                "bad"),
      InputError);
}

TEST(Write, RoundTripIsByteExactAndKeepsUnknownAttributes) {
  std::string text = slurp(kMaps + "round_trip.xml");
  SemanticMap m = parse_map(text, "round_trip.xml");

  EXPECT_EQ(m.unknown_attributes, (Attributes{{"author", "lab 3"}, {"created", "2024-05-01"}}));
  EXPECT_EQ(m.robot.unknown_attributes, (Attributes{{"model", "UR5e"}}));
  const Location* shelf = m.find_location("shelf");
  ASSERT_NE(shelf, nullptr);
  EXPECT_EQ(shelf->unknown_attributes,
            (Attributes{{"zeta", "last"}, {"alpha", "first"}, {"note", "tab\there & \"q\""}}));
  const Object* cup = m.find_object("cup");
  ASSERT_NE(cup, nullptr);
  EXPECT_EQ(cup->unknown_attributes,
            (Attributes{{"mass", "0.25"}, {"ns:tag", "x<y"}, {"multi", "line 1\nline 2"}}));

  std::string once = write_map(m);
  std::string twice = write_map(parse_map(once, "once"));
  EXPECT_EQ(once, twice);
  // Unknown attributes follow the schema ones, in their original order.
  EXPECT_NE(once.find("on=\"shelf\" mass=\"0.25\" ns:tag=\"x&lt;y\" multi=\"line 1&#10;line 2\""),
            std::string::npos)
      << once;
  EXPECT_NE(once.find("zeta=\"last\" alpha=\"first\" note=\"tab&#9;here &amp; &quot;q&quot;\""),
            std::string::npos)
      << once;
  // Numbers written in shortest round-trip form, whatever the input spelling.
  EXPECT_NE(once.find("x=\"0.6\" y=\"-0.25\" z=\"1000\""), std::string::npos) << once;
  // The model is the same after the round trip.
  SemanticMap back = parse_map(once, "once");
  EXPECT_EQ(back.find_object("cup")->position, cup->position);
  EXPECT_EQ(back.find_object("cup")->unknown_attributes, cup->unknown_attributes);
}

TEST(Write, IsDeterministicAndOrdersElementsRobotLocationsObjects) {
  // An object before the locations it refers to, and the robot last.
  std::string text =
      "<semantic_map version=\"1\">\n"
      "  <object id=\"o\" name=\"o\" color=\"red\" shape=\"cube\" x=\"1\" y=\"0\" z=\"0.75\" "
      "on=\"t\"/>\n"
      "  <location id=\"t\" name=\"t\" kind=\"furniture\" x=\"1\" y=\"0\" z=\"0\"/>\n"
      "  <robot id=\"r\" kind=\"fixed_manipulator\" x=\"0\" y=\"0\" z=\"0\"/>\n"
      "</semantic_map>\n";
  SemanticMap m = parse_map(text, "t.xml");
  std::string out = write_map(m);
  EXPECT_EQ(out, write_map(parse_map(text, "again")));
  EXPECT_LT(out.find("<robot"), out.find("<location"));
  EXPECT_LT(out.find("<location"), out.find("<object"));
  EXPECT_EQ(out.find("scene="), std::string::npos);  // absent scene stays absent
  EXPECT_EQ(out, write_map(parse_map(out, "out")));
}

// --- reading files ---------------------------------------------------------------------------

TEST(Read, MissingFileNamesThePath) {
  std::string path = kMaps + "does_not_exist.xml";
  try {
    read_map_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(e.reason().find("no such file"), std::string::npos);
  }
}

TEST(Read, DirectoryIsAnError) {
  try {
    read_map_file(kMaps);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), kMaps);
    EXPECT_NE(e.reason().find("directory"), std::string::npos);
  }
}

TEST(Read, FileErrorsCarryThePathAndLine) {
  std::string path = kMaps + "dangling_on.xml";
  try {
    read_map_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(std::string(e.what()), path + ":5: " + e.reason());
    EXPECT_NE(e.reason().find("object_1"), std::string::npos);
    EXPECT_NE(e.reason().find("on=\"position_9\""), std::string::npos);
  }
}

// --- validation: each mistake, its line and a reason naming the culprit --------------------

struct BadCase {
  const char* name;
  std::string xml;
  int line;
  std::vector<std::string> mentions;  // substrings the reason must contain
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class Invalid : public ::testing::TestWithParam<BadCase> {};

TEST_P(Invalid, ThrowsInputErrorWithLineAndReason) {
  const BadCase& c = GetParam();
  InputError e = parse_error(c.xml);
  EXPECT_EQ(e.source(), "test.xml");
  EXPECT_EQ(e.line(), c.line) << e.what();
  for (const auto& m : c.mentions) EXPECT_NE(e.reason().find(m), std::string::npos) << e.what();
  EXPECT_EQ(e.reason().find('\n'), std::string::npos) << "reason is one line: " << e.what();
}

std::string obj(const std::string& attrs) {
  return "<object id=\"object_1\" name=\"block\" color=\"red\" shape=\"cube\" " + attrs + "/>";
}

const std::string kXyz = "x=\"1\" y=\"0\" z=\"0.75\"";

INSTANTIATE_TEST_SUITE_P(
    Map, Invalid,
    ::testing::Values(
        // XML itself
        BadCase{"mismatched_tag",
                "<semantic_map version=\"1\">\n  <robot id=\"r\" kind=\"fixed_manipulator\" "
                "x=\"0\" y=\"0\" z=\"0\">\n</semantic_map>\n",
                2,
                {"malformed XML", "robot"}},
        BadCase{"duplicate_attribute",
                doc({R"(<location id="a" name="a" name="b" kind="room" x="0" y="0" z="0"/>)"}),
                4,
                {"malformed XML", "duplicate attribute", "location"}},
        BadCase{"unquoted_attribute", doc({"", "<location id=a/>"}), 5, {"malformed XML"}},
        BadCase{"text_after_root", doc({}) + "trailing", 5, {"malformed XML"}},
        BadCase{"empty_input", "  \n", 1, {"empty"}},
        BadCase{"nul_byte", doc({}) + std::string(1, '\0'), 5, {"NUL"}},
        BadCase{"wrong_root",
                "<?xml version=\"1.0\"?>\n\n<map version=\"1\"/>\n",
                3,
                {"<map>", "semantic_map"}},
        BadCase{"second_root",
                doc({}) + "<semantic_map version=\"1\"/>\n",
                5,
                {"second top-level element"}},
        BadCase{"missing_version",
                "<semantic_map scene=\"x\">\n</semantic_map>",
                1,
                {"missing attribute version", "version=\"1\""}},
        BadCase{"wrong_version",
                "\n<semantic_map version=\"2\">\n</semantic_map>",
                2,
                {"version=\"2\"", "\"1\""}},
        BadCase{"wrong_unit",
                "<semantic_map version=\"1\" unit=\"cm\">\n  <robot id=\"r\" "
                "kind=\"fixed_manipulator\" x=\"0\" y=\"0\" z=\"0\"/>\n</semantic_map>",
                1,
                {"unit=\"cm\""}},
        // structure
        BadCase{
            "unknown_child",
            doc({kTable, "<locaton id=\"b\" name=\"b\" kind=\"room\" x=\"0\" y=\"0\" z=\"0\"/>"}),
            5,
            {"<locaton>", "robot, location, object"}},
        BadCase{"nested_child",
                doc({"<location id=\"table\" name=\"table\" kind=\"furniture\" x=\"1\" y=\"0\" "
                     "z=\"0\">",
                     "  " + obj(kXyz), "</location>"}),
                5,
                {"location \"table\"", "<object>", "nest"}},
        BadCase{
            "text_in_root", doc({kTable, "stray words"}), 5, {"unexpected text \"stray words\""}},
        BadCase{"no_robot",
                "<?xml version=\"1.0\"?>\n<semantic_map version=\"1\">\n  " + kTable +
                    "\n</semantic_map>\n",
                2,
                {"no <robot>"}},
        BadCase{
            "two_robots",
            doc({kTable, R"(<robot id="robot_2" kind="fixed_manipulator" x="1" y="0" z="0"/>)"}),
            5,
            {"second <robot>", "line 3"}},
        // ids
        BadCase{"missing_id",
                doc({kTable, R"(<location name="x" kind="slot" x="0" y="0" z="0"/>)"}),
                5,
                {"location", "missing attribute id"}},
        BadCase{"id_wrong_case",
                doc({R"(<location ID="a" name="a" kind="room" x="0" y="0" z="0"/>)"}),
                4,
                {"missing attribute id", "ID="}},
        BadCase{"uppercase_id",
                doc({kTable, "",
                     R"(<object id="Object_1" name="b" color="red" shape="cube" )" + kXyz + "/>"}),
                6,
                {"\"Object_1\"", "not a valid id"}},
        BadCase{"id_with_space",
                doc({R"(<location id="my table" name="t" kind="furniture" x="0" y="0" z="0"/>)"}),
                4,
                {"\"my table\"", "not a valid id"}},
        BadCase{"id_with_dash",
                doc({R"(<location id="table-1" name="t" kind="furniture" x="0" y="0" z="0"/>)"}),
                4,
                {"\"table-1\""}},
        BadCase{"empty_id",
                doc({R"(<location id="" name="t" kind="furniture" x="0" y="0" z="0"/>)"}),
                4,
                {"location", "id is empty"}},
        BadCase{"duplicate_location_id",
                doc({kTable, "", kTable}),
                6,
                {"duplicate id \"table\"", "line 4"}},
        BadCase{
            "object_id_equals_location_id",
            doc({kTable, R"(<object id="table" name="b" color="red" shape="cube" )" + kXyz + "/>"}),
            5,
            {"duplicate id \"table\"", "location on line 4"}},
        BadCase{"object_id_equals_robot_id",
                doc({R"(<object id="robot" name="b" color="red" shape="cube" )" + kXyz + "/>"}),
                4,
                {"duplicate id \"robot\"", "robot on line 3"}},
        // numbers
        BadCase{"missing_x",
                doc({R"(<location id="t" name="t" kind="furniture" y="0" z="0"/>)"}),
                4,
                {"location \"t\"", "missing attribute x"}},
        BadCase{"non_numeric_x",
                doc({kTable, obj("x=\"abc\" y=\"0\" z=\"0\"")}),
                5,
                {"object \"object_1\"", "x=\"abc\"", "not a number"}},
        BadCase{"number_with_unit",
                doc({kTable, obj("x=\"1\" y=\"0.5m\" z=\"0\"")}),
                5,
                {"y=\"0.5m\"", "not a number"}},
        BadCase{"empty_number",
                doc({kTable, obj("x=\"1\" y=\"0\" z=\"\"")}),
                5,
                {"z=\"\"", "not a number"}},
        BadCase{"nan",
                doc({kTable, obj("x=\"1\" y=\"0\" z=\"nan\"")}),
                5,
                {"z=\"nan\"", "not a finite number"}},
        BadCase{"infinity",
                doc({kTable, obj("x=\"inf\" y=\"0\" z=\"0\"")}),
                5,
                {"x=\"inf\"", "not a finite number"}},
        BadCase{"overflow",
                doc({kTable, obj(kXyz + " size_x=\"1e999\" size_y=\"1\" size_z=\"1\"")}),
                5,
                {"size_x=\"1e999\"", "finite"}},
        BadCase{"non_numeric_size",
                doc({kTable, obj(kXyz + " size_x=\"0.1\" size_y=\"wide\" size_z=\"0.1\"")}),
                5,
                {"size_y=\"wide\"", "not a number"}},
        BadCase{"partial_size",
                doc({kTable, obj(kXyz + " size_x=\"0.1\" size_z=\"0.1\"")}),
                5,
                {"object \"object_1\"", "size_y"}},
        BadCase{"zero_size",
                doc({R"(<location id="t" name="t" kind="slot" x="0" y="0" z="0" size_x="0.1" )"
                     R"(size_y="0" size_z="0.1"/>)"}),
                4,
                {"location \"t\"", "size_y", "positive"}},
        BadCase{"negative_size",
                doc({kTable, obj(kXyz + " size_x=\"0.1\" size_y=\"0.1\" size_z=\"-0.1\"")}),
                5,
                {"size_z", "positive"}},
        // kinds
        BadCase{"unknown_location_kind",
                doc({R"(<location id="drawer_1" name="d" kind="drawer" x="0" y="0" z="0"/>)"}),
                4,
                {"location \"drawer_1\"", "kind \"drawer\"",
                 "room, furniture, surface, layer, slot, container"}},
        BadCase{"location_kind_wrong_case",
                doc({R"(<location id="t" name="t" kind="Furniture" x="0" y="0" z="0"/>)"}),
                4,
                {"\"Furniture\""}},
        BadCase{"missing_location_kind",
                doc({R"(<location id="t" name="t" x="0" y="0" z="0"/>)"}),
                4,
                {"location \"t\"", "missing attribute kind"}},
        BadCase{"unknown_robot_kind",
                "<semantic_map version=\"1\">\n<robot id=\"r\" kind=\"humanoid\" x=\"0\" y=\"0\" "
                "z=\"0\"/>\n</semantic_map>",
                2,
                {"robot \"r\"", "\"humanoid\"", "fixed_manipulator, mobile_manipulator"}},
        // required text
        BadCase{"missing_name",
                doc({R"(<location id="t" kind="furniture" x="0" y="0" z="0"/>)"}),
                4,
                {"location \"t\"", "missing attribute name"}},
        BadCase{"empty_name",
                doc({kTable, R"(<object id="o" name=" " color="red" shape="cube" )" + kXyz + "/>"}),
                5,
                {"object \"o\"", "name is empty"}},
        BadCase{"missing_color",
                doc({kTable, R"(<object id="o" name="o" shape="cube" )" + kXyz + "/>"}),
                5,
                {"object \"o\"", "missing attribute color"}},
        BadCase{"missing_shape",
                doc({kTable, R"(<object id="o" name="o" color="red" )" + kXyz + "/>"}),
                5,
                {"object \"o\"", "missing attribute shape"}},
        // references
        BadCase{"dangling_on",
                doc({kTable, obj(kXyz + " on=\"tabel\"")}),
                5,
                {"object \"object_1\"", "on=\"tabel\"", "not a location id"}},
        BadCase{"on_names_an_object",
                doc({kTable, obj(kXyz + " on=\"table\""),
                     R"(<object id="o2" name="b" color="red" shape="cube" x="1" y="0" z="0.8" )"
                     R"(on="object_1"/>)"}),
                6,
                {"object \"o2\"", "on=\"object_1\"", "names an object"}},
        BadCase{"on_names_the_robot",
                doc({obj(kXyz + " on=\"robot\"")}),
                4,
                {"on=\"robot\"", "names the robot"}},
        BadCase{
            "dangling_parent",
            doc({kTable, kSlot, "",
                 R"(<location id="slot_2" name="s" kind="slot" parent="tabel" x="1" y="0" z="0.7"/>)"}),
            7,
            {"location \"slot_2\"", "parent=\"tabel\"", "not a location id"}},
        BadCase{
            "parent_names_the_robot",
            doc({R"(<location id="t" name="t" kind="furniture" parent="robot" x="0" y="0" z="0"/>)"}),
            4,
            {"location \"t\"", "parent=\"robot\"", "robot"}},
        BadCase{
            "parent_names_an_object",
            doc({kTable, obj(kXyz + " on=\"table\""),
                 R"(<location id="s" name="s" kind="slot" parent="object_1" x="0" y="0" z="0"/>)"}),
            6,
            {"location \"s\"", "parent=\"object_1\"", "names an object"}},
        BadCase{
            "self_parent",
            doc({R"(<location id="t" name="t" kind="furniture" parent="t" x="0" y="0" z="0"/>)"}),
            4,
            {"location \"t\"", "parent=\"t\"", "itself"}},
        BadCase{
            "parent_cycle",
            doc({kTable, R"(<location id="a" name="a" kind="layer" parent="c" x="0" y="0" z="0"/>)",
                 R"(<location id="b" name="b" kind="layer" parent="a" x="0" y="0" z="0"/>)",
                 R"(<location id="c" name="c" kind="layer" parent="b" x="0" y="0" z="0"/>)"}),
            5,
            {"location \"a\"", "cycle", "a -> c -> b -> a"}},
        BadCase{"dangling_at",
                "<semantic_map version=\"1\">\n\n<robot id=\"r\" kind=\"mobile_manipulator\" "
                "x=\"0\" y=\"0\" z=\"0\" at=\"garage\"/>\n</semantic_map>",
                3,
                {"robot \"r\"", "at=\"garage\"", "not a location id"}},
        BadCase{"at_names_an_object",
                "<semantic_map version=\"1\">\n<robot id=\"r\" kind=\"mobile_manipulator\" "
                "x=\"0\" y=\"0\" z=\"0\" at=\"o\"/>\n<object id=\"o\" name=\"o\" color=\"red\" "
                "shape=\"cube\" x=\"0\" y=\"0\" z=\"0\"/>\n</semantic_map>",
                2,
                {"robot \"r\"", "at=\"o\"", "names an object"}},
        BadCase{"mobile_without_at",
                "<semantic_map version=\"1\">\n<robot id=\"r\" kind=\"mobile_manipulator\" "
                "x=\"0\" y=\"0\" z=\"0\"/>\n</semantic_map>",
                2,
                {"robot \"r\"", "mobile_manipulator", "at="}},
        BadCase{"holder_not_the_robot",
                doc({obj(kXyz + " holder=\"gripper\"")}),
                4,
                {"object \"object_1\"", "holder=\"gripper\"", "not the robot", "\"robot\""}},
        BadCase{"holder_is_a_location",
                doc({kTable, obj(kXyz + " holder=\"table\"")}),
                5,
                {"holder=\"table\"", "not the robot", "on="}},
        BadCase{"on_and_holder",
                doc({kTable, obj(kXyz + " on=\"table\" holder=\"robot\"")}),
                5,
                {"object \"object_1\"", "both on=\"table\" and holder=\"robot\""}},
        // open
        BadCase{
            "open_not_boolean",
            doc({R"(<location id="fridge" name="f" kind="container" x="0" y="0" z="0" open="yes"/>)"}),
            4,
            {"location \"fridge\"", "open=\"yes\"", "\"true\" or \"false\""}},
        BadCase{
            "open_on_furniture",
            doc({R"(<location id="table" name="t" kind="furniture" x="0" y="0" z="0" open="true"/>)"}),
            4,
            {"location \"table\"", "open=", "container", "\"furniture\""}},
        // schema attributes on the wrong element
        BadCase{"on_on_a_location",
                doc({kTable,
                     R"(<location id="s" name="s" kind="slot" on="table" x="0" y="0" z="0"/>)"}),
                5,
                {"location \"s\"", "on=\"table\"", "parent="}},
        BadCase{"parent_on_an_object",
                doc({kTable, obj(kXyz + " parent=\"table\"")}),
                5,
                {"object \"object_1\"", "parent=\"table\"", "on="}},
        BadCase{"kind_on_an_object",
                doc({obj(kXyz + " kind=\"cargo\"")}),
                4,
                {"object \"object_1\"", "kind=\"cargo\"", "category="}},
        BadCase{"open_on_an_object",
                doc({obj(kXyz + " open=\"true\"")}),
                4,
                {"object \"object_1\"", "open="}},
        // with several problems, the earliest line is reported
        BadCase{
            "earliest_problem_first",
            doc({kTable, obj(kXyz + " on=\"nowhere\""),
                 R"(<location id="s" name="s" kind="slot" parent="nowhere" x="0" y="0" z="0"/>)"}),
            5,
            {"object \"object_1\"", "nowhere"}}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(Validate, CodeBuiltMapsAreCheckedWithoutLines) {
  SemanticMap m;
  m.robot.id = "robot";
  Object o;
  o.id = "cup";
  o.name = "cup";
  o.color = "red";
  o.shape = "cylinder";
  o.on = "table";
  m.objects.push_back(o);
  try {
    validate(m, "world");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()), "world: " + e.reason());
    EXPECT_NE(e.reason().find("on=\"table\""), std::string::npos);
  }
  // A number the XML could not carry.
  m.objects[0].on.reset();
  m.objects[0].position.x = std::nan("");
  EXPECT_THROW(validate(m, "world"), InputError);
  m.objects[0].position.x = 0;
  EXPECT_NO_THROW(validate(m, "world"));
  // Unknown attributes must not shadow schema ones, or the written file would not parse.
  m.objects[0].unknown_attributes = {{"color", "blue"}};
  EXPECT_THROW(validate(m, "world"), InputError);
  m.objects[0].unknown_attributes = {{"bad name", "1"}};
  EXPECT_THROW(validate(m, "world"), InputError);
  m.objects[0].unknown_attributes = {{"weight", "1"}, {"weight", "2"}};
  EXPECT_THROW(validate(m, "world"), InputError);
  m.objects[0].unknown_attributes = {{"weight", "1"}};
  EXPECT_NO_THROW(validate(m, "world"));
  EXPECT_NO_THROW(parse_map(write_map(m), "written"));
}

// --- lookups, kinds, summary -----------------------------------------------------------------

TEST(Model, LookupsAndQueries) {
  SemanticMap m = parse_map(doc({kTable, kSlot, obj(kXyz + " on=\"slot_1\""),
                                 R"(<object id="o2" name="b" color="red" shape="cube" )" + kXyz +
                                     R"( holder="robot"/>)"}),
                            "t");
  ASSERT_NE(m.find_location("table"), nullptr);
  EXPECT_EQ(m.find_location("table")->line, 4);
  EXPECT_EQ(m.find_location("object_1"), nullptr);
  EXPECT_EQ(m.find_object("table"), nullptr);
  EXPECT_EQ(m.find_object("nothing"), nullptr);
  ASSERT_NE(m.find_object("object_1"), nullptr);
  EXPECT_EQ(m.find_object("object_1")->line, 6);
  EXPECT_TRUE(m.contains_id("robot"));
  EXPECT_TRUE(m.contains_id("slot_1"));
  EXPECT_TRUE(m.contains_id("o2"));
  EXPECT_FALSE(m.contains_id("o3"));
  ASSERT_EQ(m.objects_on("slot_1").size(), 1u);
  EXPECT_EQ(m.objects_on("slot_1")[0]->id, "object_1");
  EXPECT_TRUE(m.objects_on("table").empty());
  ASSERT_EQ(m.held_objects().size(), 1u);
  EXPECT_EQ(m.held_objects()[0]->id, "o2");
  ASSERT_EQ(m.children("table").size(), 1u);
  EXPECT_EQ(m.children("table")[0]->id, "slot_1");

  // Mutable lookups change the map.
  m.find_object("o2")->holder.reset();
  m.find_object("o2")->on = "table";
  EXPECT_TRUE(m.held_objects().empty());
  EXPECT_NO_THROW(validate(m, "t"));
}

TEST(Model, KindTokens) {
  EXPECT_EQ(to_string(RobotKind::FixedManipulator), "fixed_manipulator");
  EXPECT_EQ(to_string(RobotKind::MobileManipulator), "mobile_manipulator");
  const std::pair<LocationKind, const char*> kinds[] = {
      {LocationKind::Room, "room"},       {LocationKind::Furniture, "furniture"},
      {LocationKind::Surface, "surface"}, {LocationKind::Layer, "layer"},
      {LocationKind::Slot, "slot"},       {LocationKind::Container, "container"}};
  for (const auto& [kind, token] : kinds) {
    EXPECT_EQ(to_string(kind), token);
    EXPECT_EQ(location_kind_from_string(token), kind);
  }
  EXPECT_EQ(robot_kind_from_string("mobile_manipulator"), RobotKind::MobileManipulator);
  EXPECT_EQ(robot_kind_from_string("Mobile_manipulator"), std::nullopt);
  EXPECT_EQ(location_kind_from_string("shelf"), std::nullopt);
  EXPECT_TRUE(is_valid_id("position_12"));
  EXPECT_FALSE(is_valid_id(""));
  EXPECT_FALSE(is_valid_id("Position"));
  EXPECT_FALSE(is_valid_id("a-b"));
}

TEST(Summary, CargoSortingCounts) {
  std::string s = summarize(read_map_file(kScenes + "cargo_sorting.xml"));
  EXPECT_NE(s.find("scene: cargo_sorting"), std::string::npos) << s;
  EXPECT_NE(s.find("fixed_manipulator"), std::string::npos) << s;
  EXPECT_NE(s.find("locations: 23 (2 furniture, 3 layer, 18 slot)"), std::string::npos) << s;
  EXPECT_NE(s.find("slots: 18 (10 occupied, 8 free)"), std::string::npos) << s;
  EXPECT_NE(s.find("objects: 10 (10 on a location, 0 held)"), std::string::npos) << s;
  EXPECT_NE(s.find("held by robot: nothing"), std::string::npos) << s;
}

TEST(Summary, HouseholdMentionsRoomsContainersAndHeldObjects) {
  SemanticMap m = read_map_file(kScenes + "household_service.xml");
  Object* milk = m.find_object("milk");
  milk->on.reset();
  milk->holder = "robot";
  std::string s = summarize(m);
  EXPECT_NE(s.find("mobile_manipulator) at living_room"), std::string::npos) << s;
  EXPECT_NE(s.find("2 room"), std::string::npos) << s;
  EXPECT_NE(s.find("1 container"), std::string::npos) << s;
  EXPECT_NE(s.find("1 held"), std::string::npos) << s;
  EXPECT_NE(s.find("held by robot: milk"), std::string::npos) << s;
  EXPECT_NE(s.find("containers: fridge (closed)"), std::string::npos) << s;
}

TEST(Summary, ListsUnknownAttributesSoTyposShow) {
  std::string s = summarize(parse_map(slurp(kMaps + "round_trip.xml"), "round_trip.xml"));
  EXPECT_NE(s.find("unknown attributes (kept): semantic_map: author created"), std::string::npos)
      << s;
  EXPECT_NE(s.find("object cup: mass ns:tag multi"), std::string::npos) << s;
}

// The walk up the parents is bounded: a map not yet validated may hold a cycle or name a
// parent it lacks.
TEST(Ancestors, AreInnermostFirstAndEndAtACycleOrAMissingParent) {
  const SemanticMap shelf = parse_map(R"(<semantic_map version="1" scene="s" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="shelf" name="shelf" kind="furniture" x="1" y="0" z="0"/>
  <location id="layer" name="layer" kind="layer" parent="shelf" x="1" y="0" z="0.5"/>
  <location id="slot" name="slot" kind="slot" parent="layer" x="1" y="0" z="0.5"/>
</semantic_map>
)",
                                      "s.xml");
  std::vector<std::string> ids;
  for (const Location* l : ancestors(shelf, *shelf.find_location("slot"))) ids.push_back(l->id);
  EXPECT_EQ(ids, (std::vector<std::string>{"layer", "shelf"}));
  EXPECT_TRUE(ancestors(shelf, *shelf.find_location("shelf")).empty());

  SemanticMap looped = shelf;
  looped.locations[0].parent = "slot";  // shelf -> slot -> layer -> shelf ...
  EXPECT_EQ(ancestors(looped, looped.locations[2]).size(), looped.locations.size());
  EXPECT_FALSE(within(looped, "slot", "nowhere"));
  looped.locations[0].parent = "gone";
  EXPECT_EQ(ancestors(looped, looped.locations[2]).size(), 2u);
}

}  // namespace
