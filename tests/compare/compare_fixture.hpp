#pragma once
// The fixture of the tests that run `ressort compare` as a real executable (RESSORT_CLI) on the
// shipped scenes (RESSORT_SCENES_DIR): a temporary directory per test, the command's exit code
// and captured output.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace ressort_compare_test {

namespace fs = std::filesystem;

/// A shell word in single quotes (built by appending: GCC 12 warns, falsely, on chains of
/// string + string here, -Wrestrict).
inline std::string quote(const std::string& s) {
  std::string q;
  q.reserve(s.size() + 2);
  q.push_back('\'');
  q.append(s);
  q.push_back('\'');
  return q;
}

struct Result {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

class CompareCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ressort_compare_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `ressort compare ARGS` with stdout and stderr captured.
  Result run(const std::string& args) const { return ressort("compare " + args); }
  /// Runs `ressort ARGS` with stdout and stderr captured.
  Result ressort(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    std::string command = quote(RESSORT_CLI);
    command.append(" ").append(args).append(" > ").append(quote(out.string()));
    command.append(" 2> ").append(quote(err.string()));
    const int status = std::system(command.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  static std::string scene(const std::string& name) {
    return quote((fs::path(RESSORT_SCENES_DIR) / name).string());
  }
  fs::path dir_;
};

}  // namespace ressort_compare_test
