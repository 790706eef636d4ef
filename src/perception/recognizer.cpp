#include "llmbt/perception/recognizer.hpp"

#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/conditional_euclidean_clustering.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "../common/config_reader.hpp"
#include "../common/yaml_file.hpp"
#include "downsample.hpp"
#include "geometry.hpp"
#include "llmbt/percentile.hpp"
#include "plane_survey.hpp"

namespace llmbt::perception {
namespace {

using map::Location;
using map::LocationKind;
using map::SemanticMap;
using map::SupportPlane;
using map::Vec3;
using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;
using detail::downsampled;
using detail::holds;
using detail::surveyed_planes;
using llmbt::percentile_in_place;

// A place an object can rest on: a height and the footprint over it.
struct Support {
  const Location* location;
  double height;
  double x0, x1, y0, y1;
  double free;    // how high objects on it can be
  int depth;      // nesting: a slot is deeper than its layer
  bool surveyed;  // a plane's surface the places do not have: a location always goes first
  bool covers(double x, double y, double margin = 0) const {
    return x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin;
  }
};

// The box of a shelf or an open container, whose walls the crop leaves out.
struct Walls {
  double x0, x1, y0, y1, z0, z1;
};

bool has_layers(const SemanticMap& m, const Location& l) {
  for (const Location& c : m.locations)
    if (c.kind == LocationKind::Layer && c.parent == l.id) return true;
  return false;
}

// The supports of the places' locations, then of the surveyed planes' surfaces.
std::vector<Support> supports_of(const SemanticMap& places, const std::vector<Location>& surveyed,
                                 const RecognizerSettings& s) {
  std::vector<Support> out;
  for (const Location& l : places.locations) {
    if (l.kind == LocationKind::Room) continue;
    // The footprint: its own, else the nearest ancestor's.
    const std::vector<const Location*> up = map::ancestors(places, l);
    const Location* sized = l.size ? &l : nullptr;
    for (const Location* p : up)
      if (!sized && p->size) sized = p;
    const int depth = static_cast<int>(up.size()) + 1;
    if (!sized) continue;
    const bool top = l.kind == LocationKind::Furniture || l.kind == LocationKind::Container;
    const double free = !top && l.size ? l.size->z : s.max_object_height;
    out.push_back({&l, map::support_height(l), sized->position.x - sized->size->x / 2,
                   sized->position.x + sized->size->x / 2, sized->position.y - sized->size->y / 2,
                   sized->position.y + sized->size->y / 2, free, depth, false});
  }
  for (const Location& l : surveyed)
    out.push_back({&l, l.position.z, l.position.x - l.size->x / 2, l.position.x + l.size->x / 2,
                   l.position.y - l.size->y / 2, l.position.y + l.size->y / 2, l.size->z, 1, true});
  return out;
}

std::vector<Walls> walls_of(const SemanticMap& places) {
  std::vector<Walls> out;
  for (const Location& l : places.locations) {
    const bool cabinet = (l.kind == LocationKind::Furniture && has_layers(places, l)) ||
                         (l.kind == LocationKind::Container && l.open.value_or(false));
    if (!cabinet || !l.size) continue;
    out.push_back({l.position.x - l.size->x / 2, l.position.x + l.size->x / 2,
                   l.position.y - l.size->y / 2, l.position.y + l.size->y / 2, l.position.z,
                   l.position.z + l.size->z});
  }
  return out;
}

bool in_wall(const Walls& w, const pcl::PointXYZRGB& p, double margin) {
  const bool inside =
      p.x >= w.x0 && p.x <= w.x1 && p.y >= w.y0 && p.y <= w.y1 && p.z >= w.z0 && p.z <= w.z1;
  return inside &&
         (p.x < w.x0 + margin || p.x > w.x1 - margin || p.y < w.y0 + margin || p.y > w.y1 - margin);
}

class Stopwatch {
 public:
  double lap() {  // milliseconds since the last lap
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Chromaticity and brightness of a point, for the clustering condition.
struct Tint {
  float r, g, b, sum;
};
Tint tint_of(const pcl::PointXYZRGB& p) {
  const float sum = static_cast<float>(p.r) + p.g + p.b + 1.0f;
  return {p.r / sum, p.g / sum, p.b / sum, sum};
}

// What one cluster's points say before its support is known.
struct Blob {
  Cloud::Ptr points{new Cloud};
  double min_z = 0, top = 0;
  Vec3 low, high;  // bounding box
  Vec3 mean;
};

Blob measure(Cloud::Ptr points) {
  Blob b;
  b.points = std::move(points);
  std::vector<double> z;
  b.low = {1e9, 1e9, 1e9};
  b.high = {-1e9, -1e9, -1e9};
  for (const auto& p : *b.points) {
    b.low = {std::min<double>(b.low.x, p.x), std::min<double>(b.low.y, p.y),
             std::min<double>(b.low.z, p.z)};
    b.high = {std::max<double>(b.high.x, p.x), std::max<double>(b.high.y, p.y),
              std::max<double>(b.high.z, p.z)};
    b.mean = detail::add(b.mean, {p.x, p.y, p.z});
    z.push_back(p.z);
  }
  b.mean = detail::scale(b.mean, 1.0 / static_cast<double>(b.points->size()));
  b.min_z = percentile_in_place(z, 0.02);
  // The top face: the median of the points in the highest 8 mm (noise pushes the maximum up).
  std::vector<double> top;
  for (double v : z)
    if (v >= b.high.z - 0.008) top.push_back(v);
  b.top = percentile_in_place(top, 0.5);
  return b;
}

// RANSAC on a cluster; the share of its points the model explains, and the coefficients.
double fit(const Cloud::Ptr& points, int model, const RecognizerSettings& s,
           pcl::ModelCoefficients& coefficients) {
  pcl::SACSegmentation<pcl::PointXYZRGB> sac;
  sac.setModelType(model);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(s.fit_distance);
  sac.setRadiusLimits(s.min_radius, s.max_radius);
  sac.setMaxIterations(200);
  sac.setInputCloud(points);
  pcl::PointIndices inliers;
  sac.segment(inliers, coefficients);
  if (points->empty() || coefficients.values.empty()) return 0;
  return static_cast<double>(inliers.indices.size()) / static_cast<double>(points->size());
}

// The smallest rectangle around the footprint (1 degree steps), robust to stray points.
struct Rectangle {
  double cx, cy, length, width, yaw_deg;
};

Rectangle footprint(const Cloud& points) {
  Rectangle best{0, 0, 0, 0, 0};
  double best_area = 1e18;
  std::vector<double> a, b;
  a.reserve(points.size());
  b.reserve(points.size());
  for (int deg = -45; deg < 45; ++deg) {
    const double t = deg * std::numbers::pi / 180, c = std::cos(t), s = std::sin(t);
    a.clear();
    b.clear();
    for (const auto& p : points) {
      a.push_back(c * p.x + s * p.y);
      b.push_back(-s * p.x + c * p.y);
    }
    const double a0 = percentile_in_place(a, 0.01), a1 = percentile_in_place(a, 0.99);
    const double b0 = percentile_in_place(b, 0.01), b1 = percentile_in_place(b, 0.99);
    const double area = (a1 - a0) * (b1 - b0);
    if (area < best_area - 1e-12) {
      best_area = area;
      const double ma = (a0 + a1) / 2, mb = (b0 + b1) / 2;
      best = {c * ma - s * mb, s * ma + c * mb, a1 - a0, b1 - b0, static_cast<double>(deg)};
    }
  }
  return best;
}

std::array<std::uint8_t, 3> mean_color(const Cloud& points) {
  double sum[3] = {0, 0, 0};
  for (const auto& p : points) sum[0] += p.r, sum[1] += p.g, sum[2] += p.b;
  const auto n = static_cast<double>(points.size());
  return {static_cast<std::uint8_t>(std::lround(sum[0] / n)),
          static_cast<std::uint8_t>(std::lround(sum[1] / n)),
          static_cast<std::uint8_t>(std::lround(sum[2] / n))};
}

// The support under a blob: the highest one at or below its lowest point whose footprint holds
// its centre, the most deeply nested on a tie; a location of the places before a surveyed plane.
const Support* support_under(const std::vector<Support>& supports, const Vec3& centre,
                             double lowest, double tolerance) {
  const Support* best = nullptr;
  for (const Support& s : supports) {
    if (!s.covers(centre.x, centre.y) || s.height > lowest + 0.005 || s.height < lowest - tolerance)
      continue;
    if (!best || (best->surveyed && !s.surveyed) ||
        (best->surveyed == s.surveyed &&
         (s.height > best->height + 1e-6 ||
          (std::abs(s.height - best->height) <= 1e-6 && s.depth > best->depth))))
      best = &s;
  }
  return best;
}

// A cluster's shape, centre and size, its bottom being at `bottom`.
struct Shape {
  ShapeClass kind = ShapeClass::Box;
  Vec3 centre, size;
  double yaw_deg = 0;
};

// The share of points within `d` of an upright cylinder's side or top.
double on_cylinder(const Cloud& points, double cx, double cy, double r, double top, double d) {
  int n = 0;
  for (const auto& p : points) {
    const double radial = std::hypot(p.x - cx, p.y - cy);
    n += (std::abs(radial - r) <= d && p.z <= top + d) ||
         (std::abs(p.z - top) <= d && radial <= r + d);
  }
  return static_cast<double>(n) / static_cast<double>(points.size());
}

// The share of points within `d` of a box's sides or top (footprint r, top at `top`).
double on_box(const Cloud& points, const Rectangle& r, double top, double d) {
  const double t = r.yaw_deg * std::numbers::pi / 180, c = std::cos(t), s = std::sin(t);
  int n = 0;
  for (const auto& p : points) {
    const double a = std::abs(c * (p.x - r.cx) + s * (p.y - r.cy)) - r.length / 2;
    const double b = std::abs(-s * (p.x - r.cx) + c * (p.y - r.cy)) - r.width / 2;
    const bool side = (std::abs(a) <= d && b <= d) || (std::abs(b) <= d && a <= d);
    n += side || (std::abs(p.z - top) <= d && a <= d && b <= d);
  }
  return static_cast<double>(n) / static_cast<double>(points.size());
}

// Model selection: a sphere (RANSAC), an upright cylinder (a circle fitted to the side by
// RANSAC, the top from the points) and a box (the minimal footprint rectangle) are each fitted,
// and the one that explains the most points wins; a sphere must also rest on `bottom`. A box
// seen only from the front (its footprint much shallower along the line of sight than wide)
// is taken to be as deep as it is wide: its back is out of sight.
Shape fit_shape(const Blob& b, double bottom, const Vec3& eye, const RecognizerSettings& s) {
  const Vec3 extent = detail::sub(b.high, b.low);
  const double width = std::max(extent.x, extent.y), height = b.top - bottom;
  const double d = s.fit_distance;

  pcl::ModelCoefficients sphere;
  double sphere_share = fit(b.points, pcl::SACMODEL_SPHERE, s, sphere);
  if (sphere_share > 0 && std::abs(sphere.values[2] - sphere.values[3] - bottom) > 0.015)
    sphere_share = 0;

  Cloud::Ptr side(new Cloud);
  for (const auto& p : *b.points)
    if (p.z < b.top - 2 * d) side->push_back(pcl::PointXYZRGB(p.x, p.y, 0, 0, 0, 0));
  pcl::ModelCoefficients circle;
  double cylinder_share = 0;
  if (side->size() >= 10 && fit(side, pcl::SACMODEL_CIRCLE2D, s, circle) > 0 &&
      std::abs(2 * circle.values[2] - width) <= 0.25 * width)
    cylinder_share =
        on_cylinder(*b.points, circle.values[0], circle.values[1], circle.values[2], b.top, d);

  Rectangle rect = footprint(*b.points);
  const double box_share = on_box(*b.points, rect, b.top, d);

  if (sphere_share > box_share && sphere_share > cylinder_share) {
    const double r = sphere.values[3];
    return {ShapeClass::Sphere,
            {sphere.values[0], sphere.values[1], bottom + r},
            {2 * r, 2 * r, 2 * r}};
  }
  if (cylinder_share > box_share) {
    const double diameter = 2 * circle.values[2];
    return {ShapeClass::Cylinder,
            {circle.values[0], circle.values[1], bottom + height / 2},
            {diameter, diameter, height}};
  }
  // The footprint axis nearer the line of sight, and how far the far side may lie behind.
  const double t = rect.yaw_deg * std::numbers::pi / 180;
  Vec3 along{std::cos(t), std::sin(t), 0};
  double& depth = std::abs(along.x * (rect.cx - eye.x) + along.y * (rect.cy - eye.y)) >=
                          std::abs(-along.y * (rect.cx - eye.x) + along.x * (rect.cy - eye.y))
                      ? rect.length
                      : (along = {-along.y, along.x, 0}, rect.width);
  const double across = &depth == &rect.length ? rect.width : rect.length;
  if (depth < 0.6 * across) {
    const double sign = along.x * (rect.cx - eye.x) + along.y * (rect.cy - eye.y) >= 0 ? 1 : -1;
    rect.cx += sign * along.x * (across - depth) / 2;
    rect.cy += sign * along.y * (across - depth) / 2;
    depth = across;
  }
  return {ShapeClass::Box,
          {rect.cx, rect.cy, bottom + height / 2},
          {rect.length, rect.width, height},
          rect.yaw_deg};
}

// Clustering can cut one object in two where the camera sees a face edge-on (the rows of a top
// face seen from just above it lie far apart): fragments of one tint whose boxes nearly touch
// are joined.
std::vector<Blob> join_fragments(std::vector<Blob> blobs, const RecognizerSettings& s) {
  auto tint = [](const Blob& b) {
    double sum[3] = {0, 0, 0};
    for (const auto& p : *b.points) sum[0] += p.r, sum[1] += p.g, sum[2] += p.b;
    const double total = sum[0] + sum[1] + sum[2] + 1;
    return std::array<double, 4>{sum[0] / total, sum[1] / total, sum[2] / total,
                                 total / static_cast<double>(b.points->size())};
  };
  auto gap = [](const Blob& a, const Blob& b) {
    const double dx = std::max({a.low.x - b.high.x, b.low.x - a.high.x, 0.0});
    const double dy = std::max({a.low.y - b.high.y, b.low.y - a.high.y, 0.0});
    const double dz = std::max({a.low.z - b.high.z, b.low.z - a.high.z, 0.0});
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  };
  for (bool joined = true; joined;) {  // ends: every join removes a blob
    joined = false;
    for (std::size_t i = 0; i < blobs.size() && !joined; ++i)
      for (std::size_t j = i + 1; j < blobs.size() && !joined; ++j) {
        const auto a = tint(blobs[i]), b = tint(blobs[j]);
        const double chroma = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        if (chroma > s.chromaticity_distance ||
            std::min(a[3], b[3]) / std::max(a[3], b[3]) < s.brightness_ratio ||
            gap(blobs[i], blobs[j]) > s.fragment_gap)
          continue;
        *blobs[i].points += *blobs[j].points;
        blobs[i] = measure(blobs[i].points);
        blobs.erase(blobs.begin() + static_cast<std::ptrdiff_t>(j));
        joined = true;
      }
  }
  return blobs;
}

// --- the stages -------------------------------------------------------------------------------

// crop: the points over a support, within its free height, not in a wall.
Cloud::Ptr crop(const PointCloud& input, const std::vector<Support>& supports,
                const std::vector<Walls>& walls, const RecognizerSettings& s, Recognition& out) {
  Cloud::Ptr cropped(new Cloud);
  cropped->reserve(input.points.size() / 2);
  for (const Point& q : input.points) {
    if (!q.valid()) continue;
    ++out.input_points;
    pcl::PointXYZRGB p(q.r, q.g, q.b);
    p.x = q.x, p.y = q.y, p.z = q.z;
    const bool over = std::any_of(supports.begin(), supports.end(), [&](const Support& u) {
      return u.covers(p.x, p.y) && p.z >= u.height - s.support_band && p.z <= u.height + u.free;
    });
    if (!over) continue;
    if (std::any_of(walls.begin(), walls.end(),
                    [&](const Walls& w) { return in_wall(w, p, s.wall_margin); }))
      continue;
    cropped->push_back(p);
  }
  return cropped;
}

// The height of the horizontal plane RANSAC fits to a band around support height h, or h when
// it finds none there.
double fitted_height(const Cloud::Ptr& band, double h, const RecognizerSettings& s, int& found) {
  if (static_cast<int>(band->size()) < s.plane_min_points) return h;
  pcl::SACSegmentation<pcl::PointXYZRGB> sac;
  sac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setAxis(Eigen::Vector3f(0, 0, 1));
  sac.setEpsAngle(s.plane_angle_deg * std::numbers::pi / 180);
  sac.setDistanceThreshold(s.plane_distance);
  sac.setMaxIterations(100);
  sac.setInputCloud(band);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients c;
  sac.segment(inliers, c);
  if (static_cast<int>(inliers.indices.size()) < s.plane_min_points || c.values.size() != 4 ||
      std::abs(c.values[2]) <= 1e-6)
    return h;
  const double fitted = -c.values[3] / c.values[2];
  if (std::abs(fitted - h) > s.support_band) return h;
  ++found;
  return fitted;
}

// planes: at each distinct support height, the plane and the board edge under it come out.
Cloud::Ptr without_planes(const Cloud::Ptr& cloud, const std::vector<Support>& supports,
                          const RecognizerSettings& s, int& found) {
  std::vector<double> heights;
  for (const Support& u : supports)
    if (std::none_of(heights.begin(), heights.end(),
                     [&](double h) { return std::abs(h - u.height) < 0.005; }))
      heights.push_back(u.height);
  std::vector<bool> removed(cloud->size(), false);
  for (double h : heights) {
    auto at_height = [&](const pcl::PointXYZRGB& p) {
      return std::any_of(supports.begin(), supports.end(), [&](const Support& u) {
        return std::abs(u.height - h) < 0.005 && u.covers(p.x, p.y);
      });
    };
    Cloud::Ptr band(new Cloud);
    std::vector<std::size_t> band_index;
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      const auto& p = (*cloud)[i];
      if (!removed[i] && std::abs(p.z - h) <= s.support_band && at_height(p)) {
        band->push_back(p);
        band_index.push_back(i);
      }
    }
    const double plane = fitted_height(band, h, s, found);
    for (std::size_t k = 0; k < band->size(); ++k)
      if ((*band)[k].z <= plane + s.plane_distance) removed[band_index[k]] = true;
  }
  Cloud::Ptr objects(new Cloud);
  for (std::size_t i = 0; i < cloud->size(); ++i)
    if (!removed[i]) objects->push_back((*cloud)[i]);
  return objects;
}

// clusters: neighbours join when their tint and brightness are close too.
std::vector<pcl::PointIndices> clusters_of(const Cloud::Ptr& objects, const RecognizerSettings& s) {
  std::vector<pcl::PointIndices> clusters;
  if (objects->empty()) return clusters;
  const double chroma2 = s.chromaticity_distance * s.chromaticity_distance;
  const double ratio = s.brightness_ratio;
  pcl::ConditionalEuclideanClustering<pcl::PointXYZRGB> cec;
  cec.setInputCloud(objects);
  cec.setConditionFunction(
      [chroma2, ratio](const pcl::PointXYZRGB& a, const pcl::PointXYZRGB& b, float) {
        const Tint ta = tint_of(a), tb = tint_of(b);
        const double dr = ta.r - tb.r, dg = ta.g - tb.g, db = ta.b - tb.b;
        const double light = std::min(ta.sum, tb.sum) / std::max(ta.sum, tb.sum);
        return dr * dr + dg * dg + db * db <= chroma2 && light >= ratio;
      });
  cec.setClusterTolerance(static_cast<float>(s.cluster_tolerance));
  cec.setMinClusterSize(s.cluster_min_points);
  cec.segment(clusters);
  return clusters;
}

// The clusters that can be objects (fragments joined, structure left out), lowest first, so
// that what a blob stands on is placed before it.
std::vector<Blob> object_blobs(const Cloud::Ptr& objects,
                               const std::vector<pcl::PointIndices>& clusters,
                               const RecognizerSettings& s, int& structure) {
  std::vector<Blob> fragments;
  for (const auto& c : clusters) {
    Cloud::Ptr points(new Cloud);
    for (int i : c.indices) points->push_back((*objects)[static_cast<std::size_t>(i)]);
    fragments.push_back(measure(points));
  }
  std::vector<Blob> blobs;
  for (Blob& b : join_fragments(std::move(fragments), s)) {
    const Vec3 extent = detail::sub(b.high, b.low);
    if (std::max({extent.x, extent.y, extent.z}) > s.max_object_size) {
      ++structure;
      continue;
    }
    blobs.push_back(std::move(b));
  }
  std::sort(blobs.begin(), blobs.end(),
            [](const Blob& a, const Blob& b) { return a.min_z < b.min_z; });
  return blobs;
}

// The detection a blob stands on: another's top just under its lowest point (or a little lower,
// that top being hidden under it), their footprints meeting, above the support under it.
std::optional<std::size_t> stacked_on(const Blob& b, const std::vector<Detection>& seen,
                                      const Support* under, const RecognizerSettings& s) {
  std::optional<std::size_t> on;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const Detection& o = seen[i];
    const double top = o.centre.z + o.size.z / 2;
    const bool meets = std::abs(b.mean.x - o.centre.x) < o.size.x / 2 + 0.01 &&
                       std::abs(b.mean.y - o.centre.y) < o.size.y / 2 + 0.01;
    const double gap = b.min_z - top;
    if (meets && gap >= -s.stack_tolerance && gap <= s.stack_gap &&
        (!under || top > under->height + s.stack_tolerance))
      on = i;
  }
  return on;
}

// fitting: each blob's support (or the detection under it), shape, color and name.
void fit_objects(const std::vector<Blob>& blobs, const std::vector<Support>& supports,
                 const Vec3& eye, const RecognizerSettings& s, const Catalog& catalog,
                 Recognition& out) {
  for (const Blob& b : blobs) {
    Detection d;
    d.points = b.points->size();
    // A flat cluster is a top face whose sides are hidden: its support is whatever is below.
    const bool flat = b.high.z - b.low.z < s.min_object_height;
    const Support* under =
        support_under(supports, b.mean, b.min_z, flat ? s.max_object_height : s.support_tolerance);
    d.on = stacked_on(b, out.objects, under, s);
    if (flat && d.on && out.objects[*d.on].color == catalog.color_name(mean_color(*b.points))) {
      ++out.structure_clusters;  // the top face of the one below, seen apart
      continue;
    }
    if (d.on && out.objects[*d.on].shape_class != ShapeClass::Sphere &&
        b.min_z > out.objects[*d.on].centre.z + out.objects[*d.on].size.z / 2) {
      // The one below reaches up to where this one begins: its top was hidden under it.
      Detection& below = out.objects[*d.on];
      const double bottom_of_below = below.centre.z - below.size.z / 2;
      below.size.z = b.min_z - bottom_of_below;
      below.centre.z = bottom_of_below + below.size.z / 2;
    }
    if (!under && !d.on) continue;  // floating: not on anything the place knows
    const double bottom =
        d.on ? out.objects[*d.on].centre.z + out.objects[*d.on].size.z / 2 : under->height;
    d.support = d.on ? out.objects[*d.on].support : under->location->id;

    const Shape shape = fit_shape(b, bottom, eye, s);
    if (shape.size.z <= 0.001) {  // no height over its support: a piece of a surface left over
      ++out.structure_clusters;
      continue;
    }
    d.shape_class = shape.kind;
    d.centre = shape.centre;
    d.size = shape.size;
    d.yaw_deg = shape.yaw_deg;
    d.color = catalog.color_name(mean_color(*b.points));
    const KnownObject* known = catalog.identify(d.shape_class, d.color, d.size);
    d.name = known ? known->name : "unknown";
    d.shape = known ? known->shape : to_string(d.shape_class);
    if (known) d.category = known->category;
    out.objects.push_back(std::move(d));
  }
}

// The detections at `picks`, in that order, `on` pointing into the new list (what a picked one
// stands on is picked too: a stack shares its support).
std::vector<Detection> picked(const std::vector<Detection>& all,
                              const std::vector<std::size_t>& picks) {
  std::vector<std::size_t> where(all.size(), 0);
  for (std::size_t k = 0; k < picks.size(); ++k) where[picks[k]] = k;
  std::vector<Detection> out;
  for (std::size_t i : picks) {
    out.push_back(all[i]);
    if (out.back().on) out.back().on = where[*out.back().on];
  }
  return out;
}

// Report order: the supports' order (the places', then the surveyed surfaces), then z, x, y,
// stable across frames.
std::vector<Detection> in_report_order(const std::vector<Detection>& objects,
                                       const SemanticMap& places,
                                       const std::vector<Location>& surveyed) {
  auto rank_of = [&](const std::string& id) {
    for (std::size_t i = 0; i < places.locations.size(); ++i)
      if (places.locations[i].id == id) return i;
    for (std::size_t j = 0; j < surveyed.size(); ++j)
      if (surveyed[j].id == id) return places.locations.size() + j;
    return places.locations.size() + surveyed.size();
  };
  std::vector<std::size_t> rank(objects.size());
  for (std::size_t k = 0; k < objects.size(); ++k) rank[k] = rank_of(objects[k].support);
  std::vector<std::size_t> order(objects.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Detection &da = objects[a], &db = objects[b];
    if (rank[a] != rank[b]) return rank[a] < rank[b];
    if (std::abs(da.centre.z - db.centre.z) > 1e-6) return da.centre.z < db.centre.z;
    if (std::abs(da.centre.x - db.centre.x) > 1e-6) return da.centre.x < db.centre.x;
    return da.centre.y < db.centre.y;
  });
  return picked(objects, order);
}

// The stages, crop to fitting, over the places' supports and the surveyed surfaces.
Recognition detect(const PointCloud& input, const SemanticMap& places,
                   const std::vector<Location>& surveyed, const RecognizerSettings& s,
                   const Catalog& catalog) {
  Recognition out;
  Stopwatch clock;
  const std::vector<Support> supports = supports_of(places, surveyed, s);
  const Cloud::Ptr cropped = crop(input, supports, walls_of(places), s, out);
  out.times.crop = clock.lap();
  const Cloud::Ptr cloud = downsampled<pcl::PointXYZRGB>(cropped, s.voxel_leaf);
  out.times.voxel = clock.lap();
  const Cloud::Ptr objects = without_planes(cloud, supports, s, out.support_planes);
  out.kept_points = objects->size();
  out.times.planes = clock.lap();
  const std::vector<pcl::PointIndices> clusters = clusters_of(objects, s);
  out.times.clusters = clock.lap();
  fit_objects(object_blobs(objects, clusters, s, out.structure_clusters), supports, input.origin, s,
              catalog, out);
  out.objects = in_report_order(out.objects, places, surveyed);
  out.times.fitting = clock.lap();
  return out;
}

// Whether location l is where plane p lies: at its height, their footprints overlapping.
bool explains(const Location& l, const SupportPlane& p, double height) {
  return l.kind != LocationKind::Room && l.size &&
         std::abs(map::support_height(l) - p.centre.z) <= height &&
         std::abs(l.position.x - p.centre.x) < (l.size->x + p.size_x) / 2 &&
         std::abs(l.position.y - p.centre.y) < (l.size->y + p.size_y) / 2;
}

bool explained(const SemanticMap& places, const SupportPlane& p, double height) {
  return std::any_of(places.locations.begin(), places.locations.end(),
                     [&](const Location& l) { return explains(l, p, height); });
}

// The height of the floor: what the rooms, furniture and containers stand on (their lowest
// base), not a support; -infinity when the places have none.
double floor_of(const SemanticMap& places) {
  double floor = INFINITY;
  for (const Location& l : places.locations)
    if (l.kind == LocationKind::Room || l.kind == LocationKind::Furniture ||
        l.kind == LocationKind::Container)
      floor = std::min(floor, l.position.z);
  return std::isinf(floor) ? -INFINITY : floor;
}

// Names l surface_N, "surface N", the first N that neither m nor `more` uses.
void number_surface(Location& l, const SemanticMap& m, const std::vector<Location>& more) {
  for (int n = 1;; ++n) {  // ends: finitely many ids are taken
    const std::string id = "surface_" + std::to_string(n);
    if (m.contains_id(id) ||
        std::any_of(more.begin(), more.end(), [&](const Location& o) { return o.id == id; }))
      continue;
    l.id = id;
    l.name = "surface " + std::to_string(n);
    return;
  }
}

// The smallest room whose footprint holds (x, y), if any.
std::optional<std::string> room_at(const SemanticMap& m, double x, double y) {
  const Location* best = nullptr;
  for (const Location& r : m.locations)
    if (r.kind == LocationKind::Room && r.size && std::abs(x - r.position.x) <= r.size->x / 2 &&
        std::abs(y - r.position.y) <= r.size->y / 2 &&
        (!best || r.size->x * r.size->y < best->size->x * best->size->y))
      best = &r;
  return best ? std::optional<std::string>(best->id) : std::nullopt;
}

// A surface over each plane, so that what stands on it is found and can be reported; ids
// surface_1, surface_2, ... that the places do not use.
std::vector<Location> surfaces_over(const std::vector<SupportPlane>& planes,
                                    const SemanticMap& places, const map::ExtentRules& rules) {
  std::vector<Location> out;
  for (const SupportPlane& p : planes) {
    Location l;
    number_surface(l, places, out);
    l.kind = LocationKind::Surface;
    l.parent = room_at(places, p.centre.x, p.centre.y);
    l.position = p.centre;
    l.size = Vec3{p.size_x, p.size_y, rules.by_kind.at(LocationKind::Surface).z};
    out.push_back(std::move(l));
  }
  return out;
}

// The detections on the surveyed surfaces: where `may_add` and no location explains the plane,
// the surface joins the places as a new one; else they are dropped and counted as unmatched.
void settle(Recognition& r, SemanticMap& places, const std::vector<Location>& surveyed,
            const std::vector<SupportPlane>& planes, bool may_add, double height) {
  std::vector<bool> addable(surveyed.size()), used(surveyed.size(), false);
  for (std::size_t i = 0; i < surveyed.size(); ++i)
    addable[i] = may_add && !explained(places, planes[i], height);
  std::vector<std::size_t> unmatched(surveyed.size(), 0), keep;
  for (std::size_t k = 0; k < r.objects.size(); ++k) {
    std::size_t i = 0;
    while (i < surveyed.size() && surveyed[i].id != r.objects[k].support) ++i;
    if (i < surveyed.size() && !addable[i]) {
      unmatched[i] += r.objects[k].points;
      continue;
    }
    if (i < surveyed.size()) used[i] = true;
    keep.push_back(k);
  }
  r.objects = picked(r.objects, keep);
  std::map<std::string, std::string> renamed;  // the new surfaces are numbered from 1 again
  for (std::size_t i = 0; i < surveyed.size(); ++i) {
    if (unmatched[i] > 0) r.unmatched.push_back({planes[i], unmatched[i]});
    if (!used[i]) continue;
    Location l = surveyed[i];
    number_surface(l, places, {});
    renamed[surveyed[i].id] = l.id;
    r.new_surfaces.push_back(l.id);
    places.locations.push_back(std::move(l));
  }
  for (Detection& d : r.objects)
    if (auto it = renamed.find(d.support); it != renamed.end()) d.support = it->second;
}

// The stages with a surface over each plane, the detections on them settled.
Recognition detect_over(const PointCloud& input, SemanticMap& places,
                        const std::vector<SupportPlane>& planes, bool may_add,
                        const RecognizerSettings& s, const Catalog& catalog,
                        const map::ExtentRules& rules) {
  const std::vector<Location> surveyed = surfaces_over(planes, places, rules);
  Recognition r = detect(input, places, surveyed, s, catalog);
  settle(r, places, surveyed, planes, may_add, rules.plane_height);
  return r;
}

bool lacks_extents(const SemanticMap& m) {
  return std::any_of(m.locations.begin(), m.locations.end(),
                     [](const Location& l) { return !l.size; });
}

}  // namespace

RecognizerSettings load_recognizer_settings(const std::string& path) {
  return llmbt::detail::yaml_errors_as_input(path, [&]() -> RecognizerSettings {
    const YAML::Node root = llmbt::detail::read_yaml_file(path);
    RecognizerSettings s;
    if (root.IsNull()) return s;
    const llmbt::detail::ConfigReader r(path);
    const std::vector<std::pair<std::string_view, double RecognizerSettings::*>> lengths{
        {"voxel_leaf", &RecognizerSettings::voxel_leaf},
        {"support_band", &RecognizerSettings::support_band},
        {"wall_margin", &RecognizerSettings::wall_margin},
        {"max_object_height", &RecognizerSettings::max_object_height},
        {"plane_distance", &RecognizerSettings::plane_distance},
        {"plane_angle_deg", &RecognizerSettings::plane_angle_deg},
        {"cluster_tolerance", &RecognizerSettings::cluster_tolerance},
        {"chromaticity_distance", &RecognizerSettings::chromaticity_distance},
        {"brightness_ratio", &RecognizerSettings::brightness_ratio},
        {"max_object_size", &RecognizerSettings::max_object_size},
        {"support_tolerance", &RecognizerSettings::support_tolerance},
        {"stack_tolerance", &RecognizerSettings::stack_tolerance},
        {"fragment_gap", &RecognizerSettings::fragment_gap},
        {"stack_gap", &RecognizerSettings::stack_gap},
        {"min_object_height", &RecognizerSettings::min_object_height},
        {"fit_distance", &RecognizerSettings::fit_distance},
        {"min_inlier_share", &RecognizerSettings::min_inlier_share},
        {"min_radius", &RecognizerSettings::min_radius},
        {"max_radius", &RecognizerSettings::max_radius},
        {"survey_leaf", &RecognizerSettings::survey_leaf},
        {"plane_gap", &RecognizerSettings::plane_gap},
        {"min_plane_side", &RecognizerSettings::min_plane_side},
    };
    for (const auto& entry : r.mapping(root, "the recognizer settings")) {
      const std::string key = r.key(entry.first);
      auto it =
          std::find_if(lengths.begin(), lengths.end(), [&](auto& k) { return k.first == key; });
      if (it != lengths.end()) {
        s.*(it->second) = r.positive(entry.second, key);
      } else if (key == "plane_min_points") {
        s.plane_min_points = r.positive_int(entry.second, key);
      } else if (key == "cluster_min_points") {
        s.cluster_min_points = r.positive_int(entry.second, key);
      } else {
        r.fail(entry.first, "unknown recognizer setting '" + key + "'");
      }
    }
    if (s.min_inlier_share > 1) r.fail(root["min_inlier_share"], "min_inlier_share: at most 1");
    if (s.brightness_ratio > 1) r.fail(root["brightness_ratio"], "brightness_ratio: at most 1");
    if (s.min_radius >= s.max_radius) r.fail(root, "min_radius must be below max_radius");
    return s;
  });
}

Recognizer::Recognizer(RecognizerSettings settings, Catalog catalog, map::ExtentRules extents)
    : settings_(settings), catalog_(std::move(catalog)), extents_(std::move(extents)) {
  // PCL reports a model it cannot fit (too few points) on stderr; here that is an answer.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
}

Recognition Recognizer::recognize(const PointCloud& input, const SemanticMap& places) const {
  SemanticMap sites = places;
  sites.objects.clear();  // the places' objects are not used
  if (lacks_extents(sites)) return recognize_completing(input, std::move(sites));
  Recognition out = detect(input, sites, {}, settings_, catalog_);
  if (out.objects.empty()) {
    // Nothing on the places: is something standing on a plane outside them?
    Stopwatch clock;
    const std::vector<SupportPlane> planes =
        surveyed_planes(input, floor_of(sites) + extents_.plane_height, settings_);
    if (!planes.empty())
      out.unmatched =
          detect_over(input, sites, planes, false, settings_, catalog_, extents_).unmatched;
    out.times.survey = clock.lap();
  }
  out.locations = std::move(sites.locations);
  return out;
}

// The planes of the cloud give the missing extents (map::complete_extents, rule 2; those a
// location with an extent explains are its own), and a plane that no location explains becomes
// a new surface when objects stand on it.
Recognition Recognizer::recognize_completing(const PointCloud& input, SemanticMap sites) const {
  Stopwatch clock;
  const double height = extents_.plane_height;
  const std::vector<SupportPlane> planes =
      surveyed_planes(input, floor_of(sites) + height, settings_);
  std::vector<SupportPlane> free;
  for (const SupportPlane& p : planes)
    if (!explained(sites, p, height)) free.push_back(p);
  map::complete_extents(sites, extents_, free);
  const double survey = clock.lap();
  Recognition out = detect_over(input, sites, planes, true, settings_, catalog_, extents_);
  out.times.survey = survey;
  out.locations = std::move(sites.locations);
  return out;
}

std::string fresh_id(const SemanticMap& m, const Detection& d) {
  const std::string prefix = d.category == "obstacle" ? "obstacle_" : "object_";
  for (int n = 1;; ++n)  // ends: the map holds finitely many ids
    if (!m.contains_id(prefix + std::to_string(n))) return prefix + std::to_string(n);
}

map::Object to_object(const Detection& d, std::string id) {
  map::Object o;
  o.id = std::move(id);
  o.name = d.name;
  o.color = d.color;
  o.shape = d.shape;
  o.category = d.category;
  o.position = d.centre;
  o.size = d.size;
  o.on = d.support;
  return o;
}

map::SemanticMap to_semantic_map(const Recognition& r, const SemanticMap& places) {
  SemanticMap m = places;
  m.locations = r.locations;
  m.objects.clear();
  for (const Detection& d : r.objects) m.objects.push_back(to_object(d, fresh_id(m, d)));
  return m;
}

}  // namespace llmbt::perception
