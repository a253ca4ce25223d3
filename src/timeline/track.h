// One interpolated channel of a timeline (an angle, the expression weights, framing...).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "timeline/easing.h"

namespace omokage {

/// A keyframe of one channel: the value it sets and how the segment starting here is eased.
struct TrackKey {
  double time = 0;        ///< seconds
  Eigen::VectorXd value;  ///< #D, the channel's dimension
  Easing ease;
};

/// Values between the keys that set a channel; held before the first and after the last.
///   eased   each segment goes from its start key to the next with the start key's easing
///   smooth  a monotone cubic (Fritsch-Carlson) through all keys, per component: velocity
///           is continuous at every key, zero at the first and last key (so it joins the
///           holds smoothly), and no component overshoots its neighbouring keys; a key
///           whose easing is `step` still holds its segment.
class Track {
 public:
  Track() = default;
  /// `keys` in strictly increasing time, all of one dimension.
  Track(std::vector<TrackKey> keys, bool smooth);

  bool empty() const { return keys_.empty(); }
  const std::vector<TrackKey>& keys() const { return keys_; }

  /// The value at `time` (seconds); #D. Must not be called on an empty track.
  Eigen::VectorXd At(double time) const;

 private:
  std::vector<TrackKey> keys_;
  bool smooth_ = false;
  std::vector<Eigen::VectorXd> tangents_;  // per key, #D, value per second (smooth only)
};

}  // namespace omokage
