#pragma once
// Runs the built `llmbt` as a user's shell would: arguments, standard input, exit status,
// stdout and stderr, in a fresh folder per test.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace llmbt_test {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code;
  std::string out;
  std::string err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id keeps two runs of the suite at once (a release and a sanitizer build)
    // out of each other's folders.
    dir_ = fs::temp_directory_path() / ("llmbt_" + std::string(info->test_suite_name()) + "_" +
                                        info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `stdin_text` is what the command reads on standard input (nothing by default).
  Outcome run(const std::string& args, const std::string& stdin_text = "") {
    return run_program(std::string(LLMBT_EXE) + " " + args, stdin_text);
  }
  // Another program of the build: `command_line` is its path and arguments.
  Outcome run_program(const std::string& command_line, const std::string& stdin_text = "") {
    const std::string in = file("stdin", stdin_text);
    const std::string out = (dir_ / "stdout").string(), err = (dir_ / "stderr").string();
    const std::string command = command_line + " >" + out + " 2>" + err + " <" + in;
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }
  std::string file(const std::string& name, const std::string& content) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  static std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

  // Bad input as the README promises it: exit 2 and one short line that says `needle`.
  static void expect_bad_input(const Outcome& r, const std::string& needle) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_LE(r.err.size(), 400u) << r.err.substr(0, 400);
    EXPECT_EQ(r.err.find("terminate"), std::string::npos);
  }

  fs::path dir_;
};

}  // namespace llmbt_test
