#pragma once
// Pictures through Graphviz (libgvc): the `render` component, the only part of llmbt that links
// Graphviz. bt::to_dot (core) writes the DOT text this lays out.

#include <cstddef>
#include <string>

namespace llmbt::render {

/// Graphviz's layout time grows fast with the tree (10,000 leaves: 12 s): pictures are drawn for
/// trees of at most this many nodes; text, DOT and XML have no such bound.
inline constexpr std::size_t kMostPictureNodes = 2000;

/// Lays out DOT with Graphviz's `dot` and returns the file content in `format`: "svg" or "png".
/// Throws std::invalid_argument for another format, std::runtime_error if Graphviz fails.
std::string render_graphviz(const std::string& dot, const std::string& format);

}  // namespace llmbt::render
