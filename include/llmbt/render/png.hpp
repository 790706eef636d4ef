#pragma once
// Pixels as PNG bytes (cairo), for pictures drawn elsewhere: a physics world's rendered frames
// in the run report. An SVG as PNG is svg_to_png (map_picture.hpp).

#include <cstdint>
#include <string>
#include <vector>

namespace llmbt::render {

/// A picture of `width` x `height` pixels as PNG bytes; `rgb` holds 3 bytes a pixel (red,
/// green, blue), rows top to bottom. Throws std::invalid_argument when its size is not
/// width * height * 3 or a side is outside 1..32767.
std::string rgb_to_png(const std::vector<std::uint8_t>& rgb, int width, int height);

}  // namespace llmbt::render
