#include "timeline/idle_motion.h"

#include <algorithm>
#include <cmath>

#include "timeline/seeded_random.h"

namespace omokage {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

// Amplitudes (degrees, summing to the channel's peak) and base periods (seconds): the
// slowest wave the largest, as a head at rest drifts more slowly than it trembles.
// Periods are far from small ratios of each other, so the sum does not repeat.
struct ChannelShape {
  std::array<double, 3> amplitude;
  std::array<double, 3> period;
};
constexpr ChannelShape kYaw{{0.8, 0.6, 0.4}, {14.7, 8.9, 5.3}};
constexpr ChannelShape kPitch{{0.5, 0.4, 0.3}, {12.3, 7.6, 4.7}};
constexpr ChannelShape kRoll{{0.4, 0.3, 0.2}, {16.9, 10.3, 6.1}};
constexpr double kBreathPeriod = 4.0;  // seconds: 15 breaths a minute, as at rest

// Draws from one seeded stream, in a fixed order (the same waves for a seed forever).
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : state_(MixBits(seed ^ 0x1d1e5eedull)) {}
  double Next() { return UniformOf(state_ = MixBits(state_)); }

 private:
  std::uint64_t state_;
};

}  // namespace

double IdleMotion::Wave::At(double seconds) const {
  return amplitude * std::sin(angular_frequency * seconds + phase);
}

double IdleMotion::SumAt(const Sway& waves, double seconds) {
  double sum = 0;
  for (const Wave& w : waves) sum += w.At(seconds);
  return sum;
}

IdleMotion::IdleMotion(std::uint64_t seed, double amount) : seed_(seed), amount_(amount) {
  Draws draws(seed);
  const auto wave = [&](double amplitude, double period, double stretch) {
    Wave w;
    w.amplitude = amount * amplitude;
    w.angular_frequency = kTwoPi / (period * (1 + stretch * (2 * draws.Next() - 1)));
    w.phase = kTwoPi * draws.Next();
    return w;
  };
  const auto sway = [&](const ChannelShape& shape) {
    Sway waves;
    for (size_t i = 0; i < waves.size(); ++i)
      waves[i] = wave(shape.amplitude[i], shape.period[i], 0.15);
    return waves;
  };
  yaw_ = sway(kYaw);
  pitch_ = sway(kPitch);
  roll_ = sway(kRoll);
  breath_ = wave(kIdleRisePeak, kBreathPeriod, 0.10);
}

IdleMotion::Saccade IdleMotion::SaccadeOf(std::int64_t k) const {
  if (k < 0) return {};  // before the video the eyes look where the keyframes say
  Draws draws(seed_ ^ MixBits(static_cast<std::uint64_t>(k) + 0x5acc4de5ull));
  Saccade s;
  s.start = (static_cast<double>(k) + 0.2 + 0.6 * draws.Next()) * kSaccadeSlot;
  s.yaw = amount_ * kSaccadeYawPeak * (2 * draws.Next() - 1);
  s.pitch = amount_ * kSaccadePitchPeak * (2 * draws.Next() - 1);
  return s;
}

IdleOffset IdleMotion::At(double seconds) const {
  IdleOffset out{SumAt(yaw_, seconds), SumAt(pitch_, seconds), SumAt(roll_, seconds),
                 breath_.At(seconds)};
  // The latest saccade begun by now, and the one before it, which it moves away from.
  std::int64_t k = static_cast<std::int64_t>(std::floor(seconds / kSaccadeSlot));
  if (SaccadeOf(k).start > seconds) --k;
  const Saccade now = SaccadeOf(k), before = SaccadeOf(k - 1);
  const double t = std::clamp((seconds - now.start) / kSaccadeSeconds, 0.0, 1.0);
  const double along = k < 0 ? 0 : t * t * (3 - 2 * t);
  out.gaze_yaw = before.yaw + along * (now.yaw - before.yaw);
  out.gaze_pitch = before.pitch + along * (now.pitch - before.pitch);
  return out;
}

}  // namespace omokage
