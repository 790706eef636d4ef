#pragma once
// SVG written by hand for the map pictures: numbers to a tenth of a pixel, escaped text, and the
// few elements they use, each painted by attributes (no style sheet, which would leak into the
// HTML page an SVG is inlined in).

#include <sstream>
#include <string>

#include "label_layout.hpp"

namespace llmbt::render::picture {

std::string num(double v);
std::string xml_escape(const std::string& text);
// ` name="value"`, escaped.
std::string attr(const std::string& name, const std::string& value);

// How a shape is painted; an empty fill or stroke is none.
struct Paint {
  std::string fill, stroke;
  double width = 1;
  std::string dash;  // stroke-dasharray
};

class Svg {
 public:
  // A <g> with `attributes` (formatted with attr()), closed by end().
  void begin(const std::string& attributes = "");
  void end();
  void title(const std::string& text);
  void rect(const Box& b, const Paint& p, double radius = 0);
  void ellipse(const Box& b, const Paint& p);
  void line(double x0, double y0, double x1, double y1, const Paint& p);
  // Text with its baseline at y; `extra` are more attributes.
  void text(double x, double y, const std::string& s, double size, const std::string& extra = "");
  // A placed label, with its leader line when it has one.
  void label(const Label& l);
  // Markup written elsewhere, as it is.
  void raw(const std::string& markup) { out_ << markup; }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

}  // namespace llmbt::render::picture
