// The HTML reports of `llmbt bench --report` and `llmbt run --report`: one self-contained file
// each (inline CSS and SVG, no script, nothing fetched), readable by someone who has not seen
// llmbt before.
#include "report.hpp"

#include <algorithm>
#include <sstream>

#include "svg_text.hpp"

namespace llmbt::app {
namespace {

const char* kStyle = R"(<style>
body { font: 15px/1.45 system-ui, sans-serif; margin: 2em auto; max-width: 1100px; color: #222; padding: 0 1em; }
h1 { font-size: 1.6em; margin-bottom: .2em; } h2 { margin-top: 1.8em; border-bottom: 1px solid #ddd; }
.sub { color: #666; } table { border-collapse: collapse; margin: .6em 0; }
th, td { border: 1px solid #ccc; padding: .25em .6em; text-align: right; }
th:first-child, td:first-child { text-align: left; } th { background: #f3f3f3; }
.ok { color: #1a7f37; font-weight: 600; } .fail { color: #c62828; font-weight: 600; }
.kept { background: #e6f4ea; } .dropped { color: #888; text-decoration: line-through; }
.kw { display: inline-block; border-radius: 3px; padding: 0 .35em; margin: 0 .15em; font-size: .9em; }
.kw-Action { background: #fde2c8; } .kw-Target { background: #d5e8fd; }
.kw-Destination { background: #dff3d8; } .kw-Location { background: #efe0fb; }
.tree { overflow-x: auto; border: 1px solid #eee; padding: .4em; margin: .4em 0 1.2em; }
.tree svg { max-width: 100%; height: auto; }
.timeline { position: relative; height: 46px; border-bottom: 2px solid #888; margin: 1.5em 4em 3.2em 0; }
.mark { position: absolute; bottom: -6px; width: 10px; height: 10px; border-radius: 5px; transform: translateX(-5px); }
.mark span { position: absolute; top: 14px; left: -4px; white-space: nowrap; font-size: .8em; }
.mark.low span { top: 30px; } .m-disturbance span { top: -22px; color: #c62828; }
.m-update { background: #1565c0; } .m-disturbance { background: #c62828; } .m-end { background: #1a7f37; }
.scenes { display: flex; flex-wrap: wrap; gap: 1em; margin: .4em 0 1.2em; }
.scenes figure { flex: 1 1 480px; min-width: 0; margin: 0; border: 1px solid #eee; padding: .4em; }
.scenes figcaption { font-weight: 600; margin-bottom: .3em; }
.scenes svg { display: block; width: 100%; height: auto; }
pre { background: #f7f7f7; padding: .6em; white-space: pre-wrap; }
details { margin: .3em 0; } summary { cursor: pointer; }
</style>)";

}  // namespace

std::string escape_html(const std::string& text) { return picture::xml_escape(text); }

std::string html_page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
         escape_html(title) + "</title>" + kStyle + "</head><body>\n" + body + "\n</body></html>\n";
}

// Strips the XML prolog and DOCTYPE Graphviz puts before <svg>, so it can stand inline.
std::string inline_svg(const std::string& svg) {
  const std::size_t at = svg.find("<svg");
  return at == std::string::npos ? std::string() : svg.substr(at);
}

std::string scene_change_html(const std::string& before_svg, const std::string& after_svg) {
  return "<div class=\"scenes\"><figure data-scene=\"before\"><figcaption>Before</figcaption>" +
         inline_svg(before_svg) +
         "</figure><figure data-scene=\"after\"><figcaption>After</figcaption>" +
         inline_svg(after_svg) + "</figure></div>";
}

std::string bar_chart(const std::vector<std::string>& labels,
                      const std::vector<std::vector<double>>& shares,
                      const std::vector<std::string>& series) {
  static const char* colors[] = {"#1565c0", "#8e24aa", "#ef6c00", "#1a7f37", "#66bb6a"};
  const int bar = 14, gap = 4, group = static_cast<int>(series.size()) * (bar + gap) + 40;
  const int height = 200, left = 40, width = left + group * static_cast<int>(labels.size()) + 20;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
      << height + 70 << "\" role=\"img\" aria-label=\"success per case\">";
  for (int p = 0; p <= 100; p += 25) {
    const int y = 10 + height - height * p / 100;
    svg << "<line x1=\"" << left << "\" x2=\"" << width << "\" y1=\"" << y << "\" y2=\"" << y
        << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y + 4
        << "\" font-size=\"11\" text-anchor=\"end\">" << p << "%</text>";
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int x0 = left + 10 + group * static_cast<int>(i);
    for (std::size_t k = 0; k < series.size(); ++k) {
      const int h = static_cast<int>(height * shares[i][k]);
      svg << "<rect x=\"" << x0 + static_cast<int>(k) * (bar + gap) << "\" y=\"" << 10 + height - h
          << "\" width=\"" << bar << "\" height=\"" << h << "\" fill=\"" << colors[k % 5]
          << "\"><title>" << escape_html(labels[i] + ": " + series[k]) << "</title></rect>";
    }
    svg << "<text x=\"" << x0 << "\" y=\"" << height + 28 << "\" font-size=\"11\">"
        << escape_html(labels[i].substr(0, 16)) << "</text>";
  }
  for (std::size_t k = 0; k < series.size(); ++k)
    svg << "<rect x=\"" << left + 10 + 110 * static_cast<int>(k) << "\" y=\"" << height + 46
        << "\" width=\"12\" height=\"12\" fill=\"" << colors[k % 5] << "\"/><text x=\""
        << left + 26 + 110 * static_cast<int>(k) << "\" y=\"" << height + 57
        << "\" font-size=\"12\">" << escape_html(series[k]) << "</text>";
  svg << "</svg>";
  return svg.str();
}

namespace {

// An answer line is kept when a kept step is in it.
std::string answer_html(const std::string& answer, const std::vector<std::string>& steps) {
  std::istringstream in(answer);
  std::ostringstream out;
  for (std::string line; std::getline(in, line);) {
    const bool kept = std::any_of(steps.begin(), steps.end(), [&](const std::string& s) {
      return !s.empty() && line.find(s) != std::string::npos;
    });
    out << "<div class=\"" << (kept ? "kept" : "dropped") << "\">"
        << (line.empty() ? "&nbsp;" : escape_html(line)) << "</div>";
  }
  return out.str();
}

std::string timeline(const RunReport& r) {
  const double end = static_cast<double>(std::max<std::uint64_t>(r.ticks, 1));
  std::ostringstream out;
  out << "<div class=\"timeline\">";
  int n = 0;  // every other label lower, so that marks a tick apart stay readable
  auto mark = [&](std::uint64_t tick, const char* kind, const std::string& label) {
    out << "<div class=\"mark m-" << kind << (n++ % 2 ? " low" : "")
        << "\" style=\"left:" << 100.0 * tick / end << "%\" title=\""
        << escape_html("tick " + std::to_string(tick) + ": " + label) << "\"><span>"
        << escape_html(label.substr(0, 22)) << "</span></div>";
  };
  for (const auto& e : r.events) mark(e.tick, "disturbance", e.kind);
  for (std::size_t i = 0; i < r.updates.size(); ++i)
    mark(r.updates[i].tick, "update", "update " + std::to_string(i + 1));
  mark(r.ticks, "end", r.verdict);
  out << "</div>";
  return out.str();
}

// How the task was given: the request, the model's answers, the steps, keywords and goals.
std::string task_html(const RunReport& r) {
  std::ostringstream b;
  b << "<h2>The task</h2>";
  if (!r.request.empty()) b << "<p>Request: <b>" << escape_html(r.request) << "</b></p>";
  if (!r.writer.empty()) b << "<p class=\"sub\">Steps by " << escape_html(r.writer) << "</p>";
  for (std::size_t i = 0; i < r.answers.size(); ++i)
    b << "<p>Answer " << i + 1 << " (kept steps in green, the rest struck out):</p>"
      << answer_html(r.answers[i], r.steps);
  if (!r.steps.empty()) {
    b << "<p>Steps:</p><ol>";
    for (const auto& s : r.steps) b << "<li>" << escape_html(s) << "</li>";
    b << "</ol>";
  }
  if (!r.keywords.empty()) {
    b << "<p>Keywords the parser found:</p><p>";
    for (const auto& k : r.keywords)
      b << "<span class=\"kw kw-" << escape_html(k.role) << "\">" << escape_html(k.text)
        << " <small>" << escape_html(k.role) << "</small></span>";
    b << "</p>";
  }
  b << "<p>Goals:</p><ul>";
  for (const auto& g : r.goals) b << "<li><code>" << escape_html(g) << "</code></li>";
  b << "</ul>";
  return b.str();
}

// The timeline of updates and disturbances, and the scene before and after.
std::string happenings_html(const RunReport& r) {
  std::ostringstream b;
  b << "<h2>What happened</h2><p class=\"sub\">Blue: the tree was updated; red: a disturbance; "
       "green: the end.</p>"
    << timeline(r) << "<ul>";
  for (const auto& e : r.events)
    b << "<li>tick " << e.tick << ": <span class=\"fail\">" << escape_html(e.kind) << "</span> "
      << escape_html(e.text) << "</li>";
  b << "</ul>";
  if (!r.scene_before_svg.empty())
    b << "<h2>The scene</h2><p class=\"sub\">The map as the task began and the world at the "
         "end. Dashed outlines are extents llmbt inferred; dotted slots are spots the world made "
         "where something was set down.</p>"
      << scene_change_html(r.scene_before_svg, r.scene_after_svg);
  return b.str();
}

std::string trees_html(const RunReport& r) {
  std::ostringstream b;
  b << "<h2>The tree</h2><p>Initial tree (a Sequence of the goal conditions):</p>"
    << "<div class=\"tree\">" << inline_svg(r.initial_svg) << "</div>";
  for (std::size_t i = 0; i < r.updates.size(); ++i)
    b << "<p>Update " << i + 1 << " at tick " << r.updates[i].tick << ": <code>"
      << escape_html(r.updates[i].what)
      << "</code> (the failed condition and the subtree that expands it are outlined in "
         "blue)</p><div class=\"tree\">"
      << inline_svg(r.updates[i].svg) << "</div>";
  b << "<p>Final tree:</p><div class=\"tree\">" << inline_svg(r.final_svg) << "</div>";
  return b.str();
}

}  // namespace

std::string run_report_html(const RunReport& r) {
  std::ostringstream b;
  const bool ok = r.verdict == "success";
  b << "<h1>llmbt run: " << escape_html(r.scene) << "</h1><p class=\"sub\">The robot's task, "
    << "how its behavior tree grew when a condition failed, and what the world did.</p>";
  b << "<h2>Verdict</h2><p class=\"" << (ok ? "ok" : "fail") << "\">" << escape_html(r.verdict)
    << ": " << escape_html(r.reason) << "</p><p>" << r.ticks << " ticks, " << r.expansions
    << " expansions, at most " << r.max_nodes << " nodes in the tree"
    << (r.perception.empty() ? "" : "; " + escape_html(r.perception)) << ".</p>";
  b << task_html(r) << happenings_html(r) << trees_html(r);
  return html_page("llmbt run: " + r.scene, b.str());
}

}  // namespace llmbt::app
