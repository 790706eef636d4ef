#pragma once
// A semantic map drawn as one self-contained SVG (`llmbt map render`, the scenes in the HTML
// reports), and that SVG as PNG through librsvg. Written by hand, not by Graphviz: the same
// bytes on every machine. The map library itself draws nothing.

#include <string>

#include "llmbt/map/extents.hpp"
#include "llmbt/map/semantic_map.hpp"

namespace llmbt::render {

/// The picture of `m`: the whole map from above (rooms, furniture, surfaces, containers open or
// closed, slots, objects in their colours and shapes, the robot), each piece of furniture that
// carries something up close, from the side when its layers or slots stand at several heights,
// a scale bar per view, a legend, and the extents that `rules` had to infer, drawn dashed and
// listed. Every location, object and the robot is a `<g data-id="...">`, labelled by a
// `<text data-label-for="...">` in one of the views. `title`: the scene name when empty.
std::string map_svg(const map::SemanticMap& m, const map::ExtentRules& rules,
                    const std::string& title = "");

/// `svg` as a PNG `width` px wide, the height in proportion, on white. Throws
// std::runtime_error when librsvg cannot read or draw it.
std::string svg_to_png(const std::string& svg, int width);

}  // namespace llmbt::render
