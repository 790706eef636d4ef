#pragma once
// What a bench run of a request gives, and the paper's counting rule over many of them.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/keywords.hpp"

namespace llmbt::eval {

/// One request through the pipeline. A stage is judged only when the one before succeeded.
struct RequestRun {
  int request = 0;  ///< index in its case
  std::string text;
  std::uint64_t seed = 0;
  std::vector<std::string> answers, steps, goals;
  std::vector<parser::Keyword> keywords;
  std::string disturbance;
  bool reasoning_ok = false, parser_ok = false, update_ok = false;
  /// BTs Update on the request's expected goals, whatever Reasoning and the Parser did: the
  /// paper's count of solvable runs.
  bool expected_ok = false;
  bool expected_disturbed = false;  ///< its disturbance happened
  std::string expected_cause, expected_disturbance;
  std::string stage;  ///< where it ended: reasoning, parser, update
  std::string cause;  ///< why it failed there; empty on success
  std::string verdict;
  int expansions = 0;
  std::size_t max_nodes = 0;
  std::uint64_t ticks = 0;
  double ms = 0;
  std::optional<map::SemanticMap> final_map;  ///< the world after BTs Update, when it ran
};

struct CaseResult {
  std::string id, title;
  std::vector<RequestRun> runs;
};

struct SuiteResult {
  std::string suite, scene, writer, title;
  map::SemanticMap map;  ///< the scene every run starts from
  std::uint64_t seed = 0;
  std::vector<CaseResult> cases;
};

/// S of ALL.
struct Fraction {
  int s = 0, all = 0;
  double share() const { return all ? static_cast<double>(s) / all : 0.0; }
  std::string text() const { return std::to_string(s) + "/" + std::to_string(all); }
};

/// The paper's counting rule, written once: a stage's ALL is the previous stage's S (Reasoning's
/// ALL is every run), Overall is BTs Update's S of every run, and BTs Update* counts the runs on
/// the expected goals.
class StageCounts {
 public:
  static constexpr const char* kColumns[] = {"Overall", "Reasoning", "Parser", "BTs Update",
                                             "BTs Update*"};
  /// What the starred column counts, for a table's foot.
  static constexpr const char* kExpectedNote =
      "* BTs Update on the expected goals of every request, each with its own random "
      "disturbance: the paper's solvable runs, whatever Reasoning and the Parser did.";
  void add(const RequestRun& run);
  int runs() const { return runs_; }
  Fraction overall() const { return {update_, runs_}; }
  Fraction reasoning() const { return {reasoning_, runs_}; }
  Fraction parser() const { return {parser_, reasoning_}; }
  Fraction update() const { return {update_, parser_}; }
  Fraction expected() const { return {expected_, runs_}; }
  /// The five fractions in the order of kColumns.
  std::vector<Fraction> columns() const;
  int disturbed() const { return disturbed_; }  ///< runs on the expected goals disturbed
  double mean_expansions() const { return expansions_ / std::max(runs_, 1); }
  double mean_ms() const { return ms_ / std::max(runs_, 1); }
  std::size_t max_nodes() const { return max_nodes_; }

 private:
  int runs_ = 0, reasoning_ = 0, parser_ = 0, update_ = 0, expected_ = 0, disturbed_ = 0;
  double expansions_ = 0, ms_ = 0;
  std::size_t max_nodes_ = 0;
};

/// The counts of one case, and of every run of a suite.
StageCounts count(const CaseResult& c);
StageCounts count(const SuiteResult& suite);

}  // namespace llmbt::eval
