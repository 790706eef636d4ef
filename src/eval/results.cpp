#include "llmbt/eval/results.hpp"

#include <algorithm>

namespace llmbt::eval {

void StageCounts::add(const RequestRun& run) {
  ++runs_;
  reasoning_ += run.reasoning_ok;
  parser_ += run.parser_ok;
  update_ += run.update_ok;
  expected_ += run.expected_ok;
  disturbed_ += run.expected_disturbed;
  expansions_ += run.expansions;
  ms_ += run.ms;
  max_nodes_ = std::max(max_nodes_, run.max_nodes);
}

std::vector<Fraction> StageCounts::columns() const {
  return {overall(), reasoning(), parser(), update(), expected()};
}

StageCounts count(const CaseResult& c) {
  StageCounts counts;
  for (const RequestRun& run : c.runs) counts.add(run);
  return counts;
}

StageCounts count(const SuiteResult& suite) {
  StageCounts counts;
  for (const CaseResult& c : suite.cases)
    for (const RequestRun& run : c.runs) counts.add(run);
  return counts;
}

}  // namespace llmbt::eval
