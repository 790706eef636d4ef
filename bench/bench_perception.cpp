// Recognition per frame and the simulated camera, on random cargo scenes at the shipped
// resolution (data/perception/camera.yaml, 320x240):
//   build/bench/llmbt_bench_perception --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "llmbt/map/map_xml.hpp"
#include "llmbt/perception/camera.hpp"
#include "llmbt/perception/recognizer.hpp"
#include "llmbt/perception/scene_sampler.hpp"

namespace {

using namespace llmbt::perception;

std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

struct Setup {
  Catalog catalog = load_catalog(data("perception/catalog.yaml"));
  Camera camera{load_camera_settings(data("perception/camera.yaml")), catalog};
  Recognizer recognizer{load_recognizer_settings(data("perception/recognizer.yaml")), catalog};
  llmbt::map::SemanticMap places = llmbt::map::read_map_file(data("scenes/cargo_sorting.xml"));
  std::vector<llmbt::map::SemanticMap> scenes;
  std::vector<PointCloud> clouds;
  Setup() {
    const Sampling s = load_sampling(data("perception/eval_cargo.yaml"));
    for (std::uint64_t seed = 1; seed <= 16; ++seed) {
      scenes.push_back(sample_scene(places, s, seed));
      clouds.push_back(camera.capture(scenes.back(), camera.pose_for(scenes.back()), seed));
    }
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void BM_RecognizeFrame(benchmark::State& state) {
  const Setup& s = setup();
  std::size_t i = 0, objects = 0;
  for (auto _ : state) {
    const Recognition r = s.recognizer.recognize(s.clouds[i++ % s.clouds.size()], s.places);
    objects += r.objects.size();
    benchmark::DoNotOptimize(objects);
  }
  state.counters["objects/frame"] =
      benchmark::Counter(static_cast<double>(objects) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_RecognizeFrame)->Unit(benchmark::kMillisecond);

void BM_CameraFrame(benchmark::State& state) {
  const Setup& s = setup();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& scene = s.scenes[i % s.scenes.size()];
    benchmark::DoNotOptimize(s.camera.capture(scene, s.camera.pose_for(scene), ++i));
  }
}
BENCHMARK(BM_CameraFrame)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
