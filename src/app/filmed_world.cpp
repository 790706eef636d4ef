#include "filmed_world.hpp"

namespace llmbt::app {

bt::Status FilmedWorld::start(const world::Atom& action) {
  const bt::Status s = world_.start(action);
  if (s == bt::Status::Running)
    shoot_(tick_, action.text() + " starts");
  else
    ended(action, s);
  return s;
}

bt::Status FilmedWorld::resume(const world::Atom& action) {
  const bt::Status s = world_.resume(action);
  if (s != bt::Status::Running) ended(action, s);
  return s;
}

void FilmedWorld::halt(const world::Atom& action) {
  world_.halt(action);
  shoot_(tick_, action.text() + " halted");
}

std::vector<world::WorldEvent> FilmedWorld::advance(std::uint64_t tick) {
  tick_ = tick;
  std::vector<world::WorldEvent> events = world_.advance(tick);
  for (const world::WorldEvent& e : events)
    if (e.disturbance) shoot_(tick, e.text);
  return events;
}

void FilmedWorld::ended(const world::Atom& action, bt::Status s) {
  shoot_(tick_, s == bt::Status::Success ? action.text() + " done"
                                         : action.text() + " failed: " + world_.failure_reason());
}

}  // namespace llmbt::app
