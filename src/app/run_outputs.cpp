#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "llmbt/bt/render.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/percentile.hpp"
#include "llmbt/render/graphviz.hpp"
#include "llmbt/render/map_picture.hpp"
#include "run.hpp"

namespace llmbt::app {
namespace fs = std::filesystem;

namespace {

nlohmann::ordered_json perception_json(const perception::LoopStats& stats) {
  const double median = percentile(stats.recognition_ms, 0.5);
  return {{"frames", stats.frames},
          {"median_ms", std::round(median * 100) / 100},
          {"objects_last_frame", stats.last_objects}};
}

void print_json(const RunArgs& args, const update::Result& result, const Worlds& worlds) {
  nlohmann::ordered_json j;
  j["status"] = update::to_string(result.verdict);
  j["reason"] = result.reason;
  j["ticks"] = result.ticks;
  j["expansions"] = result.expansions;
  j["max_nodes"] = result.max_nodes;
  j["trace"] = args.out.empty()
                   ? nlohmann::ordered_json(nullptr)
                   : nlohmann::ordered_json((fs::path(args.out) / "trace.jsonl").string());
  j["disturbances"] = nlohmann::ordered_json::array();
  for (const auto& d : worlds.disturbances) j["disturbances"].push_back(world::to_string(d));
  j["not_applied"] = worlds.pending_disturbances();
  if (worlds.seeing) j["perception"] = perception_json(worlds.seeing->stats());
  std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

}  // namespace

void save_reasoning(const std::string& out, const reasoning::Reasoning& r) {
  std::error_code ec;
  fs::create_directories(out, ec);
  nlohmann::ordered_json j;
  j["answers"] = r.answers;
  j["notes"] = r.notes;
  j["steps"] = r.steps;
  j["failure"] = r.failure ? nlohmann::ordered_json(*r.failure) : nlohmann::ordered_json(nullptr);
  write_file_atomically((fs::path(out) / "reasoning.json").string(),
                        j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

void announce(const RunArgs& args, const std::vector<atl::Atom>& goals,
              const map::SemanticMap& scene, const bt::Tree& initial, const Worlds& worlds,
              Display& display, RunReport& report) {
  for (const auto& g : goals) report.goals.push_back(g.text());
  if (!args.report.empty()) {
    report.initial_svg = display.picture(initial);
    report.scene_before_svg = render::map_svg(scene, worlds.rules.extents);
  }
  if (!args.json) {
    std::cout << "scene " << report.scene << ", " << goals.size()
              << (goals.size() == 1 ? " goal" : " goals");
    for (const auto& d : worlds.disturbances) std::cout << ", disturbance " << world::to_string(d);
    std::cout << "\ninitial tree:\n" << bt::to_text(initial);
  }
  display.save(initial);
}

void save_outputs(const RunArgs& args, const pipeline::RunRecord& record, const Worlds& worlds) {
  if (args.out.empty()) return;
  const std::string dot = bt::to_dot(record.tree);
  for (const char* format : {"svg", "png"})
    write_file_atomically((fs::path(args.out) / "final_tree.").string() + format,
                          render::render_graphviz(dot, format));
  write_file_atomically((fs::path(args.out) / "final_map.xml").string(),
                        map::write_map(worlds.truth().observe()));
  if (worlds.seeing)
    write_file_atomically((fs::path(args.out) / "perceived_map.xml").string(),
                          map::write_map(worlds.seeing->observe()));
}

void write_report(const std::string& path, const pipeline::RunRecord& record, const Worlds& worlds,
                  Display& display, RunReport& report) {
  const update::Result& result = record.result;
  report.verdict = update::to_string(result.verdict);
  report.reason = result.reason;
  report.ticks = result.ticks;
  report.expansions = result.expansions;
  report.max_nodes = result.max_nodes;
  report.final_svg = display.picture(record.tree);
  report.scene_after_svg = render::map_svg(worlds.truth().observe(), worlds.rules.extents);
  if (worlds.seeing)
    report.perception = "conditions judged on the camera's view, " +
                        std::to_string(worlds.seeing->stats().frames) + " frames";
  write_file_atomically(path, run_report_html(report));
}

void print_verdict(const RunArgs& args, const pipeline::RunRecord& record, const Worlds& worlds) {
  const update::Result& result = record.result;
  if (args.json) return print_json(args, result, worlds);
  std::cout << "verdict: " << update::to_string(result.verdict) << ": " << result.reason << " ("
            << result.ticks << " ticks, " << result.expansions << " expansions, max "
            << result.max_nodes << " nodes)\n";
  for (const auto& p : worlds.pending_disturbances()) std::cout << "not applied: " << p << "\n";
  if (worlds.seeing) {
    const nlohmann::ordered_json j = perception_json(worlds.seeing->stats());
    std::cout << "perception: camera, " << j["frames"] << " frames, recognition median "
              << j["median_ms"] << " ms\n";
  }
}

}  // namespace llmbt::app
