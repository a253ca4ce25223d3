// Natural blinks (`blink: auto`, docs/contract.md "Timeline"): when the lids close and
// open, decided by the timeline's seed alone, so that every frame, still and `--frames`
// piece of one timeline shows the same blinks.
#pragma once

#include <cstdint>
#include <vector>

namespace omokage {

/// One blink: the lids close from `start` for `closing` seconds, stay shut for
/// `closed`, then open for `opening`.
struct Blink {
  double start = 0;
  double closing = 0.1;
  double closed = 0;
  double opening = 0.15;
  double end() const { return start + closing + closed + opening; }
  /// How closed the lids are at `time`: 0 open .. 1 closed.
  double AmountAt(double time) const;
};

/// Time is cut into slots of 60 / per_minute seconds, each holding one blink at a
/// place drawn from (seed, slot) alone: the blinks near any time are known without
/// looking at the rest, the rate is exact over a minute, and consecutive blinks are at
/// least kMinBlinkGap apart.
class AutoBlinks {
 public:
  AutoBlinks(std::uint64_t seed, double per_minute);

  /// The blinks that overlap [from, to], in time order.
  std::vector<Blink> Between(double from, double to) const;

 private:
  Blink InSlot(std::int64_t slot) const;
  std::uint64_t seed_;
  double slot_;  // seconds
};

/// Shortest time between one blink's end and the next one's start, seconds.
inline constexpr double kMinBlinkGap = 0.8;
/// No blink starts before this (a video's first frame, its thumbnail, shows open eyes).
inline constexpr double kFirstBlinkAfter = 0.4;

}  // namespace omokage
