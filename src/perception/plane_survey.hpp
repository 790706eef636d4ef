#pragma once
// Private to the perception module: the survey of a whole cloud for horizontal support planes,
// used when the places map leaves a location without an extent (src/perception/README.md,
// "Places without extents").

#include <vector>

#include "llmbt/map/extents.hpp"
#include "llmbt/perception/point_cloud.hpp"
#include "llmbt/perception/recognizer.hpp"

namespace llmbt::perception::detail {

// The horizontal planes of the whole cloud above height `floor` that could carry objects: the
// densest heights, each split into its parts in x-y, less the tops of objects. Lowest first.
std::vector<map::SupportPlane> surveyed_planes(const PointCloud& input, double floor,
                                               const RecognizerSettings& s);

// Whether (x, y) lies over plane p's footprint.
bool holds(const map::SupportPlane& p, double x, double y);

}  // namespace llmbt::perception::detail
