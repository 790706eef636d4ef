#pragma once
// The keyword spec (data/parser/keywords.yaml) and the word tests every pass of keyword
// parsing shares. Private to the parser module.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/grounding.hpp"

namespace llmbt::parser {

struct KeywordSpec {
  map::GroundingWords words;
  std::set<std::string> pronouns;         // the last target named
  std::set<std::string> plural_pronouns;  // the targets of the last step that named any
  std::vector<std::pair<std::string, std::vector<std::string>>> actions;  // lemma -> verbs
  std::map<std::string, atl::Atom> conditions;  // lemma -> condition over role names
  std::set<std::string> transient;              // predicates that last until the next step
  std::set<std::string> optional;  // predicates a robot whose ATL lacks them passes over
  std::string in_hand;             // the predicate that says the target is in the hand
  std::vector<std::pair<std::string, std::string>> suffixes;  // "ing" -> "": placing -> place
  std::map<std::string, std::string> irregular;               // "took" -> "take"
  std::map<std::string, std::string> abbreviations;           // "pos" -> "position"
  std::map<std::string, std::string> number_words;            // "one" -> "1"
  std::vector<std::string> participles;                       // "ed": "needed" opens a note
  std::set<std::string> particles;                            // "up" of "pick up"
  std::set<std::string> articles;       // "the": a word after one is a noun ("the coldest setting")
  std::set<std::string> sentence_ends;  // ".", "!", "?"
  std::set<std::string> cell_ends;      // "|": ends a name, not a step
  std::set<std::string> step_joiners;   // "and", ",": a second step of a sentence may follow
  std::set<std::string> clause_joiners;   // ";", "&", "then": a clause after one is a step
  std::set<std::string> never_verbs;      // "to", "so": a clause opened by one is no step
  std::set<std::string> place_pronouns;   // "there": the last place named
  std::set<std::string> spot_words;       // "slot" of "the empty slot between A and B"
  std::vector<std::string> beside;        // "next to": "the free spot next to X"
  std::vector<std::string> above, below;  // "above", "under": the spot over / under X's
  std::set<std::string> spot_adverbs;     // "right" of "the spot right above X"
  std::set<std::string> where_words;      // "where" of "set it down where the red block was"
  std::set<std::string> free_words;       // "empty" of "put it on the empty hook"
  std::string arrow_verb;                 // "put": the verb of "the cup -> the desk"
  std::vector<std::string> arrows;        // "->"
  std::string elliptic_verb;              // "go": the verb of "then back to the kitchen"
  std::set<std::string> elliptic_before;  // "to": what opens such a clause
  std::set<std::string> states;           // "is", "are": a verb of state, never an action
  std::set<std::string> subordinators;    // "until": what follows in its sentence asks nothing
  std::vector<std::string> others;        // "as well": a step on another thing than before
  std::set<std::string> modals;           // "can" of "so the arm can grab ...": it asks
  std::set<std::string> complements;
  std::set<std::string> saying_verbs;  // "tell": what follows is said, not a state told      //
                                       // "that" of "tell the user that ...": what is said
  std::set<std::string> not_corrections_before;  // "of" of "instead of": no correction
  std::set<std::string> subjects;        // "it", "there": a word after one narrates ("it sits")
  std::vector<std::string> politeness;   // "please", "for me": part of no name
  std::vector<std::string> corrections;  // "wait", "actually": takes back a step
  std::set<std::string> clause_marks;    // "-", ",": a correction may open the clause after one
  std::set<std::string> rewordings;      // "make that": a correction naming only a new phrase
  std::vector<std::string> repeats;      // "do the same": the step before, on a new thing
  std::set<std::string> sources;         // "from": "X from Y" says where X is, not where it goes
  std::set<std::string> list_words;      // "step" of "Step 3:", a list item's number
  std::vector<std::string> question_markers;  // "QUESTION:": the answer asks, it gives no steps
  std::vector<std::string> reasoning_labels;  // "reasoning": "Reasoning: ..." is no answer
  std::map<std::string, int> ordinals;        // "second" -> 2, "last" -> -1
  std::map<std::string, bool> extremes;       // "top" -> true (highest), "bottom" -> false
  std::map<std::string, int> group_words;     // "both" -> 2, "all" -> 0 (any number)
  std::vector<std::pair<std::string, std::string>> plural_endings;  // "ies" -> "y"
};

// Throws InputError(path, line, reason) for a bad spec.
KeywordSpec read_spec(const std::string& path);

// The word, then what it may be an inflection of: "places" -> place, "took" -> take.
std::vector<std::string> verb_forms(const std::string& word, const KeywordSpec& spec);
// Whether one of the forms is among the verbs of a lemma.
bool any_form_in(const std::vector<std::string>& forms, const std::vector<std::string>& verbs);
// Whether a word (any case, any inflection) is one of the spec's action words.
bool is_action_word(const std::string& word, const KeywordSpec& spec);
// Whether the word is a verb of the spec as written, not only an inflection of one.
bool is_listed_verb(const std::string& word, const KeywordSpec& spec);
// Whether a form of `verb` is one of a lemma whose condition has `role` ("destination": it
// puts things somewhere; "target": it acts on a thing).
bool verb_uses(const std::string& verb, const std::string& role, const KeywordSpec& spec);
// "it" or "them" (lower case).
bool is_pronoun(const std::string& word, const KeywordSpec& spec);

// A word with a letter or digit in it (not punctuation or a list marker's symbol).
bool has_alnum(const std::string& w);
bool starts_with_letter(const std::string& w);
bool is_number(const std::string& w);
// The first word of a phrase, lower-cased.
std::string first_word(const std::string& phrase);

}  // namespace llmbt::parser
