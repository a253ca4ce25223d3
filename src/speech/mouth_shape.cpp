// Mouth shapes over time (coarticulation) and their mix with the keyframed expression.
#include <algorithm>
#include <cmath>

#include "speech/speech_track.h"
#include "speech/visemes.h"

namespace omokage {
namespace {

// Half-width of the blend across a phoneme boundary (seconds): the shape glides into the
// next over up to 80 ms, about the lips' travel time between two shapes.
constexpr double kBlend = 0.040;

// The lips reach a shape slightly before its sound is heard (anticipation): shapes are
// shown this much ahead of their phoneme's audio (seconds). Measured on espeak-ng speech,
// mouth opening correlates best with the voice's loudness at this lead.
constexpr double kLead = 0.020;

// C1 ramp from 0 at x <= 0 to 1 at x >= 1, with S(x) + S(1 - x) = 1.
double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// The lips stay shut this long for m, b and p at least (seconds). espeak-ng gives a
// stop's audible burst alone (30-80 ms), but the lips close before it: the closure is
// lengthened backwards, into the sound before, so that it shows in a 30 fps video.
constexpr double kMinClosure = 0.080;

bool IsClosure(const PhonemeEvent& p) { return VisemeOf(p.phoneme).viseme == "mouth_m"; }

// When event i's shape starts: a short closure moves back to kMinClosure before its end,
// taking at most half of the sound before it (and nothing from another closure).
double StartOf(const std::vector<PhonemeEvent>& e, size_t i) {
  if (!IsClosure(e[i]) || e[i].end - e[i].start >= kMinClosure) return e[i].start;
  double start = e[i].end - kMinClosure;
  if (i > 0) {
    if (IsClosure(e[i - 1])) return e[i].start;
    start = std::max(start, 0.5 * (e[i - 1].start + e[i - 1].end));
  }
  return std::min(start, e[i].start);
}

// When event i's shape ends: where a lengthened closure after it begins, at the latest.
double EndOf(const std::vector<PhonemeEvent>& e, size_t i) {
  if (i + 1 < e.size()) return std::min(e[i].end, StartOf(e, i + 1));
  return e[i].end;
}

// Events closer than this are one stream: the gap is closed at its middle and they share
// a blend, so their bumps sum to 1 there. Farther apart, each rises or falls on its own.
constexpr double kJoinGap = 2 * kBlend;

// The interval an event occupies after closing small gaps to its neighbours (seconds).
struct Span {
  double start;
  double end;
  bool joined_left;
  bool joined_right;
};

Span SpanOf(const std::vector<PhonemeEvent>& e, size_t i) {
  const double start = StartOf(e, i), end = EndOf(e, i);
  Span s{start, end, false, false};
  if (i > 0 && start - EndOf(e, i - 1) < kJoinGap) {
    s.start = 0.5 * (EndOf(e, i - 1) + start);
    s.joined_left = true;
  }
  if (i + 1 < e.size() && StartOf(e, i + 1) - end < kJoinGap) {
    s.end = 0.5 * (end + StartOf(e, i + 1));
    s.joined_right = true;
  }
  return s;
}

double Length(const std::vector<PhonemeEvent>& e, size_t i) {
  const Span s = SpanOf(e, i);
  return s.end - s.start;
}

// Event i's bump at t: 0 far away, 1 inside, smooth ramps at both ends.
double Bump(const std::vector<PhonemeEvent>& e, size_t i, double t) {
  const Span s = SpanOf(e, i);
  const double half = 0.5 * (s.end - s.start);
  if (half <= 0) return 0;
  double r_left = std::min(kBlend, half);
  if (s.joined_left) r_left = std::min(r_left, 0.5 * Length(e, i - 1));
  double r_right = std::min(kBlend, half);
  if (s.joined_right) r_right = std::min(r_right, 0.5 * Length(e, i + 1));
  const double rise = SmoothStep((t - (s.start - r_left)) / (2 * r_left));
  const double fall = 1.0 - SmoothStep((t - (s.end - r_right)) / (2 * r_right));
  return rise * fall;
}

void Add(std::vector<std::pair<std::string, double>>& weights, const std::string& name, double w) {
  for (auto& [n, value] : weights) {
    if (n == name) {
      value += w;
      return;
    }
  }
  weights.emplace_back(name, w);
}

bool Has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The viseme the actor shows for `viseme`: itself, else the nearest it has, else "".
std::string Available(const std::string& viseme, const std::vector<std::string>& actor) {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> kNearest = {
      {"mouth_a", {"mouth_e", "mouth_o"}},
      {"mouth_e", {"mouth_a", "mouth_l"}},
      {"mouth_o", {"mouth_u", "mouth_a"}},
      {"mouth_u", {"mouth_o"}},
      {"mouth_m", {"mouth_f"}},
      {"mouth_f", {"mouth_m", "mouth_e"}},
      {"mouth_l", {"mouth_e", "mouth_a"}},
  };
  if (Has(actor, viseme)) return viseme;
  for (const auto& [name, nearest] : kNearest) {
    if (name != viseme) continue;
    for (const auto& candidate : nearest) {
      if (Has(actor, candidate)) return candidate;
    }
  }
  return "";
}

}  // namespace

const std::vector<std::string>& VisemeNames() {
  static const std::vector<std::string> kNames = {"rest",    "mouth_a", "mouth_e", "mouth_o",
                                                  "mouth_u", "mouth_m", "mouth_f", "mouth_l"};
  return kNames;
}

MouthShape MouthShapeAt(const SpeechTrack& track, double t) {
  MouthShape shape;
  const auto& e = track.phonemes;
  if (e.empty() || !std::isfinite(t)) return shape;
  t += kLead;
  // Only events whose (closed-gap) span lies within kBlend of t can have a bump there.
  auto first = std::lower_bound(e.begin(), e.end(), t - kBlend - kJoinGap,
                                [](const PhonemeEvent& p, double v) { return p.end < v; });
  for (size_t i = first - e.begin(); i < e.size() && StartOf(e, i) <= t + kBlend + kJoinGap; ++i) {
    const VisemeTarget target = VisemeOf(e[i].phoneme);
    if (target.viseme == "rest" || target.strength <= 0) continue;
    const double w = Bump(e, i, t) * target.strength * e[i].gain;
    if (w > 0) Add(shape.visemes, target.viseme, w);
  }
  for (const auto& [name, w] : shape.visemes) shape.amount += w;
  shape.amount = std::min(shape.amount, 1.0);
  return shape;
}

std::vector<std::pair<std::string, double>> CombineWithSpeech(
    const std::vector<std::pair<std::string, double>>& keyframed, const MouthShape& mouth,
    const std::vector<std::string>& actor_expressions) {
  std::vector<std::pair<std::string, double>> mapped;
  double amount = 0;
  for (const auto& [viseme, w] : mouth.visemes) {
    const std::string shown = Available(viseme, actor_expressions);
    if (shown.empty() || !(w > 0)) continue;
    Add(mapped, shown, w);
    amount += w;
  }
  amount = std::min(amount, 1.0);
  double sum = 0;
  for (const auto& [name, w] : keyframed) sum += w;
  const double normalise = sum > 1e-9 ? 1.0 / sum : 1.0;
  std::vector<std::pair<std::string, double>> result;
  for (const auto& [name, w] : keyframed) {
    Add(result, name, w * normalise * (1.0 - kSpeechShare * amount));
  }
  for (const auto& [name, w] : mapped) Add(result, name, kSpeechShare * w);
  return result;
}

}  // namespace omokage
