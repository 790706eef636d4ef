// map_svg (map_picture.hpp): which views a map needs, where they go on the page, the title,
// the legend and the notes on inferred extents. The views draw themselves (map_views.cpp).
#include "llmbt/render/map_picture.hpp"

#include <algorithm>
#include <map>

#include "label_layout.hpp"
#include "map_views.hpp"
#include "svg_text.hpp"

namespace llmbt::render {
namespace {

using map::Location;
using map::LocationKind;
using map::SemanticMap;
using picture::attr;
using picture::num;
using picture::Paint;
using picture::Section;
using picture::Svg;
using picture::ViewContent;

constexpr double kWidth = 1000;  // px; the views and notes fit inside
constexpr double kMargin = 20;
constexpr double kGap = 14;

int depth(const SemanticMap& m, const Location& l) {
  int d = 0;
  for (const Location* p = &l; p->parent && d <= static_cast<int>(m.locations.size()); ++d)
    p = m.find_location(*p->parent);
  return d;
}

// The locations, each after the one it stands in.
std::vector<const Location*> by_depth(const SemanticMap& m) {
  std::vector<const Location*> out;
  for (const Location& l : m.locations) out.push_back(&l);
  std::stable_sort(out.begin(), out.end(), [&m](const Location* a, const Location* b) {
    return depth(m, *a) < depth(m, *b);
  });
  return out;
}

// What `l` is shown with up close: the outermost location above it that is not a room
// (itself when it stands in a room or nowhere); nullptr for a room.
const Location* carrier_of(const SemanticMap& m, const Location* l) {
  if (!l || l->kind == LocationKind::Room) return nullptr;
  const Location* carrier = l;
  for (const Location* up : map::ancestors(m, *l)) {
    if (up->kind == LocationKind::Room) break;
    carrier = up;
  }
  return carrier;
}

// From the side when it has layers, or slots and surfaces at heights 5 cm or more apart.
bool seen_from_side(const ViewContent& v) {
  double low = 1e9, high = -1e9;
  for (const Location* l : v.locations) {
    if (l == v.carrier) continue;
    if (l->kind == LocationKind::Layer) return true;
    if (l->kind == LocationKind::Slot || l->kind == LocationKind::Surface)
      low = std::min(low, l->position.z), high = std::max(high, l->position.z);
  }
  return high - low >= 0.05;
}

std::string named(const Location& l) {
  std::string id = l.id;
  std::replace(id.begin(), id.end(), '_', ' ');
  return id == l.name ? l.name : l.name + " (" + l.id + ")";
}

struct Views {
  ViewContent whole;
  std::vector<ViewContent> close_ups;
};

// The whole map labels its rooms, the furniture standing in them and the robot; what a piece
// of furniture carries is labelled in its close-up. A slot standing in a room, and what is on
// it or held, is labelled in the whole map.
Views plan_views(const SemanticMap& m) {
  Views v;
  v.whole.heading = "The map from above (+x to the right, +y up)";
  std::map<const Location*, ViewContent> close;
  auto view_of = [&](const Location* carrier) -> ViewContent& {
    ViewContent& c = close[carrier];
    if (!c.carrier) c.carrier = carrier, c.heading = named(*carrier), c.locations = {carrier};
    return c;
  };
  for (const Location* l : by_depth(m)) {
    v.whole.locations.push_back(l);
    const Location* c = carrier_of(m, l);
    if (!c || c == l || c->kind == LocationKind::Slot) {
      v.whole.labelled.insert(l->id);
      continue;
    }
    view_of(c).locations.push_back(l);
    view_of(c).labelled.insert(l->id);
  }
  for (const map::Object& o : m.objects) {
    v.whole.objects.push_back(&o);
    const Location* c = o.on ? carrier_of(m, m.find_location(*o.on)) : nullptr;
    if (!c || c->kind == LocationKind::Slot) {
      v.whole.labelled.insert(o.id);
      continue;
    }
    view_of(c).objects.push_back(&o);
    view_of(c).labelled.insert(o.id);
  }
  v.whole.labelled.insert(m.robot.id);
  for (const Location* l : by_depth(m))  // in map order, outermost first
    if (auto it = close.find(l); it != close.end()) {
      it->second.side = seen_from_side(it->second);
      v.close_ups.push_back(std::move(it->second));
    }
  return v;
}

void place(Svg& svg, const Section& s, double x, double y) {
  svg.begin(attr("transform", "translate(" + num(x) + " " + num(y) + ")"));
  svg.raw(s.svg);
  svg.end();
}

// The close-ups in rows, left to right; returns the height they take.
double place_close_ups(Svg& svg, const picture::Scene& scene, const std::vector<ViewContent>& views,
                       double top) {
  double x = kMargin, y = top, row = 0;
  for (const ViewContent& v : views) {
    const Section s = picture::draw_view(scene, v, kWidth - 2 * kMargin);
    if (x > kMargin && x + s.width > kWidth - kMargin) x = kMargin, y += row + kGap, row = 0;
    place(svg, s, x, y);
    x += s.width + kGap;
    row = std::max(row, s.height);
  }
  return views.empty() ? 0 : y + row + kGap - top;
}

std::string title_of(const SemanticMap& m, const std::string& title) {
  if (!title.empty()) return title;
  return m.scene.empty() ? "semantic map" : m.scene;
}

double draw_title(Svg& svg, const SemanticMap& m, const std::string& title, std::size_t inferred) {
  svg.text(kMargin, kMargin + 18, title, 22,
           attr("font-weight", "bold") + attr("fill", "#222") + attr("data-title", "true"));
  std::string robot = map::to_string(m.robot.kind);
  std::replace(robot.begin(), robot.end(), '_', ' ');
  const std::string sub =
      "semantic map v1 · robot: " + robot + " · " + std::to_string(m.locations.size()) +
      " locations, " + std::to_string(m.objects.size()) + " objects · " +
      (inferred ? std::to_string(inferred) + " extents inferred (dashed)" : "every extent given");
  svg.text(kMargin, kMargin + 38, sub, 12, attr("fill", "#666"));
  return kMargin + 52;
}

double draw_notes(Svg& svg, const std::vector<map::Inference>& notes, double top) {
  double y = top + 12;
  if (notes.empty()) {
    svg.text(kMargin, y, "Every location and object has its size in the map: nothing inferred.", 11,
             attr("fill", "#333"));
    return 22;
  }
  svg.text(kMargin, y, "Inferred where the map gives no size:", 12,
           attr("font-weight", "bold") + attr("fill", "#333"));
  y += 6;
  for (const map::Inference& n : notes) {
    svg.begin(attr("data-note-for", n.id));
    const auto lines = picture::wrap_words(n.text, kWidth - 2 * kMargin - 14, 10.5);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      y += 14;
      svg.text(kMargin + (i ? 14 : 0), y, (i ? "" : "• ") + lines[i], 10.5, attr("fill", "#444"));
    }
    svg.end();
  }
  return y - top + 10;
}

}  // namespace

std::string map_svg(const SemanticMap& m, const map::ExtentRules& rules, const std::string& title) {
  picture::Scene scene{m, {}};
  const std::vector<map::Inference> notes = map::complete_extents(scene.map, rules);
  for (const map::Inference& n : notes) scene.inferred.insert(n.id);
  const Views views = plan_views(scene.map);

  Svg body;
  double y = draw_title(body, scene.map, title_of(m, title), notes.size());
  const Section whole = picture::draw_view(scene, views.whole, kWidth - 2 * kMargin);
  place(body, whole, kMargin, y);
  y += whole.height + kGap;
  y += place_close_ups(body, scene, views.close_ups, y);
  const Section legend = picture::draw_legend(kWidth - 2 * kMargin);
  body.begin(attr("data-legend", "true"));
  place(body, legend, kMargin, y);
  body.end();
  y += legend.height + 6;
  y += draw_notes(body, notes, y) + kMargin;

  const std::string h = num(y), w = num(kWidth);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"" +
         attr("width", w) + attr("height", h) + attr("viewBox", "0 0 " + w + " " + h) +
         attr("font-family", "DejaVu Sans, Verdana, sans-serif") + attr("role", "img") +
         attr("aria-label", "semantic map " + title_of(m, title)) +
         attr("data-scene", scene.map.scene) + ">\n<rect width=\"100%\" height=\"100%\"" +
         " fill=\"#ffffff\"/>\n" + body.str() + "</svg>\n";
}

}  // namespace llmbt::render
