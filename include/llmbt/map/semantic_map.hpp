#pragma once
// The semantic map: what the robot knows about its scene. One robot, locations (rooms,
// furniture, surfaces, shelf layers, slots, containers) nested by `parent`, and objects that
// rest on a location or are held by the robot. Ids are `[a-z0-9_]+` and share one id space.
//
// Geometry (metres, world frame): a location's position is its base point, i.e. the centre of
// its footprint on what carries it (a slot: where an object's bottom rests), and its size is
// the footprint (size_x, size_y) and the free height above it (size_z). An object's position is
// its centre, so an object resting on a slot has z = slot z + size_z / 2.
//
// The XML form (schema v1) is read and written by map_xml.hpp.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace llmbt::map {

enum class RobotKind { FixedManipulator, MobileManipulator };
enum class LocationKind { Room, Furniture, Surface, Layer, Slot, Container };

/// The schema tokens: "fixed_manipulator", "room", "slot", ...
std::string to_string(RobotKind kind);
std::string to_string(LocationKind kind);
/// The inverse; nullopt for an unknown token (tokens are case-sensitive).
std::optional<RobotKind> robot_kind_from_string(std::string_view token);
std::optional<LocationKind> location_kind_from_string(std::string_view token);
/// "room, furniture, surface, layer, slot, container" (for messages).
std::string allowed_location_kinds();
std::string allowed_robot_kinds();

struct Vec3 {
  double x = 0;
  double y = 0;
  double z = 0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

/// The schema attributes of each element, in the order write_map writes them.
inline constexpr std::array<std::string_view, 4> kRootAttributes{"version", "scene", "frame",
                                                                 "unit"};
inline constexpr std::array<std::string_view, 6> kRobotAttributes{"id", "kind", "x",
                                                                  "y",  "z",    "at"};
inline constexpr std::array<std::string_view, 12> kLocationAttributes{
    "id", "name",   "kind",   "parent", "x",    "y",
    "z",  "size_x", "size_y", "size_z", "open", "generated"};
inline constexpr std::array<std::string_view, 14> kObjectAttributes{
    "id", "name",   "color",  "shape",  "category", "x",      "y",
    "z",  "size_x", "size_y", "size_z", "on",       "holder", "missing"};

/// Attributes the schema does not define, as name/value pairs in file order; they survive a
/// read/write round trip unchanged.
using Attributes = std::vector<std::pair<std::string, std::string>>;

// `line` is the 1-based line of the element the entity was read from, 0 when it was built in
// code; validation messages use it. It is never written.

struct Robot {
  std::string id;
  RobotKind kind = RobotKind::FixedManipulator;
  Vec3 position;
  std::optional<std::string> at;  ///< location id; required for a mobile manipulator
  Attributes unknown_attributes;
  int line = 0;
};

struct Location {
  std::string id;
  std::string name;
  LocationKind kind = LocationKind::Furniture;
  std::optional<std::string> parent;  ///< location id
  Vec3 position;
  std::optional<Vec3> size;
  std::optional<bool> open;  ///< containers only
  /// A slot a world made where it set an object down in free space (docs/semantic-map.md); its
  /// parent keeps taking objects anywhere free on its top. Slots only; written when true.
  bool generated = false;
  Attributes unknown_attributes;
  int line = 0;
};

struct Object {
  std::string id;
  std::string name;
  std::string color;
  std::string shape;
  std::optional<std::string> category;
  Vec3 position;
  std::optional<Vec3> size;
  std::optional<std::string> on;      ///< location id it rests on or in
  std::optional<std::string> holder;  ///< the robot id while grasped
  Attributes unknown_attributes;
  int line = 0;
};

class SemanticMap {
 public:
  std::string scene;  ///< may be empty
  std::string frame = "world";
  std::string unit = "m";
  Attributes unknown_attributes;  ///< of the root element
  Robot robot;
  std::vector<Location> locations;  ///< in file order
  std::vector<Object> objects;      ///< in file order
  /// Objects a belief knows of but did not see where it believed them (perception): they keep
  /// their names for the tree and their last known place, and take part in no geometry, so no
  /// condition about where they are holds until they are seen again. Written `missing="true"`.
  std::vector<Object> missing;
  int line = 0;  ///< of the root element

  /// nullptr when absent. Pointers stay valid until `locations` / `objects` change size.
  const Object* find_object(std::string_view id) const;
  Object* find_object(std::string_view id);
  const Location* find_location(std::string_view id) const;
  Location* find_location(std::string_view id);
  /// nullptr when `id` is not a missing object.
  const Object* find_missing(std::string_view id) const;
  /// True when `id` names the robot, a location or an object (missing ones too).
  bool contains_id(std::string_view id) const;

  /// Objects whose `on` is `location_id` (only direct support), in file order.
  std::vector<const Object*> objects_on(std::string_view location_id) const;
  /// Objects whose `holder` is the robot, in file order.
  std::vector<const Object*> held_objects() const;
  /// Locations whose `parent` is `location_id`, in file order.
  std::vector<const Location*> children(std::string_view location_id) const;
};

/// `[a-z0-9_]+`
bool is_valid_id(std::string_view id);

/// The locations that enclose `l`, innermost first: its parent, the parent's parent, ... The
/// walk ends at a parent the map lacks, and after as many steps as the map has locations, so a
/// map not yet validated (a parent cycle) cannot hold it up.
std::vector<const Location*> ancestors(const SemanticMap& m, const Location& l);

/// Whether `id` is `place` or a part of it (a slot of one of its layers, its top), or an object
/// resting on such a place.
bool within(const SemanticMap& m, std::string_view id, std::string_view place);

/// The height where the bottom of an object resting on l is: a slot, surface, layer or room:
/// its z; furniture and a container with a size: their top (z + size_z).
double support_height(const Location& l);

/// Checks the rules that concern the model as a whole: id syntax, one id space without
/// duplicates, non-empty names, finite coordinates and positive sizes, references (`parent`,
/// `on`, `at` name locations, `holder` names the robot), no parent cycles, not both `on` and
/// `holder`, `open` only on containers, `at` for a mobile manipulator, unknown attributes that
/// do not shadow schema attributes. Throws InputError(source, line, reason) for the problem on
/// the earliest line. parse_map calls it; call it yourself for a map built in code.
void validate(const SemanticMap& map, const std::string& source);

/// A few human lines for `llmbt map check`: scene, robot, locations per kind, slots in use,
/// objects and which are held, containers, unknown attributes kept. Ends with a newline.
std::string summarize(const SemanticMap& map);

}  // namespace llmbt::map
