// `llmbt bench --suite cargo|household|all`: the paper's Tables II and III on llmbt's own cases
// (data/bench/*.yaml). Every request goes through the whole pipeline with one random
// disturbance, and each stage is judged as the paper does, one after the other:
//
//   Reasoning   the steps name every object and place of an expected goal set
//   Parser      the initial tree's goals meet an expected goal set (right_goals)
//   BTs Update  the run in simulation ends in Success
//
// A stage is judged only when the one before it succeeded (its ALL is the one before's S), and
// every failure is listed with its cause.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "../common/text.hpp"
#include "../common/yaml_file.hpp"
#include "bench.hpp"
#include "commands.hpp"
#include "data_dir.hpp"
#include "llmbt/atl/atl.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/reasoning/text_filter.hpp"
#include "llmbt/update/update_loop.hpp"
#include "llmbt/world/simulator.hpp"
#include "map_picture.hpp"
#include "report.hpp"

namespace llmbt::app {
namespace {
namespace fs = std::filesystem;

using GoalSet = std::set<std::string>;  // atoms as text, order-free

GoalSet goal_set(const std::vector<atl::Atom>& goals) {
  GoalSet s;
  for (const auto& g : goals) s.insert(g.text());
  return s;
}

world::DisturbanceKind kind_of(const std::string& token, const std::string& path, int line) {
  for (auto k : {world::DisturbanceKind::Drop, world::DisturbanceKind::ObstacleOn,
                 world::DisturbanceKind::Cover, world::DisturbanceKind::Block,
                 world::DisturbanceKind::Close, world::DisturbanceKind::Move})
    if (world::to_string(k) == token) return k;
  throw InputError(path, line, "unknown disturbance kind '" + token + "'");
}

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

std::string scalar(const YAML::Node& n, const char* key, const std::string& path) {
  const YAML::Node v = n[key];
  if (!v || !v.IsScalar() || v.Scalar().empty())
    throw InputError(path, line_of(n), std::string("'") + key + "' must be a text");
  return v.Scalar();
}

// --- mention: does the text name an entity? -----------------------------------------------------

bool has_phrase(const std::string& text, const std::string& phrase) {
  for (std::size_t at = text.find(phrase); at != std::string::npos;
       at = text.find(phrase, at + 1)) {
    const bool start = at == 0 || !std::isalnum(static_cast<unsigned char>(text[at - 1]));
    const std::size_t end = at + phrase.size();
    if (start && (end == text.size() || !std::isalnum(static_cast<unsigned char>(text[end]))))
      return true;
  }
  return false;
}

std::string spaced(std::string id) {
  std::replace(id.begin(), id.end(), '_', ' ');
  return id;
}

// The phrases that name `id` unambiguously: its id read with spaces, its name when no other
// object shares it, else its color with its name or shape; a surface also by its furniture.
std::vector<std::string> names_of(const map::SemanticMap& m, const std::string& id) {
  std::vector<std::string> out{spaced(id)};
  if (const map::Object* o = m.find_object(id)) {
    const auto same = std::count_if(m.objects.begin(), m.objects.end(),
                                    [&](const map::Object& x) { return x.name == o->name; });
    if (same == 1) out.push_back(detail::lower(o->name));
    out.push_back(detail::lower(o->color + " " + o->name));
    out.push_back(detail::lower(o->color + " " + o->shape));
  } else if (const map::Location* l = m.find_location(id)) {
    out.push_back(detail::lower(l->name));
    if (l->kind == map::LocationKind::Surface && l->parent)
      if (const map::Location* f = m.find_location(*l->parent))
        out.push_back(detail::lower(f->name));
  }
  return out;
}

// The first object or place of `goals` the steps do not name. A place counts as named when one
// of its parts is ("position 2 of layer 1" for the shelf): the steps chose where in it.
std::string first_unmentioned(const std::string& steps, const map::SemanticMap& m,
                              const GoalSet& goals) {
  const std::string text = detail::lower(steps);
  auto named = [&](const std::string& id) {
    const auto names = names_of(m, id);
    return std::any_of(names.begin(), names.end(),
                       [&](const std::string& n) { return has_phrase(text, n); });
  };
  for (const std::string& goal : goals) {
    const atl::Atom a = atl::parse_atom(goal, "goal", 0);
    for (const std::string& id : a.args) {
      const bool part_named =
          std::any_of(m.locations.begin(), m.locations.end(), [&](const map::Location& l) {
            return l.id != id && map::within(m, l.id, id) && named(l.id);
          });
      if (!named(id) && !part_named) return id;
    }
  }
  return {};
}

// The Parser's goals are right for an expected set when each expected goal is met by one of
// them — the same atom, or one with a part of the expected place ("layer 1" -> "position 2 of
// layer 1": the steps chose the slot) — and any goal left over opens a container an expected
// object comes out of or goes into: a step the plan needs anyway, which no action undoes.
bool right_goals(const GoalSet& got, const GoalSet& expected, const map::SemanticMap& m) {
  std::vector<atl::Atom> left;
  for (const auto& g : got) left.push_back(atl::parse_atom(g, "goal", 0));
  std::vector<atl::Atom> wanted;
  for (const auto& g : expected) wanted.push_back(atl::parse_atom(g, "goal", 0));
  auto meets = [&](const atl::Atom& a, const atl::Atom& want) {
    if (a.name != want.name || a.args.size() != want.args.size() || a.args.empty()) return false;
    return std::equal(a.args.begin(), a.args.end() - 1, want.args.begin()) &&
           map::within(m, a.args.back(), want.args.back());
  };
  for (const atl::Atom& want : wanted) {
    const auto it =
        std::find_if(left.begin(), left.end(), [&](const atl::Atom& a) { return meets(a, want); });
    if (it == left.end()) return false;
    left.erase(it);
  }
  auto needed_opening = [&](const atl::Atom& a) {
    if (a.name != "Open" || a.args.size() != 1) return false;
    return std::any_of(wanted.begin(), wanted.end(), [&](const atl::Atom& w) {
      return std::any_of(w.args.begin(), w.args.end(), [&](const std::string& object_or_place) {
        return map::within(m, object_or_place, a.args.front());
      });
    });
  };
  return std::all_of(left.begin(), left.end(), needed_opening);
}

// --- the table ----------------------------------------------------------------------------------

constexpr const char* kExpectedNote =
    "* BTs Update on the expected goals of every request, each with its own random "
    "disturbance: the paper's solvable runs, whatever Reasoning and the Parser did.";

struct Tally {
  int runs = 0, reasoning = 0, parser = 0, update = 0, expected = 0, disturbed = 0;
  double expansions = 0, ms = 0;
  std::size_t max_nodes = 0;
  void add(const BenchRun& r) {
    ++runs;
    reasoning += r.reasoning_ok;
    parser += r.parser_ok;
    update += r.update_ok;
    expected += r.expected_ok;
    disturbed += r.expected_disturbed;
    expansions += r.expansions;
    ms += r.ms;
    max_nodes = std::max(max_nodes, r.max_nodes);
  }
};

std::string fraction(int s, int all) { return std::to_string(s) + "/" + std::to_string(all); }

void print_table(std::ostream& out, const BenchReport& report) {
  out << report.title << "\n";
  const int w = 20;
  out << std::left << std::setw(w) << "case" << std::right << std::setw(9) << "Overall"
      << std::setw(11) << "Reasoning" << std::setw(9) << "Parser" << std::setw(12) << "BTs Update"
      << std::setw(13) << "BTs Update*" << std::setw(12) << "expansions" << std::setw(11)
      << "max nodes" << std::setw(10) << "ms/run"
      << "\n";
  Tally all;
  auto row = [&](const std::string& name, const Tally& t) {
    const double n = std::max(t.runs, 1);
    out << std::left << std::setw(w) << name.substr(0, w - 1) << std::right << std::setw(9)
        << fraction(t.update, t.runs) << std::setw(11) << fraction(t.reasoning, t.runs)
        << std::setw(9) << fraction(t.parser, t.reasoning) << std::setw(12)
        << fraction(t.update, t.parser) << std::setw(13) << fraction(t.expected, t.runs)
        << std::fixed << std::setprecision(1) << std::setw(12) << t.expansions / n << std::setw(11)
        << t.max_nodes << std::setw(10) << t.ms / n << "\n";
  };
  for (const BenchCaseResult& c : report.cases) {
    Tally t;
    for (const BenchRun& r : c.runs) {
      t.add(r);
      all.add(r);
    }
    row(c.title, t);
  }
  row("all", all);
  out << kExpectedNote << " The disturbance happened in " << all.disturbed << " of " << all.runs
      << " of them.\n";
}

void print_failures(std::ostream& out, const BenchReport& report) {
  for (const BenchCaseResult& c : report.cases)
    for (const BenchRun& r : c.runs) {
      if (!r.update_ok)
        out << "  " << c.id << " #" << r.request + 1 << " \"" << r.text << "\": " << r.stage << ": "
            << r.cause << "\n";
      if (!r.expected_ok)
        out << "  " << c.id << " #" << r.request + 1 << " on the expected goals, "
            << r.expected_disturbance << ": " << r.expected_cause << "\n";
    }
}

nlohmann::ordered_json to_json(const BenchReport& report) {
  nlohmann::ordered_json j;
  j["suite"] = report.suite;
  j["scene"] = report.scene;
  j["writer"] = report.writer;
  j["seed"] = report.seed;
  j["cases"] = nlohmann::ordered_json::array();
  for (const BenchCaseResult& c : report.cases) {
    Tally t;
    nlohmann::ordered_json runs = nlohmann::ordered_json::array();
    for (const BenchRun& r : c.runs) {
      t.add(r);
      runs.push_back({{"request", r.request + 1},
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
                      {"ms", r.ms}});
    }
    j["cases"].push_back({{"id", c.id},
                          {"title", c.title},
                          {"overall", {{"s", t.update}, {"all", t.runs}}},
                          {"reasoning", {{"s", t.reasoning}, {"all", t.runs}}},
                          {"parser", {{"s", t.parser}, {"all", t.reasoning}}},
                          {"update", {{"s", t.update}, {"all", t.parser}}},
                          {"update_on_expected_goals", {{"s", t.expected}, {"all", t.runs}}},
                          {"runs", runs}});
  }
  return j;
}

std::string csv_field(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string to_csv(const std::vector<BenchReport>& reports) {
  std::ostringstream out;
  out << "suite,case,request,text,seed,reasoning,parser,update,stage,cause,disturbance,"
         "expansions,max_nodes,ticks,ms,update_on_expected_goals,expected_disturbance\n";
  for (const BenchReport& report : reports)
    for (const BenchCaseResult& c : report.cases)
      for (const BenchRun& r : c.runs)
        out << report.suite << "," << c.id << "," << r.request + 1 << "," << csv_field(r.text)
            << "," << r.seed << "," << r.reasoning_ok << "," << r.parser_ok << "," << r.update_ok
            << "," << r.stage << "," << csv_field(r.cause) << "," << csv_field(r.disturbance) << ","
            << r.expansions << "," << r.max_nodes << "," << r.ticks << "," << r.ms << ","
            << r.expected_ok << "," << csv_field(r.expected_disturbance) << "\n";
  return out.str();
}

// --- running ------------------------------------------------------------------------------------

struct BenchArgs {
  std::string suite = "all", out_json, csv, report, model, filter;
  bool speed = false;
  ReasoningArgs reasoning;
  std::uint64_t seed = 1;
  int runs = 1;
  bool json = false;
};

class Progress {
 public:
  explicit Progress(int total) : total_(total), live_(isatty(STDERR_FILENO) != 0) {}
  void step(const std::string& what) {
    ++done_;
    if (!live_) return;
    const int width = 30, filled = total_ ? width * done_ / total_ : width;
    std::cerr << "\r\033[K [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << done_ << "/"
              << total_ << " " << what.substr(0, 40) << std::flush;
  }
  void finish() {
    if (live_) std::cerr << "\r\033[K" << std::flush;
  }

 private:
  int total_, done_ = 0;
  bool live_;
};

struct Simulated {
  std::string disturbance;
  update::Result result;
  bool disturbed = false;  // the disturbance happened (its trigger came and it could apply)
  // The world at the end.
  map::SemanticMap final_map{};
};

// BTs Update in simulation on `goals` with one random disturbance of the case's kinds.
Simulated simulate(const BenchSuite& suite, const BenchCase& c, const std::vector<atl::Atom>& goals,
                   std::uint64_t seed, const BenchContext& ctx) {
  const world::Disturbance d =
      world::random_disturbance(suite.map, ctx.library, goals, seed, c.kinds);
  world::KinematicSimulator sim(suite.map, ctx.rules, {d}, seed);
  bt::Tree tree = update::initial_tree(ctx.library, goals);
  Simulated out{world::to_string(d), update::run(tree, sim, update::Task{ctx.library, goals},
                                                 update::Bounds{}, nullptr, nullptr)};
  out.disturbed = sim.pending_disturbances().empty();
  out.final_map = sim.observe();
  return out;
}

// Reasoning, the Parser and BTs Update on the request, each judged when the one before passed.
BenchRun run_stages(const BenchSuite& suite, const BenchCase& c, std::size_t index,
                    std::uint64_t seed, const BenchContext& ctx) {
  const auto started = std::chrono::steady_clock::now();
  const BenchRequest& q = c.requests[index];
  BenchRun r;
  r.request = static_cast<int>(index);
  r.text = q.text;
  r.seed = seed;
  auto done = [&](std::string stage, std::string cause) {
    r.stage = std::move(stage);
    r.cause = std::move(cause);
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
               .count();
    return r;
  };

  ReasoningArgs args = ctx.reasoning;
  args.request = q.text;
  args.no_ask = true;  // nobody to answer a question during a benchmark
  args.quiet = true;
  const reasoning::Reasoning thought = reason_steps(args, suite.map, ctx.library, ctx.parser);
  r.steps = thought.steps;
  r.answers = thought.answers;
  if (thought.failure) return done("reasoning", *thought.failure);
  const std::string steps = reasoning::numbered(thought.steps);
  std::string missing;
  for (const GoalSet& expected : q.goal_sets) {
    missing = first_unmentioned(steps, suite.map, expected);
    if (missing.empty()) break;
  }
  if (!missing.empty()) return done("reasoning", "the steps do not name " + missing);
  r.reasoning_ok = true;

  const parser::ParseResult parsed = ctx.parser.parse(steps, suite.map, ctx.library);
  r.keywords = parsed.keywords;
  const std::vector<atl::Atom> goals = goal_atoms(parsed);
  for (const auto& g : goals) r.goals.push_back(g.text());
  if (!parsed.errors.empty()) return done("parser", parsed.errors.front());
  const GoalSet got = goal_set(goals);
  if (std::none_of(q.goal_sets.begin(), q.goal_sets.end(),
                   [&](const GoalSet& want) { return right_goals(got, want, suite.map); })) {
    std::string want;
    for (const auto& g : *q.goal_sets.begin()) want += (want.empty() ? "" : "; ") + g;
    std::string have;
    for (const auto& g : got) have += (have.empty() ? "" : "; ") + g;
    return done("parser",
                "goals " + (have.empty() ? std::string("(none)") : have) + ", expected " + want);
  }
  r.parser_ok = true;

  const Simulated run = simulate(suite, c, goals, seed, ctx);
  r.disturbance = run.disturbance;
  r.verdict = update::to_string(run.result.verdict);
  r.expansions = run.result.expansions;
  r.max_nodes = run.result.max_nodes;
  r.ticks = run.result.ticks;
  r.update_ok = run.result.verdict == update::Verdict::Success;
  r.final_map = run.final_map;
  return done("update", r.update_ok ? "" : run.result.reason);
}

BenchRun run_request(const BenchSuite& suite, const BenchCase& c, std::size_t index,
                     std::uint64_t seed, const BenchContext& ctx) {
  BenchRun r = run_stages(suite, c, index, seed, ctx);
  const Simulated expected = simulate(suite, c, c.requests[index].first_goals, seed, ctx);
  r.expected_disturbance = expected.disturbance;
  r.expected_ok = expected.result.verdict == update::Verdict::Success;
  r.expected_disturbed = expected.disturbed;
  if (!r.expected_ok) r.expected_cause = expected.result.reason;
  return r;
}

// `--speed`: the Google Benchmark targets built beside this executable (bench/), each run with
// three repetitions; their medians as one table.
int speed(const BenchArgs& args) {
  std::error_code ec;
  const fs::path dir = fs::read_symlink("/proc/self/exe", ec).parent_path() / "bench";
  const std::pair<const char*, const char*> suites[] = {
      {"llmbt_bench_tick", "ticking a tree (ns per tick; per node: divide by the size)"},
      {"llmbt_bench_update", "BTs Update: a whole run, and one Expand+Insert, by goals/objects"},
      {"llmbt_bench_parser", "Parser per sentence, model load, steps to the first action"},
      {"llmbt_bench_perception", "recognition and the simulated camera per 320x240 frame"}};
  std::cout << std::left << std::setw(44) << "benchmark" << std::right << std::setw(14) << "median"
            << "  counters\n";
  for (const auto& [name, what] : suites) {
    const fs::path exe = dir / name;
    if (!fs::exists(exe))
      throw InputError(exe.string(), 0,
                       "not built: configure with -DLLMBT_BUILD_BENCHMARKS=ON (a build tree, not "
                       "an install)");
    std::string command = exe.string() +
                          " --benchmark_format=json --benchmark_repetitions=3"
                          " --benchmark_report_aggregates_only=true";
    if (!args.filter.empty()) command += " --benchmark_filter='" + args.filter + "'";
    FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
    if (!pipe) throw InputError(exe.string(), 0, "cannot start it");
    std::string out;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
      out.append(buffer, n);
    const int status = pclose(pipe);
    const auto j = nlohmann::json::parse(out, nullptr, false);
    const bool report = !j.is_discarded() && j.contains("benchmarks");
    if (!report && !args.filter.empty()) continue;  // nothing in it matches the filter
    if (status != 0 || !report)
      throw InputError(exe.string(), 0, "it failed or gave no Google Benchmark JSON");
    std::cout << "-- " << what << "\n";
    for (const auto& b : j["benchmarks"]) {
      if (b.value("aggregate_name", "") != "median") continue;
      std::string counters;
      for (const auto& [key, value] : b.items())
        if (value.is_number() && key != "real_time" && key != "cpu_time" && key != "iterations" &&
            key != "repetitions" && key != "repetition_index" && key != "threads" &&
            key != "family_index" && key != "per_family_instance_index") {
          std::ostringstream v;
          v << std::setprecision(4) << value.get<double>();
          counters += " " + key + "=" + v.str();
        }
      std::ostringstream t;
      t << std::fixed << std::setprecision(2) << b["real_time"].get<double>() << " "
        << b["time_unit"].get<std::string>();
      std::string label = b["run_name"].get<std::string>();
      std::cout << std::left << std::setw(44) << label << std::right << std::setw(14) << t.str()
                << " " << counters << "\n";
    }
  }
  return 0;
}

int bench(const BenchArgs& args) {
  if (args.speed) return speed(args);
  if (args.runs < 1 || args.runs > 100) throw InputError("--runs", 0, "expected 1 to 100");
  // A suite is a name in data/bench/ or a file of the same form.
  std::vector<std::string> paths;
  const fs::path bench_dir = fs::path(data_dir()) / "bench";
  if (args.suite == "all")
    paths = {(bench_dir / "cargo.yaml").string(), (bench_dir / "household.yaml").string()};
  else if (args.suite == "cargo" || args.suite == "household")
    paths = {(bench_dir / (args.suite + ".yaml")).string()};
  else if (args.suite.ends_with(".yaml"))
    paths = {args.suite};
  else
    throw InputError("--suite", 0,
                     "'" + args.suite + "' is no suite (cargo, household, all or a .yaml file)");

  const parser::Parser parser = load_parser(args.model.empty() ? default_model_dir() : args.model);
  const world::SimulatorConfig rules = load_world_rules();
  std::vector<BenchSuite> suites;
  int total = 0;
  for (const std::string& path : paths) {
    suites.push_back(load_bench_suite(path));
    for (const BenchCase& c : suites.back().cases)
      total += static_cast<int>(c.requests.size()) * args.runs;
  }
  const std::string writer = describe_writer(args.reasoning, parser);
  Progress progress(total);
  std::vector<BenchReport> reports;
  for (const BenchSuite& suite : suites) {
    const atl::Library library = atl::load_library(default_atl_path(suite.map));
    const BenchContext ctx{library, parser, rules, args.reasoning};
    BenchReport report;
    report.suite = suite.name;
    report.scene = suite.map.scene;
    report.map = suite.map;
    report.writer = writer;
    report.seed = args.seed;
    const std::string table = suite.map.robot.kind == map::RobotKind::FixedManipulator
                                  ? "Table II"
                                  : "Table III";  // the paper's: cargo, household
    report.title = table + ": " + suite.map.scene + ", Reasoning by " + writer +
                   ", one random disturbance per run, seed " + std::to_string(args.seed);
    for (const BenchCase& c : suite.cases) {
      BenchCaseResult result{c.id, c.title, {}};
      for (std::size_t i = 0; i < c.requests.size(); ++i)
        for (int k = 0; k < args.runs; ++k) {
          const std::uint64_t seed = args.seed + static_cast<std::uint64_t>(k) * 1000 + i;
          result.runs.push_back(run_request(suite, c, i, seed, ctx));
          progress.step(c.id + " #" + std::to_string(i + 1));
        }
      report.cases.push_back(std::move(result));
    }
    reports.push_back(std::move(report));
  }
  progress.finish();

  if (!args.csv.empty()) write_file_atomically(args.csv, to_csv(reports));
  if (!args.report.empty()) write_file_atomically(args.report, bench_report_html(reports));
  if (args.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& r : reports) j.push_back(to_json(r));
    std::cout << (reports.size() == 1 ? j[0] : j)
                     .dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
              << "\n";
    return 0;
  }
  for (const BenchReport& report : reports) {
    print_table(std::cout, report);
    std::ostringstream failures;
    print_failures(failures, report);
    if (!failures.str().empty()) std::cout << "failures:\n" << failures.str();
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

namespace {

// One run, folded: its steps, goals, disturbance and verdict, and the scene before and after
// it when `before_svg` is given.
std::string run_details_html(const BenchCaseResult& c, const BenchRun& r,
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
    body << scene_change_html(*before_svg, map_svg(*r.final_map, rules));
  body << "</details>";
  return body.str();
}

}  // namespace

std::string bench_report_html(const std::vector<BenchReport>& reports) {
  const map::ExtentRules rules = default_extent_rules();
  std::ostringstream body;
  body << "<h1>llmbt bench</h1><p class=\"sub\">Every request of <code>data/bench/</code> "
          "went through Reasoning, the Parser and BTs Update in simulation with one random "
          "disturbance. A stage is judged only when the one before it succeeded.</p>";
  for (const BenchReport& report : reports) {
    body << "<h2>" << escape_html(report.title) << "</h2><table><tr><th>case</th><th>Overall</th>"
         << "<th>Reasoning</th><th>Parser</th><th>BTs Update</th><th>BTs Update*</th>"
         << "<th>expansions</th>"
         << "<th>max nodes</th><th>ms/run</th></tr>";
    std::vector<std::string> labels;
    std::vector<std::vector<double>> shares;
    Tally all;
    auto row = [&](const std::string& name, const Tally& t) {
      const double n = std::max(t.runs, 1);
      body << "<tr><td>" << escape_html(name) << "</td><td>" << fraction(t.update, t.runs)
           << "</td><td>" << fraction(t.reasoning, t.runs) << "</td><td>"
           << fraction(t.parser, t.reasoning) << "</td><td>" << fraction(t.update, t.parser)
           << "</td><td>" << fraction(t.expected, t.runs) << "</td><td>" << std::fixed
           << std::setprecision(1) << t.expansions / n << "</td><td>" << t.max_nodes << "</td><td>"
           << t.ms / n << "</td></tr>";
    };
    for (const BenchCaseResult& c : report.cases) {
      Tally t;
      for (const BenchRun& r : c.runs) t.add(r), all.add(r);
      row(c.title, t);
      auto share = [](int s, int n) { return n ? static_cast<double>(s) / n : 0.0; };
      labels.push_back(c.title);
      shares.push_back({share(t.update, t.runs), share(t.reasoning, t.runs),
                        share(t.parser, t.reasoning), share(t.update, t.parser),
                        share(t.expected, t.runs)});
    }
    row("all", all);
    body << "</table><p class=\"sub\">" << kExpectedNote << "</p><p>Success per case:</p>"
         << bar_chart(labels, shares,
                      {"Overall", "Reasoning", "Parser", "BTs Update", "BTs Update*"});
    // A picture pair is some 100 kB: every run's would make a page of megabytes.
    body << "<h3>Runs</h3><p class=\"sub\">The scene before and after is shown for the first "
            "run of each case that reached BTs Update and for every run where it failed.</p>";
    const std::string before = map_svg(report.map, rules);
    for (const BenchCaseResult& c : report.cases) {
      bool first = true;
      for (const BenchRun& r : c.runs) {
        const bool pictured = r.final_map && (first || !r.update_ok);
        first = first && !r.final_map;
        body << run_details_html(c, r, pictured ? &before : nullptr, rules);
      }
    }
  }
  return html_page("llmbt bench", body.str());
}

BenchSuite load_bench_suite(const std::string& path) {
  return detail::yaml_errors_as_input(path, [&]() -> BenchSuite {
    const YAML::Node root = detail::read_yaml_file(path);
    if (!root.IsMap()) throw InputError(path, 1, "a bench suite is a mapping");
    BenchSuite s;
    s.name = fs::path(path).stem().string();
    s.map = map::read_map_file(scene_path(scalar(root, "scene", path)));
    const atl::Library library = atl::load_library(default_atl_path(s.map));
    const YAML::Node cases = root["cases"];
    if (!cases || !cases.IsSequence() || cases.size() == 0)
      throw InputError(path, line_of(root), "'cases' must be a list");
    for (const YAML::Node& cn : cases) {
      BenchCase c;
      c.id = scalar(cn, "id", path);
      c.title = scalar(cn, "title", path);
      for (const std::string& k : detail::read_strings(cn, "disturbances", path))
        c.kinds.push_back(kind_of(k, path, line_of(cn["disturbances"])));
      const YAML::Node requests = cn["requests"];
      if (!requests || !requests.IsSequence() || requests.size() == 0)
        throw InputError(path, line_of(cn), "'requests' must be a list");
      for (const YAML::Node& rn : requests) {
        BenchRequest q;
        q.text = scalar(rn, "text", path);
        q.line = line_of(rn);
        for (const std::string& g : detail::read_strings(rn, "goals", path)) {
          const std::vector<atl::Atom> atoms = atl::parse_atoms(g, path, line_of(rn["goals"]));
          for (const auto& a : atoms) library.check_goal(a, &s.map, path, line_of(rn["goals"]));
          if (q.goal_sets.empty()) q.first_goals = atoms;
          q.goal_sets.push_back(goal_set(atoms));
        }
        if (q.goal_sets.empty()) throw InputError(path, q.line, "a request needs a goal set");
        c.requests.push_back(std::move(q));
      }
      s.cases.push_back(std::move(c));
    }
    return s;
  });
}

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "The paper's Tables II and III: every request of data/bench/ through the pipeline");
  cmd->add_option("--suite", args->suite,
                  "cargo, household, all (data/bench/), or a cases file of the same form")
      ->capture_default_str();
  add_reasoning_options(cmd, args->reasoning);
  cmd->add_option("--seed", args->seed, "seed of the disturbances")->capture_default_str();
  cmd->add_option("--runs", args->runs, "runs per request, each with its own disturbance")
      ->capture_default_str();
  cmd->add_option("--model", args->model, "parser model directory (default: data/models/parser)");
  cmd->add_flag("--json", args->json, "print every run and the tables as JSON");
  cmd->add_option("--csv", args->csv, "also write one row per run to this CSV file");
  cmd->add_option("--report", args->report, "also write a self-contained HTML report");
  cmd->add_flag("--speed", args->speed,
                "the speed suite instead: tick, Expand+Insert, update runs, parsing, recognition, "
                "steps to the first action (Google Benchmark, medians of 3)");
  cmd->add_option("--filter", args->filter, "with --speed: only benchmarks matching this regex");
  cmd->callback([args] {
    if (const int code = bench(*args); code != 0) throw TaskFailed{code};
  });
}

}  // namespace llmbt::app
