#pragma once
// A colored point cloud as a 3D camera gives it, and its PCD / PLY files.
//
// Points are in the world frame, metres. An organized cloud keeps the camera's image layout
// (width x height, row by row) and marks pixels without a return by NaN coordinates; an
// unorganized one has height 1. `origin` is where the camera stood (PCD: VIEWPOINT).
//
//   PointCloud c = read_cloud("scene.pcd");   // .pcd (ascii, binary) or .ply (ascii, binary)
//   write_cloud(c, "scene.ply");
//
// The readers take the fields x y z with rgb / rgba (PCD, packed as PCL does) or red green
// blue (PLY); other fields are skipped. A malformed file is an InputError with its line.

#include <cstdint>
#include <string>
#include <vector>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::perception {

struct Point {
  float x = 0, y = 0, z = 0;
  std::uint8_t r = 0, g = 0, b = 0;
  bool valid() const { return x == x && y == y && z == z; }  // not NaN
};

struct PointCloud {
  std::uint32_t width = 0;
  std::uint32_t height = 1;
  std::vector<Point> points;  ///< width * height
  map::Vec3 origin;           ///< the camera's position
  /// The camera's orientation as a unit quaternion (w, x, y, z), camera frame to world.
  double orientation[4] = {1, 0, 0, 0};

  bool organized() const { return height > 1; }
  std::size_t valid_points() const;
};

/// By the file's extension, .pcd or .ply (case-insensitive). Throws InputError.
PointCloud read_cloud(const std::string& path);
/// Binary PCD (PCL's x y z rgb layout, VIEWPOINT from origin/orientation) or binary
/// little-endian PLY with red/green/blue, by extension. Throws InputError when it cannot write.
void write_cloud(const PointCloud& cloud, const std::string& path);

/// The text of one file format; read_cloud / write_cloud use these.
PointCloud parse_pcd(const std::string& bytes, const std::string& source);
PointCloud parse_ply(const std::string& bytes, const std::string& source);
std::string format_pcd(const PointCloud& cloud);
std::string format_ply(const PointCloud& cloud);

}  // namespace llmbt::perception
