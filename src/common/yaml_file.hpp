#pragma once
// Reads a YAML file or throws the InputError the command line reports (`file:line: malformed
// YAML: ...`). Private to the library (not installed).

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "read_file.hpp"

namespace llmbt::detail {

inline YAML::Node read_yaml_file(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path, e.mark.line + 1, "malformed YAML: " + e.msg);
  }
}

// node[key] as a list of strings; InputError (file:line of `node`) when it is missing or no list.
inline std::vector<std::string> read_strings(const YAML::Node& node, const std::string& key,
                                             const std::string& path) {
  const YAML::Node list = node[key];
  if (!list || !list.IsSequence())
    throw InputError(path, node.Mark().line + 1, "'" + key + "' must be a list");
  std::vector<std::string> out;
  for (const auto& item : list) out.push_back(item.as<std::string>());
  return out;
}

}  // namespace llmbt::detail
