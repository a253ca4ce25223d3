// Limits of a timeline's speech, each a located error: voice names, text length, start
// times; and memory that follows what is said, not when.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "speech/speech_line.h"
#include "speech/speech_track.h"
#include "speech/wav_file.h"
#include "speech_test_util.h"

namespace omokage {
namespace {

using SpeechLimitsTest = SpeechTest;

TEST_F(SpeechLimitsTest, VoiceNamesAreNamesNotPaths) {
  for (const std::string voice :
       {"en+../../../../etc/passwd", "../en", "/usr/x", "en+f3+x", "en us"}) {
    const InputError e = ParseError("speech:\n  - {time: 0, text: hi, voice: '" + voice + "'}\n");
    EXPECT_EQ(e.loc().line, 2) << voice;
    EXPECT_EQ(e.loc().column, 32) << voice;
    EXPECT_NE(e.detail().find("is not a voice name"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Parse("speech:\n  - {time: 0, text: hi, voice: en+f3}\n")[0].voice, "en+f3");
}

TEST_F(SpeechLimitsTest, TextHasALimitPerLineAndInAll) {
  const std::string too_long(kMaxLineTextBytes + 1, 'a');
  InputError e = ParseError("speech:\n  - {time: 0, text: " + too_long + "}\n");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 21);
  EXPECT_NE(e.detail().find("more than 10000"), std::string::npos) << e.what();
  std::string yaml = "speech:\n";
  const std::string full(kMaxLineTextBytes, 'a');
  for (int i = 0; i <= 5; ++i) {
    yaml += "  - {time: " + std::to_string(i * 1000) + ", text: " + full + "}\n";
  }
  e = ParseError(yaml);
  EXPECT_EQ(e.loc().line, 7);  // the sixth line passes the 50000 bytes of all lines
  EXPECT_NE(e.detail().find("more than 50000 bytes"), std::string::npos) << e.what();
}

TEST_F(SpeechLimitsTest, LinesStartWithinADay) {
  const InputError e = ParseError("speech:\n  - {time: 86400, text: hi}\n");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 12);
  EXPECT_NE(e.detail().find("before 86400 s"), std::string::npos) << e.what();
  EXPECT_NO_THROW(Parse("speech:\n  - {time: 86399, text: hi}\n"));
}

TEST_F(SpeechLimitsTest, ALateWordKeepsOnlyItsOwnSamples) {
  const auto lines = Parse("speech:\n  - {time: 86399, text: hi}\n");
  const SpeechTrack track = SynthesizeSpeech(lines);
  const Sound& sound = track.sound;
  ASSERT_EQ(sound.spans.size(), 1u);
  EXPECT_EQ(sound.spans[0].first, int64_t{86399} * sound.sample_rate);
  EXPECT_LT(sound.spans[0].samples.size(), size_t(5 * sound.sample_rate));  // "hi" < 5 s
  EXPECT_GT(track.end_time, 86399);
  ASSERT_FALSE(track.phonemes.empty());
  EXPECT_GE(track.phonemes.front().start, 86399);
}

TEST_F(SpeechLimitsTest, AnAbsurdWavRateIsRefusedWithoutANegativeNumber) {
  // 4e9 Hz does not fit an int: the message must not show it as a negative number.
  std::string wav = std::string("RIFF") + std::string("\x28\0\0\0", 4) + "WAVEfmt " +
                    std::string("\x10\0\0\0\x01\0\x01\0\x00\x28\x6b\xee\0\0\0\0\x02\0\x10\0", 20) +
                    "data" + std::string("\x04\0\0\0\0\0\0\0", 8);
  Write("fast.wav", wav);
  Write("t.txt", "0 a\n");
  const InputError e = ParseError("speech:\n  - {time: 0, audio: fast.wav, timing: t.txt}\n");
  EXPECT_NE(e.detail().find("fast.wav: not an audio file libav can read"), std::string::npos)
      << e.what();
  EXPECT_FALSE(std::regex_search(e.detail(), std::regex("-[0-9]"))) << e.what();
}

TEST_F(SpeechLimitsTest, ATimingFileThatIsADeviceIsRefusedAsOne) {
  WriteWavMono((dir_ / "a.wav").string(), std::vector<float>(16000, 0.1f), 16000);
  const InputError e = ParseError("speech:\n  - {time: 0, audio: a.wav, timing: /dev/zero}\n");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_NE(e.detail().find("/dev/zero: is a device"), std::string::npos) << e.what();
}

// A recording late in the day, heard without its text and aligned to it: the track holds
// the take's own samples where it plays, and its phonemes start there.
TEST_F(SpeechLimitsTest, ALateRecordingKeepsOnlyItsOwnSamples) {
  const std::string take = "/usr/share/pocketsphinx/test/data/cards/001.wav";
  if (!std::filesystem::exists(take)) GTEST_SKIP() << "install pocketsphinx-testdata";
  for (const std::string text : {"", ", text: ten of clubs, voice: en-us"}) {
    const auto lines = Parse("speech:\n  - {time: 80000, audio: '" + take + "'" + text + "}\n");
    const SpeechTrack track = SynthesizeSpeech(lines);
    const Sound& sound = track.sound;
    ASSERT_EQ(sound.spans.size(), 1u) << text;
    EXPECT_EQ(sound.spans[0].first, int64_t{80000} * sound.sample_rate) << text;
    EXPECT_LT(sound.spans[0].samples.size(), size_t(10 * sound.sample_rate)) << text;
    ASSERT_FALSE(track.phonemes.empty()) << text;
    EXPECT_GE(track.phonemes.front().start, 80000) << text;
    EXPECT_LT(track.phonemes.back().end, 80010) << text;
  }
}

}  // namespace
}  // namespace omokage
