// `llmbt eval-recognition`: recognition measured on random scenes the simulated camera renders.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/percentile.hpp"
#include "llmbt/perception/evaluation.hpp"
#include "llmbt/perception/scene_sampler.hpp"

namespace llmbt::app {
namespace {
namespace fs = std::filesystem;
using perception::Recognition;

struct EvalArgs {
  std::string scene = "cargo_sorting", sampling, save;
  int frames = 100;
  std::uint64_t seed = 1;
  bool json = false, misses = false;
};

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0 : sum / static_cast<double>(v.size());
}

// A frame with a miss, for a closer look: the true scene, the cloud and what was seen.
void save_frame(const std::string& dir, int frame, const map::SemanticMap& truth,
                const perception::PointCloud& cloud, const Recognition& seen,
                const map::SemanticMap& places) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "cannot create the folder: " + ec.message());
  char name[32];
  std::snprintf(name, sizeof name, "frame_%03d", frame);
  const std::string base = (fs::path(dir) / name).string();
  write_file_atomically(base + "_truth.xml", map::write_map(truth));
  write_file_atomically(base + "_seen.xml",
                        map::write_map(perception::to_semantic_map(seen, places)));
  perception::write_cloud(cloud, base + ".pcd");
}

int eval_recognition(const EvalArgs& args) {
  if (args.frames < 1 || args.frames > 100000)
    throw InputError("--frames", 0, "expected 1 to 100000 frames");
  const map::SemanticMap places = map::read_map_file(resources().scene_path(args.scene));
  const perception::Sampling sampling = perception::load_sampling(
      !args.sampling.empty() ? args.sampling : resources().path("perception/eval_cargo.yaml"));
  const pipeline::Perception p = resources().perception(places.robot.kind);
  perception::RecognitionScore score;
  for (int i = 0; i < args.frames; ++i) {
    const std::uint64_t seed = args.seed + static_cast<std::uint64_t>(i);
    const map::SemanticMap scene = perception::sample_scene(places, sampling, seed);
    const perception::PointCloud cloud =
        p.camera.capture(scene, p.camera.pose_for(scene), seed, "sampled scene");
    const Recognition seen = p.recognizer.recognize(cloud, places);
    const std::size_t misses = score.misses.size();
    perception::score_frame(scene, seen, p.recognizer.catalog(), score);
    if (!args.save.empty() && score.misses.size() > misses)
      save_frame(args.save, i, scene, cloud, seen, places);
  }
  auto share = [&](int n) { return score.objects ? 100.0 * n / score.objects : 0.0; };
  std::vector<double> stage[6];
  for (const auto& t : score.times) {
    const double v[6] = {t.crop, t.voxel, t.planes, t.clusters, t.fitting, t.total()};
    for (int k = 0; k < 6; ++k) stage[k].push_back(v[k]);
  }
  static const char* names[6] = {"crop", "voxel", "planes", "clusters", "fitting", "total"};
  if (args.json) {
    nlohmann::ordered_json j;
    j["frames"] = score.frames;
    j["objects"] = score.objects;
    j["found"] = score.found;
    j["found_color_and_shape"] = score.found_color_and_shape;
    j["right_color"] = score.right_color;
    j["right_shape"] = score.right_shape;
    j["right_support"] = score.right_support;
    j["right_name"] = score.right_name;
    j["false_objects"] = score.false_objects;
    j["centre_error_m"] = {{"mean", mean(score.centre_errors)},
                           {"p95", percentile(score.centre_errors, 0.95)},
                           {"max", percentile(score.centre_errors, 1.0)}};
    for (int k = 0; k < 6; ++k)
      j["ms"][names[k]] = {{"median", percentile(stage[k], 0.5)},
                           {"p95", percentile(stage[k], 0.95)}};
    j["misses"] = score.misses;
    std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  const perception::CameraSettings& c = p.camera.settings();
  std::cout << std::fixed << std::setprecision(1) << score.frames << " random scenes of "
            << args.scene << " (seeds " << args.seed << ".." << args.seed + score.frames - 1
            << "), " << c.width << "x" << c.height << ", " << score.objects << " objects\n"
            << "  found                 " << score.found << " (" << share(score.found) << "%)\n"
            << "  right color and shape " << score.found_color_and_shape << " ("
            << share(score.found_color_and_shape) << "%)\n"
            << "  right color           " << score.right_color << " (" << share(score.right_color)
            << "%)\n"
            << "  right shape           " << score.right_shape << " (" << share(score.right_shape)
            << "%)\n"
            << "  right support         " << score.right_support << " ("
            << share(score.right_support) << "%)\n"
            << "  right name            " << score.right_name << " (" << share(score.right_name)
            << "%)\n"
            << "  false objects         " << score.false_objects << "\n"
            << std::setprecision(2) << "  centre error          mean "
            << 1000 * mean(score.centre_errors) << " mm, p95 "
            << 1000 * percentile(score.centre_errors, 0.95) << " mm, max "
            << 1000 * percentile(score.centre_errors, 1.0) << " mm\n"
            << "  ms per frame          ";
  for (int k = 0; k < 6; ++k)
    std::cout << names[k] << " " << percentile(stage[k], 0.5) << (k < 5 ? ", " : "");
  std::cout << " (medians; total p95 " << percentile(stage[5], 0.95) << ")\n";
  if (args.misses)
    for (const auto& m : score.misses) std::cout << "  " << m << "\n";
  return 0;
}

}  // namespace

void add_recognition_eval_command(CLI::App& app) {
  auto eval = std::make_shared<EvalArgs>();
  CLI::App* e = app.add_subcommand("eval-recognition", "Measure recognition on random scenes");
  e->add_option("--scene", eval->scene, "the places to fill (scene name or map file)")
      ->capture_default_str();
  e->add_option("--frames", eval->frames, "random scenes to render and recognize")
      ->capture_default_str();
  e->add_option("--seed", eval->seed, "seed of the first scene")->capture_default_str();
  e->add_option("--sampling", eval->sampling,
                "what the scenes hold (default: data/perception/eval_cargo.yaml)");
  e->add_flag("--json", eval->json, "print the figures as JSON");
  e->add_flag("--misses", eval->misses, "list every object missed or mistaken");
  e->add_option("--save", eval->save,
                "folder to write each frame with a miss to (true map, cloud, seen map)");
  e->callback([eval] {
    if (const int code = eval_recognition(*eval); code != 0) throw TaskFailed{code};
  });
}

}  // namespace llmbt::app
