#pragma once
// A symbolic world for tests of the update algorithm: objects rest on slots or are held,
// obstacles can block objects, and every action takes `ticks` ticks and then applies its
// effect. It implements the predicates and actions of data/atl/fixed_manipulator.yaml.

#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "llmbt/world/world.hpp"

namespace llmbt::test {

class FactWorld : public world::World {
 public:
  std::vector<std::string> slots;
  std::map<std::string, std::string> on;                  // object -> slot ("" while held)
  std::string held;                                       // "" when the hand is empty
  std::map<std::string, std::set<std::string>> blockers;  // object -> what blocks it
  // slot -> the slots whose objects an object on it blocks (it stands in front of them)
  std::map<std::string, std::set<std::string>> shadows;
  int ticks = 2;
  std::vector<std::string> done;       // finished actions, in order
  std::set<std::string> fail_once;     // actions whose next start fails (then they work)
  std::set<std::string> out_of_reach;  // Near(x) holds for everything else
  // Called before every tick with the tick number: a test's disturbances.
  std::function<std::vector<world::WorldEvent>(std::uint64_t)> disturb;

  bool holds(const atl::Atom& c) const override {
    const auto& a = c.args;
    if (c.name == "On") return on.count(a[0]) && on.at(a[0]) == a[1];
    if (c.name == "Clear") {
      for (const auto& [o, s] : on)
        if (s == a[0]) return false;
      return true;
    }
    if (c.name == "Holding") return held == a[0];
    if (c.name == "HandEmpty") return held.empty();
    if (c.name == "Reachable") return on.count(a[0]) && blocking(a[0]).empty();
    if (c.name == "Blocks") return blocking(a[1]).count(a[0]);
    if (c.name == "Near") return !out_of_reach.count(a[0]);
    if (c.name == "Open") return true;  // no containers here
    if (c.name == "Aside") return holds({"Clear", {a[1]}}) && !shadowed(a[1], a[0]);
    if (c.name == "OutOfWay")  // not the object's own slot, and not one in front of it
      return !on.count(a[1]) ||
             (on.at(a[1]) != a[2] && !(shadows.count(a[2]) && shadows.at(a[2]).count(on.at(a[1]))));
    throw std::invalid_argument("FactWorld: unknown predicate " + c.name);
  }

  bt::Status start(const atl::Atom& action) override {
    if (fail_once.erase(action.text())) {
      why_ = "scripted failure";
      return bt::Status::Failure;
    }
    // Setting something down on an occupied slot cannot start.
    const auto& a = action.args;
    const std::string* target = action.name == "Place" || action.name == "PutDown"      ? &a[1]
                                : action.name == "MoveAway" || action.name == "Unblock" ? &a[2]
                                                                                        : nullptr;
    if (target && !holds({"Clear", {*target}})) {
      why_ = *target + " is occupied";
      return bt::Status::Failure;
    }
    remaining_ = ticks;
    return resume(action);
  }
  bt::Status resume(const atl::Atom& action) override {
    if (--remaining_ > 0) return bt::Status::Running;
    apply(action);
    done.push_back(action.text());
    return bt::Status::Success;
  }
  void halt(const atl::Atom&) override {}
  std::string failure_reason() const override { return why_; }

  std::vector<world::WorldEvent> advance(std::uint64_t tick) override {
    return disturb ? disturb(tick) : std::vector<world::WorldEvent>{};
  }

  map::SemanticMap observe() const override {
    map::SemanticMap m;
    m.robot.id = "robot";
    for (const auto& s : slots) {
      map::Location l;
      l.id = l.name = s;
      l.kind = map::LocationKind::Slot;
      m.locations.push_back(l);
    }
    for (const auto& [id, slot] : on) {
      map::Object o;
      o.id = o.name = id;
      o.color = "red";
      o.shape = "cube";
      if (slot.empty())
        o.holder = "robot";
      else
        o.on = slot;
      m.objects.push_back(o);
    }
    return m;
  }

 private:
  // An object other than `except` stands on a slot that shadows `slot`, or `slot` shadows one.
  bool shadowed(const std::string& slot, const std::string& except) const {
    for (const auto& [other, at] : on) {
      if (other == except || at.empty()) continue;
      if (shadows.count(at) && shadows.at(at).count(slot)) return true;
      if (shadows.count(slot) && shadows.at(slot).count(at)) return true;
    }
    return false;
  }
  std::set<std::string> blocking(const std::string& object) const {
    std::set<std::string> out;
    if (blockers.count(object)) out = blockers.at(object);
    const auto slot = on.find(object);
    if (slot == on.end() || slot->second.empty()) return out;
    for (const auto& [other, at] : on)
      if (shadows.count(at) && shadows.at(at).count(slot->second)) out.insert(other);
    return out;
  }
  void apply(const atl::Atom& action) {
    const auto& a = action.args;
    if (action.name == "Pick") {
      held = a[0];
      on[a[0]] = "";
    } else if (action.name == "Place" || action.name == "PutDown") {
      held.clear();
      on[a[0]] = a[1];
    } else if (action.name == "MoveAway") {
      on[a[0]] = a[2];
    } else if (action.name == "Unblock") {
      on[a[0]] = a[2];
      blockers[a[1]].erase(a[0]);
    } else {
      throw std::invalid_argument("FactWorld: unknown action " + action.name);
    }
  }
  int remaining_ = 0;
  std::string why_;
};

}  // namespace llmbt::test
