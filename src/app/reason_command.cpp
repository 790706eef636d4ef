// `llmbt reason` and the Reasoning part of `llmbt run --request`: a request and the map ->
// the steps a language model (or the offline step writer) gives, filtered and checked.
#include <unistd.h>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/reasoning/language_model.hpp"

namespace llmbt::app {
using namespace reasoning;

void add_reasoning_options(CLI::App* cmd, ReasoningArgs& args) {
  cmd->add_option("--llm", args.llm,
                  "who writes the steps: openai (an OpenAI-compatible server, LLMBT_LLM_URL), "
                  "offline (no model: direct requests only), auto (openai when LLMBT_LLM_URL is "
                  "set)")
      ->check(CLI::IsMember({"auto", "openai", "offline"}))
      ->capture_default_str();
  auto* record = cmd->add_option("--record", args.record,
                                 "append every exchange with the model to FILE (JSON lines)");
  auto* replay =
      cmd->add_option("--replay", args.replay, "answer from a --record FILE instead of a server");
  record->excludes(replay);
  replay->excludes(record);
  cmd->add_option("--llm-format", args.format,
                  "what the model answers in: text (numbered steps), or json (a JSON object "
                  "under a schema, as response_format where the server takes it)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  cmd->add_option("--llm-timeout", args.timeout_seconds, "seconds to wait for one reply")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--no-ask", args.no_ask,
                "never ask the user back: an unclear request fails with the question");
}

namespace {

// The user's one-line answer to a question, when someone can be asked.
std::optional<std::string> ask_user(const std::string& question, bool no_ask) {
  if (no_ask || !isatty(STDIN_FILENO)) return std::nullopt;
  std::cerr << "llmbt asks: " << question << "\n> " << std::flush;
  std::string answer;
  if (!std::getline(std::cin, answer) || answer.find_first_not_of(" \t") == std::string::npos)
    return std::nullopt;
  return answer.substr(0, 2000);
}

}  // namespace

pipeline::WriterSettings writer_settings(const ReasoningArgs& args) {
  pipeline::WriterSettings s;
  s.llm = args.llm;
  s.record = args.record;
  s.replay = args.replay;
  s.json_format = args.format == "json";
  s.timeout_seconds = args.timeout_seconds;
  return s;
}

Reasoning reason_steps(const ReasoningArgs& args, const pipeline::Pipeline& pipeline) {
  try {
    const pipeline::OwnedStepWriter writer = pipeline::make_step_writer(
        resources(), pipeline.map().robot.kind, writer_settings(args), pipeline.parser());
    if (!args.quiet) std::cerr << "steps by " << writer->describe() << "\n";
    Reasoning r = pipeline.reason(args.request, *writer,
                                  [&](const std::string& q) { return ask_user(q, args.no_ask); });
    if (!args.quiet)
      for (const auto& note : r.notes) std::cerr << "reasoning: " << note << "\n";
    return r;
  } catch (const ModelError& e) {
    if (args.quiet) {
      Reasoning r;
      r.failure = std::string("language model: ") + e.what();
      return r;
    }
    std::cerr << one_line(std::string("llmbt: language model: ") + e.what()) << "\n";
    throw TaskFailed{1};
  }
}

std::string describe_writer(const ReasoningArgs& args, const pipeline::Pipeline& pipeline) {
  return pipeline::make_step_writer(resources(), pipeline.map().robot.kind, writer_settings(args),
                                    pipeline.parser())
      ->describe();
}

void add_reason_command(CLI::App& app) {
  struct Args {
    std::string map, atl, model;
    ReasoningArgs reasoning;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("reason", "Ask for the descriptive steps of a request (Reasoning only)");
  cmd->add_option("--map", args->map, "semantic map (a scene name or a map file)")->required();
  cmd->add_option("--request", args->reasoning.request, "what the user asks, in plain language")
      ->required();
  cmd->add_option("--atl", args->atl, "ATL the steps are checked against");
  cmd->add_option("--model", args->model, "parser model directory the steps are checked with");
  add_reasoning_options(cmd, args->reasoning);
  cmd->callback([args] {
    const pipeline::Pipeline pipeline(resources(),
                                      map::read_map_file(resources().scene_path(args->map)),
                                      {args->atl, args->model});
    const Reasoning r = reason_steps(args->reasoning, pipeline);
    if (r.failure) {
      std::cerr << one_line("llmbt: " + *r.failure) << "\n";
      throw TaskFailed{1};
    }
    std::cout << numbered(r.steps);
  });
}

}  // namespace llmbt::app
