#pragma once
// FilmedWorld: the world of a run, with a picture taken at every action's start and end and at
// every disturbance, for the report (`llmbt run --world mujoco --report`). Everything else is
// passed to the world it wraps unchanged. Private to the command line.

#include <cstdint>
#include <functional>
#include <string>

#include "llmbt/world/world.hpp"

namespace llmbt::app {

class FilmedWorld : public world::World {
 public:
  /// `shoot(tick, caption)` takes the picture; `world` must outlive this object.
  using Shoot = std::function<void(std::uint64_t tick, const std::string& caption)>;
  FilmedWorld(world::World& world, Shoot shoot) : world_(world), shoot_(std::move(shoot)) {}

  bool holds(const world::Atom& c) const override { return world_.holds(c); }
  bt::Status start(const world::Atom& action) override;
  bt::Status resume(const world::Atom& action) override;
  void halt(const world::Atom& action) override;
  std::string failure_reason() const override { return world_.failure_reason(); }
  std::vector<world::WorldEvent> advance(std::uint64_t tick) override;
  map::SemanticMap observe() const override { return world_.observe(); }
  std::unique_ptr<world::World> model() const override { return world_.model(); }

 private:
  void ended(const world::Atom& action, bt::Status s);

  world::World& world_;
  Shoot shoot_;
  std::uint64_t tick_ = 0;
};

}  // namespace llmbt::app
