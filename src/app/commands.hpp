#pragma once
// The subcommands of `llmbt`, one registration function per module they serve. A command's
// callback throws llmbt::InputError for bad input; main() turns it into one line and exit 2.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/parser.hpp"
#include "llmbt/pipeline/pipeline.hpp"
#include "llmbt/pipeline/resources.hpp"
#include "llmbt/pipeline/step_writers.hpp"
#include "llmbt/reasoning/reasoner.hpp"

namespace llmbt::app {

// Thrown by a command whose task failed after it reported why (a verdict that is not
// Success): main() exits with `exit_code`.
struct TaskFailed {
  int exit_code;
};

void add_atl_commands(CLI::App& app);
void add_bt_commands(CLI::App& app);
void add_map_commands(CLI::App& app);
void add_run_command(CLI::App& app);
void add_plan_command(CLI::App& app);
void add_parse_commands(CLI::App& app);
void add_parser_eval_command(CLI::App& app);
void add_train_parser_command(CLI::App& app);
void add_reason_command(CLI::App& app);
void add_perception_commands(CLI::App& app);
void add_recognition_eval_command(CLI::App& app);

// The data folder every command reads (pipeline::Resources::find(), found once).
const pipeline::Resources& resources();

// The Reasoning options of `reason` and `run --request`.
struct ReasoningArgs {
  std::string request, llm = "auto", record, replay;
  std::string format = "text";  // --llm-format: "text" or "json"
  double timeout_seconds = 60;
  bool no_ask = false;
  // A benchmark's run: nothing on stderr, and a model fault is this request's failure, not
  // the command's.
  bool quiet = false;
};
void add_reasoning_options(CLI::App* cmd, ReasoningArgs& args);
pipeline::WriterSettings writer_settings(const ReasoningArgs& args);
// "offline step writer (...)", or the model and where its answers come from.
std::string describe_writer(const ReasoningArgs& args, const pipeline::Pipeline& pipeline);
void add_bench_command(CLI::App& app);
// The steps for args.request through `pipeline`. A model fault ends the command (one line,
// TaskFailed{1}) unless args.quiet; an unclear request or steps that stay bad come back as
// `failure`.
reasoning::Reasoning reason_steps(const ReasoningArgs& args, const pipeline::Pipeline& pipeline);

// The goals of `--goals "On(a, b); Holding(c)"`, each checked against the ATL and the map:
// InputError naming --goals when one is malformed, unknown, of the wrong type, or none is given.
std::vector<atl::Atom> read_goals(const std::string& text, const atl::Library& library,
                                  const map::SemanticMap& map);

// A steps file, or standard input for "-"; InputError when unreadable, empty or over 1 MiB.
std::string read_steps(const std::string& file);
// Keywords, goals and errors, for a person.
std::string describe_parse(const parser::ParseResult& result);

// Writes `content` to `path` through a temporary file, so a failed write leaves an existing
// file untouched. Throws InputError when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace llmbt::app
