// The Action Template Library: the shipped files, validation with file and line, atoms,
// goals, and grounding of free parameters against a semantic map.
#include <gtest/gtest.h>

#include "llmbt/atl/atl.hpp"
#include "llmbt/atl/grounding.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"

namespace llmbt::atl {
namespace {

std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

TEST(Library, ShippedFilesLoadAndCoverEveryActionTheScenesNeed) {
  const Library fixed = load_library(data("atl/fixed_manipulator.yaml"));
  const Library mobile = load_library(data("atl/mobile_manipulator.yaml"));
  for (const char* a :
       {"Pick", "Place", "PlaceIn", "MakeRoomIn", "PutDown", "MoveAway", "Unblock"}) {
    EXPECT_NE(fixed.find_action(a), nullptr) << a;
    EXPECT_NE(mobile.find_action(a), nullptr) << a;
  }
  EXPECT_NE(mobile.find_action("MoveTo"), nullptr);
  EXPECT_EQ(fixed.find_action("MakeRoomIn")->skill, "PlaceIn");  // a variant of one skill
  EXPECT_EQ(fixed.find_action("Pick")->skill, "Pick");
  EXPECT_NE(mobile.find_action("OpenDoor"), nullptr);
  EXPECT_NE(fixed.find_action("OpenDoor"), nullptr);  // a drawer within the arm's reach
  EXPECT_EQ(fixed.find_predicate("Holding")->type, fixed.find_predicate("HandEmpty")->type);
  EXPECT_EQ(fixed.unachievable_predicates(),
            (std::vector<std::string>{"Blocks", "Aside", "OutOfWay", "Within", "Near"}));
  EXPECT_EQ(mobile.unachievable_predicates(),
            (std::vector<std::string>{"Blocks", "Aside", "OutOfWay", "Within"}));
}

TEST(Atom, ParsesAndPrints) {
  EXPECT_EQ(parse_atom(" On( object_1 ,position_12 ) ", "s", 1).text(),
            "On(object_1, position_12)");
  EXPECT_EQ(parse_atom("HandEmpty", "s", 1).text(), "HandEmpty()");
  EXPECT_EQ(parse_atom("HandEmpty()", "s", 1).args.size(), 0u);
  const auto atoms = parse_atoms("On(a, b); Near(desk);\n Holding(a)", "s", 1);
  ASSERT_EQ(atoms.size(), 3u);
  EXPECT_EQ(atoms[1].text(), "Near(desk)");
  for (const char* bad : {"", "On(a,", "On(a b)", "On(a,,b)", "1On(a)", "On(a)x", "On(a-b)"})
    EXPECT_THROW(parse_atom(bad, "s", 1), InputError) << bad;
}

TEST(Library, ChecksGoalsAgainstTheMap) {
  const Library fixed = load_library(data("atl/fixed_manipulator.yaml"));
  const map::SemanticMap m = map::read_map_file(data("scenes/cargo_sorting.xml"));
  EXPECT_NO_THROW(fixed.check_goal(parse_atom("On(object_1, position_12)", "g", 0), &m, "g", 0));
  auto reason = [&](const std::string& goal) {
    try {
      fixed.check_goal(parse_atom(goal, "--goals", 0), &m, "--goals", 0);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(reason("Fly(object_1)").find("unknown condition Fly"), std::string::npos);
  EXPECT_NE(reason("On(object_1)").find("takes 2 arguments"), std::string::npos);
  EXPECT_NE(reason("On(object_99, position_12)").find("no 'object_99'"), std::string::npos);
  EXPECT_NE(reason("On(position_12, object_1)").find("is not a object"), std::string::npos);
  EXPECT_NE(reason("Clear(layer_1)").find("is not a spot"), std::string::npos);
}

struct Bad {
  const char* what;
  std::string yaml;
  int line;
  const char* reason;
};

const std::string kHead =
    "domain: d\n"
    "types:\n  object: {objects: true}\n  place: {locations: [slot]}\n"
    "predicates:\n  On: {params: [{object: object}, {place: place}], type: placement}\n"
    "  HandEmpty: {params: [], type: hand}\n";  // 7 lines

std::string with_action(const std::string& body) { return kHead + "actions:\n  Pick:\n" + body; }

class LibraryRejects : public ::testing::TestWithParam<Bad> {};

TEST_P(LibraryRejects, WithFileLineAndReason) {
  const Bad& b = GetParam();
  try {
    parse_library(b.yaml, "bad.yaml");
    FAIL() << b.what << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), b.line) << b.what << ": " << e.what();
    EXPECT_NE(e.reason().find(b.reason), std::string::npos) << b.what << ": " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LibraryRejects,
    ::testing::Values(
        Bad{"malformed", "domain: [x\n", 2, "malformed YAML"}, Bad{"empty", "", 1, "empty"},
        Bad{"unknown top key", "domain: d\nplans: {}\n", 2, "unknown key 'plans'"},
        Bad{"no actions", kHead, 1, "needs a mapping 'actions'"},
        Bad{"unknown kind", "domain: d\ntypes:\n  place: {locations: [shelfish]}\n", 3,
            "unknown location kind 'shelfish'"},
        Bad{"empty type", "domain: d\ntypes:\n  nothing: {}\n", 3, "ranges over nothing"},
        Bad{"robot not a flag",
            "domain: d\ntypes:\n  object: {objects: true}\npredicates:\n  Holding: {params: "
            "[{o: object}], type: hand, robot: yes}\n",
            5, "robot of Holding must be true or false"},
        Bad{"unknown param type",
            "domain: d\ntypes:\n  object: {objects: true}\npredicates:\n  On: {params: [{x: "
            "thing}], type: t}\n",
            5, "unknown type 'thing'"},
        Bad{"unknown predicate",
            with_action("    params: [{object: object}]\n    pre: [Clear(object)]\n    post: "
                        "[HandEmpty()]\n"),
            11, "unknown predicate Clear"},
        Bad{"arity", with_action("    params: [{object: object}]\n    post: [On(object)]\n"), 11,
            "On takes 2 arguments, not 1"},
        Bad{"unbound variable",
            with_action("    params: [{object: object}]\n    post:\n      - On(object, place)\n"),
            12, "unbound variable 'place'"},
        Bad{"type mismatch",
            with_action("    params: [{object: object}]\n    post:\n      - On(object, object)\n"),
            12, "has type object, but On expects place"},
        Bad{"comma in a flow list",
            with_action("    params: [{object: object}]\n    post: [On(object, object)]\n"), 11,
            "cut at a comma"},
        Bad{"no post", with_action("    params: []\n    pre: [HandEmpty()]\n"), 9,
            "no post condition"},
        Bad{"unbindable",
            with_action(
                "    params: [{object: object}, {place: place}]\n    post:\n      - HandEmpty()\n"),
            9, "parameter object of Pick appears in neither"},
        Bad{"nothing binds",
            with_action("    params: [{object: object}]\n    pre: [HandEmpty()]\n    post: "
                        "[HandEmpty()]\n"),
            9, "appears in neither post nor where"},
        Bad{"bad cost", with_action("    params: []\n    post: [HandEmpty()]\n    cost: -1\n"), 12,
            "must be positive"},
        Bad{"cost not a number",
            with_action("    params: []\n    post: [HandEmpty()]\n    cost: cheap\n"), 12,
            "must be a number"},
        Bad{"unknown action key",
            with_action("    params: []\n    post: [HandEmpty()]\n    effect: []\n"), 12,
            "unknown key 'effect'"},
        Bad{"bad term", with_action("    params: []\n    post: [HandEmpty)]\n"), 11,
            "expected Name(arg"},
        Bad{"unknown prefer predicate",
            with_action("    params: []\n    post: [HandEmpty()]\n    prefer: [Tidy()]\n"), 12,
            "unknown predicate Tidy in prefer of Pick"},
        Bad{"duplicate parameter",
            with_action("    params: [{object: object}, {object: object}]\n    post:\n      - "
                        "HandEmpty()\n"),
            10, "declares parameter object twice"}),
    [](const ::testing::TestParamInfo<Bad>& info) {
      std::string name = info.param.what;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

// Grounding on the shipped cargo scene with a truth function for the where terms.
TEST(Grounding, ChoosesFreeParametersFromTheMapNearestFirstAndAvoidsGoalPlaces) {
  const Library fixed = load_library(data("atl/fixed_manipulator.yaml"));
  const map::SemanticMap m = map::read_map_file(data("scenes/cargo_sorting.xml"));
  // object_5 stands on position_13; the truth of On/Clear is read off the map.
  auto holds = [&](const Atom& a) {
    if (a.name == "On") return m.find_object(a.args[0])->on == a.args[1];
    if (a.name == "Clear") return m.objects_on(a.args[0]).empty();
    return a.name == "Near" || a.name == "Open";  // all within reach, no containers
  };
  const WorldView view{m, holds, {{"position_12", 1}}, {}, {}, {}};
  const Achievers found = achievers(fixed, parse_atom("Clear(position_13)", "t", 0), view);
  ASSERT_EQ(found.actions.size(), 1u);
  // position_12 is next to position_13 and free, but a goal's place: position_14 instead.
  EXPECT_EQ(found.actions[0].action.text(), "MoveAway(object_5, position_13, position_14)");
  EXPECT_EQ(found.actions[0].pre[2].text(), "Reachable(object_5)");
}

// MoveAway(object_5, position_13, to): the free spots are ordered by how often the action
// they complete has started, by what `del Clear(to)` would undo, by the penalty, by the `prefer`
// term Aside(object_5, to), then by distance.
TEST(Grounding, TriesAnotherChoiceAvoidsUndoingKeptConditionsThenPrefers) {
  const Library fixed = load_library(data("atl/fixed_manipulator.yaml"));
  const map::SemanticMap m = map::read_map_file(data("scenes/cargo_sorting.xml"));
  std::string aside;  // the one spot where Aside holds
  auto holds = [&](const Atom& a) {
    if (a.name == "On") return m.find_object(a.args[0])->on == a.args[1];
    if (a.name == "Clear") return m.objects_on(a.args[0]).empty();
    if (a.name == "Aside") return a.args[1] == aside;
    return a.name == "Near" || a.name == "Open";
  };
  auto chosen_to = [&](WorldView view) {
    const Achievers found = achievers(fixed, parse_atom("Clear(position_13)", "t", 0), view);
    return found.actions.empty() ? std::string("none") : found.actions[0].action.args[2];
  };
  const std::string nearest = chosen_to({m, holds, {}, {}, {}, {}});
  // Keeping Clear(nearest) true pushes the choice to another free spot.
  const std::string second = chosen_to({m, holds, {}, {{"Clear", {nearest}}}, {}, {}});
  EXPECT_NE(second, nearest);
  EXPECT_NE(second, "none");
  // A prefer term that holds only for a far free spot wins over distance...
  aside = second == "position_34" ? "position_33" : "position_34";
  ASSERT_TRUE(holds({"Clear", {aside}})) << aside << " is taken in the scene";
  EXPECT_EQ(chosen_to({m, holds, {}, {}, {}, {}}), aside);
  // ... but not over a penalty or a kept condition.
  EXPECT_EQ(chosen_to({m, holds, {{aside, 1}}, {}, {}, {}}), nearest);
  EXPECT_EQ(chosen_to({m, holds, {}, {{"Clear", {aside}}}, {}, {}}), nearest);
  // An action that has started already comes after every choice that has not: after a circle
  // the run tries another spot.
  const Atom again{"MoveAway", {"object_5", "position_13", aside}};
  const std::string other = chosen_to({m, holds, {}, {}, {{again, 1}}, {}});
  EXPECT_NE(other, aside);
  EXPECT_NE(other, "none");
}

// On(object_1, layer_1) when position_14 is the layer's only free spot: PlaceIn takes it and
// MakeRoomIn makes room on another. When Clear(position_14) is a goal that holds, PlaceIn is
// left out: in the Fallback it would run first, as soon as the object is held.
TEST(Grounding, LeavesOutAnAlternativeThatUndoesAKeptConditionWhileAnotherIsLeft) {
  const Library fixed = load_library(data("atl/fixed_manipulator.yaml"));
  const map::SemanticMap m = map::read_map_file(data("scenes/cargo_sorting.xml"));
  auto holds = [&](const Atom& a) {
    if (a.name == "Within") return m.find_location(a.args[0])->parent == a.args[1];
    if (a.name == "On") return m.find_object(a.args[0])->on == a.args[1];
    if (a.name == "Clear") return a.args[0] == "position_14";
    return a.name == "Near" || a.name == "Open" || a.name == "Aside";
  };
  const Atom goal = parse_atom("On(object_1, layer_1)", "t", 0);
  auto names = [](const Achievers& found) {
    std::vector<std::string> out;
    for (const GroundedAction& a : found.actions) out.push_back(a.action.name);
    return out;
  };
  const Achievers free = achievers(fixed, goal, {m, holds, {}, {}, {}, {}});
  EXPECT_EQ(names(free), (std::vector<std::string>{"PlaceIn", "MakeRoomIn"}));
  EXPECT_EQ(free.actions[0].action.args[2], "position_14");

  const std::set<Atom> goal_held{{"Clear", {"position_14"}}};
  const Achievers kept = achievers(fixed, goal, {m, holds, {}, goal_held, {}, goal_held});
  EXPECT_EQ(names(kept), (std::vector<std::string>{"MakeRoomIn"}));
  EXPECT_NE(kept.actions[0].action.args[2], "position_14");
  EXPECT_NE(std::find(kept.rejected.begin(), kept.rejected.end(),
                      "PlaceIn(object_1, layer_1, position_14) would undo Clear(position_14)"),
            kept.rejected.end())
      << testing::PrintToString(kept.rejected);

  // The only achiever stays, whatever it undoes.
  const Achievers only = achievers(fixed, parse_atom("Clear(position_13)", "t", 0),
                                   {m, holds, {}, goal_held, {}, goal_held});
  EXPECT_EQ(names(only), (std::vector<std::string>{"MoveAway"}));
}

}  // namespace
}  // namespace llmbt::atl
