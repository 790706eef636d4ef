#include "llmbt/eval/runner.hpp"

#include <chrono>

#include "llmbt/eval/judge.hpp"
#include "llmbt/reasoning/language_model.hpp"
#include "llmbt/reasoning/text_filter.hpp"
#include "llmbt/world/disturbance.hpp"

namespace llmbt::eval {

namespace {

struct Simulated {
  std::string disturbance;
  update::Result result;
  bool disturbed = false;  // the disturbance happened (its trigger came and it could apply)
  map::SemanticMap final_map{};
};

// BTs Update in simulation on `goals` with one random disturbance of the case's kinds.
Simulated simulate(const Bench& bench, const Case& c, const std::vector<atl::Atom>& goals,
                   std::uint64_t seed) {
  const pipeline::Pipeline& p = bench.pipeline;
  const world::Disturbance d =
      world::random_disturbance(p.map(), p.library(), goals, seed, c.kinds);
  auto run_in = [&](auto& world) {
    Simulated out{world::to_string(d), p.run(goals, world, {bench.bounds}).result};
    out.disturbed = world.pending_disturbances().empty();
    out.final_map = world.observe();
    return out;
  };
  if (bench.physics) {
    physics::MujocoWorld world(p.map(), *bench.physics, bench.rules, {d}, seed);
    return run_in(world);
  }
  world::KinematicSimulator world(p.map(), bench.rules, {d}, seed);
  return run_in(world);
}

reasoning::Reasoning reason(const Bench& bench, const std::string& request) {
  try {
    const pipeline::OwnedStepWriter writer = bench.new_writer();
    return bench.pipeline.reason(request, *writer);  // nobody to answer a question
  } catch (const reasoning::ModelError& e) {
    reasoning::Reasoning r;
    r.failure = std::string("language model: ") + e.what();
    return r;
  }
}

// Reasoning, the Parser and BTs Update on the request, each judged when the one before passed.
void run_stages(const Bench& bench, const Case& c, const Request& q, std::uint64_t seed,
                RequestRun& r) {
  const map::SemanticMap& map = bench.pipeline.map();
  const reasoning::Reasoning thought = reason(bench, q.text);
  r.steps = thought.steps;
  r.answers = thought.answers;
  r.stage = "reasoning";
  if (thought.failure) return void(r.cause = *thought.failure);
  const std::string steps = reasoning::numbered(thought.steps);
  if (auto why = judge_steps(steps, map, q)) return void(r.cause = *why);
  r.reasoning_ok = true;

  r.stage = "parser";
  const parser::ParseResult parsed = bench.pipeline.parse(steps);
  r.keywords = parsed.keywords;
  const std::vector<atl::Atom> goals = parser::goal_atoms(parsed);
  for (const auto& g : goals) r.goals.push_back(g.text());
  if (!parsed.errors.empty()) return void(r.cause = parsed.errors.front());
  if (auto why = judge_goals(goals, map, q)) return void(r.cause = *why);
  r.parser_ok = true;

  r.stage = "update";
  const Simulated run = simulate(bench, c, goals, seed);
  r.disturbance = run.disturbance;
  r.verdict = update::to_string(run.result.verdict);
  r.expansions = run.result.expansions;
  r.max_nodes = run.result.max_nodes;
  r.ticks = run.result.ticks;
  r.update_ok = run.result.verdict == update::Verdict::Success;
  r.final_map = run.final_map;
  if (!r.update_ok) r.cause = run.result.reason;
}

}  // namespace

RequestRun run_request(const Bench& bench, const Case& c, std::size_t index, std::uint64_t seed) {
  const auto started = std::chrono::steady_clock::now();
  const Request& q = c.requests[index];
  RequestRun r;
  r.request = static_cast<int>(index);
  r.text = q.text;
  r.seed = seed;
  run_stages(bench, c, q, seed, r);
  r.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  const Simulated expected = simulate(bench, c, q.first_goals, seed);
  r.expected_disturbance = expected.disturbance;
  r.expected_ok = expected.result.verdict == update::Verdict::Success;
  r.expected_disturbed = expected.disturbed;
  if (!r.expected_ok) r.expected_cause = expected.result.reason;
  return r;
}

SuiteResult run_suite(const Suite& suite, const Bench& bench, const BenchSettings& settings) {
  SuiteResult result;
  result.suite = suite.name;
  result.scene = suite.map.scene;
  result.map = suite.map;
  result.writer = bench.new_writer()->describe();
  result.seed = settings.seed;
  const std::string table = suite.map.robot.kind == map::RobotKind::FixedManipulator
                                ? "Table II"
                                : "Table III";  // the paper's: cargo, household
  result.title = table + ": " + suite.map.scene + ", Reasoning by " + result.writer +
                 ", one random disturbance per run, seed " + std::to_string(settings.seed);
  for (const Case& c : suite.cases) {
    CaseResult done{c.id, c.title, {}};
    for (std::size_t i = 0; i < c.requests.size(); ++i)
      for (int k = 0; k < settings.runs; ++k) {
        const std::uint64_t seed = settings.seed + static_cast<std::uint64_t>(k) * 1000 + i;
        done.runs.push_back(run_request(bench, c, i, seed));
        if (settings.progress) settings.progress(c.id + " #" + std::to_string(i + 1));
      }
    result.cases.push_back(std::move(done));
  }
  return result;
}

}  // namespace llmbt::eval
