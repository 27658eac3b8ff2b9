// What the tests that run the allgrasp program share: a fresh temporary folder per test
// (kept when the test fails, for a look at its files), reading a file whole, and running the
// program with a time limit.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace allgrasp::test {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A word for the shell, single-quoted.
inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Outcome {
  int status = -1;  // exit status (124: timed out), -1 when the program did not exit normally
  std::string out, err;
};

class ProgramTest : public ::testing::Test {
 protected:
  void SetUp() override {
    namespace fs = std::filesystem;
    if (!fs::exists(ALLGRASP_BINARY)) GTEST_SKIP() << "no allgrasp binary at " << ALLGRASP_BINARY;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("allgrasp-" + std::string(info->test_suite_name()) + "-" +
                                        std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty() && !HasFailure()) std::filesystem::remove_all(dir_);
  }

  // Runs `allgrasp <arguments>` (already quoted) with stdout and stderr to files in dir_ and
  // no input, killed after `seconds` so that a hanging program fails the test instead of
  // blocking it.
  Outcome run(const std::string& arguments, int seconds = 60) {
    namespace fs = std::filesystem;
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string limit =
        fs::exists("/usr/bin/timeout") ? "/usr/bin/timeout " + std::to_string(seconds) + " " : "";
    const std::string command = limit + quoted(ALLGRASP_BINARY) + " " + arguments + " > " +
                                quoted(out.string()) + " 2> " + quoted(err.string()) +
                                " < /dev/null";
    const int raw = std::system(command.c_str());
    Outcome r;
    if (raw != -1 && WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
  }

  std::filesystem::path dir_;
};

}  // namespace allgrasp::test
