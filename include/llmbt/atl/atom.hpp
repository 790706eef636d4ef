#pragma once
// A grounded predicate or action: `On(object_1, position_12)` is {"On", {"object_1",
// "position_12"}}, the arguments in the order the ATL declares the parameters.

#include <string>
#include <string_view>
#include <vector>

namespace llmbt::atl {

struct Atom {
  std::string name;
  std::vector<std::string> args;

  /// `On(object_1, position_12)`; `HandEmpty()` without arguments.
  std::string text() const;
  bool operator==(const Atom&) const = default;
  auto operator<=>(const Atom&) const = default;
};

/// Parses `Name(arg, arg)` (spaces allowed, `Name` alone means no arguments). Names start with
/// a letter; arguments are [A-Za-z0-9_]+. Throws InputError(source, line, reason).
Atom parse_atom(std::string_view text, const std::string& source, int line);

/// Parses `A(x); B(y, z)` (separated by `;` or newlines, empty entries ignored).
std::vector<Atom> parse_atoms(std::string_view text, const std::string& source, int line);

}  // namespace llmbt::atl
