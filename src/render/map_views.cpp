#include "map_views.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "label_layout.hpp"
#include "svg_text.hpp"

namespace llmbt::render::picture {
namespace {

using map::Location;
using map::LocationKind;
using map::Object;
using map::Vec3;

// Pixels.
constexpr double kHeading = 24;     // the view's heading line
constexpr double kPad = 18;         // around the drawing: room for labels beside things
constexpr double kSideLabels = 90;  // left of a side view, for the names of the layers
constexpr double kScaleBar = 26;    // under the drawing
constexpr double kCallouts = 110;   // each side of a close-up whose slots are too small for names
constexpr double kSlotText = 8.5;   // font sizes
constexpr double kObjectText = 9;

// The plane of a view, in metres: u across, v up. From above they are x and y; from the side u
// is x or y, mirrored when seen from the other side, and v is z.
struct Plane {
  bool side = false;
  bool across_y = false;
  double sign = 1;
  double u(const Vec3& p) const { return side ? sign * (across_y ? p.y : p.x) : p.x; }
  double v(const Vec3& p) const { return side ? p.z : p.y; }
  double across(const Vec3& size) const { return side && across_y ? size.y : size.x; }
  double up(const Vec3& size) const { return side ? size.z : size.y; }
};

struct Extent {
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
};

Extent united(const Extent& a, const Extent& b) {
  return {std::min(a.u0, b.u0), std::max(a.u1, b.u1), std::min(a.v0, b.v0), std::max(a.v1, b.v1)};
}

// A location's footprint from above; from the side, from its base up by size_z.
Extent extent_of(const Plane& p, const Location& l) {
  const double u = p.u(l.position), w = p.across(*l.size) / 2;
  if (p.side) return {u - w, u + w, l.position.z, l.position.z + l.size->z};
  return {u - w, u + w, l.position.y - l.size->y / 2, l.position.y + l.size->y / 2};
}

Extent extent_of(const Plane& p, const Object& o) {
  const double u = p.u(o.position), v = p.v(o.position);
  const double w = p.across(*o.size) / 2, h = p.up(*o.size) / 2;
  return {u - w, u + w, v - h, v + h};
}

// The robot from above: a mobile one's base is a disc of 0.5 m, a fixed one's a 0.16 m plate.
Extent robot_extent(const map::Robot& r) {
  const double half = r.kind == map::RobotKind::MobileManipulator ? 0.25 : 0.08;
  return {r.position.x - half, r.position.x + half, r.position.y - half, r.position.y + half};
}

// Metres in the plane to pixels in the section.
struct Projection {
  double scale = 1, u0 = 0, v1 = 0, left = 0, top = 0;
  double x(double u) const { return left + (u - u0) * scale; }
  double y(double v) const { return top + (v1 - v) * scale; }
  Box box(const Extent& e) const { return {x(e.u0), y(e.v1), x(e.u1), y(e.v0)}; }
};

// At least `least` px across and up, about the same centre: tiny things stay visible.
Box at_least(const Box& b, double least) {
  const double w = std::max(b.width(), least) / 2, h = std::max(b.height(), least) / 2;
  return {b.cx() - w, b.cy() - h, b.cx() + w, b.cy() + h};
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Paint location_paint(const Location& l, bool inferred) {
  Paint p;
  switch (l.kind) {
    case LocationKind::Room:
      p = {"#f7f5ef", "#a39a86", 1.6, ""};
      break;
    case LocationKind::Furniture:
      p = {"#ecdfc6", "#8a7049", 1.2, ""};
      break;
    case LocationKind::Container:
      p = {l.open.value_or(false) ? "#f3f7fa" : "#cddcea", "#3f6485", 1.6, ""};
      break;
    case LocationKind::Surface:
      p = {"#f4ead6", "#8a7049", 0.9, ""};
      break;
    case LocationKind::Layer:
      p = {"", "#8a7049", 0.9, ""};
      break;
    case LocationKind::Slot:
      p = {"#ffffff", "#9b9b9b", 0.8, ""};
      break;
  }
  if (l.generated)
    p.stroke = "#c26a00", p.dash = "1.5 2.5";  // dotted: a spot the world made
  else if (inferred)
    p.dash = "6 3";
  return p;
}

// The fill of a colour word ("red", "light blue"); grey for a word it does not know.
std::string object_fill(const std::string& color) {
  static const std::map<std::string, std::string> fills{
      {"red", "#d62728"},    {"green", "#2ca02c"},  {"blue", "#1f77b4"},   {"yellow", "#f2c300"},
      {"orange", "#ff7f0e"}, {"brown", "#8c564b"},  {"white", "#fbfbfb"},  {"grey", "#8c8c8c"},
      {"gray", "#8c8c8c"},   {"black", "#222222"},  {"purple", "#8e44ad"}, {"pink", "#f78fb3"},
      {"cyan", "#17becf"},   {"beige", "#e3d3a8"},  {"silver", "#c0c0c0"}, {"gold", "#d4a017"},
      {"violet", "#7f52c9"}, {"magenta", "#d0349b"}};
  const std::string c = lower(color);
  if (auto it = fills.find(c); it != fills.end()) return it->second;
  // "light blue", "dark_red": the last word.
  const std::size_t at = c.find_last_of(" _-");
  if (at != std::string::npos)
    if (auto it = fills.find(c.substr(at + 1)); it != fills.end()) return it->second;
  return fills.at("grey");
}

double corner(const Location& l) { return l.kind == LocationKind::Room ? 3 : 0; }

enum class Glyph { Box, Round, Ball, Other };

Glyph glyph_of(const std::string& shape) {
  const std::string s = lower(shape);
  if (s == "cube" || s == "cuboid" || s == "box" || s == "block") return Glyph::Box;
  if (s == "cylinder" || s == "can" || s == "bottle") return Glyph::Round;
  if (s == "sphere" || s == "ball") return Glyph::Ball;
  return Glyph::Other;
}

// Boxes square, cylinders round from above and upright from the side, balls round with a
// highlight, anything else a rounded rectangle.
void draw_glyph(Svg& svg, const Object& o, const Box& b, bool side, bool inferred) {
  const Paint p{object_fill(o.color), lower(o.color) == "white" ? "#555" : "#333", 0.8,
                inferred ? "3 2" : ""};
  const double least = std::min(b.width(), b.height());
  switch (glyph_of(o.shape)) {
    case Glyph::Box:
      svg.rect(b, p);
      break;
    case Glyph::Round:
      if (!side) {
        svg.ellipse(b, p);
        break;
      }
      svg.rect(b, p, least * 0.12);
      svg.ellipse({b.x0, b.y0 - b.width() * 0.12, b.x1, b.y0 + b.width() * 0.12}, p);
      break;
    case Glyph::Ball:
      svg.ellipse(b, p);
      svg.ellipse({b.x0 + b.width() * 0.22, b.y0 + b.height() * 0.18, b.cx() - b.width() * 0.02,
                   b.cy() - b.height() * 0.08},
                  {"#ffffff", "", 0, ""});
      break;
    case Glyph::Other:
      svg.rect(b, p, least * 0.3);
      break;
  }
}

std::string spaced(std::string id) {
  std::replace(id.begin(), id.end(), '_', ' ');
  return id;
}

// A nice length for a scale bar: 1, 2 or 5 times a power of ten, 50 to 160 px long.
double scale_bar_metres(double px_per_m) {
  double best = 1;
  for (double p = 1e-3; p <= 1e3; p *= 10)
    for (double f : {1.0, 2.0, 5.0})
      if (f * p * px_per_m <= 160) best = f * p;
  return best;
}

std::string metres_text(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g m", m);
  return buf;
}

class View {
 public:
  View(const Scene& scene, const ViewContent& content, double max_width)
      : scene_(scene), c_(content), plane_(plane_for(scene, content)), heading_(heading()) {
    fit(max_width);
  }
  Section draw();

 private:
  static Plane plane_for(const Scene& scene, const ViewContent& content);
  std::string heading() const;
  const char* view_name() const { return c_.side ? "side" : c_.carrier ? "detail" : "top"; }
  Extent bounds() const;
  double choose_scale(const Extent& b, double room) const;
  bool slot_labels_fit(double scale) const;
  void fit(double max_width);
  std::string group(const std::string& id, const std::string& kind) const;
  void draw_location(const Location& l);
  void draw_board(const Box& b, const Paint& p);
  void draw_object(const Object& o);
  void draw_robot();
  void label_location(const Location& l);
  std::size_t location_spots(const Location& l, const Label& label, std::vector<Box>& spots) const;
  void label_object(const Object& o);
  std::vector<Box> callouts(const Label& label) const;
  void label_robot();
  void draw_scale_bar();

  const Scene& scene_;
  const ViewContent& c_;
  Plane plane_;
  std::string heading_;
  Projection proj_;
  Svg svg_;
  LabelPlacer placer_{{}};
  std::vector<Label> labels_;
  std::map<std::string, Box> drawn_;  // what was drawn where, by id
  bool callouts_ = false;             // columns for labels beside a close-up
  double width_ = 0, height_ = 0;
};

// Seen from the robot's side of the shelf, across its longer side: looking along +x, +y runs
// to the left.
Plane View::plane_for(const Scene& scene, const ViewContent& content) {
  Plane p;
  if (!content.side || !content.carrier) return p;
  const Location& shelf = *content.carrier;
  const Vec3& robot = scene.map.robot.position;
  p.side = true;
  p.across_y = shelf.size->y >= shelf.size->x;
  if (p.across_y)
    p.sign = robot.x <= shelf.position.x ? -1 : 1;
  else
    p.sign = robot.y <= shelf.position.y ? 1 : -1;
  return p;
}

std::string View::heading() const {
  if (!c_.carrier) return c_.heading;
  if (!plane_.side) return c_.heading + " — from above";
  const char* axis = plane_.across_y ? "y" : "x";
  const bool from_minus = plane_.across_y ? plane_.sign < 0 : plane_.sign > 0;
  return c_.heading + " — from the side, seen from " + (from_minus ? "−" : "+") +
         (plane_.across_y ? "x" : "y") + ", +" + axis + " to the " +
         (plane_.sign > 0 ? "right" : "left");
}

Extent View::bounds() const {
  std::optional<Extent> b;
  auto add = [&b](const Extent& e) { b = b ? united(*b, e) : e; };
  for (const Location* l : c_.locations) add(extent_of(plane_, *l));
  for (const Object* o : c_.objects) add(extent_of(plane_, *o));
  if (!c_.carrier) add(robot_extent(scene_.map.robot));
  return *b;
}

// The whole map fits 520 px up. A piece of furniture up close is drawn as small as lets every
// slot carry its name, but 340 px across (260 with nothing on it), and at most 440 px up (from
// the side 480) and 700 px a metre: past that its slots' names go beside it.
double View::choose_scale(const Extent& b, double room) const {
  const double w = std::max(b.u1 - b.u0, 0.01), h = std::max(b.v1 - b.v0, 0.01);
  if (!c_.carrier) return std::min({room / w, 520 / h, 900.0});
  const double most = std::min({room / w, (c_.side ? 480 : 440) / h, 700.0});
  const bool empty = c_.objects.empty() &&
                     std::none_of(c_.locations.begin(), c_.locations.end(),
                                  [](const Location* l) { return l->kind == LocationKind::Slot; });
  const double least = std::min(most, (empty ? 260 : 340) / std::max(w, h));
  if (slot_labels_fit(least)) return least;
  if (!slot_labels_fit(most)) return most;
  double lo = least, hi = most;  // the names do not fit at lo, they do at hi
  for (int i = 0; i < 20; ++i) {
    const double mid = (lo + hi) / 2;
    (slot_labels_fit(mid) ? hi : lo) = mid;
  }
  return hi;
}

// A slot's id in lines across its width.
std::vector<std::string> slot_lines(const std::string& id, double width) {
  return wrap_id(id, width - 4, kSlotText);
}

// Whether every slot's name fits inside it, beside what stands on it and that thing's label:
// from above around the object in the middle, from the side above it. The name may cover a
// fifth of itself of the thing (LabelPlacer::place).
bool View::slot_labels_fit(double scale) const {
  for (const Location* l : c_.locations) {
    if (l->kind != LocationKind::Slot || !c_.labelled.count(l->id)) continue;
    const double w = plane_.across(*l->size) * scale, h = plane_.up(*l->size) * scale;
    Label name;
    name.size = kSlotText;
    name.lines = slot_lines(l->id, w);
    double thing = 0;
    for (const Object* o : c_.objects)
      if (o->on == l->id) thing = std::max(thing, plane_.up(*o->size) * scale);
    const double thing_label = thing > 0 ? kObjectText * 1.2 : 0;
    const double name_h = name.height() * 0.8;
    const bool fits = plane_.side ? h - thing >= name_h + thing_label + 3
                                  : (h - thing) / 2 >= std::max(name_h, thing_label) + 2;
    if (name.width() > w - 2 || !fits) return false;
  }
  return true;
}

void View::fit(double max_width) {
  const Extent b = bounds();
  double left = c_.side ? kSideLabels : kPad, right = kPad;
  proj_.scale = choose_scale(b, max_width - left - right);
  if (c_.carrier && !slot_labels_fit(proj_.scale)) {
    callouts_ = true;
    left = right = kCallouts;
    proj_.scale = choose_scale(b, max_width - left - right);
  }
  proj_.u0 = b.u0;
  proj_.v1 = b.v1;
  proj_.left = left;
  proj_.top = kHeading + kPad;
  width_ = std::max(left + (b.u1 - b.u0) * proj_.scale + right,
                    text_width(heading_, 13) * 1.1 + 2 * kPad);
  height_ = proj_.top + (b.v1 - b.v0) * proj_.scale + kPad + kScaleBar;
  placer_ = LabelPlacer({0, kHeading, width_, height_ - kScaleBar});
}

std::string View::group(const std::string& id, const std::string& kind) const {
  return attr("data-id", id) + attr("data-kind", kind) + attr("data-view", view_name()) +
         (scene_.inferred.count(id) ? attr("data-inferred", "true") : "");
}

Section View::draw() {
  svg_.rect({0.5, 0.5, width_ - 0.5, height_ - 0.5}, {"#fdfdfc", "#dedad2", 1, ""}, 4);
  svg_.text(kPad - 8, 17, heading_, 13, attr("font-weight", "bold") + attr("fill", "#333"));
  for (const Location* l : c_.locations) draw_location(*l);
  std::vector<const Object*> objects = c_.objects;
  // From above, what stands higher is drawn over what is lower.
  std::stable_sort(objects.begin(), objects.end(), [](const Object* a, const Object* b) {
    return a->position.z + a->size->z / 2 < b->position.z + b->size->z / 2;
  });
  for (const Object* o : objects) draw_object(*o);
  if (!c_.carrier) draw_robot();
  for (const Location* l : c_.locations)
    if (c_.labelled.count(l->id)) label_location(*l);
  for (const Object* o : objects)
    if (c_.labelled.count(o->id)) label_object(*o);
  if (!c_.carrier) label_robot();
  // Labels on top of everything, with a white halo so that lines under them do not cut them.
  svg_.begin(attr("paint-order", "stroke") + attr("stroke", "#ffffff") +
             attr("stroke-width", "2.6") + attr("stroke-linejoin", "round"));
  for (const Label& l : labels_) svg_.label(l);
  svg_.end();
  draw_scale_bar();
  return {svg_.str(), width_, height_};
}

void View::draw_location(const Location& l) {
  const Box b = proj_.box(extent_of(plane_, l));
  drawn_[l.id] = b;
  const Paint p = location_paint(l, scene_.inferred.count(l.id) > 0);
  svg_.begin(group(l.id, map::to_string(l.kind)) +
             (l.generated ? attr("data-generated", "true") : ""));
  svg_.title(l.id + ": " + l.name + " (" + map::to_string(l.kind) +
             (l.open ? *l.open ? ", open" : ", closed" : "") +
             (l.generated ? ", generated by the world" : "") +
             (scene_.inferred.count(l.id) ? ", extent inferred" : "") + ")");
  const bool board =
      plane_.side && (l.kind == LocationKind::Layer || l.kind == LocationKind::Surface);
  if (board)
    draw_board(b, p);
  else
    svg_.rect(b, p, corner(l));
  svg_.end();
}

// A layer or surface from the side: a board at its height, and the free space above it,
// outlined faintly unless its extent was inferred.
void View::draw_board(const Box& b, const Paint& p) {
  svg_.rect(b, {"", p.dash.empty() ? "#cdbb9c" : p.stroke, 0.8, p.dash}, 0);
  svg_.rect({b.x0, b.y1 - 1.5, b.x1, b.y1 + 3}, {"#a0825a", "#7a6040", 0.6, p.dash}, 0);
}

void View::draw_object(const Object& o) {
  const Box b = at_least(proj_.box(extent_of(plane_, o)), 4);
  drawn_[o.id] = b;
  placer_.block(b);
  svg_.begin(group(o.id, "object") + attr("data-color", o.color) + attr("data-shape", o.shape));
  svg_.title(o.id + ": " + o.name + ", " + o.color + " " + o.shape + (o.holder ? ", held" : "") +
             (scene_.inferred.count(o.id) ? ", size inferred" : ""));
  draw_glyph(svg_, o, b, plane_.side, scene_.inferred.count(o.id) > 0);
  svg_.end();
}

void View::draw_robot() {
  const map::Robot& r = scene_.map.robot;
  const Box b = proj_.box(robot_extent(r));
  drawn_[r.id] = b;
  placer_.block(b);
  const bool mobile = r.kind == map::RobotKind::MobileManipulator;
  svg_.begin(group(r.id, "robot") + attr("data-robot-kind", map::to_string(r.kind)));
  svg_.title(r.id + ": " + spaced(map::to_string(r.kind)) + (r.at ? ", at " + *r.at : ""));
  const double arm = b.width() * (mobile ? 0.32 : 0.5);
  if (mobile)
    svg_.ellipse(b, {"#dadada", "#555555", 1.5, ""});
  else
    svg_.rect(b, {"#666666", "#333333", 1, ""}, 2);
  svg_.ellipse({b.cx() - arm / 2, b.cy() - arm / 2, b.cx() + arm / 2, b.cy() + arm / 2},
               {mobile ? "#555555" : "#bbbbbb", "#333333", 0.8, ""});
  svg_.end();
}

void View::label_location(const Location& l) {
  const Box& b = drawn_.at(l.id);
  Label label;
  label.for_id = l.id;
  label.anchor = b;
  if (l.kind == LocationKind::Slot) {
    label.size = kSlotText;
    label.color = "#555";
    label.lines = slot_lines(l.id, b.width());
    // Too narrow for its name: the name goes beside it (in a close-up, in a column beside the
    // furniture), on one line.
    if ((callouts_ || !c_.carrier) && label.width() > b.width() - 2) label.lines = {l.id};
  } else {
    const bool room = l.kind == LocationKind::Room,
               big = l.kind == LocationKind::Furniture || l.kind == LocationKind::Container;
    label.size = room ? 13 : big ? 11 : 10;
    label.bold = room || big;
    label.color = room ? "#6b6250" : l.kind == LocationKind::Container ? "#2d4c69" : "#4a3b22";
    label.lines = {l.name + (l.open ? *l.open ? " (open)" : " (closed)" : "")};
    if (spaced(l.id) != l.name) label.lines.push_back(l.id);
  }
  std::vector<Box> spots;
  const std::size_t own = location_spots(l, label, spots);
  placer_.place(label, spots, own);
  labels_.push_back(label);
}

// Rooms name themselves inside their top left corner, slots inside their top, layers from the
// side left of their shelf, furniture above or below itself. Returns how many of the spots
// are the location's own (no leader needed).
std::size_t View::location_spots(const Location& l, const Label& label,
                                 std::vector<Box>& spots) const {
  const Box& b = label.anchor;
  const double w = label.width(), h = label.height();
  if (l.kind == LocationKind::Room) spots.push_back(inside_top_left(b, w, h, 5));
  if (l.kind == LocationKind::Slot && w <= b.width() - 2) spots.push_back(inside_top(b, w, h, 2));
  if (plane_.side && l.kind != LocationKind::Slot) {
    const double x = drawn_.at(c_.carrier->id).x0;
    spots.push_back({x - 6 - w, b.y1 - h / 2, x - 6, b.y1 + h / 2});
  }
  if (c_.carrier && !plane_.side && l.kind != LocationKind::Slot)
    spots.push_back(inside_top_left(b, w, h, 3));
  const std::vector<Box> near = beside(b, w, h, {3, 14, 28, 44});
  if (!c_.carrier && l.kind != LocationKind::Slot) spots.push_back(near[1]);  // above
  const std::size_t own = spots.size();
  if (callouts_) {
    const std::vector<Box> column = callouts(label);
    spots.insert(spots.end(), column.begin(), column.end());
  }
  spots.insert(spots.end(), near.begin(), near.end());
  return own;
}

// The column beside the close-up's furniture nearer to the label's anchor.
std::vector<Box> View::callouts(const Label& label) const {
  const Box& area = drawn_.at(c_.carrier->id);
  return column(label.anchor, area, label.width(), label.height(), label.anchor.cx() >= area.cx());
}

// Beside the object (from the side first above it: it stands on a board), else in a column.
void View::label_object(const Object& o) {
  Label label;
  label.for_id = o.id;
  label.anchor = drawn_.at(o.id);
  label.size = kObjectText;
  label.color = "#111";
  label.lines = {o.id + (o.holder ? " (held)" : "")};
  const double w = label.width(), h = label.height();
  std::vector<Box> spots = beside(label.anchor, w, h, {2, 9});
  if (plane_.side) std::swap(spots[0], spots[1]);
  if (callouts_) {
    const std::vector<Box> column = callouts(label);
    spots.insert(spots.end(), column.begin(), column.end());
  }
  const std::vector<Box> far = beside(label.anchor, w, h, {20, 34, 50});
  spots.insert(spots.end(), far.begin(), far.end());
  placer_.place(label, spots);
  labels_.push_back(label);
}

void View::label_robot() {
  const map::Robot& r = scene_.map.robot;
  Label label;
  label.for_id = r.id;
  label.anchor = drawn_.at(r.id);
  label.size = 10;
  label.bold = true;
  label.lines = {r.id, spaced(map::to_string(r.kind)) + (r.at ? ", at " + *r.at : "")};
  placer_.place(label, beside(label.anchor, label.width(), label.height(), {3, 14, 30}));
  labels_.push_back(label);
}

void View::draw_scale_bar() {
  const double m = scale_bar_metres(proj_.scale), px = m * proj_.scale;
  const double x = proj_.left, y = height_ - 12;
  const Paint p{"", "#444444", 1.2, ""};
  svg_.begin(attr("data-scale-bar", metres_text(m)));
  svg_.line(x, y, x + px, y, p);
  svg_.line(x, y - 4, x, y + 1, p);
  svg_.line(x + px, y - 4, x + px, y + 1, p);
  svg_.text(x + px + 6, y + 3, metres_text(m), 10, attr("fill", "#444"));
  svg_.end();
}

}  // namespace

Section draw_view(const Scene& scene, const ViewContent& content, double max_width) {
  return View(scene, content, max_width).draw();
}

namespace {

struct Sample {
  Location location;
  bool inferred;
  std::string meaning;
};

Sample sample(LocationKind kind, std::string meaning, bool inferred = false) {
  Sample s{{}, inferred, std::move(meaning)};
  s.location.kind = kind;
  return s;
}

std::vector<Sample> legend_samples() {
  std::vector<Sample> out{sample(LocationKind::Room, "room"),
                          sample(LocationKind::Furniture, "furniture, surface"),
                          sample(LocationKind::Container, "container, closed"),
                          sample(LocationKind::Container, "container, open"),
                          sample(LocationKind::Slot, "slot"),
                          sample(LocationKind::Furniture, "extent inferred (listed below)", true),
                          sample(LocationKind::Slot, "slot the world generated")};
  out[2].location.open = false;
  out[3].location.open = true;
  out[6].location.generated = true;
  return out;
}

}  // namespace

Section draw_legend(double max_width) {
  Svg svg;
  double x = 0, y = 0;
  // The box of the next entry's drawing, `w` px wide, with its meaning written after it.
  auto entry = [&](double w, const std::string& meaning) {
    const double width = w + 5 + text_width(meaning, 11) + 16;
    if (x > 0 && x + width > max_width) x = 0, y += 20;
    svg.text(x + w + 5, y + 11, meaning, 11, attr("fill", "#333"));
    const Box b{x, y, x + w, y + 13};
    x += width;
    return b;
  };
  for (const Sample& s : legend_samples())
    svg.rect(entry(22, s.meaning), location_paint(s.location, s.inferred), corner(s.location));
  const Box b = entry(58, "objects in their colour: box, cylinder, ball, another shape");
  const char* shapes[] = {"box", "cylinder", "ball", "pillow"};
  for (int i = 0; i < 4; ++i) {
    Object o;
    o.color = "grey";
    o.shape = shapes[i];
    draw_glyph(svg, o, {b.x0 + 15 * i, b.y0 + 1, b.x0 + 15 * i + 11, b.y0 + 12}, false, false);
  }
  return {svg.str(), max_width, y + 20};
}

}  // namespace llmbt::render::picture
