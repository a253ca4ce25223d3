// Aligns espeak-ng's en voice at 175 words per minute to "recordings" of the same text by
// other espeak-ng voices and rates, with white noise at 20 dB SNR, and compares each
// phoneme boundary with the time the recording's own voice reported for it.
//   bench_align [SNR_DB] [--show] [--voice=NAME@RATE]
// Prints, per voice and in all, the median and 90th-percentile boundary error (--show:
// also each boundary off by more than 50 ms) and the worst cost and excess (alignment.h),
// how takes aligned to other words fare (how many are refused, their lowest cost and
// excess), and the alignment's speed on a minute-long take with pauses between its
// sentences (one core: espeak-ng, features and warping run in turn). --voice takes the
// recordings with that one voice instead of the four.
// The numbers are in docs/performance.md, "Alignment".
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "recorded_take.h"
#include "speech/alignment.h"
#include "speech/espeak_voice.h"
#include "util/error.h"

namespace {

using omokage::EspeakPhoneme;
using omokage::EspeakUtterance;

const std::vector<std::string> kSentences = {
    "The quick brown fox jumps over the lazy dog.",
    "Peter Piper picked a peck of pickled peppers.",
    "She sells sea shells by the sea shore, but the shells she sells are surely seashells.",
    "My mother bought a big blue balloon for the baby.",
    "When the sunlight strikes raindrops in the air, they act as a prism and form a rainbow.",
    "Please call Stella and ask her to bring these things with her from the store.",
    "I would like a cup of coffee with milk, and maybe a muffin, please.",
    "Remember to meet me at the museum on Monday morning at nine.",
    "Mama bought a map.",
};

struct Voice {
  std::string name;
  int rate;
};
std::vector<Voice> kRecordingVoices = {
    {"en-us+f3", 140}, {"en+m3", 200}, {"en-gb-scotland", 160}, {"en-us+m1", 230}};
const Voice kAlignedVoice = {"en", 175};

using omokage::testing::Take;

// Pairs (reference index, take index) of equal phonemes in a minimal edit alignment.
std::vector<std::pair<size_t, size_t>> MatchedPhonemes(const std::vector<EspeakPhoneme>& a,
                                                       const std::vector<EspeakPhoneme>& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> cost(n + 1, std::vector<int>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) cost[i][0] = int(i);
  for (size_t j = 0; j <= m; ++j) cost[0][j] = int(j);
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const int same = a[i - 1].name == b[j - 1].name ? 0 : 1;
      cost[i][j] = std::min({cost[i - 1][j - 1] + same, cost[i - 1][j] + 1, cost[i][j - 1] + 1});
    }
  }
  std::vector<std::pair<size_t, size_t>> pairs;
  for (size_t i = n, j = m; i > 0 && j > 0;) {
    const int same = a[i - 1].name == b[j - 1].name ? 0 : 1;
    if (cost[i][j] == cost[i - 1][j - 1] + same) {
      if (same == 0) pairs.emplace_back(i - 1, j - 1);
      --i;
      --j;
    } else if (cost[i][j] == cost[i - 1][j] + 1) {
      --i;
    } else {
      --j;
    }
  }
  return pairs;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * double(v.size() - 1) + 0.5)];
}

struct Result {
  std::vector<double> errors;  // seconds
  double worst_cost = 0, worst_excess = 0;
  int refused = 0;  // takes of the right text that alignment refused
};

bool g_show = false;

// Aligns `text` to `take`, adding each matched boundary's error to `result`.
void Measure(const std::string& text, const Take& take, int rate, Result& result) {
  const EspeakUtterance reference =
      omokage::EspeakSpeak(text, kAlignedVoice.name, kAlignedVoice.rate, std::nullopt);
  omokage::AlignedSpeech aligned;
  try {
    aligned = omokage::AlignToReference(take.samples, rate, reference, rate, "take");
  } catch (const omokage::InputError& e) {
    std::printf("  refused: %s\n", e.what());
    ++result.refused;
    return;
  }
  result.worst_cost = std::max(result.worst_cost, aligned.cost);
  result.worst_excess = std::max(result.worst_excess, aligned.excess);
  for (const auto& [k, l] : MatchedPhonemes(reference.phonemes, take.phonemes)) {
    result.errors.push_back(std::abs(aligned.starts[k] - take.phonemes[l].start));
    if (g_show && result.errors.back() > 0.05) {
      std::printf("    %-6s after %-6s true %.3f aligned %.3f (ref %.3f)\n",
                  reference.phonemes[k].name.c_str(),
                  k > 0 ? reference.phonemes[k - 1].name.c_str() : "-", take.phonemes[l].start,
                  aligned.starts[k], reference.phonemes[k].start);
    }
  }
}

// Takes aligned to other words than they say: how many were refused, and the lowest
// cost and excess any of them had.
struct OtherWords {
  int takes = 0, refused = 0;
  double lowest_cost = INFINITY, lowest_excess = INFINITY;
};

void MeasureOtherWords(const std::string& text, const Take& take, int rate, OtherWords& result) {
  const EspeakUtterance reference =
      omokage::EspeakSpeak(text, kAlignedVoice.name, kAlignedVoice.rate, std::nullopt);
  ++result.takes;
  try {
    const omokage::AlignmentLimits none = {INFINITY, INFINITY}, limits;
    const omokage::AlignedSpeech a =
        omokage::AlignToReference(take.samples, rate, reference, rate, "take", none);
    result.lowest_cost = std::min(result.lowest_cost, a.cost);
    result.lowest_excess = std::min(result.lowest_excess, a.excess);
    if (a.cost > limits.max_cost || a.excess > limits.max_excess) ++result.refused;
  } catch (const omokage::InputError&) {
    ++result.refused;  // for its length or silence, before any cost
  }
}

void Report(const std::string& what, const Result& r) {
  std::printf(
      "%-28s %5zu boundaries  median %5.1f ms  p90 %5.1f ms  worst cost %.2f excess %.2f%s\n",
      what.c_str(), r.errors.size(), 1000 * Quantile(r.errors, 0.5), 1000 * Quantile(r.errors, 0.9),
      r.worst_cost, r.worst_excess,
      r.refused ? ("  (" + std::to_string(r.refused) + " refused)").c_str() : "");
}

}  // namespace

int main(int argc, char** argv) {
  double snr_db = 20;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--show") {
      g_show = true;
    } else if (std::string(argv[i]).rfind("--voice=", 0) == 0) {
      const std::string v = std::string(argv[i]).substr(8);
      kRecordingVoices = {{v.substr(0, v.find('@')), std::atoi(v.substr(v.find('@') + 1).c_str())}};
    } else {
      snr_db = std::atof(argv[i]);
    }
  }
  const int rate = omokage::EspeakSampleRate();
  Result all;
  OtherWords other_words;
  unsigned seed = 1;
  for (const Voice& voice : kRecordingVoices) {
    Result r;
    for (const std::string& sentence : kSentences) {
      Take take;
      take.Say(sentence, voice.name, voice.rate, 0.3).Silence(0.25).Noise(snr_db, seed++);
      Measure(sentence, take, rate, r);
      const size_t next = (&sentence - kSentences.data() + 1) % kSentences.size();
      MeasureOtherWords(kSentences[next], take, rate, other_words);
    }
    Report(voice.name + " @" + std::to_string(voice.rate), r);
    all.errors.insert(all.errors.end(), r.errors.begin(), r.errors.end());
    all.worst_cost = std::max(all.worst_cost, r.worst_cost);
    all.worst_excess = std::max(all.worst_excess, r.worst_excess);
    all.refused += r.refused;
  }
  Report("all sentences", all);
  const omokage::AlignmentLimits limits;
  std::printf(
      "other words: %d takes aligned to the next sentence's text, %d refused, "
      "lowest cost %.2f excess %.2f (accepted: cost up to %.2f, excess up to %.2f)\n",
      other_words.takes, other_words.refused, other_words.lowest_cost, other_words.lowest_excess,
      limits.max_cost, limits.max_excess);

  // A minute-long take: every sentence twice, each said apart with a pause after it, and
  // the whole text aligned at once.
  const Voice& voice = kRecordingVoices[0];
  Take take;
  std::string text;
  for (int round = 0; round < 2; ++round) {
    for (size_t i = 0; i < kSentences.size(); ++i) {
      const std::string& sentence = kSentences[(i * 4 + round) % kSentences.size()];
      take.Say(sentence, voice.name, voice.rate, 0.3 + 0.1 * double(i % 5));
      text += sentence + " ";
    }
  }
  take.Noise(snr_db, seed++);
  const double minutes = double(take.samples.size()) / rate / 60;
  Result paragraph;
  const auto start = std::chrono::steady_clock::now();
  Measure(text, take, rate, paragraph);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Report("minute take, " + voice.name, paragraph);
  const auto speak_start = std::chrono::steady_clock::now();
  omokage::EspeakSpeak(text, kAlignedVoice.name, kAlignedVoice.rate, std::nullopt);
  const double speaking =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - speak_start).count();
  std::printf(
      "speed: %.2f s to align %.2f min of audio (%.2f s per minute; espeak-ng's "
      "speech of the text %.2f s of it), SNR %.0f dB\n",
      seconds, minutes, seconds / minutes, speaking, snr_db);
  return 0;
}
