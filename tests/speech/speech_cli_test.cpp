// The real omokage binary on timelines with bad speech lines: errors on the command line.
// (What a talking timeline renders is tested with the render stage, tests/render.)
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "recorded_take.h"
#include "speech/cue_files.h"
#include "speech/visemes.h"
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

// A recording with its text: `omokage cues` aligns it, and the closed-mouth cues fall on
// the take's own bilabials (its voice and speed are not the aligned voice's).
TEST_F(SpeechCliTest, CuesOfAnAlignedRecordingCloseTheMouthOnItsBilabials) {
  testing::Take take;
  take.Say("Mama bought a map.", "en-us+f3", 140, 0.3).Silence(0.2);
  take.Write((dir_ / "take.wav").string());
  const std::string path = Write(
      "t.yaml", std::string(kHead) +
                    "speech:\n  - {time: 0.5, audio: take.wav, text: \"Mama bought a map.\"}\n");
  const std::string cues = (dir_ / "cues.tsv").string();
  const CommandResult run = Omokage("cues " + path + " -o " + cues);
  ASSERT_EQ(run.status, 0) << run.err;
  std::vector<std::pair<double, std::string>> read;
  std::ifstream in(cues);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    double seconds = 0;
    std::string shape;
    if (fields >> seconds >> shape) read.emplace_back(seconds, shape);
  }
  const std::string closed = CueShapeOf(CueShapes::kRhubarb, VisemeTarget{"mouth_m", 1.0});
  int bilabials = 0;
  for (const EspeakPhoneme& p : take.phonemes) {
    if (VisemeOf(p.name).viseme != "mouth_m") continue;
    ++bilabials;
    const double when = 0.5 + p.start;
    bool found = false;
    for (const auto& [seconds, shape] : read)
      found = found || (shape == closed && std::abs(seconds - when) < 0.05);
    EXPECT_TRUE(found) << p.name << " said at " << when << " s has no " << closed << " cue near it";
  }
  EXPECT_EQ(bilabials, 5);
}

// Through the renderer: the aligned line is the video's voice, and the frame data names
// the line while it speaks.
TEST_F(SpeechCliTest, RenderSpeaksAnAlignedRecording) {
  testing::Take take;
  take.Say("Mama bought a map.", "en-us+f3", 140, 0.3).Silence(0.2);
  take.Write((dir_ / "take.wav").string());
  const std::string path = Write(
      "t.yaml", std::string(kHead) +
                    "speech:\n  - {time: 0.5, audio: take.wav, text: \"Mama bought a map.\"}\n");
  const std::string video = (dir_ / "out.mp4").string(), data = (dir_ / "out.jsonl").string();
  const CommandResult run = Omokage("render " + path + " -o " + video + " --data " + data);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_GT(std::filesystem::file_size(video), 1000u);
  std::ifstream in(data);
  int speaking = 0, frames = 0;
  for (std::string line; std::getline(in, line); ++frames) {
    if (line.find("\"speech\": \"Mama bought a map.\"") != std::string::npos) ++speaking;
  }
  // At 10 fps the video lasts until the take ends, and the line speaks all along it.
  const double seconds = double(take.samples.size()) / EspeakSampleRate();
  EXPECT_GE(frames, std::ceil((0.5 + seconds) * 10));
  EXPECT_LE(frames, std::ceil((0.5 + seconds) * 10) + 1);
  EXPECT_NEAR(speaking, seconds * 10, 1.0);
}

// `check` aligns the line too, and says how well it matched.
TEST_F(SpeechCliTest, CheckNotesHowWellAnAlignedLineMatched) {
  testing::Take take;
  take.Say("Mama bought a map.", "en-us+f3", 140, 0.3).Silence(0.2);
  take.Write((dir_ / "take.wav").string());
  const std::string path = Write(
      "t.yaml", std::string(kHead) +
                    "speech:\n  - {time: 0.5, audio: take.wav, text: \"Mama bought a map.\"}\n");
  const CommandResult run = Omokage("check " + path, /*with_stdout=*/true);
  EXPECT_EQ(run.status, 0) << run.err;
  const std::string& out = run.err;
  const std::regex note(
      ":8:5: timing aligned from its text, said by espeak-ng \\(voice en\\): "
      "cost 0\\.[0-9]{2}, excess 0\\.[01][0-9], confidence 0\\.[0-9]{2}");
  EXPECT_TRUE(std::regex_search(out, note)) << out;
}

// Takes their text cannot be aligned to: exit 2, one line naming the timeline's line.
TEST_F(SpeechCliTest, UnalignableRecordingsExitTwoNamingTheLine) {
  const int hz = EspeakSampleRate();
  WriteWavMono((dir_ / "silent.wav").string(), std::vector<float>(2 * hz, 0.0f), hz);
  testing::Take take;
  take.Say("a", "en-us+f3", 140, 0.1);
  take.samples.resize(static_cast<size_t>(0.3 * hz));  // 0.2 s said after 0.1 s of silence
  take.Write((dir_ / "short.wav").string());
  testing::Take hello;
  hello.Say("Hello there.", "en-us+f3", 140, 0.1);
  hello.Write((dir_ / "hello.wav").string());
  const std::string long_text =
      "When the sunlight strikes raindrops in the air, they act as a prism and form a rainbow.";
  const std::string path = (dir_ / "t.yaml").string();
  for (const auto& [line, why] : std::vector<std::pair<std::string, std::string>>{
           {"{time: 0.5, audio: silent.wav, text: \"Hello there.\"}", "has no speech in it"},
           {"{time: 0.5, audio: short.wav, text: \"" + long_text + "\"}", "within a factor of 3"},
           {"{time: 0.5, audio: hello.wav, text: \"...\"}", "nothing espeak-ng says"}}) {
    Write("t.yaml", std::string(kHead) + "speech:\n  - " + line + "\n");
    const CommandResult run = Omokage("cues " + path + " -o " + (dir_ / "c.tsv").string());
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_NE(run.err.find("omokage: error: " + path + ":8:5: "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(why), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "c.tsv"));
  }
  // A timing file and a text for one recording: refused where it is read.
  Write("a.txt", "0 mouth_a\n");
  Write("t.yaml", std::string(kHead) +
                      "speech:\n  - {time: 0.5, audio: hello.wav, text: hi, timing: a.txt}\n");
  const CommandResult both = Omokage("check " + path);
  EXPECT_EQ(both.status, 2) << both.err;
  EXPECT_NE(both.err.find(path + ":8:53: this line has text: and timing:"), std::string::npos)
      << both.err;
}

}  // namespace
}  // namespace omokage
