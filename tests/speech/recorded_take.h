// Takes for the alignment tests and benchmark (tools/bench_align): espeak-ng speech by
// another voice than the aligned one, standing in for a recording, with the true start
// of each of its phonemes. Header-only: the test build compiles *_test.cpp files only.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "speech/espeak_voice.h"
#include "speech/speech_track.h"
#include "speech/wav_file.h"

namespace omokage::testing {

/// Mono speech at EspeakSampleRate() and when each of its phonemes starts.
struct Take {
  std::vector<float> samples;
  std::vector<EspeakPhoneme> phonemes;  ///< seconds from the take's first sample

  /// Appends `seconds` of silence, then `text` said by `voice` at `rate` words a minute.
  Take& Say(const std::string& text, const std::string& voice, int rate, double seconds = 0) {
    const int hz = EspeakSampleRate();
    samples.resize(samples.size() + static_cast<size_t>(seconds * hz), 0.0f);
    const EspeakUtterance u = EspeakSpeak(text, voice, rate, std::nullopt);
    const double offset = double(samples.size()) / hz;
    for (const EspeakPhoneme& p : u.phonemes) phonemes.push_back({p.start + offset, p.name});
    samples.insert(samples.end(), u.samples.begin(), u.samples.end());
    return *this;
  }
  Take& Silence(double seconds) {
    samples.resize(samples.size() + static_cast<size_t>(seconds * EspeakSampleRate()), 0.0f);
    return *this;
  }
  /// White noise `snr_db` below the speech's mean power (from `seed`).
  Take& Noise(double snr_db, unsigned seed = 7) {
    double power = 0;
    size_t count = 0;
    for (float s : samples) {
      if (std::abs(s) > 1e-4f) {
        power += double(s) * s;
        ++count;
      }
    }
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(
        0, std::sqrt(power / std::max<size_t>(count, 1) / std::pow(10.0, snr_db / 10)));
    for (float& s : samples) s = static_cast<float>(std::clamp(s + noise(random), -1.0, 1.0));
    return *this;
  }
  void Write(const std::string& path) const { WriteWavMono(path, samples, EspeakSampleRate()); }
  /// The true end of phoneme k (the next one's start, or the take's end).
  double End(size_t k) const {
    return k + 1 < phonemes.size() ? phonemes[k + 1].start
                                   : double(samples.size()) / EspeakSampleRate();
  }
};

/// Pairs (event index, take phoneme index) of equal names in a least-edits match of the
/// two sequences: how a result's phonemes are compared with the take's true ones.
inline std::vector<std::pair<size_t, size_t>> SamePhonemes(
    const std::vector<PhonemeEvent>& events, const std::vector<EspeakPhoneme>& truth) {
  const size_t n = events.size(), m = truth.size();
  std::vector<std::vector<int>> cost(n + 1, std::vector<int>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) cost[i][0] = int(i);
  for (size_t j = 0; j <= m; ++j) cost[0][j] = int(j);
  const auto differ = [&](size_t i, size_t j) {
    return events[i].phoneme == truth[j].name ? 0 : 1;
  };
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      cost[i][j] = std::min(
          {cost[i - 1][j - 1] + differ(i - 1, j - 1), cost[i - 1][j] + 1, cost[i][j - 1] + 1});
    }
  }
  std::vector<std::pair<size_t, size_t>> pairs;
  for (size_t i = n, j = m; i > 0 && j > 0;) {
    if (cost[i][j] == cost[i - 1][j - 1] + differ(i - 1, j - 1)) {
      if (differ(i - 1, j - 1) == 0) pairs.emplace_back(i - 1, j - 1);
      --i;
      --j;
    } else if (cost[i][j] == cost[i - 1][j] + 1) {
      --i;
    } else {
      --j;
    }
  }
  std::reverse(pairs.begin(), pairs.end());
  return pairs;
}

/// Median of |event start - (offset + true start)| over the matched phonemes; `matched`
/// gets how many there were.
inline double MedianStartError(const std::vector<PhonemeEvent>& events, const Take& take,
                               double offset, size_t* matched) {
  std::vector<double> errors;
  for (const auto& [e, t] : SamePhonemes(events, take.phonemes)) {
    errors.push_back(std::abs(events[e].start - (offset + take.phonemes[t].start)));
  }
  *matched = errors.size();
  if (errors.empty()) return 1e9;
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  return errors[errors.size() / 2];
}

}  // namespace omokage::testing
