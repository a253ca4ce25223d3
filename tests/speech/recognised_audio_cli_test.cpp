// The real omokage binary on timelines whose recorded lines come without timing: the
// phonemes are heard in the recording (PocketSphinx, English) or the mouth follows its
// loudness (other languages), and the rendered frames' mouth weights follow the voice.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lag_correlation.h"
#include "speech/audio_file.h"
#include "speech/espeak_voice.h"
#include "speech/wav_file.h"
#include "speech_test_util.h"

namespace omokage {
namespace {

using RecognisedAudioCliTest = SpeechTest;

constexpr int kFps = 50;
constexpr double kLineTime = 0.5;
constexpr double kPad = 0.4;  // silence in the recording before and after the voice

std::string Head() {
  return "format: omokage-timeline/1\n"
         "actor: builtin:synthetic\n"
         "video: {width: 64, height: 64, fps: " +
         std::to_string(kFps) +
         ", crf: 35, preset: ultrafast}\n"
         "keyframes:\n"
         "  - {time: 0, expression: {neutral: 1}}\n";
}

// The take: espeak-ng's voice between kPad of silence, and its true phonemes.
struct Take {
  std::vector<float> samples;
  EspeakUtterance spoken;
  int rate = 0;
};

const Take& EnglishTake() {
  static const Take take = [] {
    Take t;
    t.rate = EspeakSampleRate();
    t.spoken = EspeakSpeak("Maybe the big brown bear will pop up by the pond, my friend.", "en-us",
                           {}, {});
    const auto pad = static_cast<size_t>(kPad * t.rate);
    t.samples.assign(pad, 0.0f);
    t.samples.insert(t.samples.end(), t.spoken.samples.begin(), t.spoken.samples.end());
    t.samples.resize(t.samples.size() + pad, 0.0f);
    return t;
  }();
  return take;
}

// One row of `render --data` CSV: time, phoneme and the mouth weights.
struct Frame {
  double time = 0;
  std::string phoneme;
  std::map<std::string, double> weights;  // w_NAME columns
  double Opening() const {
    return weights.at("mouth_a") + weights.at("mouth_e") + weights.at("mouth_o");
  }
  double Mouth() const {
    double sum = 0;
    for (const auto& [name, w] : weights) sum += name.rfind("mouth_", 0) == 0 ? w : 0;
    return sum;
  }
};

// Splits a CSV line; a quoted field (the speech text) may hold commas.
std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

std::vector<Frame> ReadFrames(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // # format comment
  std::getline(in, line);
  const std::vector<std::string> header = CsvFields(line);
  std::vector<Frame> frames;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = CsvFields(line);
    Frame f;
    for (size_t i = 0; i < header.size() && i < fields.size(); ++i) {
      if (header[i] == "time") f.time = std::stod(fields[i]);
      if (header[i] == "phoneme") f.phoneme = fields[i];
      if (header[i].rfind("w_", 0) == 0) f.weights[header[i].substr(2)] = std::stod(fields[i]);
    }
    frames.push_back(f);
  }
  return frames;
}

// The take's RMS over the frame that shows video time t (one frame, centred on t).
double LoudnessAt(const Take& take, double t) {
  const double center = (t - kLineTime) * take.rate;
  const double half = 0.5 * take.rate / kFps;
  const auto first = static_cast<long>(std::max(0.0, center - half));
  const auto end = static_cast<long>(std::min(double(take.samples.size()), center + half));
  double sum = 0;
  for (long i = first; i < end; ++i) sum += double(take.samples[i]) * take.samples[i];
  return end > first ? std::sqrt(sum / double(end - first)) : 0;
}

// The best correlation of the frames' opening with the take's loudness within +-40 ms.
double OpeningCorrelation(const std::vector<Frame>& frames, const Take& take) {
  std::vector<double> loudness, opening;
  for (const Frame& f : frames) {
    loudness.push_back(LoudnessAt(take, f.time));
    opening.push_back(f.Opening());
  }
  double best = -1;
  for (int lag = -2; lag <= 2; ++lag) {
    best = std::max(best, testing::LagCorrelation(loudness, opening, lag));
  }
  return best;
}

struct Bilabials {
  int stops = 0;
  int closed = 0;
};

// How many of the take's true m, b, p show a nearly shut mouth in some frame: from the
// stop's closure (espeak-ng's event comes at the release, ~50 ms later; shapes lead their
// sound by 20 ms) to its end. Speech takes kSpeechShare (0.8) of the weights.
Bilabials ClosedBilabials(const std::vector<Frame>& frames, const Take& take) {
  Bilabials b;
  const auto& ph = take.spoken.phonemes;
  for (size_t i = 0; i + 1 < ph.size(); ++i) {
    if (ph[i].name != "m" && ph[i].name != "b" && ph[i].name != "p") continue;
    const double start = kLineTime + kPad + ph[i].start - 0.07;
    const double end = kLineTime + kPad + ph[i + 1].start;
    double least = 1;
    for (const Frame& f : frames) {
      if (f.time >= start && f.time <= end) least = std::min(least, f.Opening());
    }
    ++b.stops;
    b.closed += least <= 0.2;
  }
  return b;
}

// Renders `timeline` with frame data; fails the test when the render fails.
std::vector<Frame> RenderedFrames(const std::string& timeline, const std::filesystem::path& dir) {
  const std::string out = (dir / "out.mp4").string(), data = (dir / "frames.csv").string();
  const CommandResult run =
      Omokage("render " + timeline + " -o " + out + " --data " + data + " --quiet", true);
  EXPECT_EQ(run.status, 0) << run.err;
  return ReadFrames(data);
}

TEST_F(RecognisedAudioCliTest, AnEnglishRecordingAloneDrivesTheMouthByItsPhonemes) {
  const Take& take = EnglishTake();
  WriteWavMono((dir_ / "take.wav").string(), take.samples, take.rate);
  const std::string timeline =
      Write("t.yaml", Head() + "speech:\n  - {time: 0.5, audio: take.wav}\n");
  const CommandResult check = Omokage("check " + timeline, true);
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.err.find("speech " + timeline +
                           ":7:5: phonemes recognised from the audio by PocketSphinx"),
            std::string::npos)
      << check.err;

  const std::vector<Frame> frames = RenderedFrames(timeline, dir_);
  ASSERT_GT(frames.size(), 100u);
  const double r = OpeningCorrelation(frames, take);
  const Bilabials b = ClosedBilabials(frames, take);
  std::printf("opening/loudness correlation %.3f; bilabials closed %d/%d\n", r, b.closed, b.stops);
  RecordProperty("correlation", std::to_string(r));
  EXPECT_GT(r, 0.4);
  ASSERT_GE(b.stops, 6);
  EXPECT_GE(b.closed, b.stops * 7 / 10);
  // Silence before and after the voice: rest, no mouth shape at all.
  int silent_frames = 0, lips_frames = 0;
  const double voice_end = kLineTime + double(take.samples.size()) / take.rate - kPad;
  for (const Frame& f : frames) {
    if (f.time < kLineTime + kPad - 0.05 || f.time > voice_end + 0.1) {
      ++silent_frames;
      EXPECT_EQ(f.Mouth(), 0) << "at " << f.time << " s";
    }
    // Heard bilabials shut the lips (mouth_m), beyond what silence does (rest).
    lips_frames += f.weights.at("mouth_m") > 0.4;
  }
  EXPECT_GE(silent_frames, 30);
  EXPECT_GE(lips_frames, 3);
}

TEST_F(RecognisedAudioCliTest, ANonEnglishLineFollowsTheLoudnessWithANote) {
  const Take& take = EnglishTake();
  WriteWavMono((dir_ / "take.wav").string(), take.samples, take.rate);
  const std::string timeline =
      Write("t.yaml", Head() + "speech:\n  - {time: 0.5, audio: take.wav, language: fr}\n");
  const CommandResult check = Omokage("check " + timeline, true);
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.err.find(":7:5: mouth opening from loudness (no phonemes: PocketSphinx hears "
                           "English only, and this line's language is fr)"),
            std::string::npos)
      << check.err;

  const std::vector<Frame> frames = RenderedFrames(timeline, dir_);
  const double r = OpeningCorrelation(frames, take);
  std::printf("mouth-opening model: opening/loudness correlation %.3f\n", r);
  EXPECT_GT(r, 0.4);
  for (const Frame& f : frames) {
    EXPECT_TRUE(f.phoneme.empty() || f.phoneme == "_" || f.phoneme == "@" || f.phoneme == "V" ||
                f.phoneme == "a")
        << f.phoneme;
    if (f.time < kLineTime + kPad - 0.05) {
      EXPECT_EQ(f.Mouth(), 0) << "at " << f.time << " s";
    }
  }
}

TEST_F(RecognisedAudioCliTest, WithoutTheModelEnglishFallsBackToLoudnessAndSaysSo) {
  const Take& take = EnglishTake();
  WriteWavMono((dir_ / "take.wav").string(), take.samples, take.rate);
  const std::string timeline =
      Write("t.yaml", Head() + "speech:\n  - {time: 0.5, audio: take.wav}\n");
  const std::string missing = (dir_ / "no-model").string();
  const CommandResult check =
      Omokage("check " + timeline, true, "OMOKAGE_POCKETSPHINX_MODEL=" + missing);
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.err.find("mouth opening from loudness (no phonemes: PocketSphinx's en-us "
                           "model is not in " +
                           missing + "; install pocketsphinx-en-us)"),
            std::string::npos)
      << check.err;
}

// check prints one note per line, in time order, whatever the line's kind.
TEST_F(RecognisedAudioCliTest, CheckSaysHowEveryLineIsTimed) {
  const Take& take = EnglishTake();
  WriteWavMono((dir_ / "take.wav").string(), take.samples, take.rate);
  Write("take.txt", "0 rest\n0.5 mouth_a\n");
  const std::string timeline =
      Write("t.yaml", Head() +
                          "speech:\n"
                          "  - {time: 12, text: \"Bye.\"}\n"
                          "  - {time: 0.5, audio: take.wav}\n"
                          "  - {time: 6, audio: take.wav, timing: take.txt}\n");
  const CommandResult check = Omokage("check " + timeline, true);
  ASSERT_EQ(check.status, 0) << check.err;
  const size_t recognised = check.err.find(
      "\n  speech " + timeline + ":8:5: phonemes recognised from the audio by PocketSphinx");
  const size_t from_file = check.err.find("\n  speech " + timeline + ":9:5: timing from the file " +
                                          (dir_ / "take.txt").string() + "\n");
  const size_t spoken = check.err.find("\n  speech " + timeline +
                                       ":7:5: spoken by espeak-ng (voice en), its own phoneme "
                                       "timing\n");
  EXPECT_NE(recognised, std::string::npos) << check.err;
  EXPECT_NE(from_file, std::string::npos) << check.err;
  EXPECT_NE(spoken, std::string::npos) << check.err;
  EXPECT_LT(recognised, from_file);
  EXPECT_LT(from_file, spoken);
}

// Debian's real recordings (pocketsphinx-testdata): read speech, not espeak-ng's. Every one
// of the five LibriVox takes opens the mouth with its loudness (docs/performance.md, "Lip
// sync from a recording").
TEST_F(RecognisedAudioCliTest, ARealRecordingsMouthFollowsItsLoudness) {
  const std::string dir = "/usr/share/pocketsphinx/test/data/librivox/";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "install pocketsphinx-testdata";
  for (const char* take_number : {"0870", "0880", "0890", "0920", "0930"}) {
    const std::string real =
        dir + "sense_and_sensibility_01_austen_64kb-" + std::string(take_number) + ".wav";
    const std::string timeline =
        Write("t.yaml", Head() + "speech:\n  - {time: 0.5, audio: " + real + "}\n");
    Take take;
    take.rate = 16000;
    take.samples = ReadAudioMono(real, take.rate);
    const std::vector<Frame> frames = RenderedFrames(timeline, dir_);
    const double r = OpeningCorrelation(frames, take);
    std::printf("real recording %s: opening/loudness correlation %.3f\n", take_number, r);
    EXPECT_GT(r, 0.6) << real;
  }
}

// A silent take is allowed (a pause recorded on purpose): the mouth rests, and check says
// why it never moves.
TEST_F(RecognisedAudioCliTest, ASilentRecordingRestsWithANote) {
  WriteWavMono((dir_ / "quiet.wav").string(), std::vector<float>(16000, 0.0f), 16000);
  const std::string timeline =
      Write("t.yaml", Head() + "speech:\n  - {time: 0.2, audio: quiet.wav}\n");
  const CommandResult check = Omokage("check " + timeline, true);
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.err.find(":7:5: silent recording (nothing above -80 dB): the mouth stays at "
                           "rest"),
            std::string::npos)
      << check.err;
  for (const Frame& f : RenderedFrames(timeline, dir_)) {
    EXPECT_EQ(f.Mouth(), 0) << f.time;
  }
}

TEST_F(RecognisedAudioCliTest, BadRecordedLinesWithoutTimingExitTwoNamingTheLine) {
  const Take& take = EnglishTake();
  WriteWavMono((dir_ / "take.wav").string(), take.samples, take.rate);
  WriteWavMono((dir_ / "blip.wav").string(),
               std::vector<float>(take.samples.begin() + take.rate,
                                  take.samples.begin() + take.rate + take.rate / 20),
               take.rate);
  Write("take.txt", "0 rest\n0.5 mouth_a\n");
  struct Case {
    std::string line;
    std::string error;
  };
  const std::vector<Case> cases = {
      {"{time: 0.5, audio: blip.wav}",
       ":7:24: the recording " + (dir_ / "blip.wav").string() +
           " lasts 0.05 s, too short to hear phonemes in (at least 0.1 s)"},
      {"{time: 0.5, audio: take.wav, language: \"../fr\"}", ":7:44: '../fr' is not a language tag"},
      {"{time: 0.5, audio: take.wav, language: en+f3}", ":7:44: 'en+f3' is not a language tag"},
      {"{time: 0.5, audio: take.wav, timing: take.txt, language: fr}",
       ":7:62: language applies to a recording without timing"},
      {"{time: 0.5, text: Hello, language: fr}",
       ":7:40: language applies to recorded (audio:) lines only"},
      {"{time: 0.5, audio: take.wav, timing_fps: 30}",
       ":7:46: timing_fps counts the frames of a Moho timing file, and this line has no timing:"},
      {"{time: 0.5, audio: gone.wav}", ":7:24: the recording "},
      {"{time: 0.5, audio: take.wav, voice: fr}", ":7:41: voice applies to text lines only"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.line);
    const std::string timeline = Write("t.yaml", Head() + "speech:\n  - " + c.line + "\n");
    const CommandResult run = Omokage("check " + timeline, true);
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_NE(run.err.find(timeline + c.error), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;
  }
}

}  // namespace
}  // namespace omokage
