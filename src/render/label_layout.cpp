#include "label_layout.hpp"

#include <algorithm>
#include <limits>

namespace llmbt::render::picture {

Box grow(const Box& b, double by) { return {b.x0 - by, b.y0 - by, b.x1 + by, b.y1 + by}; }

double overlap(const Box& a, const Box& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const double h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0;
}

double distance(const Box& a, const Box& b) {
  const double dx = std::max({0.0, a.x0 - b.x1, b.x0 - a.x1});
  const double dy = std::max({0.0, a.y0 - b.y1, b.y0 - a.y1});
  return std::max(dx, dy);
}

namespace {

// The advance of a character in DejaVu Sans, in em; other letters about 0.62.
double advance(unsigned char c) {
  if (c >= '0' && c <= '9') return 0.636;
  if (c >= 'A' && c <= 'Z') return 0.7;
  switch (c) {
    case 'i':
    case 'j':
    case 'l':
      return 0.278;
    case 'f':
    case 't':
      return 0.39;
    case 'r':
      return 0.411;
    case 'm':
      return 0.974;
    case 'w':
      return 0.818;
    case 'c':
    case 's':
    case 'z':
      return 0.55;
    case ' ':
    case '.':
    case ',':
    case ':':
    case ';':
    case '\'':
      return 0.32;
    case '(':
    case ')':
    case '-':
      return 0.39;
    case '_':
      return 0.5;
    default:
      return c >= 0x80 ? 0.84 : 0.62;  // the lead byte of a UTF-8 character: "—", "−"
  }
}

// Joins `parts` greedily into lines no wider than `width`.
std::vector<std::string> fill_lines(const std::vector<std::string>& parts, double width,
                                    double size) {
  std::vector<std::string> lines;
  for (const std::string& part : parts) {
    if (!lines.empty() && text_width(lines.back() + part, size) <= width)
      lines.back() += part;
    else
      lines.push_back(part);
  }
  return lines;
}

// `text` cut after every `separator`, which stays with the part before it.
std::vector<std::string> parts_of(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at = text.find(separator); at != std::string::npos;
       at = text.find(separator, start)) {
    parts.push_back(text.substr(start, at + 1 - start));
    start = at + 1;
  }
  if (start < text.size()) parts.push_back(text.substr(start));
  return parts;
}

}  // namespace

double text_width(const std::string& text, double size) {
  double em = 0;
  for (unsigned char c : text)
    if ((c & 0xC0) != 0x80) em += advance(c);  // UTF-8 continuation bytes take no room
  return 1.04 * em * size;
}

std::vector<std::string> wrap_id(const std::string& id, double width, double size) {
  return fill_lines(parts_of(id, '_'), width, size);
}

std::vector<std::string> wrap_words(const std::string& text, double width, double size) {
  std::vector<std::string> lines = fill_lines(parts_of(text, ' '), width, size);
  for (std::string& line : lines)
    if (!line.empty() && line.back() == ' ') line.pop_back();
  return lines;
}

double Label::width() const {
  double w = 0;
  for (const std::string& line : lines) w = std::max(w, text_width(line, size));
  return bold ? w * 1.1 : w;
}

std::vector<Box> beside(const Box& a, double w, double h, const std::vector<double>& gaps) {
  std::vector<Box> out;
  for (double g : gaps) {
    const double left = a.cx() - w / 2, top = a.cy() - h / 2;
    out.push_back({left, a.y1 + g, left + w, a.y1 + g + h});          // below
    out.push_back({left, a.y0 - g - h, left + w, a.y0 - g});          // above
    out.push_back({a.x1 + g, top, a.x1 + g + w, top + h});            // right
    out.push_back({a.x0 - g - w, top, a.x0 - g, top + h});            // left
    out.push_back({a.x1 + g, a.y1 + g, a.x1 + g + w, a.y1 + g + h});  // below right
    out.push_back({a.x0 - g - w, a.y1 + g, a.x0 - g, a.y1 + g + h});  // below left
    out.push_back({a.x1 + g, a.y0 - g - h, a.x1 + g + w, a.y0 - g});  // above right
    out.push_back({a.x0 - g - w, a.y0 - g - h, a.x0 - g, a.y0 - g});  // above left
  }
  return out;
}

Box inside_top(const Box& area, double w, double h, double inset) {
  return {area.cx() - w / 2, area.y0 + inset, area.cx() + w / 2, area.y0 + inset + h};
}

Box inside_top_left(const Box& area, double w, double h, double inset) {
  return {area.x0 + inset, area.y0 + inset, area.x0 + inset + w, area.y0 + inset + h};
}

std::vector<Box> column(const Box& anchor, const Box& area, double w, double h, bool right) {
  const double x0 = right ? area.x1 + 8 : area.x0 - 8 - w;
  std::vector<Box> out;
  for (int k = 0; k < 80; ++k) {
    const int step = (k % 2 ? 1 : -1) * ((k + 1) / 2);  // 0, +1, -1, +2, ...: whole steps
    const double dy = step * h / 2;                     // 0, +h/2, -h/2, +h, ...
    const double y0 = anchor.cy() - h / 2 + dy;
    out.push_back({x0, y0, x0 + w, y0 + h});
  }
  return out;
}

LabelPlacer::Cost LabelPlacer::cost(const Box& b) const {
  Cost c;
  c.outside = b.width() * b.height() - overlap(b, bounds_);
  for (const Box& t : labels_) c.labels += overlap(b, t);
  for (const Box& t : things_) c.things += overlap(b, t);
  return c;
}

void LabelPlacer::place(Label& label, const std::vector<Box>& candidates, std::size_t own) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t chosen = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Cost c = cost(candidates[i]);
    const double area = candidates[i].width() * candidates[i].height();
    if (c.outside == 0 && c.labels == 0 && c.things <= (i < own ? 0.2 * area : 0)) {
      chosen = i;
      break;
    }
    // Leaving the picture is worst, then covering a label, then covering a thing.
    const double weighted = 10 * c.outside + 3 * c.labels + c.things;
    if (weighted < best) best = weighted, chosen = i;
  }
  label.box = candidates[chosen];
  labels_.push_back(grow(label.box, 1));
  label.leader = chosen >= own && distance(label.box, label.anchor) > 4;
}

}  // namespace llmbt::render::picture
