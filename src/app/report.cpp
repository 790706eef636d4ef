// The HTML reports of `llmbt bench --report` and `llmbt run --report`: one self-contained file
// each (inline CSS and SVG, no script, nothing fetched), readable by someone who has not seen
// llmbt before.
#include "report.hpp"

#include <algorithm>
#include <sstream>

#include "llmbt/render/html.hpp"

namespace llmbt::app {
using namespace render;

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
  for (const auto& e : r.events) mark(e.tick, e.type.c_str(), e.kind);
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

// A physics world's pictures in tick order (the same tick: as given), each captioned with its
// tick; nothing when there are none.
std::string frames_html(const RunReport& r) {
  if (r.frames.empty()) return "";
  std::vector<const RunReport::Frame*> order;
  for (const auto& f : r.frames) order.push_back(&f);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto* a, const auto* b) { return a->tick < b->tick; });
  std::ostringstream b;
  b << "<p>The physics world as it was drawn during the run:</p><div class=\"frames\">";
  for (const auto* f : order) {
    const std::string caption = escape_html("tick " + std::to_string(f->tick) + ": " + f->caption);
    b << "<figure><img src=\"" << png_data_uri(f->png) << "\" alt=\"" << caption
      << "\"><figcaption>" << caption << "</figcaption></figure>";
  }
  b << "</div>";
  return b.str();
}

// The timeline of updates and disturbances, the physics world's pictures, and the scene before
// and after.
std::string happenings_html(const RunReport& r) {
  std::ostringstream b;
  b << "<h2>What happened</h2><p class=\"sub\">Blue: the tree was updated; red: a disturbance; "
       "grey: what the camera made of it; green: the end.</p>"
    << timeline(r) << "<ul>";
  for (const auto& e : r.events)
    b << "<li>tick " << e.tick << ": <span class=\"" << (e.type == "disturbance" ? "fail" : "sub")
      << "\">" << escape_html(e.kind) << "</span> " << escape_html(e.text) << "</li>";
  b << "</ul>" << frames_html(r);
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
