#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "llmbt/eval/renderers.hpp"

namespace llmbt::eval {

namespace {

constexpr int kWidths[] = {9, 11, 9, 12, 13};  // of the stage columns

void print_row(std::ostream& out, const std::string& name, const StageCounts& t) {
  out << std::left << std::setw(20) << name.substr(0, 19) << std::right;
  const std::vector<Fraction> columns = t.columns();
  for (std::size_t k = 0; k < columns.size(); ++k)
    out << std::setw(kWidths[k]) << columns[k].text();
  out << std::fixed << std::setprecision(1) << std::setw(12) << t.mean_expansions() << std::setw(11)
      << t.max_nodes() << std::setw(10) << t.mean_ms() << "\n";
}

void print_table(std::ostream& out, const SuiteResult& suite) {
  out << suite.title << "\n";
  out << std::left << std::setw(20) << "case" << std::right;
  for (std::size_t k = 0; k < std::size(kWidths); ++k)
    out << std::setw(kWidths[k]) << StageCounts::kColumns[k];
  out << std::setw(12) << "expansions" << std::setw(11) << "max nodes" << std::setw(10)
      << "ms/run\n";
  for (const CaseResult& c : suite.cases) print_row(out, c.title, count(c));
  const StageCounts all = count(suite);
  print_row(out, "all", all);
  out << StageCounts::kExpectedNote << " The disturbance happened in " << all.disturbed() << " of "
      << all.runs() << " of them.\n";
}

std::string failures(const SuiteResult& suite) {
  std::ostringstream out;
  for (const CaseResult& c : suite.cases)
    for (const RequestRun& r : c.runs) {
      if (!r.update_ok)
        out << "  " << c.id << " #" << r.request + 1 << " \"" << r.text << "\": " << r.stage << ": "
            << r.cause << "\n";
      if (!r.expected_ok)
        out << "  " << c.id << " #" << r.request + 1 << " on the expected goals, "
            << r.expected_disturbance << ": " << r.expected_cause << "\n";
    }
  return out.str();
}

nlohmann::ordered_json run_json(const RequestRun& r) {
  return {{"request", r.request + 1},
          {"text", r.text},
          {"seed", r.seed},
          {"steps", r.steps},
          {"goals", r.goals},
          {"disturbance", r.disturbance},
          {"reasoning", r.reasoning_ok},
          {"parser", r.parser_ok},
          {"update", r.update_ok},
          {"update_on_expected_goals", r.expected_ok},
          {"expected_disturbance", r.expected_disturbance},
          {"expected_cause", r.expected_cause},
          {"expected_disturbed", r.expected_disturbed},
          {"stage", r.stage},
          {"cause", r.cause},
          {"verdict", r.verdict},
          {"expansions", r.expansions},
          {"max_nodes", r.max_nodes},
          {"ticks", r.ticks},
          {"ms", r.ms}};
}

nlohmann::ordered_json fraction_json(const Fraction& f) { return {{"s", f.s}, {"all", f.all}}; }

nlohmann::ordered_json suite_json(const SuiteResult& suite) {
  nlohmann::ordered_json j;
  j["suite"] = suite.suite;
  j["scene"] = suite.scene;
  j["writer"] = suite.writer;
  j["seed"] = suite.seed;
  j["cases"] = nlohmann::ordered_json::array();
  for (const CaseResult& c : suite.cases) {
    const StageCounts t = count(c);
    nlohmann::ordered_json runs = nlohmann::ordered_json::array();
    for (const RequestRun& r : c.runs) runs.push_back(run_json(r));
    j["cases"].push_back({{"id", c.id},
                          {"title", c.title},
                          {"overall", fraction_json(t.overall())},
                          {"reasoning", fraction_json(t.reasoning())},
                          {"parser", fraction_json(t.parser())},
                          {"update", fraction_json(t.update())},
                          {"update_on_expected_goals", fraction_json(t.expected())},
                          {"runs", runs}});
  }
  return j;
}

std::string csv_field(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string to_csv(const std::vector<SuiteResult>& reports) {
  std::ostringstream out;
  out << "suite,case,request,text,seed,reasoning,parser,update,stage,cause,disturbance,"
         "expansions,max_nodes,ticks,ms,update_on_expected_goals,expected_disturbance\n";
  for (const SuiteResult& report : reports)
    for (const CaseResult& c : report.cases)
      for (const RequestRun& r : c.runs)
        out << report.suite << "," << c.id << "," << r.request + 1 << "," << csv_field(r.text)
            << "," << r.seed << "," << r.reasoning_ok << "," << r.parser_ok << "," << r.update_ok
            << "," << r.stage << "," << csv_field(r.cause) << "," << csv_field(r.disturbance) << ","
            << r.expansions << "," << r.max_nodes << "," << r.ticks << "," << r.ms << ","
            << r.expected_ok << "," << csv_field(r.expected_disturbance) << "\n";
  return out.str();
}

std::string to_text(const SuiteResult& suite) {
  std::ostringstream out;
  print_table(out, suite);
  if (const std::string listed = failures(suite); !listed.empty()) out << "failures:\n" << listed;
  out << "\n";
  return out.str();
}

std::string to_json(const std::vector<SuiteResult>& suites) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const auto& s : suites) j.push_back(suite_json(s));
  return (suites.size() == 1 ? j[0] : j)
             .dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
         "\n";
}

}  // namespace llmbt::eval
