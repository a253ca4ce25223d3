// Shared helpers of the speech tests: a fresh temporary folder and timeline snippets.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "speech/speech_line.h"

namespace omokage {

struct CommandResult {
  int status = -1;  ///< the exit status, -1 when omokage did not exit (a signal)
  std::string err;  ///< stderr (and stdout too when asked for)
};

/// Runs the omokage binary with `args` (a shell word list) after `env` (e.g.
/// "OMOKAGE_X=1"), capturing stderr, or stdout and stderr together with `with_stdout`.
inline CommandResult Omokage(const std::string& args, bool with_stdout = false,
                             const std::string& env = "") {
  const std::string command = env + " " + std::string(OMOKAGE_BINARY) + " " + args +
                              (with_stdout ? " 2>&1" : " 2>&1 >/dev/null");
  CommandResult run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.err.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

class SpeechTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("omokage-speech-") + info->test_suite_name() + "-" + info->name() + "-p" +
            std::to_string(::getpid()));  // test runs of other build trees at once
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  /// Parses the `speech:` list of a timeline file holding `yaml`.
  std::vector<SpeechLine> Parse(const std::string& yaml) const {
    const std::string path = Write("timeline.yaml", yaml);
    return ParseSpeechLines(YAML::LoadFile(path)["speech"], path);
  }

  /// The InputError that parsing `yaml` throws (fails the test when none is thrown).
  InputError ParseError(const std::string& yaml) const {
    try {
      Parse(yaml);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for:\n" << yaml;
    return InputError("none");
  }

  std::filesystem::path dir_;
};

}  // namespace omokage
