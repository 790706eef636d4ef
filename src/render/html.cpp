// The pieces of llmbt's self-contained HTML pages (inline CSS, SVG and PNG, no script, nothing
// fetched): the page with its style sheet, inline pictures, the scene before and after, a bar
// chart.
#include "llmbt/render/html.hpp"

#include <algorithm>
#include <cstdint>
#include <sstream>

#include "svg_text.hpp"

namespace llmbt::render {
namespace {

const char* kStyle = R"(<style>
body { font: 15px/1.45 system-ui, sans-serif; margin: 2em auto; max-width: 1100px; color: #222; padding: 0 1em; }
h1 { font-size: 1.6em; margin-bottom: .2em; } h2 { margin-top: 1.8em; border-bottom: 1px solid #ddd; }
.sub { color: #666; } table { border-collapse: collapse; margin: .6em 0; }
th, td { border: 1px solid #ccc; padding: .25em .6em; text-align: right; }
th:first-child, td:first-child { text-align: left; } th { background: #f3f3f3; }
.ok { color: #1a7f37; font-weight: 600; } .fail { color: #c62828; font-weight: 600; }
.kept { background: #e6f4ea; } .dropped { color: #888; text-decoration: line-through; }
.kw { display: inline-block; border-radius: 3px; padding: 0 .35em; margin: 0 .15em; font-size: .9em; }
.kw-Action { background: #fde2c8; } .kw-Target { background: #d5e8fd; }
.kw-Destination { background: #dff3d8; } .kw-Location { background: #efe0fb; }
.tree { overflow-x: auto; border: 1px solid #eee; padding: .4em; margin: .4em 0 1.2em; }
.tree svg { max-width: 100%; height: auto; }
.timeline { position: relative; height: 46px; border-bottom: 2px solid #888; margin: 1.5em 4em 3.2em 0; }
.mark { position: absolute; bottom: -6px; width: 10px; height: 10px; border-radius: 5px; transform: translateX(-5px); }
.mark span { position: absolute; top: 14px; left: -4px; white-space: nowrap; font-size: .8em; }
.mark.low span { top: 30px; } .m-disturbance span { top: -22px; color: #c62828; }
.m-update { background: #1565c0; } .m-disturbance { background: #c62828; } .m-end { background: #1a7f37; }
.m-perception { background: #757575; } .m-perception span { top: -22px; color: #616161; }
.scenes { display: flex; flex-wrap: wrap; gap: 1em; margin: .4em 0 1.2em; }
.scenes figure { flex: 1 1 480px; min-width: 0; margin: 0; border: 1px solid #eee; padding: .4em; }
.scenes figcaption { font-weight: 600; margin-bottom: .3em; }
.scenes svg { display: block; width: 100%; height: auto; }
.frames { display: flex; flex-wrap: wrap; gap: .8em; margin: .4em 0 1.2em; }
.frames figure { width: 320px; margin: 0; } .frames img { display: block; width: 320px; height: auto; }
.frames figcaption { font-size: .85em; color: #444; margin-top: .2em; }
pre { background: #f7f7f7; padding: .6em; white-space: pre-wrap; }
details { margin: .3em 0; } summary { cursor: pointer; }
</style>)";

}  // namespace

std::string escape_html(const std::string& text) { return picture::xml_escape(text); }

std::string html_page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
         escape_html(title) + "</title>" + kStyle + "</head><body>\n" + body + "\n</body></html>\n";
}

// Strips the XML prolog and DOCTYPE Graphviz puts before <svg>, so it can stand inline.
std::string inline_svg(const std::string& svg) {
  const std::size_t at = svg.find("<svg");
  return at == std::string::npos ? std::string() : svg.substr(at);
}

std::string scene_change_html(const std::string& before_svg, const std::string& after_svg) {
  return "<div class=\"scenes\"><figure data-scene=\"before\"><figcaption>Before</figcaption>" +
         inline_svg(before_svg) +
         "</figure><figure data-scene=\"after\"><figcaption>After</figcaption>" +
         inline_svg(after_svg) + "</figure></div>";
}

// Base64 (RFC 4648): each 3 bytes become 4 digits of 6 bits; '=' pads the last group.
std::string png_data_uri(const std::string& png) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string uri = "data:image/png;base64,";
  uri.reserve(uri.size() + (png.size() + 2) / 3 * 4);
  for (std::size_t at = 0; at < png.size(); at += 3) {
    const std::size_t n = std::min<std::size_t>(3, png.size() - at);
    std::uint32_t group = 0;
    for (std::size_t k = 0; k < 3; ++k)
      group = group << 8 | (k < n ? static_cast<unsigned char>(png[at + k]) : 0U);
    for (std::size_t k = 0; k < 4; ++k) uri += k <= n ? kDigits[(group >> (18 - 6 * k)) & 63] : '=';
  }
  return uri;
}

std::string bar_chart(const std::vector<std::string>& labels,
                      const std::vector<std::vector<double>>& shares,
                      const std::vector<std::string>& series) {
  static const char* colors[] = {"#1565c0", "#8e24aa", "#ef6c00", "#1a7f37", "#66bb6a"};
  const int bar = 14, gap = 4, group = static_cast<int>(series.size()) * (bar + gap) + 40;
  const int height = 200, left = 40, width = left + group * static_cast<int>(labels.size()) + 20;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
      << height + 70 << "\" role=\"img\" aria-label=\"success per case\">";
  for (int p = 0; p <= 100; p += 25) {
    const int y = 10 + height - height * p / 100;
    svg << "<line x1=\"" << left << "\" x2=\"" << width << "\" y1=\"" << y << "\" y2=\"" << y
        << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y + 4
        << "\" font-size=\"11\" text-anchor=\"end\">" << p << "%</text>";
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int x0 = left + 10 + group * static_cast<int>(i);
    for (std::size_t k = 0; k < series.size(); ++k) {
      const int h = static_cast<int>(height * shares[i][k]);
      svg << "<rect x=\"" << x0 + static_cast<int>(k) * (bar + gap) << "\" y=\"" << 10 + height - h
          << "\" width=\"" << bar << "\" height=\"" << h << "\" fill=\"" << colors[k % 5]
          << "\"><title>" << escape_html(labels[i] + ": " + series[k]) << "</title></rect>";
    }
    svg << "<text x=\"" << x0 << "\" y=\"" << height + 28 << "\" font-size=\"11\">"
        << escape_html(labels[i].substr(0, 16)) << "</text>";
  }
  for (std::size_t k = 0; k < series.size(); ++k)
    svg << "<rect x=\"" << left + 10 + 110 * static_cast<int>(k) << "\" y=\"" << height + 46
        << "\" width=\"12\" height=\"12\" fill=\"" << colors[k % 5] << "\"/><text x=\""
        << left + 26 + 110 * static_cast<int>(k) << "\" y=\"" << height + 57
        << "\" font-size=\"12\">" << escape_html(series[k]) << "</text>";
  svg << "</svg>";
  return svg.str();
}

}  // namespace llmbt::render
