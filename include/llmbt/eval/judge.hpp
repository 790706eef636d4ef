#pragma once
// The bench's judge: whether Reasoning's steps and the Parser's goals are right for a request,
// as the paper judges them, one stage after the other.
//
//   Reasoning   the steps name every object and place of an expected goal set
//   Parser      the initial tree's goals meet an expected goal set

#include <optional>
#include <string>
#include <vector>

#include "llmbt/eval/suite.hpp"
#include "llmbt/map/semantic_map.hpp"

namespace llmbt::eval {

/// The first object or place of `goals` the steps do not name, or "" when they name them all.
/// An entity is named by its id read with spaces, its name when no other object shares it, its
/// color with its name or shape; a surface also by its furniture; a place also when one of its
/// parts is ("position 2 of layer 1" for the shelf: the steps chose where in it).
std::string first_unmentioned(const std::string& steps, const map::SemanticMap& map,
                              const GoalSet& goals);

/// The Parser's goals are right for an expected set when each expected goal is met by one of
/// them — the same atom, or one with a part of the expected place ("layer 1" -> "position 2 of
/// layer 1") — and any goal left over opens a container an expected object comes out of or goes
/// into: a step the plan needs anyway, which no action undoes.
bool right_goals(const GoalSet& got, const GoalSet& expected, const map::SemanticMap& map);

/// Why Reasoning's steps fail the request ("the steps do not name object_3"), or nothing.
std::optional<std::string> judge_steps(const std::string& steps, const map::SemanticMap& map,
                                       const Request& request);
/// Why the Parser's goals fail the request ("goals (none), expected On(a, b)"), or nothing.
std::optional<std::string> judge_goals(const std::vector<atl::Atom>& goals,
                                       const map::SemanticMap& map, const Request& request);

}  // namespace llmbt::eval
