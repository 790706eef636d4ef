#pragma once
// Looking ahead before a run gives up. Some tasks need a step no goal asks for: the cup to be
// held stands where the plate's goal spot will block it, so it has to be set down elsewhere
// first; two places to stand near have no point between them until one object is brought
// next to the other. BTs Update reaches goals one condition at a time and cannot see that. A
// stepping stone is such a step: a condition of a predicate the ATL marks `stepping_stone`,
// made true first and then let go while the goals are reached.
//
// look_ahead tries candidates in a model of the world (World::model()): BTs Update runs
// there on the stone alone, then on the goals; the first candidate with which every goal
// holds is the one to take. Candidates name the goals' objects first; at most `max_rollouts`
// are tried, each run bounded by `rollout`.
#include <vector>

#include "llmbt/update/update_loop.hpp"

namespace llmbt::update {

// The stepping stones worth trying from `map`, in the order to try them: groundings of every
// `stepping_stone` predicate that do not hold now, those whose arguments the goals name first.
// A goal may be one: reached alone, without the others held, it may open the way to them.
std::vector<atl::Atom> stepping_stones(const atl::Library& library, const map::SemanticMap& map,
                                       const std::vector<atl::Atom>& goals,
                                       const world::World& world);

struct Lookahead {
  std::vector<atl::Atom> stones;  // in the order to reach them; none: no way found, or no model
  int tried = 0;                  // candidates run in the model
};

// Breadth first: every single stone, then pairs of stones (the second tried from the model
// after the first), up to `bounds.stones_in_a_row` stones in a row and
// `bounds.lookahead_rollouts` candidates in all. The runs in the model are shorter than
// `bounds` says and do not look ahead themselves.
Lookahead look_ahead(const world::World& world, const Task& task, const Bounds& bounds);

// The goals a conflicting_goals verdict should name. When `named` can be reached together in
// a model of the world, the task's other goals join them one at a time, in the task's order,
// until the model cannot reach them all; without a model, `named` as it is.
// The runs in the model may look ahead once themselves, at a few candidates: the named goals
// may need a stepping stone.
std::vector<atl::Atom> verified_conflict(const world::World& world, const Task& task,
                                         const Bounds& bounds, std::vector<atl::Atom> named);

// The bounds of a run inside a lookahead: shorter than `bounds`, and it does not look ahead.
Bounds rollout_bounds(const Bounds& bounds);

// How BTs Update ends on `goals` from the world as it is, in a model of it, within `bounds`
// (unachievable, "no model", for a world that gives none).
Result in_model(const world::World& world, const atl::Library& library,
                const std::vector<atl::Atom>& goals, const Bounds& bounds);

std::vector<std::string> texts_of(const std::vector<atl::Atom>& atoms);

}  // namespace llmbt::update
