// PerceivingWorld's Search skill: looking for an object the camera saw gone from its place.
#include <algorithm>
#include <cmath>

#include "llmbt/perception/perceiving_world.hpp"

namespace llmbt::perception {
namespace {

// Where to look for `lost`, in order: the furniture or container it was last seen on (the
// outermost such, where the camera looks at the whole of it), then every other piece of
// furniture and container, nearest its last place first (file order among equals).
std::vector<std::string> places_to_look(const map::SemanticMap& belief, const map::Object& lost) {
  std::vector<std::string> last_on;
  if (const map::Location* on = lost.on ? belief.find_location(*lost.on) : nullptr) {
    std::vector<const map::Location*> chain = map::ancestors(belief, *on);
    chain.insert(chain.begin(), on);
    for (const map::Location* l : chain)
      if (l->kind == map::LocationKind::Furniture || l->kind == map::LocationKind::Container)
        last_on = {l->id};
  }
  std::vector<std::pair<double, std::string>> others;
  for (const map::Location& l : belief.locations) {
    if (l.kind != map::LocationKind::Furniture && l.kind != map::LocationKind::Container) continue;
    if (!last_on.empty() && l.id == last_on.front()) continue;
    others.emplace_back(std::hypot(l.position.x - lost.position.x, l.position.y - lost.position.y),
                        l.id);
  }
  std::stable_sort(others.begin(), others.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [distance, id] : others) last_on.push_back(std::move(id));
  return last_on;
}

}  // namespace

bool PerceivingWorld::searching(const Atom& action) const {
  return action.name == settings_.search_skill && action.args.size() == 1;
}

bt::Status PerceivingWorld::start_search(const std::string& object) {
  const map::SemanticMap& belief = tracker_.belief();
  if (belief.find_object(object)) return bt::Status::Success;  // it is where the belief says
  const map::Object* lost = belief.find_missing(object);
  if (!lost) {
    failure_ = settings_.search_skill + "(" + object + "): " + object + " is not in the world";
    return bt::Status::Failure;
  }
  search_ = Search{object, places_to_look(belief, *lost), 0, {}, std::nullopt, false};
  return search_from(bt::Status::Success);
}

bt::Status PerceivingWorld::resume_search() {
  if (!search_ || !search_->step) {
    failure_ = settings_.search_skill + " is not running";
    return bt::Status::Failure;
  }
  const bt::Status status = world_.resume(*search_->step);
  feel_gripper();
  return search_from(status);
}

// The world's skill for the place being looked at has ended with `step` (a drive, whether or
// not it got there, or a door): open the place when it is a closed container (once, with a
// free hand), else look; when the object is not seen, drive to the next place. Each place
// takes at most a drive and a door, so this ends within twice the places.
bt::Status PerceivingWorld::search_from(bt::Status step) {
  Search& s = *search_;
  while (step != bt::Status::Running) {
    if (s.next > 0) {
      const std::string& place = s.places[s.next - 1];
      const map::Location* l = tracker_.belief().find_location(place);
      if (step == bt::Status::Success && !s.opened && l && l->open == false && held_.empty()) {
        s.opened = true;
        s.step = Atom{settings_.open_skill, {place, place}};
        step = world_.start(*s.step);
        feel_gripper();
        continue;
      }
      perceive();
      s.looked.push_back(place);
      if (tracker_.belief().find_object(s.object)) {
        search_.reset();
        return bt::Status::Success;
      }
    }
    if (s.next == s.places.size()) return not_found();
    s.opened = false;
    s.step = Atom{settings_.drive_skill, {s.places[s.next++]}};
    step = world_.start(*s.step);
    feel_gripper();
  }
  return step;
}

bt::Status PerceivingWorld::not_found() {
  const Search& s = *search_;
  std::string places;
  for (std::size_t i = 0; i < s.looked.size(); ++i)
    places += (i == 0 ? "" : i + 1 == s.looked.size() ? " and " : ", ") + s.looked[i];
  failure_ = settings_.search_skill + "(" + s.object + "): " + s.object +
             " not found after looking at " + (places.empty() ? "nothing" : places);
  search_.reset();
  return bt::Status::Failure;
}

}  // namespace llmbt::perception
