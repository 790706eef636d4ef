#pragma once
// The World: what BTs Update acts on. A simulator, a real robot, or a toy implements it.
//
//   holds(condition)          is the grounded condition true now?
//   start / resume / halt     carry out a grounded action over one or more ticks: start() at
//                             the tick it becomes active, resume() at each later tick while it
//                             returns Running, halt() when the tree preempts it
//   advance(tick)             called once before every tick of the tree; a simulator applies
//                             its disturbances here and reports them
//   observe()                 the current state as a semantic map
//   model()                   optional: a copy to look ahead in (BTs Update tries a stepping
//                             stone there before it gives up)
//
// Atoms (llmbt/atl/atom.hpp) are grounded: `On(object_1, position_12)`.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "llmbt/atl/atom.hpp"
#include "llmbt/bt/status.hpp"
#include "llmbt/map/semantic_map.hpp"

namespace llmbt::world {

using atl::Atom;

/// Something that happened in the world on its own: a disturbance.
struct WorldEvent {
  std::string kind;         ///< the disturbance's kind: "drop", "obstacle_on", ...
  std::string text;         ///< one human line: "object_1 dropped onto position_3"
  std::string object = {};  ///< what it moved, made appear or removed ("" for a door that closed)
  std::string place = {};   ///< where: the place it landed on, the place covered, the door closed
  /// false: not a change to the world but what the robot came to believe of it (a perceiving
  /// world's "missing", "found_again", "ambiguous"); traced as "perception", otherwise taken as
  /// a disturbance is (the belief changed, not by the loop's own action).
  bool disturbance = true;

  /// The trace's name for it: "disturbance" or "perception".
  const char* type() const { return disturbance ? "disturbance" : "perception"; }
};

class World {
 public:
  virtual ~World() = default;

  /// Throws std::invalid_argument for a predicate the world does not know.
  virtual bool holds(const Atom& condition) const = 0;

  /// Running, Success or Failure. A world that cannot carry out the action returns Failure and
  /// says why in failure_reason().
  virtual bt::Status start(const Atom& action) = 0;
  virtual bt::Status resume(const Atom& action) = 0;
  virtual void halt(const Atom& action) = 0;
  /// Why the latest start/resume failed, for the trace; empty when it did not fail.
  virtual std::string failure_reason() const { return {}; }

  virtual std::vector<WorldEvent> advance(std::uint64_t /*tick*/) { return {}; }

  virtual map::SemanticMap observe() const = 0;

  /// A world in this one's state that shares nothing with it and has no disturbances to come:
  /// what BTs Update looks ahead in before a run ends without success (src/update/README.md).
  /// nullptr, the default: this world cannot be copied, and BTs Update does not look ahead.
  virtual std::unique_ptr<World> model() const { return nullptr; }
};

}  // namespace llmbt::world
