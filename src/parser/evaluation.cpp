#include "llmbt/parser/evaluation.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "../common/yaml_file.hpp"
#include "llmbt/error.hpp"

namespace llmbt::parser {

EvalSet read_eval_set(const std::string& path) {
  return detail::yaml_errors_as_input(path, [&]() -> EvalSet {
    const YAML::Node root = detail::read_yaml_file(path);
    auto fail = [&](const YAML::Node& at, const std::string& reason) {
      return InputError(path, at.Mark().line + 1, reason);
    };
    if (!root.IsMap() || !root["scene"] || !root["scene"].IsScalar() || !root["lists"] ||
        !root["lists"].IsSequence())
      throw InputError(path, 1, "expected `scene:` and a list under `lists:`");
    EvalSet set{path, root["scene"].as<std::string>(), {}};
    for (const auto& item : root["lists"]) {
      if (!item.IsMap() || !item["id"] || !item["steps"] || !item["goals"] ||
          !item["goals"].IsSequence())
        throw fail(item, "each list needs id, steps and goals (a list)");
      EvalList list{item["id"].as<std::string>(),
                    item.Mark().line + 1,
                    item["steps"].as<std::string>(),
                    {},
                    item["errors"] && item["errors"].as<bool>()};
      for (const auto& goal : item["goals"])
        list.goals.push_back(atl::parse_atom(goal.as<std::string>(), path, goal.Mark().line + 1));
      set.lists.push_back(std::move(list));
    }
    if (set.lists.empty()) throw InputError(path, 1, "no lists");
    return set;
  });
}

std::vector<std::string> intended_goals(const Example& example) {
  std::vector<std::pair<std::string, std::string>> goals;  // (subject, condition)
  for (const Step& s : example.steps) {
    std::erase_if(goals, [](const auto& g) { return g.second.rfind("Near(", 0) == 0; });
    if (s.action == "unknown") continue;
    if (s.action == "move_to") {
      goals.emplace_back("", "Near(" + s.location.value_or("") + ")");
      continue;
    }
    for (const std::string& target : s.targets) {
      const std::string condition = s.action == "pick" ? "Holding(" + target + ")"
                                    : s.action == "place"
                                        ? "On(" + target + ", " + s.destination.value_or("") + ")"
                                        : "Open(" + target + ")";
      std::erase_if(goals, [&](const auto& g) { return g.first == target; });
      goals.emplace_back(target, condition);
    }
  }
  std::vector<std::string> out;
  out.reserve(goals.size());
  for (auto& g : goals) out.push_back(std::move(g.second));
  return out;
}

bool has_unknown_step(const Example& example) {
  return std::any_of(example.steps.begin(), example.steps.end(),
                     [](const Step& s) { return s.action == "unknown"; });
}

double LabelScore::precision() const {
  const int n = true_positive + false_positive;
  return n == 0 ? 0.0 : static_cast<double>(true_positive) / n;
}
double LabelScore::recall() const {
  const int n = true_positive + false_negative;
  return n == 0 ? 0.0 : static_cast<double>(true_positive) / n;
}
double LabelScore::f1() const {
  const int n = 2 * true_positive + false_positive + false_negative;
  return n == 0 ? 0.0 : 2.0 * true_positive / n;
}

std::map<std::string, LabelScore> label_scores(const std::vector<std::vector<Label>>& gold,
                                               const std::vector<std::vector<Label>>& predicted) {
  std::map<std::string, LabelScore> scores;
  for (int l = 1; l <= static_cast<int>(Label::ILocation); ++l)
    scores[to_string(static_cast<Label>(l))];
  LabelScore all;
  for (std::size_t e = 0; e < gold.size() && e < predicted.size(); ++e)
    for (std::size_t i = 0; i < gold[e].size() && i < predicted[e].size(); ++i) {
      const Label g = gold[e][i], p = predicted[e][i];
      if (g == p && g != Label::O) {
        ++scores[to_string(g)].true_positive;
        ++all.true_positive;
      }
      if (g != p && p != Label::O) {
        ++scores[to_string(p)].false_positive;
        ++all.false_positive;
      }
      if (g != p && g != Label::O) {
        ++scores[to_string(g)].false_negative;
        ++all.false_negative;
      }
    }
  scores["all"] = all;
  return scores;
}

bool goals_right(const std::vector<std::string>& expected, bool expect_errors,
                 const std::vector<std::string>& got, bool got_errors) {
  std::vector<std::string> a = expected, b = got;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b && expect_errors == got_errors;
}

}  // namespace llmbt::parser
