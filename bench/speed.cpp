// llmbt_speed [--filter REGEX]: the speed suite. Runs each Google Benchmark target built beside
// it (tick, BTs Update, Parser, perception, worlds) with three repetitions and prints their medians
// and counters as one table. Times are measured here, never asserted in tests.
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;

int fail(const std::string& what) {
  std::cerr << "llmbt_speed: " << what << "\n";
  return 2;
}

int speed(const std::string& filter) {
  std::error_code ec;
  const fs::path dir = fs::read_symlink("/proc/self/exe", ec).parent_path();
  const std::pair<const char*, const char*> suites[] = {
      {"llmbt_bench_tick", "ticking a tree (ns per tick; per node: divide by the size)"},
      {"llmbt_bench_update", "BTs Update: a whole run, and one Expand+Insert, by goals/objects"},
      {"llmbt_bench_parser", "Parser per sentence, model load, steps to the first action"},
      {"llmbt_bench_perception",
       "recognition per frame (320x240, 640x480, 100k unorganized points) and the camera"},
      {"llmbt_bench_world",
       "a task in the kinematic and the physics world (0 cargo, 1 household): ms per task, "
       "simulated s per wall s"}};
  std::cout << std::left << std::setw(44) << "benchmark" << std::right << std::setw(14) << "median"
            << "  counters\n";
  for (const auto& [name, what] : suites) {
    const fs::path exe = dir / name;
    if (!fs::exists(exe)) return fail(exe.string() + ": not built beside llmbt_speed");
    std::string command = exe.string() +
                          " --benchmark_format=json --benchmark_repetitions=3"
                          " --benchmark_report_aggregates_only=true";
    if (!filter.empty()) command += " --benchmark_filter='" + filter + "'";
    FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
    if (!pipe) return fail(exe.string() + ": cannot start it");
    std::string out;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
      out.append(buffer, n);
    const int status = pclose(pipe);
    const auto j = nlohmann::json::parse(out, nullptr, false);
    const bool report = !j.is_discarded() && j.contains("benchmarks");
    if (!report && !filter.empty()) continue;  // nothing in it matches the filter
    if (status != 0 || !report)
      return fail(exe.string() + ": it failed or gave no Google Benchmark JSON");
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

}  // namespace

int main(int argc, char** argv) {
  const std::string usage = "usage: llmbt_speed [--filter REGEX]";
  if (argc == 3 && std::string(argv[1]) == "--filter") {
    const std::string filter = argv[2];
    if (filter.find('\'') != std::string::npos) return fail("a filter cannot hold a quote");
    return speed(filter);
  }
  if (argc == 1) return speed("");
  return fail(usage);
}
