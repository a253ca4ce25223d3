// Idle motion (`idle:`, docs/contract.md "Timeline", docs/method.md "Idle motion"): the
// small sway of a living head, the rise and fall of breathing and the eyes' small
// saccades, added on top of the keyframed angles, framing and gaze. A function of the seed and the
// time alone, so every frame, still and `--frames` piece of one timeline moves alike.
#pragma once

#include <array>
#include <cstdint>

namespace omokage {

/// What idle motion adds at one instant.
struct IdleOffset {
  double yaw = 0, pitch = 0, roll = 0;  ///< degrees, added to the keyframed pose
  double rise = 0;  ///< breathing: the head's rise, a fraction of the frame height (up > 0)
  double gaze_yaw = 0, gaze_pitch = 0;  ///< saccades: degrees, added to the gaze
};

/// At amount 1 no offset ever exceeds these (the sums of the waves' amplitudes); over a
/// minute each channel comes within about 3/4 of its bound. They scale with the amount.
inline constexpr double kIdleYawPeak = 1.8;     ///< degrees
inline constexpr double kIdlePitchPeak = 1.2;   ///< degrees
inline constexpr double kIdleRollPeak = 0.9;    ///< degrees
inline constexpr double kIdleRisePeak = 0.003;  ///< of the frame height
/// At amount 1 no angle turns faster than this, degrees per second.
inline constexpr double kIdleMaxDegreesPerSecond = 2.0;
/// Saccades at amount 1: the eyes jump to a new point at most this far from where the
/// keyframes have them look (degrees), one jump in each slot of kSaccadeSlot seconds
/// (at least 0.4 slots apart), each over kSaccadeSeconds.
inline constexpr double kSaccadeYawPeak = 1.5;
inline constexpr double kSaccadePitchPeak = 1.0;
inline constexpr double kSaccadeSlot = 1.6;
inline constexpr double kSaccadeSeconds = 0.03;
/// The largest amount a timeline may ask for (5 sways the head by up to 9 degrees).
inline constexpr double kIdleMaxAmount = 5;

/// Each angle is a sum of three sinusoids with incommensurate periods of 4 to 20 s,
/// the breathing one of about 4 s; the seed sets every phase and stretches every period
/// by up to 15 % (10 % for breathing). Smooth in every derivative, never repeating
/// within a video. The saccades are drawn per slot of time from the seed and the slot's
/// number alone.
class IdleMotion {
 public:
  /// `amount` >= 0 scales every amplitude (1 natural, 0 none).
  IdleMotion(std::uint64_t seed, double amount);

  /// The offsets at `seconds`.
  IdleOffset At(double seconds) const;

 private:
  struct Wave {
    double amplitude = 0;
    double angular_frequency = 0;  // radians per second
    double phase = 0;              // radians
    double At(double seconds) const;
  };
  using Sway = std::array<Wave, 3>;
  static double SumAt(const Sway& waves, double seconds);

  /// The saccade of slot `k`: when it starts (seconds) and where it leaves the eyes.
  struct Saccade {
    double start = 0;
    double yaw = 0, pitch = 0;
  };
  Saccade SaccadeOf(std::int64_t k) const;

  Sway yaw_, pitch_, roll_;
  Wave breath_;
  std::uint64_t seed_ = 0;
  double amount_ = 0;
};

}  // namespace omokage
