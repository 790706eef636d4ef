#pragma once
// Reads a YAML file or throws the InputError the command line reports (`file:line: malformed
// YAML: ...`). Private to the library (not installed).

#include <yaml-cpp/yaml.h>

#include <algorithm>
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

// Runs `read` over a file's YAML nodes; a node of the wrong kind or a key that is missing,
// which yaml-cpp throws about while converting, becomes the file's InputError with its line.
template <typename Read>
auto yaml_errors_as_input(const std::string& path, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const YAML::InvalidNode& e) {
    const auto key = e.msg.find('"');
    throw InputError(
        path, std::max(e.mark.line + 1, 1),
        "a needed key is missing" + (key == std::string::npos ? "" : ": " + e.msg.substr(key, 80)));
  } catch (const YAML::Exception& e) {
    throw InputError(path, std::max(e.mark.line + 1, 1),
                     "a value of the wrong kind (" + e.msg.substr(0, 80) + ")");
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
