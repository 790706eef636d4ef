#include "llmbt/perception/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "geometry.hpp"

namespace llmbt::perception {

namespace {

constexpr double kStill = 0.05;    // an object that did not move is seen this near its place
constexpr double kSliver = 0.005;  // a detection this narrow across is an edge seen past something

// Too narrow to say which object it is, or that another is not there: the edge of a bottle seen
// past a fridge's panel or a box in front of it. The tracker leaves such detections out.
bool sliver(const Detection& d) { return std::min(d.size.x, d.size.y) < kSliver; }

// How much two intervals, each given by its centre and length, share.
double shared(double ca, double la, double cb, double lb) {
  return std::max(0.0, std::min(ca + la / 2, cb + lb / 2) - std::max(ca - la / 2, cb - lb / 2));
}

// The boxes of a believed object and a detection share more than a third of the smaller.
bool overlap(const map::Object& o, const Detection& d) {
  const map::Vec3 a = o.size.value_or(map::Vec3{}), b = d.size;
  const double v = shared(o.position.x, a.x, d.centre.x, b.x) *
                   shared(o.position.y, a.y, d.centre.y, b.y) *
                   shared(o.position.z, a.z, d.centre.z, b.z);
  return v > std::min(a.x * a.y * a.z, b.x * b.y * b.z) / 3;
}

constexpr double kSizeShare = 0.3;        // a missing object fits a detection this much larger
constexpr double kSizeSlack = 0.01;       // ... or smaller on a side, or this many metres
constexpr std::size_t kMostMissing = 64;  // missing objects kept aside, oldest forgotten first

// Height and the shorter side agree; the longer side may look shorter, never longer: seen from
// one side, a box's depth is a guess (the recognizer gives it the width it sees).
bool same_size(const std::optional<map::Vec3>& believed, const map::Vec3& seen) {
  if (!believed) return true;
  auto close = [](double a, double b) {
    return std::abs(a - b) <= std::max(kSizeShare * std::max(a, b), kSizeSlack);
  };
  const auto [short_believed, long_believed] = std::minmax(believed->x, believed->y);
  const auto [short_seen, long_seen] = std::minmax(seen.x, seen.y);
  return close(believed->z, seen.z) && close(short_believed, short_seen) &&
         (close(long_believed, long_seen) || long_seen < long_believed);
}

bool named(const std::string& name) { return !name.empty() && name != "unknown"; }

// o where d saw it. A rigid thing keeps its size: a view of part of it (half hidden) would
// shrink it. Standing on a location, it rests on its top, so a view of its lower part does not
// sink it into what is under it; unless its top was seen higher than that, when something
// under it lifts it (a lid on a bar of chocolate).
map::Object seen_at(map::Object o, const Detection& d, const map::SemanticMap& places) {
  o.position = d.centre;
  const map::Location* support = d.on ? nullptr : places.find_location(d.support);
  if (o.size && support)
    o.position.z = std::max(map::support_height(*support), d.centre.z + d.size.z / 2 - o.size->z) +
                   o.size->z / 2;
  if (!o.size) o.size = d.size;
  o.on = d.support;
  return o;
}

}  // namespace

Tracker::Tracker(map::SemanticMap prior, Catalog catalog, double gate)
    : belief_(std::move(prior)), catalog_(std::move(catalog)), gate_(gate) {}

// The camera looked past where o should be, in one of the frames: the returns around the line of
// sight to its centre lie well beyond it. No return there (out of view or range) says nothing.
bool Tracker::seen_through(const map::Object& o, const std::vector<PointCloud>& clouds) const {
  return std::any_of(clouds.begin(), clouds.end(),
                     [&](const PointCloud& c) { return seen_through(o, c); });
}

namespace {

// The support under o seen bare: returns at the height of o's bottom, inside its footprint
// (shrunk, for the noise at its edges). Were o there, it would hide that part of the support
// from every camera above it (from below, the underside of the board it stands on would pass
// for it). This sees a place empty where nothing stands behind it to return a ray (the far edge
// of a counter, with the room beyond out of range).
bool bare_footprint(const map::Object& o, const PointCloud& cloud) {
  constexpr double kShrink = 0.6, kBand = 0.008;
  constexpr int kEnough = 5;
  const map::Vec3 size = o.size.value_or(map::Vec3{0.02, 0.02, 0.02});
  const double bottom = o.position.z - size.z / 2;
  if (cloud.origin.z < bottom + size.z) return false;
  int bare = 0;
  for (const Point& p : cloud.points)
    if (p.valid() && std::abs(p.x - o.position.x) < size.x / 2 * kShrink &&
        std::abs(p.y - o.position.y) < size.y / 2 * kShrink && std::abs(p.z - bottom) < kBand &&
        ++bare >= kEnough)
      return true;
  return false;
}

// b's box reaches down into o's (b's bottom under o's top) over most of o or b's footprint:
// b stands on o, which the camera saw only in part (a flat bar of chocolate under a box: the
// box's sides hide it, and its points reach down to the table). Raised to stand on o's top, b is
// on top of o in the belief as it is in the world.
void stand_on_what_is_under(map::SemanticMap& m) {
  constexpr double kLeastShared = 1.0 / 3, kLeastHeight = 0.01, kEps = 1e-3;
  auto box = [](const map::Object& o) { return o.size.value_or(map::Vec3{}); };
  for (map::Object& b : m.objects) {
    for (const map::Object& o : m.objects) {
      if (&b == &o || b.holder || o.holder) continue;
      const map::Vec3 sb = box(b), so = box(o);
      const double b_bottom = b.position.z - sb.z / 2, b_top = b.position.z + sb.z / 2;
      const double o_bottom = o.position.z - so.z / 2, o_top = o.position.z + so.z / 2;
      // o is flat beside b and of another color (what has b's color is b seen twice).
      const bool under = b.color != o.color && o_top - o_bottom <= (b_top - b_bottom) / 2 &&
                         b_top > o_top + kLeastHeight && b_bottom < o_top - kEps &&
                         b_bottom > o_bottom - kEps;
      if (!under) continue;
      const double area = shared(b.position.x, sb.x, o.position.x, so.x) *
                          shared(b.position.y, sb.y, o.position.y, so.y);
      if (area < kLeastShared * std::min(sb.x * sb.y, so.x * so.y)) continue;
      b.size = map::Vec3{sb.x, sb.y, b_top - o_top};
      b.position.z = (o_top + b_top) / 2;
    }
  }
}

}  // namespace

bool Tracker::seen_through(const map::Object& o, const PointCloud& cloud) const {
  if (bare_footprint(o, cloud)) return true;
  const map::Vec3 to = detail::sub(o.position, cloud.origin);
  const double range = detail::norm(to);
  if (range < 1e-6) return false;
  const map::Vec3 dir = detail::scale(to, 1 / range);
  const double half = o.size ? std::min({o.size->x, o.size->y, o.size->z}) / 2 : 0.01;
  const double cos_cone = std::cos(std::atan2(std::max(half / 2, 0.004), range));
  int nearer = 0, beyond = 0;
  for (const Point& p : cloud.points) {
    if (!p.valid()) continue;
    const map::Vec3 v = detail::sub({p.x, p.y, p.z}, cloud.origin);
    const double r = detail::norm(v);
    if (r < 1e-6 || detail::dot(v, dir) / r < cos_cone) continue;
    // Were o there, every return in the cone would come from its near side.
    (r > range + 0.01 ? beyond : nearer) += 1;
  }
  return beyond > 0 && beyond > 3 * nearer;
}

void Tracker::update(const Recognition& seen, const PointCloud& cloud) {
  update(std::vector<Recognition>{seen}, std::vector<PointCloud>{cloud});
}

namespace {

// The detections of every frame of a look, once each: a detection of the color of one kept
// from an earlier frame, standing where it stands, is that one seen again.
Recognition merged(const std::vector<Recognition>& frames) {
  Recognition all;
  for (const Recognition& frame : frames) {
    const std::size_t first_new = all.objects.size();
    std::vector<std::optional<std::size_t>> index;  // frame's detection -> its place in `all`
    for (const Detection& d : frame.objects) {
      if (sliver(d)) {
        index.emplace_back();
        continue;
      }
      const auto same =
          std::find_if(all.objects.begin(), all.objects.end(), [&](const Detection& k) {
            return k.color == d.color && detail::distance(k.centre, d.centre) <= kStill;
          });
      index.push_back(static_cast<std::size_t>(same - all.objects.begin()));
      if (same == all.objects.end()) all.objects.push_back(d);
    }
    for (std::size_t i = first_new; i < all.objects.size(); ++i)  // what a new one stands on
      if (all.objects[i].on) all.objects[i].on = index[*all.objects[i].on];
  }
  return all;
}

}  // namespace

// Which believed object each detection is. First the objects that stayed put (by color alone:
// a half-hidden object may fit another shape for a frame); then the one the hand let go (near
// where the hand was, or where it fell), wherever it is, or of its color alone near the hand;
// then objects that moved a little; then the objects whose place was seen empty (moved away),
// wherever they are; last a named object out of view, seen elsewhere.
Tracker::Matches Tracker::match(const Recognition& seen,
                                const std::vector<PointCloud>& clouds) const {
  Matches m{std::vector<std::optional<std::size_t>>(seen.objects.size()),
            std::vector<bool>(belief_.objects.size()), std::vector<bool>(belief_.objects.size())};
  std::vector<bool> seen_used(seen.objects.size());
  // Pairs within `gate`, closest first; `any_shape`: the shape class need not agree.
  auto pair_up = [&](const std::vector<std::size_t>& candidates, double gate, bool any_shape) {
    std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;  // distance, belief, seen
    for (std::size_t b : candidates) {
      const map::Object& o = belief_.objects[b];
      const std::optional<ShapeClass> shape = catalog_.shape_class(o.shape);
      for (std::size_t s = 0; s < seen.objects.size(); ++s) {
        const Detection& d = seen.objects[s];
        if (seen_used[s] || d.color != o.color || (!any_shape && shape && *shape != d.shape_class))
          continue;
        const double distance = detail::distance(o.position, d.centre);
        if (distance <= gate) pairs.emplace_back(distance, b, s);
      }
    }
    std::sort(pairs.begin(), pairs.end());
    for (const auto& [distance, b, s] : pairs) {
      if (m.used[b] || seen_used[s]) continue;
      m.used[b] = seen_used[s] = true;
      m.of[s] = b;
    }
  };
  const double anywhere = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> settled, lost, gone;
  for (std::size_t b = 0; b < belief_.objects.size(); ++b)
    if (!belief_.objects[b].holder)
      (lost_.count(belief_.objects[b].id) ? lost : settled).push_back(b);
  pair_up(settled, kStill, true);
  pair_up(lost, anywhere, false);
  pair_up(lost, gate_, true);  // set down where the camera sees it from one side only (a fridge)
  pair_up(settled, gate_, false);
  for (std::size_t b : settled) {
    if (m.used[b]) continue;
    m.through[b] = seen_through(belief_.objects[b], clouds);
    if (m.through[b]) gone.push_back(b);
  }
  pair_up(gone, anywhere, false);
  std::vector<bool> unseen(belief_.objects.size());  // believed where the camera could not see
  for (std::size_t b : settled) unseen[b] = !m.used[b] && !m.through[b];
  for (std::size_t s = 0; s < seen.objects.size(); ++s) {
    if (seen_used[s]) continue;
    if (const auto b = moved_out_of_view(seen.objects, s, seen_used, unseen)) {
      m.used[*b] = seen_used[s] = true;
      unseen[*b] = false;
      m.of[s] = *b;
    }
  }
  return m;
}

void Tracker::update(const std::vector<Recognition>& frames,
                     const std::vector<PointCloud>& clouds) {
  report_ = {};
  const Recognition seen = merged(frames);
  const Matches m = match(seen, clouds);
  map::SemanticMap next = belief_;
  next.objects.clear();
  for (std::size_t i = 0; i < belief_.objects.size(); ++i) {
    const map::Object& o = belief_.objects[i];
    const bool handled = handling_.count(o.id) > 0;
    if (m.used[i] && !handled) continue;  // comes with its detection below
    // Held, in the arm's hands, or lost and still not seen: as believed. Otherwise kept unless
    // seen to be gone or standing where a seen object stands (two things cannot share a place).
    const bool crowded = std::any_of(seen.objects.begin(), seen.objects.end(),
                                     [&](const Detection& d) { return overlap(o, d); });
    if (handled || o.holder || lost_.count(o.id) || (!m.through[i] && !crowded))
      next.objects.push_back(o);
    else
      set_missing(o);
  }
  std::vector<const Detection*> fresh;
  for (std::size_t s = 0; s < seen.objects.size(); ++s) {
    const Detection& d = seen.objects[s];
    if (!m.of[s]) {
      fresh.push_back(&d);
      continue;
    }
    const map::Object& o = belief_.objects[*m.of[s]];
    if (handling_.count(o.id)) continue;  // kept as believed above
    lost_.erase(o.id);
    const std::optional<map::Object> back = taken_back(o, d, seen.objects);
    next.objects.push_back(seen_at(back ? *back : o, d, belief_));
  }
  for (const Detection* d : fresh) next.objects.push_back(identified(*d, fresh, next));
  next.missing = std::move(belief_.missing);  // identified() and set_missing() changed them
  stand_on_what_is_under(next);
  belief_ = std::move(next);
}

// `made`, an id of the tracker's own, was matched to d; when d fits exactly one missing object
// that is not (one the scene or an earlier id named), and no other detection fits that one, d is
// that object: the fresh id came from an earlier look that saw it in part (a bottle set in a
// fridge, seen over the door's edge), and the tree speaks of the older one.
std::optional<map::Object> Tracker::taken_back(const map::Object& made, const Detection& d,
                                               const std::vector<Detection>& seen) {
  if (!made_.count(made.id)) return std::nullopt;
  const auto one = missing_one(d, true);
  if (one == belief_.missing.end()) return std::nullopt;
  const auto fits_one = [&](const Detection& e) { return fits(*one, e); };
  if (std::count_if(seen.begin(), seen.end(), fits_one) != 1) return std::nullopt;
  map::Object o = *one;
  belief_.missing.erase(one);
  report_.found_again.push_back(o.id);
  return o;
}

// A named detection that no believed object matched, where the one believed object of its name
// that fits it stands out of view: that object, moved (a person took it to other furniture),
// not a second one. Not when a missing object fits the detection too, or another unmatched
// detection fits the object: then identified() decides, or it stays a new object.
std::optional<std::size_t> Tracker::moved_out_of_view(const std::vector<Detection>& seen,
                                                      std::size_t s,
                                                      const std::vector<bool>& seen_used,
                                                      const std::vector<bool>& unseen) const {
  const Detection& d = seen[s];
  if (!named(d.name)) return std::nullopt;
  std::optional<std::size_t> only;
  for (std::size_t b = 0; b < belief_.objects.size(); ++b) {
    const map::Object& o = belief_.objects[b];
    if (!unseen[b] || !named(o.name) || !fits(o, d)) continue;
    if (only) return std::nullopt;
    only = b;
  }
  auto fits_d = [&](const map::Object& m) { return fits(m, d); };
  if (!only || std::any_of(belief_.missing.begin(), belief_.missing.end(), fits_d))
    return std::nullopt;
  for (std::size_t e = 0; e < seen.size(); ++e)
    if (e != s && !seen_used[e] && fits(belief_.objects[*only], seen[e])) return std::nullopt;
  return only;
}

bool Tracker::fits(const map::Object& o, const Detection& d) const {
  const std::optional<ShapeClass> shape = catalog_.shape_class(o.shape);
  // An unnamed detection's shape class is the recognizer's least sure guess (a carton seen
  // edge-on reads as a cylinder): color, size and being the only one that fits decide then.
  return o.color == d.color && (!shape || *shape == d.shape_class || !named(d.name)) &&
         same_size(o.size, d.size) && (!named(o.name) || !named(d.name) || o.name == d.name);
}

// A detection no believed object matched: the missing object it is, when exactly one fits it
// and it fits no other such detection; else a new object, past every id in use now, a moment
// ago or missing.
map::Object Tracker::identified(const Detection& d, const std::vector<const Detection*>& fresh,
                                const map::SemanticMap& next) {
  const auto one = missing_one(d, false);
  auto fits_one = [&](const Detection* e) { return fits(*one, *e); };
  if (one != belief_.missing.end() && std::count_if(fresh.begin(), fresh.end(), fits_one) == 1) {
    map::Object o = seen_at(*one, d, belief_);
    belief_.missing.erase(one);
    report_.found_again.push_back(o.id);
    return o;
  }
  map::SemanticMap every = next;
  every.objects.insert(every.objects.end(), belief_.objects.begin(), belief_.objects.end());
  every.objects.insert(every.objects.end(), belief_.missing.begin(), belief_.missing.end());
  map::Object o = to_object(d, fresh_id(every, d));
  made_.insert(o.id);
  std::vector<std::string> could_be;
  for (const map::Object& m : belief_.missing)
    if (fits(m, d)) could_be.push_back(m.id);
  if (!could_be.empty()) report_.ambiguous.push_back({o.id, could_be});
  return o;
}

// The missing object d is: the one that fits it, or of several that fit, the one id not of the
// tracker's own making, if only one is (the others were given to this thing, or to parts of
// it, by earlier looks). `older_only`: only such ids count. end() when there is not one.
std::vector<map::Object>::iterator Tracker::missing_one(const Detection& d, bool older_only) {
  const auto none = belief_.missing.end();
  auto one = none, older = none;
  int fitting = 0, olders = 0;
  for (auto it = belief_.missing.begin(); it != belief_.missing.end(); ++it) {
    if (!fits(*it, d)) continue;
    ++fitting;
    one = it;
    if (!made_.count(it->id)) {
      ++olders;
      older = it;
    }
  }
  if (olders == 1) return older;
  return !older_only && fitting == 1 ? one : none;
}

void Tracker::set_missing(const map::Object& o) {
  std::erase_if(belief_.missing, [&](const map::Object& m) { return m.id == o.id; });
  belief_.missing.push_back(o);
  if (belief_.missing.size() > kMostMissing) belief_.missing.erase(belief_.missing.begin());
  report_.missing.push_back(o.id);
}

void Tracker::set_held(const std::optional<std::string>& id, const map::Vec3& position) {
  for (map::Object& o : belief_.objects) {
    const bool held = id && o.id == *id;
    if (held) {
      o.holder = belief_.robot.id;
      o.on.reset();
      o.position = position;
      lost_.erase(o.id);
    } else if (o.holder) {
      o.holder.reset();  // let go: where it came to rest is for the camera to tell
      lost_.insert(o.id);
    }
  }
}

}  // namespace llmbt::perception

namespace llmbt::perception {

void Tracker::set_down(const std::string& id, const map::Vec3& position,
                       const std::optional<std::string>& on) {
  map::Object* o = belief_.find_object(id);
  if (!o || o->holder) return;
  o->position = position;
  o->on = on;
  lost_.erase(id);
}

void Tracker::set_places(const map::SemanticMap& world) {
  belief_.robot = world.robot;
  belief_.locations = world.locations;
}

}  // namespace llmbt::perception
