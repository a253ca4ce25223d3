#include "timeline/blinks.h"

#include <algorithm>
#include <cmath>

#include "timeline/seeded_random.h"

namespace omokage {
namespace {

constexpr double kPi = 3.14159265358979323846;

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
  std::uint64_t state = MixBits(seed_ ^ MixBits(static_cast<std::uint64_t>(slot)));
  auto next = [&] { return UniformOf(state = MixBits(state)); };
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
