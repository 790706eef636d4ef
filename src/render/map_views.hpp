#pragma once
// The views a map picture is made of (map_picture.cpp): from above, the whole map or one piece
// of furniture up close, and from the side, a shelf's layers at their heights. Each view draws
// itself, labels included, as one section of the picture.

#include <set>
#include <string>
#include <vector>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::render::picture {

// The map as drawn: every extent completed, and the ids whose extent was inferred.
struct Scene {
  map::SemanticMap map;
  std::set<std::string> inferred;
};

// What one view shows.
struct ViewContent {
  std::string heading;
  const map::Location* carrier = nullptr;       // up close; nullptr: the whole map
  std::vector<const map::Location*> locations;  // to draw, each after what carries it
  std::vector<const map::Object*> objects;
  std::set<std::string> labelled;  // the ids this view labels (others are drawn unlabelled)
  bool side = false;               // from the side instead of from above
};

struct Section {
  std::string svg;  // drawn from the origin
  double width = 0, height = 0;
};

// `max_width`: the room the section may take across.
Section draw_view(const Scene& scene, const ViewContent& content, double max_width);
// What the outlines, fills and shapes of the views mean, in rows `max_width` px wide.
Section draw_legend(double max_width);

}  // namespace llmbt::render::picture
