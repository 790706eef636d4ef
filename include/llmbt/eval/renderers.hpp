#pragma once
// A bench's results for people and for programs.

#include <string>
#include <vector>

#include "llmbt/eval/results.hpp"
#include "llmbt/map/extents.hpp"

namespace llmbt::eval {

/// The table of Table II or III, a line per case and one for all, then every failure.
std::string to_text(const SuiteResult& suite);
/// Every run and the tables; one object for one suite, else a list.
std::string to_json(const std::vector<SuiteResult>& suites);
/// One row per run.
std::string to_csv(const std::vector<SuiteResult>& suites);
/// One self-contained page: the tables, a chart of success per case, every failure with its
/// cause and every run's steps, goals and disturbance (with the scene before and after for the
/// first run of each case and every failed one). `rules` complete the maps' extents.
std::string to_html(const std::vector<SuiteResult>& suites, const map::ExtentRules& rules);

}  // namespace llmbt::eval
