// The real omokage binary on timelines whose recorded lines are FLAC, MP3, Ogg or M4A
// files: the MP4's voice, decoded back, is the recording; bad files exit 2 naming them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../video/mp4_probe.h"
#include "audio_encode.h"
#include "speech/espeak_voice.h"
#include "speech_test_util.h"

namespace omokage {
namespace {

using testing::BestCorrelation;
using testing::EncodeMono;
using testing::LinearResampled;

using RecordedAudioCliTest = SpeechTest;

constexpr char kHead[] =
    "format: omokage-timeline/1\n"
    "actor: builtin:synthetic\n"
    "video: {width: 64, height: 64, fps: 10, crf: 35, preset: ultrafast}\n"
    "keyframes:\n"
    "  - {time: 0, expression: {neutral: 1}}\n"
    "  - {time: 0.5, expression: {smiling: 1}}\n";

constexpr char kTiming[] = "0 rest\n0.2 mouth_a\n0.6 mouth_m\n1.0 mouth_o\n1.6 rest\n";

// An utterance at 22050 Hz, its peak at 0.5.
const std::vector<float>& Speech() {
  static const std::vector<float> samples = [] {
    std::vector<float> s =
        EspeakSpeak("Every recording is read by the same reader.", "en", {}, {}).samples;
    float peak = 0;
    for (float v : s) peak = std::max(peak, std::abs(v));
    for (float& v : s) v *= 0.5f / peak;
    return s;
  }();
  return samples;
}

// The decoded voice from `start` seconds for `source`'s length, against `source` (both at
// the video's audio rate). The voice may end a few ms early: a lossy file's own length
// is its codec's, not exactly its source's.
double MatchAt(const testing::ProbedAudio& audio, double start, const std::vector<float>& source) {
  const auto first = static_cast<size_t>(std::llround(start * audio.sample_rate));
  const size_t end = std::min(audio.samples.size(), first + source.size());
  if (end < first + source.size() - audio.sample_rate / 50) {
    ADD_FAILURE() << "the voice ends at " << audio.DecodedSeconds()
                  << " s, before the line's end at "
                  << start + double(source.size()) / audio.sample_rate << " s";
    return 0;
  }
  const std::vector<float> line(audio.samples.begin() + static_cast<long>(first),
                                audio.samples.begin() + static_cast<long>(end));
  const auto best = BestCorrelation(source, line, audio.sample_rate / 50);
  std::printf("line at %.1f s: correlation %.4f at lag %d samples (%d Hz)\n", start,
              best.correlation, best.lag, audio.sample_rate);
  EXPECT_LE(std::abs(best.lag), audio.sample_rate / 200) << "more than 5 ms off";
  return best.correlation;
}

double Rms(const std::vector<float>& s, size_t first, size_t end) {
  double sum = 0;
  for (size_t i = first; i < end && i < s.size(); ++i) sum += double(s[i]) * s[i];
  return std::sqrt(sum / double(std::max<size_t>(1, end - first)));
}

// One .flac line: the track keeps its 44.1 kHz, and the MP4's AAC decodes to the recording.
TEST_F(RecordedAudioCliTest, AFlacLineIsTheVideosVoice) {
  const std::vector<float> source = LinearResampled(Speech(), 22050, 44100);
  EncodeMono((dir_ / "take.flac").string(), "flac", source, 44100);
  Write("take.txt", kTiming);
  const std::string timeline =
      Write("t.yaml", std::string(kHead) +
                          "speech:\n  - {time: 0.5, audio: take.flac, timing: "
                          "take.txt}\n");
  const std::string out = (dir_ / "out.mp4").string();
  const CommandResult run = Omokage("render " + timeline + " -o " + out + " --quiet");
  ASSERT_EQ(run.status, 0) << run.err;
  const testing::ProbedAudio audio = testing::ProbeAudio(out);
  EXPECT_EQ(audio.codec, "aac");
  ASSERT_EQ(audio.sample_rate, 44100);
  EXPECT_GT(MatchAt(audio, 0.5, source), 0.95);
  EXPECT_LT(Rms(audio.samples, 0, 44100 / 3), 1e-3);  // silence before the line
  EXPECT_NEAR(audio.stream_seconds, 0.5 + double(source.size()) / 44100, 0.11);
}

// An .mp3 at 16 kHz and an .m4a at 44.1 kHz in one timeline: the track is at 48 kHz, and
// both lines are in the voice where they start.
TEST_F(RecordedAudioCliTest, LinesAtDifferentRatesRenderTogether) {
  EncodeMono((dir_ / "a.mp3").string(), "libmp3lame", LinearResampled(Speech(), 22050, 16000),
             16000);
  EncodeMono((dir_ / "b.m4a").string(), "aac", LinearResampled(Speech(), 22050, 44100), 44100);
  Write("take.txt", kTiming);
  const std::string timeline =
      Write("t.yaml", std::string(kHead) +
                          "speech:\n"
                          "  - {time: 0.2, audio: a.mp3, timing: take.txt}\n"
                          "  - {time: 3.2, audio: b.m4a, timing: take.txt}\n");
  const std::string out = (dir_ / "out.mp4").string();
  const CommandResult run = Omokage("render " + timeline + " -o " + out + " --quiet");
  ASSERT_EQ(run.status, 0) << run.err;
  const testing::ProbedAudio audio = testing::ProbeAudio(out);
  ASSERT_EQ(audio.sample_rate, 48000);
  const std::vector<float> source = LinearResampled(Speech(), 22050, 48000);
  // The 16 kHz line holds nothing above 8 kHz: compare it with the source below that.
  EXPECT_GT(
      MatchAt(audio, 0.2, LinearResampled(LinearResampled(Speech(), 22050, 16000), 16000, 48000)),
      0.95);
  EXPECT_GT(MatchAt(audio, 3.2, source), 0.95);
}

// A rate the AAC encoder does not take (37.8 kHz) is resampled to 48 kHz for the MP4; one
// it takes (8 kHz) is kept.
TEST_F(RecordedAudioCliTest, AnyTrackRateEncodesToAac) {
  Write("take.txt", kTiming);
  for (const int rate : {37800, 8000}) {
    SCOPED_TRACE(rate);
    const std::vector<float> recorded = LinearResampled(Speech(), 22050, rate);
    EncodeMono((dir_ / "take.ogg").string(), "libvorbis", recorded, rate);
    const std::string timeline =
        Write("t.yaml",
              std::string(kHead) + "speech:\n  - {time: 0, audio: take.ogg, timing: take.txt}\n");
    const std::string out = (dir_ / "out.mp4").string();
    const CommandResult run = Omokage("render " + timeline + " -o " + out + " --quiet");
    ASSERT_EQ(run.status, 0) << run.err;
    const testing::ProbedAudio audio = testing::ProbeAudio(out);
    const int aac_rate = rate == 8000 ? 8000 : 48000;
    ASSERT_EQ(audio.sample_rate, aac_rate);
    EXPECT_GT(MatchAt(audio, 0, LinearResampled(recorded, rate, aac_rate)), 0.95);
  }
}

// Each bad file: exit 2, one line, at the audio: key of the timeline, naming the file and
// what is wrong with it.
TEST_F(RecordedAudioCliTest, BadRecordingsExitTwoNamingTheFile) {
  Write("take.txt", kTiming);
  const std::vector<float> source = LinearResampled(Speech(), 22050, 44100);
  EncodeMono((dir_ / "good.flac").string(), "flac", source, 44100);
  std::filesystem::copy_file(dir_ / "good.flac", dir_ / "cut.flac");
  std::filesystem::resize_file(dir_ / "cut.flac",
                               std::filesystem::file_size(dir_ / "cut.flac") / 3);
  Write("list.mp3", "eggs\nmilk\nbread\n");
  Write("empty.wav", "");
  std::ofstream(dir_ / "huge.wav") << "RIFF";
  std::filesystem::resize_file(dir_ / "huge.wav", std::uintmax_t{3} << 30);  // sparse
  // A video with no sound: omokage's own render of a timeline that does not talk.
  const std::string silent = Write("silent.yaml", kHead);
  ASSERT_EQ(
      Omokage("render " + silent + " -o " + (dir_ / "silent.mp4").string() + " --quiet").status, 0);

  const std::vector<std::pair<std::string, std::string>> cases = {
      {"list.mp3", "list.mp3: not an audio file libav can read (WAV, FLAC, MP3, Ogg, Opus, M4A)"},
      {"cut.flac", "cut.flac: is damaged at "},
      {"silent.mp4",
       "silent.mp4: has no audio stream (a mov file with 1 video and 0 other "
       "streams); give a file with sound"},
      {"empty.wav", "empty.wav: is empty (0 bytes)"},
      {"huge.wav", "huge.wav: is larger than 2 GiB, the limit for a recording"},
      {"/dev/zero", "/dev/zero: is a device"},
  };
  for (const auto& [file, message] : cases) {
    SCOPED_TRACE(file);
    const std::string timeline =
        Write("t.yaml", std::string(kHead) + "speech:\n  - {time: 0, audio: " + file +
                            ", timing: take.txt}\n");
    for (const char* command : {"check ", "render "}) {
      const CommandResult run = Omokage(
          command + timeline + (command[0] == 'r' ? " -o " + (dir_ / "x.mp4").string() : ""));
      EXPECT_EQ(run.status, 2) << run.err;
      EXPECT_EQ(run.err.rfind("omokage: error: " + timeline + ":8:22: the recording ", 0), 0u)
          << run.err;
      EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
      EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.mp4"));
}

}  // namespace
}  // namespace omokage
