// Recognition per frame and the simulated camera, on random cargo scenes, at the shipped
// resolution (data/perception/camera.yaml) and at 320x240 and 640x480 whatever it ships, and on
// unorganized clouds of 100k points (a 640x480 frame's points, a random 100k of them, shuffled).
// Each recognition reports its stage times (ms a frame, mean) and points in and kept:
//   build/bench/llmbt_bench_perception --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "llmbt/map/map_xml.hpp"
#include "llmbt/perception/camera.hpp"
#include "llmbt/perception/recognizer.hpp"
#include "llmbt/perception/scene_sampler.hpp"

namespace {

using namespace llmbt::perception;

std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

constexpr std::uint64_t kScenes = 16;
constexpr std::size_t kUnorganizedPoints = 100000;

// 0 x 0: the shipped resolution.
struct Setup {
  Catalog catalog = load_catalog(data("perception/catalog.yaml"));
  Camera camera;
  Recognizer recognizer{load_recognizer_settings(data("perception/recognizer.yaml")), catalog};
  llmbt::map::SemanticMap places = llmbt::map::read_map_file(data("scenes/cargo_sorting.xml"));
  std::vector<llmbt::map::SemanticMap> scenes;
  std::vector<PointCloud> clouds;

  Setup(int width, int height) : camera(settings(width, height), catalog) {
    const Sampling s = load_sampling(data("perception/eval_cargo.yaml"));
    for (std::uint64_t seed = 1; seed <= kScenes; ++seed) {
      scenes.push_back(sample_scene(places, s, seed));
      clouds.push_back(camera.capture(scenes.back(), camera.pose_for(scenes.back()), seed));
    }
  }

  static CameraSettings settings(int width, int height) {
    CameraSettings c = load_camera_settings(data("perception/camera.yaml"));
    if (width > 0) c.width = width, c.height = height;
    return c;
  }
};

const Setup& setup(int width, int height) {
  static std::map<std::pair<int, int>, Setup> made;
  auto it = made.find({width, height});
  if (it == made.end())
    it = made.emplace(std::piecewise_construct, std::forward_as_tuple(width, height),
                      std::forward_as_tuple(width, height))
             .first;
  return it->second;
}

// A random `n` of a cloud's valid points, in random order, as an unorganized cloud.
PointCloud unorganized(const PointCloud& frame, std::size_t n, std::uint64_t seed) {
  PointCloud out;
  out.origin = frame.origin;
  std::copy_if(frame.points.begin(), frame.points.end(), std::back_inserter(out.points),
               [](const Point& p) { return p.valid(); });
  std::mt19937_64 rng(seed);
  std::shuffle(out.points.begin(), out.points.end(), rng);
  out.points.resize(std::min(n, out.points.size()));
  out.width = static_cast<std::uint32_t>(out.points.size());
  return out;
}

void recognize(benchmark::State& state, const std::vector<PointCloud>& clouds, const Setup& s,
               const Recognizer& recognizer) {
  std::size_t i = 0;
  double objects = 0, input = 0, kept = 0;
  StageTimes sum;
  for (auto _ : state) {
    const Recognition r = recognizer.recognize(clouds[i++ % clouds.size()], s.places);
    objects += static_cast<double>(r.objects.size());
    input += static_cast<double>(r.input_points);
    kept += static_cast<double>(r.kept_points);
    for (auto [total, part] : {std::pair{&sum.crop, r.times.crop},
                               {&sum.voxel, r.times.voxel},
                               {&sum.planes, r.times.planes},
                               {&sum.clusters, r.times.clusters},
                               {&sum.fitting, r.times.fitting}})
      *total += part;
    benchmark::DoNotOptimize(objects);
  }
  const auto per_frame = [&](double v) { return benchmark::Counter(v / state.iterations()); };
  state.counters["objects"] = per_frame(objects);
  state.counters["points_in"] = per_frame(input);
  state.counters["points_kept"] = per_frame(kept);
  state.counters["crop_ms"] = per_frame(sum.crop);
  state.counters["voxel_ms"] = per_frame(sum.voxel);
  state.counters["planes_ms"] = per_frame(sum.planes);
  state.counters["clusters_ms"] = per_frame(sum.clusters);
  state.counters["fitting_ms"] = per_frame(sum.fitting);
}

// Args: width, height (0, 0: as shipped), voxel leaf in mm (0: as shipped). 640x480 with the
// former 3 mm leaf is the baseline the shipped leaf is measured against.
void BM_RecognizeFrame(benchmark::State& state) {
  const Setup& s = setup(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  if (state.range(2) == 0) return recognize(state, s.clouds, s, s.recognizer);
  RecognizerSettings leaf = load_recognizer_settings(data("perception/recognizer.yaml"));
  leaf.voxel_leaf = static_cast<double>(state.range(2)) / 1000;
  recognize(state, s.clouds, s, Recognizer(leaf, s.catalog));
}
BENCHMARK(BM_RecognizeFrame)
    ->ArgNames({"width", "height", "leaf_mm"})
    ->Args({0, 0, 0})
    ->Args({320, 240, 0})
    ->Args({640, 480, 0})
    ->Args({640, 480, 3})
    ->Unit(benchmark::kMillisecond);

void BM_RecognizeUnorganized100k(benchmark::State& state) {
  const Setup& s = setup(640, 480);
  static const std::vector<PointCloud> clouds = [&s] {
    std::vector<PointCloud> c;
    for (std::size_t i = 0; i < s.clouds.size(); ++i)
      c.push_back(unorganized(s.clouds[i], kUnorganizedPoints, i + 1));
    return c;
  }();
  recognize(state, clouds, s, s.recognizer);
}
BENCHMARK(BM_RecognizeUnorganized100k)->Unit(benchmark::kMillisecond);

void BM_CameraFrame(benchmark::State& state) {
  const Setup& s = setup(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& scene = s.scenes[i % s.scenes.size()];
    benchmark::DoNotOptimize(s.camera.capture(scene, s.camera.pose_for(scene), ++i));
  }
}
BENCHMARK(BM_CameraFrame)
    ->ArgNames({"width", "height"})
    ->Args({320, 240})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
