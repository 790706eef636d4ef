// `llmbt parse`: the Parser module on the command line (eval-parser is in
// parser_eval_command.cpp, train-parser in train_parser_command.cpp).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "llmbt/bt/render.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/update/expand.hpp"

namespace llmbt::app {
namespace fs = std::filesystem;

std::string read_steps(const std::string& file) {
  const std::string source = file == "-" ? "<stdin>" : file;
  std::ifstream opened;
  if (file != "-") {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw InputError(file, 0, "no such file");
    opened.open(file, std::ios::binary);
  }
  std::istream& in = file == "-" ? std::cin : opened;
  // One byte past the limit tells an overlong input, without reading all of it.
  std::string text(parser::kMostStepBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputError(source, 0, "cannot read the input");
  text.resize(static_cast<std::size_t>(in.gcount()));
  parser::check_steps(text, source);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(source, 1, "no steps (the input is empty)");
  return text;
}

std::string parse_json(const parser::ParseResult& result) {
  using Json = nlohmann::ordered_json;
  auto id = [](const std::optional<std::string>& v) { return v ? Json(*v) : Json(nullptr); };
  Json j;
  j["goals"] = Json::array();
  for (const auto& g : result.goals)
    j["goals"].push_back(Json{{"condition", g.condition.name},
                              {"target", id(g.target)},
                              {"destination", id(g.destination)},
                              {"location", id(g.location)},
                              {"text", g.condition.text()}});
  j["keywords"] = Json::array();
  for (const auto& k : result.keywords)
    j["keywords"].push_back({{"text", k.text}, {"label", k.role}});
  j["errors"] = result.errors;
  j["notes"] = result.notes;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string describe_parse(const parser::ParseResult& result) {
  std::string out = "keywords:";
  for (const auto& k : result.keywords) out += " [" + k.role + " " + k.text + "]";
  out += "\ngoals:";
  if (result.goals.empty()) out += " none";
  for (std::size_t i = 0; i < result.goals.size(); ++i)
    out += "\n  " + std::to_string(i + 1) + ". " + result.goals[i].condition.text();
  out += "\n";
  if (!result.errors.empty()) {
    out += "errors:\n";
    for (const auto& e : result.errors) out += "  " + e + "\n";
  }
  if (!result.notes.empty()) {
    out += "notes:\n";
    for (const auto& n : result.notes) out += "  " + n + "\n";
  }
  return out;
}

namespace {

struct ParseArgs {
  std::string map, steps, atl, model;
  bool json = false;
};

int parse(const ParseArgs& args) {
  const pipeline::Pipeline pipeline(resources(), map::read_map_file(args.map),
                                    {args.atl, args.model});
  const atl::Library& library = pipeline.library();
  const parser::ParseResult result = pipeline.parse(read_steps(args.steps));
  if (args.json) {
    std::cout << parse_json(result) << "\n";
  } else {
    std::cout << describe_parse(result);
    if (!result.goals.empty())
      std::cout << "initial tree:\n"
                << bt::to_text(update::initial_tree(library, parser::goal_atoms(result)));
  }
  if (!result.errors.empty()) {
    std::cerr << one_line("llmbt: parse: " + std::to_string(result.errors.size()) +
                          (result.errors.size() == 1 ? " problem" : " problems") +
                          " in the steps: " + result.errors.front())
              << "\n";
    return 1;
  }
  if (result.goals.empty()) {
    std::cerr << "llmbt: parse: the steps name no action the robot can do\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_parse_commands(CLI::App& app) {
  auto args = std::make_shared<ParseArgs>();
  CLI::App* cmd =
      app.add_subcommand("parse", "Descriptive steps -> keywords -> goal conditions (Parser)");
  cmd->add_option("--map", args->map, "the semantic map (XML)")->required();
  cmd->add_option("--steps", args->steps, "the steps: a file, or - for standard input")->required();
  cmd->add_option("--atl", args->atl, "ATL file (default: data/atl/<robot kind>.yaml)");
  cmd->add_option("--model", args->model, "model directory (default: data/models/parser)");
  cmd->add_flag("--json", args->json, "print goals, keywords and errors as JSON");
  cmd->callback([args] {
    if (const int code = parse(*args); code != 0) throw TaskFailed{code};
  });
}

}  // namespace llmbt::app
