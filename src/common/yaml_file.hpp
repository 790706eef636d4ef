#pragma once
// Reads a YAML file or throws the InputError the command line reports (`file:line: malformed
// YAML: ...`). Private to the library (not installed).

#include <yaml-cpp/yaml.h>

#include <string>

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

}  // namespace llmbt::detail
