#pragma once
// Pieces of the self-contained HTML reports (report.cpp). Private to the command line.

#include <cstdint>
#include <string>
#include <vector>

#include "llmbt/parser/keywords.hpp"

namespace llmbt::app {

// What `llmbt run --report` shows: how the task was given, every update of the tree as a
// picture (the nodes it added marked), what the world did (in a physics world, as rendered
// pictures too), and the verdict.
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
    std::string type;  ///< world::WorldEvent::type(): "disturbance" or "perception"
  };
  std::vector<Event> events;
  struct Frame {
    std::uint64_t tick;
    std::string caption;
    std::string png;  ///< PNG bytes
  };
  /// A physics world's rendered pictures: at each action's start and finish and each
  /// disturbance. Shown in tick order; none in the other worlds.
  std::vector<Frame> frames;
  std::string verdict, reason, perception;
  std::uint64_t ticks = 0;
  int expansions = 0;
  std::size_t max_nodes = 0;
};
std::string run_report_html(const RunReport& report);

}  // namespace llmbt::app
