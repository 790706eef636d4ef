#pragma once
// The pieces of llmbt's HTML reports (`llmbt run --report`, `llmbt bench --report`): one
// self-contained page each, readable with no network.

#include <string>
#include <vector>

namespace llmbt::render {

std::string escape_html(const std::string& text);
/// A whole page: the title, the shared style sheet, `body`.
std::string html_page(const std::string& title, const std::string& body);
/// An SVG file (Graphviz's or map_svg's) without its XML prolog, to stand inside HTML.
std::string inline_svg(const std::string& svg);
/// The scene before and after a task, side by side (one above the other in a narrow window);
/// the pictures are map_svg's.
std::string scene_change_html(const std::string& before_svg, const std::string& after_svg);
/// "data:image/png;base64,..." for PNG bytes: a picture inside the page, nothing fetched.
std::string png_data_uri(const std::string& png);
/// Grouped bars: one group per label, one bar per series, shares 0..1.
std::string bar_chart(const std::vector<std::string>& labels,
                      const std::vector<std::vector<double>>& shares,
                      const std::vector<std::string>& series);

}  // namespace llmbt::render
