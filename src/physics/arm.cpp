#include "arm.hpp"
#include "mj_index.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "llmbt/error.hpp"
#include "path_search.hpp"

namespace llmbt::physics::detail {

namespace {

constexpr double kPositionTolerance = 1e-3;  // m
constexpr double kAngleTolerance = 1e-2;     // rad
constexpr int kIterations = 200;
constexpr double kDamping = 0.05;    // of the damped least squares
constexpr double kMaxStep = 0.25;    // rad per iteration and joint
constexpr double kLineStep = 0.01;   // m between the points of a straight line
constexpr double kSwingStep = 0.05;  // rad between the points of a joint-space move
constexpr int kRobotType = 2;        // the contype of the robot's geoms (data/robots/ur_arm.xml)
// m: a planned pose keeps this far from everything (the robot's geoms have a contact margin of
// 2 cm, data/robots/ur_arm.xml); negative: a distance, not a depth.
constexpr double kClearance = -0.01;
constexpr double kTouching = 0.001;    // m: a straight line in may end touching, not sunk in
constexpr std::size_t kMostGoals = 6;  // arm poses searched a way to, for one swing
constexpr std::uint64_t kSearchSeed = 0x5eed;

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double norm(const Vec3& a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

// The rotation that takes `p`'s axes to `q`'s, as an axis times angle (small angles: exact
// enough for the error of an iteration).
Vec3 rotation_error(const Pose& now, const Pose& target) {
  Vec3 e{0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    const Vec3 c = cross(now.axes[i], target.axes[i]);
    e = {e.x + c.x / 2, e.y + c.y / 2, e.z + c.z / 2};
  }
  return e;
}

std::array<double, 4> quat_of(const Pose& p) {
  const double mat[9] = {p.axes[0].x, p.axes[1].x, p.axes[2].x, p.axes[0].y, p.axes[1].y,
                         p.axes[2].y, p.axes[0].z, p.axes[1].z, p.axes[2].z};
  std::array<double, 4> q{};
  mju_mat2Quat(q.data(), mat);
  return q;
}

Pose pose_of(const Vec3& at, const std::array<double, 4>& quat) {
  double mat[9];
  mju_quat2Mat(mat, quat.data());
  return {at, {{{mat[0], mat[3], mat[6]}, {mat[1], mat[4], mat[7]}, {mat[2], mat[5], mat[8]}}}};
}

int named(const mjModel* m, int type, const char* name, const std::string& file) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw InputError(file, 0, std::string("the robot model has no '") + name + "'");
  return id;
}

// Nominal seconds of one step of a path: the slowest of the tool and the joints.
double step_time(const Joints& a, const Joints& b, double length, const PhysicsConfig& c) {
  double t = length / c.tool_speed;
  for (std::size_t j = 0; j < a.size(); ++j) t = std::max(t, std::abs(b[j] - a[j]) / c.joint_speed);
  return std::max(t, 1e-4);
}

}  // namespace

Pose horizontal_grip(const Vec3& at, const Vec3& d) {
  const Vec3 z{d.x, d.y, 0};
  const Vec3 y = cross({0, 0, 1}, z);
  return {at, {cross(y, z), y, z}};
}

// --- Trajectory ---------------------------------------------------------------------------------

Trajectory::Trajectory(std::vector<Joints> points, const PhysicsConfig& c,
                       const std::vector<double>& lengths)
    : points_(std::move(points)), ramp_(c.ramp_seconds) {
  times_.push_back(0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    times_.push_back(times_.back() + step_time(points_[i - 1], points_[i],
                                               i - 1 < lengths.size() ? lengths[i - 1] : 0, c));
  ramp_ = std::min(ramp_, times_.back());
}

double ramped(double t, double total, double ramp) {
  ramp = std::min(ramp, total);
  if (ramp <= 0 || t >= total + ramp) return total;
  if (t < ramp) return t * t / (2 * ramp);
  if (t <= total) return t - ramp / 2;
  const double late = t - total;
  return total - ramp / 2 + late - late * late / (2 * ramp);
}

double Trajectory::seconds() const { return times_.back() + ramp_; }

Joints Trajectory::at(double t) const {
  const double s = ramped(t, times_.back(), ramp_);
  auto hi = std::upper_bound(times_.begin(), times_.end(), s);
  if (hi == times_.end()) return points_.back();
  const std::size_t i = static_cast<std::size_t>(hi - times_.begin());
  const double k = (s - times_[i - 1]) / (times_[i] - times_[i - 1]);
  Joints q{};
  for (std::size_t j = 0; j < q.size(); ++j)
    q[j] = points_[i - 1][j] + k * (points_[i][j] - points_[i - 1][j]);
  return q;
}

// --- Arm ----------------------------------------------------------------------------------------

Arm::Arm(const mjModel* m, const std::string& arm_file) : m_(m), scratch_(mj_makeData(m)) {
  const int mount = named(m, mjOBJ_BODY, "arm_mount", arm_file);
  int k = 0;
  for (int j = 0; j < m->njnt && k < 6; ++j) {
    int b = m->jnt_bodyid[j];
    while (b > 0 && b != mount) b = m->body_parentid[b];
    if (b == mount && m->jnt_type[j] == mjJNT_HINGE) {
      qpos_[k] = m->jnt_qposadr[j];
      dof_[k++] = m->jnt_dofadr[j];
    }
  }
  if (k < 6) throw InputError(arm_file, 0, "the arm has fewer than six hinge joints");
  const char* fingers[2] = {"finger_left", "finger_right"};
  for (int i = 0; i < 2; ++i) {
    finger_joint_ = named(m, mjOBJ_JOINT, fingers[i], arm_file);
    finger_qpos_[i] = m->jnt_qposadr[finger_joint_];
    finger_dof_[i] = m->jnt_dofadr[finger_joint_];
    finger_geom_[i] = named(m, mjOBJ_GEOM, fingers[i], arm_file);
  }
  site_ = named(m, mjOBJ_SITE, "grip", arm_file);
  gripper_ = named(m, mjOBJ_BODY, "gripper", arm_file);
  shoulder_body_ = m->jnt_bodyid[m->dof_jntid[dof_[0]]];
  for (int g = 0; g < m->ngeom; ++g) {  // the geoms the arm's joints move
    int b = m->geom_bodyid[g];
    while (b > 0 && b != shoulder_body_) b = m->body_parentid[b];
    if (b == shoulder_body_) moving_.insert(g);
  }
}

Arm::~Arm() { mj_deleteData(scratch_); }

Joints Arm::joints(const mjData* d) const {
  Joints q{};
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = d->qpos[qpos_[j]];
  return q;
}

void Arm::set(mjData* d, const Joints& q) const {
  for (std::size_t j = 0; j < q.size(); ++j) {
    d->qpos[qpos_[j]] = q[j];
    d->qvel[dof_[j]] = 0;
  }
}

void Arm::set_fingers(mjData* d, const std::array<double, 2>& opening) const {
  for (std::size_t i = 0; i < opening.size(); ++i) {
    d->qpos[finger_qpos_[i]] = opening[i];
    d->qvel[finger_dof_[i]] = 0;
  }
}

std::array<double, 2> Arm::finger_range() const {
  return {m_->jnt_range[slot(2, finger_joint_)], m_->jnt_range[slot(2, finger_joint_) + 1]};
}

Pose Arm::grip(const mjData* d) const {
  const double* p = d->site_xpos + slot(3, site_);
  const double* r = d->site_xmat + slot(9, site_);
  return {{p[0], p[1], p[2]}, {{{r[0], r[3], r[6]}, {r[1], r[4], r[7]}, {r[2], r[5], r[8]}}}};
}

Vec3 Arm::shoulder(const mjData* d) const {
  const double* p = d->xpos + slot(3, shoulder_body_);
  return {p[0], p[1], p[2]};
}

Pose Arm::forward(const Joints& q) const {
  set(scratch_, q);
  mj_kinematics(m_, scratch_);
  return grip(scratch_);
}

// Damped least squares from q towards the target.
std::optional<Joints> Arm::descend(const Pose& target, Joints q) const {
  for (int it = 0; it < kIterations; ++it) {
    const Pose now = forward(q);
    const Vec3 ep = target.position - now.position;
    const Vec3 er = rotation_error(now, target);
    if (norm(ep) < kPositionTolerance && norm(er) < kAngleTolerance) return q;
    mj_comPos(m_, scratch_);
    const auto width = static_cast<std::size_t>(slot(3, m_->nv));
    std::vector<double> jacp(width), jacr(width);
    mj_jacSite(m_, scratch_, jacp.data(), jacr.data(), site_);
    Eigen::Matrix<double, 6, 6> J;
    for (int j = 0; j < 6; ++j)
      for (int r = 0; r < 3; ++r) {
        J(r, j) = jacp[r * m_->nv + dof_[j]];
        J(r + 3, j) = jacr[r * m_->nv + dof_[j]];
      }
    Eigen::Matrix<double, 6, 1> e;
    e << ep.x, ep.y, ep.z, er.x, er.y, er.z;
    const Eigen::Matrix<double, 6, 6> A =
        J * J.transpose() + kDamping * kDamping * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 6, 1> dq = J.transpose() * A.ldlt().solve(e);
    for (int j = 0; j < 6; ++j) {
      const int jnt = m_->dof_jntid[dof_[j]];
      q[j] += std::clamp(dq(j), -kMaxStep, kMaxStep);
      q[j] = std::clamp(q[j], m_->jnt_range[slot(2, jnt)], m_->jnt_range[slot(2, jnt) + 1]);
    }
  }
  return std::nullopt;
}

std::vector<Joints> Arm::solutions(const mjData* d, const Pose& target, const Joints& from) const {
  mju_copy(scratch_->qpos, d->qpos, m_->nq);
  // Tries: where the arm is, then elbow-up poses facing the target.
  const Vec3 s = shoulder(d);
  const double pan = std::atan2(target.position.y - s.y, target.position.x - s.x);
  std::vector<Joints> seeds{from};
  // Both shoulders: facing the target with the upper arm on one side, or turned away and
  // reaching back over with it on the other.
  for (double lift : {0.6, 1.0, 0.2, -0.4})
    for (double elbow : {1.2, 1.8, 0.6, 2.4}) {
      seeds.push_back({pan, lift, elbow, 0, 0, 0});
      seeds.push_back({pan + std::numbers::pi, -lift, -elbow, 0, 0, 0});
    }
  // The wrist turned over: its first joint on the other side of the gripper (beside a shelf's
  // side panel only one side has room).
  for (double elbow : {1.2, 1.8}) {
    seeds.push_back({pan, 0.6, elbow, 0, std::numbers::pi, 0});
    seeds.push_back({pan + std::numbers::pi, -0.6, -elbow, 0, std::numbers::pi, 0});
  }
  std::vector<Joints> found;
  for (const Joints& seed : seeds)
    if (auto q = descend(target, seed)) found.push_back(*q);
  auto distance = [&](const Joints& q) {
    double sum = 0;
    for (std::size_t j = 0; j < q.size(); ++j) sum += std::abs(q[j] - from[j]);
    return sum;
  };
  std::stable_sort(found.begin(), found.end(),
                   [&](const Joints& a, const Joints& b) { return distance(a) < distance(b); });
  return found;
}

bool free_body(const mjModel* m, int body) {
  return m->body_jntnum[body] > 0 && m->jnt_type[m->body_jntadr[body]] == mjJNT_FREE;
}

Touches touches(const mjModel* m, const mjData* d, double depth, int carried) {
  Touches out;
  auto robot = [&](int g) {
    return m->geom_contype[g] == kRobotType || (carried >= 0 && m->geom_bodyid[g] == carried);
  };
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& k = d->contact[i];
    const bool r1 = robot(k.geom1), r2 = robot(k.geom2);
    if (k.dist > -depth || r1 == r2) continue;
    out.insert(r1 ? std::pair{k.geom1, k.geom2} : std::pair{k.geom2, k.geom1});
  }
  return out;
}

std::optional<std::pair<int, int>> Arm::first_touch(const Joints& q, int except,
                                                    const Touches& already, double depth) const {
  place(q);
  // What the base and the arm's pedestal touch, no arm pose changes. What the gripper holds
  // may brush furniture (it slides along a board as it goes in), not knock other objects over.
  for (const auto& pair : touches(m_, scratch_, depth, carried_)) {
    const bool held = m_->geom_bodyid[pair.first] == carried_;
    if ((moving_.count(pair.first) || (held && free_body(m_, m_->geom_bodyid[pair.second]))) &&
        m_->geom_bodyid[pair.second] != except && !already.count(pair))
      return pair;
  }
  return std::nullopt;
}

void Arm::carry(const mjData* d, int body) {
  carried_ = body;
  if (body < 0) return;
  const double* pg = d->xpos + slot(3, gripper_);
  const double* qg = d->xquat + slot(4, gripper_);
  double inverse[4], offset[3];
  mju_negQuat(inverse, qg);
  mju_sub3(offset, d->xpos + slot(3, body), pg);
  mju_rotVecQuat(carried_pos_.data(), offset, inverse);
  mju_mulQuat(carried_quat_.data(), inverse, d->xquat + slot(4, body));
}

void Arm::place(const Joints& q) const {
  set(scratch_, q);
  if (carried_ >= 0) {
    mj_kinematics(m_, scratch_);
    const double* pg = scratch_->xpos + slot(3, gripper_);
    const double* qg = scratch_->xquat + slot(4, gripper_);
    double* at = scratch_->qpos + m_->jnt_qposadr[m_->body_jntadr[carried_]];
    mju_rotVecQuat(at, carried_pos_.data(), qg);
    mju_addTo3(at, pg);
    mju_mulQuat(at + 3, qg, carried_quat_.data());
  }
  mj_fwdPosition(m_, scratch_);
}

bool Arm::clear(const Joints& q, int except, const Touches& already, double depth) const {
  return !first_touch(q, except, already, depth);
}

std::string Arm::describe(const std::pair<int, int>& touch) const {
  const char* part = mj_id2name(m_, mjOBJ_GEOM, touch.first);
  const char* other = mj_id2name(m_, mjOBJ_GEOM, touch.second);
  const char* body = mj_id2name(m_, mjOBJ_BODY, m_->geom_bodyid[touch.second]);
  std::string what = other ? other : body ? body : "something";
  what = what.substr(0, what.find(':'));  // a board or panel: its furniture
  return std::string("the robot's ") + (part ? part : "arm") + " against " + what;
}

// Joint-space points from a to b, at most kSwingStep apart.
std::vector<Joints> Arm::between(const Joints& a, const Joints& b) {
  double widest = 0;
  for (std::size_t j = 0; j < a.size(); ++j) widest = std::max(widest, std::abs(b[j] - a[j]));
  const int steps = std::max(1, static_cast<int>(std::ceil(widest / kSwingStep)));
  std::vector<Joints> points;
  for (int i = 1; i <= steps; ++i) {
    Joints q{};
    for (std::size_t j = 0; j < q.size(); ++j)
      q[j] = a[j] + (static_cast<double>(i) / steps) * (b[j] - a[j]);
    points.push_back(q);
  }
  return points;
}

std::optional<Trajectory> Arm::swing(const mjData* d, const Joints& from, const Pose& to,
                                     const PhysicsConfig& c, int except,
                                     const std::optional<Pose>& then, std::string& why) const {
  const std::vector<Joints> goals = solutions(d, to, from);
  why = goals.empty() ? "no arm pose reaches" : "no arm pose has a straight line in for";
  std::size_t searches = 0;  // the costly part: each arm pose that passes the checks
  bool named = false;
  for (std::size_t i = 0; i < goals.size() && searches < kMostGoals; ++i) {
    if (then) {  // an arm pose from which the straight line on runs into nothing
      mju_copy(scratch_->qpos, d->qpos, m_->nq);
      auto on = line_points(goals[i], *then);
      if (!on) continue;
      std::optional<std::pair<int, int>> hit;
      for (const Joints& q : *on)
        if ((hit = first_touch(q, except, {}, kTouching))) break;
      if (hit) {
        if (!named)  // the nearest pose's reason stands for all of them
          why = "the straight line in runs into something (" + describe(*hit) +
                ") from every arm pose for";
        named = true;
        continue;
      }
    }
    why = "no way round what is in the way for";
    ++searches;
    if (auto t = swing_to(d, from, goals[i], c, except, kSearchSeed + i)) return t;
  }
  return std::nullopt;
}

std::optional<Trajectory> Arm::swing_to(const mjData* d, const Joints& from, const Joints& goal,
                                        const PhysicsConfig& c, int except,
                                        std::uint64_t seed) const {
  mju_copy(scratch_->qpos, d->qpos, m_->nq);
  // What the arm touches where it is now it may go on touching on its way out.
  place(from);
  const Touches already = touches(m_, scratch_, kClearance, carried_);
  const auto free_pose = [&](const Joints& q) { return clear(q, except, already, kClearance); };
  if (!free_pose(goal)) return std::nullopt;
  auto way = connect(from, goal, free_pose, seed);
  if (!way) return std::nullopt;
  std::vector<Joints> path{way->front()};
  for (std::size_t k = 1; k < way->size(); ++k) {
    auto part = between((*way)[k - 1], (*way)[k]);
    path.insert(path.end(), part.begin(), part.end());
  }
  return Trajectory(std::move(path), c, {});
}

std::optional<Trajectory> Arm::line(const mjData* d, const Joints& from, const Pose& to,
                                    const PhysicsConfig& c) const {
  mju_copy(scratch_->qpos, d->qpos, m_->nq);
  auto points = line_points(from, to);
  if (!points) return std::nullopt;
  const double length = norm(to.position - forward(from).position);
  const std::vector<double> lengths(points->size() - 1,
                                    length / static_cast<double>(points->size() - 1));
  return Trajectory(std::move(*points), c, lengths);
}

// The joint values along the straight line, kLineStep apart, in the scratch state.
std::optional<std::vector<Joints>> Arm::line_points(const Joints& from, const Pose& to) const {
  const Pose start = forward(from);
  const double length = norm(to.position - start.position);
  const auto qa = quat_of(start), qb = quat_of(to);
  double turn[3];
  mju_subQuat(turn, qb.data(), qa.data());
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kLineStep)));
  std::vector<Joints> points{from};
  for (int i = 1; i <= steps; ++i) {
    const double k = static_cast<double>(i) / steps;
    std::array<double, 4> q = qa;
    mju_quatIntegrate(q.data(), turn, k);
    const Vec3 p{start.position.x + k * (to.position.x - start.position.x),
                 start.position.y + k * (to.position.y - start.position.y),
                 start.position.z + k * (to.position.z - start.position.z)};
    auto next = descend(pose_of(p, q), points.back());
    if (!next) return std::nullopt;
    points.push_back(*next);
  }
  return points;
}

}  // namespace llmbt::physics::detail
