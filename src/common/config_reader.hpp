#pragma once
// Reads the values of one YAML settings file, throwing InputError(path, line of the node,
// reason) for a value of the wrong kind. Private to the library (not installed); the
// simulator's and the perception module's settings use it.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/error.hpp"

namespace llmbt::detail {

class ConfigReader {
 public:
  explicit ConfigReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& why) const {
    throw InputError(path_, n.Mark().line >= 0 ? n.Mark().line + 1 : 0, why);
  }

  const YAML::Node& mapping(const YAML::Node& n, std::string_view what) const {
    if (!n.IsMap()) fail(n, std::string(what) + ": expected a mapping");
    return n;
  }

  std::string key(const YAML::Node& k) const {
    if (!k.IsScalar()) fail(k, "expected a name as key");
    return k.Scalar();
  }

  double number(const YAML::Node& n, std::string_view what) const {
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(n, std::string(what) + ": expected a number");
    return v;
  }

  // A number in [lo, hi].
  double between(const YAML::Node& n, std::string_view what, double lo, double hi) const {
    const double v = number(n, what);
    if (v < lo || v > hi)
      fail(n, std::string(what) + ": expected a number from " + format(lo) + " to " + format(hi));
    return v;
  }

  // A list of `count` numbers of any sign.
  std::vector<double> numbers(const YAML::Node& n, std::string_view what, std::size_t count) const {
    if (!n.IsSequence() || n.size() != count)
      fail(n, std::string(what) + ": expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const auto& v : n) out.push_back(number(v, what));
    return out;
  }

  double positive(const YAML::Node& n, std::string_view what) const {
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v) || v <= 0)
      fail(n, std::string(what) + ": expected a positive number");
    return v;
  }

  int positive_int(const YAML::Node& n, std::string_view what) const {
    int v = 0;
    if (!n.IsScalar() || !YAML::convert<int>::decode(n, v) || v <= 0)
      fail(n, std::string(what) + ": expected a positive whole number");
    return v;
  }

  std::string text(const YAML::Node& n, std::string_view what) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, std::string(what) + ": expected a text");
    return n.Scalar();
  }

  std::vector<double> lengths(const YAML::Node& n, std::string_view what, std::size_t count) const {
    if (!n.IsSequence() || n.size() != count)
      fail(n, std::string(what) + ": expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const auto& v : n) out.push_back(positive(v, what));
    return out;
  }

 private:
  static std::string format(double v) {
    std::string s = std::to_string(v);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
  }

  std::string path_;
};

}  // namespace llmbt::detail
