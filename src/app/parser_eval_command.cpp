// `llmbt eval-parser`: how well the Parser's model does, on its test split and on hand-written
// step lists.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "commands.hpp"
#include "llmbt/bt/render.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/parser/evaluation.hpp"
#include "llmbt/update/expand.hpp"

namespace llmbt::app {
namespace fs = std::filesystem;

namespace {

struct EvalArgs {
  std::string model, eval_dir;
  bool json = false, verbose = false;
};

std::vector<std::string> texts(const std::vector<atl::Atom>& atoms) {
  std::vector<std::string> out;
  out.reserve(atoms.size());
  for (const auto& a : atoms) out.push_back(a.text());
  return out;
}

std::string percent(int right, int all) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f%%", all == 0 ? 0.0 : 100.0 * right / all);
  return buffer;
}

using Json = nlohmann::ordered_json;

// Maps and their robot's ATL, each read once.
class Scenes {
 public:
  const std::pair<map::SemanticMap, atl::Library>& operator()(const std::string& path) {
    auto it = scenes_.find(path);
    if (it == scenes_.end()) {
      map::SemanticMap m = map::read_map_file(path);
      atl::Library lib = resources().library(m.robot.kind);
      it = scenes_.emplace(path, std::make_pair(std::move(m), std::move(lib))).first;
    }
    return it->second;
  }

 private:
  std::map<std::string, std::pair<map::SemanticMap, atl::Library>> scenes_;
};

// The corpus the model was trained on, from its training.json (the defaults without one), so
// that its test split is the one the model never saw.
parser::CorpusOptions training_corpus(const std::string& model_dir) {
  parser::CorpusOptions options;
  const std::string path = (fs::path(model_dir) / "training.json").string();
  std::ifstream record(path);
  if (!record) return options;
  const Json j = Json::parse(record, nullptr, false);
  try {
    if (j.is_object() && j.contains("corpus") && j.contains("seed"))
      options = {j["seed"].get<std::uint64_t>(), j["corpus"]["train"].get<int>(),
                 j["corpus"]["dev"].get<int>(), j["corpus"]["test"].get<int>()};
  } catch (const nlohmann::json::exception&) {
    throw InputError(path, 0, "seed and corpus.train/dev/test must be whole numbers");
  }
  return options;
}

struct SplitScore {
  int answers = 0, exact = 0;
  std::map<std::string, parser::LabelScore> labels;
  std::vector<std::string> failures;  // the first few, as tagged words
};

SplitScore score_test_split(const parser::Parser& parser, const parser::Corpus& corpus,
                            const std::string& data, Scenes& scenes) {
  std::map<std::string, std::string> scene_files;  // scene attribute -> file
  for (const auto& entry : fs::directory_iterator(fs::path(data) / "scenes"))
    if (entry.path().extension() == ".xml")
      scene_files[map::read_map_file(entry.path().string()).scene] = entry.path().string();
  SplitScore score;
  std::vector<std::vector<parser::Label>> gold, predicted;
  for (const parser::Example& e : corpus.test) {
    const parser::TaggedText tagged = parser.tagger().tag(e.text);
    if (tagged.words != e.words)
      throw std::logic_error("eval-parser: the tagger split a generated answer differently");
    gold.push_back(e.labels);
    predicted.push_back(tagged.labels);
    const auto& [map, library] = scenes(scene_files.at(e.scene));
    const parser::ParseResult r = parser.parse(e.text, map, library);
    const bool right = parser::goals_right(parser::intended_goals(e), parser::has_unknown_step(e),
                                           texts(parser::goal_atoms(r)), !r.errors.empty());
    ++score.answers;
    score.exact += right;
    if (!right && score.failures.size() < 10) {
      std::string shown;
      for (std::size_t i = 0; i < tagged.words.size(); ++i)
        shown +=
            (i > 0 && tagged.lines[i] != tagged.lines[i - 1] ? "\n    " : " ") + tagged.words[i] +
            (tagged.labels[i] == parser::Label::O ? "" : "/" + parser::to_string(tagged.labels[i]));
      score.failures.push_back(shown);
    }
  }
  score.labels = parser::label_scores(gold, predicted);
  return score;
}

// One JSON entry per file: lists, exact, and what came out wrong; `failures` gets the same
// for a person.
Json score_hand_written(const parser::Parser& parser, const std::vector<std::string>& files,
                        const std::string& data, Scenes& scenes, std::string& failures) {
  auto joined = [](const std::vector<std::string>& goals) {
    std::string out;
    for (const auto& g : goals) out += (out.empty() ? "" : "; ") + g;
    return out;
  };
  Json sets = Json::array();
  for (const auto& file : files) {
    const parser::EvalSet set = parser::read_eval_set(file);
    const auto& [map, library] = scenes((fs::path(data) / set.scene).string());
    int right = 0;
    Json wrong = Json::array();
    for (const parser::EvalList& list : set.lists) {
      const parser::ParseResult r = parser.parse(list.steps, map, library);
      const auto want = texts(list.goals), got = texts(parser::goal_atoms(r));
      if (parser::goals_right(want, list.expect_errors, got, !r.errors.empty())) {
        ++right;
        continue;
      }
      failures += "  " + list.id + " (" + file + ":" + std::to_string(list.line) +
                  ")\n    want: " + joined(want) + (list.expect_errors ? " + errors" : "") +
                  "\n    got:  " + joined(got) + "\n";
      for (const auto& e : r.errors) failures += "    error: " + e + "\n";
      wrong.push_back({{"id", list.id}, {"want", want}, {"got", got}, {"errors", r.errors}});
    }
    sets.push_back({{"file", file},
                    {"scene", set.scene},
                    {"lists", set.lists.size()},
                    {"exact", right},
                    {"wrong", wrong}});
  }
  return sets;
}

// The parser_*.yaml files of a folder, in name order.
std::vector<std::string> eval_files(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".yaml" &&
        entry.path().stem().string().rfind("parser_", 0) == 0)
      files.push_back(entry.path().string());
  if (ec || files.empty()) throw InputError(dir, 0, "no parser_*.yaml evaluation files");
  std::sort(files.begin(), files.end());
  return files;
}

int eval_parser(const EvalArgs& args) {
  const std::string data = resources().data_dir();
  // One model for the scenes of both robot kinds: the fixed arm's files name it.
  const pipeline::RobotDefaults& robot_files =
      resources().defaults(map::RobotKind::FixedManipulator);
  const std::string model_dir = args.model.empty() ? robot_files.parser_model : args.model;
  const parser::Parser parser(parser::Tagger::load(model_dir),
                              parser::KeywordParser(robot_files.keywords));
  const std::vector<std::string> files =
      eval_files(args.eval_dir.empty() ? (fs::path(data) / "eval").string() : args.eval_dir);
  const parser::CorpusOptions corpus_options = training_corpus(model_dir);
  const parser::Corpus corpus =
      parser::CorpusGenerator((fs::path(data) / "parser" / "corpus.yaml").string(), data)
          .generate(corpus_options);

  Scenes scenes;
  const SplitScore split = score_test_split(parser, corpus, data, scenes);
  std::string failures;
  const Json hand_written = score_hand_written(parser, files, data, scenes, failures);

  if (args.json) {
    Json report;
    report["model"] = model_dir;
    report["test_split"] = {
        {"answers", split.answers}, {"seed", corpus_options.seed}, {"exact", split.exact}};
    for (const auto& [label, s] : split.labels)
      report["test_split"]["labels"][label] = {
          {"precision", s.precision()}, {"recall", s.recall()}, {"f1", s.f1()}};
    report["hand_written"] = hand_written;
    std::cout << report.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  std::printf("generated test split: %d answers (corpus seed %llu)\n", split.answers,
              static_cast<unsigned long long>(corpus_options.seed));
  std::printf("  %-14s %9s %7s %7s\n", "label", "precision", "recall", "F1");
  for (const auto& [label, s] : split.labels)
    if (label != "all")
      std::printf("  %-14s %9.4f %7.4f %7.4f\n", label.c_str(), s.precision(), s.recall(), s.f1());
  const auto& all = split.labels.at("all");
  std::printf("  %-14s %9.4f %7.4f %7.4f\n", "all (micro)", all.precision(), all.recall(),
              all.f1());
  std::printf("  exact goal sets: %d/%d (%s)\n", split.exact, split.answers,
              percent(split.exact, split.answers).c_str());
  std::printf("hand-written step lists (never trained on):\n");
  int hand_right = 0, hand_all = 0;
  for (const auto& set : hand_written) {
    const int right = set["exact"].get<int>(), lists = set["lists"].get<int>();
    hand_right += right;
    hand_all += lists;
    std::printf("  %-40s %d/%d exact (%s)\n", set["file"].get<std::string>().c_str(), right, lists,
                percent(right, lists).c_str());
  }
  std::printf("  total: %d/%d exact (%s)\n", hand_right, hand_all,
              percent(hand_right, hand_all).c_str());
  if (args.verbose) {
    for (const auto& f : split.failures) std::cout << "wrong in the test split:\n   " << f << "\n";
    if (!failures.empty()) std::cout << "wrong:\n" << failures;
  }
  return 0;
}

}  // namespace

void add_parser_eval_command(CLI::App& app) {
  auto eval = std::make_shared<EvalArgs>();
  CLI::App* eval_cmd = app.add_subcommand(
      "eval-parser",
      "Label F1 on the generated test split, exact goal sets there and on data/eval/");
  eval_cmd->add_option("--model", eval->model, "model directory (default: data/models/parser)");
  eval_cmd->add_option("--eval-dir", eval->eval_dir,
                       "folder of parser_*.yaml lists (default: data/eval)");
  eval_cmd->add_flag("--json", eval->json, "print the scores as JSON");
  eval_cmd->add_flag("--verbose,-v", eval->verbose, "list every step list that came out wrong");
  eval_cmd->callback([eval] { eval_parser(*eval); });
}

}  // namespace llmbt::app
