#include "llmbt/physics/mujoco_world.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "arm.hpp"
#include "frame_renderer.hpp"
#include "llmbt/error.hpp"
#include "mj_index.hpp"
#include "motions.hpp"
#include "scene_model.hpp"

namespace llmbt::physics {

using detail::Joints;
using detail::Motion;
using detail::Pose;
using detail::Segment;
using detail::slot;
using map::Vec3;
using Kind = Segment::Kind;

namespace {

constexpr double kMostlyLevel = 0.7;    // a body axis this level (cos of its slope) lies flat
constexpr float kCameraAmbient = 0.7F;  // of the camera's frames' light, the rest diffuse
constexpr double kSettleWait = 0.25;    // s: a wait for things to come to rest before a skill
constexpr double kNearSpare = 0.05;     // m: a stand-off this far inside the rules' arm_reach
constexpr double kPenetration = 0.003;  // m: deeper than this, a touch is a collision
constexpr int kMostOutcomeTicks = 100000;
// m: how far the folded arm stands out of the base more than base_clearance allows for; the
// base's way round furniture keeps this much further off.
constexpr double kArmOverhang = 0.08;

struct ModelFree {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataFree {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// MJCF text to a model, through MuJoCo's virtual file system (no temporary file).
mjModel* load_model(const std::string& xml, const std::string& source) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "llmbt_scene.xml";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0)
    throw InputError(source, 0, "the scene's MJCF does not fit MuJoCo's file system");
  const int k = mj_findFileVFS(&vfs, name);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[k]));
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!m) throw InputError(source, 0, std::string("MuJoCo cannot load the scene: ") + error);
  return m;
}

Vec3 at3(const double* p) { return {p[0], p[1], p[2]}; }

// A body's extents along the world's axes as it is turned now (r: its rotation, row-major):
// a ball's never change, a cylinder's follow its axis, a box's its three sides.
Vec3 extents(int geom_type, const double* r, const Vec3& size) {
  auto extent = [&](int i) {
    const double along_axis = std::abs(r[slot(3, i) + 2]);
    if (geom_type == mjGEOM_SPHERE) return i == 0 ? size.x : i == 1 ? size.y : size.z;
    if (geom_type == mjGEOM_CYLINDER)
      return along_axis * size.z + std::sqrt(std::max(0.0, 1 - along_axis * along_axis)) * size.x;
    return std::abs(r[slot(3, i)]) * size.x + std::abs(r[slot(3, i) + 1]) * size.y +
           along_axis * size.z;
  };
  return {extent(0), extent(1), extent(2)};
}

// A body's narrowest side seen from above, as it is turned now: of its axes that lie more
// level than upright, the one it is thinnest along (a cylinder: across its axis, its diameter).
detail::Across narrowest(int geom_type, const double* r, const Vec3& size) {
  detail::Across best{{1, 0, 0}, std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 3; ++i) {
    const Vec3 axis{r[i], r[slot(3, 1) + i], r[slot(3, 2) + i]};  // column i: body axis i
    const double level = std::hypot(axis.x, axis.y);
    if (level < kMostlyLevel) continue;
    const double width = geom_type == mjGEOM_BOX        ? (i == 0   ? size.x
                                                           : i == 1 ? size.y
                                                                    : size.z)
                         : geom_type == mjGEOM_CYLINDER ? (i == 2 ? size.z : size.x)
                                                        : size.x;
    if (width < best.width) best = {{axis.x / level, axis.y / level, 0}, width};
  }
  return best;
}

// The skill's outcome in the kinematic rules: a copy run to its end.
std::unique_ptr<world::World> outcome(const world::KinematicSimulator& rules, const Atom& a,
                                      std::string& why) {
  auto copy = rules.model();
  bt::Status s = copy->start(a);
  for (int i = 0; s == bt::Status::Running && i < kMostOutcomeTicks; ++i) s = copy->resume(a);
  if (s != bt::Status::Success) why = copy->failure_reason();
  return copy;
}

}  // namespace

struct MujocoWorld::State {
  struct Running {
    Atom action;
    Motion motion;
    std::size_t at = 0;  // the segment in progress
    double t = 0;        // seconds into it
    double elapsed = 0;
    bool begun = false;
    bool committed = false;  // a grasp, release or door has begun: the rules' check is done
    std::optional<detail::Trajectory> path = {};
    Vec3 drive_from{};
    std::string expect_held = {};  // the object that must stay in the gripper
    std::string failure = {};
    std::string drive_to = {};  // the location a drive goes to
    // A drive's start: where the base is measured until the drive ends.
    std::optional<Vec3> base_before = {};
    bool settling = false;  // only waiting for things to come to rest; then start() plans
    detail::Touches start_touches = {};  // what the robot touched when the segment began
    bool done() const { return at >= motion.size(); }
  };
  struct DoorState {
    int qpos = 0;
    double angle = 0, target = 0;
  };

  PhysicsConfig c;
  world::KinematicSimulator rules;
  detail::SceneModel scene;
  std::unique_ptr<mjModel, ModelFree> m;
  std::unique_ptr<mjData, DataFree> d;
  std::unique_ptr<detail::Arm> arm;
  bool mobile = false;
  std::array<int, 2> base_qpos{-1, -1};
  Vec3 base_origin{};  // the base body's place in the model; its joints move it from there
  Joints arm_cmd{};
  std::array<double, 2> finger_cmd{0.05, 0.05};
  Vec3 base_cmd{};
  std::map<std::string, DoorState, std::less<>> doors;
  std::map<std::string, int, std::less<>> bodies;  // object id (obstacles too) -> body
  std::map<std::string, Vec3, std::less<>> sizes;  // as the map gave them, before any turn
  std::map<int, Vec3> parked;                      // bodies kept out of the scene
  std::size_t pool_used = 0;
  int held = -1;                    // the body the gripper holds
  Vec3 held_rel{};                  // its centre in the grip site's frame
  std::array<Vec3, 3> held_axes{};  // its axes in the grip site's frame
  std::string at;                   // the location the last drive went to
  std::optional<Running> running;
  std::unique_ptr<FrameRenderer> renderer;  // made at the first picture
  std::array<int, 2> renderer_size{};

  State(map::SemanticMap initial, PhysicsConfig config, world::SimulatorConfig sim,
        std::vector<world::Disturbance> disturbances, std::uint64_t seed)
      : c(std::move(config)),
        rules(std::move(initial), std::move(sim), std::move(disturbances), seed) {}

  // --- names
  int body(std::string_view id) const {
    auto it = bodies.find(id);
    return it == bodies.end() ? -1 : it->second;
  }
  std::string name_of_body(int b) const {
    for (const auto& [id, body] : bodies)
      if (body == b) return id;
    const char* n = mj_id2name(m.get(), mjOBJ_BODY, b);
    return n ? n : "the robot";
  }
  // Where a driving skill's target is now: an object's centre or a place's position.
  std::optional<Vec3> aim_of(const Atom& action) const {
    const auto target = rules.drive_target(action);
    if (!target) return std::nullopt;
    const map::SemanticMap now = rules.observe();
    if (const map::Object* o = now.find_object(*target)) return o->position;
    if (const map::Location* l = now.find_location(*target)) return l->position;
    return std::nullopt;
  }
  std::string name_of_geom(int g) const {
    if (m->geom_bodyid[g] != 0 &&
        !std::string(mj_id2name(m.get(), mjOBJ_BODY, m->geom_bodyid[g])).starts_with("door:"))
      return name_of_body(m->geom_bodyid[g]);
    const char* n = mj_id2name(m.get(), mjOBJ_GEOM, g);
    std::string s = n ? n : "the scene";
    if (s.starts_with("door:")) return "the door of " + s.substr(5);
    return s.substr(0, s.find(':'));  // a board or panel: its furniture
  }
  // An object a running skill takes up or sets down is measured once the skill has ended, as
  // in the kinematic world its effect comes at the end: until then the tree sees it as it was
  // (a half-done pick would otherwise be halted as done, a half-done place started again). A
  // drop lets go of it for real: the skill then fails, and it is measured where it falls.
  bool in_hand(std::string_view id) const {
    if (!running || !running->failure.empty()) return false;
    for (const Segment& s : running->motion)
      if ((s.kind == Kind::Grasp || s.kind == Kind::Release) && s.body == id)
        return running->expect_held.empty() || body(running->expect_held) == held;
    return false;
  }
  // Up from p to the first piece of furniture (geom group 1).
  double headroom(const Vec3& p) const {
    const mjtByte furniture[mjNGROUP] = {0, 1, 0, 0, 0, 0};
    const double from[3] = {p.x, p.y, p.z + 0.001}, up[3] = {0, 0, 1};
    int geom = -1;
    const double h = mj_ray(m.get(), d.get(), from, up, furniture, 1, -1, &geom);
    return h < 0 ? 1e9 : h;
  }

  // --- the physics state
  void free_pose(int b, const Vec3& centre) {
    const int j = m->body_jntadr[b];
    double* q = d->qpos + m->jnt_qposadr[j];
    q[0] = centre.x, q[1] = centre.y, q[2] = centre.z;
    q[3] = 1, q[4] = q[5] = q[6] = 0;
    std::fill_n(d->qvel + m->jnt_dofadr[j], 6, 0.0);
  }
  double settle_seconds = 0;  // waited so far for things to come to rest before this skill
  bool something_moves() const {
    return std::any_of(bodies.begin(), bodies.end(), [&](const auto& entry) {
      return entry.second != held && !parked.count(entry.second) &&
             speed(entry.second) > c.settled_speed;
    });
  }
  double speed(int b) const {
    const double* v = d->qvel + m->jnt_dofadr[m->body_jntadr[b]];
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
  bool touching(int geom, int b) const {
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& k = d->contact[i];
      if (k.dist > 0.001) continue;
      if ((k.geom1 == geom && m->geom_bodyid[k.geom2] == b) ||
          (k.geom2 == geom && m->geom_bodyid[k.geom1] == b))
        return true;
    }
    return false;
  }
  void attach(int b);
  void detach();
  void write_commands();
  std::string collision() const;
  void measure();

  // A camera beside the arm, looking at what it reaches for, far enough to see the arm whole.
  FrameRenderer& renderer_of(int width, int height);
  View arm_view() const {
    const Vec3 sh = arm->shoulder(d.get()), grip = arm->grip(d.get()).position;
    const double reach = std::hypot(grip.x - sh.x, grip.y - sh.y);
    const double heading = reach > 0.05 ? std::atan2(grip.y - sh.y, grip.x - sh.x) : 0;
    const std::array<double, 3> at{(sh.x + grip.x) / 2, (sh.y + grip.y) / 2, (sh.z + grip.z) / 2};
    constexpr double kDegrees = 180 / 3.14159265358979;
    // From behind the robot and to its left, looking down a little.
    return {at, std::max(2.0, 2 * reach + 1), heading * kDegrees + 35, -25};
  }

  // --- motions
  void step_motion(double dt);
  std::string begin(Segment& s);
  bool run(Segment& s, double dt);  // true when the segment is done
  Pose resolve(const Segment& s) const;

  // --- disturbances
  void enact(const world::WorldEvent& e);
  void spawn(const std::string& obstacle);
};

// --- grasping -----------------------------------------------------------------------------------

// The weld holds the object where it is relative to the gripper (../shared/notes/mujoco-2.2.md).
void MujocoWorld::State::attach(int b) {
  const std::string name = mj_id2name(m.get(), mjOBJ_BODY, b);
  const int eq = mj_name2id(m.get(), mjOBJ_EQUALITY, ("grasp:" + name).c_str());
  const int g = arm->gripper_body();
  double rel[3], diff[3], inv[4];
  mju_sub3(diff, d->xpos + slot(3, b), d->xpos + slot(3, g));
  mju_rotVecMatT(rel, diff, d->xmat + slot(9, g));
  double* data = m->eq_data + slot(mjNEQDATA, eq);
  std::fill_n(data, mjNEQDATA, 0.0);
  mju_copy3(data + 3, rel);
  mju_negQuat(inv, d->xquat + slot(4, g));
  mju_mulQuat(data + 6, inv, d->xquat + slot(4, b));
  data[10] = 1;
  m->eq_active[eq] = 1;
  held = b;
  const Pose grip = arm->grip(d.get());
  const Vec3 p = at3(d->xpos + slot(3, b));
  const Vec3 off{p.x - grip.position.x, p.y - grip.position.y, p.z - grip.position.z};
  auto dot = [&](const Vec3& a) { return a.x * off.x + a.y * off.y + a.z * off.z; };
  held_rel = {dot(grip.axes[0]), dot(grip.axes[1]), dot(grip.axes[2])};
  const double* r = d->xmat + slot(9, b);
  for (int j = 0; j < 3; ++j) {
    const Vec3 axis{r[j], r[3 + j], r[6 + j]};
    auto along = [&](const Vec3& a) { return a.x * axis.x + a.y * axis.y + a.z * axis.z; };
    held_axes[j] = {along(grip.axes[0]), along(grip.axes[1]), along(grip.axes[2])};
  }
}

void MujocoWorld::State::detach() {
  if (held < 0) return;
  const std::string name = mj_id2name(m.get(), mjOBJ_BODY, held);
  m->eq_active[mj_name2id(m.get(), mjOBJ_EQUALITY, ("grasp:" + name).c_str())] = 0;
  held = -1;
}

// The robot's joints and the doors are driven: they are where their commands put them.
void MujocoWorld::State::write_commands() {
  arm->set(d.get(), arm_cmd);
  arm->set_fingers(d.get(), finger_cmd);
  if (mobile) {
    d->qpos[base_qpos[0]] = base_cmd.x - base_origin.x;
    d->qpos[base_qpos[1]] = base_cmd.y - base_origin.y;
  }
  for (auto& [id, door] : doors) d->qpos[door.qpos] = door.angle;
  for (const auto& [b, where] : parked) free_pose(b, where);
}

// What the robot ran into, if anything: furniture. It may brush objects (the physics pushes
// them aside) and go on touching what it touched when the segment began (backing out of it);
// doors never touch it (their contype, scene_model.cpp).
std::string MujocoWorld::State::collision() const {
  for (const auto& [part, other] : detail::touches(m.get(), d.get(), kPenetration)) {
    if (detail::free_body(m.get(), m->geom_bodyid[other]) ||
        running->start_touches.count({part, other}))
      continue;
    const char* name = mj_id2name(m.get(), mjOBJ_GEOM, part);
    return std::string("the robot's ") + (name ? name : "arm") + " ran into " + name_of_geom(other);
  }
  return {};
}

void MujocoWorld::State::measure() {
  world::Measurement out;
  const map::SemanticMap now = rules.observe();
  for (const map::Object& o : now.objects) {
    const int b = body(o.id);
    if (b < 0 || in_hand(o.id)) continue;
    world::Measurement::Body mb{at3(d->xpos + slot(3, b)), b == held, std::nullopt};
    mb.size = extents(m->geom_type[m->body_geomadr[b]], d->xmat + slot(9, b), sizes.at(o.id));
    out.objects.emplace(o.id, mb);
  }
  // A drive's effect comes at its end, as in the kinematic world: the tree would otherwise see
  // Near hold at the arm's full reach on the way and halt the base there.
  const bool driving = running && running->failure.empty() && running->base_before;
  out.base = !mobile ? now.robot.position : driving ? *running->base_before : base_cmd;
  out.at = at;
  for (const auto& [id, door] : doors) out.open[id] = std::abs(door.angle) > c.door_open_angle / 2;
  rules.measure(out);
}

// --- motions ------------------------------------------------------------------------------------

// Where the grip site goes to bring the held object where the segment says: its bottom's
// middle `rise` over carry_to, however the grasp has turned it.
Pose MujocoWorld::State::resolve(const Segment& s) const {
  Pose p = s.pose;
  if (!s.carry_to || held < 0) return p;
  if (s.downward) {  // keep the fingers turned as they are, square to the world's axes
    const Vec3 y = arm->grip(d.get()).axes[1];
    const Vec3 f = std::abs(y.x) >= std::abs(y.y) ? Vec3{y.x >= 0 ? 1.0 : -1.0, 0, 0}
                                                  : Vec3{0, y.y >= 0 ? 1.0 : -1.0, 0};
    p.axes = {Vec3{-f.y, f.x, 0}, f, Vec3{0, 0, -1}};  // x = y cross z
  }
  const auto& a = p.axes;
  auto world = [&](const Vec3& v) {  // a vector in the grip frame, in the world
    return Vec3{a[0].x * v.x + a[1].x * v.y + a[2].x * v.z,
                a[0].y * v.x + a[1].y * v.y + a[2].y * v.z,
                a[0].z * v.x + a[1].z * v.y + a[2].z * v.z};
  };
  const Vec3 size = sizes.at(name_of_body(held));
  double height = 0;  // of the object turned as it will be
  for (int j = 0; j < 3; ++j)
    height += std::abs(world(held_axes[j]).z) * (j == 0 ? size.x : j == 1 ? size.y : size.z);
  const Vec3 r = world(held_rel);
  p.position = {s.carry_to->x - r.x, s.carry_to->y - r.y,
                std::max(s.carry_to->z + s.rise + height / 2 - r.z, s.carry_to->z + s.grip_over)};
  return p;
}

// Plans what the segment needs once the world is as the segments before it left it.
std::string MujocoWorld::State::begin(Segment& s) {
  Running& r = *running;
  switch (s.kind) {
    case Kind::Swing:
    case Kind::Line:
    case Kind::Retreat: {
      Pose to = resolve(s);
      if (s.kind == Kind::Retreat) {
        to = arm->grip(d.get());
        const Vec3& z = to.axes[2];
        to.position = {to.position.x - z.x * s.distance, to.position.y - z.y * s.distance,
                       to.position.z - z.z * s.distance + s.rise};
      }
      const int touch = held >= 0 ? held : body(s.body);
      arm->carry(d.get(), held);
      if (s.joints) {
        // The turn asked for first, then the others a quarter apart; each the way round
        // nearest where the arm is.
        for (int quarter : {0, 1, -1, 2}) {
          Joints goal = *s.joints;
          goal[0] += quarter * std::numbers::pi / 2;
          goal[0] +=
              2 * std::numbers::pi * std::round((arm_cmd[0] - goal[0]) / (2 * std::numbers::pi));
          r.path = arm->swing_to(d.get(), arm_cmd, goal, c, touch, 1);
          if (r.path) break;
        }
      } else {
        std::optional<Pose> then;  // the straight line in after the swing
        if (r.at + 1 < r.motion.size() && r.motion[r.at + 1].kind == Kind::Line)
          then = resolve(r.motion[r.at + 1]);
        std::string why = "no straight line of the gripper reaches";
        r.path = s.kind == Kind::Swing ? arm->swing(d.get(), arm_cmd, to, c, touch, then, why)
                                       : arm->line(d.get(), arm_cmd, to, c);
        if (!r.path) return why + " " + s.what;
      }
      if (!r.path) return "no collision-free way to fold the arm";
      break;
    }
    case Kind::Grasp:
      r.committed = true;
      break;
    case Kind::Release:
      r.committed = true;
      r.expect_held.clear();
      detach();
      break;
    case Kind::Door:
      r.committed = true;
      doors.at(s.body).target = s.angle;
      break;
    case Kind::Drive:
      r.drive_from = base_cmd;
      break;
    case Kind::Fingers:
    case Kind::Wait:
      break;
  }
  return {};
}

// One physics step of the segment; true when it is done.
bool MujocoWorld::State::run(Segment& s, double dt) {
  Running& r = *running;
  r.t += dt;
  const double finger_step = c.finger_speed * dt;
  switch (s.kind) {
    case Kind::Swing:
    case Kind::Line:
    case Kind::Retreat:
      arm_cmd = r.path->at(r.t);
      return r.t >= r.path->seconds();
    case Kind::Fingers:
      for (double& f : finger_cmd) f += std::clamp(s.opening - f, -finger_step, finger_step);
      return std::abs(finger_cmd[0] - s.opening) < 1e-9 &&
             std::abs(finger_cmd[1] - s.opening) < 1e-9;
    case Kind::Grasp: {
      const int b = body(s.body);
      bool both = true, closed = true;
      for (int i = 0; i < 2; ++i) {
        if (touching(arm->finger_geoms()[i], b)) continue;
        both = false;
        finger_cmd[i] = std::max(arm->finger_range()[0], finger_cmd[i] - finger_step);
        closed = closed && finger_cmd[i] <= arm->finger_range()[0];
      }
      if (both) {
        attach(b);
        r.expect_held = s.body;
        return true;
      }
      if (closed) r.failure = "the gripper closed on nothing where " + s.body + " was";
      return false;
    }
    case Kind::Release:
      return true;
    case Kind::Drive: {
      const double length = std::hypot(s.base.x - r.drive_from.x, s.base.y - r.drive_from.y);
      const double total = length / c.base_speed;
      const double k = total > 0 ? detail::ramped(r.t, total, c.ramp_seconds) / total : 1;
      base_cmd = {r.drive_from.x + k * (s.base.x - r.drive_from.x),
                  r.drive_from.y + k * (s.base.y - r.drive_from.y), r.drive_from.z};
      return k >= 1;
    }
    case Kind::Door:
      return std::abs(doors.at(s.body).angle - s.angle) < 1e-6;
    case Kind::Wait:
      return r.t >= s.seconds;
  }
  return true;
}

void MujocoWorld::State::step_motion(double dt) {
  if (!running || !running->failure.empty() || running->done()) return;
  Running& r = *running;
  if (!r.expect_held.empty() && held != body(r.expect_held)) return;  // dropped: resume says so
  r.elapsed += dt;
  Segment& s = r.motion[r.at];
  if (!r.begun) {
    r.begun = true;
    r.start_touches = detail::touches(m.get(), d.get(), kPenetration);
    if (std::string why = begin(s); !why.empty()) return void(r.failure = why);
  }
  if (run(s, dt)) {
    ++r.at;
    r.t = 0;
    r.begun = false;
    r.path.reset();
  }
}

// --- disturbances -------------------------------------------------------------------------------

void MujocoWorld::State::spawn(const std::string& obstacle) {
  if (pool_used >= scene.pool.size())
    throw std::runtime_error("the physics world keeps " + std::to_string(scene.pool.size()) +
                             " bodies for obstacles and all are in use (setting `obstacles`)");
  const int b = mj_name2id(m.get(), mjOBJ_BODY, scene.pool[pool_used++].c_str());
  const map::SemanticMap now = rules.observe();
  const map::Object& o = *now.find_object(obstacle);
  const int g = m->body_geomadr[b];
  const Vec3 s = *o.size;
  m->geom_size[slot(3, g)] = s.x / 2, m->geom_size[slot(3, g) + 1] = s.y / 2,
                       m->geom_size[slot(3, g) + 2] = s.z / 2;
  m->geom_rbound[g] = std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z) / 2;
  bodies[obstacle] = b;
  sizes[obstacle] = s;
  parked.erase(b);
  free_pose(b, {o.position.x, o.position.y, o.position.z + 0.002});
}

void MujocoWorld::State::enact(const world::WorldEvent& e) {
  using world::DisturbanceKind;
  auto is = [&](DisturbanceKind k) { return e.kind == world::to_string(k); };
  if (is(DisturbanceKind::Drop)) {
    if (held == body(e.object)) detach();
  } else if (is(DisturbanceKind::Move)) {
    const map::SemanticMap now = rules.observe();
    const map::Object& o = *now.find_object(e.object);
    free_pose(body(e.object), {o.position.x, o.position.y, o.position.z + 0.002});
  } else if (is(DisturbanceKind::ObstacleOn) || is(DisturbanceKind::Cover) ||
             is(DisturbanceKind::Block)) {
    spawn(e.object);
  } else if (is(DisturbanceKind::Close)) {
    doors.at(e.place).target = 0;
  } else if (is(DisturbanceKind::Remove)) {
    const int b = body(e.object);
    if (held == b) detach();
    parked[b] = detail::parking_place(static_cast<std::size_t>(b));
    bodies.erase(e.object);
  }
}

// --- MujocoWorld --------------------------------------------------------------------------------

MujocoWorld::MujocoWorld(map::SemanticMap initial, PhysicsConfig physics,
                         world::SimulatorConfig rules, std::vector<world::Disturbance> disturbances,
                         std::uint64_t seed)
    : s_(std::make_unique<State>(std::move(initial), std::move(physics), std::move(rules),
                                 std::move(disturbances), seed)) {
  State& s = *s_;
  const map::SemanticMap& m = s.rules.observe();
  s.scene = detail::build_scene(m, s.c);
  s.m.reset(load_model(s.scene.xml, s.c.arm_file));
  s.d.reset(mj_makeData(s.m.get()));
  s.arm = std::make_unique<detail::Arm>(s.m.get(), s.c.arm_file);
  s.mobile = m.robot.kind == map::RobotKind::MobileManipulator;
  if (s.mobile) {
    for (int i = 0; i < 2; ++i) {
      const int j = mj_name2id(s.m.get(), mjOBJ_JOINT, i == 0 ? "base_x" : "base_y");
      if (j < 0) throw InputError(s.c.base_file, 0, "the base has no joints base_x and base_y");
      s.base_qpos[i] = s.m->jnt_qposadr[j];
    }
    s.base_origin = at3(s.m->body_pos + slot(3, mj_name2id(s.m.get(), mjOBJ_BODY, "base")));
    s.base_cmd = m.robot.position;
  }
  for (const detail::Door& door : s.scene.doors) {
    const int j = mj_name2id(s.m.get(), mjOBJ_JOINT, ("door:" + door.container).c_str());
    const double angle = m.find_location(door.container)->open.value_or(true)
                             ? door.open_sign * s.c.door_open_angle
                             : 0;
    s.doors[door.container] = {s.m->jnt_qposadr[j], angle, angle};
  }
  for (const map::Object& o : m.objects) {
    s.bodies[o.id] = mj_name2id(s.m.get(), mjOBJ_BODY, o.id.c_str());
    s.sizes[o.id] = *o.size;
  }
  for (std::size_t k = 0; k < s.scene.pool.size(); ++k)
    s.parked[mj_name2id(s.m.get(), mjOBJ_BODY, s.scene.pool[k].c_str())] = detail::parking_place(k);
  s.write_commands();
  mj_forward(s.m.get(), s.d.get());
  s.arm_cmd = s.arm->joints(s.d.get());
  s.measure();
}

MujocoWorld::~MujocoWorld() = default;

bool MujocoWorld::holds(const Atom& condition) const {
  const bool rule = s_->rules.holds(condition);
  // On also needs the object to have come to rest: a falling object is on nothing yet.
  if (rule && condition.name == "On" && !condition.args.empty())
    if (const int b = s_->body(condition.args[0]); b >= 0)
      return s_->speed(b) < s_->c.settled_speed;
  return rule;
}

bt::Status MujocoWorld::start(const Atom& action) {
  State& s = *s_;
  s.running.reset();
  failure_.clear();
  std::string why;
  const auto after = outcome(s.rules, action, why);
  if (!why.empty()) return failure_ = why, bt::Status::Failure;
  // Plan on the world at rest: an object still falling (just dropped) is not where it lands.
  if (s.settle_seconds < s.c.max_skill_seconds && s.something_moves()) {
    Segment w;
    w.kind = Kind::Wait;
    w.seconds = kSettleWait;
    w.what = "waiting for things to come to rest";
    s.running = State::Running{action, {w}};
    s.running->settling = true;
    s.settle_seconds += kSettleWait;
    return bt::Status::Running;
  }
  s.settle_seconds = 0;
  const detail::Situation here{
      s.arm->shoulder(s.d.get()),
      [&s](const Vec3& p) { return s.headroom(p); },
      [&s](const Pose& p) { return !s.arm->solutions(s.d.get(), p, s.arm_cmd).empty(); },
      [&s](const std::string& id) -> std::optional<detail::Across> {
        const int b = s.body(id);
        if (b < 0) return std::nullopt;
        return narrowest(s.m->geom_type[s.m->body_geomadr[b]], s.d->xmat + slot(9, b),
                         s.sizes.at(id));
      },
      s.arm->finger_range()[1],
      s.rules.config().lift_height,
      &s.scene.doors,
      &s.scene.openings,
      s.aim_of(action),
      s.rules.config().arm_reach - kNearSpare,
      detail::furniture_footprints(s.rules.observe(),
                                   s.rules.config().base_clearance + kArmOverhang),
      kArmOverhang,
      detail::furniture_footprints(s.rules.observe(), 0),
      s.mobile ? std::function<Vec3(const std::string&)>(
                     [&s](const std::string& target) { return s.rules.stand_off_point(target); })
               : nullptr,
      s.held >= 0 && std::abs(s.held_axes[2].z) < 0.5,
      s.arm->grip(s.d.get())};
  auto plan = detail::plan_motion(s.rules.observe(), after->observe(), here, s.c);
  if (auto* no = std::get_if<std::string>(&plan))
    return failure_ = action.text() + ": " + *no, bt::Status::Failure;
  s.rules.record_started(action.name);
  s.running = State::Running{action, std::get<Motion>(std::move(plan))};
  for (const Segment& seg : s.running->motion)  // what it sets down must stay in the hand
    if (seg.kind == Kind::Release && s.held >= 0 && s.body(seg.body) == s.held)
      s.running->expect_held = seg.body;
  const map::SemanticMap end = after->observe();
  const Vec3 from = s.rules.observe().robot.position;
  if (end.robot.at && std::hypot(end.robot.position.x - from.x, end.robot.position.y - from.y) > 0)
    s.running->drive_to = *end.robot.at;
  if (std::any_of(s.running->motion.begin(), s.running->motion.end(),
                  [](const Segment& seg) { return seg.kind == Kind::Drive; }))
    s.running->base_before = s.base_cmd;
  return bt::Status::Running;
}

bt::Status MujocoWorld::resume(const Atom& action) {
  State& s = *s_;
  failure_.clear();
  auto fail = [&](std::string why) {
    s.running.reset();
    s.measure();
    failure_ = std::move(why);
    return bt::Status::Failure;
  };
  if (!s.running || s.running->action != action) return fail(action.text() + " is not running");
  State::Running& r = *s.running;
  if (!r.expect_held.empty() && s.held != s.body(r.expect_held))
    return fail(action.text() + ": " + r.expect_held + " is not in the gripper");
  if (!r.failure.empty()) return fail(action.text() + ": " + r.failure);
  if (r.settling && r.done()) return start(action);
  if (!r.committed) {  // until it grasps, lets go or turns a door, the rules may still say no
    std::string why;
    outcome(s.rules, action, why);
    if (!why.empty()) return fail(why);
  }
  if (r.done()) {
    if (!r.drive_to.empty()) s.at = r.drive_to;
    s.running.reset();
    s.measure();  // what it took up or set down too, now
    s.rules.record_finished(action.name);
    return bt::Status::Success;
  }
  if (r.elapsed > s.c.max_skill_seconds)
    return fail(action.text() + ": not done after " +
                std::to_string(static_cast<int>(s.c.max_skill_seconds)) + " s");
  return bt::Status::Running;
}

// The tree halts a skill whose effect holds before its motion ends (the object is held while
// the arm still lifts it): for the done: triggers that skill has finished.
void MujocoWorld::halt(const Atom& action) {
  State& s = *s_;
  if (!s.running || s.running->action != action) return;
  if (s.running->committed && s.running->failure.empty()) s.rules.record_finished(action.name);
  s.running.reset();
  s.settle_seconds = 0;  // the wait is bounded per skill: the next one waits afresh
  s.measure();
}

std::vector<world::WorldEvent> MujocoWorld::advance(std::uint64_t tick) {
  State& s = *s_;
  std::vector<world::WorldEvent> events = s.rules.advance(tick);
  for (const world::WorldEvent& e : events) s.enact(e);
  const double dt = s.c.timestep;
  const int steps = std::max(1, static_cast<int>(std::lround(s.c.tick_seconds / dt)));
  for (int i = 0; i < steps; ++i) {
    s.step_motion(dt);
    for (auto& [id, door] : s.doors)
      door.angle += std::clamp(door.target - door.angle, -s.c.door_speed * dt, s.c.door_speed * dt);
    s.write_commands();
    mj_step(s.m.get(), s.d.get());
    if (s.running && s.running->failure.empty() && !s.running->done()) {
      const Segment& seg = s.running->motion[s.running->at];
      if (seg.kind == Kind::Swing || seg.kind == Kind::Line || seg.kind == Kind::Retreat ||
          seg.kind == Kind::Drive)
        if (std::string hit = s.collision(); !hit.empty())
          s.running->failure = hit + " (" + seg.what + ")";
    }
  }
  s.measure();
  return events;
}

map::SemanticMap MujocoWorld::observe() const { return s_->rules.observe(); }

std::unique_ptr<world::World> MujocoWorld::model() const { return s_->rules.model(); }

std::vector<std::string> MujocoWorld::pending_disturbances() const {
  return s_->rules.pending_disturbances();
}

double MujocoWorld::time() const { return s_->d->time; }

FrameRenderer& MujocoWorld::State::renderer_of(int width, int height) {
  if (!renderer || renderer_size != std::array<int, 2>{width, height}) {
    renderer = std::make_unique<FrameRenderer>(m.get(), width, height);
    renderer_size = {width, height};
  }
  return *renderer;
}

Picture MujocoWorld::picture(int width, int height) const {
  State& s = *s_;
  Frame f = s.renderer_of(width, height).render(s.d.get(), s.arm_view());
  return {f.width, f.height, std::move(f.rgb), {}};
}

namespace {

// The model and renderer set up for a camera's frame, and put back as they were afterwards: the
// robot filters itself and what it holds out of its camera's view (as a real robot's self
// filter does); no shadows and an even light from the camera, so that a face seen edge-on or in
// the arm's shadow is darker, not a black thing of its own to the recognizer, which takes colour
// for identity; the camera's field of view.
class CameraSetup {
 public:
  CameraSetup(mjModel* m, FrameRenderer& r, int held, double fov_y_deg)
      : m_(m),
        r_(r),
        light_(m->vis.headlight),
        fovy_(m->vis.global.fovy),
        lights_(m->light_active, m->light_active + m->nlight) {
    if (held >= 0) held_ = {m->body_geomadr[held], m->body_geomnum[held]};
    groups_.assign(m->geom_group + held_.first, m->geom_group + held_.first + held_.second);
    std::fill(m->geom_group + held_.first, m->geom_group + held_.first + held_.second,
              detail::kRobotGroup);
    r.show_group(detail::kRobotGroup, false);
    r.cast_shadows(false);
    auto& h = m->vis.headlight;
    std::fill(h.ambient, h.ambient + 3, kCameraAmbient);
    std::fill(h.diffuse, h.diffuse + 3, 1 - kCameraAmbient);
    std::fill(h.specular, h.specular + 3, 0.0F);
    std::fill(m->light_active, m->light_active + m->nlight, 0);
    m->vis.global.fovy = static_cast<float>(fov_y_deg);
  }
  ~CameraSetup() {
    std::copy(groups_.begin(), groups_.end(), m_->geom_group + held_.first);
    r_.show_group(detail::kRobotGroup, true);
    r_.cast_shadows(true);
    m_->vis.headlight = light_;
    std::copy(lights_.begin(), lights_.end(), m_->light_active);
    m_->vis.global.fovy = fovy_;
  }
  CameraSetup(const CameraSetup&) = delete;
  CameraSetup& operator=(const CameraSetup&) = delete;

 private:
  mjModel* m_;
  FrameRenderer& r_;
  decltype(mjVisual::headlight) light_;
  float fovy_;
  std::vector<mjtByte> lights_;
  std::pair<int, int> held_{0, 0};  // first geom, count
  std::vector<int> groups_;
};

}  // namespace

Picture MujocoWorld::view(const Vec3& eye, const Vec3& look_at, double fov_y_deg, int width,
                          int height) const {
  State& s = *s_;
  const Vec3 d{look_at.x - eye.x, look_at.y - eye.y, look_at.z - eye.z};
  const double distance = std::max(1e-6, std::hypot(d.x, d.y, d.z));
  constexpr double kDegrees = 180 / std::numbers::pi;
  // MuJoCo's free camera stands `distance` back from its look-at point along its heading.
  const View v{{look_at.x, look_at.y, look_at.z},
               distance,
               std::atan2(d.y, d.x) * kDegrees,
               std::asin(std::clamp(d.z / distance, -1.0, 1.0)) * kDegrees};
  FrameRenderer& r = s.renderer_of(width, height);
  // What the map holds (a body the arm is still lifting is not held yet, as in the kinematic
  // world's camera).
  const std::vector<const map::Object*> held = s.rules.observe().held_objects();
  const CameraSetup setup(s.m.get(), r, held.empty() ? -1 : s.body(held.front()->id), fov_y_deg);
  Frame f = r.render(s.d.get(), v, true);
  return {f.width, f.height, std::move(f.rgb), std::move(f.depth_m)};
}

const std::string& MujocoWorld::model_xml() const { return s_->scene.xml; }

}  // namespace llmbt::physics
