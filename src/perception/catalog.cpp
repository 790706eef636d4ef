#include "llmbt/perception/catalog.hpp"

#include <algorithm>
#include <cmath>

#include "../common/config_reader.hpp"
#include "../common/yaml_file.hpp"

namespace llmbt::perception {
namespace {

using detail::ConfigReader;

constexpr std::array<std::pair<std::string_view, ShapeClass>, 3> kClasses{{
    {"box", ShapeClass::Box},
    {"cylinder", ShapeClass::Cylinder},
    {"sphere", ShapeClass::Sphere},
}};

ShapeClass read_class(const ConfigReader& r, const YAML::Node& n) {
  const std::string word = r.text(n, "class");
  for (const auto& [name, c] : kClasses)
    if (name == word) return c;
  r.fail(n, "unknown class '" + word + "' (box, cylinder or sphere)");
}

std::array<double, 2> read_range(const ConfigReader& r, const YAML::Node& n, std::string_view what,
                                 double lo, double hi) {
  if (!n.IsSequence() || n.size() != 2) r.fail(n, std::string(what) + ": expected [low, high]");
  const std::array<double, 2> v{r.between(n[0], what, lo, hi), r.between(n[1], what, lo, hi)};
  if (v[0] > v[1]) r.fail(n, std::string(what) + ": the low end is above the high end");
  return v;
}

ColorEntry read_color(const ConfigReader& r, const YAML::Node& n) {
  ColorEntry c;
  for (const auto& entry : r.mapping(n, "a color")) {
    const std::string key = r.key(entry.first);
    const YAML::Node& v = entry.second;
    if (key == "name") {
      c.name = r.text(v, key);
    } else if (key == "rgb") {
      if (!v.IsSequence() || v.size() != 3) r.fail(v, "rgb: expected [red, green, blue]");
      for (std::size_t i = 0; i < 3; ++i)
        c.rgb[i] = static_cast<std::uint8_t>(r.between(v[i], "rgb", 0, 255));
    } else if (key == "hue") {
      if (!v.IsSequence() || v.size() == 0) r.fail(v, "hue: expected a list of [from, to] ranges");
      for (const auto& h : v) {
        if (!h.IsSequence() || h.size() != 2) r.fail(h, "hue: expected [from, to] in degrees");
        c.hues.push_back({r.between(h[0], "hue", 0, 360), r.between(h[1], "hue", 0, 360)});
      }
    } else if (key == "saturation") {
      const auto s = read_range(r, v, key, 0, 1);
      c.saturation_min = s[0];
      c.saturation_max = s[1];
    } else if (key == "value") {
      const auto s = read_range(r, v, key, 0, 1);
      c.value_min = s[0];
      c.value_max = s[1];
    } else {
      r.fail(entry.first, "unknown color setting '" + key + "'");
    }
  }
  if (c.name.empty()) r.fail(n, "a color needs a name");
  return c;
}

KnownObject read_object(const ConfigReader& r, const YAML::Node& n, const Catalog& catalog) {
  KnownObject o;
  bool has_class = false;
  for (const auto& entry : r.mapping(n, "an object")) {
    const std::string key = r.key(entry.first);
    const YAML::Node& v = entry.second;
    if (key == "name") {
      o.name = r.text(v, key);
    } else if (key == "shape") {
      o.shape = r.text(v, key);
    } else if (key == "class") {
      o.shape_class = read_class(r, v);
      has_class = true;
    } else if (key == "colors") {
      if (!v.IsSequence()) r.fail(v, "colors: expected a list of color names");
      for (const auto& c : v) {
        o.colors.push_back(r.text(c, "color"));
        if (!catalog.rgb(o.colors.back()))
          r.fail(c, "color '" + o.colors.back() + "' is not in colors");
      }
    } else if (key == "height" || key == "width") {
      (key == "height" ? o.height : o.width) = read_range(r, v, key, 0, 100);
    } else if (key == "category") {
      o.category = r.text(v, key);
    } else {
      r.fail(entry.first, "unknown object setting '" + key + "'");
    }
  }
  if (o.name.empty() || o.shape.empty() || !has_class)
    r.fail(n, "an object needs a name, a shape and a class");
  return o;
}

bool in_hue(double h, const std::array<double, 2>& range) {
  return range[0] <= range[1] ? h >= range[0] && h <= range[1] : h >= range[0] || h <= range[1];
}

}  // namespace

std::string to_string(ShapeClass c) {
  for (const auto& [name, k] : kClasses)
    if (k == c) return std::string(name);
  return "box";
}

std::array<double, 3> to_hsv(const std::array<std::uint8_t, 3>& rgb) {
  const double r = rgb[0] / 255.0, g = rgb[1] / 255.0, b = rgb[2] / 255.0;
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b}), d = hi - lo;
  double h = 0;
  if (d > 0) {
    if (hi == r)
      h = 60 * std::fmod((g - b) / d + 6, 6.0);
    else if (hi == g)
      h = 60 * ((b - r) / d + 2);
    else
      h = 60 * ((r - g) / d + 4);
  }
  return {h, hi > 0 ? d / hi : 0, hi};
}

std::string Catalog::color_name(const std::array<std::uint8_t, 3>& rgb) const {
  const auto [hue, s, v] = to_hsv(rgb);
  const double h = hue;  // clang 14 (clang-tidy) cannot capture a structured binding
  for (const ColorEntry& c : colors) {
    if (s < c.saturation_min || s > c.saturation_max || v < c.value_min || v > c.value_max)
      continue;
    if (c.hues.empty() ||
        std::any_of(c.hues.begin(), c.hues.end(), [&](const auto& r) { return in_hue(h, r); }))
      return c.name;
  }
  return "unknown";
}

std::optional<std::array<std::uint8_t, 3>> Catalog::rgb(std::string_view color) const {
  for (const ColorEntry& c : colors)
    if (c.name == color) return c.rgb;
  return std::nullopt;
}

std::optional<ShapeClass> Catalog::shape_class(std::string_view shape) const {
  for (const auto& [word, c] : shapes)
    if (word == shape) return c;
  return std::nullopt;
}

const KnownObject* Catalog::identify(ShapeClass shape, std::string_view color,
                                     const map::Vec3& size) const {
  const double width = std::max(size.x, size.y);
  auto within = [](double v, const std::array<double, 2>& r) { return v >= r[0] && v <= r[1]; };
  for (const KnownObject& o : objects) {
    if (o.shape_class != shape || !within(size.z, o.height) || !within(width, o.width)) continue;
    if (o.colors.empty() || std::find(o.colors.begin(), o.colors.end(), color) != o.colors.end())
      return &o;
  }
  return nullptr;
}

Catalog load_catalog(const std::string& path) {
  return detail::yaml_errors_as_input(path, [&]() -> Catalog {
    const YAML::Node root = detail::read_yaml_file(path);
    const ConfigReader r(path);
    Catalog c;
    r.mapping(root, "the catalog");
    for (const char* key : {"colors", "shapes", "objects"})
      if (!root[key]) r.fail(root, std::string("the catalog has no '") + key + "'");
    for (const auto& entry : root) {
      const std::string key = r.key(entry.first);
      if (key != "colors" && key != "shapes" && key != "objects")
        r.fail(entry.first, "unknown catalog section '" + key + "'");
    }
    const YAML::Node colors = root["colors"];
    if (!colors.IsSequence() || colors.size() == 0) r.fail(colors, "colors: expected a list");
    for (const auto& n : colors) c.colors.push_back(read_color(r, n));
    const YAML::Node shapes = root["shapes"];
    for (const auto& entry : r.mapping(shapes, "shapes")) {
      const ShapeClass k = read_class(r, entry.first);
      if (!entry.second.IsSequence()) r.fail(entry.second, "shapes: expected a list of words");
      for (const auto& w : entry.second) c.shapes.emplace_back(r.text(w, "shape"), k);
    }
    const YAML::Node objects = root["objects"];
    if (!objects.IsSequence()) r.fail(objects, "objects: expected a list");
    for (const auto& n : objects) c.objects.push_back(read_object(r, n, c));
    return c;
  });
}

}  // namespace llmbt::perception
