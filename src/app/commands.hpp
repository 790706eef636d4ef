#pragma once
// The subcommands of `llmbt`, one registration function per module they serve. A command's
// callback throws llmbt::InputError for bad input; main() turns it into one line and exit 2.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "llmbt/parser/parser.hpp"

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
void add_parse_commands(CLI::App& app);

// The Parser with the model in `model_dir` and data/parser/keywords.yaml.
parser::Parser load_parser(const std::string& model_dir);
// A steps file, or standard input for "-"; InputError when unreadable, empty or over 1 MiB.
std::string read_steps(const std::string& file);
std::vector<atl::Atom> goal_atoms(const parser::ParseResult& result);
// Keywords, goals and errors, for a person.
std::string describe_parse(const parser::ParseResult& result);

// Writes `content` to `path` through a temporary file, so a failed write leaves an existing
// file untouched. Throws InputError when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace llmbt::app
