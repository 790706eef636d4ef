#include "scene_model.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "llmbt/error.hpp"

namespace llmbt::physics::detail {

using map::Location;
using map::LocationKind;
using map::Object;
using map::Vec3;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

namespace {

constexpr double kBoard = 0.02;                    // shelf boards, panels and doors: thick
constexpr const char* kWood = "0.66 0.55 0.40 1";  // furniture in the pictures
constexpr const char* kDoorColor = "0.85 0.86 0.88 1";
constexpr double kTorsion = 0.005, kRolling = 0.002;  // friction coefficients of the objects

std::string numbers(std::initializer_list<double> v) {
  std::string out;
  char buf[32];
  for (double x : v) {
    std::snprintf(buf, sizeof buf, "%.6g", x);
    if (!out.empty()) out += ' ';
    out += buf;
  }
  return out;
}

XMLElement* child(XMLElement* parent, const char* tag) {
  return parent->InsertNewChildElement(tag);
}

// A static box: centre and half sizes.
void add_box(XMLElement* parent, const std::string& name, const Vec3& c, const Vec3& half,
             const char* rgba = kWood) {
  XMLElement* g = child(parent, "geom");
  g->SetAttribute("name", name.c_str());
  g->SetAttribute("type", "box");
  g->SetAttribute("pos", numbers({c.x, c.y, c.z}).c_str());
  g->SetAttribute("size", numbers({half.x, half.y, half.z}).c_str());
  g->SetAttribute("rgba", rgba);
  g->SetAttribute("group", 1);  // furniture: what headroom looks for
}

bool is_support(LocationKind k) {
  return k == LocationKind::Slot || k == LocationKind::Surface || k == LocationKind::Layer;
}
bool is_furniture(LocationKind k) {
  return k == LocationKind::Furniture || k == LocationKind::Container;
}

// The furniture or container a location is part of (itself included); nullptr: none.
const Location* furniture_of(const map::SemanticMap& m, const Location& l) {
  const Location* at = &l;
  for (std::size_t hops = 0; at && hops <= m.locations.size(); ++hops) {
    if (is_furniture(at->kind)) return at;
    at = at->parent ? m.find_location(*at->parent) : nullptr;
  }
  return nullptr;
}

// The support heights of the places inside a piece of furniture, below its top.
std::set<double> inner_levels(const map::SemanticMap& m, const Location& f) {
  std::set<double> levels;
  const double top = f.position.z + f.size->z;
  for (const Location& l : m.locations)
    if (is_support(l.kind) && furniture_of(m, l) == &f && l.position.z < top - 0.01 &&
        l.position.z > f.position.z + 0.01)
      levels.insert(std::round(l.position.z * 1000) / 1000);
  return levels;
}

// How much free floor there is before the face of `f` whose outward normal is `n` (an axis):
// the distance to the nearest other piece of furniture across that face, at most kEnoughRoom.
constexpr double kEnoughRoom = 1.0;  // m: room enough for the robot to stand before a front
constexpr double kStep = 0.05;       // m: furniture lower than this is no wall (a mat, a step)

double room_before(const Location& f, const Vec3& n, const map::SemanticMap& m) {
  const Vec3 c = f.position, h{f.size->x / 2, f.size->y / 2, 0};
  double room = kEnoughRoom;
  for (const Location& g : m.locations) {
    const bool beside = g.position.z < f.position.z + f.size->z &&
                        g.position.z + (g.size ? g.size->z : 0) > f.position.z + kStep;
    if (&g == &f || !is_furniture(g.kind) || !g.size || !beside) continue;
    const Vec3 gc = g.position, gh{g.size->x / 2, g.size->y / 2, 0};
    // across: the other axis' extents overlap; ahead: how far g's near side is past the face
    const bool across =
        n.x != 0 ? std::abs(gc.y - c.y) < gh.y + h.y : std::abs(gc.x - c.x) < gh.x + h.x;
    const double ahead =
        n.x != 0 ? n.x * (gc.x - c.x) - gh.x - h.x : n.y * (gc.y - c.y) - gh.y - h.y;
    if (across && ahead > -1e-9) room = std::min(room, ahead);
  }
  for (const Location& r : m.locations) {  // the wall of the room it stands in
    if (r.kind != LocationKind::Room || !r.size || std::abs(c.x - r.position.x) > r.size->x / 2 ||
        std::abs(c.y - r.position.y) > r.size->y / 2)
      continue;
    const double wall = n.x != 0 ? r.size->x / 2 - n.x * (c.x - r.position.x) - h.x
                                 : r.size->y / 2 - n.y * (c.y - r.position.y) - h.y;
    room = std::min(room, std::max(0.0, wall));
  }
  return room;
}

// The horizontal unit normal of the open face of `f`: a long face (a shelf's places are spread
// along its front), or any face of a square footprint; of these the one with room before it
// (a fridge does not open against the counter beside it), and then the one the robot sees. A
// fixed robot's furniture faces the robot.
Vec3 front_normal(const Location& f, const map::SemanticMap& m) {
  const double dx = m.robot.position.x - f.position.x, dy = m.robot.position.y - f.position.y;
  const bool fixed = m.robot.kind != map::RobotKind::MobileManipulator;
  const double long_x = f.size->x / f.size->y, kSquare = 1.1;
  std::vector<Vec3> faces;
  if (long_x <= kSquare) faces.insert(faces.end(), {{1, 0, 0}, {-1, 0, 0}});
  if (long_x >= 1 / kSquare) faces.insert(faces.end(), {{0, 1, 0}, {0, -1, 0}});
  auto better = [&](const Vec3& a, const Vec3& b) {
    const double ra = fixed ? 0 : room_before(f, a, m), rb = fixed ? 0 : room_before(f, b, m);
    if (std::abs(ra - rb) > 1e-9) return ra > rb;
    return a.x * dx + a.y * dy > b.x * dx + b.y * dy;
  };
  return *std::min_element(faces.begin(), faces.end(), better);
}

// Boards at each level and at the top, side and back panels; the front open (a door, if any,
// comes on it).
void add_hollow(XMLElement* world, const Location& f, const std::set<double>& levels,
                const Vec3& front) {
  const Vec3 p = f.position, s = *f.size;
  const Vec3 half{s.x / 2, s.y / 2, s.z / 2};
  int k = 0;
  auto board = [&](double top) {
    add_box(world, f.id + ":board" + std::to_string(k++), {p.x, p.y, top - kBoard / 2},
            {half.x, half.y, kBoard / 2});
  };
  for (double h : levels) board(h);
  board(p.z + s.z);
  const bool along_x = front.x != 0;  // the front faces along x: the sides are at +-y
  const Vec3 side_half =
      along_x ? Vec3{half.x, kBoard / 2, half.z} : Vec3{kBoard / 2, half.y, half.z};
  for (double sign : {-1.0, 1.0}) {
    const Vec3 c = along_x ? Vec3{p.x, p.y + sign * (half.y - kBoard / 2), p.z + half.z}
                           : Vec3{p.x + sign * (half.x - kBoard / 2), p.y, p.z + half.z};
    add_box(world, f.id + ":side" + std::to_string(sign > 0), c, side_half);
  }
  const Vec3 back_half =
      along_x ? Vec3{kBoard / 2, half.y, half.z} : Vec3{half.x, kBoard / 2, half.z};
  const Vec3 back{p.x - front.x * (half.x - kBoard / 2), p.y - front.y * (half.y - kBoard / 2),
                  p.z + half.z};
  add_box(world, f.id + ":back", back, back_half);
}

// A door on the front face, hinged at one edge; closed at angle 0.
Door add_door(XMLElement* world, const Location& f, const Vec3& front, const Vec3& robot) {
  const Vec3 p = f.position, s = *f.size;
  const double depth = front.x != 0 ? s.x : s.y, width = front.x != 0 ? s.y : s.x;
  // From the hinge to the free edge, which is on the robot's side: its handle is the nearer.
  Vec3 along = front.x != 0 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
  if ((robot.x - p.x) * along.x + (robot.y - p.y) * along.y < 0) along = {-along.x, -along.y, 0};
  const double gap = 0.003;  // between the panel and the carcass: a closed door touches nothing
  const Vec3 face{p.x + front.x * (depth / 2 + gap + kBoard / 2),
                  p.y + front.y * (depth / 2 + gap + kBoard / 2), p.z};
  const Vec3 hinge{face.x - along.x * width / 2, face.y - along.y * width / 2, p.z};
  XMLElement* body = child(world, "body");
  body->SetAttribute("name", ("door:" + f.id).c_str());
  body->SetAttribute("pos", numbers({hinge.x, hinge.y, hinge.z}).c_str());
  XMLElement* joint = child(body, "joint");
  joint->SetAttribute("name", ("door:" + f.id).c_str());
  joint->SetAttribute("type", "hinge");
  joint->SetAttribute("axis", "0 0 1");
  XMLElement* g = child(body, "geom");
  g->SetAttribute("name", ("door:" + f.id).c_str());
  g->SetAttribute("type", "box");
  g->SetAttribute("pos", numbers({along.x * width / 2, along.y * width / 2, s.z / 2}).c_str());
  const Vec3 half = front.x != 0 ? Vec3{kBoard / 2, width / 2 - gap, s.z / 2}
                                 : Vec3{width / 2 - gap, kBoard / 2, s.z / 2};
  g->SetAttribute("size", numbers({half.x, half.y, half.z}).c_str());
  g->SetAttribute("rgba", kDoorColor);
  // It swings through objects' space, not the robot's (the arm steps back before it turns).
  g->SetAttribute("contype", 4);
  g->SetAttribute("conaffinity", 1);
  // Turning by +angle about z takes `along` to z x along; that must point out of the front.
  const double out = -along.y * front.x + along.x * front.y;
  const double handle_z = p.z + std::min(s.z / 2, 1.1);
  return {f.id,
          out >= 0 ? 1.0 : -1.0,
          {hinge.x + along.x * (width - 0.06) + front.x * kBoard,
           hinge.y + along.y * (width - 0.06) + front.y * kBoard, handle_z},
          front};
}

void add_furniture(XMLElement* world, const map::SemanticMap& m, SceneModel& out) {
  for (const Location& f : m.locations) {
    if (!is_furniture(f.kind) || !f.size) continue;
    const std::set<double> levels = inner_levels(m, f);
    const bool container = f.kind == LocationKind::Container;
    if (levels.empty() && !container) {
      const Vec3 s = *f.size;
      add_box(world, f.id, {f.position.x, f.position.y, f.position.z + s.z / 2},
              {s.x / 2, s.y / 2, s.z / 2});
      continue;
    }
    const Vec3 front = front_normal(f, m);
    add_hollow(world, f, levels, front);
    const Vec3 p = f.position, h{f.size->x / 2, f.size->y / 2, f.size->z};
    out.openings.push_back(
        {f.id, {p.x - h.x, p.y - h.y, p.x + h.x, p.y + h.y, p.z, p.z + h.z}, front});
    if (container) out.doors.push_back(add_door(world, f, front, m.robot.position));
  }
}

const char* shape_of(const Object& o, const PhysicsConfig& c) {
  auto it = c.shapes.find(o.shape);
  if (it == c.shapes.end() || it->second == "box") return "box";
  return it->second == "cylinder" ? "cylinder" : "sphere";
}

std::string rgba_of(const std::string& color, const PhysicsConfig& c) {
  auto it = c.colors.find(color);
  if (it == c.colors.end()) return "0.5 0.5 0.52 1";
  return numbers({it->second[0] / 255.0, it->second[1] / 255.0, it->second[2] / 255.0, 1});
}

// A free body with one geom of the object's shape and size.
void add_free_body(XMLElement* world, const std::string& name, const Vec3& centre, const Vec3& size,
                   const char* shape, const std::string& rgba, double density, double friction) {
  XMLElement* body = child(world, "body");
  body->SetAttribute("name", name.c_str());
  body->SetAttribute("pos", numbers({centre.x, centre.y, centre.z}).c_str());
  child(body, "freejoint")->SetAttribute("name", name.c_str());
  XMLElement* g = child(body, "geom");
  g->SetAttribute("name", name.c_str());
  g->SetAttribute("type", shape);
  const std::string sz = std::string(shape) == "box" ? numbers({size.x / 2, size.y / 2, size.z / 2})
                         : std::string(shape) == "cylinder"
                             ? numbers({std::min(size.x, size.y) / 2, size.z / 2})
                             : numbers({std::min({size.x, size.y, size.z}) / 2});
  g->SetAttribute("size", sz.c_str());
  g->SetAttribute("rgba", rgba.c_str());
  g->SetAttribute("density", density);
  // Rolling friction (condim 6): a ball set down on a board stays there.
  g->SetAttribute("condim", 6);
  g->SetAttribute("friction", numbers({friction, kTorsion, kRolling}).c_str());
}

void add_objects(XMLElement* world, const map::SemanticMap& m, const PhysicsConfig& c,
                 SceneModel& out) {
  for (const Object& o : m.objects)
    add_free_body(world, o.id, o.position, *o.size, shape_of(o, c), rgba_of(o.color, c), c.density,
                  c.friction);
  for (int k = 0; k < c.obstacles; ++k) {
    const std::string name = "obstacle_pool:" + std::to_string(k);
    add_free_body(world, name, parking_place(k), {0.06, 0.06, 0.06}, "box", rgba_of("grey", c),
                  c.density, c.friction);
    out.pool.push_back(name);
  }
}

// The robot's MJCF, read and checked.
void parse_robot(XMLDocument& doc, const std::string& xml, const std::string& file) {
  if (doc.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS || !doc.FirstChildElement("mujoco"))
    throw InputError(file, doc.ErrorLineNum(), "not an MJCF file: " + std::string(doc.ErrorStr()));
}

XMLElement* find_body(XMLElement* e, const char* name) {
  for (XMLElement* b = e->FirstChildElement(); b; b = b->NextSiblingElement()) {
    if (std::string(b->Name()) == "body" && b->Attribute("name", name)) return b;
    if (XMLElement* found = find_body(b, name)) return found;
  }
  return nullptr;
}

XMLElement* robot_body(XMLDocument& doc, const char* name, const std::string& file) {
  XMLElement* b = find_body(doc.FirstChildElement("mujoco"), name);
  if (!b) throw InputError(file, 0, std::string("the robot model has no body '") + name + "'");
  return b;
}

// Every geom of the robot in kRobotGroup: the camera's frames leave it out, as a robot's own
// body is filtered out of its camera's cloud.
void mark_robot(XMLElement* body) {
  for (XMLElement* e = body->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) == "geom") e->SetAttribute("group", kRobotGroup);
    mark_robot(e);
  }
}

// Copies the robot's defaults and bodies into the scene, at the robot's base.
void add_robot(XMLDocument& scene, XMLElement* world, const map::SemanticMap& m,
               const PhysicsConfig& c) {
  XMLDocument arm, base;
  parse_robot(arm, c.arm_xml, c.arm_file);
  XMLElement* defaults = scene.FirstChildElement("mujoco")->FirstChildElement("default");
  if (XMLElement* d = arm.FirstChildElement("mujoco")->FirstChildElement("default"))
    for (XMLElement* e = d->FirstChildElement(); e; e = e->NextSiblingElement())
      defaults->InsertEndChild(e->DeepClone(&scene));
  XMLElement* arm_body = robot_body(arm, "arm_mount", c.arm_file);
  const Vec3 p = m.robot.position;
  if (m.robot.kind != map::RobotKind::MobileManipulator) {
    auto* copy = arm_body->DeepClone(&scene)->ToElement();
    copy->SetAttribute("pos", numbers({p.x, p.y, p.z}).c_str());
    mark_robot(copy);
    world->InsertEndChild(copy);
    return;
  }
  parse_robot(base, c.base_xml, c.base_file);
  robot_body(base, "arm_slot", c.base_file)->InsertEndChild(arm_body->DeepClone(&base));
  auto* copy = robot_body(base, "base", c.base_file)->DeepClone(&scene)->ToElement();
  copy->SetAttribute("pos", numbers({p.x, p.y, p.z}).c_str());
  mark_robot(copy);
  world->InsertEndChild(copy);
}

void add_header(XMLElement* root, const PhysicsConfig& c) {
  XMLElement* compiler = child(root, "compiler");
  compiler->SetAttribute("angle", "radian");
  compiler->SetAttribute("autolimits", "true");
  XMLElement* option = child(root, "option");
  option->SetAttribute("timestep", c.timestep);
  // Without it a cylinder standing on a box rocks for seconds (../shared/notes/mujoco-2.2.md).
  child(option, "flag")->SetAttribute("multiccd", "enable");
  XMLElement* size = child(root, "size");  // every object resting on something, with multiccd
  size->SetAttribute("nconmax", 600);
  size->SetAttribute("njmax", 2500);
  XMLElement* visual = child(root, "visual");
  XMLElement* global = child(visual, "global");
  global->SetAttribute("offwidth", 1280);
  global->SetAttribute("offheight", 960);
  XMLElement* defaults = child(root, "default");
  child(defaults, "geom")->SetAttribute("friction", numbers({c.friction, 0.005, 0.0001}).c_str());
  XMLElement* asset = child(root, "asset");
  XMLElement* tex = child(asset, "texture");
  tex->SetAttribute("name", "floor");
  tex->SetAttribute("type", "2d");
  tex->SetAttribute("builtin", "checker");
  tex->SetAttribute("rgb1", "0.82 0.82 0.8");
  tex->SetAttribute("rgb2", "0.72 0.72 0.7");
  tex->SetAttribute("width", 256);
  tex->SetAttribute("height", 256);
  XMLElement* mat = child(asset, "material");
  mat->SetAttribute("name", "floor");
  mat->SetAttribute("texture", "floor");
  mat->SetAttribute("texrepeat", "20 20");
}

// The floor: under the lowest furniture and room.
void add_floor(XMLElement* world, const map::SemanticMap& m) {
  double z = m.robot.position.z;
  for (const Location& l : m.locations)
    if (l.kind == LocationKind::Room || is_furniture(l.kind)) z = std::min(z, l.position.z);
  XMLElement* g = child(world, "geom");
  g->SetAttribute("name", "floor");
  g->SetAttribute("type", "plane");
  g->SetAttribute("pos", numbers({m.robot.position.x, m.robot.position.y, z}).c_str());
  g->SetAttribute("size", "20 20 0.1");
  g->SetAttribute("material", "floor");
  XMLElement* light = child(world, "light");
  light->SetAttribute("pos", numbers({m.robot.position.x, m.robot.position.y, z + 4}).c_str());
  light->SetAttribute("dir", "0.3 0.2 -1");
  light->SetAttribute("directional", "true");
}

void add_welds(XMLElement* root, const map::SemanticMap& m, const SceneModel& out) {
  XMLElement* eq = child(root, "equality");
  auto weld = [&](const std::string& body) {
    XMLElement* w = child(eq, "weld");
    w->SetAttribute("name", ("grasp:" + body).c_str());
    w->SetAttribute("body1", "gripper");
    w->SetAttribute("body2", body.c_str());
    w->SetAttribute("active", "false");
  };
  for (const Object& o : m.objects) weld(o.id);
  for (const std::string& p : out.pool) weld(p);
}

}  // namespace

map::Vec3 parking_place(std::size_t k) { return {static_cast<double>(k), 0, -50}; }

SceneModel build_scene(const map::SemanticMap& m, const PhysicsConfig& c) {
  SceneModel out;
  XMLDocument doc;
  XMLElement* root = doc.NewElement("mujoco");
  doc.InsertEndChild(root);
  root->SetAttribute("model", m.scene.empty() ? "llmbt scene" : m.scene.c_str());
  add_header(root, c);
  XMLElement* world = child(root, "worldbody");
  add_floor(world, m);
  add_furniture(world, m, out);
  add_objects(world, m, c, out);
  add_robot(doc, world, m, c);
  add_welds(root, m, out);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out.xml = printer.CStr();
  return out;
}

}  // namespace llmbt::physics::detail
