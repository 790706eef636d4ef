#pragma once
// Private to the perception module: the voxel grid both the recognizer's stages and its plane
// survey thin a cloud with.

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>

namespace llmbt::perception::detail {

// `in` on a voxel grid of `leaf`: the centroid of each voxel's points.
template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr downsampled(const typename pcl::PointCloud<PointT>::Ptr& in,
                                                  double leaf) {
  typename pcl::PointCloud<PointT>::Ptr out(new pcl::PointCloud<PointT>);
  pcl::VoxelGrid<PointT> grid;
  grid.setInputCloud(in);
  const auto l = static_cast<float>(leaf);
  grid.setLeafSize(l, l, l);
  grid.filter(*out);
  return out;
}

}  // namespace llmbt::perception::detail
