// Voice tracks from espeak-ng and from recordings; mouth shapes over time.
#include "speech/speech_track.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lag_correlation.h"
#include "speech/visemes.h"
#include "speech/wav_file.h"
#include "speech_test_util.h"

namespace omokage {
namespace {

using SpeechTrackTest = SpeechTest;

SpeechLine TextLine(double time, const std::string& text) {
  SpeechLine line;
  line.time = time;
  line.text = text;
  line.loc = FileLoc{"t.yaml", 3, 5};
  return line;
}

double Rms(const std::vector<float>& s, size_t from, size_t to) {
  double sum = 0;
  for (size_t i = from; i < to; ++i) sum += double(s[i]) * s[i];
  return to > from ? std::sqrt(sum / double(to - from)) : 0;
}

double Weight(const MouthShape& m, const std::string& viseme) {
  for (const auto& [name, w] : m.visemes) {
    if (name == viseme) return w;
  }
  return 0;
}

double Opening(const MouthShape& m) {
  return Weight(m, "mouth_a") + Weight(m, "mouth_e") + Weight(m, "mouth_o");
}

// Mid-time of the first event whose phoneme maps to `viseme` (with strength 1).
double MiddleOf(const SpeechTrack& track, const std::string& viseme) {
  for (const auto& p : track.phonemes) {
    const VisemeTarget v = VisemeOf(p.phoneme);
    if (v.viseme == viseme && v.strength >= 1.0) return 0.5 * (p.start + p.end);
  }
  ADD_FAILURE() << "no " << viseme << " phoneme";
  return 0;
}

TEST_F(SpeechTrackTest, EspeakSpeaksAudibleSpeechWithPhonemesCoveringIt) {
  const SpeechTrack track = SynthesizeSpeech({TextLine(0.5, "Hello, I am a virtual actor.")});
  const std::vector<float> samples = track.sound.Dense();
  ASSERT_GT(track.sound.sample_rate, 0);
  const auto start = static_cast<size_t>(0.5 * track.sound.sample_rate);
  ASSERT_GT(samples.size(), start + track.sound.sample_rate / 2);
  EXPECT_LT(Rms(samples, 0, start), 1e-6);  // silent before the line
  EXPECT_GT(Rms(samples, start, samples.size()), 0.01);
  EXPECT_NEAR(track.end_time, double(samples.size()) / track.sound.sample_rate, 1e-9);
  ASSERT_GT(track.phonemes.size(), 10u);
  EXPECT_GE(track.phonemes.front().start, 0.5);
  EXPECT_LT(track.phonemes.front().start, 0.55);
  EXPECT_NEAR(track.phonemes.back().end, track.end_time, 1e-3);
  for (size_t i = 0; i < track.phonemes.size(); ++i) {
    EXPECT_LT(track.phonemes[i].start, track.phonemes[i].end);
    if (i > 0) {
      EXPECT_NEAR(track.phonemes[i].start, track.phonemes[i - 1].end, 1e-9);
    }
  }
  for (float s : samples) ASSERT_LE(std::abs(s), 1.0f);
}

TEST_F(SpeechTrackTest, RateChangesTheLength) {
  SpeechLine slow = TextLine(0, "This sentence is spoken at two speeds.");
  SpeechLine fast = slow;
  slow.rate = 100;
  fast.rate = 300;
  EXPECT_GT(SynthesizeSpeech({slow}).end_time, 1.8 * SynthesizeSpeech({fast}).end_time);
}

TEST_F(SpeechTrackTest, MouthIsMoreOpenAtVowelsThanAtClosedConsonants) {
  for (const char* text : {"mama", "Bob", "Mop, papa."}) {
    const SpeechTrack track = SynthesizeSpeech({TextLine(0.2, text)});
    const double closed = MiddleOf(track, "mouth_m");
    double open = 0;
    for (const char* vowel : {"mouth_a", "mouth_o"}) {
      for (const auto& p : track.phonemes) {
        if (VisemeOf(p.phoneme).viseme == vowel && VisemeOf(p.phoneme).strength >= 1.0) {
          open = 0.5 * (p.start + p.end);
        }
      }
    }
    ASSERT_GT(open, 0) << text;
    const MouthShape at_open = MouthShapeAt(track, open);
    const MouthShape at_closed = MouthShapeAt(track, closed);
    EXPECT_GT(Opening(at_open), Opening(at_closed) + 0.5) << text;
    EXPECT_GT(Weight(at_closed, "mouth_m"), 0.5) << text;
  }
}

TEST_F(SpeechTrackTest, MouthShapeIsContinuousAndBounded) {
  const SpeechTrack track = SynthesizeSpeech(
      {TextLine(0.1, "Quick brown foxes leap; papa bob, mama!"), TextLine(4.0, "Whoa.")});
  std::vector<std::string> names(VisemeNames().begin() + 1, VisemeNames().end());
  MouthShape previous = MouthShapeAt(track, 0);
  double max_step = 0;
  for (double t = 0.001; t < track.end_time + 0.2; t += 0.001) {
    const MouthShape m = MouthShapeAt(track, t);
    ASSERT_GE(m.amount, 0);
    ASSERT_LE(m.amount, 1 + 1e-9);
    double sum = 0;
    for (const auto& [name, w] : m.visemes) {
      ASSERT_GT(w, 0) << name;
      ASSERT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
      sum += w;
    }
    ASSERT_NEAR(sum, m.amount, 1e-9);
    for (const auto& name : names) {
      max_step = std::max(max_step, std::abs(Weight(m, name) - Weight(previous, name)));
    }
    previous = m;
  }
  // Steepest blend: a full swing over the shortest shared window; 1 ms steps stay small.
  EXPECT_LT(max_step, 0.2);
  EXPECT_GT(max_step, 0.0);
  EXPECT_EQ(MouthShapeAt(track, 0.0).amount, 0);
  EXPECT_EQ(MouthShapeAt(track, track.end_time + 1).amount, 0);
  // Between the lines (the first ends before 3.5 s).
  ASSERT_GE(std::find_if(track.phonemes.begin(), track.phonemes.end(),
                         [](const PhonemeEvent& p) { return p.end > 3.5; })
                ->start,
            3.9);
  EXPECT_EQ(MouthShapeAt(track, 3.8).amount, 0);
}

// Lip sync: the mouth opening follows the voice's loudness, best at (about) no delay.
TEST_F(SpeechTrackTest, MouthOpeningFollowsTheVoiceEnergy) {
  const SpeechTrack track =
      SynthesizeSpeech({TextLine(0.3, "Hello, I am a virtual actor. My mouth moves when I speak."),
                        TextLine(5.0, "Papa bought a big map of Rome.")});
  const std::vector<float> samples = track.sound.Dense();
  const int window = track.sound.sample_rate / 100;  // 10 ms
  std::vector<double> energy, opening;
  for (size_t from = 0; from + window <= samples.size(); from += window) {
    energy.push_back(Rms(samples, from, from + window));
    opening.push_back(
        Opening(MouthShapeAt(track, (from + window / 2.0) / track.sound.sample_rate)));
  }
  int best_lag = 0;
  double best = -1;
  for (int lag = -15; lag <= 15; ++lag) {  // +-150 ms
    const double r = testing::LagCorrelation(energy, opening, lag);
    if (r > best) best = r, best_lag = lag;
  }
  RecordProperty("correlation", std::to_string(best));
  RecordProperty("lag_ms", std::to_string(best_lag * 10));
  EXPECT_GT(best, 0.5);
  EXPECT_LE(std::abs(best_lag), 4)
      << "best correlation " << best << " at " << best_lag * 10 << " ms";
  std::printf("energy/opening correlation %.3f at lag %d ms (at 0 ms: %.3f)\n", best, best_lag * 10,
              testing::LagCorrelation(energy, opening, 0));
}

TEST_F(SpeechTrackTest, OverlappingTextLinesAreAnErrorAtTheLaterLine) {
  SpeechLine second = TextLine(0.3, "Me too.");
  second.loc = FileLoc{"t.yaml", 7, 5};
  try {
    SynthesizeSpeech({TextLine(0, "I am saying something rather long."), second});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 7);
    EXPECT_NE(e.detail().find("still speaking"), std::string::npos) << e.what();
  }
}

TEST_F(SpeechTrackTest, RecordedWavAndTimingFileMakeTheTrack) {
  const int rate = 16000;
  std::vector<float> wav(rate);  // 1 s: a tone from 0.2 to 0.6 s
  for (int i = rate / 5; i < 3 * rate / 5; ++i) wav[i] = 0.25f * std::sin(0.3f * i);
  WriteWavMono((dir_ / "take.wav").string(), wav, rate);
  Write("take.txt", "# recorded take\n0.0 rest\n0.2 m\n0.3 mouth_a\n0.5 O:\n0.6 _\n");
  const auto lines = Parse(
      "speech:\n"
      "  - {time: 0.5, text: \"Hi.\"}\n"
      "  - {time: 2.0, audio: take.wav, timing: take.txt}\n");
  const SpeechTrack track = SynthesizeSpeech(lines);
  const std::vector<float> samples = track.sound.Dense();
  EXPECT_EQ(track.sound.sample_rate, rate);  // text resampled to the recording's rate
  EXPECT_NEAR(track.end_time, 3.0, 1e-9);
  // The recording's samples land at 2.0 s, within 16-bit rounding.
  for (int i = 0; i < rate; i += 97) {
    ASSERT_NEAR(samples[2 * rate + i], wav[i], 1.0 / 32767) << i;
  }
  EXPECT_GT(Rms(samples, rate / 2, rate), 0.01);  // the resampled text line
  // Shapes lead their sound by 20 ms.
  const MouthShape m = MouthShapeAt(track, 2.23);
  EXPECT_NEAR(Weight(m, "mouth_m"), 1.0, 1e-9);
  EXPECT_NEAR(Weight(MouthShapeAt(track, 2.38), "mouth_a"), 1.0, 1e-9);
  EXPECT_NEAR(Weight(MouthShapeAt(track, 2.53), "mouth_o"), 1.0, 1e-9);
  EXPECT_EQ(MouthShapeAt(track, 2.8).amount, 0);  // the final "_" is rest
  EXPECT_NEAR(track.phonemes.back().end, 3.0, 1e-9);
}

TEST(CombineWithSpeechTest, SpeechTakesItsShareAndKeepsTheRest) {
  MouthShape mouth;
  mouth.visemes = {{"mouth_a", 0.6}, {"mouth_m", 0.4}};
  mouth.amount = 1.0;
  const std::vector<std::string> actor = {"neutral", "smiling", "mouth_a", "mouth_o"};
  const auto mixed = CombineWithSpeech({{"smiling", 2.0}}, mouth, actor);
  // mouth_m is missing and has no near viseme the actor has: dropped, its share stays.
  double sum = 0, smiling = 0, open = 0;
  for (const auto& [name, w] : mixed) {
    sum += w;
    if (name == "smiling") smiling = w;
    if (name == "mouth_a") open = w;
    EXPECT_NE(name, "mouth_m");
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR(open, kSpeechShare * 0.6, 1e-12);
  EXPECT_NEAR(smiling, 1.0 - kSpeechShare * 0.6, 1e-12);
}

TEST(CombineWithSpeechTest, MissingVisemesUseTheNearestAvailable) {
  MouthShape mouth;
  mouth.visemes = {{"mouth_u", 0.5}, {"mouth_e", 0.5}};
  mouth.amount = 1.0;
  const auto mixed =
      CombineWithSpeech({{"neutral", 1.0}}, mouth, {"neutral", "mouth_o", "mouth_a"});
  ASSERT_EQ(mixed.size(), 3u);
  EXPECT_EQ(mixed[1].first, "mouth_o");
  EXPECT_EQ(mixed[2].first, "mouth_a");
  EXPECT_NEAR(mixed[0].second, 1 - kSpeechShare, 1e-12);
  // Silent: the keyframed expression, normalised, alone.
  const auto silent = CombineWithSpeech({{"neutral", 0.5}}, MouthShape{}, {"neutral"});
  ASSERT_EQ(silent.size(), 1u);
  EXPECT_NEAR(silent[0].second, 1.0, 1e-12);
}

TEST(VisemeTableTest, EnglishAndFallbacks) {
  EXPECT_EQ(VisemeOf("a").viseme, "mouth_a");
  EXPECT_EQ(VisemeOf("m").viseme, "mouth_m");
  EXPECT_EQ(VisemeOf("b").viseme, "mouth_m");
  EXPECT_EQ(VisemeOf("f").viseme, "mouth_f");
  EXPECT_EQ(VisemeOf("u:").viseme, "mouth_u");
  EXPECT_EQ(VisemeOf("O:").viseme, "mouth_o");
  EXPECT_EQ(VisemeOf("l").viseme, "mouth_l");
  EXPECT_EQ(VisemeOf("_:").viseme, "rest");
  EXPECT_EQ(VisemeOf("mouth_e").viseme, "mouth_e");
  EXPECT_EQ(VisemeOf("rest").strength, 0);
  // Not English mnemonics: by first letter.
  EXPECT_EQ(VisemeOf("y:").viseme, "mouth_e");
  EXPECT_EQ(VisemeOf("oe").viseme, "mouth_o");
  EXPECT_EQ(VisemeOf("B").viseme, "mouth_m");
}

TEST_F(SpeechTrackTest, OtherLanguagesGetMouthShapes) {
  SpeechLine line = TextLine(0, "Bonjour, je m'appelle Marie.");
  line.voice = "fr";
  const SpeechTrack track = SynthesizeSpeech({line});
  double most = 0;
  for (double t = 0; t < track.end_time; t += 0.01)
    most = std::max(most, MouthShapeAt(track, t).amount);
  EXPECT_GT(most, 0.7);
}

}  // namespace
}  // namespace omokage
