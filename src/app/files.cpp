#include <cstdio>
#include <filesystem>
#include <fstream>

#include "commands.hpp"
#include "llmbt/error.hpp"

namespace llmbt::app {

const pipeline::Resources& resources() {
  static const pipeline::Resources found = pipeline::Resources::find();
  return found;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, 0, "cannot write the file (does its folder exist?)");
    out << content;
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      throw InputError(path, 0, "cannot write the file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw InputError(path, 0, "cannot write the file: " + ec.message());
  }
}

}  // namespace llmbt::app
