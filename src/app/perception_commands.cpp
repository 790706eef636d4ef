// `llmbt camera` and `llmbt recognize`: the simulated camera, and the recognizer on a cloud file
// (eval-recognition is in recognition_eval_command.cpp).
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"

namespace llmbt::app {
namespace {
namespace fs = std::filesystem;
using perception::Recognition;

nlohmann::ordered_json times_json(const perception::StageTimes& t) {
  return {{"survey", t.survey}, {"crop", t.crop},         {"voxel", t.voxel},
          {"planes", t.planes}, {"clusters", t.clusters}, {"fitting", t.fitting},
          {"total", t.total()}};
}

nlohmann::ordered_json recognition_json(const Recognition& r, const map::SemanticMap& m) {
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.objects.size(); ++i) {
    const perception::Detection& d = r.objects[i];
    objects.push_back({{"id", m.objects[i].id},
                       {"name", d.name},
                       {"color", d.color},
                       {"shape", d.shape},
                       {"class", perception::to_string(d.shape_class)},
                       {"centre", {d.centre.x, d.centre.y, d.centre.z}},
                       {"size", {d.size.x, d.size.y, d.size.z}},
                       {"support", d.support},
                       {"points", d.points}});
  }
  nlohmann::ordered_json unmatched = nlohmann::ordered_json::array();
  for (const perception::Unmatched& u : r.unmatched)
    unmatched.push_back({{"plane", {u.plane.centre.x, u.plane.centre.y, u.plane.centre.z}},
                         {"plane_size", {u.plane.size_x, u.plane.size_y}},
                         {"points", u.points}});
  return {{"objects", objects},
          {"new_surfaces", r.new_surfaces},
          {"unmatched", unmatched},
          {"input_points", r.input_points},
          {"kept_points", r.kept_points},
          {"support_planes", r.support_planes},
          {"structure_clusters", r.structure_clusters},
          {"ms", times_json(r.times)}};
}

struct CameraArgs {
  std::string scene, out;
  std::uint64_t seed = 1;
};

// "0.74" (metres, to the cm).
std::string cm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string near_plane(const map::Vec3& at) {
  return "a plane at z=" + cm(at.z) + " near (" + cm(at.x) + ", " + cm(at.y) + ")";
}

// One line on stderr for each new surface and each plane whose objects match no location.
void report_planes(const Recognition& seen, const std::string& cloud, const std::string& places) {
  for (const std::string& id : seen.new_surfaces) {
    const map::Location& s = *std::find_if(seen.locations.begin(), seen.locations.end(),
                                           [&](const map::Location& l) { return l.id == id; });
    const auto on = std::count_if(seen.objects.begin(), seen.objects.end(),
                                  [&](const perception::Detection& d) { return d.support == id; });
    std::cerr << "llmbt: note: " << cloud << ": " << near_plane(s.position) << " is no location of "
              << places << ": added as " << id << " (" << cm(s.size->x) << " x " << cm(s.size->y)
              << " m, " << on << (on == 1 ? " object" : " objects") << " on it)\n";
  }
  for (const perception::Unmatched& u : seen.unmatched)
    std::cerr << "llmbt: warning: " << cloud << ": " << u.points << " points above "
              << near_plane(u.plane.centre) << " match no location of " << places << "\n";
}

struct RecognizeArgs {
  std::string cloud, places, out;
  bool json = false;
};

}  // namespace

void add_perception_commands(CLI::App& app) {
  auto camera = std::make_shared<CameraArgs>();
  CLI::App* cam = app.add_subcommand("camera", "Render a point cloud of a scene (simulated RGB-D)");
  cam->add_option("--scene", camera->scene, "scene name in data/scenes/ or a semantic map file")
      ->required();
  cam->add_option("-o,--out", camera->out, "cloud file to write: .pcd or .ply")->required();
  cam->add_option("--seed", camera->seed, "seed of the depth and color noise")
      ->capture_default_str();
  cam->callback([camera] {
    const std::string path = resources().scene_path(camera->scene);
    const map::SemanticMap scene = map::read_map_file(path);
    const pipeline::Perception p = resources().perception(scene.robot.kind);
    const perception::PointCloud cloud =
        p.camera.capture(scene, p.camera.pose_for(scene), camera->seed, path);
    perception::write_cloud(cloud, camera->out);
    std::cout << camera->out << ": " << cloud.width << "x" << cloud.height << ", "
              << cloud.valid_points() << " points\n";
  });

  auto rec = std::make_shared<RecognizeArgs>();
  CLI::App* r = app.add_subcommand("recognize", "Recognize the objects of a point cloud");
  r->add_option("CLOUD", rec->cloud, "point cloud: .pcd or .ply, world frame")->required();
  r->add_option("--places", rec->places,
                "semantic map of the place: its robot and locations (objects are ignored)")
      ->required();
  r->add_option("-o,--out", rec->out, "semantic map to write (default: standard output)");
  r->add_flag("--json", rec->json, "print the detections and stage times as JSON");
  r->callback([rec] {
    const map::SemanticMap places = map::read_map_file(resources().scene_path(rec->places));
    const perception::PointCloud cloud = perception::read_cloud(rec->cloud);
    const pipeline::Perception p = resources().perception(places.robot.kind);
    const Recognition seen = p.recognizer.recognize(cloud, places);
    report_planes(seen, rec->cloud, rec->places);
    const map::SemanticMap m = perception::to_semantic_map(seen, places);
    if (!rec->out.empty()) write_file_atomically(rec->out, map::write_map(m));
    if (rec->json) {
      std::cout << recognition_json(seen, m).dump(2, ' ', false,
                                                  nlohmann::json::error_handler_t::replace)
                << "\n";
    } else if (rec->out.empty()) {
      std::cout << map::write_map(m);
    } else {
      std::cout << rec->out << ": " << seen.objects.size() << " objects in " << std::setprecision(3)
                << seen.times.total() << " ms\n";
    }
  });
}

}  // namespace llmbt::app
