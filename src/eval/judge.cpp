#include "llmbt/eval/judge.hpp"

#include <algorithm>
#include <cctype>

#include "../common/text.hpp"
#include "llmbt/atl/atom.hpp"

namespace llmbt::eval {

namespace {

bool has_phrase(const std::string& text, const std::string& phrase) {
  for (std::size_t at = text.find(phrase); at != std::string::npos;
       at = text.find(phrase, at + 1)) {
    const bool start = at == 0 || !std::isalnum(static_cast<unsigned char>(text[at - 1]));
    const std::size_t end = at + phrase.size();
    if (start && (end == text.size() || !std::isalnum(static_cast<unsigned char>(text[end]))))
      return true;
  }
  return false;
}

std::string spaced(std::string id) {
  std::replace(id.begin(), id.end(), '_', ' ');
  return id;
}

// The phrases that name `id` unambiguously: its id read with spaces, its name when no other
// object shares it, else its color with its name or shape; a surface also by its furniture.
std::vector<std::string> names_of(const map::SemanticMap& m, const std::string& id) {
  std::vector<std::string> out{spaced(id)};
  if (const map::Object* o = m.find_object(id)) {
    const auto same = std::count_if(m.objects.begin(), m.objects.end(),
                                    [&](const map::Object& x) { return x.name == o->name; });
    if (same == 1) out.push_back(detail::lower(o->name));
    out.push_back(detail::lower(o->color + " " + o->name));
    out.push_back(detail::lower(o->color + " " + o->shape));
  } else if (const map::Location* l = m.find_location(id)) {
    out.push_back(detail::lower(l->name));
    if (l->kind == map::LocationKind::Surface && l->parent)
      if (const map::Location* f = m.find_location(*l->parent))
        out.push_back(detail::lower(f->name));
  }
  return out;
}

}  // namespace

std::string first_unmentioned(const std::string& steps, const map::SemanticMap& m,
                              const GoalSet& goals) {
  const std::string text = detail::lower(steps);
  auto named = [&](const std::string& id) {
    const auto names = names_of(m, id);
    return std::any_of(names.begin(), names.end(),
                       [&](const std::string& n) { return has_phrase(text, n); });
  };
  for (const std::string& goal : goals) {
    const atl::Atom a = atl::parse_atom(goal, "goal", 0);
    for (const std::string& id : a.args) {
      const bool part_named =
          std::any_of(m.locations.begin(), m.locations.end(), [&](const map::Location& l) {
            return l.id != id && map::within(m, l.id, id) && named(l.id);
          });
      if (!named(id) && !part_named) return id;
    }
  }
  return {};
}

bool right_goals(const GoalSet& got, const GoalSet& expected, const map::SemanticMap& m) {
  std::vector<atl::Atom> left;
  for (const auto& g : got) left.push_back(atl::parse_atom(g, "goal", 0));
  std::vector<atl::Atom> wanted;
  for (const auto& g : expected) wanted.push_back(atl::parse_atom(g, "goal", 0));
  auto meets = [&](const atl::Atom& a, const atl::Atom& want) {
    if (a.name != want.name || a.args.size() != want.args.size() || a.args.empty()) return false;
    return std::equal(a.args.begin(), a.args.end() - 1, want.args.begin()) &&
           map::within(m, a.args.back(), want.args.back());
  };
  for (const atl::Atom& want : wanted) {
    const auto it =
        std::find_if(left.begin(), left.end(), [&](const atl::Atom& a) { return meets(a, want); });
    if (it == left.end()) return false;
    left.erase(it);
  }
  auto needed_opening = [&](const atl::Atom& a) {
    if (a.name != "Open" || a.args.size() != 1) return false;
    return std::any_of(wanted.begin(), wanted.end(), [&](const atl::Atom& w) {
      return std::any_of(w.args.begin(), w.args.end(), [&](const std::string& object_or_place) {
        return map::within(m, object_or_place, a.args.front());
      });
    });
  };
  return std::all_of(left.begin(), left.end(), needed_opening);
}

std::optional<std::string> judge_steps(const std::string& steps, const map::SemanticMap& map,
                                       const Request& request) {
  std::string missing;
  for (const GoalSet& expected : request.goal_sets) {
    missing = first_unmentioned(steps, map, expected);
    if (missing.empty()) return std::nullopt;
  }
  return "the steps do not name " + missing;
}

std::optional<std::string> judge_goals(const std::vector<atl::Atom>& goals,
                                       const map::SemanticMap& map, const Request& request) {
  const GoalSet got = goal_set(goals);
  if (std::any_of(request.goal_sets.begin(), request.goal_sets.end(),
                  [&](const GoalSet& want) { return right_goals(got, want, map); }))
    return std::nullopt;
  std::string want;
  for (const auto& g : request.goal_sets.front()) want += (want.empty() ? "" : "; ") + g;
  std::string have;
  for (const auto& g : got) have += (have.empty() ? "" : "; ") + g;
  return "goals " + (have.empty() ? std::string("(none)") : have) + ", expected " + want;
}

}  // namespace llmbt::eval
