#pragma once
// The safetensors format (Hugging Face): an 8-byte little-endian header length, a JSON header
// naming each tensor's dtype, shape and byte range, then the raw data. Private to the parser.
// Reads F32, F16 and BF16 (converted to float); writes F32.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace llmbt::parser::safetensors {

struct Tensor {
  std::vector<std::int64_t> shape;
  std::vector<float> data;  // row-major
};

using Tensors = std::map<std::string, Tensor>;

// Throws InputError(path, 0, reason) for an unreadable or malformed file.
Tensors read_file(const std::string& path);
// Throws std::runtime_error when the file cannot be written.
void write_file(const std::string& path, const Tensors& tensors);

}  // namespace llmbt::parser::safetensors
