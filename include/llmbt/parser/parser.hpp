#pragma once
// The Parser of the paper (section IV.C) in one call: descriptive steps -> labeled words (the
// token classifier) -> goal conditions (keyword parsing through the map and the ATL).
//
//   llmbt::parser::Parser parser(Tagger::load(data + "/models/parser"),
//                                KeywordParser(data + "/parser/keywords.yaml"));
//   ParseResult r = parser.parse(steps_text, map, library);
//   // r.goals -> update::initial_tree(library, atoms); r.errors -> report, never guess

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/keywords.hpp"
#include "llmbt/parser/tagger.hpp"

namespace llmbt::parser {

/// What the parser reads at most: an answer of a language model is a few KiB; these bound the
/// time of a parse (the tagger reads every line) whatever a server sends.
inline constexpr std::size_t kMostStepBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMostLineBytes = 20'000;
inline constexpr int kMostLines = 5'000;

/// InputError (`source`:line) when `steps` is larger than the bounds above.
void check_steps(std::string_view steps, const std::string& source);

/// The goal conditions of a parse, in the order of the steps.
inline std::vector<atl::Atom> goal_atoms(const ParseResult& result) {
  std::vector<atl::Atom> atoms;
  for (const auto& g : result.goals) atoms.push_back(g.condition);
  return atoms;
}

class Parser {
 public:
  Parser(Tagger tagger, KeywordParser keywords)
      : tagger_(std::move(tagger)), keywords_(std::move(keywords)) {}

  /// `source` names the steps in an InputError about their size.
  ParseResult parse(std::string_view steps, const map::SemanticMap& map,
                    const atl::Library& library, const std::string& source = "steps") const {
    check_steps(steps, source);
    const TaggedText tagged = tagger_.tag(keywords_.steps_text(steps, map));
    return keywords_.parse(tagged.words, tagged.labels, map, library, tagged.lines);
  }

  const Tagger& tagger() const { return tagger_; }
  const KeywordParser& keywords() const { return keywords_; }

 private:
  Tagger tagger_;
  KeywordParser keywords_;
};

}  // namespace llmbt::parser
