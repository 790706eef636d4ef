#pragma once
// What every fuzz target shares: the input as text, the data folder, and the one rule — a
// reader may refuse its input only with InputError (or ModelError for a server's reply). Any
// other exception escapes, and libFuzzer reports it as a crash, like a sanitizer finding.
#include <cstddef>
#include <cstdint>
#include <string>

namespace llmbt_fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline std::string data_path(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

}  // namespace llmbt_fuzz
