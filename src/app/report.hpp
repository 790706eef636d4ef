#pragma once
// Pieces of the self-contained HTML reports (report.cpp). Private to the command line.

#include <cstdint>
#include <string>
#include <vector>

#include "llmbt/parser/keywords.hpp"

namespace llmbt::app {

// What `llmbt run --report` shows: how the task was given, every update of the tree as a
// picture (the nodes it added marked), what the world did, and the verdict.
struct RunReport {
  std::string scene, request, writer;
  std::vector<std::string> answers, steps, goals;
  std::vector<parser::Keyword> keywords;
  std::string initial_svg, final_svg;
  std::string scene_before_svg, scene_after_svg;  // the map at the start and at the end
  struct Update {
    std::uint64_t tick;
    std::string what, svg;
  };
  std::vector<Update> updates;
  struct Event {
    std::uint64_t tick;
    std::string kind, text;
  };
  std::vector<Event> events;
  std::string verdict, reason, perception;
  std::uint64_t ticks = 0;
  int expansions = 0;
  std::size_t max_nodes = 0;
};
std::string run_report_html(const RunReport& report);

std::string escape_html(const std::string& text);
// A whole page: the title, the shared style sheet, `body`.
std::string html_page(const std::string& title, const std::string& body);
// Graphviz's SVG without its XML prolog, to stand inside HTML.
std::string inline_svg(const std::string& svg);
// The scene before and after a task, side by side (one above the other in a narrow window);
// the pictures are map_svg's.
std::string scene_change_html(const std::string& before_svg, const std::string& after_svg);
// Grouped bars: one group per label, one bar per series, shares 0..1.
std::string bar_chart(const std::vector<std::string>& labels,
                      const std::vector<std::vector<double>>& shares,
                      const std::vector<std::string>& series);

}  // namespace llmbt::app
