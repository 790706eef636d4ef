#pragma once
// Scoring the parser: word-level F1 per label on a labeled corpus, and the share of step lists
// whose goal set comes out exactly right, on the generated test split and on the hand-written
// lists of data/eval/ (never trained on).

#include <map>
#include <string>
#include <vector>

#include "llmbt/atl/atom.hpp"
#include "llmbt/parser/corpus.hpp"

namespace llmbt::parser {

/// One hand-written answer with the goals it means.
struct EvalList {
  std::string id;
  int line = 0;  ///< where it starts in its file
  std::string steps;
  std::vector<atl::Atom> goals;  ///< the conditions that hold after its last step
  bool expect_errors = false;    ///< it names something the map lacks or an unknown action
};

struct EvalSet {
  std::string path;
  std::string scene;  ///< relative to the data directory
  std::vector<EvalList> lists;
};

/// data/eval/parser_*.yaml: `scene:` and `lists:` of {id, steps, goals, errors}. Throws
/// InputError(path, line, reason).
EvalSet read_eval_set(const std::string& path);

/// The goals a generated answer means, from its step records (not from its words): what each
/// step achieves, with what a later step replaces or undoes removed, as the keyword parser
/// defines it for the generator's actions.
std::vector<std::string> intended_goals(const Example& example);
/// Whether the answer has a step a parser must report (an unknown verb or object).
bool has_unknown_step(const Example& example);

struct LabelScore {
  int true_positive = 0, false_positive = 0, false_negative = 0;
  double precision() const;
  double recall() const;
  double f1() const;
};

/// Word-level scores per label other than O, and their micro average under "all".
std::map<std::string, LabelScore> label_scores(const std::vector<std::vector<Label>>& gold,
                                               const std::vector<std::vector<Label>>& predicted);

/// A goal set is right when it holds the same conditions (order aside) and, for a list that
/// expects errors, at least one error was reported; for one that does not, none was.
bool goals_right(const std::vector<std::string>& expected, bool expect_errors,
                 const std::vector<std::string>& got, bool got_errors);

}  // namespace llmbt::parser
