#pragma once
// Recognition (paper, section IV.A): a colored point cloud and the static map of the place
// become the objects of a semantic map. The stages, each timed:
//
//   crop      keep the points above a support of the place (a slot, layer, surface or the
//             top of furniture, within its footprint and free height), less the walls of
//             shelves and open containers
//   voxel     downsample on a voxel grid (PCL VoxelGrid)
//   planes    at each support height, fit a horizontal plane (PCL RANSAC with a perpendicular-
//             plane constraint) and remove it with the board edge under it
//   clusters  Euclidean clustering that also asks neighbours to share a chromaticity, so that
//             touching objects of different colors come apart (PCL ConditionalEuclidean)
//   fitting   per cluster: the support or the object it rests on, a shape by model fitting
//             (sphere by RANSAC, upright cylinder by a circle fitted to its side, else a box by
//             its minimal footprint rectangle), centre and size from the model, the mean color
//             named by HSV, and a name from the catalog
//
// When a location of the places has no extent, a survey comes first: the horizontal planes of
// the whole cloud give the missing footprints (map::complete_extents, rule 2), and a plane no
// location explains that objects stand on becomes a new surface. Objects on a plane outside
// every location are reported (`unmatched`), also when the places have every extent and
// nothing was found.
//
//   Recognizer r(load_recognizer_settings("data/perception/recognizer.yaml"), catalog);
//   Recognition seen = r.recognize(cloud, places);
//   map::SemanticMap m = to_semantic_map(seen, places);

#include <optional>
#include <string>
#include <vector>

#include "llmbt/map/extents.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/perception/catalog.hpp"
#include "llmbt/perception/point_cloud.hpp"

namespace llmbt::perception {

/// Every number of the recognizer (metres unless named); the defaults equal
/// data/perception/recognizer.yaml.
struct RecognizerSettings {
  double voxel_leaf = 0.005;
  double support_band = 0.025;     ///< points this far under a support height belong to it
  double wall_margin = 0.025;      ///< shelf and container walls: this far inside their sides
  double max_object_height = 0.4;  ///< free height over a furniture top or a layer without size
  double plane_distance = 0.005;   ///< RANSAC inlier distance of a support plane
  double plane_angle_deg = 5;      ///< its normal may lean this far from vertical
  int plane_min_points = 50;
  double cluster_tolerance = 0.015;  ///< neighbours closer than this join a cluster
  int cluster_min_points = 12;
  double fragment_gap = 0.03;           ///< clusters of one tint this close are one object
  double min_object_height = 0.008;     ///< a flatter cluster is a top face with its sides hidden
  double chromaticity_distance = 0.07;  ///< neighbours farther apart in (r, g, b) / sum split
  double brightness_ratio = 0.55;       ///< and so do neighbours whose brightness differs more
  double max_object_size = 0.4;         ///< larger clusters are structure, not objects
  double support_tolerance = 0.03;  ///< a cluster's lowest point may be this far above its support
  double stack_tolerance = 0.012;   ///< its lowest point this close to another's top: stacked
  double stack_gap = 0.02;          ///< ... or this far above it (the top hidden under it)
  double fit_distance = 0.003;      ///< RANSAC inlier distance of the sphere and circle fits
  double min_inlier_share = 0.75;   ///< the share of points a shape model must explain
  double min_radius = 0.008, max_radius = 0.15;
  /// The survey of planes, when the places lack extents (or nothing was found).
  double survey_leaf = 0.01;    ///< the whole cloud on a coarser grid
  double plane_gap = 0.05;      ///< parts of one plane this close are one (far rows lie apart)
  double min_plane_side = 0.1;  ///< a narrower part is the row of a wall, not a plane
};

RecognizerSettings load_recognizer_settings(const std::string& path);

/// One recognized object.
struct Detection {
  std::string name;   ///< from the catalog, "unknown" when nothing fits
  std::string color;  ///< named by HSV, "unknown" when no color fits
  std::string shape;  ///< the catalog's word, else the class ("box", "cylinder", "sphere")
  ShapeClass shape_class = ShapeClass::Box;
  std::optional<std::string> category;
  map::Vec3 centre, size;
  double yaw_deg = 0;             ///< of a box's footprint rectangle, -45..45
  std::string support;            ///< the location it rests on (stacked: the one under that)
  std::optional<std::size_t> on;  ///< the detection it stands on, when stacked
  std::size_t points = 0;         ///< after downsampling
};

/// Milliseconds per stage.
struct StageTimes {
  double survey = 0, crop = 0, voxel = 0, planes = 0, clusters = 0, fitting = 0;
  double total() const { return survey + crop + voxel + planes + clusters + fitting; }
};

/// Objects standing on a plane that no location of the places covers: not recognized.
struct Unmatched {
  map::SupportPlane plane;
  std::size_t points = 0;  ///< in their clusters, after downsampling
};

struct Recognition {
  std::vector<Detection> objects;  ///< in the order of the places' supports, then x, then y
  StageTimes times;
  int support_planes = 0;      ///< planes RANSAC found at a support height
  int structure_clusters = 0;  ///< clusters too large to be an object, or a face of another
  std::size_t input_points = 0, kept_points = 0;
  /// The locations recognized against: the places', with the extents inferred where the map
  /// gave none, then the new surfaces (ids in new_surfaces).
  std::vector<map::Location> locations;
  std::vector<std::string> new_surfaces;
  std::vector<Unmatched> unmatched;
};

class Recognizer {
 public:
  /// `extents` (data/map/extents.yaml) completes the places that lack extents.
  Recognizer(RecognizerSettings settings, Catalog catalog, map::ExtentRules extents = {});
  /// `places` gives the robot and the locations (its objects are not used).
  Recognition recognize(const PointCloud& cloud, const map::SemanticMap& places) const;
  const Catalog& catalog() const { return catalog_; }
  const RecognizerSettings& settings() const { return settings_; }
  const map::ExtentRules& extent_rules() const { return extents_; }

 private:
  Recognition recognize_completing(const PointCloud& cloud, map::SemanticMap sites) const;

  RecognizerSettings settings_;
  Catalog catalog_;
  map::ExtentRules extents_;
};

/// The places' robot, the recognition's locations (the places' own, extents inferred, new
/// surfaces) and one object per detection, ids object_1, object_2, ... (obstacle_1, ... for the
/// catalog's obstacles), in detection order. Valid schema v1.
map::SemanticMap to_semantic_map(const Recognition& r, const map::SemanticMap& places);
/// The object a detection becomes, with the given id (`on` names the support).
map::Object to_object(const Detection& d, std::string id);
/// The first of object_1, object_2, ... (obstacle_1, ... for an obstacle) that m does not use.
std::string fresh_id(const map::SemanticMap& m, const Detection& d);

}  // namespace llmbt::perception
