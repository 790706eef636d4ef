// Keyword parsing: labeled words -> goal conditions, on hand-made step lists and on the whole
// generated test split with its gold labels.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "llmbt/atl/atl.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/parser/evaluation.hpp"
#include "llmbt/parser/keywords.hpp"

namespace llmbt::parser {
namespace {

std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

struct Scene {
  map::SemanticMap map;
  atl::Library atl;
};
const Scene& scene(const std::string& name) {
  static std::map<std::string, Scene> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    // A shipped scene by name, or another map of data/ by its path ("eval/parser_maps/...").
    const bool path = name.find('/') != std::string::npos;
    map::SemanticMap m = map::read_map_file(data(path ? name : "scenes/" + name + ".xml"));
    atl::Library lib = atl::load_library(data("atl/" + map::to_string(m.robot.kind) + ".yaml"));
    it = cache.emplace(name, Scene{std::move(m), std::move(lib)}).first;
  }
  return it->second;
}

const KeywordParser& parser() {
  static const KeywordParser p(data("parser/keywords.yaml"));
  return p;
}

// "Pick/A up the red/T ball/t" : a word with /A /T /D /L starts that role, /t /d /l continue it;
// "|" starts a new line.
ParseResult parse(const std::string& scene_name, const std::string& tagged) {
  std::vector<std::string> words;
  std::vector<Label> labels;
  std::vector<int> lines;
  int line = 1;
  std::istringstream in(tagged);
  for (std::string token; in >> token;) {
    if (token == "|") {
      ++line;
      continue;
    }
    const auto slash = token.rfind('/');
    Label label = Label::O;
    if (slash != std::string::npos && slash + 2 == token.size()) {
      const char tag = token.back();
      token.erase(slash);
      label = tag == 'A'   ? Label::BAction
              : tag == 'T' ? Label::BTarget
              : tag == 't' ? Label::ITarget
              : tag == 'D' ? Label::BDestination
              : tag == 'd' ? Label::IDestination
              : tag == 'L' ? Label::BLocation
                           : Label::ILocation;
    }
    words.push_back(token);
    labels.push_back(label);
    lines.push_back(line);
  }
  const Scene& s = scene(scene_name);
  return parser().parse(words, labels, s.map, s.atl, lines);
}

std::vector<std::string> goals_of(const ParseResult& r) {
  std::vector<std::string> out;
  for (const auto& g : r.goals) out.push_back(g.condition.text());
  return out;
}

// Parses into exactly one error, which says `what`.
ParseResult expect_one_error(const std::string& scene_name, const std::string& tagged,
                             const std::string& what) {
  ParseResult r = parse(scene_name, tagged);
  EXPECT_EQ(r.errors.size(), 1u) << tagged;
  EXPECT_TRUE(!r.errors.empty() && r.errors[0].find(what) != std::string::npos)
      << (r.errors.empty() ? "no error" : r.errors[0]);
  return r;
}

using Texts = std::vector<std::string>;

TEST(Keywords, PickThenPlaceLeavesOnlyThePlacement) {
  const ParseResult r = parse(
      "cargo_sorting", "1 . Pick/A up the red/T ball/t . 2 . Place/A it/T on position/D 12/d .");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"On(object_9, position_12)"});
  ASSERT_EQ(r.goals.size(), 1u);
  EXPECT_EQ(r.goals[0].target, "object_9");
  EXPECT_EQ(r.goals[0].destination, "position_12");
  EXPECT_FALSE(r.goals[0].location);
  ASSERT_EQ(r.keywords.size(), 5u);
  EXPECT_EQ(r.keywords[1].text, "red ball");
  EXPECT_EQ(r.keywords[1].role, "Target");
}

TEST(Keywords, DrivingStepsLeaveNothingButTheLastPlacement) {
  const ParseResult r =
      parse("household_service",
            "- Go/A to the bar/L . - Pick/A up the milk/T . - Navigate/A to the desk/L . "
            "- Put/A it/T on the desk/D .");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"On(milk, desk)"});
}

TEST(Keywords, OpeningStaysAndAFinalDriveStays) {
  EXPECT_EQ(
      goals_of(parse("household_service",
                     "Open/A the fridge/T . Take/A the juice/T . Bring/A it/T to the desk/D .")),
      (Texts{"Open(fridge)", "On(juice, desk)"}));
  EXPECT_EQ(goals_of(parse("household_service", "Go/A to the kitchen/L .")),
            Texts{"Near(kitchen)"});
}

TEST(Keywords, ALaterPlacementOfTheSameObjectReplacesTheEarlierOne) {
  EXPECT_EQ(goals_of(parse("cargo_sorting",
                           "Pick/A object/T 3/t . Place/A it/T at position/D 12/d . "
                           "Pick/A it/T . Put/A it/T on position/D 13/d .")),
            Texts{"On(object_3, position_13)"});
}

TEST(Keywords, SeveralTargetsAndThem) {
  EXPECT_EQ(goals_of(parse("cargo_sorting",
                           "Pick/A up the red/T ball/t and the blue/T cylinder/t . | "
                           "Put/A them/T on layer/D 3/d .")),
            (Texts{"On(object_9, layer_3)", "On(object_6, layer_3)"}));
  // "it" is the last one named.
  EXPECT_EQ(
      goals_of(parse("cargo_sorting",
                     "Grab/A object/T 1/t and object/T 2/t . | Place/A it/T on layer/D 1/d .")),
      (Texts{"Holding(object_1)", "On(object_2, layer_1)"}));
}

TEST(Keywords, NamesOutsideStepsAndNoiseAroundThem) {
  // An explanation line names things but is no step; a pronoun after a name is that name; a
  // place tagged as a second target is passed over; inflected verbs are verbs.
  const ParseResult r =
      parse("household_service",
            "The milk/T is on the bar/D . | "
            "The robot takes/A the milk/T out of the fridge/T and holds/A it/T . | "
            "Then it places/A it/T on the desk/D .");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"On(milk, desk)"});
}

TEST(Keywords, SpanEdgesTheTaggerMissedAreJoined) {
  // B O B across "of", an untagged rest after "of", a number after a span.
  EXPECT_EQ(goals_of(parse("household_service",
                           "Lift/A the box/T of cookies/T . | Put/A it/T on top/D of the desk .")),
            Texts{"On(cookie_box, desk_top)"});
  EXPECT_EQ(goals_of(parse("cargo_sorting",
                           "Take/A the ball/T from position/L 3 . | "
                           "Set/A it/T on position/D 1/D of layer 3 .")),
            Texts{"On(object_3, position_31)"});
}

TEST(Keywords, NarrationThatDoesNotWorkOutIsNoStepButAnUnknownVerbIsAnError) {
  // "holding" is "hold" in another form: the robot describing, not a step to report.
  const ParseResult told = parse(
      "cargo_sorting", "Once it is holding/A the ball/T , put/A the red/T ball/t on layer/D 2/d .");
  EXPECT_TRUE(told.errors.empty()) << told.errors.front();
  EXPECT_EQ(goals_of(told), Texts{"On(object_9, layer_2)"});
  const ParseResult wipe = parse("cargo_sorting", "Wipe/A the red/T ball/t .");
  ASSERT_EQ(wipe.errors.size(), 1u);
  EXPECT_NE(wipe.errors[0].find("unknown action 'wipe'"), std::string::npos);
}

TEST(Keywords, WhatTheTaggerMissedAroundAVerb) {
  // An untagged pronoun after the verb is its target.
  EXPECT_EQ(
      goals_of(parse("household_service", "Grab/A the milk/T . | Set/A it down on the desk/D .")),
      Texts{"On(milk, desk)"});
  // Untagged words after a verb that wants a target: what the map lacks, and "it" after it too.
  const ParseResult pizza = parse("household_service",
                                  "Grab/A the pizza that is on the counter/L . | "
                                  "Bring/A it/T to the desk/D .");
  EXPECT_TRUE(pizza.goals.empty());
  ASSERT_EQ(pizza.errors.size(), 2u);
  EXPECT_NE(pizza.errors[0].find("nothing called 'pizza"), std::string::npos) << pizza.errors[0];
  EXPECT_NE(pizza.errors[1].find("refers to what the map lacks"), std::string::npos);
  // A list item that opens with a verb no spec verb means, on something the map has.
  const ParseResult close =
      parse("household_service", "4 . Close the fridge . | - Open/A the fridge/T .");
  ASSERT_EQ(close.errors.size(), 1u);
  EXPECT_NE(close.errors[0].find("line 1 (close): unknown action 'close'"), std::string::npos)
      << close.errors[0];
  // ... but not a closing line without a marker.
  EXPECT_TRUE(parse("household_service", "Enjoy your milk !").errors.empty());
}

TEST(Keywords, AListItemVerbTheTaggerMissedStillReportsWhatTheMapLacks) {
  expect_one_error("household_service", "1 . Pick/A up the milk/T . | 2 . Go to the sink .",
                   "nothing called 'sink'");
}

TEST(Keywords, AFaultyStepStillEndsNear) {
  const ParseResult r =
      parse("household_service", "Go/A to the kitchen/L . | Juggle/A the milk/T .");
  EXPECT_TRUE(r.goals.empty());
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("line 2 (juggle): unknown action 'juggle'"), std::string::npos)
      << r.errors[0];
}

TEST(Keywords, WhatTheMapLacksIsAnErrorNeverAGoal) {
  const ParseResult banana =
      parse("household_service", "Pick/A up the ripe/T banana/t . Place/A it/T on the desk/D .");
  EXPECT_TRUE(banana.goals.empty());
  ASSERT_FALSE(banana.errors.empty());
  EXPECT_NE(banana.errors[0].find("nothing called 'ripe banana'"), std::string::npos)
      << banana.errors[0];

  const ParseResult juggle = parse("household_service", "Juggle/A the milk/T .");
  EXPECT_TRUE(juggle.goals.empty());
  ASSERT_EQ(juggle.errors.size(), 1u);
  EXPECT_NE(juggle.errors[0].find("unknown action 'juggle'"), std::string::npos);

  const ParseResult vague =
      parse("cargo_sorting", "Pick/A the blue/T cargo/t . Place/A it/T on layer/D 2/d .");
  EXPECT_TRUE(vague.goals.empty());
  ASSERT_FALSE(vague.errors.empty());
  EXPECT_NE(vague.errors[0].find("'blue cargo' is ambiguous"), std::string::npos)
      << vague.errors[0];

  // The faulty step gives no goal, nor does the pick it was for; the error says why.
  const ParseResult wrong =
      parse("cargo_sorting", "Pick/A object/T 1/t . Place/A it/T on object/D 2/d .");
  EXPECT_TRUE(wrong.goals.empty()) << goals_of(wrong).front();
  ASSERT_FALSE(wrong.errors.empty());
  EXPECT_NE(wrong.errors[0].find("is not a place"), std::string::npos) << wrong.errors[0];
  // Steps before a faulty one that is no place of theirs keep their goals.
  const ParseResult other = parse(
      "household_service", "Pick/A up the milk/T . Open/A the freezer/T . Go/A to the bar/L .");
  EXPECT_EQ(goals_of(other), (Texts{"Holding(milk)", "Near(bar)"}));
  ASSERT_EQ(other.errors.size(), 1u);
}

// Parses without errors into exactly `goals`.
void expect_goals(const std::string& scene_name, const std::string& tagged, const Texts& goals) {
  const ParseResult r = parse(scene_name, tagged);
  EXPECT_TRUE(r.errors.empty()) << tagged << "\n" << (r.errors.empty() ? "" : r.errors.front());
  EXPECT_EQ(goals_of(r), goals) << tagged;
}

TEST(Keywords, ANameFollowedByANumberIsNoVerb) {
  // "Position" and "layer" before a number name slots, even when the tagger took them for verbs;
  // and no action is supplied from them for the names after them.
  expect_goals("cargo_sorting",
               "Grab/A object/T 2/t . | Position/A 12/T is free . | "
               "Layer/A 1/T holds the rest . | Put/A it/T on position/D 12/d .",
               {"On(object_2, position_12)"});
  // The same word before anything else is the verb it is.
  expect_goals("cargo_sorting", "Grab/A object/T 2/t . Position/A it/T on position/D 12/d .",
               {"On(object_2, position_12)"});
}

TEST(Keywords, AStepEndsWithItsSentence) {
  // "end" after the full stop belongs to no step; "on" at a place's start to no name.
  expect_goals("cargo_sorting",
               "Grab/A object/T 2/t and set/A it/T down on/D position/d 12/d . "
               "In the end/D layer/T 3/t is full .",
               {"On(object_2, position_12)"});
}

TEST(Keywords, ATableCellEndsAName) {
  expect_goals("household_service", "| 2 | Pick/A up the tea/T |/t Position/t 3/t of/t the bar/t |",
               {"Holding(tea)"});
}

TEST(Keywords, APlaceTaggedAsASecondTargetIsWhereItGoes) {
  EXPECT_EQ(goals_of(parse("cargo_sorting",
                           "Lift/A object/T 2/t and drop/A it/T onto position/T 12/t .")),
            Texts{"On(object_2, position_12)"});
  // Two objects stay two targets.
  EXPECT_EQ(goals_of(parse("cargo_sorting", "Lift/A object/T 2/t and object/T 3/t .")),
            (Texts{"Holding(object_2)", "Holding(object_3)"}));
}

TEST(Keywords, AStateToldIsNoUnknownAction) {
  // A verb of state, or an unknown verb after a subject, tells what is; it asks for nothing.
  const ParseResult r = parse("cargo_sorting",
                              "The table is empty/A . | Object/T 1/t sits/A at the end . | "
                              "it sits/A on the shelf/T . | They are/A on layer/T 2/t .");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  // After a determiner it is a noun: "the top layer".
  EXPECT_TRUE(parse("cargo_sorting", "Then the top/A layer/T is full .").errors.empty());
  // An unknown verb that asks is still reported, after "should" too.
  const ParseResult wipe = parse("cargo_sorting", "The robot should wipe/A object/T 1/t .");
  ASSERT_EQ(wipe.errors.size(), 1u);
  EXPECT_NE(wipe.errors[0].find("unknown action 'wipe'"), std::string::npos);
}

TEST(Keywords, AnUnknownListVerbIsFoundBeforeWordsThatNameNothing) {
  // "Push the brown box aside": the words up to "box" name one thing, the rest nothing.
  const ParseResult r =
      parse("household_service", "2 . Push the brown box aside . | 3 . Grasp/A the milk/T .");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("line 1 (push): unknown action 'push'"), std::string::npos)
      << r.errors[0];
  EXPECT_EQ(goals_of(r), Texts{"Holding(milk)"});
  // A joiner before the verb ("3. Then sweep ...") still opens the item.
  const ParseResult joined =
      parse("household_service", "1 . Grasp/A the milk/T . | 2 . Then wipe the desk .");
  ASSERT_EQ(joined.errors.size(), 1u);
  EXPECT_NE(joined.errors[0].find("line 2 (wipe): unknown action 'wipe'"), std::string::npos)
      << joined.errors[0];
}

TEST(Keywords, AnUnknownVerbAfterAStepOfItsSentenceIsAnError) {
  expect_one_error("cargo_sorting",
                   "1 ) pick/A up object/T 2/t - > turn it upside down - > put/A it/T down "
                   "on position/D 23/d",
                   "line 1 (turn): unknown action 'turn'");
  // "**Step 3:** Push ...": markup after the marker; what the verb acts on may follow a relation.
  const ParseResult push = parse("household_service",
                                 "- * * Step 3 : * * Push the milk aside . | "
                                 "2 . Write a note on the milk with it .");
  ASSERT_EQ(push.errors.size(), 2u);
  EXPECT_NE(push.errors[0].find("(push)"), std::string::npos) << push.errors[0];
  EXPECT_NE(push.errors[1].find("(write)"), std::string::npos) << push.errors[1];
  // Not a clause after a sentence with no step, a word that opens none, or "release".
  expect_goals("household_service",
               "The milk is then close to the bar . | 1 . Go/A to the kitchen/L , then to the "
               "bar . | 2 . Pick/A up the milk/T , put/A it/T on the desk/D and release the "
               "gripper .",
               {"On(milk, desk)"});
}

TEST(Keywords, ACorrectionTakesBackTheStepBeforeIt) {
  // "Wait - ... Instead: ...": one run of corrections takes back one step; the reason given in
  // the correction's own sentence asks for nothing ("holds" is a verb of picking).
  expect_goals("household_service",
               "Pick/A up the coke/T . | Place/A it/T on position/D 2/d of/d the/d table/d . "
               "Wait , position/T 2/t holds/A the bread/T . Instead : place/A it/T on "
               "position/D 9/d of/d the/d table/d .",
               {"On(coke, table_position_9)"});
  // A list begun again at 1 after the correction takes back every step before it.
  expect_goals("cargo_sorting",
               "1 . Pick/A up object/T 1/t . | 2 . Place/A it/T on position/D 12/d . | "
               "Actually , let me redo/A this : | 1 . Pick/A up object/T 2/t . | "
               "2 . Place/A it/T on position/D 13/d .",
               {"On(object_2, position_13)"});
  // "Correction: step 1 should be ..." replaces that list item where it stands.
  expect_goals("cargo_sorting",
               "1 . Pick/A up object/T 1/t . | 2 . Place/A it/T on position/D 12/d . | "
               "Correction : step 1 should be Pick/A up object/T 3/t .",
               {"On(object_3, position_12)"});
  // ... also below the list after a blank line, with its verb left bare by the tagger.
  expect_goals("cargo_sorting",
               "1 . Pick/A up object/T 1/t . | 2 . Place/A it/T on position/D 12/d . | | "
               "Actually , step 2 should be : place it on position/D 13/d .",
               {"On(object_1, position_13)"});
  // ... and the step after a correction below the list stays a step.
  expect_goals("cargo_sorting",
               "1 . Pick/A up object/T 1/t . | 2 . Place/A it/T on position/D 12/d . | | "
               "Actually , position 12 is in the way . So step 2 becomes : Place/A it/T on "
               "position/D 13/d .",
               {"On(object_1, position_13)"});
  // ... and one that names two items replaces each of them.
  expect_goals("cargo_sorting",
               "1 . Pick/A up object/T 1/t . | 2 . Place/A it/T on position/D 12/d . | "
               "Correction : step 1 should be Pick/A up object/T 3/t , and step 2 should be "
               "Place/A it/T on position/D 13/d .",
               {"On(object_3, position_13)"});
  // ... and one that gives only a new phrase, left untagged, rewords the step of that item
  // which the phrase fits, keeping the item's other steps; the reason after it asks nothing.
  expect_goals("household_service",
               "1 . Grab/A the box/T of/t cookies/t and set/A it/T down on position/D 1/d of/d "
               "layer/d 2/d . | 2 . Get/A the nut/T ; drop/A it/T on position/D 9/d of/d the/d "
               "table/d . | Correction : step 1 should be position 2 of layer 2 , since "
               "position 1 of layer 2 holds/A the blue block/T .",
               {"On(cookie_box, position_22)", "On(nut, table_position_9)"});
  // The item may be named a few words into the correction.
  expect_goals("cargo_sorting",
               "1 . Pick/A up object/T 5/t . | 2 . Place/A it/T on position/D 34/d . | Oops , "
               "one fix : in step 2 , use position/D 33/d instead .",
               {"On(object_5, position_33)"});
  // "step 2" is the item it names, never the new phrase.
  expect_goals("cargo_sorting",
               "1 . Pick/A up object/T 3/t . | 2 . Place/A it/T on position/D 12/d . | "
               "Correction : step 2/D should be : place/A it/T on position/D 22/d .",
               {"On(object_3, position_22)"});
  // After the reason, a clause's punctuation opens the corrected step.
  expect_goals("household_service",
               "Pick/A up the coke/T . | Place/A it/T on position/D 2/d of/d the/d table/d . | "
               "Actually , position/T 2/t has/A the bread/T on it - put/A it/T on "
               "position/D 9/d of/d the/d table/d instead .",
               {"On(coke, table_position_9)"});
  // "Instead of" is no correction; nothing after a correction leaves everything standing.
  expect_goals("cargo_sorting",
               "Pick/A up object/T 1/t . Instead of layer 1 , place/A it/T on position/D 23/d .",
               {"On(object_1, position_23)"});
  expect_goals("cargo_sorting", "Pick/A up object/T 1/t . Wait .", {"Holding(object_1)"});
  // A correction that names only a new place repeats the step before with it ...
  expect_goals("cargo_sorting",
               "Pick/A up object/T 1/t . | Place/A it/T on position/D 12/d . Actually , make "
               "that position/D 13/d instead , it is closer .",
               {"On(object_1, position_13)"});
  // ... after a dash in the step's own sentence too, a place the tagger called a target, and
  // an ordinal it called a verb.
  expect_goals("cargo_sorting",
               "Grab/A the green/T ball/t . | Set/A the ball/T down on position/D 1/d of/d "
               "layer/d 3/d - no wait , position/T 3/t of/t layer/t 3/t is better .",
               {"On(object_7, position_33)"});
  expect_goals("cargo_sorting",
               "Grab/A object/T 7/t . | Put/A it/T on position/D 1/d of/d layer/d 3/d — wait , "
               "the second/A position/T of/t layer/t 3/t .",
               {"On(object_7, position_32)"});
  expect_goals("cargo_sorting",
               "Pick/A up object/T 1/t . | place/A it/T on position/D 3/d of/d layer/d 2/d , wait "
               "no - position/D 4/d of/d layer/d 3/d",
               {"On(object_1, position_34)"});
  // A correction in the middle of a line; the step after a joiner still asks.
  expect_goals("eval/parser_maps/bakery.xml",
               "pick/A up black/T baking/t tray/t - - sorry , the silver/T baking/t tray/t - - "
               "and put/A it/T on shelf/D 1/d of/d the/d cooling/d rack/d",
               {"On(tray_silver, rack_shelf_1)"});
  // ... but one that says something of a place is a reason, and the step after it asks.
  expect_goals("household_service",
               "Pick/A up the coke/T . | Place/A it/T on position/D 2/d of/d the/d table/d . "
               "Wait - position/D 2/d is taken . Instead : place/A it/T on "
               "position/D 9/d of/d the/d table/d .",
               {"On(coke, table_position_9)"});
}

TEST(Keywords, WhatStandsInBracketsIsNoStep) {
  expect_goals("household_service",
               "Pick/A up the milk/T . | Place/A it/T on the top/D of/d the/d desk/d . "
               "[ Someone can take/A it/T from there . ]",
               {"On(milk, desk_top)"});
  // ... but one that opens with a verb is a step: "it" there is the container of the thing
  // named, and afterwards the thing again.
  expect_goals("household_service",
               "3 . get/A the juice/T out of the fridge/T ( open/A it/T first ) and put/A it/T on "
               "the counter/D",
               {"Open(fridge)", "On(juice, counter)"});
  // ... not one that opens with a name ("Position 1" names a slot, whatever the tagger says).
  expect_goals("household_service",
               "Pick/A up the coke/T . | Place/A it/T on position/D 2/d of/d the/d table/d . "
               "( Position/A 1/T already holds/A the bread/T . )",
               {"On(coke, table_position_2)"});
  // "(a" and "[ b ." open list items, not notes.
  expect_goals("cargo_sorting",
               "( a Pick/A up object/T 1/t . | [ b . Place/A it/T on "
               "position/D 12/d .",
               {"On(object_1, position_12)"});
}

TEST(Keywords, AClauseOfOnlyToAPlaceIsAMove) {
  expect_goals("household_service",
               "1 . grab/A the milk/T | 2 . put/A it/T on the desk/D | 3 . then back to the "
               "kitchen",
               {"On(milk, desk)", "Near(kitchen)"});
  // The fixed arm passes over it with a note, as over "go to".
  const ParseResult arm = parse("cargo_sorting", "1 . grab/A object/T 1/t ; then to the table");
  EXPECT_TRUE(arm.errors.empty()) << arm.errors.front();
  EXPECT_EQ(goals_of(arm), Texts{"Holding(object_1)"});
  EXPECT_FALSE(arm.notes.empty());
}

TEST(Keywords, ASpotBetweenTwoThingsTheTaggerSplitIsOnePlace) {
  // Layer 1 holds the yellow block on position 11 and the red block on position 13.
  expect_goals("cargo_sorting",
               "Pick/A up the green/T ball/t . | Place/A it/T in the empty slot between the "
               "yellow block/T and the red/T block/t .",
               {"On(object_7, position_12)"});
}

TEST(Keywords, APlaceWithNothingNamedPutsDownWhatTheHandHolds) {
  expect_goals("cargo_sorting", "1 . Pick/A up object/T 5/t - > place/A on position/D 22/d",
               {"On(object_5, position_22)"});
}

TEST(Keywords, AnUnknownVerbOpeningAListItemInLowerCaseIsAnError) {
  expect_one_error("household_service", "1 . head/A to the bar/L | 2 . push the box to the side",
                   "line 2 (push): unknown action 'push'");
}

TEST(Keywords, AFreeSpotNextToAThingIsTheFreeSlotBesideIt) {
  // The bakery's top layer: the sourdough on slot 1, the baguette on slot 2, slot 3 free.
  expect_goals("eval/parser_maps/bakery.xml",
               "get/A the rye/T loaf/t , place/A it/T in the free spot next to the baguette/T",
               {"On(rye_loaf, top_slot_3)"});
}

TEST(Keywords, AThingNamedAfterWhereIsThePlaceItStoodNotASecondThing) {
  // The red block stands on position 13 when the answer begins.
  expect_goals("cargo_sorting",
               "1 . grab/A object/T 5/t | 2 . put/A it/T on position/D 2/d of/d layer/d 2/d | "
               "3 . grab/A the yellow/T block/t and set/A it/T down where the red/T block/t was",
               {"On(object_5, position_22)", "On(object_4, position_13)"});
  expect_goals("cargo_sorting",
               "grab/A the yellow/T block/t and set/A it/T down where the red/T block/t was , "
               "position/D 12/d",
               {"On(object_4, position_12)"});
}

TEST(Keywords, ItAfterAnUntaggedNameTheMapLacksMeansThatName) {
  const ParseResult r = parse("household_service",
                              "1 . take/A coke/T , put/A it/T on the table/D | "
                              "2 . fetch/A the sandwich and put/A it/T on the desk/D");
  EXPECT_EQ(goals_of(r), Texts{"On(coke, table)"});
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_NE(r.errors[0].find("nothing called 'sandwich'"), std::string::npos) << r.errors[0];
  EXPECT_NE(r.errors[1].find("'it' refers to what the map lacks"), std::string::npos)
      << r.errors[1];
}

TEST(Keywords, MapWordsTheTaggerLeftOutBeforeANameNarrowIt) {
  expect_goals("cargo_sorting", "Move/A the yellow block/T and the red/T block/t to layer/D 3/d",
               {"On(object_4, layer_3)", "On(object_5, layer_3)"});
}

TEST(Keywords, ACorrectionNamingOneThingOfSeveralTakesBackOnlyItsPart) {
  expect_goals("household_service",
               "1 . Grab/A the coke/T and the tea/T and put/A them/T on the table/D | "
               "2 . Actually , put/A the tea/T on the desk/D instead",
               {"On(coke, table)", "On(tea, desk)"});
  expect_goals("household_service",
               "1 . Grab/A the coke/T and put/A it/T on the table/D | "
               "2 . Actually , put/A the coke/T on the desk/D instead",
               {"On(coke, desk)"});
}

TEST(Keywords, AnUntaggedPlaceThatTheMapLacksIsNamedInTheError) {
  const ParseResult r = expect_one_error(
      "cargo_sorting", "1 . Pick/A up the yellow/T block/t | 2 . Place/A it/T in the bin",
      "line 2 (place): the map has nothing called 'bin'");
  // The pick was for the place that failed: it asks for nothing either.
  EXPECT_TRUE(r.goals.empty()) << goals_of(r).front();
  // A place of something else that fails leaves what the hand holds.
  EXPECT_EQ(goals_of(parse("cargo_sorting",
                           "1 . Pick/A up the yellow/T block/t | 2 . Place/A the purple/T "
                           "pyramid/t on layer/D 2/d")),
            Texts{"Holding(object_4)"});
}

TEST(Keywords, ABracketRightAfterAVerbOrARelationHoldsTheStepsNames) {
  expect_goals("cargo_sorting",
               "1 . pick/A _ up ( object/T _ 5/t ) | 2 . place/A ( object/T _ 5/t , position/D "
               "_ 22/d )",
               {"On(object_5, position_22)"});
  expect_goals("cargo_sorting", "take/A [ object/T 2/t ] and put/A it/T on [ position/D 22/d ]",
               {"On(object_2, position_22)"});
  // After a name, a bracket still says which thing the name means.
  expect_goals("cargo_sorting", "pick/A up the ball ( object/T 9/t ) and put/A it/T on layer/D 2/d",
               {"On(object_9, layer_2)"});
}

TEST(Keywords, AHeaderLineWithoutANumberIsATitleEvenWithAVerb) {
  const ParseResult r = parse("cargo_sorting",
                              "# # # Task : move/A the balls/T to layer/D 1/d | * * 1 . * * "
                              "Pick/A up the red/T ball/t | * * 2 . * * Place/A it/T on "
                              "position/D 2/d of/d layer/d 1/d");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"On(object_9, position_12)"});
  expect_goals("cargo_sorting", "# # # 1 . Pick/A up the red/T ball/t", {"Holding(object_9)"});
}

TEST(Keywords, TheMiddlePlaceIsTheMiddleOneOfAnOddNumber) {
  expect_goals("cargo_sorting",
               "pick/A up object/T 5/t and place/A it/T in the middle/D position/d of/d the/d "
               "table/d",
               {"On(object_5, position_2)"});
}

TEST(Keywords, ABracketAfterANameThatOpensWithAVerbIsAStep) {
  expect_goals("household_service",
               "take/A the milk/T to the desk/L ( put/A it/T on desk/D top/d )",
               {"On(milk, desk_top)"});
}

TEST(Keywords, SorryIMeanCorrectsThePlaceBeforeIt) {
  expect_goals("household_service",
               "pick/A up the bread/T and put/A it/T on position/D 17/d of/d the/d table/d , "
               "sorry i mean/D position/d 18/d of/d the/d table/d",
               {"On(bread, table_position_18)"});
}

TEST(Keywords, AShortWordWithALetterLeftOutIsReadAsTheMapsWord) {
  const ParseResult r =
      parse("cargo_sorting", "pick/A up the blu/T cylinder/t and place/A it/T on layer/D 3/d");
  EXPECT_EQ(goals_of(r), Texts{"On(object_6, layer_3)"});
  EXPECT_EQ(r.notes, Texts{"read 'blu cylinder' as 'blue cylinder'"});
  // A short word is not read as another of its length: "bax" is no "box".
  expect_one_error("cargo_sorting", "pick/A up the red/T bax/t", "nothing called 'red bax'");
}

TEST(Keywords, APlaceTaggedAsAThingAfterToIsWhereItGoes) {
  expect_goals("cargo_sorting",
               "move/A [ object/T 1/t ] from [ position/L 11/l ] to [ position/T 14/t ]",
               {"On(object_1, position_14)"});
}

TEST(Keywords, NeighbouringIdsReadWithSpacesAreOneId) {
  expect_goals("household_service",
               "grab/A the milk/T and set/A it/T down on table/D position/D 16/d",
               {"On(milk, table_position_16)"});
}

TEST(Keywords, AMapNameOpeningAnItemBeforeAnArticleIsAnUnknownAction) {
  expect_one_error("eval/parser_maps/mailroom.xml",
                   "1 . take/A the registered/T letter/t | 2 . stamp the registered letter",
                   "line 2 (stamp): unknown action 'stamp'");
}

TEST(Keywords, AMisspeltVerbIsReadAsTheSpecsVerbWithANote) {
  const ParseResult r = parse("household_service",
                              "1 . pick/A up teh juice/T | 2 . palce/A it/T on top/D of/d the/d "
                              "desk/d");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"On(juice, desk_top)"});
  EXPECT_EQ(r.notes, Texts{"read 'palce' as 'place'"});
}

TEST(Keywords, AVerbAfterAnArticleInAnUntaggedNameIsPartOfIt) {
  expect_goals("eval/parser_maps/mailroom.xml",
               "pick/A up the roll of labels and put/A it/T in cabinet/D position/d 2/d",
               {"On(label_roll, cabinet_position_2)"});
}

TEST(Keywords, AnUnknownWordOpeningAnItemInCapitalsIsNoPartOfTheNameAfterIt) {
  const ParseResult r =
      expect_one_error("eval/parser_maps/mailroom.xml",
                       "1 . Open/A parcel/D locker/d 2/d . | 2 . Lock/D parcel/d locker/d 2/d .",
                       "line 2 (lock): unknown action 'lock'");
  EXPECT_EQ(goals_of(r), Texts{"Open(parcel_locker_2)"});
}

TEST(Keywords, AnInflectedVerbAfterANameTellsWhatTheThingDoes) {
  expect_goals("household_service",
               "1 . Pick/A up the milk/T . | 2 . Place/A the milk/T on position/D 2/d of/d the/d "
               "fridge/d , since position/D 1/d of/d the/d fridge/d already holds/A the juice/T .",
               {"On(milk, fridge_position_2)"});
}

TEST(Keywords, ASubjectOpeningABulletIsNoUnknownAction) {
  expect_goals("household_service",
               "1 . Pick/A up the water/T . | - It stands on position 2 of the bar . | 2 . "
               "Place/A it/T on the table/D .",
               {"On(water, table)"});
}

TEST(Keywords, AThingNamedAfterNextToSaysWhereAndIsNotMoved) {
  // Layer 1: the yellow block on position 11, the red block on 13, 12 and 14 free.
  expect_goals("cargo_sorting",
               "pick/A up the green/T block/t and put/A it/T on the spot right next to the "
               "yellow/T block/t on layer/D 1/d",
               {"On(object_1, position_12)"});
  expect_one_error("cargo_sorting",
                   "pick/A up the green/T block/t and put/A it/T on the empty spot next to the "
                   "red/T block/t",
                   "is ambiguous: position 2 of layer 1 (position_12), position 4 of layer 1 "
                   "(position_14)");
}

TEST(Keywords, AThingOnAPlaceTaggedApartIsTheThingThere) {
  // The blue ball is the one ball on the table.
  expect_goals("cargo_sorting",
               "grab/A the ball/T on/t the table/T and set/A it/T down on layer/D 3/d",
               {"On(object_3, layer_3)"});
}

TEST(Keywords, ASecondPlaceThatIsAPartOfTheFirstIsThatPart) {
  expect_goals("cargo_sorting",
               "grab/A object/T 3/t and set/A it/T down on the top/D layer/d , position/D 1/d",
               {"On(object_3, position_31)"});
}

TEST(Keywords, AMisspeltWordTheTaggerLeftOutAfterANameIsPartOfIt) {
  const ParseResult r =
      parse("cargo_sorting", "move/A the blue/T cylindr from layer/L 2/l to position/D 12/d");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"On(object_6, position_12)"});
  EXPECT_EQ(r.notes, Texts{"read 'blue cylindr' as 'blue cylinder'"});
}

TEST(Keywords, AnUnknownVerbOnATaggedNameInAnyFormIsAnError) {
  expect_one_error("household_service",
                   "1 . Pick/A up the coke/T . | 2 . Sort the blocks/T by color .",
                   "line 2 (sort): unknown action 'sort'");
}

TEST(Keywords, UntaggedWordsBeforeATaggedPlaceNameTheThing) {
  const ParseResult r =
      parse("household_service", "1 . bring/A the chocolat to the top/D of/d the/d counter/d");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"On(chocolate, counter_top)"});
}

TEST(Keywords, ATargetWithAPlaceInItIsSplitWhenTheStepNamesAnother) {
  expect_goals("household_service",
               "pick/A up the tea/T . | place/A the tea/T on/t position/t 15/t of/t the/t table/t "
               ", i mean position/D 16/d",
               {"On(tea, table_position_16)"});
}

TEST(Keywords, ANameWithANumberTwiceIsTheOneWithItTwice) {
  expect_goals("cargo_sorting",
               "pick/A up object/T 3/t and put/A it/T down on layer/D 2/d position/d 2/d",
               {"On(object_3, position_22)"});
}

TEST(Keywords, AVerbOfTheSpecAfterAnArticleIsAName) {
  expect_goals("eval/parser_maps/repair_bench.xml",
               "1 . Pick/A up the pick/A . | 2 . Place/A the pick/A on slot/T 4/t of/t the/t "
               "parts/t tray/t .",
               {"On(pick, tray_slot_4)"});
}

TEST(Keywords, AnUnknownVerbOnANameAfterOfIsAnError) {
  expect_one_error("eval/parser_maps/repair_bench.xml",
                   "1 . Pick/A up the file/T . | 2 . File the edges of the circuit board .",
                   "line 2 (file): unknown action 'file'");
}

TEST(Keywords, AListWordAndItsNumberOpeningALineAreNoName) {
  expect_goals("cargo_sorting",
               "step 1 - pick/A up object/T 3/t | step/T 2/t - put/A it/T on layer/D 2/d",
               {"On(object_3, layer_2)"});
}

TEST(Keywords, WhatBracketsSayAfterAPlaceMayBeAPartOfIt) {
  expect_goals("eval/parser_maps/repair_bench.xml",
               "1 . then the capacitor : move/A it/T to the empty/D slot/d right after it in the "
               "parts/D tray/d ( slot 4 )",
               {"On(capacitor, tray_slot_4)"});
}

TEST(Keywords, AnApostropheBetweenTwoPartsOfANameBelongsToIt) {
  expect_goals("eval/parser_maps/art_classroom.xml", "Go/A to the teacher/D ' s/D desk/d",
               {"Near(teacher_desk)"});
}

TEST(Keywords, APlaceTaggedAsASecondThingOfAVerbThatAlsoTakesIsWhereItGoes) {
  expect_goals("eval/parser_maps/art_classroom.xml",
               "take/A the paper/T towels/t and bring/A it/T to the drying/T rack/t",
               {"On(paper_towels, drying_rack)"});
}

TEST(Keywords, NoWaitToAPlaceRewordsThePlace) {
  expect_goals("cargo_sorting",
               "move/A object/T 3/t to position/D 4/d of/d layer/d 1/d , no wait/D , to layer/D "
               "2/d",
               {"On(object_3, layer_2)"});
}

TEST(Keywords, ALabelLineAboveABulletListNarrates) {
  expect_goals("cargo_sorting",
               "* * Goal : * * put/A the red/T and blue/T cylinders/t on layer/D 3/d . | "
               "- * * Step 1 : * * Pick/A up the red/T cylinder/t . | - * * Step 2 : * * "
               "Place/A it/T on position/D 1/d of/d layer/d 3/d .",
               {"On(object_2, position_31)"});
}

TEST(Keywords, AnArrowAfterAPlacingVerbGivesItsPlace) {
  expect_goals("cargo_sorting", "1 ) move/A object/T 5/t - > position 23",
               {"On(object_5, position_23)"});
}

TEST(Keywords, NextToAThingOnASurfaceIsTheSurface) {
  expect_goals("household_service",
               "1 . fetch/A the coke/T , set/A it/T down on the counter/D top/d | 2 . grab/A the "
               "tea/T and put/A it/T next to the coke/T on the counter/D top/d",
               {"On(coke, counter_top)", "On(tea, counter_top)"});
}

TEST(Keywords, WhereAThingWasTaggedApartIsStillWhereItStood) {
  // The red block stands on position 13 when the answer begins; "was" tagged as a place.
  expect_goals("cargo_sorting",
               "1 . grab/A the red/T block/t and drop/A it/T on position/D 15/d | 2 . fetch/A "
               "object/T 8/t | 3 . set/A it/T down where the red/T block/t was/D",
               {"On(object_5, position_15)", "On(object_8, position_13)"});
}

TEST(Keywords, AnOrdinalPartAfterAPlaceIsThatPartOfIt) {
  expect_goals("cargo_sorting",
               "take/A object/T 5/t and carry/A it/T up to the top/D layer/d , 4th/D position/d",
               {"On(object_5, position_34)"});
}

TEST(Keywords, TheBracketsBeforeAnActionSayWhichThingTheTopicIs) {
  expect_goals("household_service",
               "1 . then the red/T one on layer/D 1/d [ object/T 1/t ] , put/A it/T on the "
               "table/D",
               {"On(object_1, table)"});
}

TEST(Keywords, ARewordedPlaceIsReadWithinWhatTheOldOneWasPartOf) {
  expect_goals("eval/parser_maps/pharmacy.xml",
               "take/A the white/T pill/t bottle/t and put/A it/T on slot/D 1/d of/d the/d "
               "pickup/d tray/d - no wait , slot 1 has the bag , use slot/D 2/d",
               {"On(pill_bottle_white, tray_slot_2)"});
}

TEST(Keywords, TheEmptySpotOnAPlaceIsItsOneFreeSlot) {
  expect_goals("eval/parser_maps/pharmacy.xml",
               "move/A the tin/T of/t lozenges/t from the side/D table/d to the empty spot on "
               "the top/D shelf/d",
               {"On(lozenges, top_shelf_3)"});
}

TEST(Keywords, AsManyPlacesAsThingsArePairedInOrder) {
  expect_goals("cargo_sorting",
               "pick/A up the green/T block/t and the yellow/T block/t and put/A them/T on "
               "position/D 1/d of/d layer/d 3/d and position/D 2/d of/d layer/d 3/d respectively",
               {"On(object_1, position_31)", "On(object_4, position_32)"});
}

TEST(Keywords, AMisspeltVerbOpeningAnItemIsItsAction) {
  const ParseResult r =
      parse("cargo_sorting", "1 . pik up the yellow/T block/t | 2 . put/A it/T on layer/D 2/d");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"On(object_4, layer_2)"});
  EXPECT_EQ(r.notes, Texts{"read 'pik' as 'pick'"});
}

TEST(Keywords, ABracketOfNamesIsThePlaceOfAStepThatNamesNone) {
  expect_goals("cargo_sorting",
               "pick/A up object/T 3/t and put/A it/T on the spot right above that one ( layer/D "
               "2/d , position/D 3/d )",
               {"On(object_3, position_23)"});
}

TEST(Keywords, AVerbAfterAClauseMarkInAnUntaggedItemIsItsAction) {
  expect_goals("household_service",
               "1 . Pick/A up the tea/T and put/A it/T on the table/D | 2 . all done , go back to "
               "the kitchen",
               {"On(tea, table)", "Near(kitchen)"});
}

TEST(Keywords, AVerbAfterAVerbOfStateTellsWhatWasDone) {
  expect_goals("household_service",
               "Place/A the milk/T on position/D 2/d of/d the/d fridge/d , since position 1 of the "
               "fridge is taken/A by the juice/T .",
               {"On(milk, fridge_position_2)"});
}

TEST(Keywords, ItInAPlaceIsWhatTheHandHolds) {
  expect_goals("household_service",
               "1 . Pick/A up the milk/T . | 2 . Open/A the fridge/T . | - in the kitchen | 3 . "
               "Place/A it/T on position/D 2/d of/d the/d fridge/d .",
               {"Open(fridge)", "On(milk, fridge_position_2)"});
}

TEST(Keywords, AnUnknownVerbInCapitalsBeforeAThingTheMapLacksIsAnError) {
  expect_one_error("household_service",
                   "1 . Pick/A up the bread/T . | 2 . Place/A it/T on the table/D . | 3 . Turn on "
                   "the toaster .",
                   "line 3 (turn): unknown action 'turn'");
}

TEST(Keywords, ADrivingVerbOnAThingIsAnError) {
  expect_one_error("household_service", "1 . roll/A the bread/T over to the table/D",
                   "line 1 (roll): 'roll' does not act on 'bread'");
}

TEST(Keywords, ABoldLabelLineUnderABulletIsAHeading) {
  expect_goals("cargo_sorting",
               "- * * Phase 1 : clear the table/D * * | - 1 . Pick/A up the blue/T ball/t . | - "
               "2 . Place/A it/T on position/D 2/d of/d layer/d 1/d .",
               {"On(object_3, position_12)"});
}

TEST(Keywords, AMisspeltVerbAfterAJoinerIsAnAction) {
  const ParseResult r = parse("household_service", "1 . go/A to the fridge/L and opne it/T");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"Open(fridge)"});
  EXPECT_EQ(r.notes, Texts{"read 'opne' as 'open'"});
}

TEST(Keywords, AVerbOfTakingToAPlaceCarriesTheThingThere) {
  expect_goals("household_service", "take/A the milk/T to the table/L", {"On(milk, table)"});
  expect_one_error("household_service", "take/A the milk/T to the pantry/L shelf/l",
                   "nothing called 'pantry shelf'");
  // Taking from a place is still taking.
  expect_goals("household_service", "take/A the milk/T from the bar/L", {"Holding(milk)"});
}

TEST(Keywords, AnUntaggedNameBeforeACommaAndAnActionIsItsTopic) {
  expect_goals("household_service", "1 . then the chocolate too , take/A it/T to the desk/L",
               {"On(chocolate, desk)"});
}

TEST(Keywords, TheBlueOneShortensNoNameOfAThingNamedBefore) {
  const ParseResult r = parse("household_service",
                              "1 . Pick/A up the water/T . | 2 . Place/A it/T on the top/D of/d "
                              "the/d counter/d . | 3 . Move/A the blue/T one/t to position/D 3/d "
                              "of/d layer/d 1/d .");
  EXPECT_EQ(goals_of(r), Texts{"On(water, counter_top)"});
  EXPECT_EQ(r.errors.size(), 1u);  // not the water
}

TEST(Keywords, AHyphenatedModifierTheTaggerLeftOutIsPartOfTheName) {
  expect_goals("eval/parser_maps/tool_crib.xml", "Open/A the hand - over/D hatch/d .",
               {"Open(hatch)"});
}

TEST(Keywords, APlaceTaggedAsAThingAfterToIsWhereTakenThingsGo) {
  expect_goals("household_service",
               "take/A the milk/T and the tea/T to the table/T , one at a time",
               {"On(milk, table)", "On(tea, table)"});
}

TEST(Keywords, TheEmptyHookIsTheOneFreeHook) {
  // Hooks 1-3 hold the saw, the cabinet key and the ear defenders; hook 4 is free.
  expect_goals("eval/parser_maps/tool_crib.xml",
               "Pick/A up the caliper/T . Put/A it/T on the "
               "empty/D hook/d .",
               {"On(caliper, hook_4)"});
}

TEST(Keywords, AnAdverbBeforeARelationOpeningABulletIsNoVerb) {
  expect_goals("cargo_sorting",
               "1 . Pick/A up the yellow/T block/t . | - currently on position 1 of layer 1 | 2 . "
               "Place/A it/T on layer/D 2/d .",
               {"On(object_4, layer_2)"});
}

TEST(Keywords, NeighbouringNamesThatAreOneNameOfTheMapAreOne) {
  expect_goals("eval/parser_maps/bakery.xml",
               "pick/A up the silver/T baking/t tray/t and put/A it/T on shelf/T 1/t of/t the/t "
               "cooling/t rack/D",
               {"On(tray_silver, rack_shelf_1)"});
}

TEST(Keywords, WhatBracketsNameIsThePlaceWhenItsWordsFitNothing) {
  expect_goals("cargo_sorting",
               "pick/A object/T 9/t - > put/A it/T in the middle/D of/d layer/d 3/d "
               "( position_33 )",
               {"On(object_9, position_33)"});
}

TEST(Keywords, AndAfterWhereAThingComesFromJoinsASecondThing) {
  expect_goals("cargo_sorting",
               "1 . Grab/A the green/T ball/t from layer/L 2/l and the blue/T ball/t from the "
               "table/L | 2 . set/A both down on layer/D 3/d",
               {"On(object_7, layer_3)", "On(object_3, layer_3)"});
}

TEST(Keywords, AnUnknownVerbInTheProseBeforeTheListIsNarration) {
  expect_goals("household_service",
               "Plan : the robot is to wait/A by the desk/L . | | 1 . Go/A to the desk/L .",
               {"Near(desk)"});
}

TEST(Keywords, ThereIsTheLastPlaceNamed) {
  expect_goals("household_service",
               "Grab/A the milk/T ; bring/A it/T over to the counter/D and set/A it/T down "
               "there too .",
               {"On(milk, counter)"});
}

TEST(Keywords, AnObjectTaggedAsThePlaceAndAPlaceAsTheTargetAreWhatTheyName) {
  expect_goals("household_service",
               "Pick/A up the milk/T . | Place/A the milk/D on the top/T of/t the/t desk/t .",
               {"On(milk, desk_top)"});
}

TEST(Keywords, AHeadingThatIsANameIsNoUnknownVerb) {
  expect_goals("household_service", "- * * Living room * * | - Pick/A up the milk/T",
               {"Holding(milk)"});
}

TEST(Keywords, AnObjectAndAPlaceTaggedAsOneDestinationAreBoth) {
  expect_goals("household_service",
               "Go/A to the bar/L . | Pick/A up the milk/T . | Go/A to the desk/L . | "
               "Place/A the milk/D on/d the/d top/d of/d the/d desk/d .",
               {"On(milk, desk_top)"});
}

TEST(Keywords, WhatTheAnswerSaysAboutAThingSaysWhichOneItIs) {
  // An id in brackets after the name.
  expect_goals("cargo_sorting",
               "Pick/A up the block/T ( object 4 ) . Place/A it/T on layer/D 3/d .",
               {"On(object_4, layer_3)"});
  // ... or the map's id in brackets, and where it stands tagged as a second target.
  expect_goals("household_service",
               "Grasp/A the potato/T chips/t ( potato chips ) on/T position/t 6/t of/t the/t "
               "table/t .",
               {"Holding(potato_chips)"});
  // Where it stands, after "from" or "at" or "on", untagged.
  expect_goals("cargo_sorting", "Take/A the ball/T from position 3 .", {"Holding(object_3)"});
  expect_goals("cargo_sorting", "Take/A the ball/T at position 2 of layer 3 .",
               {"Holding(object_9)"});
  // The one in hand, named again shorter or as it was named before.
  expect_goals("household_service",
               "Pick/A up the blue/T block/t on/t layer/t 3/t . | Place/A the blue/T block/t "
               "on position/D 14/d of/d the/d table/d .",
               {"On(object_6, table_position_14)"});
  // Nothing says which: the error names the candidates.
  const ParseResult r = parse("cargo_sorting", "Pick/A up the ball/T .");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("'ball' is ambiguous: blue ball (object_3), green ball (object_7), "
                             "red ball (object_9)"),
            std::string::npos)
      << r.errors[0];
}

TEST(Keywords, OrdinalPlaces) {
  expect_goals("cargo_sorting",
               "Pick/A up object/T 1/t . Place/A it/T on the second position/D "
               "of/d layer/d 3/d .",
               {"On(object_1, position_32)"});
  expect_goals("cargo_sorting",
               "Pick/A up object/T 1/t . Put/A it/T on the last/D position/d "
               "of/d layer/d 2/d .",
               {"On(object_1, position_25)"});
  expect_goals("cargo_sorting", "Pick/A up object/T 1/t . Put/A it/T on the top/D layer/d .",
               {"On(object_1, layer_3)"});
  expect_goals("household_service", "Pick/A up the milk/T . Put/A it/T on the bottom/D shelf/d .",
               {"On(milk, layer_1)"});
  // An ordinal within an extreme, the noun tagged as a verb, the place as a second target.
  expect_goals("cargo_sorting",
               "Pick/A up object/T 1/t . Place/A it/T on the first position/A of/D the/d "
               "top/d layer/d .",
               {"On(object_1, position_31)"});
  expect_goals("cargo_sorting",
               "Pick/A up object/T 1/t . Place/A it/T on the fourth/T position/t of/t the/t "
               "top/t layer/t .",
               {"On(object_1, position_34)"});
}

TEST(Keywords, AMapWordTaggedAsAVerbIsAName) {
  // After "to" it is where the thing goes; a verb of the spec stays a verb.
  expect_goals("household_service", "Pick/A up the milk/T and carry/A it/T to the bar/A .",
               {"On(milk, bar)"});
  // A place after a verb of placing whose "it" the tagger missed: the object in hand goes there.
  expect_goals("household_service", "Pick/A up the milk/T . Put/A it on the bar/T .",
               {"On(milk, bar)"});
  // With nothing in hand, it is no place to put anything.
  EXPECT_FALSE(parse("household_service", "Put/A it on the bar/T .").errors.empty());
  // Two places after a verb of placing, the first an object: that is what is placed.
  expect_goals("household_service", "Pick/A up the milk/T . Place/A the milk/D in the fridge/D .",
               {"On(milk, fridge)"});
}

TEST(Keywords, APlaceNamedByTheThingsAroundIt) {
  // In front of an object: in front of its place.
  expect_goals("household_service",
               "Pick/A up the water/T . Set/A it/T down on the free spot in front/D of/d the/d "
               "coke/d .",
               {"On(water, bar_front_1)"});
  // Between two objects: the spot on the line between their places, nearest its middle.
  expect_goals("cargo_sorting",
               "Pick/A up object/T 7/t . Place/A it/T in the empty slot/D between/d the/d "
               "green/d block/d and/d the/d blue/d ball/d .",
               {"On(object_7, position_2)"});
  // Straight above an object, the tagger's split mended: the nearest slot over its place.
  expect_goals("household_service",
               "Open/A the fridge/T and put/A the milk/T on the spot/D right/d above/d the "
               "juice/T .",
               {"Open(fridge)", "On(milk, fridge_position_2)"});
  // A thing between two others: the one on the spot between them.
  expect_goals("household_service", "Pick/A up the drink/T between/T the water/T and the milk/T .",
               {"Holding(tea)"});
  // Between two things, the second's place narrowing the first (two blue blocks).
  expect_goals("household_service",
               "Pick/A the green/T block/t and put/A it/T in the free slot/D between/d the/d "
               "blue/d block/d and/d the/d yellow/d block/d on/d layer/d 2/d .",
               {"On(object_2, position_22)"});
  // A spot word the map does not use: the one it does.
  expect_goals("cargo_sorting",
               "Pick/A up the blue/T ball/t and put/A it/T on slot/D 3/d of/d "
               "layer/d 2/d .",
               {"On(object_3, position_23)"});
  // "hold the ball above the table" says where it is held, not which ball.
  expect_goals("cargo_sorting", "Hold/A the green/T ball/t above the table .",
               {"Holding(object_7)"});
}

TEST(Keywords, AColorBeforeAThingsNameTheMapLacksIsPartOfTheName) {
  // Not the blue cylinder: no cylinder is green.
  expect_one_error("cargo_sorting", "1 . Pick/A up the green/T cylinder .",
                   "nothing called 'green cylinder'");
}

TEST(Keywords, DoTheSameRepeatsTheStepBeforeOnANewThing) {
  const std::string move =
      "1 . Move/A the nut/T from the table/L to the top/D of/d the/d counter/d . | 2 . ";
  for (const std::string repeat :
       {"Do the same with the candy .", "Same for the candy/T .", "Then repeat for the candy ."})
    expect_goals("household_service", move + repeat,
                 {"On(nut, counter_top)", "On(candy, counter_top)"});
  // A place named with it is the new step's place.
  expect_goals("household_service",
               move + "Do the same for the candy , on position/D 2/d of/d the/d table/d .",
               {"On(nut, counter_top)", "On(candy, table_position_2)"});
}

TEST(Keywords, ItAfterGoingSomewhereIsThatPlaceWhenTheStepActsOnPlaces) {
  expect_goals("household_service",
               "1 . Pick/A up the tea/T . | 2 . Put/A it/T on position/D 1/d of/d layer/d 3/d . | "
               "3 . Go/A to the fridge/L and open/A it/T .",
               {"On(tea, position_31)", "Open(fridge)"});
  // With a thing named since, it is that thing.
  expect_goals("household_service",
               "1 . Go/A to the fridge/L . | 2 . Pick/A up the juice/T . | 3 . Open/A it/T .",
               {"Holding(juice)", "Open(fridge)"});
}

TEST(Keywords, BelowTheListAVerbInsideALineTellsWhatTheListDid) {
  expect_goals("household_service",
               "1 . Pick/A up the juice/T . | 2 . Place/A it/T on the desk/D . | | All set/A , "
               "the juice/T will be waiting at the bar/D .",
               {"On(juice, desk)"});
  // Without a blank line, or opening its line, it is a step.
  expect_goals("household_service",
               "1 . Pick/A up the juice/T . | 2 . Place/A it/T on the desk/D . | | Then "
               "put/A it/T on the bar/D .",
               {"On(juice, bar)"});
}

TEST(Keywords, WordsInBracketsAndAfterAndSayWhichThingsAStepTakes) {
  // "(the blue one)": the words in brackets that tell the candidates apart.
  expect_goals("cargo_sorting", "Grab/A the ball/T ( the red one ) .", {"Holding(object_9)"});
  // An object after "and", tagged as a place, for a step that takes things: one more target.
  expect_goals("household_service",
               "Grab/A the milk/T and the juice/D . Put/A them/T on the desk/D .",
               {"On(milk, desk)", "On(juice, desk)"});
}

TEST(Keywords, WhatAStepActsOnWithoutATag) {
  // A thing named before the line's first action is what its pronoun means.
  expect_goals("household_service", "1 . Then the juice/T : grab/A it/T .", {"Holding(juice)"});
  // A verb of carrying with no destination takes the thing; with one it places it.
  expect_goals("household_service", "Carry/A the nut/T over .", {"Holding(nut)"});
  expect_goals("household_service", "Carry/A the nut/T over and drop/A it/T on the desk/D .",
               {"On(nut, desk)"});
  // ... and untagged words after "to" the map lacks are reported.
  const ParseResult sofa = parse("household_service", "Carry/A the chips/T to the sofa .");
  ASSERT_EQ(sofa.errors.size(), 1u);
  EXPECT_NE(sofa.errors[0].find("the map has nothing called 'sofa'"), std::string::npos)
      << sofa.errors[0];
  // Untagged words before where the thing comes from still name the thing, or nothing.
  const ParseResult r = parse("household_service",
                              "Move/A the beer from the bar/L to position/D 9/d of/d the/d "
                              "table/d .");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("the map has nothing called 'beer'"), std::string::npos)
      << r.errors[0];
  EXPECT_TRUE(r.goals.empty());
}

TEST(Keywords, GoingSomewhereIsANoteToARobotThatCannotDrive) {
  const ParseResult r = parse("cargo_sorting", "Go/A to the table/L . | Pick/A up object/T 1/t .");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"Holding(object_1)"});
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("line 1 (go): no action of the ATL achieves Near"), std::string::npos);
  // "Move X from A to B" is a pick and place, on any robot.
  expect_goals("cargo_sorting",
               "Move/A object/T 1/t from position/L 1/l to position/L 5/d of/d layer/d 2/d .",
               {"On(object_1, position_25)"});
}

TEST(Keywords, PolitenessIsPartOfNoName) {
  expect_goals("household_service", "Pick/A up the potato/T chips/t for/t me/t please/t .",
               {"Holding(potato_chips)"});
}

TEST(Keywords, APlaceAfterAnArrowIsWhereTheThingBeforeItGoes) {
  // A target before the arrow, tagged or bare, and no verb.
  expect_goals("cargo_sorting", "3 . yellow/T cylinder/t - > position/D 2/d of/d layer/d 1/d",
               {"On(object_8, position_12)"});
  expect_goals("cargo_sorting", "2 . yellow cylinder - > position 2 of layer 1",
               {"On(object_8, position_12)"});
  // After a pick: what it took.
  expect_goals("household_service", "1 . fetch/A the milk/T → desk top", {"On(milk, desk_top)"});
  // An arrow between two steps is no place.
  expect_goals("cargo_sorting", "1 . pick/A up object/T 2/t - > put/A it/T on layer/D 3/d",
               {"On(object_2, layer_3)"});
}

TEST(Keywords, AVerbTaggedAsAPlaceBeforeADeterminerIsTheAction) {
  expect_goals("household_service",
               "Finally , it should position/D the milk/T on top/D of/d the/d desk/d .",
               {"On(milk, desk_top)"});
}

TEST(Keywords, AWordBeforeANameThatNobodyKnowsMakesItANameTheMapLacks) {
  EXPECT_TRUE(expect_one_error("household_service", "Go/A to the dining room/D .", "'dining room'")
                  .goals.empty());
  // Words the map or the spec knows stay what they are.
  expect_goals("household_service", "Go/A to the living room/L .", {"Near(living_room)"});
}

TEST(Keywords, AHeadingWithoutAnActionWordIsNoStep) {
  expect_goals("household_service",
               "# # Re-potting prep/A on the desk/D | * * 1 . Milk/T run * * | - Pick/A up the "
               "milk/T | - Place/A it/T on the desk/D",
               {"On(milk, desk)"});
  // Bold twice on a line is no heading.
  expect_goals("household_service",
               "* * Step 1 : * * Pick/A up the * * milk/T * * | * * Step 2 : * * Place/A it/T on "
               "the * * desk/D * *",
               {"On(milk, desk)"});
  // "### 1. Go to the bar" is a step, and "# ii:" a marker.
  expect_goals("household_service", "# # # 1 . Go/A to the bar/L", {"Near(bar)"});
}

TEST(Keywords, WhatAStepActsOnMayFollowMarkupOrComeFromTheStepBefore) {
  expect_goals("household_service",
               "4 . * * Open/A * * the fridge/D . | 5 . Pick/A up the juice/T - > bring/A it/T "
               "to the desk/D - > put/A on top/D of/d the/d desk/d",
               {"Open(fridge)", "On(juice, desk_top)"});
  // "drop it in": the last place named.
  expect_goals("household_service",
               "Pick/A up the juice/T , bring/A it/T back to the fridge/D and drop/A it/T in",
               {"On(juice, fridge)"});
}

TEST(Keywords, AVerbInsideAMapNameIsPartOfTheName) {
  expect_goals("eval/parser_maps/library_branch.xml",
               "1 . Go/A to the book/L return/A bin/D . | 2 . Open/A the book/T return/A bin/D .",
               {"Open(return_bin)"});
}

TEST(Keywords, AMisspeltNameIsReadAsTheOneMapNameItIsNearest) {
  const ParseResult r = parse("cargo_sorting",
                              "Pick/A up the yelow/T cylinder/t . | Put/A it/T on positon/D 3/d "
                              "of/d layer/d 3/d .");
  EXPECT_TRUE(r.errors.empty()) << r.errors.front();
  EXPECT_EQ(goals_of(r), Texts{"On(object_8, position_33)"});
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_EQ(r.notes[0], "read 'yelow cylinder' as 'yellow cylinder'");
  // A word as near to two map words, or one that still fits several things, stays a miss.
  expect_one_error("cargo_sorting", "Pick/A up the black/T cube/t .",
                   "nothing called 'black cube'");
  // ... and so does a short word, or one whose first letter differs ("till" is no "sill").
  expect_one_error("eval/parser_maps/bakery.xml", "Go/A to the till/L .", "nothing called 'till'");
}

TEST(Keywords, APhraseNamesWhatItsLastWordIsTheHeadOf) {
  // "the case" fits the display case and "position 1 of the display case".
  expect_goals("eval/parser_maps/bakery.xml", "Open/A the case/T .", {"Open(display_case)"});
}

TEST(Keywords, AWordBeforeAColonLabelsWhatFollows) {
  expect_goals("household_service",
               "Plan/A : the candy/T is on the table/L . | 1 . Pick/A up the candy/T .",
               {"Holding(candy)"});
  // A place tagged as where the thing is still tells where it goes after an arrow.
  expect_goals("cargo_sorting", "1 . Fetch/A object/T 7/t - > deposit/A on position/L 12/l",
               {"On(object_7, position_12)"});
}

TEST(Keywords, AnIdTheMapLacksIsReadAsWords) {
  const auto& map = scene("cargo_sorting").map;
  EXPECT_EQ(parser().steps_text("pick object_11 -> layer_2 (my_note)", map),
            "pick object 11 -> layer 2 (my_note)");
}

TEST(Keywords, AnActionBeforeANameFoundInTheMapIsFoundToo) {
  // Only "pick" tagged: "object 1" and "layer 3" are names the map has, "place" their verb.
  expect_goals("cargo_sorting", "1 . pick/A object 1 then place on layer 3",
               {"On(object_1, layer_3)"});
}

TEST(Keywords, AnAnswerThatAsksHasNoSteps) {
  const auto& map = scene("household_service").map;
  EXPECT_EQ(parser().steps_text("<think>\nTwo cans.\n</think>\n**Question:** Should I go to the "
                                "bar for the red one or the blue one?\n",
                                map),
            "");
  EXPECT_NE(parser().steps_text("1. Go to the bar.\n", map), "");
}

TEST(Keywords, StepsTextPassesOverReasoningAndReadsJsonLists) {
  auto steps = [](const std::string& answer) {
    return parser().steps_text(answer, scene("cargo_sorting").map);
  };
  const std::string thought = steps("<think>\nPick up the ball?\n</think>\n1. Pick up object 1.\n");
  EXPECT_EQ(thought.find("ball"), std::string::npos);
  EXPECT_EQ(std::count(thought.begin(), thought.end(), '\n'), 4);  // lines keep their numbers
  EXPECT_NE(thought.find("1. Pick up object 1."), std::string::npos);
  EXPECT_EQ(steps("Reasoning: the ball is red, so pick it up.\n1. Pick up "
                  "object 1.\n")
                .find("ball"),
            std::string::npos);
  EXPECT_EQ(steps(R"(["Pick up object 1.", "Place it on layer 2."])"),
            "1. Pick up object 1.\n2. Place it on layer 2.\n");
  EXPECT_EQ(steps("```json\n{\"steps\": [\"Open the fridge.\"]}\n```"), "1. Open the fridge.\n");
  // Steps as objects: their strings in order, a relation key before its value, "to" before
  // a third.
  EXPECT_EQ(steps(R"([{"step": 1, "action": "pick up", "object": "object 1"},
                      {"object": "object 1", "action": "move", "from": "position 1",
                       "to": "layer 2"},
                      {"action": "place", "object": "object 1", "place": "layer 3"}])"),
            "1. pick up object 1\n2. object 1 move from position 1 to layer 2\n"
            "3. place object 1 to layer 3\n");
  // A fenced block with words around it.
  EXPECT_EQ(steps("Here is the plan as JSON:\n\n```json\n[\"Pick up object 1.\"]\n```\nDone."),
            "1. Pick up object 1.\n");
  // Not a list of strings or objects: read as it is.
  EXPECT_EQ(steps("[1, 2]"), "[1, 2]");
  // The map's ids written as they are read with spaces; other underscores stay.
  EXPECT_EQ(steps("1. Pick up the ball (object_9) and place it on position_34, not_an_id."),
            "1. Pick up the ball (object 9) and place it on position 34, not_an_id.");
  // Inline items end where the next begins, so "cupboard 2" is no name.
  EXPECT_EQ(steps("1. open the top drawer 2. pick up object 1 3. place it on layer 2"),
            "1. open the top drawer. 2. pick up object 1. 3. place it on layer 2");
  EXPECT_EQ(steps("1. put it on position 2. Then stop."), "1. put it on position 2. Then stop.");
  // "Plan:" prose before a list is passed over; a plan that is the whole answer is not.
  EXPECT_EQ(steps("Plan: move it, then keep it.\n\nAnswer:\n1. Pick up object 1.\n").find("keep"),
            std::string::npos);
  EXPECT_NE(steps("Plan: pick up object 1, then keep it.").find("keep"), std::string::npos);
  // Numbers in words after a word the map numbers by.
  EXPECT_EQ(steps("1. Pick up object one and put it on layer two, one at a time."),
            "1. Pick up object 1 and put it on layer 2, one at a time.");
  // Short forms before a number read in full; other words that begin so stay.
  EXPECT_EQ(steps("1. grab obj 3, set it on pos. 34 (posh pos)"),
            "1. grab object 3, set it on position 34 (posh pos)");
}

TEST(Keywords, WordsThatSayWhenOrWhyAskNothing) {
  const std::string placed =
      "1 . Pick/A up the milk/T . | 2 . Place/A it/T on position/D 15/d "
      "of/d the/d table/d . | 3 . ";
  // "Wait until ..." is no correction, and the user's taking asks nothing of the robot.
  const ParseResult waits = expect_one_error(
      "household_service", placed + "Wait until the user takes/A the milk/T .", "'wait'");
  EXPECT_EQ(goals_of(waits), Texts{"On(milk, table_position_15)"});
  // What is told after "that" is no state of the step.
  expect_one_error("household_service", placed + "Tell the user that the milk/T is ready .",
                   "'tell'");
  // "so it faces": a purpose, up to the next clause; "rotate" is still reported.
  const ParseResult rotates =
      expect_one_error("cargo_sorting",
                       "pick/A object/T 7/t -> place/A on position/D 15/d ; then rotate/A object/T "
                       "10/t so it faces/A "
                       "the camera ; pick/A object/T 1/t -> place/A on position/D 12/d",
                       "'rotate'");
  EXPECT_EQ(goals_of(rotates), (Texts{"On(object_7, position_15)", "On(object_1, position_12)"}));
}

TEST(Keywords, WhatSetWTaught) {
  // Two corrections with a comma between them are one.
  expect_goals("cargo_sorting",
               "1 . pick/A up the red/T ball/t | 2 . place/A it/T on position/D 3/d of/d layer/d "
               "2/d , sorry , i mean position/D 4/d of/d layer/d 3/d",
               {"On(object_9, position_34)"});
  // "Let me start over." and a list begun again at 1.
  expect_goals("cargo_sorting",
               "1 . Pick/A up the yellow/T cylinder/t | 2 . Place/A it/T on | | Let me start over "
               ". | | 1 . Pick/A up the yellow/T cylinder/t . | 2 . Place/A it/T on position/D "
               "5/d of/d layer/d 1/d .",
               {"On(object_8, position_15)"});
  // A misspelt ordinal, and a name the tagger split at a misspelt word.
  expect_goals("household_service",
               "1 . pik/A up the yelow/T block/T | 2 . put/A it/T on the frist position/D of/d "
               "layer/d 3/d",
               {"On(object_4, position_31)"});
  // Where a thing comes from tagged as where it goes, and where it goes as a thing.
  expect_goals("household_service",
               "move/A the nut/T from position/D 9/d of/d the/d table/d to position/T 1/t of/t "
               "the/t fridge/t",
               {"On(nut, fridge_position_1)"});
  // Politeness after an arrow's place.
  expect_goals("household_service", "take/A the nut/T -> top of the desk too",
               {"On(nut, desk_top)"});
}

TEST(Keywords, WhatSetXTaught) {
  // A plural name or a group word names the things of that name.
  expect_goals("cargo_sorting", "1 . Put/A both cylinders/T on layer/D 1/d .",
               {"On(object_2, layer_1)", "On(object_6, layer_1)", "On(object_8, layer_1)"});
  // As many as the group word says: there are three balls.
  expect_one_error("cargo_sorting", "1 . Put/A the two balls/T on layer/D 1/d .", "'two balls'");
  // ... but not in the prose before the list.
  expect_goals("household_service",
               "I'll bring/A the snacks/T over to the kitchen/D . | 1 . Pick/A up the nut/T . | "
               "2 . Place/A it/T on the top/D of/d the/d counter/d .",
               {"On(nut, counter_top)"});
  // After an arrow a clause opens even with no verb before it.
  expect_one_error("household_service", "1 . the fridge/T - > turn/T it/T on", "'turn'");
  // "to where the fan was", with where the moved thing comes from named too.
  expect_goals("cargo_sorting",
               "1 . Pick/A up the blue/T ball/t . | 2 . Put/A it/T on position/D 3/d of/d layer/d "
               "2/d . | 3 . Move/A the red/T block/t from layer/D 1/d to where the blue/T ball/t "
               "was .",
               {"On(object_3, position_23)", "On(object_5, position_3)"});
  // A noun after an article is no action, so the unknown verb before it is reported.
  expect_one_error("household_service",
                   "1 . Turn the fridge/T thermostat to the coldest setting/A .", "'turn'");
}

TEST(Keywords, WhatSetYTaught) {
  // A letter that ends a name is no article.
  expect_goals("eval/parser_maps/toy_store.xml", "1 . Go/A to shelf/L A .", {"Near(shelf_a)"});
  expect_goals("eval/parser_maps/toy_store.xml", "1 . Go/A to shelf/L b .", {"Near(shelf_b)"});
  // "..., I mean the ball bin": a correction of two words needs no mark after it.
  expect_goals("eval/parser_maps/toy_store.xml",
               "1 . Take/A the whistle/T . | 2 . Put/A it/T in the bargain/D bin/d , I mean the "
               "ball/D bin/d .",
               {"On(whistle, ball_bin)"});
  // "Same for X:" followed by steps of its own: X is what their "it" means.
  expect_goals("cargo_sorting",
               "1 . Move/A the red/T block/t to position/D 15/d . | 2 . Same for the blue ball "
               "[ object 3 ] : take/A it/T from the table/L and put/A it/T on position/D 14/d .",
               {"On(object_5, position_15)", "On(object_3, position_14)"});
  // An ordinal place says where a thing is.
  expect_goals("household_service",
               "1 . grab/A the blue/T block/t on the top/L layer/l of/l the/l shelf/l",
               {"Holding(object_6)"});
  // "there" after a place the map lacks is no place the map has.
  const ParseResult there = parse("household_service",
                                  "1 . Pick/A up the water/T . | 2 . Put/A it/T down on "
                                  "position/D 34/d . | 3 . take/A the nut/T to the dining room "
                                  "and put/A it/T down there");
  EXPECT_EQ(goals_of(there), Texts{"On(water, position_34)"});
  EXPECT_FALSE(there.errors.empty());
  // "Pick up the block" after the green block was put down is not that block again.
  expect_one_error("cargo_sorting",
                   "1 . Pick/A up the green/T block/t . | 2 . Place/A it/T on position/D 22/d . | "
                   "3 . Pick/A up the block/T .",
                   "ambiguous");
}

TEST(Keywords, WhatSetZTaught) {
  // "Let me restart the list:" takes back the list before it.
  expect_goals("cargo_sorting",
               "1 . Pick/A up the red/T bl | | Let me restart the list : | | 1 . Pick/A up the "
               "red/T ball/t . | 2 . Place/A it/T on position/D 4/d of/d layer/d 2/d .",
               {"On(object_9, position_24)"});
  // A thing named by the thing next to it, when its name alone names one.
  expect_goals("eval/parser_maps/science_lab.xml",
               "1 . Pick/A up the flask/T next/t to/t the/t blue/t beaker/t . | 2 . Place/A it/T "
               "on the last position/D of/d the/d beaker/d tray/D .",
               {"On(flask, tray_position_4)"});
}

TEST(Keywords, WhatSetAATaught) {
  // "2. now stack ...": an adverb before an unknown verb.
  expect_one_error("cargo_sorting",
                   "1 . Pick/A up the red/T ball/t . | 2 . now stack the blue/T ball/t on top of "
                   "the yellow/T block/t",
                   "'stack'");
  // A list item of saying is an action outside the robot's, whatever it names.
  expect_one_error("household_service",
                   "1 ) pick/A up object/T 3/t | 2 ) tell the user the blocks are sorted",
                   "'tell'");
  // 'Say "..."': what is said is no state told.
  expect_one_error("household_service",
                   "1 . Say \" Your cookie/T is on the desk/D \" to the user .", "'say'");
  // "potting / bench slot 4" split by the tagger; "glovs and" with the joiner.
  expect_goals("eval/parser_maps/garden_shed.xml",
               "1 . bring/A the bag/T of/t mulch/t to the potting/T bench/D slot/d 4/d | 2 . "
               "grab/A the pair/T of/t glovs/t and/t move/A them/T to the potting/D bench/d , "
               "slot/D 6/d",
               {"On(mulch_bag, bench_slot_4)", "On(gloves, bench_slot_6)"});
  // A thing and its place tagged as one, the place ambiguous: reported, no holding left.
  const ParseResult bench = expect_one_error(
      "eval/parser_maps/garden_shed.xml",
      "1 . Pick/A up the pair/T of/t gloves/t . | 2 . Place/A the pair/T of/t gloves/t on/t "
      "the/t bench/t .",
      "ambiguous");
  EXPECT_TRUE(bench.goals.empty());
}

TEST(Keywords, WhatSetABTaught) {
  // A name across the tagger's spans and a hyphen.
  expect_goals("eval/parser_maps/restaurant_kitchen.xml", "1 . Open/A the walk/T - in fridge/L .",
               {"Open(walk_in_fridge)"});
  // "take X to the bedroom" with no bedroom: reported, no holding.
  const ParseResult taken = expect_one_error(
      "household_service", "1 . take/A the candy/T to the bedroom", "nothing called 'bedroom'");
  EXPECT_TRUE(taken.goals.empty());
  // ... but "to" and a verb says why.
  expect_goals("cargo_sorting", "1 . Collect/A the green/T sphere/t to make room .",
               {"Holding(object_7)"});
  // "the top layer, first position" with "position" tagged as the verb it also is.
  expect_goals("cargo_sorting",
               "1 . Pick/A up the green/T ball/t and set/A it/T down on the top/D layer/d , first "
               "position/A .",
               {"On(object_7, position_31)"});
  // "- position 3 was freed" under a step is a note.
  expect_goals("cargo_sorting",
               "- Pick/A up the yellow/T cylinder/t . | - Place/A it/T on position/D 3/d . | - "
               "position 3 was freed in step 1",
               {"On(object_8, position_3)"});
  // "open the dishwasher and put the whisk inside".
  expect_goals("household_service",
               "1 . Pick/A up the juice/T . | 2 . open/A the fridge/T and put/A it/T inside",
               {"Open(fridge)", "On(juice, fridge)"});
  // "step 3: same with ..." after a list word's marker.
  expect_goals("household_service",
               "step 1 : grab/A the nut/T , set/A it/T down on the top/D of/d the/d desk/d | "
               "step 2 : same with the candy/T",
               {"On(nut, desk_top)", "On(candy, desk_top)"});
}

TEST(Keywords, WhatSetADTaught) {
  // A bracket after one more word says which: "the yellow one (the block)".
  expect_goals("household_service",
               "1 . fetch/A the yellow/T one ( the block ) and drop/A it/T on position/D 5/d of/d "
               "layer/d 2/d",
               {"On(object_4, position_25)"});
  // "the drawer below (drawer 2 of desk 1)": the name in the bracket.
  expect_goals("eval/parser_maps/open_office.xml",
               "1 . open/A drawer/D 1/d of/d desk/d 1/d | 2 . put/A the usb/T stick/t in the "
               "drawer/D below ( drawer/D 2/d of/d desk/d 1/d )",
               {"Open(desk_1_drawer_1)", "On(usb_stick, desk_1_drawer_2)"});
  // "pick [phone_charger]" with no phone charger is reported.
  expect_one_error("eval/parser_maps/open_office.xml", "1 . pick/A [ phone _ charger ]",
                   "nothing called 'phone charger'");
}

TEST(Keywords, WhatSetAETaught) {
  // "b.. no actually slot 2 of rack B": the correction opens no name.
  expect_goals("eval/parser_maps/hospital_lab.xml",
               "1 . pick/A up the orange/T centrifuge/t tube/t and put/A it/T on slot/D 3/d of/d "
               "rack/d b/d . . no/T actually/t slot/t 2/t of/t rack/t B/t",
               {"On(centrifuge_tube, rack_b_slot_2)"});
  // "the last slot of rack A": the letter stays with the ordinal's place.
  expect_goals("eval/parser_maps/hospital_lab.xml",
               "1 . Pick/A up the purple/T blood/t tube/t from slot/L 2/l of/l rack/l A/l . | 2 . "
               "Put/A it/T in the last slot/D of/d rack/d A .",
               {"On(tube_2, rack_a_slot_6)"});
  // "grab the pipette, it goes on the left tray".
  expect_goals("eval/parser_maps/hospital_lab.xml",
               "1 . grab/A the pipette/T , it/T goes/A on the left/D tray/d",
               {"On(pipette, left_tray)"});
}

TEST(Keywords, WhatSetAFTaught) {
  // "an empty position of layer 2" with several free, the place tagged as where it is.
  expect_one_error("cargo_sorting",
                   "1 . Pick/A up the yellow/T cylinder/t . | 2 . Place/A it/T on an empty "
                   "position of layer/L 2/l .",
                   "position of layer 2");
  // "the milk an put it": a verb before "it" after a misspelt "and" is no noun.
  expect_goals("household_service",
               "1 . grab/A the milk/T an put/A it/T on the top/D of/d the/d counter/d",
               {"On(milk, counter_top)"});
}

TEST(Keywords, WhatSetAGTaught) {
  // "the block sitting on / position 1" with the place tagged as a second thing.
  expect_goals("cargo_sorting",
               "1 . Move/A the block/T sitting on position/T 1/t over to position/D 12/d .",
               {"On(object_1, position_12)"});
  // "-- actually make that position 6 of tray 2".
  expect_goals("cargo_sorting",
               "1 . move/A object/T 5/t to position/D 14/d - - actually make that position/D "
               "15/d",
               {"On(object_5, position_15)"});
}

TEST(Keywords, AThingThatGoesToAPlaceIsPutThere) {
  expect_goals("cargo_sorting", "1 . Then the blue/T block/t goes to position 1 of layer 3",
               {"On(object_10, position_31)"});
  // Only right after the thing: "go to" after other words is going there.
  expect_goals("household_service",
               "1 . Put/A the coke/T on position/D 16/d of/d the/d table/d . | 2 . Both drinks/T "
               "on the table now , go/A to the desk/L",
               {"On(coke, table_position_16)", "Near(desk)"});
}

TEST(Keywords, ABadSpecValueIsAnErrorWithItsLine) {
  const std::string base =
      "ignored: [the]\nrelations: [on]\npronouns: [it]\nplural_pronouns: [them]\n"
      "transient: []\nparticles: []\nstates: []\nsentence_ends: [.]\nsubjects: []\n"
      "suffixes: {}\nirregular: {}\nactions: {pick: [pick]}\n"
      "conditions: {pick: 'Holding(target)'}\n";
  for (const std::string bad :
       {"ordinals: {first: [1]}", "in_hand: [Holding]", "extremes: {top: {a: b}}",
        "elliptic_move: {verb: fly, before: [to]}", "arrow_place: {verb: fly, arrows: [->]}"}) {
    const std::string path = ::testing::TempDir() + "/bad_keywords.yaml";
    std::ofstream(path) << base << bad << "\n";
    try {
      KeywordParser{path};
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad_keywords.yaml:14"), std::string::npos) << e.what();
    }
  }
}

TEST(Keywords, GoldLabelsOfTheGeneratedTestSplitGiveExactlyTheIntendedGoals) {
  const CorpusGenerator generator(data("parser/corpus.yaml"), LLMBT_DATA);
  const Corpus corpus = generator.generate({7, 0, 0, 300});
  int right = 0;
  std::string first_wrong;
  for (const Example& e : corpus.test) {
    const std::string name = e.scene;
    const ParseResult r =
        parser().parse(e.words, e.labels, scene(name).map, scene(name).atl, e.lines);
    if (r.errors.empty() != has_unknown_step(e) && goals_of(r) == intended_goals(e))
      ++right;
    else if (first_wrong.empty()) {
      first_wrong = e.text + "\n  want:";
      for (const auto& g : intended_goals(e)) first_wrong += " " + g;
      first_wrong += "\n  got:";
      for (const auto& g : goals_of(r)) first_wrong += " " + g;
      for (const auto& error : r.errors) first_wrong += "\n  error: " + error;
    }
  }
  EXPECT_EQ(right, static_cast<int>(corpus.test.size())) << first_wrong;
}

}  // namespace
}  // namespace llmbt::parser
