// Shared helpers of the speech tests: a fresh temporary folder and timeline snippets.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../common/run_omokage.h"
#include "speech/speech_line.h"

namespace omokage {

using testing::CommandResult;

/// `omokage ARGS` (shell words) after `env` (e.g. "OMOKAGE_X=1"), through the common
/// runner; `err` holds stderr, or with `with_stdout` stdout and then stderr.
inline CommandResult Omokage(const std::string& args, bool with_stdout = false,
                             const std::string& env = "") {
  CommandResult run = testing::RunShell(env + " OMOKAGE " + args);
  if (with_stdout) run.err = run.all();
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
