#pragma once
// What the camera and the recognizer know about how things look (data/perception/catalog.yaml):
//   colors   each color name with the RGB the simulated camera paints it in and the HSV
//            ranges that name a measured color (the first entry that fits wins)
//   shapes   which shape words of a scene are a box, a cylinder or a sphere
//   objects  known objects: a shape class, colors and size ranges give a name, the shape word
//            and the category the semantic map writes; the first entry that fits wins
//
//   Catalog c = load_catalog("data/perception/catalog.yaml");
//   c.color_name({200, 30, 30});               // "red"
//   c.identify(ShapeClass::Box, "grey", size); // the "obstacle" entry

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::perception {

enum class ShapeClass { Box, Cylinder, Sphere };
std::string to_string(ShapeClass c);  ///< "box", "cylinder", "sphere"

struct ColorEntry {
  std::string name;
  std::array<std::uint8_t, 3> rgb{};
  /// HSV ranges (hue in degrees, saturation and value 0..1). A hue range may wrap (350..10);
  /// no hue range means any hue.
  std::vector<std::array<double, 2>> hues;
  double saturation_min = 0, saturation_max = 1;
  double value_min = 0, value_max = 1;
};

struct KnownObject {
  std::string name;
  std::string shape;  ///< the word the map writes: "cube", "cuboid", "cylinder", ...
  ShapeClass shape_class = ShapeClass::Box;
  std::vector<std::string> colors;       ///< empty: any color
  std::array<double, 2> height{0, 1e9};  ///< size_z range, metres
  std::array<double, 2> width{0, 1e9};   ///< the larger footprint side (a diameter), metres
  std::optional<std::string> category;
};

struct Catalog {
  std::vector<ColorEntry> colors;
  std::vector<std::pair<std::string, ShapeClass>> shapes;  ///< shape word -> class
  std::vector<KnownObject> objects;

  /// The first color whose ranges hold the measured RGB; "unknown" when none does.
  std::string color_name(const std::array<std::uint8_t, 3>& rgb) const;
  /// The RGB to paint a color name in; nullopt for a name the catalog does not have.
  std::optional<std::array<std::uint8_t, 3>> rgb(std::string_view color) const;
  /// The class of a scene's shape word; nullopt for a word the catalog does not list.
  std::optional<ShapeClass> shape_class(std::string_view shape) const;
  /// The first known object that fits, nullptr when none does.
  const KnownObject* identify(ShapeClass shape, std::string_view color,
                              const map::Vec3& size) const;
};

/// Throws InputError(path, line, reason) for a malformed catalog.
Catalog load_catalog(const std::string& path);

/// Hue (degrees, 0..360), saturation and value (0..1) of an RGB color.
std::array<double, 3> to_hsv(const std::array<std::uint8_t, 3>& rgb);

}  // namespace llmbt::perception
