#include "llmbt/map/semantic_map.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "llmbt/error.hpp"

namespace llmbt::map {

namespace {

constexpr std::array<std::pair<RobotKind, std::string_view>, 2> kRobotKinds{{
    {RobotKind::FixedManipulator, "fixed_manipulator"},
    {RobotKind::MobileManipulator, "mobile_manipulator"},
}};

constexpr std::array<std::pair<LocationKind, std::string_view>, 6> kLocationKinds{{
    {LocationKind::Room, "room"},
    {LocationKind::Furniture, "furniture"},
    {LocationKind::Surface, "surface"},
    {LocationKind::Layer, "layer"},
    {LocationKind::Slot, "slot"},
    {LocationKind::Container, "container"},
}};

template <typename Table>
std::string join_tokens(const Table& table) {
  std::string out;
  for (const auto& [kind, token] : table) {
    if (!out.empty()) out += ", ";
    out += token;
  }
  return out;
}

std::string in_quotes(std::string_view s) { return "\"" + std::string(s) + "\""; }

std::string format_number(double v) {
  if (v == 0) v = 0;  // no "-0"
  char buf[64];
  auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

std::string format_vec(const Vec3& v) {
  return "(" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + ")";
}

bool blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; });
}

// XML 1.0 names, restricted to what a schema attribute could look like; bytes >= 0x80 (UTF-8)
// are accepted as name characters.
bool is_xml_name(std::string_view s) {
  if (s.empty()) return false;
  auto start = [](unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' || c >= 0x80;
  };
  auto rest = [&](unsigned char c) {
    return start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
  };
  if (!start(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin() + 1, s.end(),
                     [&](char c) { return rest(static_cast<unsigned char>(c)); });
}

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Schema attributes that belong to another element: a likely mistake, reported with a hint
// instead of being kept as an unknown attribute.
struct Misplaced {
  std::string_view element;
  std::string_view attribute;
  std::string_view hint;
};
constexpr std::array<Misplaced, 11> kMisplaced{{
    {"robot", "on", "the robot's place is at=\"<location id>\""},
    {"robot", "parent", "the robot's place is at=\"<location id>\""},
    {"robot", "holder", "holder= is for objects"},
    {"robot", "open", "open= is for container locations"},
    {"location", "on", "locations nest with parent=, not on="},
    {"location", "at", "at= is for the robot"},
    {"location", "holder", "holder= is for objects"},
    {"object", "parent", "an object rests on a location with on=, not parent="},
    {"object", "at", "an object rests on a location with on=, not at="},
    {"object", "kind", "objects have category= and shape=, not kind="},
    {"object", "open", "open= is for container locations"},
}};

const Misplaced* find_misplaced(std::string_view element, std::string_view attribute) {
  for (const auto& m : kMisplaced)
    if (m.element == element && m.attribute == attribute) return &m;
  return nullptr;
}

std::string describe(std::string_view element, const std::string& id) {
  if (id.empty()) return std::string(element);
  return std::string(element) + " " + in_quotes(id);
}

constexpr std::size_t kMostEntities = 5000;  // locations, and objects, in one map
constexpr std::size_t kMostNesting = 32;     // parents above a location

class Checker {
 public:
  explicit Checker(const SemanticMap& map) : map_(map) {}

  void run() {
    if (!check_size()) return;
    check_root();
    check_robot(map_.robot);
    for (const auto& l : map_.locations) check_location(l);
    for (const auto& o : map_.objects) check_object(o);
    check_duplicates();
    check_cycles();
  }

  // The problem on the earliest line; problems from code-built entities (line 0) come last.
  const std::pair<int, std::string>* first() const {
    const std::pair<int, std::string>* best = nullptr;
    for (const auto& p : problems_)
      if (!best || (p.first != 0 && (best->first == 0 || p.first < best->first))) best = &p;
    return best;
  }

 private:
  void add(int line, std::string reason) { problems_.emplace_back(line, std::move(reason)); }

  void check_root() {
    if (blank(map_.frame)) add(map_.line, "semantic_map: frame is empty");
    if (map_.unit != "m")
      add(map_.line, "semantic_map: unit=" + in_quotes(map_.unit) +
                         " is not supported (coordinates are metres, unit=\"m\")");
    check_unknown("semantic_map", "semantic_map", kRootAttributes, map_.unknown_attributes,
                  map_.line);
  }

  void check_id(const std::string& who, std::string_view element, const std::string& id, int line) {
    if (id.empty()) {
      add(line, std::string(element) + ": id is missing or empty");
    } else if (!is_valid_id(id)) {
      add(line, who + ": id " + in_quotes(id) + " is not a valid id (ids use only a-z, 0-9 and _)");
    }
  }

  void check_text(const std::string& who, std::string_view attribute, const std::string& value,
                  int line) {
    if (blank(value)) add(line, who + ": " + std::string(attribute) + " is empty");
  }

  void check_vec(const std::string& who, const Vec3& v, std::string_view prefix, int line) {
    const std::pair<char, double> parts[] = {{'x', v.x}, {'y', v.y}, {'z', v.z}};
    for (const auto& [axis, value] : parts) {
      if (!std::isfinite(value))
        add(line, who + ": " + std::string(prefix) + axis + " is not a finite number");
    }
  }

  void check_size(const std::string& who, const std::optional<Vec3>& size, int line) {
    if (!size) return;
    check_vec(who, *size, "size_", line);
    const std::pair<char, double> parts[] = {{'x', size->x}, {'y', size->y}, {'z', size->z}};
    for (const auto& [axis, value] : parts) {
      if (std::isfinite(value) && value <= 0)
        add(line,
            who + ": size_" + axis + "=" + in_quotes(format_number(value)) + " must be positive");
    }
  }

  // `attribute` must name a location.
  void check_location_ref(const std::string& who, std::string_view attribute,
                          const std::string& value, int line) {
    std::string what = who + ": " + std::string(attribute) + "=" + in_quotes(value);
    if (value.empty()) {
      add(line, who + ": " + std::string(attribute) + " is empty");
    } else if (map_.find_location(value)) {
      return;
    } else if (value == map_.robot.id) {
      add(line, what + " names the robot, not a location");
    } else if (map_.find_object(value)) {
      add(line, what + " names an object, not a location");
    } else {
      add(line, what + " is not a location id in this map");
    }
  }

  template <std::size_t N>
  void check_unknown(std::string_view element, const std::string& who,
                     const std::array<std::string_view, N>& schema, const Attributes& unknown,
                     int line) {
    std::set<std::string> seen;
    for (const auto& [name, value] : unknown) {
      if (!is_xml_name(name)) {
        add(line, who + ": " + in_quotes(name) + " is not a valid attribute name");
      } else if (contains(schema, name)) {
        add(line, who + ": unknown attribute " + name + " shadows the schema attribute " + name);
      } else if (const Misplaced* m = find_misplaced(element, name)) {
        add(line, who + ": " + name + "=" + in_quotes(value) + " does not belong on <" +
                      std::string(element) + "> (" + std::string(m->hint) + ")");
      } else if (!seen.insert(name).second) {
        add(line, who + ": attribute " + name + " appears twice");
      }
    }
  }

  void check_robot(const Robot& r) {
    std::string who = describe("robot", r.id);
    check_id(who, "robot", r.id, r.line);
    check_vec(who, r.position, "", r.line);
    if (r.at) {
      check_location_ref(who, "at", *r.at, r.line);
    } else if (r.kind == RobotKind::MobileManipulator) {
      add(r.line, who + ": a mobile_manipulator needs at=\"<location id>\" (where it stands)");
    }
    check_unknown("robot", who, kRobotAttributes, r.unknown_attributes, r.line);
  }

  void check_location(const Location& l) {
    std::string who = describe("location", l.id);
    check_id(who, "location", l.id, l.line);
    check_text(who, "name", l.name, l.line);
    check_vec(who, l.position, "", l.line);
    check_size(who, l.size, l.line);
    if (l.parent) {
      if (*l.parent == l.id && !l.id.empty()) {
        add(l.line, who + ": parent=" + in_quotes(*l.parent) + " is the location itself");
      } else {
        check_location_ref(who, "parent", *l.parent, l.line);
      }
    }
    if (l.open && l.kind != LocationKind::Container)
      add(l.line, who + ": open= is only allowed on kind=\"container\" (this kind is " +
                      in_quotes(to_string(l.kind)) + ")");
    if (l.generated && l.kind != LocationKind::Slot)
      add(l.line, who + ": generated= is only allowed on kind=\"slot\" (this kind is " +
                      in_quotes(to_string(l.kind)) + ")");
    check_unknown("location", who, kLocationAttributes, l.unknown_attributes, l.line);
  }

  void check_object(const Object& o) {
    std::string who = describe("object", o.id);
    check_id(who, "object", o.id, o.line);
    check_text(who, "name", o.name, o.line);
    check_text(who, "color", o.color, o.line);
    check_text(who, "shape", o.shape, o.line);
    if (o.category) check_text(who, "category", *o.category, o.line);
    check_vec(who, o.position, "", o.line);
    check_size(who, o.size, o.line);
    if (o.on && o.holder) {
      add(o.line, who + ": has both on=" + in_quotes(*o.on) + " and holder=" +
                      in_quotes(*o.holder) + " (an object either rests on a location or is held)");
    }
    if (o.on) check_location_ref(who, "on", *o.on, o.line);
    if (o.holder && *o.holder != map_.robot.id) {
      std::string what = who + ": holder=" + in_quotes(*o.holder);
      if (map_.find_location(*o.holder) || map_.find_object(*o.holder)) {
        add(o.line, what + " is not the robot (only the robot holds objects; its id is " +
                        in_quotes(map_.robot.id) + "; use on= for a location)");
      } else {
        add(o.line, what + " is not the robot (its id is " + in_quotes(map_.robot.id) + ")");
      }
    }
    check_unknown("object", who, kObjectAttributes, o.unknown_attributes, o.line);
  }

  void check_duplicates() {
    struct Entry {
      int line;
      std::string_view element;
      const std::string* id;
    };
    std::vector<Entry> entries;
    entries.push_back({map_.robot.line, "robot", &map_.robot.id});
    for (const auto& l : map_.locations) entries.push_back({l.line, "location", &l.id});
    for (const auto& o : map_.objects) entries.push_back({o.line, "object", &o.id});
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return (a.line == 0 ? 1 : 0) < (b.line == 0 ? 1 : 0) ||
             ((a.line == 0) == (b.line == 0) && a.line < b.line);
    });
    std::map<std::string_view, const Entry*> first;
    for (const auto& e : entries) {
      if (e.id->empty()) continue;
      auto [it, inserted] = first.emplace(*e.id, &e);
      if (inserted) continue;
      const Entry& f = *it->second;
      std::string where = f.line > 0 ? " on line " + std::to_string(f.line) : "";
      add(e.line, describe(e.element, *e.id) + ": duplicate id " + in_quotes(*e.id) +
                      " (already used by the " + std::string(f.element) + where + ")");
    }
  }

  // A map is a scene, not a city: past these counts every check and every later use (grounding,
  // geometry, the simulator) would take quadratic time for nothing.
  bool check_size() {
    const auto too_many = [&](const auto& entities, const char* what) {
      if (entities.size() <= kMostEntities) return false;
      add(entities[kMostEntities].line, "more than " + std::to_string(kMostEntities) + " " + what +
                                            " (a semantic map holds one scene)");
      return true;
    };
    return !too_many(map_.locations, "locations") && !too_many(map_.objects, "objects");
  }

  void check_cycles() {
    std::map<std::string_view, const Location*> by_id;
    for (const auto& l : map_.locations) by_id.emplace(l.id, &l);
    std::set<const Location*> reported;
    for (const auto& start : map_.locations) {
      if (reported.count(&start)) continue;
      // Follow parents, at most kMostNesting of them: deeper is no scene, and a loop.
      std::vector<const Location*> chain{&start};
      const Location* cur = &start;
      bool cycle = false;
      for (std::size_t step = 0; step <= kMostNesting; ++step) {
        if (!cur->parent || *cur->parent == cur->id) break;  // self-parent reported elsewhere
        const auto found = by_id.find(*cur->parent);
        const Location* next = found == by_id.end() ? nullptr : found->second;
        if (!next) break;
        if (step == kMostNesting) {
          add(start.line, describe("location", start.id) + ": nested more than " +
                              std::to_string(kMostNesting) + " parents deep");
          break;
        }
        if (next == &start) {
          cycle = true;
          break;
        }
        if (std::find(chain.begin(), chain.end(), next) != chain.end()) break;  // not ours
        chain.push_back(next);
        cur = next;
      }
      if (!cycle) continue;
      // Report at the member on the earliest line, starting the path there.
      auto earliest = std::min_element(chain.begin(), chain.end(), [](auto* a, auto* b) {
        return (a->line == 0 ? 1 : 0) < (b->line == 0 ? 1 : 0) ||
               ((a->line == 0) == (b->line == 0) && a->line < b->line);
      });
      std::rotate(chain.begin(), earliest, chain.end());
      std::string path;
      for (const Location* l : chain) {
        path += l->id + " -> ";
        reported.insert(l);
      }
      path += chain.front()->id;
      add(chain.front()->line,
          describe("location", chain.front()->id) + ": parent chain forms a cycle: " + path);
    }
  }

  const SemanticMap& map_;
  std::vector<std::pair<int, std::string>> problems_;
};

}  // namespace

std::string to_string(RobotKind kind) {
  for (const auto& [k, token] : kRobotKinds)
    if (k == kind) return std::string(token);
  return "unknown";
}

std::string to_string(LocationKind kind) {
  for (const auto& [k, token] : kLocationKinds)
    if (k == kind) return std::string(token);
  return "unknown";
}

std::optional<RobotKind> robot_kind_from_string(std::string_view token) {
  for (const auto& [k, t] : kRobotKinds)
    if (t == token) return k;
  return std::nullopt;
}

std::optional<LocationKind> location_kind_from_string(std::string_view token) {
  for (const auto& [k, t] : kLocationKinds)
    if (t == token) return k;
  return std::nullopt;
}

std::string allowed_location_kinds() { return join_tokens(kLocationKinds); }
std::string allowed_robot_kinds() { return join_tokens(kRobotKinds); }

const Object* SemanticMap::find_object(std::string_view id) const {
  for (const auto& o : objects)
    if (o.id == id) return &o;
  return nullptr;
}

const Object* SemanticMap::find_missing(std::string_view id) const {
  for (const auto& o : missing)
    if (o.id == id) return &o;
  return nullptr;
}

Object* SemanticMap::find_object(std::string_view id) {
  return const_cast<Object*>(std::as_const(*this).find_object(id));
}

const Location* SemanticMap::find_location(std::string_view id) const {
  for (const auto& l : locations)
    if (l.id == id) return &l;
  return nullptr;
}

Location* SemanticMap::find_location(std::string_view id) {
  return const_cast<Location*>(std::as_const(*this).find_location(id));
}

bool SemanticMap::contains_id(std::string_view id) const {
  return (!robot.id.empty() && robot.id == id) || find_location(id) || find_object(id) ||
         find_missing(id);
}

std::vector<const Object*> SemanticMap::objects_on(std::string_view location_id) const {
  std::vector<const Object*> out;
  for (const auto& o : objects)
    if (o.on && *o.on == location_id) out.push_back(&o);
  return out;
}

std::vector<const Object*> SemanticMap::held_objects() const {
  std::vector<const Object*> out;
  for (const auto& o : objects)
    if (o.holder && *o.holder == robot.id) out.push_back(&o);
  return out;
}

std::vector<const Location*> SemanticMap::children(std::string_view location_id) const {
  std::vector<const Location*> out;
  for (const auto& l : locations)
    if (l.parent && *l.parent == location_id) out.push_back(&l);
  return out;
}

std::vector<const Location*> ancestors(const SemanticMap& m, const Location& l) {
  std::vector<const Location*> out;
  const Location* up = l.parent ? m.find_location(*l.parent) : nullptr;
  while (up && out.size() < m.locations.size()) {
    out.push_back(up);
    up = up->parent ? m.find_location(*up->parent) : nullptr;
  }
  return out;
}

bool within(const SemanticMap& m, std::string_view id, std::string_view place) {
  std::string_view at = id;
  if (const Object* o = m.find_object(id)) {
    if (!o->on) return false;
    at = *o->on;
  }
  if (at == place) return true;
  const Location* l = m.find_location(at);
  if (!l) return false;
  for (const Location* up : ancestors(m, *l))
    if (up->id == place) return true;
  return false;
}

double support_height(const Location& l) {
  const bool has_top = l.kind == LocationKind::Furniture || l.kind == LocationKind::Container;
  return has_top && l.size ? l.position.z + l.size->z : l.position.z;
}

bool is_valid_id(std::string_view id) {
  if (id.empty()) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

void validate(const SemanticMap& map, const std::string& source) {
  Checker checker(map);
  checker.run();
  if (const auto* problem = checker.first())
    throw InputError(source, problem->first, problem->second);
}

std::string summarize(const SemanticMap& map) {
  std::ostringstream out;
  out << "scene: " << (map.scene.empty() ? "(unnamed)" : map.scene) << " (frame " << map.frame
      << ", unit " << map.unit << ")\n";

  out << "robot: " << map.robot.id << " (" << to_string(map.robot.kind) << ") at ";
  if (map.robot.at) out << *map.robot.at << " ";
  out << format_vec(map.robot.position) << "\n";

  out << "locations: " << map.locations.size();
  std::string per_kind;
  for (const auto& [kind, token] : kLocationKinds) {
    auto n = std::count_if(map.locations.begin(), map.locations.end(),
                           [kind = kind](const Location& l) { return l.kind == kind; });
    if (n == 0) continue;
    if (!per_kind.empty()) per_kind += ", ";
    per_kind += std::to_string(n) + " " + std::string(token);
  }
  if (!per_kind.empty()) out << " (" << per_kind << ")";
  out << "\n";

  std::size_t slots = 0, occupied = 0;
  for (const auto& l : map.locations) {
    if (l.kind != LocationKind::Slot) continue;
    ++slots;
    if (!map.objects_on(l.id).empty()) ++occupied;
  }
  if (slots > 0)
    out << "slots: " << slots << " (" << occupied << " occupied, " << slots - occupied
        << " free)\n";

  auto held = map.held_objects();
  std::size_t resting = std::count_if(map.objects.begin(), map.objects.end(),
                                      [](const Object& o) { return o.on.has_value(); });
  out << "objects: " << map.objects.size() << " (" << resting << " on a location, " << held.size()
      << " held";
  std::size_t loose = map.objects.size() - resting - held.size();
  if (loose > 0) out << ", " << loose << " unsupported";
  out << ")\n";
  out << "held by " << map.robot.id << ": ";
  if (held.empty()) out << "nothing";
  for (std::size_t i = 0; i < held.size(); ++i) out << (i ? ", " : "") << held[i]->id;
  out << "\n";

  std::string containers;
  for (const auto& l : map.locations) {
    if (l.kind != LocationKind::Container) continue;
    if (!containers.empty()) containers += ", ";
    containers += l.id;
    if (l.open) containers += *l.open ? " (open)" : " (closed)";
  }
  if (!containers.empty()) out << "containers: " << containers << "\n";

  std::string unknown;
  auto note = [&](const std::string& who, const Attributes& attrs) {
    if (attrs.empty()) return;
    if (!unknown.empty()) unknown += "; ";
    unknown += who + ":";
    for (const auto& [name, value] : attrs) unknown += " " + name;
  };
  note("semantic_map", map.unknown_attributes);
  note("robot " + map.robot.id, map.robot.unknown_attributes);
  for (const auto& l : map.locations) note("location " + l.id, l.unknown_attributes);
  for (const auto& o : map.objects) note("object " + o.id, o.unknown_attributes);
  if (!unknown.empty()) out << "unknown attributes (kept): " << unknown << "\n";
  return out.str();
}

}  // namespace llmbt::map
