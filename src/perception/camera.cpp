#include "llmbt/perception/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include "../common/config_reader.hpp"
#include "../common/yaml_file.hpp"
#include "geometry.hpp"

namespace llmbt::perception {
namespace {

using detail::add;
using detail::dot;
using detail::scale;
using detail::sub;
using map::Location;
using map::LocationKind;
using map::SemanticMap;
using map::Vec3;

constexpr double kInf = std::numeric_limits<double>::infinity();

// One thing the camera can see.
struct Primitive {
  enum class Kind { Box, Cylinder, Sphere, Floor } kind = Kind::Box;
  Vec3 lo, hi;  // the bounding box (Floor: lo.z is its height)
  Vec3 centre;  // Cylinder: axis x, y; Sphere: centre
  double radius = 0;
  std::array<std::uint8_t, 3> rgb{};
};

struct Hit {
  double t = kInf;  // range along the unit ray
  Vec3 normal;
};

void hit_box(const Primitive& p, const Vec3& o, const Vec3& d, Hit& best) {
  double t_near = -kInf, t_far = kInf;
  int axis = 0;
  double sign = 1;
  const double os[3] = {o.x, o.y, o.z}, ds[3] = {d.x, d.y, d.z};
  const double lo[3] = {p.lo.x, p.lo.y, p.lo.z}, hi[3] = {p.hi.x, p.hi.y, p.hi.z};
  for (int i = 0; i < 3; ++i) {
    if (ds[i] == 0) {
      if (os[i] < lo[i] || os[i] > hi[i]) return;
      continue;
    }
    double t1 = (lo[i] - os[i]) / ds[i], t2 = (hi[i] - os[i]) / ds[i];
    const double s = t1 < t2 ? -1 : 1;  // the face entered first faces the ray
    if (t1 > t2) std::swap(t1, t2);
    if (t1 > t_near) t_near = t1, axis = i, sign = s;
    t_far = std::min(t_far, t2);
  }
  if (t_near > t_far || t_near <= 0 || t_near >= best.t) return;
  best.t = t_near;
  best.normal = {axis == 0 ? sign : 0, axis == 1 ? sign : 0, axis == 2 ? sign : 0};
}

void hit_cylinder(const Primitive& p, const Vec3& o, const Vec3& d, Hit& best) {
  const double ox = o.x - p.centre.x, oy = o.y - p.centre.y, r2 = p.radius * p.radius;
  const double a = d.x * d.x + d.y * d.y;
  if (a > 0) {  // the side
    const double b = 2 * (ox * d.x + oy * d.y), c = ox * ox + oy * oy - r2;
    const double disc = b * b - 4 * a * c;
    if (disc >= 0) {
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      const double z = o.z + t * d.z;
      if (t > 0 && t < best.t && z >= p.lo.z && z <= p.hi.z) {
        best.t = t;
        best.normal = {(ox + t * d.x) / p.radius, (oy + t * d.y) / p.radius, 0};
      }
    }
  }
  if (d.z == 0) return;
  for (double z : {p.hi.z, p.lo.z}) {  // the caps
    const double t = (z - o.z) / d.z;
    const double x = ox + t * d.x, y = oy + t * d.y;
    if (t > 0 && t < best.t && x * x + y * y <= r2) {
      best.t = t;
      best.normal = {0, 0, z == p.hi.z ? 1.0 : -1.0};
    }
  }
}

void hit_sphere(const Primitive& p, const Vec3& o, const Vec3& d, Hit& best) {
  const Vec3 oc = sub(o, p.centre);
  const double b = dot(oc, d), c = dot(oc, oc) - p.radius * p.radius;
  const double disc = b * b - c;
  if (disc < 0) return;
  const double t = -b - std::sqrt(disc);
  if (t <= 0 || t >= best.t) return;
  best.t = t;
  best.normal = scale(sub(add(o, scale(d, t)), p.centre), 1 / p.radius);
}

void hit_floor(const Primitive& p, const Vec3& o, const Vec3& d, Hit& best) {
  if (d.z >= 0) return;
  const double t = (p.lo.z - o.z) / d.z;
  if (t > 0 && t < best.t) best = {t, {0, 0, 1}};
}

void intersect(const Primitive& p, const Vec3& o, const Vec3& d, Hit& best) {
  switch (p.kind) {
    case Primitive::Kind::Box:
      return hit_box(p, o, d, best);
    case Primitive::Kind::Cylinder:
      return hit_cylinder(p, o, d, best);
    case Primitive::Kind::Sphere:
      return hit_sphere(p, o, d, best);
    case Primitive::Kind::Floor:
      return hit_floor(p, o, d, best);
  }
}

Primitive box(const Vec3& lo, const Vec3& hi, const std::array<std::uint8_t, 3>& rgb) {
  return {Primitive::Kind::Box, lo, hi, {}, 0, rgb};
}

// `l` is a part of the location `id` (a slot of one of its layers, its top), not `id` itself.
bool part_of(const SemanticMap& m, const Location& l, const std::string& id) {
  return l.id != id && map::within(m, l.id, id);
}

bool has_layers(const SemanticMap& m, const Location& furniture) {
  return std::any_of(m.locations.begin(), m.locations.end(), [&](const Location& l) {
    return l.kind == LocationKind::Layer && part_of(m, l, furniture.id);
  });
}

// The way furniture faces: out of its long side (the x side when its footprint is square), on
// the side the robot is on. A unit vector in the floor plane.
Vec3 front_of(const Location& f, const Vec3& robot) {
  auto side = [](double d) { return d < 0 ? -1.0 : 1.0; };
  if (f.size->x <= f.size->y) return {side(robot.x - f.position.x), 0, 0};
  return {0, side(robot.y - f.position.y), 0};
}

// A shelf or an open container: a board under every layer and on top, the two side panels and
// the back panel.
void add_cabinet(const SemanticMap& m, const Location& f, double t,
                 const std::array<std::uint8_t, 3>& rgb, std::vector<Primitive>& out) {
  const Vec3 lo{f.position.x - f.size->x / 2, f.position.y - f.size->y / 2, f.position.z};
  const Vec3 hi{f.position.x + f.size->x / 2, f.position.y + f.size->y / 2,
                f.position.z + f.size->z};
  std::vector<double> boards{hi.z};
  for (const Location& l : m.locations)
    if (l.kind == LocationKind::Layer && l.parent == f.id) boards.push_back(l.position.z);
  if (f.kind == LocationKind::Container) boards.push_back(lo.z + t);
  for (double z : boards) out.push_back(box({lo.x, lo.y, z - t}, {hi.x, hi.y, z}, rgb));
  const Vec3 front = front_of(f, m.robot.position);
  if (front.x != 0) {
    const double back = front.x > 0 ? lo.x : hi.x - t;
    out.push_back(box({back, lo.y, lo.z}, {back + t, hi.y, hi.z}, rgb));
    out.push_back(box({lo.x, lo.y, lo.z}, {hi.x, lo.y + t, hi.z}, rgb));
    out.push_back(box({lo.x, hi.y - t, lo.z}, {hi.x, hi.y, hi.z}, rgb));
  } else {
    const double back = front.y > 0 ? lo.y : hi.y - t;
    out.push_back(box({lo.x, back, lo.z}, {hi.x, back + t, hi.z}, rgb));
    out.push_back(box({lo.x, lo.y, lo.z}, {lo.x + t, hi.y, hi.z}, rgb));
    out.push_back(box({hi.x - t, lo.y, lo.z}, {hi.x, hi.y, hi.z}, rgb));
  }
}

// The things of `m`, every location and object of which has a size (map::complete_extents).
std::vector<Primitive> primitives(const SemanticMap& m, const CameraSettings& s,
                                  const Catalog& catalog, const std::string& source) {
  std::vector<Primitive> out;
  std::optional<double> floor;
  for (const Location& l : m.locations) {
    const bool solid = l.kind == LocationKind::Furniture || l.kind == LocationKind::Container;
    if (l.kind == LocationKind::Room || solid) floor = std::min(floor.value_or(kInf), l.position.z);
    if (!solid) continue;
    if (has_layers(m, l) || (l.kind == LocationKind::Container && l.open.value_or(false))) {
      add_cabinet(m, l, s.board_thickness, s.furniture_rgb, out);
    } else {
      out.push_back(box(
          {l.position.x - l.size->x / 2, l.position.y - l.size->y / 2, l.position.z},
          {l.position.x + l.size->x / 2, l.position.y + l.size->y / 2, l.position.z + l.size->z},
          s.furniture_rgb));
    }
  }
  for (const map::Object& o : m.objects) {
    if (o.holder) continue;
    const auto rgb = catalog.rgb(o.color);
    if (!rgb)
      throw InputError(
          source, o.line,
          o.id + ": the camera cannot paint color '" + o.color + "' (not in the catalog's colors)");
    const Vec3& c = o.position;
    const Vec3& z = *o.size;
    Primitive p = box({c.x - z.x / 2, c.y - z.y / 2, c.z - z.z / 2},
                      {c.x + z.x / 2, c.y + z.y / 2, c.z + z.z / 2}, *rgb);
    switch (catalog.shape_class(o.shape).value_or(ShapeClass::Box)) {
      case ShapeClass::Box:
        break;
      case ShapeClass::Cylinder:
        p.kind = Primitive::Kind::Cylinder;
        p.centre = c;
        p.radius = std::min(z.x, z.y) / 2;
        break;
      case ShapeClass::Sphere:
        p.kind = Primitive::Kind::Sphere;
        p.centre = c;
        p.radius = std::min({z.x, z.y, z.z}) / 2;
        break;
    }
    out.push_back(p);
  }
  if (floor) {
    Primitive p{Primitive::Kind::Floor, {0, 0, *floor}, {0, 0, *floor}, {}, 0, s.floor_rgb};
    out.push_back(p);
  }
  return out;
}

// The camera's axes in the world (optical convention: x right, y down, z forward).
struct Frame {
  Vec3 right, down, forward;
};

Frame frame_of(const CameraPose& pose) {
  const Vec3 f = detail::normalized(sub(pose.look_at, pose.position));
  Vec3 r = detail::cross(f, {0, 0, 1});
  if (detail::norm(r) < 1e-9) r = {0, -1, 0};  // looking straight down or up
  r = detail::normalized(r);
  return {r, detail::cross(f, r), f};
}

// The rotation (columns right, down, forward) as a unit quaternion (w, x, y, z).
void to_quaternion(const Frame& f, double q[4]) {
  const double m[3][3] = {{f.right.x, f.down.x, f.forward.x},
                          {f.right.y, f.down.y, f.forward.y},
                          {f.right.z, f.down.z, f.forward.z}};
  const double trace = m[0][0] + m[1][1] + m[2][2];
  if (trace > 0) {
    const double s = 2 * std::sqrt(trace + 1);
    q[0] = s / 4, q[1] = (m[2][1] - m[1][2]) / s, q[2] = (m[0][2] - m[2][0]) / s,
    q[3] = (m[1][0] - m[0][1]) / s;
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const double s = 2 * std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]);
    q[0] = (m[2][1] - m[1][2]) / s, q[1] = s / 4, q[2] = (m[0][1] + m[1][0]) / s,
    q[3] = (m[0][2] + m[2][0]) / s;
  } else if (m[1][1] > m[2][2]) {
    const double s = 2 * std::sqrt(1 + m[1][1] - m[0][0] - m[2][2]);
    q[0] = (m[0][2] - m[2][0]) / s, q[1] = (m[0][1] + m[1][0]) / s, q[2] = s / 4,
    q[3] = (m[1][2] + m[2][1]) / s;
  } else {
    const double s = 2 * std::sqrt(1 + m[2][2] - m[0][0] - m[1][1]);
    q[0] = (m[1][0] - m[0][1]) / s, q[1] = (m[0][2] + m[2][0]) / s, q[2] = (m[1][2] + m[2][1]) / s,
    q[3] = s / 4;
  }
}

// A cloud in a camera's image layout, taken from `pose`, its points to be filled.
PointCloud organized_cloud(int width, int height, const CameraPose& pose, const Frame& f) {
  PointCloud cloud;
  cloud.width = static_cast<std::uint32_t>(width);
  cloud.height = static_cast<std::uint32_t>(height);
  cloud.origin = pose.position;
  to_quaternion(f, cloud.orientation);
  cloud.points.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  return cloud;
}

std::array<int, 4> all_pixels(const CameraSettings& s) { return {0, 0, s.width, s.height}; }

// The pixels [u0, u1) x [v0, v1) a primitive can cover: its bounding box's corners projected.
std::array<int, 4> screen_rect(const Primitive& p, const CameraPose& pose, const Frame& f,
                               double focal, const CameraSettings& s) {
  if (p.kind == Primitive::Kind::Floor) return all_pixels(s);
  double u0 = kInf, u1 = -kInf, v0 = kInf, v1 = -kInf;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner{i & 1 ? p.hi.x : p.lo.x, i & 2 ? p.hi.y : p.lo.y, i & 4 ? p.hi.z : p.lo.z};
    const Vec3 rel = sub(corner, pose.position);
    const double z = dot(rel, f.forward);
    if (z < 1e-3) return all_pixels(s);  // the box reaches behind the camera
    const double u = focal * dot(rel, f.right) / z + s.width / 2.0;
    const double v = focal * dot(rel, f.down) / z + s.height / 2.0;
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  return {std::clamp(static_cast<int>(std::floor(u0)), 0, s.width),
          std::clamp(static_cast<int>(std::floor(v0)), 0, s.height),
          std::clamp(static_cast<int>(std::ceil(u1)) + 1, 0, s.width),
          std::clamp(static_cast<int>(std::ceil(v1)) + 1, 0, s.height)};
}

std::array<std::uint8_t, 3> rgb_setting(const llmbt::detail::ConfigReader& r, const YAML::Node& n,
                                        std::string_view what) {
  const std::vector<double> v = r.numbers(n, what, 3);
  std::array<std::uint8_t, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (v[i] < 0 || v[i] > 255) r.fail(n, std::string(what) + ": channels are 0..255");
    out[i] = static_cast<std::uint8_t>(v[i]);
  }
  return out;
}

}  // namespace

CameraSettings load_camera_settings(const std::string& path) {
  return llmbt::detail::yaml_errors_as_input(path, [&]() -> CameraSettings {
    const YAML::Node root = llmbt::detail::read_yaml_file(path);
    CameraSettings s;
    if (root.IsNull()) return s;
    const llmbt::detail::ConfigReader r(path);
    auto vec = [&](const YAML::Node& n, std::string_view what) {
      const std::vector<double> v = r.numbers(n, what, 3);
      return Vec3{v[0], v[1], v[2]};
    };
    for (const auto& entry : r.mapping(root, "the camera settings")) {
      const std::string key = r.key(entry.first);
      const YAML::Node& v = entry.second;
      if (key == "resolution") {
        if (!v.IsSequence() || v.size() != 2) r.fail(v, "resolution: expected [width, height]");
        s.width = r.positive_int(v[0], "width");
        s.height = r.positive_int(v[1], "height");
        if (s.width > 4096 || s.height > 4096) r.fail(v, "resolution: at most 4096 x 4096");
      } else if (key == "fov_y_deg") {
        s.fov_y_deg = r.between(v, key, 1, 170);
      } else if (key == "range") {
        const std::vector<double> range = r.lengths(v, key, 2);
        s.min_range = range[0];
        s.max_range = range[1];
        if (s.min_range >= s.max_range) r.fail(v, "range: the near end must be below the far end");
      } else if (key == "depth_noise" || key == "color_noise") {
        (key == "depth_noise" ? s.depth_noise : s.color_noise) = r.between(v, key, 0, 1e3);
      } else if (key == "shading") {
        s.shading = r.between(v, key, 0, 1);
      } else if (key == "board_thickness") {
        s.board_thickness = r.positive(v, key);
      } else if (key == "furniture_rgb" || key == "floor_rgb") {
        (key == "furniture_rgb" ? s.furniture_rgb : s.floor_rgb) = rgb_setting(r, v, key);
      } else if (key == "fixed_mount") {
        for (const auto& m : r.mapping(v, key)) {
          const std::string k = r.key(m.first);
          if (k == "position")
            s.fixed_mount.position = vec(m.second, k);
          else if (k == "look_at")
            s.fixed_mount.look_at = vec(m.second, k);
          else
            r.fail(m.first, "unknown fixed_mount setting '" + k + "' (position, look_at)");
        }
      } else if (key == "mobile_height" || key == "look_range" || key == "view_above" ||
                 key == "view_distance") {
        (key == "mobile_height" ? s.mobile_height
         : key == "look_range"  ? s.look_range
         : key == "view_above"  ? s.view_above
                                : s.view_distance) = r.positive(v, key);
      } else if (key == "max_views") {
        s.max_views = r.positive_int(v, key);
      } else {
        r.fail(entry.first, "unknown camera setting '" + key + "'");
      }
    }
    return s;
  });
}

Camera::Camera(CameraSettings settings, Catalog catalog, map::ExtentRules extents)
    : settings_(settings), catalog_(std::move(catalog)), extents_(std::move(extents)) {}

SemanticMap Camera::with_extents(const SemanticMap& scene) const {
  SemanticMap m = scene;
  map::complete_extents(m, extents_);
  return m;
}

CameraPose Camera::pose_for(const SemanticMap& scene) const { return views_for(scene).front(); }

std::vector<CameraPose> Camera::views_for(const SemanticMap& given) const {
  const SemanticMap scene = with_extents(given);
  const CameraSettings& s = settings_;
  const Vec3& base = scene.robot.position;
  if (scene.robot.kind == map::RobotKind::FixedManipulator)
    return {{add(base, s.fixed_mount.position), add(base, s.fixed_mount.look_at)}};
  const Location* room = nullptr;
  if (const Location* at = scene.robot.at ? scene.find_location(*scene.robot.at) : nullptr) {
    std::vector<const Location*> chain = map::ancestors(scene, *at);
    chain.insert(chain.begin(), at);
    for (const Location* l : chain)
      if (!room && l->kind == LocationKind::Room) room = l;
  }

  // The furniture and containers of the robot's room within look_range, nearest first.
  std::vector<std::pair<double, const Location*>> near;
  for (const Location& f : scene.locations) {
    if ((f.kind != LocationKind::Furniture && f.kind != LocationKind::Container) ||
        (room && !part_of(scene, f, room->id)))
      continue;
    const double d = std::hypot(f.position.x - base.x, f.position.y - base.y);
    if (d <= s.look_range) near.emplace_back(d, &f);
  }
  std::sort(near.begin(), near.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<CameraPose> views;
  for (const auto& [distance, f] : near) {
    // Every level things rest on: its top, or the heights of its layers and slots, to the cm.
    std::vector<double> levels;
    for (const Location& l : scene.locations)
      if (part_of(scene, l, f->id))
        levels.push_back(std::round(map::support_height(l) * 100) / 100);
    if (levels.empty()) levels.push_back(map::support_height(*f));
    std::sort(levels.begin(), levels.end());
    levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
    // Aim at the part of its footprint nearest the robot (the inner half), where it will reach,
    // from out in front of it, as far as the robot is but at least view_distance: a camera
    // square to the face sees into a shelf that one at its edge or end would not.
    auto aim = [&](double centre, double size, double at) {
      return std::clamp(at, centre - size / 4, centre + size / 4);
    };
    const double ax = aim(f->position.x, f->size->x, base.x),
                 ay = aim(f->position.y, f->size->y, base.y);
    const Vec3 front = front_of(*f, base);
    const double back = std::max(s.view_distance, std::hypot(base.x - ax, base.y - ay));
    for (std::size_t i = 0; i < levels.size(); ++i) {
      if (views.size() == static_cast<std::size_t>(s.max_views)) return views;
      // Under a board (a level above it), just over the level; over the top, as high as it goes.
      const double up = i + 1 < levels.size() ? std::min(levels[i] + s.view_above, s.mobile_height)
                                              : s.mobile_height;
      views.push_back(
          {{ax + back * front.x, ay + back * front.y, base.z + up}, {ax, ay, levels[i]}});
    }
  }
  if (views.empty()) {  // nothing near: ahead along +x, tilted down
    const Vec3 eye{base.x, base.y, base.z + s.mobile_height};
    views.push_back({eye, {eye.x + 1, eye.y, eye.z - 0.5}});
  }
  return views;
}

PointCloud Camera::capture(const SemanticMap& scene, const CameraPose& pose, std::uint64_t seed,
                           const std::string& source) const {
  const CameraSettings& s = settings_;
  const std::vector<Primitive> things = primitives(with_extents(scene), s, catalog_, source);
  const Frame f = frame_of(pose);
  const double focal = s.height / 2.0 / std::tan(s.fov_y_deg * std::numbers::pi / 360);

  const std::size_t n = static_cast<std::size_t>(s.width) * s.height;
  // Kept from frame to frame (per thread): a 640x480 frame's 20 MB of them, handed back to the
  // kernel and faulted in afresh each time, took more than half of its time.
  thread_local std::vector<Vec3> rays;
  thread_local std::vector<Hit> hits;
  thread_local std::vector<const Primitive*> seen;
  rays.resize(n);
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) {
      const double x = (u + 0.5 - s.width / 2.0) / focal, y = (v + 0.5 - s.height / 2.0) / focal;
      rays[v * s.width + u] =
          detail::normalized(add(add(scale(f.right, x), scale(f.down, y)), f.forward));
    }
  hits.assign(n, Hit{});
  seen.assign(n, nullptr);
  for (const Primitive& p : things) {
    const auto [u0, v0, u1, v1] = screen_rect(p, pose, f, focal, s);
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * s.width + u;
        const double before = hits[i].t;
        intersect(p, pose.position, rays[i], hits[i]);
        if (hits[i].t < before) seen[i] = &p;
      }
  }

  PointCloud cloud = organized_cloud(s.width, s.height, pose, f);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0, 1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    Point& p = cloud.points[i];
    const double t = hits[i].t;
    if (!seen[i] || t < s.min_range || t > s.max_range) {
      p.x = p.y = p.z = nan;
      continue;
    }
    const double range = t + unit(rng) * s.depth_noise * t * t;
    const Vec3 at = add(pose.position, scale(rays[i], range));
    p.x = static_cast<float>(at.x), p.y = static_cast<float>(at.y), p.z = static_cast<float>(at.z);
    const double light = 1 - s.shading * (1 - std::abs(dot(hits[i].normal, rays[i])));
    std::uint8_t* out[3] = {&p.r, &p.g, &p.b};
    for (int c = 0; c < 3; ++c)
      *out[c] = static_cast<std::uint8_t>(
          std::clamp(std::lround(seen[i]->rgb[c] * light + unit(rng) * s.color_noise), 0L, 255L));
  }
  return cloud;
}

PointCloud cloud_from_rgbd(const RgbdFrame& frame, const CameraPose& pose, const CameraSettings& s,
                           std::uint64_t seed) {
  const auto n = static_cast<std::size_t>(std::max(0, frame.width)) *
                 static_cast<std::size_t>(std::max(0, frame.height));
  if (n == 0 || frame.rgb.size() != 3 * n || frame.depth_m.size() != n)
    throw std::invalid_argument("an RGB-D frame's colour and depth do not match its size");
  const Frame f = frame_of(pose);
  const double focal = frame.height / 2.0 / std::tan(s.fov_y_deg * std::numbers::pi / 360);
  PointCloud cloud = organized_cloud(frame.width, frame.height, pose, f);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0, 1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * frame.width + u;
      Point& p = cloud.points[i];
      // The ray through the pixel's centre, one unit along the view axis.
      const Vec3 ray = add(add(scale(f.right, (u + 0.5 - frame.width / 2.0) / focal),
                               scale(f.down, (v + 0.5 - frame.height / 2.0) / focal)),
                           f.forward);
      const double range = frame.depth_m[i] * detail::norm(ray);
      if (!(range >= s.min_range && range <= s.max_range)) {
        p.x = p.y = p.z = nan;
        continue;
      }
      const double depth = frame.depth_m[i] * (1 + unit(rng) * s.depth_noise * range);
      const Vec3 at = add(pose.position, scale(ray, depth));
      p.x = static_cast<float>(at.x), p.y = static_cast<float>(at.y),
      p.z = static_cast<float>(at.z);
      p.r = frame.rgb[3 * i], p.g = frame.rgb[3 * i + 1], p.b = frame.rgb[3 * i + 2];
    }
  return cloud;
}

}  // namespace llmbt::perception
