#include <iomanip>
#include <sstream>

#include "llmbt/eval/renderers.hpp"
#include "llmbt/reasoning/text_filter.hpp"
#include "llmbt/render/html.hpp"
#include "llmbt/render/map_picture.hpp"

namespace llmbt::eval {
using render::escape_html;

namespace {

// One run, folded: its steps, goals, disturbance and verdict, and the scene before and after
// it when `before_svg` is given.
std::string run_details_html(const CaseResult& c, const RequestRun& r,
                             const std::string* before_svg, const map::ExtentRules& rules) {
  std::ostringstream body;
  body << "<details><summary><span class=\"" << (r.update_ok ? "ok\">✓" : "fail\">✗") << "</span> "
       << escape_html(c.id) << " #" << r.request + 1 << ": " << escape_html(r.text);
  if (!r.update_ok) body << " — <b>" << escape_html(r.stage) << "</b>: " << escape_html(r.cause);
  body << "</summary><pre>steps:\n" << escape_html(reasoning::numbered(r.steps)) << "goals: ";
  for (const auto& g : r.goals) body << escape_html(g) << "; ";
  body << "\ndisturbance: " << escape_html(r.disturbance) << "\nverdict: " << escape_html(r.verdict)
       << " (" << r.ticks << " ticks, " << r.expansions << " expansions)</pre>";
  if (before_svg && r.final_map)
    body << render::scene_change_html(*before_svg, render::map_svg(*r.final_map, rules));
  body << "</details>";
  return body.str();
}

void table_row(std::ostream& body, const std::string& name, const StageCounts& t) {
  body << "<tr><td>" << escape_html(name) << "</td>";
  for (const Fraction& f : t.columns()) body << "<td>" << f.text() << "</td>";
  body << "<td>" << std::fixed << std::setprecision(1) << t.mean_expansions() << "</td><td>"
       << t.max_nodes() << "</td><td>" << t.mean_ms() << "</td></tr>";
}

void table_html(std::ostream& body, const SuiteResult& suite) {
  body << "<h2>" << escape_html(suite.title) << "</h2><table><tr><th>case</th>";
  for (const char* column : StageCounts::kColumns) body << "<th>" << column << "</th>";
  body << "<th>expansions</th><th>max nodes</th><th>ms/run</th></tr>";
  std::vector<std::string> labels;
  std::vector<std::vector<double>> shares;
  for (const CaseResult& c : suite.cases) {
    const StageCounts t = count(c);
    table_row(body, c.title, t);
    labels.push_back(c.title);
    shares.emplace_back();
    for (const Fraction& f : t.columns()) shares.back().push_back(f.share());
  }
  table_row(body, "all", count(suite));
  body << "</table><p class=\"sub\">" << StageCounts::kExpectedNote
       << "</p><p>Success per case:</p>"
       << render::bar_chart(labels, shares,
                            {std::begin(StageCounts::kColumns), std::end(StageCounts::kColumns)});
}

}  // namespace

std::string to_html(const std::vector<SuiteResult>& suites, const map::ExtentRules& rules) {
  std::ostringstream body;
  body << "<h1>llmbt bench</h1><p class=\"sub\">Every request of <code>data/bench/</code> "
          "went through Reasoning, the Parser and BTs Update in simulation with one random "
          "disturbance. A stage is judged only when the one before it succeeded.</p>";
  for (const SuiteResult& suite : suites) {
    table_html(body, suite);
    // A picture pair is some 100 kB: every run's would make a page of megabytes.
    body << "<h3>Runs</h3><p class=\"sub\">The scene before and after is shown for the first "
            "run of each case that reached BTs Update and for every run where it failed.</p>";
    const std::string before = render::map_svg(suite.map, rules);
    for (const CaseResult& c : suite.cases) {
      bool first = true;
      for (const RequestRun& r : c.runs) {
        const bool pictured = r.final_map && (first || !r.update_ok);
        first = first && !r.final_map;
        body << run_details_html(c, r, pictured ? &before : nullptr, rules);
      }
    }
  }
  return render::html_page("llmbt bench", body.str());
}

}  // namespace llmbt::eval
