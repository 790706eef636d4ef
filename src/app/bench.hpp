#pragma once
// `llmbt bench`: its cases (data/bench/*.yaml), the result of each run, and the HTML report.
// Private to the command line.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "commands.hpp"
#include "llmbt/atl/atl.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/keywords.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"

namespace llmbt::app {

struct BenchRequest {
  std::string text;
  std::vector<std::set<std::string>> goal_sets;  // each acceptable; atoms as text
  std::vector<atl::Atom> first_goals;            // the first set, in the file's order
  int line = 0;
};

struct BenchCase {
  std::string id, title;
  std::vector<world::DisturbanceKind> kinds;  // the disturbances a run may draw
  std::vector<BenchRequest> requests;
};

struct BenchSuite {
  std::string name;  // the file's stem: "cargo"
  map::SemanticMap map;
  std::vector<BenchCase> cases;
};

// Throws InputError(path, line, reason): unknown scene, kind, predicate or id.
BenchSuite load_bench_suite(const std::string& path);

// One request through the pipeline. A stage is judged only when the one before succeeded.
struct BenchRun {
  int request = 0;  // index in its case
  std::string text;
  std::uint64_t seed = 0;
  std::vector<std::string> answers, steps, goals;
  std::vector<parser::Keyword> keywords;
  std::string disturbance;
  bool reasoning_ok = false, parser_ok = false, update_ok = false;
  // BTs Update on the request's expected goals, whatever Reasoning and the Parser did: the
  // paper's count of solvable runs.
  bool expected_ok = false;
  bool expected_disturbed = false;  // its disturbance happened
  std::string expected_cause, expected_disturbance;
  std::string stage;  // where it ended: reasoning, parser, update
  std::string cause;  // why it failed there; empty on success
  std::string verdict;
  int expansions = 0;
  std::size_t max_nodes = 0;
  std::uint64_t ticks = 0;
  double ms = 0;
  std::optional<map::SemanticMap> final_map;  // the world after BTs Update, when it ran
};

struct BenchCaseResult {
  std::string id, title;
  std::vector<BenchRun> runs;
};

struct BenchReport {
  std::string suite, scene, writer, title;
  map::SemanticMap map;  // the scene every run starts from
  std::uint64_t seed = 0;
  std::vector<BenchCaseResult> cases;
};

struct BenchContext {
  const atl::Library& library;
  const parser::Parser& parser;
  const world::SimulatorConfig& rules;
  const ReasoningArgs& reasoning;
};

// One self-contained HTML page (no network): the tables, a chart of success per case, every
// failure with its cause and every run's steps, goals and disturbance.
std::string bench_report_html(const std::vector<BenchReport>& reports);

}  // namespace llmbt::app
