#include "plane_survey.hpp"

#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "downsample.hpp"
#include "geometry.hpp"
#include "llmbt/percentile.hpp"

namespace llmbt::perception::detail {

using map::SupportPlane;

namespace {

// --- the survey: horizontal planes in the whole cloud -----------------------------------------

using Flat = pcl::PointCloud<pcl::PointXYZ>;

// Heights where planes may lie, lowest first: the z values with the most points within
// plane_distance of them (at least plane_min_points), each support_band from any with more.
std::vector<double> plane_heights(const Flat& points, const RecognizerSettings& s) {
  std::vector<double> z;
  z.reserve(points.size());
  for (const auto& p : points) z.push_back(p.z);
  std::sort(z.begin(), z.end());
  std::vector<std::size_t> count(z.size());
  for (std::size_t i = 0, lo = 0, hi = 0; i < z.size(); ++i) {
    while (z[lo] < z[i] - s.plane_distance) ++lo;
    while (hi < z.size() && z[hi] <= z[i] + s.plane_distance) ++hi;
    count[i] = hi - lo;
  }
  std::vector<std::size_t> densest(z.size());
  std::iota(densest.begin(), densest.end(), 0);
  std::stable_sort(densest.begin(), densest.end(),
                   [&](std::size_t a, std::size_t b) { return count[a] > count[b]; });
  std::vector<double> heights;
  for (std::size_t i : densest) {
    if (count[i] < static_cast<std::size_t>(s.plane_min_points)) break;
    if (std::none_of(heights.begin(), heights.end(),
                     [&](double h) { return std::abs(h - z[i]) < s.support_band; }))
      heights.push_back(z[i]);
  }
  std::sort(heights.begin(), heights.end());
  return heights;
}

using Cell = std::pair<long, long>;

// Clamped, so that a point kilometres off cannot overflow a neighbour's index.
Cell cell_of(const pcl::PointXYZ& p, double size) {
  auto index = [size](float v) { return std::lround(std::clamp(std::floor(v / size), -1e9, 1e9)); };
  return {index(p.x), index(p.y)};
}

struct CellHash {
  std::size_t operator()(const Cell& c) const {
    return std::hash<long>()(c.first) * 31 + std::hash<long>()(c.second);
  }
};

// The points near height h (within 2 plane_distance) by the plane_gap cell they lie in, and the
// cells where some of them are the plane's: in a survey_leaf column (in x-y) with no point in
// the support_band under them, in it or beside it. A wall crossing the height has such points
// (its columns slant a little with the camera's perspective); a plane has none.
struct Band {
  std::unordered_map<Cell, std::vector<std::size_t>, CellHash> near;
  std::set<Cell> flat;  // ordered: the parts come out in the same order every time
};

Band band_at(const Flat& points, double h, const RecognizerSettings& s) {
  const double near = 2 * s.plane_distance;
  std::unordered_set<Cell, CellHash> walled;
  std::vector<std::size_t> on;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double dz = points[i].z - h;
    if (dz < -s.support_band || dz > near) continue;
    if (dz >= -near) {
      on.push_back(i);
      continue;
    }
    const Cell c = cell_of(points[i], s.survey_leaf);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) walled.insert({c.first + dx, c.second + dy});
  }
  Band b;
  for (std::size_t i : on) {
    const Cell c = cell_of(points[i], s.plane_gap);
    b.near[c].push_back(i);
    if (!walled.count(cell_of(points[i], s.survey_leaf))) b.flat.insert(c);
  }
  return b;
}

// The parts of the plane at height h: its cells joined to their neighbours, each part with the
// points near h in its cells, at their median height, with their bounding box; a part narrower
// than min_plane_side is none.
std::vector<SupportPlane> plane_parts(const Flat& points, double h, const RecognizerSettings& s) {
  const Band band = band_at(points, h, s);
  std::vector<SupportPlane> out;
  std::unordered_set<Cell, CellHash> seen;
  for (const Cell& start : band.flat) {
    if (!seen.insert(start).second) continue;
    std::vector<Cell> todo{start};
    std::vector<double> heights;
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    while (!todo.empty()) {
      const Cell cell = todo.back();
      todo.pop_back();
      for (std::size_t i : band.near.at(cell)) {
        const auto& p = points[i];
        x0 = std::min<double>(x0, p.x), x1 = std::max<double>(x1, p.x);
        y0 = std::min<double>(y0, p.y), y1 = std::max<double>(y1, p.y);
        heights.push_back(p.z);
      }
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy) {
          const Cell next{cell.first + dx, cell.second + dy};
          if (band.flat.count(next) && seen.insert(next).second) todo.push_back(next);
        }
    }
    if (static_cast<int>(heights.size()) < s.plane_min_points || x1 - x0 < s.min_plane_side ||
        y1 - y0 < s.min_plane_side)
      continue;
    out.push_back(
        {{(x0 + x1) / 2, (y0 + y1) / 2, percentile_in_place(heights, 0.5)}, x1 - x0, y1 - y0});
  }
  return out;
}

}  // namespace

bool holds(const SupportPlane& p, double x, double y) {
  return std::abs(x - p.centre.x) <= p.size_x / 2 && std::abs(y - p.centre.y) <= p.size_y / 2;
}

namespace {

// The top of an object: no larger than an object, over a larger plane not far below it.
bool object_top(const SupportPlane& p, const std::vector<SupportPlane>& all,
                const RecognizerSettings& s) {
  if (std::max(p.size_x, p.size_y) > s.max_object_size) return false;
  return std::any_of(all.begin(), all.end(), [&](const SupportPlane& q) {
    const double below = p.centre.z - q.centre.z;
    return below >= s.support_band && below <= s.max_object_height &&
           q.size_x * q.size_y > p.size_x * p.size_y && holds(q, p.centre.x, p.centre.y);
  });
}

}  // namespace

// The horizontal planes of the whole cloud above height `floor` that could carry objects: the
// densest heights, each split into its parts in x-y, less the tops of objects. Lowest first.
std::vector<SupportPlane> surveyed_planes(const PointCloud& input, double floor,
                                          const RecognizerSettings& s) {
  Flat::Ptr all(new Flat);
  all->reserve(input.points.size());
  for (const Point& q : input.points)
    if (q.valid()) all->push_back(pcl::PointXYZ(q.x, q.y, q.z));
  all->is_dense = false;  // the grid leaves out infinite points
  const Flat::Ptr points = downsampled<pcl::PointXYZ>(all, s.survey_leaf);
  std::vector<SupportPlane> planes;
  for (double h : plane_heights(*points, s))
    if (h > floor)
      for (const SupportPlane& p : plane_parts(*points, h, s)) planes.push_back(p);
  std::vector<SupportPlane> out;
  for (const SupportPlane& p : planes)
    if (!object_top(p, planes, s)) out.push_back(p);
  return out;
}

}  // namespace llmbt::perception::detail
