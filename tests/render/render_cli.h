// Running the real omokage binary from the render tests: a fresh folder per test, files
// written into it, commands run with their exit status and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace omokage::testing {

struct Result {
  int status = -1;  ///< exit status, -1 when the program did not exit normally
  std::string err;
};

class RenderCliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("omokage-render-" + std::to_string(::getpid()) + "-" + test->test_suite_name() + "-" +
            test->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  /// A path in the test folder.
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  /// Runs `omokage ARGS` (a shell word list), capturing stderr.
  Result Run(const std::string& args) {
    const std::string err = (dir_ / "stderr.txt").string();
    const std::string cmd = std::string(OMOKAGE_BINARY) + " " + args + " 2> " + err;
    const int raw = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream in(err);
    std::stringstream s;
    s << in.rdbuf();
    r.err = s.str();
    std::filesystem::remove(err);
    return r;
  }

  /// Files in the test folder other than the timelines (.yaml).
  std::vector<std::string> Files() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) {
      if (e.path().extension() != ".yaml") names.push_back(e.path().filename().string());
    }
    return names;
  }

  std::filesystem::path dir_;
};

}  // namespace omokage::testing
