// Reading and validating an ATL file (YAML). Every error names the file and line.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>

#include "../common/read_file.hpp"
#include "../common/yaml_file.hpp"
#include "llmbt/atl/atl.hpp"
#include "llmbt/error.hpp"

namespace llmbt::atl {
namespace {

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& reason) const {
    throw InputError(source_, line(at), reason);
  }
  static int line(const YAML::Node& node) { return node.Mark().line + 1; }

  void expect_keys(const YAML::Node& node, const std::set<std::string>& allowed,
                   const std::string& what) const {
    if (!node.IsMap()) fail(node, what + " must be a mapping");
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(entry.first, "unknown key '" + key + "' in " + what + " (allowed: " + list + ")");
      }
    }
  }

  std::string scalar(const YAML::Node& node, const std::string& what) const {
    if (!node || !node.IsScalar()) fail(node, what + " must be a single value");
    return node.as<std::string>();
  }

  // `true` or `false`; false when absent.
  bool flag(const YAML::Node& node, const std::string& what) const {
    if (!node) return false;
    const std::string v = scalar(node, what);
    if (v != "true" && v != "false") fail(node, what + " must be true or false");
    return v == "true";
  }

  TypeSpec read_type(const std::string& name, const YAML::Node& node) const {
    expect_keys(node, {"objects", "locations"}, "type " + name);
    TypeSpec type{name, flag(node["objects"], "objects"), {}};
    if (const auto kinds = node["locations"]) {
      if (!kinds.IsSequence()) fail(kinds, "locations of type " + name + " must be a list");
      for (const auto& k : kinds) {
        const auto kind = map::location_kind_from_string(scalar(k, "a location kind"));
        if (!kind)
          fail(k, "unknown location kind '" + k.as<std::string>() +
                      "' (allowed: " + map::allowed_location_kinds() + ")");
        type.locations.push_back(*kind);
      }
    }
    if (!type.objects && type.locations.empty())
      fail(node, "type " + name + " ranges over nothing: give objects: true or locations");
    return type;
  }

  std::vector<Parameter> read_params(const YAML::Node& node, const Library& lib,
                                     const std::string& owner) const {
    std::vector<Parameter> params;
    if (!node) return params;
    if (!node.IsSequence()) fail(node, "params of " + owner + " must be a list of {name: type}");
    for (const auto& entry : node) {
      if (!entry.IsMap() || entry.size() != 1)
        fail(entry, "a parameter of " + owner + " is written {name: type}");
      const auto pair = *entry.begin();
      Parameter p{pair.first.as<std::string>(), scalar(pair.second, "a parameter type")};
      if (!lib.find_type(p.type))
        fail(entry, "parameter " + p.name + " of " + owner + " has unknown type '" + p.type + "'");
      for (const auto& q : params)
        if (q.name == p.name) fail(entry, owner + " declares parameter " + p.name + " twice");
      params.push_back(std::move(p));
    }
    return params;
  }

  std::vector<Term> read_terms(const YAML::Node& node, const std::string& what) const {
    std::vector<Term> terms;
    if (!node) return terms;
    if (!node.IsSequence()) fail(node, what + " must be a list of conditions");
    for (const auto& entry : node) {
      const std::string text = scalar(entry, "a condition");
      // In a flow list `[On(a, b)]` YAML splits at the comma: say so instead of a puzzle.
      if (text.find('(') != std::string::npos && text.find(')') == std::string::npos)
        fail(entry, "'" + text + "' is cut at a comma: write " + what +
                        " as a block list (- On(a, b)) or quote the condition");
      const Atom atom = parse_atom(text, source_, line(entry));
      terms.push_back({atom.name, atom.args, line(entry)});
    }
    return terms;
  }

 private:
  const std::string& source_;
};

// Every parameter's entities must be entities the predicate's parameter accepts.
bool fits(const TypeSpec& argument, const TypeSpec& parameter) {
  if (argument.objects && !parameter.objects) return false;
  return std::all_of(argument.locations.begin(), argument.locations.end(), [&](auto kind) {
    return std::find(parameter.locations.begin(), parameter.locations.end(), kind) !=
           parameter.locations.end();
  });
}

void check_term(const Library& lib, const ActionTemplate& action, const Term& term,
                const std::string& list, const std::string& source) {
  const std::string where = list + " of " + action.name;
  const Predicate* predicate = lib.find_predicate(term.name);
  if (!predicate)
    throw InputError(source, term.line, "unknown predicate " + term.name + " in " + where);
  if (predicate->params.size() != term.args.size())
    throw InputError(source, term.line,
                     term.name + " takes " + std::to_string(predicate->params.size()) +
                         " arguments, not " + std::to_string(term.args.size()) + " (in " + where +
                         ")");
  for (std::size_t i = 0; i < term.args.size(); ++i) {
    auto param = std::find_if(action.params.begin(), action.params.end(),
                              [&](const Parameter& p) { return p.name == term.args[i]; });
    if (param == action.params.end())
      throw InputError(source, term.line,
                       "unbound variable '" + term.args[i] + "' in " + where +
                           " (not a parameter of " + action.name + ")");
    if (!fits(*lib.find_type(param->type), *lib.find_type(predicate->params[i].type)))
      throw InputError(source, term.line,
                       "parameter " + param->name + " of " + action.name + " has type " +
                           param->type + ", but " + term.name + " expects " +
                           predicate->params[i].type + " there (in " + where + ")");
  }
}

Predicate read_predicate(const Reader& r, const YAML::const_iterator::value_type& entry,
                         const Library& lib) {
  const std::string name = entry.first.as<std::string>();
  r.expect_keys(entry.second, {"params", "type", "robot", "stepping_stone"}, "predicate " + name);
  if (!entry.second["type"])
    r.fail(entry.first, "predicate " + name + " needs a type (type: <conflict type>)");
  if (lib.find_predicate(name)) r.fail(entry.first, "predicate " + name + " is declared twice");
  return {name,
          r.read_params(entry.second["params"], lib, name),
          r.scalar(entry.second["type"], "the type of " + name),
          r.flag(entry.second["robot"], "robot of " + name),
          r.flag(entry.second["stepping_stone"], "stepping_stone of " + name),
          Reader::line(entry.first)};
}

double read_cost(const Reader& r, const YAML::Node& node, const std::string& action) {
  double cost = 0;
  try {
    cost = node.as<double>();
  } catch (const YAML::Exception&) {
    r.fail(node, "the cost of " + action + " must be a number");
  }
  if (!(cost > 0)) r.fail(node, "the cost of " + action + " must be positive");
  return cost;
}

// Every term's predicate and arguments fit, and every parameter is bound: by the condition
// being expanded (post) or chosen by `where`.
void check_action(const Reader& r, const Library& lib, const ActionTemplate& a,
                  const YAML::Node& at, const std::string& source) {
  for (const auto& [list, terms] : {std::pair{"where", &a.where},
                                    {"prefer", &a.prefer},
                                    {"pre", &a.pre},
                                    {"post", &a.post},
                                    {"del", &a.del}})
    for (const Term& t : *terms) check_term(lib, a, t, list, source);
  for (const Parameter& p : a.params) {
    auto uses = [&](const std::vector<Term>& terms) {
      return std::any_of(terms.begin(), terms.end(), [&](const Term& t) {
        return std::find(t.args.begin(), t.args.end(), p.name) != t.args.end();
      });
    };
    if (!uses(a.post) && !uses(a.where))
      r.fail(at, "parameter " + p.name + " of " + a.name +
                     " appears in neither post nor where, so nothing can bind it");
  }
}

ActionTemplate read_action(const Reader& r, const YAML::const_iterator::value_type& entry,
                           const Library& lib, const std::string& source) {
  const std::string name = entry.first.as<std::string>();
  const YAML::Node& node = entry.second;
  r.expect_keys(node, {"skill", "params", "where", "prefer", "pre", "post", "del", "cost"},
                "action " + name);
  if (lib.find_action(name)) r.fail(entry.first, "action " + name + " is declared twice");
  ActionTemplate a;
  a.name = name;
  a.skill = node["skill"] ? r.scalar(node["skill"], "the skill of " + name) : name;
  a.line = Reader::line(entry.first);
  a.params = r.read_params(node["params"], lib, name);
  a.where = r.read_terms(node["where"], "where of " + name);
  a.prefer = r.read_terms(node["prefer"], "prefer of " + name);
  a.pre = r.read_terms(node["pre"], "pre of " + name);
  a.post = r.read_terms(node["post"], "post of " + name);
  a.del = r.read_terms(node["del"], "del of " + name);
  if (a.post.empty()) r.fail(entry.first, "action " + name + " has no post condition");
  if (node["cost"]) a.cost = read_cost(r, node["cost"], name);
  check_action(r, lib, a, entry.first, source);
  return a;
}

Library read_library(std::string_view yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw InputError(source, e.mark.line + 1, "malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(source, 1, "the file is empty");
  Reader r(source);
  r.expect_keys(root, {"domain", "types", "predicates", "actions"}, "the library");

  Library lib;
  lib.source = source;
  lib.domain = r.scalar(root["domain"], "domain");
  auto section = [&](const char* key) {
    if (!root[key] || !root[key].IsMap())
      r.fail(root, std::string("the library needs a mapping '") + key + "'");
    return root[key];
  };
  for (const auto& entry : section("types"))
    lib.types.push_back(r.read_type(entry.first.as<std::string>(), entry.second));
  for (const auto& entry : section("predicates"))
    lib.predicates.push_back(read_predicate(r, entry, lib));
  for (const auto& entry : section("actions"))
    lib.actions.push_back(read_action(r, entry, lib, source));
  return lib;
}

}  // namespace

Library parse_library(std::string_view yaml, const std::string& source) {
  return detail::yaml_errors_as_input(source, [&] { return read_library(yaml, source); });
}

Library load_library(const std::string& path) {
  return parse_library(detail::read_text_file(path), path);
}

}  // namespace llmbt::atl
