// `llmbt reason` and the Reasoning part of `llmbt run --request`: a request and the map ->
// the steps a language model (or the offline step writer) gives, filtered and checked.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "data_dir.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/reasoning/offline_writer.hpp"
#include "llmbt/reasoning/openai_client.hpp"
#include "llmbt/reasoning/record_replay.hpp"

namespace llmbt::app {
namespace fs = std::filesystem;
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

// The writer the options ask for: the offline step writer, or a model (a server or a replay
// file, recorded when asked) behind the prompts. `keep` owns the models the writer uses.
std::unique_ptr<StepWriter> make_writer(const ReasoningArgs& args, const parser::Parser& parser,
                                        std::vector<std::unique_ptr<LanguageModel>>& keep) {
  const std::string data = data_dir();
  const bool offline =
      args.replay.empty() &&
      (args.llm == "offline" || (args.llm == "auto" && !std::getenv("LLMBT_LLM_URL")));
  if (offline && !args.record.empty())
    throw InputError("--record", 0, "the offline step writer uses no language model to record");
  if (offline && args.format == "json")
    throw InputError("--llm-format", 0, "the offline step writer answers in text only");
  UserPlaces users = load_user_places((fs::path(data) / "scenes" / "users.yaml").string());
  if (offline)
    return std::make_unique<OfflineStepWriter>(
        (fs::path(data) / "reasoning" / "offline.yaml").string(),
        parser.keywords().grounding_words(), std::move(users));
  if (!args.replay.empty()) {
    keep.push_back(std::make_unique<ReplayModel>(args.replay));
  } else {
    ClientSettings settings = settings_from_environment();
    settings.timeout_seconds = args.timeout_seconds;
    settings.deadline_seconds = std::max(settings.deadline_seconds, 3 * args.timeout_seconds);
    keep.push_back(std::make_unique<OpenAIClient>(std::move(settings)));
  }
  if (!args.record.empty())
    keep.push_back(std::make_unique<RecordingModel>(*keep.back(), args.record));
  Prompts prompts = load_prompts((fs::path(data) / "prompts").string());
  prompts.user_places = std::move(users);
  return std::make_unique<ModelStepWriter>(
      *keep.back(), std::move(prompts),
      args.format == "json" ? AnswerFormat::Json : AnswerFormat::Text);
}

}  // namespace

Reasoning reason_steps(const ReasoningArgs& args, const map::SemanticMap& map,
                       const atl::Library& library, const parser::Parser& parser) {
  const TextFilter filter(
      (fs::path(data_dir()) / "reasoning" / "filter.yaml").string(),
      [&](const std::string& w) { return parser.keywords().means_an_action(w); });
  ReasonHooks hooks;
  hooks.check = [&](const std::string& steps) -> std::optional<std::string> {
    parser::ParseResult parsed;
    try {
      parsed = parser.parse(steps, map, library, "the model's steps");
    } catch (const InputError& e) {  // a reply too large to read is the model's fault, not input
      return e.what();
    }
    if (!parsed.errors.empty()) return parsed.errors.front();
    if (parsed.goals.empty()) return "the steps name no action the robot can do";
    return std::nullopt;
  };
  hooks.ask = [&](const std::string& q) { return ask_user(q, args.no_ask); };
  try {
    std::vector<std::unique_ptr<LanguageModel>> models;
    const std::unique_ptr<StepWriter> writer = make_writer(args, parser, models);
    if (!args.quiet) std::cerr << "steps by " << writer->describe() << "\n";
    Reasoning r = reason(*writer, filter, args.request, map, hooks);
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

std::string describe_writer(const ReasoningArgs& args, const parser::Parser& parser) {
  std::vector<std::unique_ptr<LanguageModel>> models;
  return make_writer(args, parser, models)->describe();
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
    const map::SemanticMap map = map::read_map_file(scene_path(args->map));
    const atl::Library library =
        atl::load_library(args->atl.empty() ? default_atl_path(map) : args->atl);
    const parser::Parser parser =
        load_parser(args->model.empty() ? default_model_dir() : args->model);
    const Reasoning r = reason_steps(args->reasoning, map, library, parser);
    if (r.failure) {
      std::cerr << one_line("llmbt: " + *r.failure) << "\n";
      throw TaskFailed{1};
    }
    std::cout << numbered(r.steps);
  });
}

}  // namespace llmbt::app
