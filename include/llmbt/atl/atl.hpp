#pragma once
// The Action Template Library: the predicates a robot's world can check and the actions it
// can carry out, as data (one YAML file per robot, see data/atl/). Predicates have typed
// parameters and a conflict type; actions have parameters, `where` (conditions that choose,
// from the current world, the parameters a failed condition does not bind), `pre`, `post`,
// `del` and a cost. Expand matches failed conditions against `post`.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/atl/atom.hpp"
#include "llmbt/map/semantic_map.hpp"

namespace llmbt::atl {

struct Parameter {
  std::string name;
  std::string type;
};

/// A condition in a template: `Clear(place)`, whose arguments are parameter names.
struct Term {
  std::string name;
  std::vector<std::string> args;
  int line = 0;
};

/// Which entities of a semantic map a parameter of this type ranges over.
struct TypeSpec {
  std::string name;
  bool objects = false;
  std::vector<map::LocationKind> locations;
};

struct Predicate {
  std::string name;
  std::vector<Parameter> params;
  std::string type;  ///< the conflict type, e.g. `hand`
  /// About the robot itself (what it holds, where it stands): as a goal it comes after the goals
  /// about the world in the initial tree, since reaching those uses the hand and the base.
  bool about_robot = false;
  /// A condition BTs Update may make true for a while, before the goals, when they would
  /// otherwise end the run unachieved: set an object down elsewhere first (update/lookahead).
  bool stepping_stone = false;
  int line = 0;
};

struct ActionTemplate {
  std::string name;
  /// What the world is asked to carry out: the name, unless the file gives `skill` (two
  /// templates may be variants of one skill, e.g. placing on a free spot or on a taken one).
  std::string skill;
  std::vector<Parameter> params;
  std::vector<Term> where, pre, post, del;
  /// Conditions a choice of free parameters should meet when one can: among the choices every
  /// `where` term allows, those that meet more of them come first (a spot where the object set
  /// down would be out of the way, say). They never reject a choice.
  std::vector<Term> prefer;
  double cost = 1;
  int line = 0;

  /// One of this template's terms with a grounded action's arguments in place of the
  /// parameters: `Clear(to)` of MoveAway(a, s1, s2) is Clear(s2). `action` is this template's.
  Atom ground(const Term& term, const Atom& action) const;
};

class Library {
 public:
  std::string source;  ///< the file it was read from
  std::string domain;
  std::vector<TypeSpec> types;
  std::vector<Predicate> predicates;
  std::vector<ActionTemplate> actions;

  const TypeSpec* find_type(std::string_view name) const;
  const Predicate* find_predicate(std::string_view name) const;
  const ActionTemplate* find_action(std::string_view name) const;

  /// Predicates that appear in no action's `post`: conditions on them cannot be achieved.
  std::vector<std::string> unachievable_predicates() const;

  /// Checks a grounded condition written by a user (`--goals`): a known predicate, the right
  /// number of arguments, and (given a map) arguments that are entities of the right type.
  /// Throws InputError(source, line, reason).
  void check_goal(const Atom& goal, const map::SemanticMap* map, const std::string& source,
                  int line) const;

  /// Whether `id` names an entity of `type` in `map`.
  bool is_of_type(const std::string& id, const TypeSpec& type, const map::SemanticMap& map) const;
};

/// Throws InputError(source, line, reason) for a malformed or inconsistent file: unknown keys,
/// types, predicates or location kinds; arity mismatches; parameters used in a term that the
/// action does not declare; parameters that neither `post` nor `where` can bind; a type that
/// does not fit the predicate's parameter.
Library parse_library(std::string_view yaml, const std::string& source);
Library load_library(const std::string& path);

}  // namespace llmbt::atl
