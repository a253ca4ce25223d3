// Nods: the loudest vowels, apart from one another, become nods; quiet ones and
// consonants do not; each nod is a dip of the stated depth and length.
#include "speech/nods.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace omokage {
namespace {

constexpr int kRate = 16000;

// A track whose phonemes are (start, end, phoneme, amplitude of a 200 Hz tone).
struct Piece {
  double start, end;
  const char* phoneme;
  float amplitude;
};
SpeechTrack TrackOf(const std::vector<Piece>& pieces) {
  SpeechTrack track;
  track.sound.sample_rate = kRate;
  for (const Piece& p : pieces) {
    const auto first = static_cast<int64_t>(p.start * kRate);
    std::vector<float> samples(static_cast<size_t>((p.end - p.start) * kRate));
    for (size_t i = 0; i < samples.size(); ++i)
      samples[i] = p.amplitude * float(std::sin(2 * M_PI * 200 * double(i) / kRate));
    track.sound.Append(first, std::move(samples));
    track.phonemes.push_back({p.start, p.end, p.phoneme});
  }
  track.end_time = pieces.back().end;
  return track;
}

TEST(Nods, TheLoudVowelsApartFromOneAnotherNodAndTheQuietOnesDoNot) {
  const SpeechTrack track = TrackOf({
      {0.0, 0.1, "a", 0.5},   // stressed
      {0.1, 0.2, "s", 0.9},   // loud, but a consonant
      {0.3, 0.4, "@", 0.45},  // loud enough, but too near the first
      {0.9, 1.0, "i", 0.1},   // a quiet vowel
      {1.5, 1.6, "o", 0.5},   // stressed
      {2.5, 2.6, "u", 0.42},  // 0.84 of the loud level: stressed
  });
  EXPECT_EQ(StressedSyllables(track), (std::vector<double>{0.0, 1.5, 2.5}));
}

TEST(Nods, AVoiceWithoutVowelsNeverNods) {
  EXPECT_TRUE(StressedSyllables(TrackOf({{0.0, 0.2, "s", 0.5}, {0.3, 0.4, "m", 0.5}})).empty());
  EXPECT_TRUE(StressedSyllables(SpeechTrack{}).empty());
}

TEST(Nods, ANodDipsByItsDepthAndComesBack) {
  const std::vector<double> stresses = {1.0, 3.0};
  EXPECT_EQ(NodPitchAt(stresses, 0.85, 1), 0);
  EXPECT_NEAR(NodPitchAt(stresses, 1.1, 1), -kNodDegrees, 1e-12);  // the middle of the dip
  EXPECT_NEAR(NodPitchAt(stresses, 1.1, 2), -2 * kNodDegrees, 1e-12);
  EXPECT_LT(NodPitchAt(stresses, 0.95, 1), 0);
  EXPECT_EQ(NodPitchAt(stresses, 1.35, 1), 0);
  EXPECT_EQ(NodPitchAt(stresses, 2.0, 1), 0);
  EXPECT_NEAR(NodPitchAt(stresses, 3.1, 1), -kNodDegrees, 1e-12);
  EXPECT_EQ(NodPitchAt(stresses, 3.1, 0), 0);
  EXPECT_EQ(NodPitchAt({}, 1.1, 1), 0);
}

}  // namespace
}  // namespace omokage
