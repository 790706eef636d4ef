#pragma once
// Reads a whole text file or throws the InputError the command line reports. Private to the
// library (not installed).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "llmbt/error.hpp"

namespace llmbt::detail {

// Files larger than this are no map, ATL, tree or settings file; a reader that takes larger
// ones (point clouds) says so.
inline constexpr std::uintmax_t kMostFileBytes = std::uintmax_t{64} << 20;

inline std::string read_text_file(const std::string& path,
                                  std::uintmax_t most_bytes = kMostFileBytes) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, 0, "no such file");
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, "is a directory, not a file");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, 0, "not a regular file");
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > most_bytes)
    throw InputError(path, 0,
                     "the file has " + std::to_string(size >> 20) + " MiB; at most " +
                         std::to_string(most_bytes >> 20) + " MiB are read");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "cannot read the file");
  return text.str();
}

}  // namespace llmbt::detail
