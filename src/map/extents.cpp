#include "llmbt/map/extents.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "../common/config_reader.hpp"
#include "../common/yaml_file.hpp"

namespace llmbt::map {
namespace {

using detail::ConfigReader;

// How far a location's footprint must reach from its position, so that it covers [lo, hi].
struct Reach {
  double x = 0, y = 0;
  void cover(const Vec3& at, const Vec3& centre, const Vec3& size) {
    x = std::max(x, std::abs(centre.x - at.x) + size.x / 2);
    y = std::max(y, std::abs(centre.y - at.y) + size.y / 2);
  }
};

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

bool has_top(const Location& l) {
  return l.kind == LocationKind::Furniture || l.kind == LocationKind::Container;
}

// The height over l.z that l's size_z stands for, demanded by what is on or in it.
double height_needed(const Location& l, const Location& child) {
  const double above = child.position.z - l.position.z;
  // Layers are inside a shelf, with their free height above them; slots and surfaces are on top.
  return child.kind == LocationKind::Layer ? above + child.size->z : above;
}

class Completion {
 public:
  Completion(SemanticMap& m, const ExtentRules& r, const std::vector<SupportPlane>& planes)
      : m_(m), r_(r), planes_(planes) {}

  std::vector<Inference> run() {
    for (Object& o : m_.objects)
      if (!o.size) {
        o.size = r_.object_size;
        notes_.push_back({o.id, o.id + ": no size, using " + metres(o.size->x) + " x " +
                                    metres(o.size->y) + " x " + metres(o.size->z) + " m"});
      }
    std::vector<std::size_t> order(m_.locations.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return depth(a) > depth(b); });
    for (std::size_t i : order)
      if (!m_.locations[i].size) complete(m_.locations[i]);
    std::stable_sort(notes_.begin(), notes_.end(), [&](const Inference& a, const Inference& b) {
      return rank(a.id) < rank(b.id);
    });
    return notes_;
  }

 private:
  int depth(std::size_t i) const { return static_cast<int>(ancestors(m_, m_.locations[i]).size()); }

  std::size_t rank(const std::string& id) const {  // map order: objects after locations
    for (std::size_t i = 0; i < m_.locations.size(); ++i)
      if (m_.locations[i].id == id) return i;
    for (std::size_t i = 0; i < m_.objects.size(); ++i)
      if (m_.objects[i].id == id) return m_.locations.size() + i;
    return m_.locations.size() + m_.objects.size();
  }

  const SupportPlane* plane_for(const Location& l) const {
    if (l.kind == LocationKind::Room || l.kind == LocationKind::Slot) return nullptr;
    const SupportPlane* best = nullptr;
    double best_d = r_.plane_distance;
    for (const SupportPlane& p : planes_) {
      const double d = std::hypot(p.centre.x - l.position.x, p.centre.y - l.position.y);
      const bool level = has_top(l) ? p.centre.z > l.position.z
                                    : std::abs(p.centre.z - l.position.z) <= r_.plane_height;
      if (level && d <= best_d) best_d = d, best = &p;
    }
    return best;
  }

  void complete(Location& l) {
    const std::vector<const Location*> kids = m_.children(l.id);
    const std::vector<const Object*> on = m_.objects_on(l.id);
    Vec3 size = r_.by_kind.at(l.kind);
    std::string from, top_from;
    Reach reach;
    if (!kids.empty()) {
      for (const Location* c : kids) reach.cover(l.position, c->position, *c->size);
      // A room is larger than what stands in it: its default, grown to cover its children.
      const bool room = l.kind == LocationKind::Room;
      size.x = room ? std::max(size.x, 2 * (reach.x + r_.margin)) : 2 * reach.x;
      size.y = room ? std::max(size.y, 2 * (reach.y + r_.margin)) : 2 * reach.y;
      from = (room ? "the room default, covering its " : "the union of its ") +
             std::to_string(kids.size()) +
             (kids.size() == 1 ? " child location" : " child locations");
    } else if (const SupportPlane* p = plane_for(l)) {
      l.position.x = p->centre.x;
      l.position.y = p->centre.y;
      size.x = p->size_x;
      size.y = p->size_y;
      if (has_top(l)) size.z = p->centre.z - l.position.z, top_from = "the recognized plane";
      from = "a support plane recognized there";
    } else {
      from = "the " + to_string(l.kind) + " default";
    }
    if (!on.empty()) {
      Reach objects;
      for (const Object* o : on) objects.cover(l.position, o->position, *o->size);
      const double x = 2 * (objects.x + r_.margin), y = 2 * (objects.y + r_.margin);
      from += (x > size.x || y > size.y ? ", grown to cover the " : ", covering the ") +
              count(on.size());
      size.x = std::max(size.x, x);
      size.y = std::max(size.y, y);
    }
    fit_height(l, kids, on, size, top_from);
    l.size = size;
    std::string text = l.id + ": no extent, using " + metres(size.x) + " x " + metres(size.y) +
                       " m around its position (" + from + ")";
    if (has_top(l))
      text += "; " + std::string(l.kind == LocationKind::Container ? "height " : "top at ") +
              metres(l.position.z + size.z) + " m" +
              (top_from.empty() ? "" : " (" + top_from + ")");
    notes_.push_back({l.id, text});
  }

  std::string count(std::size_t n) const {
    return std::to_string(n) + (n == 1 ? " object on it" : " objects on it");
  }

  // size.z: furniture's top from its children, else from the objects standing on it; a
  // container, surface, layer or room is at least as tall as what is inside or on it.
  void fit_height(const Location& l, const std::vector<const Location*>& kids,
                  const std::vector<const Object*>& on, Vec3& size, std::string& top_from) const {
    if (l.kind == LocationKind::Furniture && !kids.empty()) {
      size.z = 0;
      for (const Location* c : kids) size.z = std::max(size.z, height_needed(l, *c));
      top_from = "from its child locations";
    } else if (l.kind == LocationKind::Furniture && !on.empty()) {
      double bottom = INFINITY;
      for (const Object* o : on) bottom = std::min(bottom, o->position.z - o->size->z / 2);
      size.z = bottom - l.position.z;
      top_from = "from the bottoms of the objects on it";
    } else {
      for (const Location* c : kids) size.z = std::max(size.z, height_needed(l, *c));
      for (const Object* o : on)
        size.z = std::max(size.z, o->position.z + o->size->z / 2 - l.position.z);
    }
    // A top at or below the base (objects written lower than the furniture) is no extent.
    if (size.z <= 0) size.z = r_.by_kind.at(l.kind).z, top_from = "the default: nothing was higher";
  }

  SemanticMap& m_;
  const ExtentRules& r_;
  const std::vector<SupportPlane>& planes_;
  std::vector<Inference> notes_;
};

std::optional<LocationKind> kind_key(std::string_view key) {
  return location_kind_from_string(key);
}

}  // namespace

std::vector<Inference> complete_extents(SemanticMap& m, const ExtentRules& rules,
                                        const std::vector<SupportPlane>& planes) {
  return Completion(m, rules, planes).run();
}

ExtentRules load_extent_rules(const std::string& path) {
  return llmbt::detail::yaml_errors_as_input(path, [&]() -> ExtentRules {
    const YAML::Node root = llmbt::detail::read_yaml_file(path);
    ExtentRules rules;
    if (root.IsNull()) return rules;
    const ConfigReader r(path);
    for (const auto& entry : r.mapping(root, "the extent rules")) {
      const std::string key = r.key(entry.first);
      if (key == "by_kind") {
        for (const auto& k : r.mapping(entry.second, "by_kind")) {
          const std::string name = r.key(k.first);
          auto kind = kind_key(name);
          if (!kind)
            r.fail(k.first,
                   "unknown location kind '" + name + "' (" + allowed_location_kinds() + ")");
          auto v = r.lengths(k.second, name, 3);
          rules.by_kind[*kind] = {v[0], v[1], v[2]};
        }
      } else if (key == "object_size") {
        auto v = r.lengths(entry.second, key, 3);
        rules.object_size = {v[0], v[1], v[2]};
      } else if (key == "margin") {
        rules.margin = r.positive(entry.second, key);
      } else if (key == "plane_distance") {
        rules.plane_distance = r.positive(entry.second, key);
      } else if (key == "plane_height") {
        rules.plane_height = r.positive(entry.second, key);
      } else {
        r.fail(entry.first, "unknown setting '" + key + "'");
      }
    }
    return rules;
  });
}

}  // namespace llmbt::map
