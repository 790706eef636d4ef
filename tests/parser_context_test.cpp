// The whole parser (tagger and keyword parsing) on answers in the shapes chat models give:
// the development lists of tests/data/parser/ (written by the project for issue 14, in the
// shapes the issue names), and names the tagger has never seen.
#include <gtest/gtest.h>

#include <filesystem>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/parser/evaluation.hpp"
#include "llmbt/parser/parser.hpp"

namespace llmbt::parser {
namespace {

namespace fs = std::filesystem;

const Parser& parser() {
  static const Parser p(Tagger::load(std::string(LLMBT_DATA) + "/models/parser"),
                        KeywordParser(std::string(LLMBT_DATA) + "/parser/keywords.yaml"));
  return p;
}

std::vector<std::string> texts(const ParseResult& r) {
  std::vector<std::string> out;
  for (const auto& g : r.goals) out.push_back(g.condition.text());
  return out;
}

TEST(ParserContext, EveryDevelopmentListGivesItsGoals) {
  int lists = 0;
  for (const auto& entry : fs::directory_iterator(std::string(LLMBT_TEST_DATA) + "/parser")) {
    if (!entry.path().filename().string().starts_with("parser_context_")) continue;
    const EvalSet set = read_eval_set(entry.path().string());
    const map::SemanticMap map = map::read_map_file(std::string(LLMBT_DATA) + "/" + set.scene);
    const atl::Library atl = atl::load_library(std::string(LLMBT_DATA) + "/atl/" +
                                               map::to_string(map.robot.kind) + ".yaml");
    for (const EvalList& list : set.lists) {
      ++lists;
      const ParseResult r = parser().parse(list.steps, map, atl);
      std::vector<std::string> want;
      for (const auto& g : list.goals) want.push_back(g.text());
      EXPECT_TRUE(goals_right(want, list.expect_errors, texts(r), !r.errors.empty()))
          << list.id << "\n"
          << list.steps << (r.errors.empty() ? "" : "error: " + r.errors.front());
    }
  }
  EXPECT_GE(lists, 40);
}

}  // namespace
}  // namespace llmbt::parser
