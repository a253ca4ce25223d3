// The timeline's speech: list, its errors located at file:line:col with a fix.
#include "speech/speech_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "speech/timing_file.h"
#include "speech/wav_file.h"
#include "speech_test_util.h"
#include "util/yaml_read.h"

namespace omokage {
namespace {

using SpeechLineTest = SpeechTest;

std::vector<float> Tone(int rate, double seconds) {
  std::vector<float> s(static_cast<size_t>(rate * seconds));
  for (size_t i = 0; i < s.size(); ++i) s[i] = 0.3f * std::sin(0.05f * i);
  return s;
}

TEST_F(SpeechLineTest, ReadsTextLinesWithDefaultsAndOptions) {
  const auto lines = Parse(
      "speech:\n"
      "  - time: 2.0\n"
      "    text: \"Goodbye.\"\n"
      "    voice: en-us\n"
      "    rate: 140\n"
      "    pitch: 70\n"
      "  - {time: 0.5, text: \"Hello.\"}\n");
  ASSERT_EQ(lines.size(), 2u);
  // Sorted by time.
  EXPECT_EQ(lines[0].text, "Hello.");
  EXPECT_EQ(lines[0].voice, "en");
  EXPECT_FALSE(lines[0].rate.has_value());
  EXPECT_EQ(lines[0].loc.line, 7);
  EXPECT_EQ(lines[1].voice, "en-us");
  EXPECT_EQ(lines[1].rate, 140);
  EXPECT_EQ(lines[1].pitch, 70);
  EXPECT_DOUBLE_EQ(lines[1].time, 2.0);
}

TEST_F(SpeechLineTest, UnknownKeySuggestsTheKnownOne) {
  const InputError e = ParseError("speech:\n  - time: 0\n    txet: hi\n");
  EXPECT_EQ(e.loc().line, 3);
  EXPECT_EQ(e.loc().column, 5);
  EXPECT_NE(e.detail().find("did you mean 'text'"), std::string::npos) << e.what();
}

TEST_F(SpeechLineTest, EmptyTextIsAnError) {
  const InputError e = ParseError("speech:\n  - {time: 1, text: \"  \"}\n");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 21);
  EXPECT_NE(e.detail().find("empty text"), std::string::npos) << e.what();
}

TEST_F(SpeechLineTest, NegativeTimeIsAnError) {
  const InputError e = ParseError("speech:\n  - time: -0.5\n    text: hi\n");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 11);
  EXPECT_NE(e.detail().find("negative time"), std::string::npos) << e.what();
}

TEST_F(SpeechLineTest, UnknownVoiceIsAnErrorWithASuggestion) {
  const InputError e = ParseError("speech:\n  - time: 0\n    text: hi\n    voice: en-uss\n");
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_EQ(e.loc().column, 12);
  EXPECT_NE(e.detail().find("unknown voice 'en-uss'"), std::string::npos) << e.what();
  EXPECT_NE(e.detail().find("did you mean"), std::string::npos) << e.what();
}

TEST_F(SpeechLineTest, RateAndPitchOutOfRangeAreErrors) {
  EXPECT_NE(ParseError("speech:\n  - {time: 0, text: hi, rate: 20}\n").detail().find("80 to 450"),
            std::string::npos);
  EXPECT_NE(ParseError("speech:\n  - {time: 0, text: hi, pitch: 1.5}\n").detail().find("0 to 100"),
            std::string::npos);
}

TEST_F(SpeechLineTest, TextWithTimingOrNeitherAreErrors) {
  EXPECT_NE(ParseError("speech:\n  - {time: 0}\n").detail().find("needs text"), std::string::npos);
  WriteWavMono((dir_ / "a.wav").string(), Tone(22050, 0.5), 22050);
  Write("a.txt", "0 mouth_a\n");
  // A recording's timing comes from a timing file or from its text, not both.
  const InputError both =
      ParseError("speech:\n  - {time: 0, text: hi, audio: a.wav, timing: a.txt}\n");
  EXPECT_EQ(both.loc().line, 2);
  EXPECT_EQ(both.loc().column, 47);
  EXPECT_NE(both.detail().find("text: and timing:"), std::string::npos) << both.what();
  const InputError fps =
      ParseError("speech:\n  - {time: 0, text: hi, audio: a.wav, timing_fps: 30}\n");
  EXPECT_EQ(fps.loc().column, 51);
  EXPECT_NE(fps.detail().find("remove timing_fps"), std::string::npos) << fps.what();
  // A recording with its text is said by its voice: a recognised line's language is not
  // for it.
  const InputError language =
      ParseError("speech:\n  - {time: 0, text: hi, audio: a.wav, language: fr}\n");
  EXPECT_EQ(language.loc().column, 49);
  EXPECT_NE(language.detail().find("give voice"), std::string::npos) << language.what();
}

TEST_F(SpeechLineTest, RecordingWithTextIsAlignedWithTheLinesVoice) {
  WriteWavMono((dir_ / "a.wav").string(), Tone(16000, 0.5), 16000);
  const auto lines =
      Parse("speech:\n  - {time: 1, audio: a.wav, text: \"Hi there.\", voice: en-us, rate: 150}\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].IsAligned());
  EXPECT_EQ(std::filesystem::path(lines[0].audio_file), dir_ / "a.wav");
  EXPECT_TRUE(lines[0].timing_file.empty());
  EXPECT_EQ(lines[0].text, "Hi there.");
  EXPECT_EQ(lines[0].voice, "en-us");
  EXPECT_EQ(lines[0].rate, 150);
  // The text rules of text lines hold, and the WAV must be there.
  EXPECT_NE(
      ParseError("speech:\n  - {time: 1, audio: a.wav, text: \" \"}\n").detail().find("empty text"),
      std::string::npos);
  EXPECT_NE(ParseError("speech:\n  - {time: 1, audio: a.wav, text: hi, voice: elvish}\n")
                .detail()
                .find("unknown voice"),
            std::string::npos);
  const InputError missing = ParseError("speech:\n  - {time: 1, audio: b.wav, text: hi}\n");
  EXPECT_EQ(missing.loc().column, 22);
  EXPECT_NE(missing.detail().find("no such file"), std::string::npos) << missing.what();
  // Its length counts when lines may not overlap.
  EXPECT_NE(ParseError("speech:\n  - {time: 1, audio: a.wav, text: hi}\n  - {time: 1.3, text: b}\n")
                .detail()
                .find("still speaking until 1.5 s"),
            std::string::npos);
  EXPECT_FALSE(Parse("speech:\n  - {time: 1, text: hi}\n")[0].IsAligned());
  WriteWavMono((dir_ / "long.wav").string(), Tone(16000, 3), 16000);
  EXPECT_FALSE(Parse("speech:\n  - {time: 1, audio: long.wav}\n")[0].IsAligned());  // heard
}

TEST_F(SpeechLineTest, MissingWavIsAnErrorAtItsKey) {
  Write("a.txt", "0 mouth_a\n");
  const InputError e =
      ParseError("speech:\n  - time: 0\n    audio: nowhere.wav\n    timing: a.txt\n");
  EXPECT_EQ(e.loc().line, 3);
  EXPECT_EQ(e.loc().column, 12);
  EXPECT_NE(e.detail().find("nowhere.wav: no such file"), std::string::npos) << e.what();
}

TEST_F(SpeechLineTest, RecordedLinesResolvePathsWithOrWithoutTiming) {
  WriteWavMono((dir_ / "a.wav").string(), Tone(16000, 0.5), 16000);
  Write("a.txt", "0 rest\n0.1 m\n0.2 a\n");
  const auto lines = Parse("speech:\n  - {time: 1, audio: a.wav, timing: a.txt}\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(std::filesystem::path(lines[0].audio_file), dir_ / "a.wav");
  EXPECT_EQ(std::filesystem::path(lines[0].timing_file), dir_ / "a.txt");
  // Without timing: heard in the recording (phoneme_recognition.h), in its language.
  const auto alone = Parse("speech:\n  - {time: 1, audio: a.wav, language: fr}\n");
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_EQ(std::filesystem::path(alone[0].audio_file), dir_ / "a.wav");
  EXPECT_TRUE(alone[0].timing_file.empty());
  EXPECT_EQ(alone[0].language, "fr");
  EXPECT_EQ(Parse("speech:\n  - {time: 1, audio: a.wav}\n")[0].language, "en");
}

// The track resamples every recording to one rate (speech_track.h), so rates may differ.
TEST_F(SpeechLineTest, RecordingsAtDifferentRatesAreAccepted) {
  WriteWavMono((dir_ / "a.wav").string(), Tone(16000, 0.5), 16000);
  WriteWavMono((dir_ / "b.wav").string(), Tone(44100, 0.5), 44100);
  Write("t.txt", "0 a\n");
  const auto lines = Parse(
      "speech:\n"
      "  - {time: 0, audio: a.wav, timing: t.txt}\n"
      "  - {time: 1, audio: b.wav, timing: t.txt}\n");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(std::filesystem::path(lines[1].audio_file), dir_ / "b.wav");
}

TEST_F(SpeechLineTest, ALawWavIsReadButTextIsNot) {
  // A valid RIFF header announcing 8 kHz A-law (format tag 6): libavcodec decodes it.
  std::string wav = std::string("RIFF") + std::string("\x28\0\0\0", 4) + "WAVEfmt " +
                    std::string("\x10\0\0\0\x06\0\x01\0\x40\x1f\0\0\x40\x1f\0\0\x01\0\x08\0", 20) +
                    "data" + std::string("\x04\0\0\0\0\0\0\0", 8);
  Write("alaw.wav", wav);
  Write("t.txt", "0 a\n");
  EXPECT_EQ(Parse("speech:\n  - {time: 0, audio: alaw.wav, timing: t.txt}\n").size(), 1u);
  Write("text.wav", "not a wav at all");
  EXPECT_NE(
      ParseError("speech:\n  - {time: 0, audio: text.wav, timing: t.txt}\n")
          .detail()
          .find("text.wav: not an audio file libav can read (WAV, FLAC, MP3, Ogg, Opus, M4A)"),
      std::string::npos);
}

TEST_F(SpeechLineTest, OverlappingRecordingsAreErrors) {
  WriteWavMono((dir_ / "a.wav").string(), Tone(16000, 1.0), 16000);
  Write("t.txt", "0 a\n");
  const InputError e = ParseError(
      "speech:\n"
      "  - {time: 0, audio: a.wav, timing: t.txt}\n"
      "  - {time: 0.5, audio: a.wav, timing: t.txt}\n");
  EXPECT_EQ(e.loc().line, 3);
  EXPECT_NE(e.detail().find("still speaking"), std::string::npos) << e.what();
  // Two lines at the same time overlap whatever they say.
  EXPECT_NE(ParseError("speech:\n  - {time: 1, text: a}\n  - {time: 1, text: b}\n")
                .detail()
                .find("still speaking"),
            std::string::npos);
}

TEST_F(SpeechLineTest, TimingFileErrorsPointIntoTheTimingFile) {
  WriteWavMono((dir_ / "a.wav").string(), Tone(16000, 1.0), 16000);
  const std::string timing = Write("t.txt", "# when\n0.0 rest\n0.5 a\n0.3 m\n");
  InputError e = ParseError("speech:\n  - {time: 0, audio: a.wav, timing: t.txt}\n");
  EXPECT_EQ(e.loc().file, timing);
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_EQ(e.loc().column, 1);
  EXPECT_NE(e.detail().find("time order"), std::string::npos) << e.what();
  Write("t.txt", "0.0 rest\n  2.5 a\n");
  e = ParseError("speech:\n  - {time: 0, audio: a.wav, timing: t.txt}\n");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 3);
  EXPECT_NE(e.detail().find("end of the recording"), std::string::npos) << e.what();
  Write("t.txt", "0.0 rest extra\n");
  e = ParseError("speech:\n  - {time: 0, audio: a.wav, timing: t.txt}\n");
  EXPECT_EQ(e.loc().column, 10);
}

TEST_F(SpeechLineTest, TimingFileCommentsStartAtAWordButMnemonicsKeepTheirHash) {
  const std::string timing =
      Write("t.txt", "# espeak-ng's own symbols\n0.0 a# # the a of 'about'\n0.2 I#\n0.3 m #lips\n");
  const std::vector<PhonemeEvent> events = ReadTimingFile(timing, 1.0);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].phoneme, "a#");
  EXPECT_EQ(events[1].phoneme, "I#");
  EXPECT_EQ(events[2].phoneme, "m");
  EXPECT_DOUBLE_EQ(events[0].end, 0.2);
  EXPECT_DOUBLE_EQ(events[2].end, 1.0);
}

// The one number reader of every YAML file (speech lines and the timeline around them).
TEST(YamlNumberTest, OnlyWholeFiniteNumbers) {
  for (const auto& [text, value] : std::vector<std::pair<std::string, double>>{
           {"2", 2}, {"-0.5", -0.5}, {"1e3", 1000}, {"+4.25", 4.25}}) {
    const std::optional<double> read = YamlNumber(YAML::Load(text));
    ASSERT_TRUE(read.has_value()) << text;
    EXPECT_EQ(*read, value) << text;
  }
  for (const char* text : {"abc", "1.5x", "inf", "nan", "\"\"", "[1, 2]", "{a: 1}", "~"}) {
    EXPECT_FALSE(YamlNumber(YAML::Load(text)).has_value()) << text;
  }
  const YAML::Node doc = YAML::Load("a: 1\nb:   oops\n");
  EXPECT_EQ(YamlLoc(doc["b"], "f.yaml").ToString(), "f.yaml:2:6");
  EXPECT_EQ(YamlShown(doc["b"]), "'oops'");
  EXPECT_EQ(YamlShown(YAML::Load("[1]")), "a list");
}

TEST_F(SpeechLineTest, NotAListIsAnError) {
  const InputError e = ParseError("speech: {time: 0, text: hi}\n");
  EXPECT_EQ(e.loc().line, 1);
  EXPECT_NE(e.detail().find("must be a list"), std::string::npos);
}

// Every prefix of a speech list parses or fails with an InputError, never anything else.
TEST_F(SpeechLineTest, EveryPrefixParsesOrFailsCleanly) {
  WriteWavMono((dir_ / "a.wav").string(), Tone(16000, 0.5), 16000);
  Write("t.txt", "0 a\n0.2 m\n");
  const std::string full =
      "speech:\n  - time: 0.5\n    text: \"Hello there.\"\n    voice: en\n"
      "  - {time: 3, audio: a.wav, timing: t.txt}\n";
  for (size_t n = 0; n <= full.size(); ++n) {
    try {
      Parse(full.substr(0, n));
    } catch (const InputError&) {
    } catch (const YAML::Exception&) {
      // Malformed YAML is the timeline loader's to report.
    }
  }
}

}  // namespace
}  // namespace omokage
