#pragma once
// CallbackWorld: run llmbt on your own robot without writing a World subclass. Register one
// function per ATL condition name and per action name, and one that observes the scene:
//
//   CallbackWorld w;
//   w.on_condition("Holding", [&](const Atom& c) { return gripper.holds(c.args[0]); });
//   w.on_action("Pick", [&](const Atom& a) { return arm.pick_step(a.args[0]); });  // per tick
//   w.on_observe([&] { return camera.semantic_map(); });
//
// An unregistered condition throws std::invalid_argument; an unregistered action fails with a
// reason. An action function can say why it failed with set_failure_reason().

#include <functional>
#include <map>
#include <string>

#include "llmbt/world/world.hpp"

namespace llmbt::world {

class CallbackWorld : public World {
 public:
  using ConditionFn = std::function<bool(const Atom&)>;
  using StepFn = std::function<bt::Status(const Atom&)>;
  using HaltFn = std::function<void(const Atom&)>;
  using ObserveFn = std::function<map::SemanticMap()>;

  /// Each returns *this, so registrations chain.
  CallbackWorld& on_condition(const std::string& name, ConditionFn holds);
  /// start() at the first tick, resume() at later ones while Running, halt() when preempted.
  CallbackWorld& on_action(const std::string& name, StepFn start, StepFn resume, HaltFn halt = {});
  /// One function for every tick (start and resume alike); halting does nothing.
  CallbackWorld& on_action(const std::string& name, const StepFn& every_tick);
  CallbackWorld& on_observe(ObserveFn observe);

  /// For an action function: the reason failure_reason() gives when it returns Failure.
  void set_failure_reason(std::string reason) { failure_ = std::move(reason); }

  bool holds(const Atom& condition) const override;
  bt::Status start(const Atom& action) override;
  bt::Status resume(const Atom& action) override;
  void halt(const Atom& action) override;
  std::string failure_reason() const override { return failure_; }
  /// Throws std::logic_error when no observe function is registered.
  map::SemanticMap observe() const override;

 private:
  struct Skill {
    StepFn start, resume;
    HaltFn halt;
  };
  bt::Status run(const Atom& action, StepFn Skill::*step);

  std::map<std::string, ConditionFn, std::less<>> conditions_;
  std::map<std::string, Skill, std::less<>> skills_;
  ObserveFn observe_;
  std::string failure_;
};

}  // namespace llmbt::world
