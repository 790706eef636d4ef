// `llmbt train-parser`: trains a new model for the Parser's keyword tagger through
// llmbt-train-parser, the one program that links libtorch.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "llmbt/error.hpp"

namespace llmbt::app {
namespace fs = std::filesystem;

namespace {

// Runs llmbt-train-parser (built beside llmbt when libtorch is installed) with the arguments
// given, defaulting --data and --out to the data directory and its shipped model.
[[noreturn]] void train_parser(std::vector<std::string> args) {
  std::error_code ec;
  const fs::path trainer =
      fs::read_symlink("/proc/self/exe", ec).parent_path() / "llmbt-train-parser";
  if (ec || !fs::is_regular_file(trainer, ec))
    throw InputError(
        "train-parser", 0,
        "llmbt-train-parser is not built: it needs libtorch (apt-get install libtorch-dev "
        "libopenblas0-openmp, then rebuild)");
  auto given = [&](const std::string& flag) {
    return std::any_of(args.begin(), args.end(),
                       [&](const auto& a) { return a == flag || a.rfind(flag + "=", 0) == 0; });
  };
  if (!given("--data")) args.insert(args.begin(), {"--data", resources().data_dir()});
  if (!given("--out"))
    args.insert(args.begin(),
                {"--out", resources().defaults(map::RobotKind::FixedManipulator).parser_model});
  std::vector<char*> argv{const_cast<char*>(trainer.c_str())};
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  execv(trainer.c_str(), argv.data());
  throw InputError(trainer.string(), 0, "cannot run it");
}

}  // namespace

void add_train_parser_command(CLI::App& app) {
  CLI::App* train = app.add_subcommand(
      "train-parser",
      "Train the keyword tagger with libtorch (runs llmbt-train-parser; --help for its options)");
  train->set_help_flag();
  train->prefix_command();
  train->callback([train] { train_parser(train->remaining()); });
}

}  // namespace llmbt::app
