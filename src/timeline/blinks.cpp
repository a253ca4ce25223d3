#include "timeline/blinks.h"

#include <algorithm>
#include <cmath>

namespace omokage {
namespace {

constexpr double kPi = 3.14159265358979323846;

// SplitMix64: the same numbers on every platform and standard library (the std::
// distributions are not specified bit for bit), so a seed gives the same video anywhere.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Uniform in [0, 1) from 53 bits.
double Uniform(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// 0 -> 1 with zero speed at both ends: lids start and stop gently.
double Ease(double u) { return 0.5 - 0.5 * std::cos(kPi * std::clamp(u, 0.0, 1.0)); }

}  // namespace

double Blink::AmountAt(double time) const {
  const double t = time - start;
  if (t <= 0 || t >= closing + closed + opening) return 0;
  if (t < closing) return Ease(t / closing);
  if (t < closing + closed) return 1;
  return 1 - Ease((t - closing - closed) / opening);
}

AutoBlinks::AutoBlinks(std::uint64_t seed, double per_minute)
    : seed_(seed), slot_(60.0 / per_minute) {}

Blink AutoBlinks::InSlot(std::int64_t slot) const {
  std::uint64_t state = Mix(seed_ ^ Mix(static_cast<std::uint64_t>(slot)));
  auto next = [&] { return Uniform(state = Mix(state)); };
  // Durations as measured on people: about 100 ms down, a moment shut, 150 ms up.
  Blink b;
  b.closing = 0.085 + 0.035 * next();
  b.closed = 0.01 + 0.04 * next();
  b.opening = 0.13 + 0.06 * next();
  // Half the gap at each end of the slot keeps neighbours kMinBlinkGap apart.
  const double length = b.closing + b.closed + b.opening;
  const double earliest = slot * slot_ + 0.5 * kMinBlinkGap;
  const double latest = (slot + 1) * slot_ - 0.5 * kMinBlinkGap - length;
  b.start = earliest + std::max(0.0, latest - earliest) * next();
  return b;
}

std::vector<Blink> AutoBlinks::Between(double from, double to) const {
  std::vector<Blink> out;
  const auto first = static_cast<std::int64_t>(std::floor(std::max(from, 0.0) / slot_));
  for (std::int64_t slot = first; slot * slot_ <= to; ++slot) {
    const Blink b = InSlot(slot);
    if (b.start < kFirstBlinkAfter || b.end() < from || b.start > to) continue;
    out.push_back(b);
  }
  return out;
}

}  // namespace omokage
