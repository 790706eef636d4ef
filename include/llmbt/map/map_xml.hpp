#pragma once
// Semantic map XML, schema v1 (see DESIGN.md): read with validation, write canonically.

#include <string>
#include <string_view>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::map {

/// Parses and validates a map. `source` names the input in messages (a path, "<stdin>").
/// Throws llmbt::InputError(source, line, reason) for malformed XML and for every schema
/// violation, with the line of the offending element.
SemanticMap parse_map(std::string_view xml, const std::string& source);

/// Reads and parses a file; an unreadable file is an InputError naming the path.
SemanticMap read_map_file(const std::string& path);

/// The canonical text: XML declaration, root, the robot, then locations and objects in model
/// order, one element per line, attributes in schema order followed by the unknown ones,
/// numbers in shortest round-trip form. Deterministic, and for a valid map
/// write_map(parse_map(write_map(m), ...)) == write_map(m). Does not validate.
std::string write_map(const SemanticMap& map);

}  // namespace llmbt::map
