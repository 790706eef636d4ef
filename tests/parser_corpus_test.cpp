// The labeled corpus: determinism, well-formed labels, held-out phrasings, vocabulary from the
// scene maps, CoNLL round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/parser/corpus.hpp"
#include "llmbt/parser/wordpiece.hpp"

namespace llmbt::parser {
namespace {

const std::string kData = LLMBT_DATA;

const CorpusGenerator& generator() {
  static const CorpusGenerator g(kData + "/parser/corpus.yaml", kData);
  return g;
}

const Corpus& corpus() {
  static const Corpus c = generator().generate({7, 400, 100, 100});
  return c;
}

std::vector<const Example*> all_examples() {
  std::vector<const Example*> out;
  for (const auto* split : {&corpus().train, &corpus().dev, &corpus().test})
    for (const auto& e : *split) out.push_back(&e);
  return out;
}

TEST(ParserCorpus, SizesAndSameSeedSameCorpus) {
  EXPECT_EQ(corpus().train.size(), 400u);
  EXPECT_EQ(corpus().dev.size(), 100u);
  EXPECT_EQ(corpus().test.size(), 100u);
  const Corpus again = generator().generate({7, 400, 100, 100});
  EXPECT_EQ(write_conll(again.train), write_conll(corpus().train));
  EXPECT_EQ(write_conll(again.test), write_conll(corpus().test));
  const Corpus other = generator().generate({8, 400, 100, 100});
  EXPECT_NE(write_conll(other.train), write_conll(corpus().train));
}

TEST(ParserCorpus, EveryExampleHasStepsAndOneLabelPerWord) {
  std::set<std::string> scenes;
  for (const auto* e : all_examples()) {
    ASSERT_EQ(e->words.size(), e->labels.size());
    ASSERT_FALSE(e->steps.empty());
    EXPECT_EQ(std::count(e->labels.begin(), e->labels.end(), Label::BAction),
              static_cast<long>(e->steps.size()))
        << e->text;
    scenes.insert(e->scene);
  }
  EXPECT_EQ(scenes, (std::set<std::string>{"cargo_sorting", "household_service"}));
}

TEST(ParserCorpus, InsideLabelsFollowTheirOwnRole) {
  for (const auto* e : all_examples()) {
    for (std::size_t i = 0; i < e->labels.size(); ++i) {
      const std::string label = to_string(e->labels[i]);
      if (label.rfind("I-", 0) != 0) continue;
      ASSERT_GT(i, 0u) << e->text;
      const std::string before = to_string(e->labels[i - 1]);
      ASSERT_TRUE(before == "B-" + label.substr(2) || before == label)
          << e->words[i] << " " << label << " after " << before << " in\n"
          << e->text;
    }
  }
}

TEST(ParserCorpus, StepsGroundToMapIds) {
  std::map<std::string, map::SemanticMap> maps;
  for (const char* scene : {"cargo_sorting", "household_service"})
    maps[scene] = map::read_map_file(kData + "/scenes/" + scene + ".xml");
  std::set<std::string> actions;
  int pronouns = 0;
  for (const auto* e : all_examples()) {
    const auto& m = maps.at(e->scene);
    for (const auto& step : e->steps) {
      actions.insert(step.action);
      pronouns += step.target_is_pronoun;
      for (const auto& id : {step.target, step.destination, step.location})
        if (id) {
          EXPECT_TRUE(m.contains_id(*id)) << *id;
        }
      const bool object_action = step.action == "pick" || step.action == "place";
      EXPECT_TRUE(!object_action || (step.target && m.find_object(*step.target))) << e->text;
      EXPECT_TRUE(step.action != "place" || step.destination) << e->text;
      EXPECT_TRUE(step.action != "move_to" || step.location) << e->text;
    }
  }
  EXPECT_EQ(actions, (std::set<std::string>{"move_to", "open", "pick", "place", "unknown"}));
  EXPECT_GT(pronouns, 0);
}

TEST(ParserCorpus, HeldOutPhrasingsNeverInTrain) {
  const auto templates = generator().held_out_templates();
  const auto markers = generator().held_out_markers();
  ASSERT_FALSE(templates.empty());
  ASSERT_FALSE(markers.empty());
  const std::set<std::string> held(templates.begin(), templates.end());
  auto count_held = [&](const std::vector<Example>& split) {
    int n = 0;
    for (const auto& e : split)
      for (const auto& s : e.steps) n += held.count(s.template_id);
    return n;
  };
  EXPECT_EQ(count_held(corpus().train), 0);
  EXPECT_GT(count_held(corpus().dev), 0);
  EXPECT_GT(count_held(corpus().test), 0);
  // The held-out marker "({n})" shows as a line opening with "(" and a number.
  auto marker_lines = [](const std::vector<Example>& split) {
    int n = 0;
    for (const auto& e : split)
      n += e.text.find("\n(1)") != std::string::npos || e.text.rfind("(1)", 0) == 0;
    return n;
  };
  EXPECT_EQ(markers, (std::vector<std::string>{"({n})"}));
  EXPECT_EQ(marker_lines(corpus().train), 0);
  EXPECT_GT(marker_lines(corpus().dev) + marker_lines(corpus().test), 0);
}

// Every word of a target/destination/location span comes from the scene maps (names, colors,
// shapes, categories, ids), is a pronoun of the spec, or names one of the spec's objects that
// no scene has.
TEST(ParserCorpus, SpanWordsComeFromTheScenes) {
  std::set<std::string> scene_words{"it", "them", "on"};  // "the ball on position 2"
  for (const char* w : {"stapler", "teddy", "bear", "yellow", "mug", "scissors", "apple", "remote",
                        "control", "wooden", "spoon", "laptop", "glass", "vase"})
    scene_words.insert(w);
  for (const char* scene : {"cargo_sorting", "household_service"}) {
    const auto m = map::read_map_file(kData + "/scenes/" + scene + ".xml");
    auto add = [&](std::string text) {
      std::replace(text.begin(), text.end(), '_', ' ');
      for (const auto& w : basic_tokenize(text)) scene_words.insert(w);
    };
    for (const auto& o : m.objects) {
      for (const auto& t : {o.id, o.name, o.color, o.shape, o.category.value_or("")}) add(t);
    }
    for (const auto& l : m.locations) {
      add(l.id);
      add(l.name);
    }
  }
  std::set<std::string> seen;
  for (const auto* e : all_examples()) {
    for (std::size_t i = 0; i < e->words.size(); ++i) {
      if (e->labels[i] == Label::O || e->labels[i] == Label::BAction) continue;
      const std::string word = basic_tokenize(e->words[i]).at(0);
      EXPECT_TRUE(scene_words.count(word)) << word << " in\n" << e->text;
      seen.insert(word);
    }
  }
  // Multi-word names, colors, shapes and ids all occur.
  for (const char* w : {"red", "cube", "layer", "position", "fridge", "object", "of"})
    EXPECT_TRUE(seen.count(w)) << w;
}

TEST(ParserCorpus, ConllRoundTrip) {
  const std::string text = write_conll(corpus().dev);
  const auto back = read_conll(text, "dev.conll");
  ASSERT_EQ(back.size(), corpus().dev.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].words, corpus().dev[i].words);
    EXPECT_EQ(back[i].labels, corpus().dev[i].labels);
  }
  EXPECT_EQ(write_conll(back), text);
}

TEST(ParserCorpus, BadConllNamesTheLine) {
  try {
    read_conll("pick\tB-Action\nthe\tO\n\nblock\tB-Thing\n", "x.conll");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
  }
  EXPECT_THROW(read_conll("pick B-Action\n", "x.conll"), InputError);
}

TEST(ParserCorpus, BadSpecIsAnInputError) {
  EXPECT_THROW(CorpusGenerator("/nonexistent/corpus.yaml", kData), InputError);
}

}  // namespace
}  // namespace llmbt::parser
