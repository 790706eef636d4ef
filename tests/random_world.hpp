#pragma once
// Seeded random cases for the property checks of BTs Update (bench/property_soak.cpp): a small
// schema-v1 world for a fixed arm or a mobile manipulator, a set of 1-4 goals on it and a
// disturbance. The same robot kind and seed give the same case on every machine (the generator uses
// its own SplitMix64, no std distribution).
//
//   llmbt_test::RandomCase c = llmbt_test::random_case(map::RobotKind::FixedManipulator, 42);
//   // c.map (validated), c.goals, c.disturbances (empty or one), c.seed

#include <cstdint>
#include <string>
#include <vector>

#include "llmbt/atl/atom.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/world/disturbance.hpp"

namespace llmbt_test {

using namespace llmbt;

// SplitMix64: small, fast and the same everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  std::size_t below(std::size_t n);  // uniform in [0, n); n > 0
  int between(int lo, int hi);       // uniform in [lo, hi]
  bool chance(double p);             // true with probability p

  template <typename T>
  const T& pick(const std::vector<T>& items) {
    return items[below(items.size())];
  }

 private:
  std::uint64_t state_;
};

struct RandomCase {
  map::RobotKind kind = map::RobotKind::FixedManipulator;
  std::uint64_t seed = 0;  // also the simulator's seed and `llmbt run --seed`
  map::SemanticMap map;
  std::vector<atl::Atom> goals;
  std::vector<world::Disturbance> disturbances;  // none or one
};

// A fixed arm before a table with 3-6 slots in a front and a back row (an object in front
// hides the one behind it), sometimes a shelf with a layer of slots, a tray without slots (free
// space) and a table out of the arm's reach; 2-5 objects on slots or the tray, sometimes one
// stacked on another.
map::SemanticMap random_fixed_world(Rng& rng);

// A mobile manipulator in one room or two, with a table with 2-4 slots, a counter with a top
// without slots, sometimes a shelf with a layer and a fridge (a container with a door, often
// closed) with slots inside; 2-4 objects.
map::SemanticMap random_mobile_world(Rng& rng);

// 1-4 distinct goals drawn from On(object, slot|layer|surface|furniture|container|room),
// Holding(object), HandEmpty(), Clear(slot|surface), Near(place) and Open(container) (the last
// two for a mobile robot only); usually solvable together, sometimes not.
std::vector<atl::Atom> random_goals(const map::SemanticMap& map, Rng& rng);

// Usually world::random_disturbance for the goals; sometimes one drawn here of any kind
// (remove included) with a random target and trigger; sometimes none.
std::vector<world::Disturbance> random_disturbances(const map::SemanticMap& map,
                                                    const std::vector<atl::Atom>& goals,
                                                    std::uint64_t seed, Rng& rng);

RandomCase random_case(map::RobotKind kind, std::uint64_t seed);

// "On(item_1, table_slot_2); HandEmpty()": the form `llmbt run --goals` takes.
std::string goals_text(const std::vector<atl::Atom>& goals);
// "move:item_1@done:Place" joined by ","; "" when there are none.
std::string disturbances_text(const std::vector<world::Disturbance>& disturbances);
// "fixed" or "mobile".
std::string kind_name(map::RobotKind kind);

}  // namespace llmbt_test
