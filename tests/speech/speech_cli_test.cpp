// The real omokage binary on timelines with bad speech lines: errors on the command line.
// (What a talking timeline renders is tested with the render stage, tests/render.)
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "speech_test_util.h"

namespace omokage {
namespace {

using SpeechCliTest = SpeechTest;

constexpr char kHead[] =
    "format: omokage-timeline/1\n"
    "actor: builtin:synthetic\n"
    "video: {width: 96, height: 96, fps: 10, crf: 30, preset: ultrafast}\n"
    "keyframes:\n"
    "  - {time: 0, expression: {neutral: 1}}\n"
    "  - {time: 1.2, expression: {smiling: 1}}\n";

TEST_F(SpeechCliTest, BadSpeechLinesExitTwoWithOneLocatedLine) {
  const std::string path = Write("t.yaml", std::string(kHead) +
                                               "speech:\n"
                                               "  - time: 0.2\n"
                                               "    text: hello\n"
                                               "    voice: elvish\n");
  const CommandResult run = Omokage("check " + path);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_EQ(run.err.rfind("omokage: error: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find(path + ":10:12: unknown voice 'elvish'"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;

  Write("t.yaml",
        std::string(kHead) + "speech:\n  - {time: 0.2, audio: gone.wav, timing: gone.txt}\n");
  const CommandResult missing = Omokage("check " + path);
  EXPECT_EQ(missing.status, 2) << missing.err;
  EXPECT_NE(missing.err.find(path + ":8:24: the recording "), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("gone.wav: no such file; check the audio: path"), std::string::npos)
      << missing.err;

  // A folder where the file should be.
  std::filesystem::create_directory(std::filesystem::path(path).parent_path() / "folder.wav");
  Write("t.yaml",
        std::string(kHead) + "speech:\n  - {time: 0.2, audio: folder.wav, timing: gone.txt}\n");
  const CommandResult folder = Omokage("check " + path);
  EXPECT_EQ(folder.status, 2) << folder.err;
  EXPECT_NE(folder.err.find(":8:24: the recording "), std::string::npos) << folder.err;
  EXPECT_NE(folder.err.find("folder.wav: is a folder, not a file"), std::string::npos)
      << folder.err;
}

}  // namespace
}  // namespace omokage
