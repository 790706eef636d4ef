// Property cases of BTs Update, as many as wanted: each seed makes a random
// world, goals and a disturbance (tests/random_world.hpp), runs BTs Update on it and checks the
// verdict against the reference planner (tests/property_oracle.hpp).
//
//   llmbt_property_soak SEED COUNT [--kind fixed|mobile|both] [--max-states N] [--out DIR]
//
// Prints one line per failing case and a summary line per robot kind. With --out, every failing
// case leaves DIR/<kind>_<seed>.xml (the map), DIR/<kind>_<seed>.trace.jsonl (the run's trace)
// and a line `llmbt run ...` that reproduces it. The data folder is $LLMBT_DATA, else the
// source tree's.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "property_oracle.hpp"
#include "random_world.hpp"

namespace {

namespace fs = std::filesystem;
using namespace llmbt_test;

struct Options {
  std::uint64_t seed = 0;
  std::uint64_t count = 0;
  std::vector<llmbt::map::RobotKind> kinds{llmbt::map::RobotKind::FixedManipulator,
                                           llmbt::map::RobotKind::MobileManipulator};
  llmbt::plan::Bounds bounds;
  std::string out;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "llmbt_property_soak: " << why
            << "\nusage: llmbt_property_soak SEED COUNT [--kind fixed|mobile|both] "
               "[--max-states N] [--out DIR]\n";
  std::exit(2);
}

std::uint64_t number(const std::string& text, const std::string& what) {
  std::size_t end = 0;
  try {
    const unsigned long long n = std::stoull(text, &end);
    if (end == text.size()) return n;
  } catch (const std::exception&) {
  }
  usage(what + " must be a whole number, not '" + text + "'");
}

Options parse(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() < 2) usage("SEED and COUNT are required");
  Options o;
  o.seed = number(args[0], "SEED");
  o.count = number(args[1], "COUNT");
  o.bounds.max_states = 5000;
  for (std::size_t i = 2; i < args.size(); i += 2) {
    if (i + 1 >= args.size()) usage(args[i] + " needs a value");
    const std::string& value = args[i + 1];
    if (args[i] == "--kind" && value == "fixed")
      o.kinds = {llmbt::map::RobotKind::FixedManipulator};
    else if (args[i] == "--kind" && value == "mobile")
      o.kinds = {llmbt::map::RobotKind::MobileManipulator};
    else if (args[i] == "--kind" && value != "both")
      usage("--kind is fixed, mobile or both");
    else if (args[i] == "--max-states")
      o.bounds.max_states = number(value, "--max-states");
    else if (args[i] == "--out")
      o.out = value;
    else if (args[i] != "--kind")
      usage("unknown option " + args[i]);
  }
  return o;
}

std::string data_dir() {
  const char* env = std::getenv("LLMBT_DATA");
  return env && *env ? env : LLMBT_DATA;
}

// Writes the case's map and the trace of its run into `dir`; returns the line that runs it.
std::string keep(const Oracle& oracle, const RandomCase& c, const Options& o) {
  fs::create_directories(o.out);
  const std::string stem =
      (fs::path(o.out) / (kind_name(c.kind) + "_" + std::to_string(c.seed))).string();
  std::ofstream(stem + ".xml") << llmbt::map::write_map(c.map);
  std::ofstream trace(stem + ".trace.jsonl");
  oracle.check(c, o.bounds, &trace);
  const std::string disturb = disturbances_text(c.disturbances);
  return "llmbt run --scene " + stem + ".xml --goals \"" + goals_text(c.goals) + "\"" +
         (disturb.empty() ? "" : " --disturb \"" + disturb + "\"") + " --seed " +
         std::to_string(c.seed) + "   # trace: " + stem + ".trace.jsonl";
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  try {
    const Oracle oracle(data_dir());
    bool all_good = true;
    for (llmbt::map::RobotKind kind : o.kinds) {
      Tally tally;
      for (std::uint64_t seed = o.seed; seed < o.seed + o.count; ++seed) {
        const RandomCase c = random_case(kind, seed);
        const CaseResult r = oracle.check(c, o.bounds);
        tally.add(r);
        if (r.verdict_class != CaseClass::Failure) continue;
        all_good = false;
        std::cout << describe(c, r) << std::endl;
        if (!o.out.empty()) std::cout << "  reproduce: " << keep(oracle, c, o) << std::endl;
      }
      std::cout << tally.summary(kind_name(kind)) << std::endl;
    }
    return all_good ? 0 : 1;
  } catch (const llmbt::InputError& e) {
    std::cerr << "llmbt_property_soak: " << e.what() << "\n";
    return 2;
  }
}
