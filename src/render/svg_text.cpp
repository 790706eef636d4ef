#include "svg_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace llmbt::render::picture {

std::string num(double v) {
  const double tenths = std::round(v * 10);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", (tenths == 0 ? 0.0 : tenths) / 10);  // no "-0.0"
  std::string s = buf;
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string attr(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + xml_escape(value) + "\"";
}

namespace {

std::string paint(const Paint& p) {
  std::string s = attr("fill", p.fill.empty() ? "none" : p.fill);
  if (p.stroke.empty()) return s + attr("stroke", "none");
  s += attr("stroke", p.stroke) + attr("stroke-width", num(p.width));
  if (!p.dash.empty()) s += attr("stroke-dasharray", p.dash);
  return s;
}

std::string box_attributes(const Box& b) {
  return attr("x", num(b.x0)) + attr("y", num(b.y0)) + attr("width", num(b.width())) +
         attr("height", num(b.height()));
}

}  // namespace

void Svg::begin(const std::string& attributes) { out_ << "<g" << attributes << ">"; }

void Svg::end() { out_ << "</g>\n"; }

void Svg::title(const std::string& text) { out_ << "<title>" << xml_escape(text) << "</title>"; }

void Svg::rect(const Box& b, const Paint& p, double radius) {
  out_ << "<rect" << box_attributes(b);
  if (radius > 0) out_ << attr("rx", num(radius));
  out_ << paint(p) << "/>";
}

void Svg::ellipse(const Box& b, const Paint& p) {
  out_ << "<ellipse" << attr("cx", num(b.cx())) << attr("cy", num(b.cy()))
       << attr("rx", num(b.width() / 2)) << attr("ry", num(b.height() / 2)) << paint(p) << "/>";
}

void Svg::line(double x0, double y0, double x1, double y1, const Paint& p) {
  out_ << "<line" << attr("x1", num(x0)) << attr("y1", num(y0)) << attr("x2", num(x1))
       << attr("y2", num(y1)) << paint(p) << "/>";
}

void Svg::text(double x, double y, const std::string& s, double size, const std::string& extra) {
  out_ << "<text" << attr("x", num(x)) << attr("y", num(y)) << attr("font-size", num(size)) << extra
       << ">" << xml_escape(s) << "</text>";
}

void Svg::label(const Label& l) {
  if (l.leader) {
    // From the label's edge to the middle of what it names, nearest the label.
    const Box middle = grow(l.anchor, -std::min(l.anchor.width(), l.anchor.height()) / 4);
    const double x = std::clamp(l.anchor.cx(), l.box.x0, l.box.x1);
    const double y = std::clamp(l.anchor.cy(), l.box.y0, l.box.y1);
    line(x, y, std::clamp(x, middle.x0, middle.x1), std::clamp(y, middle.y0, middle.y1),
         {"", "#777", 0.6, ""});
  }
  out_ << "<text" << attr("data-label-for", l.for_id) << attr("font-size", num(l.size))
       << attr("fill", l.color) << (l.bold ? attr("font-weight", "bold") : "") << ">";
  const double line_height = l.size * 1.2;
  for (std::size_t i = 0; i < l.lines.size(); ++i)
    out_ << "<tspan" << attr("x", num(l.box.x0))
         << attr("y", num(l.box.y0 + l.size * 0.92 + line_height * static_cast<double>(i))) << ">"
         << xml_escape(l.lines[i]) << "</tspan>";
  out_ << "</text>";
}

}  // namespace llmbt::render::picture
