// Recordings with their transcripts: espeak-ng's phonemes of the text, warped onto a
// take said by another voice at another speed, drive the mouth (docs/method.md,
// "Alignment").
#include "speech/alignment.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "recorded_take.h"
#include "speech/speech_track.h"
#include "speech/visemes.h"
#include "speech_test_util.h"

namespace omokage {
namespace {

using testing::Take;
double Weight(const MouthShape& m, const std::string& viseme) {
  for (const auto& [name, w] : m.visemes) {
    if (name == viseme) return w;
  }
  return 0;
}

class AlignmentTest : public SpeechTest {
 protected:
  // The speech track of a timeline whose one line is `take` (written as take.wav) with
  // `text`, starting at `time`; the line's voice is espeak-ng's en at its default rate.
  SpeechTrack AlignedTrack(const Take& take, const std::string& text, double time) const {
    take.Write((dir_ / "take.wav").string());
    const std::string yaml = "speech:\n  - {time: " + std::to_string(time) +
                             ", audio: take.wav, text: \"" + text + "\"}\n";
    return SynthesizeSpeech(Parse(yaml));
  }
};

TEST_F(AlignmentTest, PhonemesFollowAnotherVoiceAtAnotherSpeed) {
  const std::string text = "Please call Stella and ask her to bring these things with her.";
  Take take;
  take.Say(text, "en-us+f3", 140, 0.4).Silence(0.3);
  const SpeechTrack track = AlignedTrack(take, text, 2.0);
  ASSERT_EQ(track.sound.spans.size(), 1u);
  EXPECT_EQ(track.sound.spans[0].first, 2 * EspeakSampleRate());
  EXPECT_EQ(track.sound.spans[0].samples.size(), take.samples.size());  // the take itself
  size_t matched = 0;
  const double error = testing::MedianStartError(track.phonemes, take, 2.0, &matched);
  EXPECT_GT(matched, take.phonemes.size() * 7 / 10);
  EXPECT_LT(error, 0.060) << matched << " phonemes matched";
  // espeak-ng's own timing, unaligned, is far off: the take is slower and starts later.
  std::vector<PhonemeEvent> unaligned;
  const EspeakUtterance own = EspeakSpeak(text, "en", std::nullopt, std::nullopt);
  for (size_t k = 0; k < own.phonemes.size(); ++k) {
    unaligned.push_back(
        {2.0 + own.phonemes[k].start, 2.0 + own.phonemes[k].start + 0.01, own.phonemes[k].name});
  }
  EXPECT_GT(testing::MedianStartError(unaligned, take, 2.0, &matched), 0.15);
  // Sorted, not overlapping, within the take; and how well it matched is kept.
  for (size_t i = 0; i < track.phonemes.size(); ++i) {
    EXPECT_LT(track.phonemes[i].start, track.phonemes[i].end);
    EXPECT_GE(track.phonemes[i].start, 2.0);
    EXPECT_LE(track.phonemes[i].end, track.end_time + 1e-9);
    if (i > 0) {
      EXPECT_LE(track.phonemes[i - 1].end, track.phonemes[i].start + 1e-9);
    }
  }
  ASSERT_EQ(track.alignments.size(), 1u);
  EXPECT_EQ(track.alignments[0].loc.line, 2);
  EXPECT_LT(track.alignments[0].cost, AlignmentLimits().max_cost);
  EXPECT_LT(track.alignments[0].excess, AlignmentLimits().max_excess);
  EXPECT_GT(track.alignments[0].confidence, 0.05);
}

// Voices far from the aligned one (another synthesizer, a whisper) are not taken for
// other words: what refuses those is the order of the sounds, not their likeness.
TEST_F(AlignmentTest, VeryDifferentVoicesStillAlign) {
  const std::string text = "I would like a cup of coffee with milk, and maybe a muffin.";
  const EspeakUtterance reference = EspeakSpeak(text, "en", 175, std::nullopt);
  for (const char* voice : {"en-us+klatt4", "en+whisper"}) {
    Take take;
    take.Say(text, voice, 150, 0.3).Silence(0.2).Noise(20);
    const AlignedSpeech aligned =
        AlignToReference(take.samples, EspeakSampleRate(), reference, EspeakSampleRate(), "t");
    EXPECT_LT(aligned.excess, AlignmentLimits().max_excess / 2) << voice;
    size_t matched = 0;
    EXPECT_LT(testing::MedianStartError(aligned.phonemes, take, 0, &matched), 0.03) << voice;
    EXPECT_GT(matched, take.phonemes.size() / 2) << voice;
  }
}

TEST_F(AlignmentTest, MouthClosesOnTheRecordingsBilabials) {
  const std::string text = "My mother bought a big blue balloon for the baby.";
  Take take;
  take.Say(text, "en+f3", 130, 0.3).Silence(0.2);
  const double time = 0.5;
  const SpeechTrack track = AlignedTrack(take, text, time);
  // The phonemes both the take and the text have (espeak-ng drops a "b" of "big blue"
  // at one speed and not at another).
  int bilabials = 0, vowels = 0;
  for (const auto& [event, k] : testing::SamePhonemes(track.phonemes, take.phonemes)) {
    const VisemeTarget v = VisemeOf(take.phonemes[k].name);
    const double start = time + take.phonemes[k].start, end = time + take.End(k);
    if (v.viseme == "mouth_m") {
      double closed = 0;
      for (double t = start; t <= end; t += 0.005) {
        closed = std::max(closed, Weight(MouthShapeAt(track, t), "mouth_m"));
      }
      EXPECT_GT(closed, 0.5) << take.phonemes[k].name << " at " << start;
      ++bilabials;
    } else if ((v.viseme == "mouth_a" || v.viseme == "mouth_o") && v.strength >= 1 &&
               end - start > 0.06) {
      EXPECT_LT(Weight(MouthShapeAt(track, 0.5 * (start + end)), "mouth_m"), 0.3)
          << take.phonemes[k].name << " at " << start;
      ++vowels;
    }
  }
  EXPECT_GE(bilabials, 7);
  EXPECT_GE(vowels, 2);
}

TEST_F(AlignmentTest, SilenceInsideTheRecordingRestsTheMouth) {
  // Said as two phrases with a long pause the text does not mark, over noise at 20 dB.
  Take take;
  take.Say("Hello there", "en+m3", 160, 0.2).Silence(0.1);
  const double gap_start = double(take.samples.size()) / EspeakSampleRate();
  take.Silence(0.8);
  const size_t second = take.phonemes.size();
  take.Say("my good friend", "en+m3", 160).Silence(0.2).Noise(20);
  const double time = 1.0;
  const SpeechTrack track = AlignedTrack(take, "Hello there my good friend", time);
  for (double t = gap_start + 0.2; t < gap_start + 0.7; t += 0.01) {
    EXPECT_LT(MouthShapeAt(track, time + t).amount, 0.05) << t;
  }
  // The second phrase starts where it is said, not where the text's pace would put it.
  const PhonemeEvent* first_after = nullptr;
  for (const PhonemeEvent& e : track.phonemes) {
    if (e.start > time + gap_start + 0.3 && e.phoneme == take.phonemes[second].name) {
      first_after = &e;
      break;
    }
  }
  ASSERT_NE(first_after, nullptr);
  EXPECT_NEAR(first_after->start, time + take.phonemes[second].start, 0.05);
  EXPECT_GT(MouthShapeAt(track, time + take.phonemes[second + 1].start + 0.03).amount, 0.5);
}

// Linear interpolation of `in` from `from` Hz to `to` Hz (a test's stand-in for a file
// recorded at another rate).
std::vector<float> Resampled(const std::vector<float>& in, int from, int to) {
  std::vector<float> out;
  for (size_t i = 0;; ++i) {
    const double x = double(i) * from / to;
    const auto j = static_cast<size_t>(x);
    if (j + 1 >= in.size()) break;
    out.push_back(static_cast<float>(in[j] * (j + 1 - x) + in[j + 1] * (x - j)));
  }
  return out;
}

// Two recordings at different rates (8 kHz and espeak-ng's 22 050 Hz) in one timeline:
// the track is at 48 kHz, and both lines align on its clock.
TEST_F(AlignmentTest, RecordingsAtDifferentRatesAlignInOneTrack) {
  const std::string first = "Remember to meet me at the museum.";
  const std::string second = "Please call Stella and ask her to bring these things.";
  Take low, high;
  low.Say(first, "en-us+m1", 190, 0.25).Silence(0.2);
  high.Say(second, "en-us+f3", 150, 0.25).Silence(0.2);
  WriteWavMono((dir_ / "low.wav").string(), Resampled(low.samples, EspeakSampleRate(), 8000), 8000);
  high.Write((dir_ / "high.wav").string());
  const SpeechTrack track =
      SynthesizeSpeech(Parse("speech:\n  - {time: 0.5, audio: low.wav, text: \"" + first +
                             "\"}\n  - {time: 4, audio: high.wav, text: \"" + second + "\"}\n"));
  EXPECT_EQ(track.sound.sample_rate, 48000);
  ASSERT_EQ(track.alignments.size(), 2u);
  std::vector<PhonemeEvent> early, late;
  for (const PhonemeEvent& e : track.phonemes) (e.start < 4 ? early : late).push_back(e);
  size_t matched = 0;
  EXPECT_LT(testing::MedianStartError(early, low, 0.5, &matched), 0.04);
  EXPECT_GT(matched, low.phonemes.size() / 2);
  EXPECT_LT(testing::MedianStartError(late, high, 4, &matched), 0.04);
  EXPECT_GT(matched, high.phonemes.size() / 2);
}

TEST_F(AlignmentTest, ARecordingAtAnotherRateAligns) {
  // A 16 kHz take: the features' bands are in hertz, the same for both.
  Take take;
  take.Say("Remember to meet me at the museum.", "en-us+m1", 200, 0.25).Silence(0.2);
  const int hz = EspeakSampleRate();
  const std::vector<float> resampled = Resampled(take.samples, hz, 16000);
  const AlignedSpeech aligned = AlignToReference(
      resampled, 16000, EspeakSpeak("Remember to meet me at the museum.", "en", 175, std::nullopt),
      hz, "take.wav");
  size_t matched = 0;
  EXPECT_LT(testing::MedianStartError(aligned.phonemes, take, 0, &matched), 0.06);
  EXPECT_GT(matched, take.phonemes.size() / 2);
}

// A minute-long take with pauses between its sentences, aligned as one text: the warping
// is solved coarse to fine, in seconds and bounded memory, and stays on time throughout.
TEST_F(AlignmentTest, AMinuteAlignsInSecondsAndStaysOnTime) {
  const std::vector<std::string> sentences = {
      "The quick brown fox jumps over the lazy dog.",
      "My mother bought a big blue balloon for the baby.",
      "Please call Stella and ask her to bring these things with her from the store.",
      "When the sunlight strikes raindrops in the air, they act as a prism."};
  Take take;
  std::string text;
  while (double(take.samples.size()) / EspeakSampleRate() < 60) {
    for (const std::string& sentence : sentences) {
      take.Say(sentence, "en-us+f3", 150, 0.4);
      text += sentence + " ";
    }
  }
  take.Noise(20);
  const EspeakUtterance reference = EspeakSpeak(text, "en", 175, std::nullopt);
  const std::clock_t start = std::clock();  // this process's time: espeak-ng runs apart
  const AlignedSpeech aligned =
      AlignToReference(take.samples, EspeakSampleRate(), reference, EspeakSampleRate(), "take");
  const double seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
  EXPECT_LT(seconds, 10.0);
  size_t matched = 0;
  EXPECT_LT(testing::MedianStartError(aligned.phonemes, take, 0, &matched), 0.03);
  EXPECT_GT(matched, take.phonemes.size() * 7 / 10);
  // The last sentence is as well placed as the first: nothing drifts.
  std::vector<PhonemeEvent> tail(aligned.phonemes.end() - 30, aligned.phonemes.end());
  Take last;
  last.phonemes.assign(take.phonemes.end() - 30, take.phonemes.end());
  EXPECT_LT(testing::MedianStartError(tail, last, 0, &matched), 0.03);
  EXPECT_GT(matched, 15u);
}

// Bad takes: each an InputError that says why, never a silent fallback.
TEST_F(AlignmentTest, TakesThatCannotBeAlignedAreErrors) {
  const std::string text = "When the sunlight strikes raindrops in the air, they form a rainbow.";
  const EspeakUtterance reference = EspeakSpeak(text, "en", 175, std::nullopt);
  const int hz = EspeakSampleRate();
  const auto error = [&](const std::vector<float>& samples, const EspeakUtterance& ref) {
    try {
      AlignToReference(samples, hz, ref, hz, "take.wav");
    } catch (const InputError& e) {
      EXPECT_TRUE(e.loc().file.empty());  // the caller names the line
      return e.detail();
    }
    ADD_FAILURE() << "aligned";
    return std::string();
  };
  EXPECT_NE(error(std::vector<float>(3 * hz, 0.0f), reference).find("no speech"),
            std::string::npos);
  Take noise;
  noise.Silence(3);
  std::mt19937 random(3);
  std::normal_distribution<float> white(0, 0.05f);
  for (float& s : noise.samples) s = white(random);
  EXPECT_NE(error(noise.samples, reference).find("no speech"), std::string::npos);
  Take take;
  take.Say(text, "en-us+f3", 150, 0.2);
  std::vector<float> cut(take.samples.begin(), take.samples.begin() + hz * 2 / 5);  // 0.2 s said
  EXPECT_NE(error(cut, reference).find("within a factor of 3"), std::string::npos);
  EXPECT_NE(error(take.samples, EspeakSpeak("...", "en", 175, std::nullopt))
                .find("nothing espeak-ng says"),
            std::string::npos);
  // A take of other words of about the same length matches badly.
  Take other;
  other.Say("Please call Stella and ask her to bring these things with her from the store.",
            "en-us+f3", 160, 0.2);
  EXPECT_NE(error(other.samples, reference).find("does not sound like the text"),
            std::string::npos);
}

// Debian's real LibriVox takes (pocketsphinx-testdata), a human reader against espeak-ng's
// reference: a take with its own transcript aligns, the same take with another take's
// transcript is refused (docs/performance.md, "Alignment: a recording and its transcript").
TEST_F(AlignmentTest, ARealTakeAlignsToItsTranscriptAndNotToAnothers) {
  const std::string dir = "/usr/share/pocketsphinx/test/data/librivox/";
  const std::string own = dir + "sense_and_sensibility_01_austen_64kb-0930.wav";
  const std::string other = dir + "sense_and_sensibility_01_austen_64kb-0920.wav";
  if (!std::filesystem::exists(own)) GTEST_SKIP() << "install pocketsphinx-testdata";
  const std::string text = "he might even have been made amiable himself";
  const SpeechTrack track =
      SynthesizeSpeech(Parse("speech:\n  - {time: 0, audio: " + own + ", text: " + text + "}\n"));
  ASSERT_EQ(track.alignments.size(), 1u);
  std::printf("own transcript: cost %.2f, excess %.2f, confidence %.2f\n", track.alignments[0].cost,
              track.alignments[0].excess, track.alignments[0].confidence);
  EXPECT_GT(track.alignments[0].confidence, 0);
  int closures = 0;  // m of "might", "made", "himself"; b of "been"
  for (const PhonemeEvent& e : track.phonemes) closures += VisemeOf(e.phoneme).viseme == "mouth_m";
  EXPECT_GE(closures, 4);
  // The other take opens after 0.28 s of the room's hush, into which espeak-ng's en-us
  // warps the text's first sounds ("had"): the mouth rests there all the same.
  const SpeechTrack other_track =
      SynthesizeSpeech(Parse("speech:\n  - {time: 0, audio: " + other +
                             ", voice: en-us, text: had he married a more a amiable woman he might "
                             "have been made still more "
                             "respectable than he was}\n"));
  for (double t = 0.02; t < 0.2; t += 0.01) {
    EXPECT_EQ(MouthShapeAt(other_track, t).amount, 0) << t;
  }
  EXPECT_GT(MouthShapeAt(other_track, 0.47).amount, 0.3);  // the i: of "he"
  try {
    SynthesizeSpeech(Parse("speech:\n  - {time: 0, audio: " + other + ", text: " + text + "}\n"));
    ADD_FAILURE() << "another take's transcript aligned";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not sound like the text"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace omokage
