// `llmbt run --scene S --request "..." | --steps FILE | --goals "On(object_1, position_12)"`:
// the pipeline from where the task is given to BTs Update in simulation, with a live progress
// line, the tree after each update and a verdict.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/render/png.hpp"
#include "run.hpp"

namespace llmbt::app {
namespace {

namespace fs = std::filesystem;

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

// The goals of the run: --goals as given, or the Parser's of --steps or of Reasoning's steps for
// --request. Nothing when the steps cannot become a task (said on stderr).
std::optional<std::vector<atl::Atom>> task_goals(const RunArgs& args,
                                                 const pipeline::Pipeline& pipeline,
                                                 RunReport& report) {
  if (args.steps.empty() && args.reasoning.request.empty())
    return read_goals(args.goals, pipeline.library(), pipeline.map());
  std::string steps;
  if (!args.reasoning.request.empty()) {
    const reasoning::Reasoning r = reason_steps(args.reasoning, pipeline);
    if (!args.out.empty()) save_reasoning(args.out, r);
    report.answers = r.answers;
    report.steps = r.steps;
    if (!args.report.empty()) report.writer = describe_writer(args.reasoning, pipeline);
    if (r.failure) {
      std::cerr << one_line("llmbt: " + *r.failure) << "\n";
      return std::nullopt;
    }
    steps = reasoning::numbered(r.steps);
    if (!args.json) std::cout << "steps:\n" << steps;
  } else {
    steps = read_steps(args.steps);
  }
  const parser::ParseResult parsed = pipeline.parse(steps);
  report.keywords = parsed.keywords;
  if (!args.json) std::cout << describe_parse(parsed);
  if (!parsed.errors.empty() || parsed.goals.empty()) {
    std::cerr << one_line("llmbt: the steps cannot become a task: " +
                          (parsed.errors.empty() ? "they name no action the robot can do"
                                                 : parsed.errors.front()))
              << "\n";
    return std::nullopt;
  }
  return parser::goal_atoms(parsed);
}

// A picture of the physics world for the report and --out/frames, at most kMostFrames a run.
FilmedWorld::Shoot photographer(const RunArgs& args, const physics::MujocoWorld& world,
                                RunReport& report) {
  constexpr std::size_t kMostFrames = 150;
  constexpr int kWidth = 400, kHeight = 300;
  if (!args.out.empty()) fs::create_directories(fs::path(args.out) / "frames");
  auto taken = std::make_shared<std::size_t>(0);
  return [&args, &world, &report, taken](std::uint64_t tick, const std::string& caption) {
    if (*taken >= kMostFrames) return;
    ++*taken;
    const physics::Picture p = world.picture(kWidth, kHeight);
    std::string png = render::rgb_to_png(p.rgb, p.width, p.height);
    if (!args.out.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%03zu.png", *taken);
      write_file_atomically((fs::path(args.out) / "frames" / name).string(), png);
    }
    if (!args.report.empty()) report.frames.push_back({tick, caption, std::move(png)});
  };
}

// The camera's frames drawn by the physics world's renderer: what is really there (the robot
// and what it holds filtered out), turned into the cloud the recognizer reads.
perception::FrameSource rendered_frames(const physics::MujocoWorld& world,
                                        const perception::CameraSettings& s) {
  return [&world, s](const map::SemanticMap&, const perception::CameraPose& view,
                     std::uint64_t seed) {
    physics::Picture p = world.view(view.position, view.look_at, s.fov_y_deg, s.width, s.height);
    return perception::cloud_from_rgbd({p.width, p.height, std::move(p.rgb), std::move(p.depth_m)},
                                       view, s, seed);
  };
}

Worlds make_worlds(const RunArgs& args, const map::SemanticMap& scene,
                   const pipeline::Pipeline& pipeline, const std::vector<atl::Atom>& goals,
                   const std::optional<pipeline::Perception>& eyes, RunReport& report) {
  Worlds w;
  if (args.disturb == "random")
    w.disturbances.push_back(
        world::random_disturbance(scene, pipeline.library(), goals, args.seed));
  else if (!args.disturb.empty())
    w.disturbances = world::parse_disturbances(args.disturb, "--disturb");
  w.rules = resources().simulator_config(args.sim_config);
  if (args.world == "mujoco") {
    w.physical = std::make_unique<physics::MujocoWorld>(
        scene, resources().physics_config(args.physics_config), w.rules, w.disturbances, args.seed);
    if (!args.report.empty() || !args.out.empty())
      w.filmed =
          std::make_unique<FilmedWorld>(*w.physical, photographer(args, *w.physical, report));
  } else {
    w.kinematic =
        std::make_unique<world::KinematicSimulator>(scene, w.rules, w.disturbances, args.seed);
  }
  if (eyes) {
    perception::LoopSettings loop{args.perceive_every, args.seed};
    if (args.camera_frames == "render")
      loop.frames = rendered_frames(*w.physical, eyes->camera.settings());
    w.seeing = std::make_unique<perception::PerceivingWorld>(
        w.filmed ? static_cast<world::World&>(*w.filmed) : w.truth(), eyes->camera,
        eyes->recognizer, pipeline.map(), w.rules, std::move(loop));
  }
  return w;
}

std::ofstream open_trace(const std::string& out) {
  std::ofstream trace;
  if (out.empty()) return trace;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out, 0, "cannot create the folder: " + ec.message());
  trace.open(fs::path(out) / "trace.jsonl");
  if (!trace) throw InputError(out, 0, "cannot write trace.jsonl there");
  return trace;
}

void check_perception_args(const RunArgs& args) {
  if (args.perception != "ground-truth" && args.perception != "camera")
    throw InputError("--perception", 0,
                     "'" + args.perception + "' is not a perception (ground-truth or camera)");
  if (args.camera_frames != "raycast" && args.camera_frames != "render")
    throw InputError("--camera-frames", 0,
                     "'" + args.camera_frames + "' is not a frame source (raycast or render)");
  if (args.camera_frames == "render" && args.world != "mujoco")
    throw InputError("--camera-frames", 0, "render needs --world mujoco");
  if (args.perceive_every < 1 || args.perceive_every > 1000)
    throw InputError("--perceive-every", 0, "expected 1 to 1000 ticks");
  if (args.world != "kinematic" && args.world != "mujoco")
    throw InputError("--world", 0, "'" + args.world + "' is not a world (kinematic or mujoco)");
}

int run(const RunArgs& args) {
  const std::string scene = resources().scene_path(args.scene);
  const map::SemanticMap scene_map = map::read_map_file(scene);
  check_perception_args(args);
  // What the task is parsed against: the scene as given, or what the camera makes of it.
  std::optional<pipeline::Perception> eyes;
  if (args.perception == "camera") eyes.emplace(resources().perception(scene_map.robot.kind));
  const pipeline::Pipeline pipeline(
      resources(),
      eyes ? perception::first_look(eyes->camera, eyes->recognizer, scene_map, args.seed)
           : scene_map,
      {args.atl, args.model});
  RunReport report;
  report.scene = scene;
  report.request = args.reasoning.request;
  const std::optional<std::vector<atl::Atom>> goals = task_goals(args, pipeline, report);
  if (!goals) return 1;
  const Worlds worlds = make_worlds(args, scene_map, pipeline, *goals, eyes, report);
  std::ofstream trace_file = open_trace(args.out);
  update::Trace trace(trace_file.is_open() ? &trace_file : nullptr);
  Display display(args.json, args.out, args.report.empty() ? nullptr : &report);
  announce(args, *goals, scene_map, pipeline.initial_tree(*goals), worlds, display, report);
  pipeline::RunRecord record =
      pipeline.run(*goals, worlds.acting(), {args.bounds, &trace, &display});
  display.clear_line();
  if (worlds.seeing && record.succeeded())
    if (std::string unmet = unmet_in_world(*worlds.seeing, worlds.truth(), *goals);
        !unmet.empty()) {
      record.result.verdict = update::Verdict::Unachievable;
      record.result.reason = "the camera misled the robot: " + unmet;
    }
  save_outputs(args, record, worlds);
  if (!args.report.empty()) write_report(args.report, record, worlds, display, report);
  print_verdict(args, record, worlds);
  if (!record.succeeded())
    std::cerr << one_line("llmbt: task failed: " + record.result.reason) << "\n";
  return record.succeeded() ? 0 : 1;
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
  cmd->add_option("--camera-frames", args->camera_frames,
                  "with --perception camera: what draws the frames: raycast (the camera's own "
                  "ray caster over the world's map) or render (with --world mujoco: MuJoCo's "
                  "renderer, RGB-D turned into the cloud; the robot filters itself out)")
      ->capture_default_str();
  cmd->add_option("--sim-config", args->sim_config,
                  "simulator settings (default: data/world/simulator.yaml)");
  cmd->add_option("--world", args->world,
                  "what the robot acts in: kinematic (the rules alone, fast) or mujoco (physics: "
                  "the arm moves, objects fall; pictures in --report and --out)")
      ->capture_default_str();
  cmd->add_option("--physics-config", args->physics_config,
                  "with --world mujoco: physics settings (default: data/world/mujoco.yaml)");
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
