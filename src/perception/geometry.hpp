#pragma once
// Vector arithmetic on map::Vec3 for the camera and the recognizer. Private to the module.

#include <algorithm>
#include <cmath>
#include <vector>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::perception::detail {

using map::Vec3;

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
