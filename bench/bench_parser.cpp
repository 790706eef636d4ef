// Parser speed: one sentence through the tagger (WordPiece + the encoder) and through the whole
// Parser (tagger + keyword parsing), and the time to load a model, for the shipped model and for
// a DistilBERT-sized encoder (6 layers, 768 hidden, 12 heads, random weights): what the paper's
// fine-tuned model would cost on the same machine.
//
//   build/bench/llmbt_bench_parser --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

#include "llmbt/atl/atl.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/parser/parser.hpp"
#include "llmbt/update/update_loop.hpp"
#include "llmbt/world/simulator.hpp"

namespace {
namespace fs = std::filesystem;
using namespace llmbt;

const std::string kData = LLMBT_DATA;
const std::string kModel = kData + "/models/parser";
const std::string kSentence = "2. Then put the red ball on position 2 of layer 1.";

void BM_ShippedTagSentence(benchmark::State& state) {
  const parser::Tagger tagger = parser::Tagger::load(kModel);
  for (auto _ : state) benchmark::DoNotOptimize(tagger.tag(kSentence));
}
BENCHMARK(BM_ShippedTagSentence)->Unit(benchmark::kMicrosecond);

void BM_ShippedParseSentence(benchmark::State& state) {
  const parser::Parser parser(parser::Tagger::load(kModel),
                              parser::KeywordParser(kData + "/parser/keywords.yaml"));
  const map::SemanticMap map = map::read_map_file(kData + "/scenes/cargo_sorting.xml");
  const atl::Library library = atl::load_library(kData + "/atl/fixed_manipulator.yaml");
  for (auto _ : state) benchmark::DoNotOptimize(parser.parse(kSentence, map, library));
}
BENCHMARK(BM_ShippedParseSentence)->Unit(benchmark::kMicrosecond);

// Steps to the first action: parse the fetch-the-juice steps, build the initial tree and run
// BTs Update in the household simulator until the first action starts (the tick count found
// once, untimed, by watching for it).
class FirstAction : public update::Observer {
 public:
  void on_tick(std::uint64_t tick, const bt::Tree&, const std::string& action) override {
    if (!action.empty() && !tick_) tick_ = tick;
  }
  std::uint64_t tick() const { return tick_; }

 private:
  std::uint64_t tick_ = 0;
};

void BM_StepsToFirstAction(benchmark::State& state) {
  const parser::Parser parser(parser::Tagger::load(kModel),
                              parser::KeywordParser(kData + "/parser/keywords.yaml"));
  const map::SemanticMap map = map::read_map_file(kData + "/scenes/household_service.xml");
  const atl::Library library = atl::load_library(kData + "/atl/mobile_manipulator.yaml");
  std::ifstream in(kData + "/examples/steps_fetch_juice.txt");
  const std::string steps((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto first_action = [&](update::Bounds bounds, update::Observer* watch) {
    std::vector<atl::Atom> goals;
    for (const auto& g : parser.parse(steps, map, library).goals) goals.push_back(g.condition);
    bt::Tree tree = update::initial_tree(library, goals);
    world::KinematicSimulator sim(map);
    return update::run(tree, sim, update::Task{library, goals}, bounds, nullptr, watch);
  };
  FirstAction watch;
  first_action({}, &watch);
  update::Bounds until_first;
  until_first.max_ticks = watch.tick();
  for (auto _ : state) benchmark::DoNotOptimize(first_action(until_first, nullptr));
  state.counters["ticks"] = static_cast<double>(watch.tick());
}
BENCHMARK(BM_StepsToFirstAction)->Unit(benchmark::kMillisecond);

void BM_ShippedLoad(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(parser::Tagger::load(kModel));
}
BENCHMARK(BM_ShippedLoad)->Unit(benchmark::kMillisecond);

parser::ModelConfig distilbert_size() {
  parser::ModelConfig c;
  c.model_type = "bert";  // same computation; BERT's tensor names
  c.vocab_size = 30522;
  c.hidden_size = 768;
  c.num_layers = 6;
  c.num_heads = 12;
  c.intermediate_size = 3072;
  c.max_positions = 512;
  for (int i = 0; i <= static_cast<int>(parser::Label::ILocation); ++i)
    c.labels.push_back(parser::to_string(static_cast<parser::Label>(i)));
  return c;
}

// The pieces of kSentence under the shipped vocabulary, as ids a 30522-piece model accepts.
std::vector<int> sentence_ids() {
  const parser::Tagger tagger = parser::Tagger::load(kModel);
  return tagger.tokenizer().encode_words(parser::basic_tokenize(kSentence, false)).ids;
}

void BM_DistilBertSizeSentence(benchmark::State& state) {
  const auto model = parser::TokenClassifier::random(distilbert_size(), 1);
  const std::vector<int> ids = sentence_ids();
  state.counters["pieces"] = static_cast<double>(ids.size());
  for (auto _ : state) benchmark::DoNotOptimize(model.logits(ids));
}
BENCHMARK(BM_DistilBertSizeSentence)->Unit(benchmark::kMillisecond);

void BM_DistilBertSizeLoad(benchmark::State& state) {
  const fs::path dir = fs::temp_directory_path() / "llmbt_bench_distilbert_size";
  fs::create_directories(dir);
  parser::TokenClassifier::random(distilbert_size(), 1).save(dir.string());
  for (auto _ : state) benchmark::DoNotOptimize(parser::TokenClassifier::load(dir.string()));
  fs::remove_all(dir);
}
BENCHMARK(BM_DistilBertSizeLoad)->Unit(benchmark::kMillisecond);

void BM_ShippedSentenceLogits(benchmark::State& state) {
  const parser::Tagger tagger = parser::Tagger::load(kModel);
  const std::vector<int> ids = sentence_ids();
  state.counters["pieces"] = static_cast<double>(ids.size());
  for (auto _ : state) benchmark::DoNotOptimize(tagger.model().logits(ids));
}
BENCHMARK(BM_ShippedSentenceLogits)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
