#pragma once
// The Parser of the paper (section IV.C) in one call: descriptive steps -> labeled words (the
// token classifier) -> goal conditions (keyword parsing through the map and the ATL).
//
//   llmbt::parser::Parser parser(Tagger::load(data + "/models/parser"),
//                                KeywordParser(data + "/parser/keywords.yaml"));
//   ParseResult r = parser.parse(steps_text, map, library);
//   // r.goals -> update::initial_tree(library, atoms); r.errors -> report, never guess

#include <string_view>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/keywords.hpp"
#include "llmbt/parser/tagger.hpp"

namespace llmbt::parser {

class Parser {
 public:
  Parser(Tagger tagger, KeywordParser keywords)
      : tagger_(std::move(tagger)), keywords_(std::move(keywords)) {}

  ParseResult parse(std::string_view steps, const map::SemanticMap& map,
                    const atl::Library& library) const {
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
