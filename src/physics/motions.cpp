#include "motions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace llmbt::physics::detail {

using map::Object;
using Kind = Segment::Kind;

namespace {

constexpr double kMoved = 1e-3;             // m: less than this is standing still
constexpr double kPalmClearance = 0.015;    // m: the grip site over the support, palm clear of it
constexpr double kFingerReach = 0.045;      // m: from the grip site back to the palm's face
constexpr double kSpare = 0.015;            // m: each finger opens this much wider than the object
constexpr double kPalmOverTop = 0.035;      // m: from above, the grip site this far under the top
constexpr double kTipsOverSupport = 0.025;  // m: and this far over the support at least
constexpr double kTopDownRoom = 0.35;       // m: room over a place for the gripper and wrist
constexpr double kNearestSideReach = 0.35;  // m: the wrist's room behind a level gripper
constexpr double kHeldDepth = 0.1;          // m: what the gripper may hold in front of it
constexpr double kOutside = 0.06;           // m: backing out of furniture, this far past its face
constexpr double kLiftClearance = 0.012;    // m: a lifted object stays this far under a board
constexpr double kWristClearance = 0.01;    // m: a level wrist stays this far over a support
constexpr double kWristBelow = 0.045;       // m: a level gripper's wrist reaches this far under it
constexpr double kWristBehind = 0.15;       // m: and is this far behind the grip site
constexpr double kWristFront = 0.09;        // m: the wrist's nearest part behind the grip site
constexpr double kPitch = 0.21;             // rad (12 degrees): a short object's side approach
constexpr double kSquareish = 0.01;         // m: sides this near in width are about as wide
constexpr double kNarrower = 0.005;         // m: an object's turned side this much narrower is used
constexpr double kTipsAhead = 0.03;         // m: the finger tips reach this far past the grip site
constexpr double kFingersUnderTop = 0.012;  // m: the grip site under a short object's top
// m: the base this far before what it reaches into furniture for: room for the forearm to
// come in level under the board above, not steeply down past its edge
constexpr double kLevelReach = 0.8;
// m: a base this much farther from what it reaches for than MoveTo would stop closes in first
constexpr double kCloseIn = 0.1;
// m: an object this far under the shoulder is taken with the base this far from it at least
constexpr double kLowUnderShoulder = 0.3, kLowReach = 0.65;
// m: a target this deep on a top from the side the base stands at is reached from a side this
// much nearer (a table's middle row, 0.1 nearer its end, is not: its neighbours stand between)
constexpr double kDeepOverTop = 0.35, kNearerSide = 0.15;

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double distance_xy(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y); }
Vec3 plus(const Vec3& a, const Vec3& d, double k) {
  return {a.x + d.x * k, a.y + d.y * k, a.z + d.z * k};
}

// The world axis (+-x or +-y) nearest the horizontal direction from the shoulder to `p`: an
// object's face the gripper comes at square on (the map's boxes are axis-aligned).
Vec3 axis_toward(const Vec3& shoulder, const Vec3& p) {
  const double dx = p.x - shoulder.x, dy = p.y - shoulder.y;
  if (std::abs(dx) >= std::abs(dy)) return {dx >= 0 ? 1.0 : -1.0, 0, 0};
  return {0, dy >= 0 ? 1.0 : -1.0, 0};
}

// The furniture opening `p` is inside of, if any.
const Opening* opening_around(const Vec3& p, const Situation& s) {
  if (!s.openings) return nullptr;
  auto it = std::find_if(s.openings->begin(), s.openings->end(),
                         [&](const Opening& o) { return o.holds(p); });
  return it == s.openings->end() ? nullptr : &*it;
}

Segment segment(Kind k, std::string what) {
  Segment s;
  s.kind = k;
  s.what = std::move(what);
  return s;
}

Segment to_pose(Kind k, const Pose& p, const std::string& touch, std::string what) {
  Segment s = segment(k, std::move(what));
  s.pose = p;
  s.body = touch;
  return s;
}

Segment carry(Kind k, const Vec3& bottom, double rise, const Pose& p, const std::string& body,
              std::string what) {
  Segment s = to_pose(k, p, body, std::move(what));
  s.carry_to = bottom;
  s.rise = rise;
  s.downward = p.axes[2].z < -0.5;
  return s;
}

Segment fingers(double opening, std::string what) {
  Segment s = segment(Kind::Fingers, std::move(what));
  s.opening = opening;
  return s;
}

Segment retreat(double distance, double rise, std::string what) {
  Segment s = segment(Kind::Retreat, std::move(what));
  s.distance = distance;
  s.rise = rise;
  return s;
}

// How far p is inside a piece of furniture's footprint, coming along d; 0: outside. And how
// far the gripper backs out along -d from p (with `ahead` of an object in front of it): at
// least the approach, and out of the furniture it reached into (a shelf, a fridge).
double depth_in(const Vec3& p, const Vec3& d, const Situation& s) {
  double depth = 0;
  for (const Footprint& f : s.bodies) {
    if (!f.over(p) || p.z <= f.z_lo || p.z >= f.z_hi) continue;
    depth = std::max(depth, d.x > 0   ? p.x - f.x_lo
                            : d.x < 0 ? f.x_hi - p.x
                            : d.y > 0 ? p.y - f.y_lo
                                      : f.y_hi - p.y);
  }
  return depth;
}

double way_out(const Vec3& p, const Vec3& d, double ahead, const Situation& s,
               const PhysicsConfig& c) {
  const double depth = depth_in(p, d, s);
  return std::max(c.approach, depth > 0 ? depth + ahead / 2 + kOutside : 0);
}

// How the gripper comes at an object or a place: from above when there is room over it (a
// table), else from the side: in through the front of the furniture it is in (a shelf), or
// along the world axis nearest the direction from the shoulder. Level, or pitched down by
// kPitch for an object so short, and so deep in furniture, that the wrist, which hangs lower
// than the fingers, would scrape its support.
struct Approach {
  Vec3 d;        // the gripper's z axis
  Vec3 fingers;  // the direction the fingers close along
  double width;  // the object's width along it
  bool from_above = false;
};

// From above, the fingers close across the narrower of the object's sides along the world's
// axes — sideways as the arm sees it when they are about as wide (what stands in front of an
// object or behind it is nearer than its neighbours in a row) — or across its narrowest side
// as it lies when that is narrower (a can dropped on its side at a slant).
Approach from_above(const Object& o, const Situation& s) {
  const bool square = std::abs(o.size->x - o.size->y) < kSquareish;
  const Vec3 toward = axis_toward(s.shoulder, o.position);
  const bool narrow_x = square ? toward.y != 0 : o.size->x <= o.size->y;
  Approach a{
      {0, 0, -1}, narrow_x ? Vec3{1, 0, 0} : Vec3{0, 1, 0}, std::min(o.size->x, o.size->y), true};
  const auto turned = s.across_of ? s.across_of(o.id) : std::nullopt;
  if (turned && turned->width < a.width - kNarrower) {
    a.fingers = turned->fingers;
    a.width = turned->width;
  }
  return a;
}

Approach approach_to(const Vec3& p, double top, const Object& o, const Situation& s,
                     bool side = false) {
  if (!side && s.headroom({p.x, p.y, top}) > kTopDownRoom) return from_above(o, s);
  const Opening* in = opening_around(p, s);
  const Vec3 h = in ? Vec3{-in->outward.x, -in->outward.y, 0} : axis_toward(s.shoulder, p);
  const bool wrist_inside = depth_in(p, h, s) > kWristBehind;
  const double pitch = o.size->z / 2 < kWristBelow && wrist_inside ? kPitch : 0;
  return {{h.x * std::cos(pitch), h.y * std::cos(pitch), -std::sin(pitch)},
          {-h.y, h.x, 0},
          h.x != 0 ? o.size->y : o.size->x};
}

// How far before `at` the gripper comes from: the approach, or from outside the furniture `at`
// is deep in (the swing ends with the finger tips out of it, and the line goes in).
double approach_from(const Vec3& at, const Approach& a, const Situation& s,
                     const PhysicsConfig& c) {
  if (a.from_above) return c.approach;
  return std::max(c.approach, depth_in(at, a.d, s) + kTipsAhead);
}

Pose grip_pose(const Vec3& at, const Approach& a) {
  return {at, {cross(a.fingers, a.d), a.fingers, a.d}};
}

Vec3 bottom_of(const Object& o) {
  return {o.position.x, o.position.y, o.position.z - o.size->z / 2};
}

// How high an object standing at `bottom` can be lifted: the simulator's lift, less where a
// board above leaves less room (a shelf's top layer).
double lift_in(const Object& o, const Vec3& bottom, const Situation& s) {
  return std::clamp(s.headroom(bottom) - o.size->z - kLiftClearance, 0.0, s.lift);
}

// The object's depth along a horizontal approach.
double along(const Object& o, const Vec3& d) {
  return std::abs(d.x) > 1e-9 ? o.size->x : o.size->y;
}

std::string check_width(const Object& o, const Approach& a, const Situation& s) {
  const double w = a.width;
  if (w / 2 + 0.005 <= s.max_opening) return {};
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s is too wide for the gripper (%.3f m across, at most %.3f)",
                o.id.c_str(), w, 2 * (s.max_opening - 0.005));
  return buf;
}

// Where the grip site closes on the object: from above, low enough on it and with the palm
// over its top; from the side, low but with the palm over the support, and deep objects by
// their near end so that the palm stays clear of them.
Vec3 grasp_point(const Object& o, const Approach& a) {
  const double bottom = o.position.z - o.size->z / 2, top = o.position.z + o.size->z / 2;
  if (a.from_above)
    return {o.position.x, o.position.y,
            std::max({o.position.z, top - kPalmOverTop, bottom + kTipsOverSupport})};
  const double back = std::max(0.0, along(o, a.d) / 2 - kFingerReach);
  Vec3 at = plus(o.position, a.d, -back);
  // A short object (the gripper pitched) by its upper part: the wrist stays off the support.
  at.z = a.d.z < 0 ? top - kFingersUnderTop : std::max(o.position.z, bottom + kPalmClearance);
  return at;
}

// From above only where the arm reaches that high over the object (a tall object on a high
// bar, seen from the base's stand-off, is reached level).
bool from_above_reaches(const Approach& a, const Vec3& at, const Situation& s,
                        const PhysicsConfig& c) {
  return !a.from_above ||
         (s.reaches(grip_pose(at, a)) && s.reaches(grip_pose(plus(at, a.d, -c.approach), a)));
}

std::string take_up(const Object& o, const Situation& s, const PhysicsConfig& c, Motion& m) {
  Approach a = approach_to(o.position, o.position.z + o.size->z / 2, o, s);
  if (!from_above_reaches(a, grasp_point(o, a), s, c))
    a = approach_to(o.position, o.position.z + o.size->z / 2, o, s, true);
  if (auto why = check_width(o, a, s); !why.empty()) return why;
  const Vec3 at = grasp_point(o, a);
  const std::string what = "taking " + o.id;
  m.push_back(fingers(std::min(s.max_opening, a.width / 2 + kSpare), what));
  m.push_back(to_pose(Kind::Swing, grip_pose(plus(at, a.d, -approach_from(at, a, s, c)), a), o.id,
                      "reaching " + o.id));
  m.push_back(to_pose(Kind::Line, grip_pose(at, a), o.id, "reaching " + o.id));
  Segment g = segment(Kind::Grasp, "grasping " + o.id);
  g.body = o.id;
  m.push_back(g);
  m.push_back(retreat(0, lift_in(o, bottom_of(o), s), "lifting " + o.id));
  m.push_back(retreat(a.from_above ? 0 : way_out(at, a.d, along(o, a.d), s, c), 0, what));
  return {};
}

// `centre` is where the kinematic rules set the object down: the middle of its bottom goes to
// the support under it, however the gripper has turned it.
std::string set_down(const Object& o, const Vec3& centre, const Situation& s,
                     const PhysicsConfig& c, Motion& m) {
  const Vec3 bottom{centre.x, centre.y, centre.z - o.size->z / 2};
  // What was taken from the side is set down from the side, so that it stays upright, unless
  // the place is too near the shoulder for the wrist to be behind the gripper.
  const bool side =
      s.held_from_side && distance_xy(s.shoulder, centre) >= c.approach + kNearestSideReach;
  Approach a = approach_to(centre, bottom.z + o.size->z, o, s, side);
  const Vec3 above{bottom.x, bottom.y, bottom.z + o.size->z};  // about where the grip site goes
  if (!from_above_reaches(a, above, s, c))
    a = approach_to(centre, bottom.z + o.size->z, o, s, true);
  const Pose p = grip_pose(bottom, a);
  const std::string what = "setting " + o.id + " down";
  const double high = c.release_height + lift_in(o, bottom, s);
  const Vec3 before = a.from_above ? bottom : plus(bottom, a.d, -approach_from(bottom, a, s, c));
  m.push_back(carry(Kind::Swing, before, a.from_above ? high + c.approach : high, p, o.id, what));
  m.push_back(carry(Kind::Line, bottom, high, p, o.id, what));
  m.push_back(carry(Kind::Line, bottom, c.release_height, p, o.id, what));
  // A level gripper whose wrist comes over the support (a place near a desk's edge) lets go
  // where the wrist, hanging under it, stays clear: an object held low drops a little.
  const Vec3 in_support{bottom.x, bottom.y, bottom.z - kWristClearance};
  if (!a.from_above && std::abs(a.d.z) < 1e-9 && depth_in(in_support, a.d, s) > kWristFront)
    m.back().grip_over = kWristBelow + kWristClearance;
  Segment r = segment(Kind::Release, what);
  r.body = o.id;
  m.push_back(r);
  m.push_back(fingers(std::min(s.max_opening, std::max(o.size->x, o.size->y) / 2 + kSpare), what));
  m.push_back(retreat(a.from_above ? c.approach : way_out(bottom, a.d, 0, s, c), 0, what));
  return {};
}

// The arm upright over the shoulder, for driving: it stands out of the base least, and what
// does (the shoulder's offset) trails behind the base on the way `d` to the goal.
void tuck(const Vec3& d, Motion& m) {
  Segment s = segment(Kind::Swing, "folding the arm");
  s.joints = Joints{std::atan2(d.x, -d.y), 0, 0, 0, 0, 0};
  m.push_back(s);
}

// Where the base stops: where the rules say, or, for a target inside furniture (an object on a
// shelf's layer), square before the furniture's front at kLevelReach, so that the arm reaches
// in level through the opening, when the base can stand there.
// Outside every piece of furniture by the rules' clearance (the route keeps route_spare more).
bool free_to_stand(const Vec3& p, const Situation& s) {
  const double k = s.route_spare - 1e-6;
  return std::none_of(s.furniture.begin(), s.furniture.end(), [&](const Footprint& f) {
    return Footprint{f.x_lo + k, f.y_lo + k, f.x_hi - k, f.y_hi - k}.over(p);
  });
}

// A target deep on a piece of furniture's top (an object at the back of a high bar) is reached
// from the side of the furniture nearest to it, at the rules' gap from that side, when the base
// can stand there and that side is kNearerSide nearer: the arm then reaches in least far.
std::optional<Vec3> nearest_side(const Vec3& to, const Vec3& aim, const Situation& s) {
  for (const Footprint& f : s.bodies) {
    if (!f.over(aim) || aim.z < f.z_hi) continue;
    // Each side: the target's depth from it, its outward normal, the point on it before aim.
    const std::array<std::pair<double, Vec3>, 4> sides{{{aim.x - f.x_lo, {-1, 0, 0}},
                                                        {f.x_hi - aim.x, {1, 0, 0}},
                                                        {aim.y - f.y_lo, {0, -1, 0}},
                                                        {f.y_hi - aim.y, {0, 1, 0}}}};
    auto gap_of = [&](const std::pair<double, Vec3>& side) {  // how far out `to` stands of it
      return (to.x - aim.x) * side.second.x + (to.y - aim.y) * side.second.y - side.first;
    };
    const auto rules = std::max_element(sides.begin(), sides.end(),
                                        [&](auto& a, auto& b) { return gap_of(a) < gap_of(b); });
    const auto nearest = std::min_element(sides.begin(), sides.end(),
                                          [](auto& a, auto& b) { return a.first < b.first; });
    if (rules->first < kDeepOverTop || rules->first - nearest->first < kNearerSide) return {};
    const Vec3 p = plus(aim, nearest->second, nearest->first + gap_of(*rules));
    return free_to_stand(p, s) ? std::optional<Vec3>({p.x, p.y, to.z}) : std::nullopt;
  }
  return {};
}

Vec3 stand_at(const Vec3& to, const std::optional<Vec3>& aim, const Situation& s) {
  if (!aim) return to;
  const Opening* in = opening_around(*aim, s);
  if (!in) return nearest_side(to, *aim, s).value_or(to);
  const double reach = std::min(kLevelReach, s.most_stand_off);
  const Vec3 p{aim->x + in->outward.x * reach, aim->y + in->outward.y * reach, to.z};
  return free_to_stand(p, s) ? p : to;
}

// The base drives round the furniture, the arm folded.
void drive(const Vec3& from, const Vec3& rules_to, const std::optional<Vec3>& aim,
           const Situation& s, Motion& m) {
  const Vec3 to = stand_at(rules_to, aim, s);
  const std::vector<Vec3> legs = base_route(from, to, s.furniture, s.route_spare);
  const Vec3& last_from = legs.size() > 1 ? legs[legs.size() - 2] : from;
  const double length = std::max(1e-9, distance_xy(last_from, to));
  tuck({(to.x - last_from.x) / length, (to.y - last_from.y) / length, 0}, m);
  for (const Vec3& leg : legs) {
    Segment g = segment(Kind::Drive, "driving");
    g.base = leg;
    m.push_back(g);
  }
}

// A mobile base that stands farther from what the arm reaches for than MoveTo would stop (it
// came for something else near it, or the object fell farther off) first closes in on it, as
// far as MoveTo would, so that the arm reaches it as it does after a MoveTo.
// True when it drives.
bool close_in(const std::string& target, const Vec3& aim, const Vec3& base, const Situation& s,
              Motion& m) {
  if (!s.stand_off) return false;
  const Vec3 to = stand_at(s.stand_off(target), aim, s);
  if (distance_xy(base, to) <= kCloseIn) return false;
  drive(base, to, std::nullopt, s, m);
  return true;
}

// An object down by the floor is taken from above with the elbow far out in front of the
// shoulder, over the object, when the base stands near it: against whatever stands just behind
// it (a shelf's front). A base nearer than kLowReach to it first backs off to there.
void back_off(const Vec3& aim, const Vec3& base, const Situation& s, Motion& m) {
  const double d = distance_xy(base, aim);
  if (!s.stand_off || aim.z > s.shoulder.z - kLowUnderShoulder || d >= kLowReach - kCloseIn ||
      d < 1e-6)
    return;
  const Vec3 to = plus(aim, {(base.x - aim.x) / d, (base.y - aim.y) / d, 0}, kLowReach);
  if (free_to_stand(to, s)) drive(base, {to.x, to.y, base.z}, std::nullopt, s, m);
}

std::string open_door(const std::string& container, const Situation& s, const PhysicsConfig& c,
                      Motion& m) {
  auto door = std::find_if(s.doors->begin(), s.doors->end(),
                           [&](const Door& d) { return d.container == container; });
  if (door == s.doors->end()) return container + " has no door to open";
  const Vec3 d{-door->outward.x, -door->outward.y, 0};
  const std::string what = "opening " + container;
  m.push_back(fingers(0, what));
  m.push_back(
      to_pose(Kind::Swing, horizontal_grip(plus(door->handle, d, -c.approach), d), "", what));
  m.push_back(to_pose(Kind::Line, horizontal_grip(plus(door->handle, d, -0.005), d),
                      "door:" + container, "pressing the handle of " + container));
  m.push_back(retreat(c.approach, 0, what));
  Segment turn = segment(Kind::Door, what);
  turn.body = container;
  turn.angle = door->open_sign * c.door_open_angle;
  m.push_back(turn);
  return {};
}

std::string objects(const map::SemanticMap& before, const map::SemanticMap& after,
                    const Situation& s, const PhysicsConfig& c, Motion& m) {
  for (const Object& now : after.objects) {
    const Object* was = before.find_object(now.id);
    if (!was) continue;
    const bool moved = std::hypot(distance_xy(now.position, was->position),
                                  now.position.z - was->position.z) > kMoved;
    std::string why;
    if (now.holder && !was->holder) {
      if (!close_in(was->id, was->position, before.robot.position, s, m))
        back_off(was->position, before.robot.position, s, m);
      why = take_up(*was, s, c, m);
    } else if (!now.holder && was->holder) {
      if (now.on) close_in(*now.on, now.position, before.robot.position, s, m);
      why = set_down(*was, now.position, s, c, m);
    } else if (!now.holder && moved) {
      close_in(was->id, was->position, before.robot.position, s, m);
      why = take_up(*was, s, c, m);
      if (why.empty()) why = set_down(*was, now.position, s, c, m);
    }
    if (!why.empty()) return why;
  }
  return {};
}

}  // namespace

std::variant<Motion, std::string> plan_motion(const map::SemanticMap& before,
                                              const map::SemanticMap& after, const Situation& s,
                                              const PhysicsConfig& c) {
  Motion m;
  // A skill halted half way (the object held while the arm still lifted it) can leave the
  // gripper in a shelf: first back out of it.
  const Vec3 z = s.grip.axes[2];
  if (std::abs(z.z) < 0.5) {
    const Vec3 d = std::abs(z.x) >= std::abs(z.y) ? Vec3{z.x >= 0 ? 1.0 : -1.0, 0, 0}
                                                  : Vec3{0, z.y >= 0 ? 1.0 : -1.0, 0};
    if (const double depth = depth_in(s.grip.position, d, s); depth > 0)
      m.push_back(retreat(depth + kHeldDepth / 2 + kOutside, 0, "backing out"));
  }
  if (distance_xy(before.robot.position, after.robot.position) > kMoved)
    drive(before.robot.position, after.robot.position, s.aim, s, m);
  if (auto why = objects(before, after, s, c, m); !why.empty()) return why;
  for (const map::Location& l : after.locations) {
    const map::Location* was = before.find_location(l.id);
    if (was && l.open.value_or(true) && !was->open.value_or(true))
      if (auto why = open_door(l.id, s, c, m); !why.empty()) return why;
  }
  if (m.empty()) {  // a skill that changes nothing (looking): a moment passes
    Segment w = segment(Kind::Wait, "looking");
    w.seconds = 0.5;
    m.push_back(w);
  }
  return m;
}

}  // namespace llmbt::physics::detail
