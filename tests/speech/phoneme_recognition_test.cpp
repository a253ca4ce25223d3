// Phonemes heard in recordings (speech/phoneme_recognition.h) and the mouth-opening model
// (speech/mouth_opening.h), on espeak-ng's voice and on PocketSphinx's real model files.
#include "speech/phoneme_recognition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "lag_correlation.h"
#include "speech/audio_file.h"
#include "speech/espeak_voice.h"
#include "speech/mouth_opening.h"
#include "speech/visemes.h"

namespace omokage {
namespace {

// The context-independent phones the model's mdef lists (its binary header names them
// as null-terminated strings, starting with the filler +NSN+).
std::vector<std::string> ModelPhones() {
  std::ifstream in(PocketSphinxModelDir() + "/en-us/mdef", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> phones;
  for (size_t at = bytes.find("+NSN+"); at != std::string::npos && at < bytes.size();) {
    const size_t end = bytes.find('\0', at);
    const std::string name = bytes.substr(at, end - at);
    if (name.empty() || name.find_first_not_of("+ABCDEFGHIJKLMNOPQRSTUVWXYZ") != std::string::npos)
      break;
    phones.push_back(name);
    at = end + 1;
  }
  return phones;
}

std::vector<float> At16k(const std::vector<float>& in, int rate) {
  std::vector<float> out(static_cast<size_t>(double(in.size()) * kRecognitionRate / rate));
  for (size_t i = 0; i < out.size(); ++i) {
    const double x = double(i) * rate / kRecognitionRate;
    const auto j = static_cast<size_t>(x);
    const double f = x - double(j);
    out[i] = static_cast<float>(in[j] * (1 - f) + (j + 1 < in.size() ? in[j + 1] : in[j]) * f);
  }
  return out;
}

void ExpectTiling(const std::vector<PhonemeEvent>& events, double seconds) {
  ASSERT_FALSE(events.empty());
  EXPECT_DOUBLE_EQ(events.front().start, 0);
  EXPECT_NEAR(events.back().end, seconds, 1e-9);
  for (size_t i = 0; i < events.size(); ++i) {
    EXPECT_GT(events[i].end, events[i].start) << i;
    if (i > 0) {
      EXPECT_DOUBLE_EQ(events[i].start, events[i - 1].end) << i;
    }
  }
}

TEST(PhonemeRecognitionTest, EveryPhoneOfTheModelHasAViseme) {
  ASSERT_TRUE(HavePocketSphinxModel()) << "install pocketsphinx-en-us (tools/install-deps.sh)";
  const std::vector<std::string> phones = ModelPhones();
  ASSERT_GE(phones.size(), 40u);
  std::set<std::string> visemes;
  for (const std::string& phone : phones) {
    const std::string mnemonic = EspeakOfArpabet(phone);
    const VisemeTarget v = VisemeOf(mnemonic);
    if (phone == "SIL" || phone[0] == '+') {
      EXPECT_EQ(v.viseme, "rest") << phone;
    } else {
      EXPECT_NE(v.viseme, "rest") << phone << " -> " << mnemonic;
      visemes.insert(v.viseme);
    }
  }
  EXPECT_EQ(visemes.size(), 7u);  // every mouth shape is reachable
  for (const char* lips : {"M", "B", "P"}) {
    EXPECT_EQ(VisemeOf(EspeakOfArpabet(lips)).viseme, "mouth_m");
  }
  for (const char* teeth : {"F", "V"})
    EXPECT_EQ(VisemeOf(EspeakOfArpabet(teeth)).viseme, "mouth_f");
  EXPECT_EQ(EspeakOfArpabet("XYZ"), "_");
}

TEST(PhonemeRecognitionTest, EnglishIsTheLanguagesOfEnglishTags) {
  for (const char* tag : {"en", "EN", "en-us", "en_GB", "en-029"}) {
    EXPECT_TRUE(IsEnglishLanguage(tag)) << tag;
  }
  for (const char* tag : {"e", "fr", "eng", "ena", "de-en", ""})
    EXPECT_FALSE(IsEnglishLanguage(tag)) << tag;
}

// Longer than one decoding piece (30 s): the pieces join into one tiling, and both halves
// hold speech, the lips among it.
TEST(PhonemeRecognitionTest, ALongTakeIsHeardInPiecesThatTileIt) {
  const EspeakUtterance spoken = EspeakSpeak(
      "Maybe the big brown bear will pop up by the pond, my friend. Please bring me a map "
      "of the old mill by the river bank before noon. We met a man who sells pumpkins, "
      "apples and plums at the market in the morning.",
      "en-us", 150, {});
  std::vector<float> samples;
  const std::vector<float> once = At16k(spoken.samples, EspeakSampleRate());
  while (samples.size() < size_t(40 * kRecognitionRate))
    samples.insert(samples.end(), once.begin(), once.end());
  const double seconds = double(samples.size()) / kRecognitionRate;
  const std::vector<PhonemeEvent> events = RecognisePhonemes(samples);
  ExpectTiling(events, seconds);
  int lips_first = 0, lips_last = 0;
  for (const PhonemeEvent& e : events) {
    if (VisemeOf(e.phoneme).viseme != "mouth_m") continue;
    (e.start < 30 ? lips_first : lips_last)++;
  }
  EXPECT_GT(lips_first, 5);
  EXPECT_GT(lips_last, 3);
}

// A render is the same every time (docs/contract.md): so is what is heard, dither and all.
TEST(PhonemeRecognitionTest, TheSameTakeIsHeardAlikeEveryTime) {
  const EspeakUtterance spoken = EspeakSpeak("Bob bought a pumpkin.", "en-us", {}, {});
  std::vector<float> samples(4000, 0.0f);  // digital silence first, which the dither covers
  const std::vector<float> voice = At16k(spoken.samples, EspeakSampleRate());
  samples.insert(samples.end(), voice.begin(), voice.end());
  const HeardTiming first = TimingFromAudio(samples, "en-us");
  const HeardTiming second = TimingFromAudio(samples, "en-us");
  ASSERT_GT(first.phonemes.size(), 5u);
  ASSERT_EQ(first.phonemes.size(), second.phonemes.size());
  for (size_t i = 0; i < first.phonemes.size(); ++i) {
    EXPECT_EQ(first.phonemes[i].phoneme, second.phonemes[i].phoneme) << i;
    EXPECT_EQ(first.phonemes[i].start, second.phonemes[i].start) << i;
    EXPECT_EQ(first.phonemes[i].end, second.phonemes[i].end) << i;
    EXPECT_EQ(first.phonemes[i].gain, second.phonemes[i].gain) << i;
  }
  EXPECT_EQ(first.phonemes.front().phoneme, "_");  // the leading silence rests
  EXPECT_GE(first.phonemes.front().end, 0.2);
  EXPECT_NE(first.note.find("phonemes recognised"), std::string::npos);
}

// Loud, quiet and silent stretches: rest in silence, a wider mouth the louder.
TEST(PhonemeRecognitionTest, MouthOpeningFollowsLoudnessAndRestsInSilence) {
  std::vector<float> samples;
  const auto tone = [&](double seconds, double amplitude) {
    for (int i = 0; i < int(seconds * kRecognitionRate); ++i)
      samples.push_back(
          static_cast<float>(amplitude * std::sin(2 * M_PI * 220 * i / kRecognitionRate)));
  };
  tone(0.3, 0), tone(0.4, 0.5), tone(0.3, 0), tone(0.4, 0.03), tone(0.3, 0);
  const std::vector<PhonemeEvent> events = MouthOpeningEvents(samples, kRecognitionRate);
  ExpectTiling(events, double(samples.size()) / kRecognitionRate);
  const auto at = [&](double t) {
    for (const PhonemeEvent& e : events) {
      if (t >= e.start && t < e.end) return VisemeOf(e.phoneme);
    }
    return VisemeTarget{};
  };
  EXPECT_EQ(at(0.15).viseme, "rest");
  EXPECT_EQ(at(0.5).viseme, "mouth_a");
  EXPECT_EQ(at(0.85).viseme, "rest");
  EXPECT_EQ(at(1.2).viseme, "mouth_a");
  EXPECT_GT(at(0.5).strength, at(1.2).strength);
  EXPECT_EQ(at(1.55).viseme, "rest");
}

// The open-mouth visemes' weights at t (bench_lipsync's Opening).
double OpeningAt(const SpeechTrack& track, double t) {
  double opening = 0;
  for (const auto& [name, w] : MouthShapeAt(track, t).visemes) {
    if (name == "mouth_a" || name == "mouth_e" || name == "mouth_o") opening += w;
  }
  return opening;
}

// The mean opening over [start, end) seconds, every 10 ms.
double MeanOpening(const SpeechTrack& track, double start, double end) {
  double sum = 0;
  int n = 0;
  for (double t = start; t < end; t += 0.01, ++n) sum += OpeningAt(track, t);
  return n > 0 ? sum / n : 0;
}

// The best correlation of the opening with the 10 ms loudness within +-40 ms.
double LoudnessCorrelation(const SpeechTrack& track, const std::vector<float>& samples) {
  const std::vector<double> loudness = LoudnessEnvelope(samples, kRecognitionRate);
  std::vector<double> opening;
  for (size_t i = 0; i < loudness.size(); ++i) {
    opening.push_back(OpeningAt(track, (double(i) + 0.5) * 0.01));
  }
  double best = -1;
  for (int lag = -4; lag <= 4; ++lag) {
    best = std::max(best, testing::LagCorrelation(loudness, opening, lag));
  }
  return best;
}

// A real reader (pocketsphinx-testdata's LibriVox take), then a pause of the recording's own
// background noise, then the same take at a third of its level: the mouth opens as far as
// the voice is loud, and shuts in the pause.
TEST(PhonemeRecognitionTest, ARealVoiceOpensTheMouthAsFarAsItIsLoud) {
  const std::string real =
      "/usr/share/pocketsphinx/test/data/librivox/sense_and_sensibility_01_austen_64kb-0880.wav";
  if (!std::filesystem::exists(real)) GTEST_SKIP() << "install pocketsphinx-testdata";
  const std::vector<float> take = ReadAudioMono(real, kRecognitionRate);
  const std::vector<double> envelope = LoudnessEnvelope(take, kRecognitionRate);
  const size_t frame = kRecognitionRate / 100;  // 10 ms
  size_t quietest = 0;                          // the start of its quietest 100 ms
  double least = INFINITY;
  for (size_t i = 0; i + 10 <= envelope.size(); ++i) {
    double energy = 0;
    for (size_t k = i; k < i + 10; ++k) energy += envelope[k] * envelope[k];
    if (energy < least) least = energy, quietest = i;
  }
  std::vector<float> samples = take;
  for (int k = 0; k < 8; ++k) {  // 0.8 s of pause
    samples.insert(samples.end(), take.begin() + long(quietest * frame),
                   take.begin() + long((quietest + 10) * frame));
  }
  for (float v : take) samples.push_back(v / 3);
  const double take_seconds = double(take.size()) / kRecognitionRate;

  SpeechTrack track;
  track.phonemes = TimingFromAudio(samples, "en").phonemes;
  ExpectTiling(track.phonemes, double(samples.size()) / kRecognitionRate);
  const double loud = MeanOpening(track, 0, take_seconds);
  const double quiet = MeanOpening(track, take_seconds + 0.8, 2 * take_seconds + 0.8);
  std::printf("mean opening: loud take %.3f, the same take at a third of its level %.3f\n", loud,
              quiet);
  EXPECT_GT(loud, 0.25);
  EXPECT_LT(quiet, 0.6 * loud);
  EXPECT_GT(quiet, 0.05);  // still talking
  for (double t = take_seconds + 0.2; t < take_seconds + 0.6; t += 0.01) {
    EXPECT_EQ(MouthShapeAt(track, t).amount, 0) << t;  // the pause rests
  }

  // The take alone: its opening follows its loudness better than the phones' own sizes do.
  SpeechTrack heard;
  heard.phonemes = TimingFromAudio(take, "en").phonemes;
  SpeechTrack unscaled = heard;
  for (PhonemeEvent& e : unscaled.phonemes) e.gain = 1;
  const double r = LoudnessCorrelation(heard, take);
  const double r_unscaled = LoudnessCorrelation(unscaled, take);
  std::printf("opening/loudness correlation %.3f (each phone at its viseme's size %.3f)\n", r,
              r_unscaled);
  EXPECT_GT(r, 0.6);
  EXPECT_GT(r, r_unscaled + 0.05);
}

// The gain of each piece is its loudness against the voice's loud level, in [0.2, 1];
// the lips' closures and the rests keep 1, and the pieces tile the events they cut.
TEST(PhonemeRecognitionTest, GainsFollowTheLoudnessOfEachPiece) {
  std::vector<float> samples;  // 200 Hz: two whole periods in each 10 ms frame
  const auto tone = [&](double seconds, double amplitude) {
    for (int i = 0; i < int(seconds * kRecognitionRate); ++i)
      samples.push_back(
          static_cast<float>(amplitude * std::sin(2 * M_PI * 200 * i / kRecognitionRate)));
  };
  tone(0.2, 0), tone(0.3, 0.5), tone(0.3, 0.25), tone(0.2, 0.5), tone(0.2, 0);
  const std::vector<PhonemeEvent> events = {
      {0, 0.2, "_"}, {0.2, 0.8, "a"}, {0.8, 1.0, "m"}, {1.0, 1.2, "_"}};
  const std::vector<PhonemeEvent> scaled = ScaledByLoudness(events, samples, kRecognitionRate);
  ExpectTiling(scaled, 1.2);
  const auto gain_at = [&](double t) {
    for (const PhonemeEvent& e : scaled) {
      if (t >= e.start && t < e.end) return e.gain;
    }
    return -1.0;
  };
  EXPECT_EQ(gain_at(0.1), 1);             // rest
  EXPECT_NEAR(gain_at(0.35), 1, 0.02);    // the loud half of the vowel
  EXPECT_NEAR(gain_at(0.65), 0.5, 0.02);  // its half as loud half
  EXPECT_EQ(gain_at(0.9), 1);             // m: the lips shut however loud
  EXPECT_GT(scaled.size(), events.size());
}

// Silence rests whatever was heard or aligned there; a closure may keep its shut lips.
TEST(PhonemeRecognitionTest, SilenceGatesEventsButMayKeepClosures) {
  std::vector<float> samples;
  const auto tone = [&](double seconds, double amplitude) {
    for (int i = 0; i < int(seconds * kRecognitionRate); ++i)
      samples.push_back(
          static_cast<float>(amplitude * std::sin(2 * M_PI * 200 * i / kRecognitionRate)));
  };
  tone(0.3, 0.5), tone(0.2, 0), tone(0.3, 0.5), tone(0.2, 0);
  const std::vector<PhonemeEvent> events = {{0, 0.3, "a"}, {0.3, 0.5, "b"}, {0.5, 1.0, "s"}};
  const auto at = [](const std::vector<PhonemeEvent>& gated, double t) {
    for (const PhonemeEvent& e : gated) {
      if (t >= e.start && t < e.end) return e.phoneme;
    }
    return std::string("none");
  };
  const std::vector<PhonemeEvent> gated = GatedBySilence(events, samples, kRecognitionRate);
  const std::vector<PhonemeEvent> kept = GatedBySilence(events, samples, kRecognitionRate, true);
  ExpectTiling(gated, 1.0);
  ExpectTiling(kept, 1.0);
  EXPECT_EQ(at(gated, 0.15), "a");
  EXPECT_EQ(at(gated, 0.4), "_");  // the silent closure rests
  EXPECT_EQ(at(kept, 0.4), "b");   // or keeps the lips shut
  EXPECT_EQ(at(gated, 0.65), "s");
  EXPECT_EQ(at(gated, 0.9), "_");  // the sound held into the silence after it rests
  EXPECT_EQ(at(kept, 0.9), "_");
}

TEST(PhonemeRecognitionTest, SilenceIsOneRestWithANote) {
  const HeardTiming heard = TimingFromAudio(std::vector<float>(8000, 0.0f), "en");
  ASSERT_EQ(heard.phonemes.size(), 1u);
  EXPECT_EQ(heard.phonemes[0].phoneme, "_");
  EXPECT_DOUBLE_EQ(heard.phonemes[0].end, 0.5);
  EXPECT_NE(heard.note.find("silent recording"), std::string::npos);
}

}  // namespace
}  // namespace omokage
