#include "llmbt/perception/perceiving_world.hpp"

#include <chrono>
#include <limits>

#include "geometry.hpp"

namespace llmbt::perception {
namespace {

constexpr std::size_t kMostNotes = 64;  // between two ticks; a look notes a few at most

// The frames of one look at `world`, one per view, seeds counting up from `seed`; recognized
// against `places` (the robot and the locations).
struct Look {
  std::vector<PointCloud> clouds;
  std::vector<Recognition> frames;
};

Look look(const Camera& camera, const Recognizer& recognizer, const map::SemanticMap& world,
          const map::SemanticMap& places, std::uint64_t seed, const std::string& source,
          const FrameSource& frames = {}) {
  Look l;
  for (const CameraPose& view : camera.views_for(world)) {
    l.clouds.push_back(frames ? frames(world, view, seed++)
                              : camera.capture(world, view, seed++, source));
    l.frames.push_back(recognizer.recognize(l.clouds.back(), places));
  }
  return l;
}

}  // namespace

map::SemanticMap first_look(const Camera& camera, const Recognizer& recognizer,
                            const map::SemanticMap& scene, std::uint64_t seed) {
  // The places with the extents the simulator gives them (map::complete_extents), so that the
  // belief and the world it acts in agree from the start.
  map::SemanticMap places = scene;
  map::complete_extents(places, recognizer.extent_rules());
  Tracker tracker(places, recognizer.catalog());
  const Look l = look(camera, recognizer, places, places, seed, "the scene");
  tracker.update(l.frames, l.clouds);
  return tracker.belief();
}

PerceivingWorld::PerceivingWorld(world::World& world, const Camera& camera,
                                 const Recognizer& recognizer, map::SemanticMap prior,
                                 world::SimulatorConfig rules, LoopSettings settings)
    : world_(world),
      camera_(camera),
      recognizer_(recognizer),
      rules_(std::move(rules)),
      settings_(std::move(settings)),
      tracker_(std::move(prior), recognizer.catalog()) {
  rules_.make_spots = false;  // the belief takes the world's generated slots
  for (const map::Object& o : tracker_.belief().objects) world_id_[o.id] = o.id;
  feel_gripper();
  perceive();
}

PerceivingWorld::~PerceivingWorld() = default;

std::unique_ptr<world::World> PerceivingWorld::model() const {
  return belief_ ? belief_->model() : nullptr;
}

void PerceivingWorld::perceive() {
  const map::SemanticMap truth = world_.observe();
  tracker_.set_places(truth);
  const Look l = look(camera_, recognizer_, truth, tracker_.belief(),
                      settings_.seed + static_cast<std::uint64_t>(stats_.frames), "the world",
                      settings_.frames);
  for (const Recognition& frame : l.frames) {
    ++stats_.frames;
    stats_.recognition_ms.push_back(frame.times.total());
    stats_.last_objects = frame.objects.size();
  }
  tracker_.update(l.frames, l.clouds);
  note(tracker_.report());
  belief_ = std::make_unique<world::KinematicSimulator>(tracker_.belief(), rules_);
}

void PerceivingWorld::note(const TrackerReport& r) {
  auto add = [this](std::string kind, std::string text, const std::string& object) {
    if (notes_.size() < kMostNotes)
      notes_.push_back({std::move(kind), std::move(text), object, {}, false});
  };
  for (const std::string& id : r.missing)
    add("missing", id + " is not where the robot believed it", id);
  for (const std::string& id : r.found_again) {
    const map::Object* o = tracker_.belief().find_object(id);
    add("found_again", id + " seen again" + (o && o->on ? " on " + *o->on : ""), id);
  }
  for (const TrackerReport::Ambiguity& a : r.ambiguous) {
    std::string text = a.id + " could be ";
    for (std::size_t i = 0; i < a.candidates.size(); ++i)
      text += (i == 0 ? "" : i + 1 == a.candidates.size() ? " or " : ", ") + a.candidates[i];
    add("ambiguous", text + ": kept apart", a.id);
  }
}

// Which object the hand holds, from the gripper; the belief follows. Returns nothing: a change
// nobody asked for (a drop) is seen by comparing held_ before and after.
void PerceivingWorld::feel_gripper() {
  const map::SemanticMap truth = world_.observe();
  const std::vector<const map::Object*> held = truth.held_objects();
  held_ = held.empty() ? "" : held.front()->id;
  if (held_.empty()) {
    tracker_.set_held(std::nullopt);
    return;
  }
  // The believed object that stands for it: the one last reached for, else the nearest.
  std::string id;
  for (const auto& [believed, in_world] : world_id_)
    if (in_world == held_ && tracker_.belief().find_object(believed)) id = believed;
  if (id.empty()) {
    double best = std::numeric_limits<double>::infinity();
    for (const map::Object& o : tracker_.belief().objects) {
      const double d = detail::distance(o.position, held.front()->position);
      if (d < best) best = d, id = o.id;
    }
  }
  if (!id.empty()) {
    world_id_[id] = held_;
    tracker_.set_held(id, held.front()->position);
  }
}

std::string PerceivingWorld::world_id(const std::string& id) const {
  auto it = world_id_.find(id);
  return it == world_id_.end() ? id : it->second;
}

Atom PerceivingWorld::in_world(const Atom& atom) const {
  Atom out = atom;
  for (std::string& arg : out.args) arg = world_id(arg);
  return out;
}

// The action's objects are the world's objects where the belief puts them. A drive to an object
// the world has nowhere near there goes to where the belief has it (its support): the robot goes
// where it thinks the thing is, and looks.
Atom PerceivingWorld::reach(const Atom& action, const map::SemanticMap& truth) {
  Atom out = in_world(action);
  for (std::size_t i = 0; i < action.args.size(); ++i) {
    const map::Object* believed = tracker_.belief().find_object(action.args[i]);
    if (!believed) continue;
    const map::Object* nearest = nullptr;
    double best = settings_.match_distance;
    for (const map::Object& o : truth.objects) {
      if (o.holder.has_value() != believed->holder.has_value()) continue;
      const double d = detail::distance(o.position, believed->position);
      if (d <= best) best = d, nearest = &o;
    }
    if (nearest)
      out.args[i] = world_id_[action.args[i]] = nearest->id;
    else if (action.name == settings_.drive_skill && believed->on)
      out.args[i] = *believed->on;
  }
  return out;
}

bt::Status PerceivingWorld::after(bt::Status status) {
  feel_gripper();  // first: what the hand set down is let go before note_handled places it
  if (status == bt::Status::Success) note_handled();
  if (status != bt::Status::Running) {
    sent_.reset();
    tracker_.set_handling({});
    perceive();
  }
  return status;
}

// The objects a running skill (not a drive) names are the arm's to move until it ends: a frame
// that sees one lifted off its place, or not at all, is not news (the world reports the skill's
// effect when it ends).
void PerceivingWorld::handle(const Atom& action) {
  std::set<std::string> ids;
  if (action.name != settings_.drive_skill)
    for (const std::string& id : action.args)
      if (tracker_.belief().find_object(id)) ids.insert(id);
  tracker_.set_handling(std::move(ids));
}

bt::Status PerceivingWorld::start(const Atom& action) {
  failure_.clear();
  search_.reset();
  if (searching(action)) return start_search(action.args.front());
  const map::SemanticMap truth = world_.observe();
  sent_ = {action, reach(action, truth)};
  handled_from_.clear();
  for (const std::string& id : sent_->second.args)
    if (const map::Object* o = truth.find_object(id)) handled_from_[id] = o->position;
  handle(action);
  return after(world_.start(sent_->second));
}

bt::Status PerceivingWorld::resume(const Atom& action) {
  failure_.clear();
  if (searching(action)) return resume_search();
  return after(world_.resume(sent(action)));
}

// The objects the action named that its arm moved and let go (Place sets the held object down;
// a compound skill picks an obstacle and sets it down without the gripper being felt in
// between) are where the arm let go of them. Not a drive's target: what moved while the base
// drove to it, a person moved.
void PerceivingWorld::note_handled() {
  if (!sent_ || sent_->second.name == settings_.drive_skill) return;
  const map::SemanticMap truth = world_.observe();
  const auto& [asked, in_world] = *sent_;
  for (std::size_t i = 0; i < asked.args.size() && i < in_world.args.size(); ++i) {
    const map::Object* now = truth.find_object(in_world.args[i]);
    const auto before = handled_from_.find(in_world.args[i]);
    if (now && before != handled_from_.end() &&
        detail::distance(now->position, before->second) > settings_.match_distance)
      tracker_.set_down(asked.args[i], now->position, now->on);
  }
}

Atom PerceivingWorld::sent(const Atom& action) const {
  return sent_ && sent_->first == action ? sent_->second : in_world(action);
}

void PerceivingWorld::halt(const Atom& action) {
  if (searching(action)) {
    if (search_ && search_->step) world_.halt(*search_->step);
    search_.reset();
  } else {
    world_.halt(sent(action));
  }
  sent_.reset();
  tracker_.set_handling({});
  feel_gripper();
  perceive();
}

std::string PerceivingWorld::failure_reason() const {
  return failure_.empty() ? world_.failure_reason() : failure_;
}

bool PerceivingWorld::holds(const Atom& condition) const { return belief_->holds(condition); }

std::vector<world::WorldEvent> PerceivingWorld::advance(std::uint64_t tick) {
  std::vector<world::WorldEvent> events = world_.advance(tick);
  const std::string before = held_;
  feel_gripper();
  if (held_ != before ||
      tick >= last_frame_tick_ + static_cast<std::uint64_t>(settings_.every_ticks)) {
    last_frame_tick_ = tick;
    perceive();
  }
  events.insert(events.end(), notes_.begin(), notes_.end());
  notes_.clear();
  return events;
}

}  // namespace llmbt::perception
