#include "speech/mouth_opening.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "speech/visemes.h"

namespace omokage {
namespace {

constexpr double kFrameSeconds = 0.01;
// Shorter runs join their neighbour: the lips cannot follow 10 ms changes.
constexpr size_t kMinRunFrames = 5;

// 0 for silence, else 1..3 by where the frame's dB lies between the threshold and the peak.
int OpeningLevel(double rms, double threshold, double peak) {
  if (rms < threshold) return 0;
  const double range = std::max(1e-9, std::log(peak / threshold));
  const double x = std::log(rms / threshold) / range;  // 0 at threshold, 1 at the peak
  if (x < 0.35) return 1;
  if (x < 0.7) return 2;
  return 3;
}

const char* MnemonicOfLevel(int level) {
  switch (level) {
    case 1:
      return "@";
    case 2:
      return "V";
    case 3:
      return "a";
    default:
      return "_";
  }
}

struct Run {
  size_t first;
  size_t end;
  int level;
};

std::vector<Run> RunsOf(const std::vector<int>& levels) {
  std::vector<Run> runs;
  for (size_t i = 0; i < levels.size(); ++i) {
    if (runs.empty() || runs.back().level != levels[i]) runs.push_back({i, i, levels[i]});
    runs.back().end = i + 1;
  }
  return runs;
}

// Short runs are absorbed by the run before them (the first by the one after).
std::vector<Run> WithoutShortRuns(const std::vector<Run>& runs) {
  std::vector<Run> kept;
  for (const Run& run : runs) {
    const bool is_short = run.end - run.first < kMinRunFrames;
    if (!kept.empty() && (is_short || kept.back().level == run.level)) {
      kept.back().end = run.end;
    } else {
      kept.push_back(run);
    }
  }
  if (kept.size() > 1 && kept[0].end - kept[0].first < kMinRunFrames) {
    kept[1].first = kept[0].first;
    kept.erase(kept.begin());
  }
  return kept;
}

}  // namespace

std::vector<double> LoudnessEnvelope(const std::vector<float>& samples, int rate) {
  const auto frame = static_cast<size_t>(std::max(1L, std::lround(rate * kFrameSeconds)));
  std::vector<double> envelope;
  envelope.reserve(samples.size() / frame + 1);
  for (size_t first = 0; first < samples.size(); first += frame) {
    const size_t end = std::min(samples.size(), first + frame);
    double sum = 0;
    for (size_t i = first; i < end; ++i) sum += double(samples[i]) * samples[i];
    envelope.push_back(std::sqrt(sum / double(end - first)));
  }
  return envelope;
}

double SilenceThreshold(const std::vector<double>& envelope) {
  if (envelope.empty()) return kSilentRms;
  std::vector<double> sorted = envelope;
  const auto tenth = sorted.begin() + static_cast<long>(sorted.size() / 10);
  std::nth_element(sorted.begin(), tenth, sorted.end());
  const double floor = *tenth;
  const double peak = *std::max_element(envelope.begin(), envelope.end());
  return std::max({2 * floor, 0.03 * peak, kSilentRms});
}

std::vector<Span> SilentSpans(const std::vector<float>& samples, int rate, double min_seconds) {
  const std::vector<double> envelope = LoudnessEnvelope(samples, rate);
  const double threshold = SilenceThreshold(envelope);
  const double seconds = double(samples.size()) / rate;
  std::vector<Span> spans;
  size_t first = 0;
  for (size_t i = 0; i <= envelope.size(); ++i) {
    if (i < envelope.size() && envelope[i] < threshold) continue;
    if (double(i - first) * kFrameSeconds >= min_seconds - 1e-9) {
      spans.push_back(
          {double(first) * kFrameSeconds, std::min(seconds, double(i) * kFrameSeconds)});
    }
    first = i + 1;
  }
  return spans;
}

std::vector<PhonemeEvent> MouthOpeningEvents(const std::vector<float>& samples, int rate) {
  const std::vector<double> envelope = LoudnessEnvelope(samples, rate);
  if (envelope.empty()) return {};
  const double threshold = SilenceThreshold(envelope);
  const double peak = *std::max_element(envelope.begin(), envelope.end());
  std::vector<int> levels(envelope.size());
  for (size_t i = 0; i < envelope.size(); ++i) {
    levels[i] = OpeningLevel(envelope[i], threshold, peak);
  }
  const double seconds = double(samples.size()) / rate;
  std::vector<PhonemeEvent> events;
  for (const Run& run : WithoutShortRuns(RunsOf(levels))) {
    const double start = double(run.first) * kFrameSeconds;
    const double end = std::min(seconds, double(run.end) * kFrameSeconds);
    if (end > start) events.push_back({start, end, MnemonicOfLevel(run.level)});
  }
  return events;
}

namespace {

// The loud level at a moment is read over this much on either side (seconds): enough to
// hold a few sentences' vowels, short enough to follow a recording whose level drifts (a
// speaker turning from the microphone).
constexpr double kLoudWindowSeconds = 5;
// The loud level: this share of the voiced frames in the window are quieter.
constexpr double kLoudPercentile = 0.9;
// The least gain of a phoneme heard in the voice: a mumbled one still moves the lips.
constexpr double kLeastGain = 0.2;
// Gains change at most this often (seconds): a long vowel swells and fades with its
// loudness, in steps the blend of mouth_shape.cpp smooths, as slow as the lips are
// (kMinRunFrames).
constexpr double kGainPieceSeconds = kMinRunFrames * kFrameSeconds;

// The loud level of the voice around frame `at`: the kLoudPercentile of the frames at or
// above `threshold` within kLoudWindowSeconds; `threshold` when there are none.
double LoudLevelAround(const std::vector<double>& envelope, double threshold, size_t at) {
  const auto window = static_cast<size_t>(kLoudWindowSeconds / kFrameSeconds);
  const size_t first = at > window ? at - window : 0;
  const size_t end = std::min(envelope.size(), at + window + 1);
  std::vector<double> voiced;
  for (size_t i = first; i < end; ++i) {
    if (envelope[i] >= threshold) voiced.push_back(envelope[i]);
  }
  if (voiced.empty()) return threshold;
  const auto nth = voiced.begin() + static_cast<long>(double(voiced.size() - 1) * kLoudPercentile);
  std::nth_element(voiced.begin(), nth, voiced.end());
  return *nth;
}

// Whether the loudness sets how far a phoneme's mouth goes: not for rests, nor for the
// lips' closures (m, b, p, f, v), which touch however loud the voice.
bool OpensWithLoudness(const std::string& phoneme) {
  const std::string viseme = VisemeOf(phoneme).viseme;
  return viseme != "rest" && viseme != "mouth_m" && viseme != "mouth_f";
}

// The RMS of `envelope`'s frames over [start, end) seconds; 0 for none.
double RmsOver(const std::vector<double>& envelope, double start, double end) {
  const auto first = static_cast<size_t>(std::max(0.0, std::floor(start / kFrameSeconds + 1e-9)));
  const size_t stop =
      std::min(envelope.size(), static_cast<size_t>(std::ceil(end / kFrameSeconds - 1e-9)));
  if (stop <= first) return 0;
  double energy = 0;
  for (size_t i = first; i < stop; ++i) energy += envelope[i] * envelope[i];
  return std::sqrt(energy / double(stop - first));
}

}  // namespace

std::vector<PhonemeEvent> ScaledByLoudness(const std::vector<PhonemeEvent>& events,
                                           const std::vector<float>& samples, int rate) {
  const std::vector<double> envelope = LoudnessEnvelope(samples, rate);
  if (envelope.empty()) return events;
  const double threshold = SilenceThreshold(envelope);
  std::vector<PhonemeEvent> scaled;
  for (const PhonemeEvent& e : events) {
    if (!OpensWithLoudness(e.phoneme)) {
      scaled.push_back(e);
      continue;
    }
    const int pieces = std::max(1, static_cast<int>((e.end - e.start) / kGainPieceSeconds));
    for (int k = 0; k < pieces; ++k) {
      PhonemeEvent piece = e;
      piece.start = e.start + (e.end - e.start) * k / pieces;
      piece.end = k + 1 == pieces ? e.end : e.start + (e.end - e.start) * (k + 1) / pieces;
      const auto middle = static_cast<size_t>(0.5 * (piece.start + piece.end) / kFrameSeconds);
      const double loud = LoudLevelAround(envelope, threshold, middle);
      piece.gain = std::clamp(RmsOver(envelope, piece.start, piece.end) / loud, kLeastGain, 1.0);
      scaled.push_back(piece);
    }
  }
  return scaled;
}

}  // namespace omokage
