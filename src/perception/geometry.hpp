#pragma once
// Vector arithmetic on map::Vec3 for the camera and the recognizer. Private to the module.

#include <algorithm>
#include <cmath>
#include <vector>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::perception::detail {

using map::Vec3;

// The q-quantile of v (q in [0, 1]); reorders v (nth_element).
inline double percentile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::ptrdiff_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 scale(const Vec3& a, double k) { return {a.x * k, a.y * k, a.z * k}; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a) { return scale(a, 1 / norm(a)); }
inline double distance(const Vec3& a, const Vec3& b) { return norm(sub(a, b)); }

}  // namespace llmbt::perception::detail
