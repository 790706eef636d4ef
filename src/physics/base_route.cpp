#include "base_route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace llmbt::physics::detail {

using map::Vec3;

namespace {

constexpr double kCornerMargin = 0.05;  // m: route corners stand this far out of a footprint

// Whether the segment a-b passes through the inside of f (Liang-Barsky clipping).
bool crosses(const Vec3& a, const Vec3& b, const Footprint& f) {
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - f.x_lo, f.x_hi - a.x, a.y - f.y_lo, f.y_hi - a.y};
  for (int i = 0; i < 4; ++i) {
    if (std::abs(p[i]) < 1e-12) {
      if (q[i] <= 0) return false;  // parallel and outside
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return t1 - t0 > 1e-9;
}

bool free_line(const Vec3& a, const Vec3& b, const std::vector<Footprint>& around) {
  return std::none_of(around.begin(), around.end(),
                      [&](const Footprint& f) { return crosses(a, b, f); });
}

double length(const Vec3& a, const Vec3& b) { return std::hypot(b.x - a.x, b.y - a.y); }

}  // namespace

std::vector<Footprint> furniture_footprints(const map::SemanticMap& m, double clearance) {
  std::vector<Footprint> out;
  for (const map::Location& l : m.locations)
    if ((l.kind == map::LocationKind::Furniture || l.kind == map::LocationKind::Container) &&
        l.size)
      out.push_back(
          {l.position.x - l.size->x / 2 - clearance, l.position.y - l.size->y / 2 - clearance,
           l.position.x + l.size->x / 2 + clearance, l.position.y + l.size->y / 2 + clearance,
           l.position.z, l.position.z + l.size->z});
  return out;
}

std::vector<Vec3> base_route(const Vec3& from, const Vec3& to, const std::vector<Footprint>& all,
                             double spare) {
  // The base may start or end closer to a piece of furniture than the route keeps to others
  // (next to what it drives to): that footprint is kept only `spare` less wide.
  std::vector<Footprint> around;
  for (Footprint f : all) {
    if (f.over(from) || f.over(to)) {
      const double in = spare + 1e-3;
      f = {f.x_lo + in, f.y_lo + in, f.x_hi - in, f.y_hi - in, f.z_lo, f.z_hi};
    }
    if (!f.over(from) && !f.over(to)) around.push_back(f);
  }
  if (free_line(from, to, around)) return {to};
  std::vector<Vec3> nodes{from, to};
  for (const Footprint& f : around)
    for (double x : {f.x_lo - kCornerMargin, f.x_hi + kCornerMargin})
      for (double y : {f.y_lo - kCornerMargin, f.y_hi + kCornerMargin})
        nodes.push_back({x, y, from.z});
  // Dijkstra from node 0 to node 1; the graph is small (a few corners a piece of furniture).
  const std::size_t n = nodes.size();
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> previous(n, n);
  std::vector<bool> done(n, false);
  best[0] = 0;
  for (std::size_t round = 0; round < n; ++round) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && (u == n || best[i] < best[u])) u = i;
    if (u == n || std::isinf(best[u]) || u == 1) break;
    done[u] = true;
    for (std::size_t v = 0; v < n; ++v)
      if (!done[v] && best[u] + length(nodes[u], nodes[v]) < best[v] &&
          free_line(nodes[u], nodes[v], around)) {
        best[v] = best[u] + length(nodes[u], nodes[v]);
        previous[v] = u;
      }
  }
  if (previous[1] == n) return {to};
  std::vector<Vec3> path;
  for (std::size_t v = 1; v != 0; v = previous[v]) path.push_back(nodes[v]);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace llmbt::physics::detail
