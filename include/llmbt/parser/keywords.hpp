#pragma once
// Keyword parsing (paper, Fig. 5): labeled words of descriptive steps -> goal conditions.
//
//   words + labels   "1. Pick up the red ball ."  O B-Action O O B-Target I-Target O
//   keywords         spans of one role: Action "Pick", Target "red ball"
//   steps            each Action word opens a step; Target/Destination/Location spans fill it;
//                    a pronoun target ("it") is the last target named
//   grounding        every span -> one semantic-map id (map::ground); none or several: an error
//   conditions       the step's lemma -> its condition (keywords.yaml), checked against the ATL
//   goals            the conditions that still hold after the last step, in order: a later
//                    step's achieving action deletes (ATL `del`) what it undoes (Holding(x) after
//                    On(x, d)), a later condition on the same object replaces an earlier one,
//                    and transient ones (Near) last only until the next step
//
// Works on any labels: the tagger's (parser.hpp) or a corpus's gold ones.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/grounding.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/label.hpp"

namespace llmbt::parser {

struct KeywordSpec;  ///< data/parser/keywords.yaml, read by load_keyword_spec

struct Keyword {
  std::string text;
  std::string role;       ///< "Action", "Target", "Destination", "Location"
  int line = 0;           ///< 1-based line of the text; 0 when the words came without lines
  std::size_t word = 0;   ///< index of its first word
  bool inferred = false;  ///< an action word the tagger missed, found from the spec's verbs
};

struct Goal {
  atl::Atom condition;
  std::optional<std::string> target, destination, location;  ///< map ids by role
};

struct ParseResult {
  std::vector<Goal> goals;
  std::vector<Keyword> keywords;
  std::vector<std::string> errors;  ///< a step that names what the map lacks, an unknown action
  std::vector<std::string> notes;   ///< steps passed over: "go to" to a robot that cannot drive
};

class KeywordParser {
 public:
  /// Throws InputError for a bad spec file.
  explicit KeywordParser(const std::string& spec_path);
  ~KeywordParser();
  KeywordParser(KeywordParser&&) noexcept;
  KeywordParser& operator=(KeywordParser&&) noexcept;

  /// `labels` has one label per word; `lines` (optional) the 1-based line of each word: a
  /// step then ends at its line's end. A name with no action before it on its line belongs to
  /// an explanation ("the cup is on the table"), not to a step, and is passed over.
  ParseResult parse(const std::vector<std::string>& words, const std::vector<Label>& labels,
                    const map::SemanticMap& map, const atl::Library& library,
                    const std::vector<int>& lines = {}) const;

  /// The answer as the tagger should read it: a reasoning model's `<think>` blocks and a
  /// paragraph opened by a reasoning label ("Reasoning:") blanked (lines keep their numbers), a
  /// JSON list of steps (`["...", ...]`, `{"steps": [...]}`) one numbered line per step; a
  /// map id written as is ("screwdriver_red") read with spaces, as the map's names are.
  std::string steps_text(std::string_view answer, const map::SemanticMap& map) const;

  /// Whether a word (any case, any inflection: "grabbing") is an action word of the spec; the
  /// text filter uses it to find steps in prose.
  bool means_an_action(const std::string& word) const;
  /// The spec's ignored and relation words, for grounding phrases outside a parse.
  const map::GroundingWords& grounding_words() const;

 private:
  std::unique_ptr<KeywordSpec> spec_;
};

}  // namespace llmbt::parser
