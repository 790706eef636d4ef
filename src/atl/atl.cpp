#include "llmbt/atl/atl.hpp"

#include <algorithm>

#include "llmbt/error.hpp"

namespace llmbt::atl {
namespace {

template <class T>
const T* find_named(const std::vector<T>& items, std::string_view name) {
  auto it = std::find_if(items.begin(), items.end(), [&](const T& t) { return t.name == name; });
  return it == items.end() ? nullptr : &*it;
}

}  // namespace

const TypeSpec* Library::find_type(std::string_view name) const { return find_named(types, name); }
const Predicate* Library::find_predicate(std::string_view name) const {
  return find_named(predicates, name);
}
const ActionTemplate* Library::find_action(std::string_view name) const {
  return find_named(actions, name);
}

std::vector<std::string> Library::unachievable_predicates() const {
  std::vector<std::string> out;
  for (const Predicate& p : predicates) {
    const bool achieved = std::any_of(actions.begin(), actions.end(), [&](const ActionTemplate& a) {
      return std::any_of(a.post.begin(), a.post.end(),
                         [&](const Term& t) { return t.name == p.name; });
    });
    if (!achieved) out.push_back(p.name);
  }
  return out;
}

Atom ActionTemplate::ground(const Term& term, const Atom& action) const {
  Atom out{term.name, {}};
  for (const auto& arg : term.args) {
    const auto p = std::find_if(params.begin(), params.end(),
                                [&](const Parameter& q) { return q.name == arg; });
    out.args.push_back(action.args.at(static_cast<std::size_t>(p - params.begin())));
  }
  return out;
}

bool Library::is_of_type(const std::string& id, const TypeSpec& type,
                         const map::SemanticMap& map) const {
  if (type.objects && (map.find_object(id) || map.find_missing(id))) return true;
  const map::Location* location = map.find_location(id);
  return location && std::find(type.locations.begin(), type.locations.end(), location->kind) !=
                         type.locations.end();
}

void Library::check_goal(const Atom& goal, const map::SemanticMap* map, const std::string& src,
                         int line) const {
  const Predicate* predicate = find_predicate(goal.name);
  if (!predicate) {
    std::string known;
    for (const Predicate& p : predicates) known += (known.empty() ? "" : ", ") + p.name;
    throw InputError(src, line,
                     "unknown condition " + goal.name + " (" + source + " knows " + known + ")");
  }
  if (predicate->params.size() != goal.args.size())
    throw InputError(src, line,
                     goal.text() + ": " + goal.name + " takes " +
                         std::to_string(predicate->params.size()) + " arguments");
  if (!map) return;
  for (std::size_t i = 0; i < goal.args.size(); ++i) {
    const Parameter& param = predicate->params[i];
    if (!map->contains_id(goal.args[i]))
      throw InputError(src, line, goal.text() + ": the map has no '" + goal.args[i] + "'");
    if (!is_of_type(goal.args[i], *find_type(param.type), *map))
      throw InputError(src, line,
                       goal.text() + ": '" + goal.args[i] + "' is not a " + param.type + " (" +
                           param.name + " of " + goal.name + ")");
  }
}

}  // namespace llmbt::atl
