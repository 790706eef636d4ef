#pragma once
// A simulated RGB-D camera: a pinhole camera that ray-casts a semantic map's things into a
// colored, organized point cloud with depth noise, occlusion and a range limit.
//
//   What it draws: objects as boxes, upright cylinders or spheres (by the catalog's shape
//   words; held objects are in the gripper and left out), furniture and containers as solid
//   boxes, or, when they have layers (a shelf) or are open, as boards, two side panels and a
//   back panel away from the robot; and a floor under the lowest furniture. Slots, surfaces and
//   layers are places, not things. What the map gives no size gets the one
//   map::complete_extents infers, as the simulator's world has it.
//
//   CameraSettings s = load_camera_settings("data/perception/camera.yaml");
//   Camera camera(s, catalog);
//   PointCloud c = camera.capture(scene, camera.pose_for(scene), seed);
//
// The same scene, pose and seed give the same cloud.

#include <cstdint>
#include <string>
#include <vector>

#include "llmbt/map/extents.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/perception/catalog.hpp"
#include "llmbt/perception/point_cloud.hpp"

namespace llmbt::perception {

struct CameraPose {
  map::Vec3 position;
  map::Vec3 look_at;
};

/// Every number of the camera; the defaults equal data/perception/camera.yaml.
struct CameraSettings {
  int width = 320;
  int height = 240;
  double fov_y_deg = 55;    ///< vertical field of view; square pixels
  double min_range = 0.15;  ///< metres
  double max_range = 3.5;
  double depth_noise = 0.001;     ///< sigma of the range at 1 m; it grows with the range squared
  double color_noise = 3;         ///< sigma per channel, 0..255
  double shading = 0.25;          ///< a face seen edge-on is this much darker than one seen head-on
  double board_thickness = 0.02;  ///< shelf boards and panels
  std::array<std::uint8_t, 3> furniture_rgb{170, 140, 100};
  std::array<std::uint8_t, 3> floor_rgb{90, 90, 95};
  /// Where the camera stands (views_for): a fixed manipulator's at base + position, looking at
  /// base + look_at; a mobile manipulator's out in front of the furniture it looks at.
  CameraPose fixed_mount{{-0.45, 0, 1.0}, {0.45, 0, 0.42}};
  double mobile_height = 1.3;
  double look_range = 2.5;     ///< furniture whose centre is this near is looked at
  double view_above = 0.25;    ///< this far over a level with a board above it (else at the top)
  double view_distance = 0.9;  ///< at least this far out from the front, on the robot's side
  int max_views = 8;           ///< frames per look
};

/// Throws InputError(path, line, reason). Keys left out keep their defaults.
CameraSettings load_camera_settings(const std::string& path);

/// An RGB-D frame: colour (3 bytes a pixel) and depth in metres along the view axis, both rows
/// top to bottom, from a pinhole camera with square pixels.
struct RgbdFrame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth_m;
};

/// The organized colored cloud of an RGB-D frame taken from `pose` with the vertical field of
/// view `s.fov_y_deg`: each pixel inside the settings' range becomes the point at its depth,
/// with the settings' depth noise (seeded); the rest are NaN. How a frame drawn elsewhere
/// (physics::MujocoWorld::view) or a real camera's becomes what the recognizer reads. Throws
/// std::invalid_argument when the frame's buffers do not match its size.
PointCloud cloud_from_rgbd(const RgbdFrame& frame, const CameraPose& pose, const CameraSettings& s,
                           std::uint64_t seed);

class Camera {
 public:
  /// `extents` (data/map/extents.yaml): the sizes of what the scene gives none.
  Camera(CameraSettings settings, Catalog catalog, map::ExtentRules extents = {});

  /// What the camera looks at, one frame each. A fixed manipulator: its mount. A mobile
  /// manipulator: each level things rest on (a table's top, every layer of a shelf) of the
  /// furniture and containers in its room within look_range, nearest first, at most max_views:
  /// square to the front, as far out as the robot is (at least view_distance), view_above a level
  /// with a board over it, so a shelf's lower layers are seen under the boards above them, and at
  /// mobile_height over a top.
  std::vector<CameraPose> views_for(const map::SemanticMap& scene) const;
  /// The first of them.
  CameraPose pose_for(const map::SemanticMap& scene) const;
  /// Throws InputError(source, line of the object) for an object whose color the catalog
  /// cannot paint.
  PointCloud capture(const map::SemanticMap& scene, const CameraPose& pose, std::uint64_t seed,
                     const std::string& source = "the scene") const;
  const CameraSettings& settings() const { return settings_; }

 private:
  map::SemanticMap with_extents(const map::SemanticMap& scene) const;

  CameraSettings settings_;
  Catalog catalog_;
  map::ExtentRules extents_;
};

}  // namespace llmbt::perception
