// `omokage cues`: the real binary writes a timeline's mouth cues, refuses bad usage with
// exit 2, and its files read back as a recording's timing drive the very same video.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>

#include "speech/timing_file.h"
#include "speech/visemes.h"
#include "speech/wav_file.h"
#include "speech_test_util.h"

namespace omokage {
namespace {

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

using testing::ExpectOneLineError;
using testing::RunOmokage;

constexpr char kHead[] =
    "format: omokage-timeline/1\n"
    "actor: builtin:synthetic\n"
    "video: {width: 96, height: 96, fps: 24, crf: 30, preset: ultrafast}\n"
    "keyframes:\n"
    "  - {time: 0, yaw: -10, expression: {neutral: 1}}\n"
    "  - {time: 1.5, yaw: 10, expression: {smiling: 0.5, neutral: 0.5}}\n";

// A recording's timing through every shape of the tables, on whole frames at 24 fps
// (1/8 s), so that a .dat file holds the times exactly.
constexpr char kTiming[] =
    "0 rest\n0.125 mouth_a\n0.25 n\n0.375 mouth_e\n0.5 mouth_o\n0.625 mouth_m\n"
    "0.75 mouth_u\n0.875 mouth_f\n1 mouth_l\n1.125 mouth_m\n1.25 rest\n";

// A 1.5 s recording: a tone whose loudness follows the syllables.
void WriteRecording(const std::string& path) {
  const int rate = 16000;
  std::vector<float> samples(rate * 3 / 2);
  for (size_t i = 0; i < samples.size(); ++i) {
    samples[i] = 0.3f * std::sin(0.05f * i) * std::abs(std::sin(i * 3.14159f / 2000));
  }
  WriteWavMono(path, samples, rate);
}

// The frame data without each frame's "phoneme" (the symbol a file named the shape by).
std::string WithoutPhonemes(const std::string& jsonl) {
  return std::regex_replace(jsonl, std::regex("\"phoneme\": \"[^\"]*\""), "\"phoneme\": -");
}

class CuesCliTest : public SpeechTest {
 protected:
  // A recorded line rendered with its hand-made timing and again with the cues `omokage
  // cues` wrote for it gives the same video, byte for byte, and the same frame data.
  void ExpectRoundTrip(const std::string& name, const std::string& cues_options) {
    const std::filesystem::path& dir = dir_;
    SCOPED_TRACE(name);
    const std::string original =
        Write("original.yaml",
              std::string(kHead) + "speech:\n  - {time: 0, audio: take.wav, timing: take.txt}\n");
    const std::string cues = (dir / name).string();
    const CommandResult wrote = RunOmokage("cues " + original + " -o " + cues + cues_options);
    ASSERT_EQ(wrote.status, 0) << wrote.err;
    const std::string again =
        Write("again.yaml", std::string(kHead) +
                                "speech:\n  - {time: 0, audio: take.wav, timing: " + name + "}\n");
    for (const auto& [timeline, stem] : {std::pair{original, "a"}, std::pair{again, "b"}}) {
      const CommandResult r = RunOmokage("render " + timeline + " -o " + (dir / stem).string() +
                                         ".mp4 --data " + (dir / stem).string() + ".jsonl --quiet");
      ASSERT_EQ(r.status, 0) << r.err;
    }
    const std::string a = Bytes((dir / "a.mp4").string()), b = Bytes((dir / "b.mp4").string());
    ASSERT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << "the videos differ (" << a.size() << " and " << b.size() << " bytes)";
    const std::string data_a = Bytes((dir / "a.jsonl").string());
    const std::string data_b = Bytes((dir / "b.jsonl").string());
    EXPECT_EQ(std::count(data_a.begin(), data_a.end(), '\n'), 37);  // 0 to 1.5 s at 24 fps
    EXPECT_EQ(WithoutPhonemes(data_a), WithoutPhonemes(data_b));
    // The mouth moved: the frames' expressions are not all the keyframes' alone.
    EXPECT_NE(data_a.find("\"mouth_m\": 0.8"), std::string::npos);
  }
};

TEST_F(CuesCliTest, HelpNamesTheFormatsAndExitsZero) {
  const CommandResult run = RunOmokage("cues --help");
  EXPECT_EQ(run.status, 0) << run.err;
  for (const char* words : {"usage: omokage cues", "Rhubarb", "MohoSwitch1", "--fps"}) {
    EXPECT_NE(run.out.find(words), std::string::npos) << words << "\n" << run.out;
  }
  EXPECT_NE(RunOmokage("--help").out.find("cues"), std::string::npos);
}

TEST_F(CuesCliTest, BadUsageExitsTwoWithOneLineAndWritesNothing) {
  const std::string timeline =
      Write("t.yaml", std::string(kHead) + "speech:\n  - {time: 0.2, text: hello}\n");
  ExpectOneLineError(RunOmokage("cues " + timeline), "-o CUES.tsv|CUES.json|CUES.dat is missing");
  ExpectOneLineError(RunOmokage("cues " + timeline + " -o " + (dir_ / "c.txt").string()),
                     "cues writes .tsv (Rhubarb TSV), .json (Rhubarb JSON) or .dat (Moho switch)");
  ExpectOneLineError(RunOmokage("cues -o " + (dir_ / "c.tsv").string()),
                     "give exactly one timeline");
  ExpectOneLineError(
      RunOmokage("cues " + timeline + " -o " + (dir_ / "c.tsv").string() + " --fps 30"),
      "--fps counts the frames of a .dat file");
  ExpectOneLineError(
      RunOmokage("cues " + timeline + " -o " + (dir_ / "c.dat").string() + " --fps 0"),
      "give a frame rate from 1 to 1000");
  ExpectOneLineError(
      RunOmokage("cues " + timeline + " -o " + (dir_ / "c.dat").string() + " --fsp 30"), "--fps");
  ExpectOneLineError(RunOmokage("cues " + timeline + " -o " + (dir_ / "no/c.tsv").string()),
                     "no/c.tsv");
  const std::string silent = Write("silent.yaml", kHead);
  ExpectOneLineError(RunOmokage("cues " + silent + " -o " + (dir_ / "c.tsv").string()),
                     "no speech");
  const std::string bad =
      Write("bad.yaml", std::string(kHead) + "speech:\n  - {time: 0.2, text: hi, voice: elvish}\n");
  ExpectOneLineError(RunOmokage("cues " + bad + " -o " + (dir_ / "c.tsv").string()),
                     "unknown voice 'elvish'");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "c.tsv"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "c.dat"));
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  }
}

TEST_F(CuesCliTest, SpokenLinesBecomeCuesOnTheVideosClock) {
  const std::string timeline =
      Write("t.yaml", std::string(kHead) +
                          "speech:\n  - {time: 0.3, text: \"Mama made muffins.\"}\n"
                          "  - {time: 2.5, text: \"Oh, you.\"}\n");
  const std::string out = (dir_ / "c.tsv").string();
  const CommandResult run = RunOmokage("cues " + timeline + " -o " + out);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("omokage: wrote " + out), std::string::npos) << run.err;
  const std::string text = Bytes(out);
  EXPECT_EQ(text.rfind("0\tX\n0.3", 0), 0u) << text;  // closed until the first line
  std::istringstream lines(text);
  double previous = -1, time = 0, last = 0;
  std::string shape, last_shape;
  int closed = 0, count = 0;
  bool silent_between = false;
  while (lines >> time >> shape) {
    EXPECT_GT(time, previous) << text;
    EXPECT_TRUE(CueShapeTarget(CueShapes::kRhubarb, shape)) << shape;
    if (shape == "A") ++closed;
    if (shape == "X" && time > 1.0 && time < 2.5) silent_between = true;
    previous = last = time;
    last_shape = shape;
    ++count;
  }
  EXPECT_GE(closed, 4) << "m, m, m and f: four closures or more\n" << text;
  EXPECT_TRUE(silent_between) << text;
  EXPECT_EQ(last_shape, "X");
  EXPECT_GT(last, 2.7);
  EXPECT_GE(count, 15);
}

TEST_F(CuesCliTest, RhubarbTsvReadBackDrivesTheSameVideo) {
  WriteRecording((dir_ / "take.wav").string());
  Write("take.txt", kTiming);
  ExpectRoundTrip("cues.tsv", "");
}

TEST_F(CuesCliTest, RhubarbJsonReadBackDrivesTheSameVideo) {
  WriteRecording((dir_ / "take.wav").string());
  Write("take.txt", kTiming);
  ExpectRoundTrip("cues.json", "");
}

TEST_F(CuesCliTest, MohoSwitchReadBackDrivesTheSameVideo) {
  WriteRecording((dir_ / "take.wav").string());
  Write("take.txt", kTiming);
  ExpectRoundTrip("cues.dat", " --fps 24");
  EXPECT_EQ(Bytes((dir_ / "cues.dat").string()),
            "MohoSwitch1\n1 rest\n4 AI\n7 etc\n10 E\n13 O\n16 MBP\n19 U\n22 FV\n25 L\n28 MBP\n"
            "31 rest\n37 rest\n");
}

TEST_F(CuesCliTest, MohoAtAnotherRateReadsBackWithTimingFps) {
  WriteRecording((dir_ / "take.wav").string());
  Write("take.txt", "0 rest\n0.1 mouth_a\n0.4 mouth_m\n0.7 rest\n");
  const std::string original =
      Write("original.yaml",
            std::string(kHead) + "speech:\n  - {time: 0, audio: take.wav, timing: take.txt}\n");
  const std::string cues = (dir_ / "cues.dat").string();
  ASSERT_EQ(RunOmokage("cues " + original + " -o " + cues + " --fps 30").status, 0);
  EXPECT_EQ(Bytes(cues), "MohoSwitch1\n1 rest\n4 AI\n13 MBP\n22 rest\n46 rest\n");
  const auto events = ReadTimingFile(cues, 1.5, 30);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_DOUBLE_EQ(events[2].start, 0.4);
  EXPECT_EQ(VisemeOf(events[2].phoneme).viseme, "mouth_m");
}

}  // namespace
}  // namespace omokage

namespace omokage {
namespace {

class CuesLineTest : public SpeechTest {};

// --line N: the Nth line alone on its own clock reads back as that line's timing, even
// for a line that starts late in the video.
TEST_F(CuesLineTest, ALinesCuesOnItsOwnClockReadBackAsItsTiming) {
  WriteRecording((dir_ / "take.wav").string());
  const std::string timing = Write("take.txt", kTiming);
  const std::string timeline =
      Write("t.yaml", std::string(kHead) +
                          "speech:\n  - {time: 2.25, audio: take.wav, timing: take.txt}\n"
                          "  - {time: 0.1, text: \"Hello.\"}\n");
  const std::string cues = (dir_ / "second.json").string();
  const CommandResult run = RunOmokage("cues " + timeline + " -o " + cues + " --line 2");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto expected = ReadTimingFile(timing, 1.5);
  const auto read = ReadTimingFile(cues, 1.5);
  ASSERT_EQ(read.size(), expected.size());
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].start, expected[i].start) << i;
    EXPECT_EQ(read[i].end, expected[i].end) << i;
    EXPECT_EQ(VisemeOf(read[i].phoneme).viseme, VisemeOf(expected[i].phoneme).viseme) << i;
    EXPECT_EQ(VisemeOf(read[i].phoneme).strength, VisemeOf(expected[i].phoneme).strength) << i;
  }
  ExpectOneLineError(RunOmokage("cues " + timeline + " -o " + cues + " --line 3"),
                     "give --line 1 to 2");
  ExpectOneLineError(RunOmokage("cues " + timeline + " -o " + cues + " --line first"), "--line");
}

}  // namespace
}  // namespace omokage

namespace omokage {
namespace {

class CueTimingCliTest : public SpeechTest {};

// A bad cue file named by a timeline: `check` and `render` refuse it with its own
// file:line:col, one line, exit 2.
TEST_F(CueTimingCliTest, BadCueFilesAreRefusedWithTheirLocation) {
  WriteRecording((dir_ / "take.wav").string());
  const std::string dat = Write("take.dat", "MohoSwitch1\n1 rest\n5 OO\n");
  const std::string json = Write(
      "take.json", "{\"mouthCues\": [\n  {\"start\": 0, \"end\": .nan, \"value\": \"A\"}]}\n");
  const std::string tsv = Write("take.tsv", "0.00\tX\n0.50\tD\n0.40\tA\n");
  const std::string bad[][2] = {{dat, ":3:3: unknown mouth shape 'OO'"},
                                {json, ":2:23: end is NaN"},
                                {tsv, ":3:1: time 0.4 is not after the previous cue's"}};
  for (const auto& [file, says] : bad) {
    const std::string timeline =
        Write("t.yaml", std::string(kHead) + "speech:\n  - {time: 0, audio: take.wav, timing: " +
                            std::filesystem::path(file).filename().string() + "}\n");
    ExpectOneLineError(RunOmokage("check " + timeline), file + says);
    ExpectOneLineError(RunOmokage("render " + timeline + " -o " + (dir_ / "v.mp4").string()),
                       file + says);
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ / "v.mp4"));
}

}  // namespace
}  // namespace omokage
