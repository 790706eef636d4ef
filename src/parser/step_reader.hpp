#pragma once
// Reading steps against the world: each step's condition, its phrases grounded in the map as
// the steps so far have left it (what the hand holds, where each object stands), and the
// goals that still hold after it. Private to the parser module.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "keyword_steps.hpp"
#include "llmbt/atl/atl.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/keywords.hpp"

namespace llmbt::parser {

// The words joined by spaces; whether `ids` holds `id`; whether a condition has `role`.
std::string joined(const std::vector<std::string>& words);
bool contains(const std::vector<std::string>& ids, const std::string& id);
bool uses(const atl::Atom& condition, const std::string& role);

// What the steps so far have done: the parser's symbolic copy of the world.
struct StepState {
  map::SemanticMap world;                 // each object where the steps so far left it
  std::optional<std::string> held;        // what the hand holds after them
  std::vector<std::string> last_targets;  // of the last step that named a target
  bool last_unknown = false;              // ... and it named something the map lacks
  std::vector<std::string> mentioned;     // every id the steps named, in order
  std::optional<std::string> last_place;  // the last place a step named
  bool went_since_target = false;         // a step with no target named it, after the last one
  bool last_place_lacking = false;        // the last place a step named is one the map lacks
};

class StepReader {
 public:
  StepReader(const KeywordSpec& spec, const LabeledText& text, const map::SemanticMap& map,
             const atl::Library& library, ParseResult& result);

  // One step: its goals into the result (dropping what it undoes), or the errors or the note
  // that say why it gives none. A step whose verb narrates (an inflection: "once it is holding
  // the ball") and does not work out is no step: its errors are taken back.
  void read(StepKeywords step, const std::string& where);

 private:
  const atl::Atom* condition_for(StepKeywords& step, bool& known) const;
  void drop_sources(std::vector<StepPhrase>& places) const;
  void drop_lone_source(StepKeywords& step, const atl::Atom& condition) const;
  void split_target_place(StepKeywords& step, const atl::Atom& condition) const;
  void place_as_target(StepKeywords& step, const atl::Atom& condition) const;
  void target_as_place(StepKeywords& step, const atl::Atom& condition) const;
  void held_as_target(StepKeywords& step, const atl::Atom& condition) const;
  void further_targets_as_places(StepKeywords& step, const atl::Atom& condition) const;
  bool acts_on_a_thing(const StepKeywords& step) const;
  const atl::Atom* carried_to_a_place(StepKeywords& step) const;
  void places_as_further_targets(StepKeywords& step, const atl::Atom& condition) const;
  bool names_a_source(const StepKeywords& step) const;
  std::string untagged_destination(const StepKeywords& step, const atl::Atom& condition) const;
  std::string untagged_place(const StepKeywords& step, bool any_relation) const;
  void drop_pick_of_failed_place(const StepKeywords& step);
  std::string respelt_verb(const std::string& verb) const;
  bool tells_a_state(const StepKeywords& step) const;
  bool leads_into_list(std::size_t i) const;
  bool opens_line(std::size_t i, bool after_joiners = false) const;
  // The line of the answer's first numbered item ("1." or "2)"), 0 when it has none.
  int first_list_line() const { return item_lines_.empty() ? 0 : item_lines_.front(); }
  bool closes_the_list(const StepKeywords& step) const;
  void find_list_lines();
  bool describes(const std::string& id, const std::string& phrase) const;
  bool read_untagged(StepKeywords& step, const std::string& where);
  void place_pronoun(StepKeywords& step) const;
  void things_that_say_where(StepKeywords& step) const;
  void part_of_place(StepKeywords& step) const;
  void free_spot_in_place(StepKeywords& step) const;
  void free_spot_in(const StepKeywords& step, StepPhrase& p) const;
  bool is_source(const StepPhrase& p) const;
  std::string container_of(const std::string& id, const atl::Atom& condition) const;
  const atl::TypeSpec* target_type(const atl::Atom& condition) const;
  bool fits_target(const std::string& id, const atl::Atom& condition) const;
  std::vector<std::string> candidates(const std::string& phrase, bool respell = true) const;
  std::vector<std::string> ordinal_place(const std::string& phrase) const;
  std::vector<std::string> relative_place(const std::string& phrase) const;
  std::vector<std::string> free_slot_named(const std::string& phrase) const;
  std::vector<std::string> group_named(const std::string& phrase) const;
  bool names_a_group(const StepKeywords& step) const;
  std::vector<std::string> with_the_maps_spot_word(const std::string& phrase) const;
  std::set<std::string> taken_places() const;
  std::optional<map::Vec3> where_now(const std::string& id) const;
  std::vector<std::string> spot_between(const map::Vec3& a, const map::Vec3& b) const;
  std::vector<std::string> spot_beside(const std::string& at, bool free_only = true) const;
  std::vector<std::string> head_things(const std::vector<std::string>& words,
                                       std::size_t relation) const;
  std::vector<std::string> spot_over(const std::string& at, bool up) const;
  std::vector<std::string> things_at(const std::vector<std::string>& words, std::size_t relation,
                                     std::vector<std::string> spots) const;
  std::vector<std::string> named_as_often(const std::vector<std::string>& ids,
                                          const std::string& phrase) const;
  // Which of `ids` the phrase means, by the rules of step_grounding.cpp; `ids` when none decides.
  std::vector<std::string> narrowed(std::vector<std::string> ids, const StepPhrase& phrase,
                                    const StepKeywords& step, const atl::Atom& condition) const;
  // narrowed()'s rules: each gives one id when it decides, anything else when it does not.
  std::vector<std::string> by_apposition(const std::vector<std::string>& ids,
                                         const StepPhrase& phrase) const;
  std::vector<std::string> by_head_word(const std::vector<std::string>& ids,
                                        const StepPhrase& phrase) const;
  std::vector<std::string> by_where_it_stands(const std::vector<std::string>& ids,
                                              const StepPhrase& phrase,
                                              const atl::Atom& condition) const;
  std::vector<std::string> by_other_place(const StepPhrase& phrase, const StepKeywords& step,
                                          const atl::Atom& condition) const;
  std::vector<std::string> by_earlier_mention(const std::vector<std::string>& ids,
                                              const StepPhrase& phrase, const StepKeywords& step,
                                              const atl::Atom& condition) const;
  std::vector<std::string> ground(const StepPhrase& phrase, bool target, const StepKeywords& step,
                                  const atl::Atom& condition, const std::string& where);
  bool ground_targets(const StepKeywords& step, const atl::Atom& condition,
                      const std::string& where, std::vector<std::string>& targets);
  void read_condition(const StepKeywords& step, const atl::Atom& condition,
                      const std::string& where);
  void add_goal(Goal goal, const std::string& where);
  void follow(const Goal& goal);
  std::string trimmed(std::string phrase) const;
  std::string describe(const std::string& id) const;

  const KeywordSpec& spec_;
  const LabeledText& text_;
  const map::SemanticMap& map_;
  const atl::Library& library_;
  const std::vector<std::string> never_;  // predicates no action achieves
  const std::set<std::string> known_;     // the map's words, for reading misspelt names
  std::vector<int> item_lines_;           // lines opening a list item, in order
  std::set<int> blank_lines_;             // lines without a word, before the last worded one
  ParseResult& result_;
  StepState state_;
};

}  // namespace llmbt::parser
