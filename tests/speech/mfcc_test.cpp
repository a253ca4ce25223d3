// Speech features (docs/method.md, "Alignment"): finite, the same on every call, and
// telling sounds apart.
#include "speech/mfcc.h"

extern "C" {
#include <libavutil/mem.h>
}

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace omokage {
namespace {

std::vector<float> Tone(double hz, double seconds, int rate) {
  std::vector<float> s(static_cast<size_t>(seconds * rate));
  for (size_t i = 0; i < s.size(); ++i) {
    s[i] = static_cast<float>(0.3 * std::sin(2 * std::numbers::pi * hz * double(i) / rate));
  }
  return s;
}

// Blocks of the FFT's buffer sizes filled with NaN and freed: the next allocation of that
// size is likely one of them, so a buffer the transform reads before writing shows.
void DirtyTheHeap() {
  for (size_t floats : {514u, 1026u, 2050u}) {
    for (int k = 0; k < 4; ++k) {
      auto* p = static_cast<float*>(av_malloc(floats * sizeof(float)));
      for (size_t i = 0; i < floats; ++i) p[i] = std::numeric_limits<float>::quiet_NaN();
      av_free(p);
    }
  }
}

TEST(SpeechFeaturesTest, FiniteAndTheSameOnEveryCall) {
  std::vector<float> sound = Tone(300, 0.4, 22050);
  const std::vector<float> high = Tone(2500, 0.4, 22050);
  sound.insert(sound.end(), high.begin(), high.end());
  for (int rate : {16000, 22050, 48000}) {
    const SpeechFeatures first = ComputeSpeechFeatures(sound, rate, 5000);
    for (int run = 0; run < 5; ++run) {
      DirtyTheHeap();
      const SpeechFeatures again = ComputeSpeechFeatures(sound, rate, 5000);
      ASSERT_EQ(again.values.size(), first.values.size());
      for (size_t i = 0; i < again.values.size(); ++i) {
        ASSERT_TRUE(std::isfinite(again.values[i])) << rate << " Hz, value " << i;
        ASSERT_EQ(again.values[i], first.values[i]) << rate << " Hz, value " << i;
      }
    }
  }
}

TEST(SpeechFeaturesTest, FramesEveryTenMillisecondsAndSilenceMarked) {
  std::vector<float> sound(11025, 0.0f);  // 0.5 s of silence, then 0.5 s of a tone
  const std::vector<float> tone = Tone(440, 0.5, 22050);
  sound.insert(sound.end(), tone.begin(), tone.end());
  const SpeechFeatures f = ComputeSpeechFeatures(sound, 22050, 5000);
  EXPECT_EQ(f.Frames(), 98);  // 1 + (1 s - 25 ms) / 10 ms
  EXPECT_EQ(f.dims, 26);
  for (int t = 0; t < 45; ++t) EXPECT_TRUE(f.silent[t]) << t;
  for (int t = 52; t < f.Frames(); ++t) EXPECT_FALSE(f.silent[t]) << t;
  EXPECT_NEAR(Loudness(f.energy_db), 10 * std::log10(0.045), 0.5);  // a 0.3 sine's power
}

TEST(SpeechFeaturesTest, DifferentSoundsAreFartherApartThanOneSoundWithItself) {
  std::vector<float> sound = Tone(300, 0.5, 22050);
  const std::vector<float> high = Tone(3000, 0.5, 22050);
  sound.insert(sound.end(), high.begin(), high.end());
  const SpeechFeatures f = ComputeSpeechFeatures(sound, 22050, 5000);
  const auto distance = [&](int a, int b) {
    double sum = 0;
    for (int c = 0; c < f.dims; ++c) sum += std::pow(f.Row(a)[c] - f.Row(b)[c], 2);
    return std::sqrt(sum);
  };
  EXPECT_LT(distance(10, 30), 0.1 * distance(10, 80));  // both low / low against high
  EXPECT_LT(distance(70, 90), 0.1 * distance(30, 90));
}

}  // namespace
}  // namespace omokage
