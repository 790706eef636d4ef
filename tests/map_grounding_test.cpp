// Name grounding on the shipped scenes: ids, names, descriptive words, "X on Y".
#include <gtest/gtest.h>

#include "llmbt/map/grounding.hpp"
#include "llmbt/map/map_xml.hpp"

namespace llmbt::map {
namespace {

using Ids = std::vector<std::string>;

const GroundingWords kWords{{"the", "a", "an", "my"}, {"on", "in", "from", "of"}};

SemanticMap scene(const std::string& name) {
  return read_map_file(std::string(LLMBT_DATA) + "/scenes/" + name + ".xml");
}

TEST(MapGrounding, ByIdAndByName) {
  const SemanticMap cargo = scene("cargo_sorting");
  EXPECT_EQ(ground(cargo, "object 3", kWords), Ids{"object_3"});
  EXPECT_EQ(ground(cargo, "Object_3", kWords), Ids{"object_3"});
  EXPECT_EQ(ground(cargo, "position 12", kWords), Ids{"position_12"});
  // A name that holds a relation word is still matched whole.
  EXPECT_EQ(ground(cargo, "position 2 of layer 1", kWords), Ids{"position_12"});
  EXPECT_EQ(ground(cargo, "layer 2", kWords), Ids{"layer_2"});
  EXPECT_EQ(ground(cargo, "the shelf.", kWords), Ids{"shelf"});
}

TEST(MapGrounding, ByDescriptiveWords) {
  const SemanticMap cargo = scene("cargo_sorting");
  const Ids red = ground(cargo, "the red ball", kWords);
  ASSERT_EQ(red.size(), 1u);
  EXPECT_EQ(cargo.find_object(red[0])->color, "red");
  EXPECT_EQ(cargo.find_object(red[0])->shape, "sphere");  // the ball's shape word is its name
  const Ids blue = ground(cargo, "blue objects", kWords);
  EXPECT_TRUE(blue.empty());  // "objects" is no descriptive word: no guess
  const Ids cargo_blue = ground(cargo, "blue cargo", kWords);
  EXPECT_GE(cargo_blue.size(), 2u);
  for (const auto& id : cargo_blue) EXPECT_EQ(cargo.find_object(id)->color, "blue");
}

TEST(MapGrounding, ANumberNumbersTheWordBeforeIt) {
  const SemanticMap cargo = scene("cargo_sorting");
  // The words in another order, each number with its word: still position 3 of layer 2.
  EXPECT_EQ(ground(cargo, "layer 2 position 3", kWords), Ids{"position_23"});
  // The same words and numbers, paired otherwise: there is no layer 4.
  EXPECT_TRUE(ground(cargo, "position 2 of layer 4", kWords).empty());
  EXPECT_TRUE(ground(cargo, "layer 4 position 2", kWords).empty());
}

TEST(MapGrounding, NarrowsByWhatSomethingRestsOnOrIn) {
  const SemanticMap house = scene("household_service");
  EXPECT_EQ(ground(house, "the milk", kWords), Ids{"milk"});
  EXPECT_EQ(ground(house, "the juice in the fridge", kWords), Ids{"juice"});
  EXPECT_TRUE(ground(house, "the milk in the fridge", kWords).empty());
  const SemanticMap cargo = scene("cargo_sorting");
  const Ids on_layer = ground(cargo, "the block on layer 1", kWords);
  ASSERT_FALSE(on_layer.empty());
  for (const auto& id : on_layer) {
    const auto* o = cargo.find_object(id);
    ASSERT_TRUE(o->on);
    EXPECT_EQ(cargo.find_location(*o->on)->parent, "layer_1");
  }
}

TEST(MapGrounding, MultiWordNamesAreWholeNames) {
  const SemanticMap house = scene("household_service");
  EXPECT_EQ(ground(house, "the potato chips", kWords), std::vector<std::string>{"potato_chips"});
  EXPECT_EQ(ground(house, "the box of cookies", kWords), std::vector<std::string>{"cookie_box"});
  EXPECT_EQ(ground(house, "the box", kWords), std::vector<std::string>{"box"});
}

TEST(MapGrounding, NothingForWhatTheMapDoesNotHave) {
  const SemanticMap house = scene("household_service");
  EXPECT_TRUE(ground(house, "the pizza", kWords).empty());
  EXPECT_TRUE(ground(house, "", kWords).empty());
  EXPECT_TRUE(ground(house, "the", kWords).empty());
}

}  // namespace
}  // namespace llmbt::map
