#pragma once
// Extents when a map gives none. A hand-written or perceived map often says where a desk is but
// not how big; the simulator, the camera, free-space placement and `llmbt map check` all need a
// size, and they take it from here, so they agree. docs/semantic-map.md states the rules.
//
//   map::ExtentRules rules = map::load_extent_rules("data/map/extents.yaml");
//   for (const map::Inference& i : map::complete_extents(m, rules)) std::cerr << i.text << "\n";

#include <map>
#include <string>
#include <vector>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::map {

/// The numbers of the inference (metres). The defaults equal the shipped data/map/extents.yaml.
struct ExtentRules {
  /// The extent of a location of each kind when neither children, a recognized plane nor
  /// objects say more; for furniture and containers size_z is the height of the top.
  std::map<LocationKind, Vec3> by_kind{
      {LocationKind::Room, {4.0, 4.0, 2.6}},    {LocationKind::Furniture, {0.8, 0.5, 0.75}},
      {LocationKind::Surface, {0.6, 0.4, 0.4}}, {LocationKind::Layer, {0.8, 0.3, 0.3}},
      {LocationKind::Slot, {0.15, 0.15, 0.3}},  {LocationKind::Container, {0.6, 0.6, 0.9}},
  };
  Vec3 object_size{0.06, 0.06, 0.06};  ///< an object the map gives no size
  double margin = 0.03;                ///< kept around the objects and children a location covers
  double plane_distance = 0.5;         ///< a recognized plane this close (xy) can be a location's
  double plane_height = 0.05;          ///< ... when its height is this close to the location's top
  bool operator==(const ExtentRules&) const = default;
};

/// Reads and validates an extents file (YAML). Keys left out keep their defaults; unknown keys
/// and non-positive lengths are errors. Throws InputError(path, line, reason).
ExtentRules load_extent_rules(const std::string& path);

/// A horizontal support plane seen in a point cloud: its centre (z: its height) and footprint.
struct SupportPlane {
  Vec3 centre;
  double size_x = 0;
  double size_y = 0;
};

/// What complete_extents filled in, one human line each:
/// "desk: no extent, using 0.80 x 0.50 m around its position (the furniture default, grown to
/// cover the 2 objects on it); top at 0.74 m (from the objects on it)".
struct Inference {
  std::string id;
  std::string text;
};

/// Gives every location and object of `m` a size, in this order for a location without one:
///   1. the union of its child locations' extents (children first, deepest first);
///   2. else a recognized support plane near its position and at its height;
///   3. else the default of its kind;
/// then, in every case, grown so that it covers the objects resting on it plus the margin. The
/// top of furniture (size_z) comes from its children, else from the bottoms of the objects on
/// it, else the plane, else the default. The location's x and y stay where they are, except that
/// a plane's extent moves them to the plane's centre. An object without a size gets
/// `object_size`. Returns what was inferred, in map order; a map with every size given is left
/// as it is and returns nothing.
std::vector<Inference> complete_extents(SemanticMap& m, const ExtentRules& rules,
                                        const std::vector<SupportPlane>& planes = {});

}  // namespace llmbt::map
