// `llmbt run --scene S --request "..." | --steps FILE | --goals "On(object_1, position_12)"`:
// the pipeline from where the task is given to BTs Update in simulation, with a live progress
// line, the tree after each update and a verdict.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "commands.hpp"
#include "data_dir.hpp"
#include "llmbt/atl/atl.hpp"
#include "llmbt/bt/render.hpp"
#include "llmbt/bt/xml.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/percentile.hpp"
#include "llmbt/perception/perceiving_world.hpp"
#include "llmbt/render/graphviz.hpp"
#include "llmbt/update/update_loop.hpp"
#include "llmbt/world/disturbance.hpp"
#include "llmbt/world/simulator.hpp"
#include "map_picture.hpp"
#include "report.hpp"

namespace llmbt::app {
namespace {

namespace fs = std::filesystem;

// Trees larger than this are summed up in one line on the terminal, not drawn node by node.
constexpr std::size_t kMostPrintedNodes = 300;

struct RunArgs {
  std::string scene, goals, steps, model, atl, disturb, out, sim_config;
  std::string report;                       // an HTML file
  std::string perception = "ground-truth";  // or "camera"
  int perceive_every = 5;
  ReasoningArgs reasoning;  // --request and how its steps are written
  std::uint64_t seed = 1;
  bool json = false;
  update::Bounds bounds;
};

// Live display: a progress line on a terminal, the tree after every update, and the trees
// (XML and SVG) in --out.
class Display : public update::Observer {
 public:
  Display(bool quiet, std::string out_dir, RunReport* report)
      : quiet_(quiet), out_(std::move(out_dir)), report_(report) {
    live_ = !quiet && isatty(STDERR_FILENO);
  }

  // The picture of a tree for the report: the nodes added since the last picture outlined, and
  // so is the node `failed`, the condition they expand, where it now stands under a new node.
  std::string picture(const bt::Tree& tree, bt::NodeId failed = 0) {
    if (tree.size() > render::kMostPictureNodes) return too_large_to_draw(tree);
    std::set<bt::NodeId> now;
    tree.visit([&](const bt::Node& n, int) { now.insert(n.id()); });
    bt::RenderOptions options;
    if (!seen_.empty())
      options.highlight = [this, failed](const bt::Node& n) {
        const bool added = seen_.count(n.id()) == 0;
        const bool expanded = n.id() == failed && n.parent() && seen_.count(n.parent()->id()) == 0;
        return added || expanded;
      };
    std::string svg = render::render_graphviz(bt::to_dot(tree, options), "svg");
    seen_ = std::move(now);
    return svg;
  }

  void on_tick(std::uint64_t tick, const bt::Tree& tree, const std::string& action) override {
    if (!live_) return;
    std::cerr << "\r\033[K tick " << tick << " │ " << (action.empty() ? "—" : action) << " │ "
              << tree.size() << " nodes │ " << updates_ << " updates" << std::flush;
  }
  void on_event(std::uint64_t tick, const world::WorldEvent& e) override {
    if (report_) report_->events.push_back({tick, e.kind, e.text});
    clear_line();
    if (!quiet_)
      std::cout << "tick " << tick << ": disturbance " << e.kind << ": " << e.text << "\n";
  }
  void on_update(std::uint64_t tick, const bt::Tree& tree,
                 const update::TreeUpdate& update) override {
    ++updates_;
    save(tree);
    const std::string what = update::describe(update, tree);
    if (report_) report_->updates.push_back({tick, what, picture(tree, update.failed)});
    if (quiet_) return;
    clear_line();
    bt::RenderOptions options;
    options.color = isatty(STDOUT_FILENO) != 0;
    std::cout << "update " << updates_ << " at tick " << tick << ": " << what << "\n";
    // Printing every tree of a run that grows to thousands of nodes took minutes.
    if (tree.size() <= kMostPrintedNodes)
      std::cout << bt::to_text(tree, options);
    else
      std::cout << "  (a tree of " << tree.size() << " nodes, not printed"
                << (out_.empty() ? "" : "; its XML is in " + out_) << ")\n";
  }
  void save(const bt::Tree& tree) {
    if (out_.empty()) return;
    char name[32];
    std::snprintf(name, sizeof name, "tree_%03d", updates_);
    const fs::path base = fs::path(out_) / name;
    write_file_atomically(base.string() + ".xml", bt::write_xml(tree));
    write_file_atomically(base.string() + ".svg",
                          tree.size() > render::kMostPictureNodes
                              ? too_large_to_draw(tree)
                              : render::render_graphviz(bt::to_dot(tree), "svg"));
  }
  // The picture of a tree too large to lay out: a line that says so (its XML is beside it).
  static std::string too_large_to_draw(const bt::Tree& tree) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"520\" height=\"40\"><text x=\"8\" "
           "y=\"25\" font-family=\"sans-serif\" font-size=\"14\">a tree of " +
           std::to_string(tree.size()) + " nodes: too large to draw (see its XML)</text></svg>\n";
  }
  void clear_line() {
    if (live_) std::cerr << "\r\033[K" << std::flush;
  }

 private:
  bool quiet_;
  bool live_ = false;
  std::string out_;
  RunReport* report_;
  std::set<bt::NodeId> seen_;  // the nodes of the last tree pictured
  int updates_ = 0;
};

// reasoning.json in the run's folder: who wrote the steps, every answer, what was asked.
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

nlohmann::ordered_json perception_json(const perception::LoopStats& stats) {
  const double median = percentile(stats.recognition_ms, 0.5);
  return {{"frames", stats.frames},
          {"median_ms", std::round(median * 100) / 100},
          {"objects_last_frame", stats.last_objects}};
}

// With --perception camera, the goals are checked in the world too: a task done on the belief
// alone is not done.
std::string unmet_in_world(const perception::PerceivingWorld& eyes, const world::World& world,
                           const std::vector<atl::Atom>& goals) {
  for (const auto& g : goals)
    if (!world.holds(eyes.in_world(g)))
      return eyes.in_world(g).text() + " does not hold in the world, though the camera says " +
             g.text() + " does";
  return {};
}

int run(const RunArgs& args) {
  const std::string scene = scene_path(args.scene);
  const map::SemanticMap scene_map = map::read_map_file(scene);
  if (args.perception != "ground-truth" && args.perception != "camera")
    throw InputError("--perception", 0,
                     "'" + args.perception + "' is not a perception (ground-truth or camera)");
  if (args.perceive_every < 1 || args.perceive_every > 1000)
    throw InputError("--perceive-every", 0, "expected 1 to 1000 ticks");
  // What the task is parsed against: the scene as given, or what the camera makes of it.
  std::optional<Perception> eyes;
  if (args.perception == "camera") eyes.emplace(load_perception());
  const map::SemanticMap map =
      eyes ? perception::first_look(eyes->camera, eyes->recognizer, scene_map, args.seed)
           : scene_map;
  const std::string atl_path = !args.atl.empty() ? args.atl : default_atl_path(map);
  const atl::Library library = atl::load_library(atl_path);
  std::vector<atl::Atom> goals;
  RunReport report;
  report.scene = scene;
  report.request = args.reasoning.request;
  if (!args.steps.empty() || !args.reasoning.request.empty()) {
    const parser::Parser parser =
        load_parser(args.model.empty() ? default_model_dir() : args.model);
    std::string steps;
    if (!args.reasoning.request.empty()) {
      const reasoning::Reasoning r = reason_steps(args.reasoning, map, library, parser);
      if (!args.out.empty()) save_reasoning(args.out, r);
      report.answers = r.answers;
      report.steps = r.steps;
      if (!args.report.empty()) report.writer = describe_writer(args.reasoning, parser);
      if (r.failure) {
        std::cerr << one_line("llmbt: " + *r.failure) << "\n";
        return 1;
      }
      steps = reasoning::numbered(r.steps);
      if (!args.json) std::cout << "steps:\n" << steps;
    } else {
      steps = read_steps(args.steps);
    }
    const parser::ParseResult parsed = parser.parse(steps, map, library);
    report.keywords = parsed.keywords;
    if (!args.json) std::cout << describe_parse(parsed);
    if (!parsed.errors.empty() || parsed.goals.empty()) {
      std::cerr << one_line("llmbt: the steps cannot become a task: " +
                            (parsed.errors.empty() ? "they name no action the robot can do"
                                                   : parsed.errors.front()))
                << "\n";
      return 1;
    }
    goals = goal_atoms(parsed);
  } else {
    goals = read_goals(args.goals, library, map);
  }

  std::vector<world::Disturbance> disturbances;
  if (args.disturb == "random")
    disturbances.push_back(world::random_disturbance(scene_map, library, goals, args.seed));
  else if (!args.disturb.empty())
    disturbances = world::parse_disturbances(args.disturb, "--disturb");
  const world::SimulatorConfig rules = load_world_rules(args.sim_config);
  world::KinematicSimulator sim(scene_map, rules, disturbances, args.seed);
  std::unique_ptr<perception::PerceivingWorld> seeing;
  if (eyes)
    seeing = std::make_unique<perception::PerceivingWorld>(
        sim, eyes->camera, eyes->recognizer, map, rules,
        perception::LoopSettings{args.perceive_every, args.seed});
  world::World& acting = seeing ? static_cast<world::World&>(*seeing) : sim;

  std::ofstream trace_file;
  if (!args.out.empty()) {
    std::error_code ec;
    fs::create_directories(args.out, ec);
    if (ec) throw InputError(args.out, 0, "cannot create the folder: " + ec.message());
    trace_file.open(fs::path(args.out) / "trace.jsonl");
    if (!trace_file) throw InputError(args.out, 0, "cannot write trace.jsonl there");
  }
  update::Trace trace(trace_file.is_open() ? &trace_file : nullptr);
  Display display(args.json, args.out, args.report.empty() ? nullptr : &report);

  bt::Tree tree = update::initial_tree(library, goals);
  for (const auto& g : goals) report.goals.push_back(g.text());
  if (!args.report.empty()) {
    report.initial_svg = display.picture(tree);
    report.scene_before_svg = map_svg(scene_map, rules.extents);
  }
  if (!args.json) {
    std::cout << "scene " << scene << ", " << goals.size()
              << (goals.size() == 1 ? " goal" : " goals");
    for (const auto& d : disturbances) std::cout << ", disturbance " << world::to_string(d);
    std::cout << "\ninitial tree:\n" << bt::to_text(tree);
  }
  display.save(tree);
  update::Result result =
      update::run(tree, acting, update::Task{library, goals}, args.bounds, &trace, &display);
  display.clear_line();
  if (seeing && result.verdict == update::Verdict::Success)
    if (std::string unmet = unmet_in_world(*seeing, sim, goals); !unmet.empty()) {
      result.verdict = update::Verdict::Unachievable;
      result.reason = "the camera misled the robot: " + unmet;
    }
  if (!args.out.empty()) {
    const std::string dot = bt::to_dot(tree);
    for (const char* format : {"svg", "png"})
      write_file_atomically((fs::path(args.out) / "final_tree.").string() + format,
                            render::render_graphviz(dot, format));
    write_file_atomically((fs::path(args.out) / "final_map.xml").string(),
                          map::write_map(sim.observe()));
    if (seeing)
      write_file_atomically((fs::path(args.out) / "perceived_map.xml").string(),
                            map::write_map(seeing->observe()));
  }

  if (!args.report.empty()) {
    report.verdict = update::to_string(result.verdict);
    report.reason = result.reason;
    report.ticks = result.ticks;
    report.expansions = result.expansions;
    report.max_nodes = result.max_nodes;
    report.final_svg = display.picture(tree);
    report.scene_after_svg = map_svg(sim.observe(), rules.extents);
    if (seeing)
      report.perception = "conditions judged on the camera's view, " +
                          std::to_string(seeing->stats().frames) + " frames";
    write_file_atomically(args.report, run_report_html(report));
  }
  const bool ok = result.verdict == update::Verdict::Success;
  if (args.json) {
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
    for (const auto& d : disturbances) j["disturbances"].push_back(world::to_string(d));
    j["not_applied"] = sim.pending_disturbances();
    if (seeing) j["perception"] = perception_json(seeing->stats());
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    std::cout << "verdict: " << update::to_string(result.verdict) << ": " << result.reason << " ("
              << result.ticks << " ticks, " << result.expansions << " expansions, max "
              << result.max_nodes << " nodes)\n";
    for (const auto& p : sim.pending_disturbances()) std::cout << "not applied: " << p << "\n";
    if (seeing) {
      const nlohmann::ordered_json j = perception_json(seeing->stats());
      std::cout << "perception: camera, " << j["frames"] << " frames, recognition median "
                << j["median_ms"] << " ms\n";
    }
  }
  if (!ok) std::cerr << one_line("llmbt: task failed: " + result.reason) << "\n";
  return ok ? 0 : 1;
}

}  // namespace

std::vector<atl::Atom> read_goals(const std::string& text, const atl::Library& library,
                                  const map::SemanticMap& map) {
  std::vector<atl::Atom> goals = atl::parse_atoms(text, "--goals", 0);
  if (goals.empty()) throw InputError("--goals", 0, "no goal given");
  for (const auto& g : goals) library.check_goal(g, &map, "--goals", 0);
  return goals;
}

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a task in simulation with BTs Update");
  cmd->add_option("--scene", args->scene, "scene name in data/scenes/ or a semantic map file")
      ->required();
  CLI::Option* goals = cmd->add_option("--goals", args->goals,
                                       "goal conditions: \"On(OBJECT, PLACE); Near(TARGET); ...\"");
  CLI::Option* steps = cmd->add_option("--steps", args->steps,
                                       "descriptive steps to parse into the goals (a file, or -)");
  CLI::Option* request = cmd->add_option("--request", args->reasoning.request,
                                         "what the user asks, in plain language");
  goals->excludes(steps)->excludes(request);
  steps->excludes(goals)->excludes(request);
  request->excludes(goals)->excludes(steps);
  add_reasoning_options(cmd, args->reasoning);
  cmd->add_option("--model", args->model, "parser model directory (default: data/models/parser)");
  cmd->add_option("--atl", args->atl, "ATL file (default: data/atl/<robot kind>.yaml)");
  cmd->add_option("--disturb", args->disturb,
                  "KIND[:TARGET]@tick:N|start:ACTION|done:ACTION[,...], or random");
  cmd->add_option("--seed", args->seed, "seed for random disturbances")->capture_default_str();
  cmd->add_flag("--json", args->json, "print a machine-readable verdict only");
  cmd->add_option("--out", args->out,
                  "folder for the trace, each tree as XML and SVG, the final map");
  cmd->add_option("--report", args->report,
                  "write a self-contained HTML report of the run to this file");
  cmd->add_option("--perception", args->perception,
                  "what conditions are judged on: ground-truth (the simulator's map) or camera "
                  "(the simulated camera and the recognizer)")
      ->capture_default_str();
  cmd->add_option(
         "--perceive-every", args->perceive_every,
         "with --perception camera: a frame at least every N ticks (and after each action)")
      ->capture_default_str();
  cmd->add_option("--sim-config", args->sim_config,
                  "simulator settings (default: data/world/simulator.yaml)");
  cmd->add_option("--max-ticks", args->bounds.max_ticks, "tick bound")->capture_default_str();
  cmd->add_option("--max-expansions", args->bounds.max_expansions, "expansion bound")
      ->capture_default_str();
  cmd->add_option("--max-seconds", args->bounds.max_seconds, "wall-time bound")
      ->capture_default_str();
  cmd->add_option("--max-lookaheads", args->bounds.max_lookaheads,
                  "times BTs Update may look ahead in a model of the world for stepping stones "
                  "(0: the paper's loop alone)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->callback([args] {
    if (args->goals.empty() && args->steps.empty() && args->reasoning.request.empty())
      throw InputError("run", 0, "give the task as --request, --steps or --goals");
    const int code = run(*args);
    if (code != 0) throw TaskFailed{code};
  });
}

}  // namespace llmbt::app
