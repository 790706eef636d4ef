#pragma once
// The passes of keyword parsing that work on the labeled words alone, before any step is read
// against the world: mending the tagger's labels, cutting spans, gathering steps, and taking
// back the steps an answer corrects. Private to the parser module.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "keyword_spec.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/keywords.hpp"
#include "llmbt/parser/label.hpp"

namespace llmbt::parser {

// The words of an answer with their lines and sentences.
struct LabeledText {
  LabeledText(const std::vector<std::string>& words, const std::vector<int>& lines,
              const KeywordSpec& spec);
  const std::vector<std::string>& words;
  const std::vector<int>& lines;  // may be empty: one line
  std::vector<int> sentences;     // the sentence of each word (a line ends one too)
  std::vector<bool> bracketed;    // whether each word stands inside ( ) or [ ]
  std::vector<bool> heading;      // whether each word is on a heading line ("## ...", "**...**")
  int line_of(std::size_t i) const { return i < lines.size() ? lines[i] : 0; }
  std::string lower(std::size_t i) const;

 private:
  bool names_in_bracket(std::size_t i, const KeywordSpec& spec) const;
};

// One phrase of a step: words [first, end), and what stands in brackets right after it
// ("the block (object 4)": "object 4").
struct StepPhrase {
  std::string text;
  std::size_t first = 0, end = 0;
  std::string apposition;
};

struct StepKeywords {
  std::string verb;
  int line = 0;
  bool inferred = false;  // its action word was found from the spec's verbs
  std::size_t word = 0;   // index of its action word
  std::map<std::string, std::vector<StepPhrase>> spans;  // role (lower case) -> phrases
  bool corrects = false;               // a correction asks for it: never a remark below the list
  std::optional<std::size_t> rewords;  // the action word of the step it is a new copy of
};

// Where a list item's words begin after its marker ("4.", "-", "(b)", "Step 2 —", "**Step
// 3:**") on the line of words [first, end), or `first` when the line has no marker.
std::size_t after_marker(const LabeledText& text, std::size_t first, std::size_t end);

// Words [from, to) of the text in lower case, joined by spaces.
std::string words_between(const LabeledText& text, std::size_t from, std::size_t to);

// The words of a keyword's text (its words are joined by single spaces).
std::size_t word_count(const std::string& text);

// Whether a phrase is, word for word, the name or id of something of the map.
bool is_exact_name(const map::SemanticMap& map, const std::string& phrase);
// Whether `word` stands right before word `i`, determiners and brackets aside ("to the desk").
bool preceded_by(const LabeledText& text, std::size_t i, const KeywordSpec& spec,
                 const std::string& word);
// The phrase with each word of it that `known` lacks read as the one known word nearest to it
// ("yelow cylinder": "yellow cylinder"), where there is exactly one; step_places.cpp.
std::string respelt(const std::string& phrase, const std::set<std::string>& known);

// Every word of the map's ids, names, colors, shapes and categories, lower-cased.
std::set<std::string> map_words(const map::SemanticMap& map);

// The tagger's labels with what the text makes plain mended: a map word before a number is a
// name, not a verb; a name of the map the tagger left untagged on a step's line is a name; an
// action word before a name with no action is the action. `inferred` marks those actions.
std::vector<Label> mend_labels(const LabeledText& text, const std::vector<Label>& labels,
                               const map::SemanticMap& map, const KeywordSpec& spec,
                               std::vector<bool>& inferred);

// One keyword per span of one role or action word, in the order of the text.
std::vector<Keyword> keywords_of(const LabeledText& text, const std::vector<Label>& labels,
                                 const KeywordSpec& spec);

// "shelf 1 of the cooling / rack" tagged as two names of different roles: neighbouring names
// that are together exactly a name of the map are one, in the role of what it names.
std::vector<Keyword> join_split_names(std::vector<Keyword> keywords, const LabeledText& text,
                                      const map::SemanticMap& map);

// "Place the purple box of gloves on the top of the cart" tagged as one destination: a
// destination that names nothing as a whole but an object before a relation word and a place
// after it is two keywords, the step's target and its destination.
std::vector<Keyword> split_object_from_place(std::vector<Keyword> keywords,
                                             const map::SemanticMap& map, const KeywordSpec& spec);

// "3. then back to the nurse station": a clause of only a place after "to", with no verb, is
// a step of the spec's `elliptic_move` verb (an inferred action keyword and a location).
std::vector<Keyword> elliptic_moves(std::vector<Keyword> keywords, const LabeledText& text,
                                    const std::vector<Label>& labels, const map::SemanticMap& map,
                                    const KeywordSpec& spec);

// "yellow cylinder -> position 2 of layer 1", "fetch the mug -> front desk top": a place alone
// after an arrow of the spec is a step of its `arrow_place` verb, on the target before the
// arrow when no action stands there (else on what the step before takes).
std::vector<Keyword> arrow_places(std::vector<Keyword> keywords, const LabeledText& text,
                                  const map::SemanticMap& map, const KeywordSpec& spec);

// Each action keyword opens a step; the spans after it in its sentence fill it.
std::vector<StepKeywords> gather_steps(const std::vector<Keyword>& keywords,
                                       const LabeledText& text, const map::SemanticMap& map,
                                       const KeywordSpec& spec);

// Where the list word of an item named within a few words from `i` stands ("Oops, one fix:
// in step 4, ..."), before any action word; the text's end when none is.
std::size_t item_named_after(const LabeledText& text, std::size_t i, const KeywordSpec& spec);

// The number of a list item named at word `i` ("3." "3)", "Step 3:"), or 0.
int item_number_at(const LabeledText& text, std::size_t i, const KeywordSpec& spec);

// The list number that opens each line (0 for none), by line.
std::map<int, int> item_numbers(const LabeledText& text, const KeywordSpec& spec);

// The number of words of a correction ("Wait -", "Actually,", "Correction:", "scratch that")
// at word `i`, or 0. It opens its sentence and is followed by punctuation or an action word;
// "instead of" is no correction.
std::size_t correction_at(const LabeledText& text, std::size_t i, const KeywordSpec& spec);

// The steps that stand after the answer's corrections ("Wait - ... Instead: ...", "Actually,
// ...", a list begun again at 1, "Correction: step 2 should be ...").
std::vector<StepKeywords> take_back_corrections(std::vector<StepKeywords> steps,
                                                const LabeledText& text, const KeywordSpec& spec);

// "Do the same with the candy": each step whose verb is the last word of a `repeats` phrase
// becomes the step before it on its own target (and at its own place, when it names one).
std::vector<StepKeywords> repeat_steps(std::vector<StepKeywords> steps, const KeywordSpec& spec);

// The words after an action word up to the end of its clause, without particles and ignored
// words: what a step names when the tagger found no name in it.
std::string untagged_object(const LabeledText& text, std::size_t verb, const KeywordSpec& spec);

// List items that open with a capitalised word no spec verb means, followed by something the
// map has ("4. Close the fridge."): one error each.
std::vector<std::string> unknown_imperatives(const LabeledText& text,
                                             const std::vector<Label>& labels,
                                             const map::SemanticMap& map, const KeywordSpec& spec);

}  // namespace llmbt::parser
