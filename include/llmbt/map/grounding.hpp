#pragma once
// Name grounding: which entities of a semantic map a phrase of the descriptive steps names.
//
//   "object 3"               the id, read with `_` as a space
//   "position 2 of layer 1"  a location's name
//   "the red block"          words of an object's name, color, shape and category
//   "the cup on the table"   the same, narrowed to what rests on or in another phrase's match
//
// The caller gives the words to ignore (determiners, "please", ...): word lists are data.

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::map {

struct GroundingWords {
  std::set<std::string> ignored;    ///< "the", "a", "my", ...
  std::set<std::string> relations;  ///< "on", "in", "from", ...: "X on Y" narrows X to Y
};

/// The ids the phrase names, best match first: an exact id, else an exact name, else the
/// entities whose descriptive words contain every word of the phrase. Empty when nothing fits.
/// Matching ignores case and punctuation.
std::vector<std::string> ground(const SemanticMap& map, std::string_view phrase,
                                const GroundingWords& words);

}  // namespace llmbt::map
