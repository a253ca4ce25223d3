// The state of a timeline at any time: every channel interpolated
// (docs/contract.md, "Timeline").
#pragma once

#include <Eigen/Core>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "timeline/blinks.h"
#include "timeline/idle_motion.h"
#include "timeline/timeline.h"
#include "timeline/track.h"

namespace omokage {

/// What one frame shows.
struct FrameState {
  Pose pose;                           ///< degrees
  Eigen::VectorXd expression_weights;  ///< #E in the actor's order, sums to 1
  int texture_expression = -1;         ///< -1: blend the textures; else that expression's only
  double scale = 1;                    ///< framing, 1 = the actor's photo fits the canvas
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();      ///< framing, output pixels
  Eigen::Vector3d background = Eigen::Vector3d::Zero();  ///< RGB 0..255
  double blink = 0;  ///< the lids, 0 open .. 1 closed: keyframed and natural blinks
  /// Where the eyes look relative to the head, (yaw, pitch) degrees, within the range
  /// they turn (engine/gaze.h).
  Eigen::Vector2d gaze = Eigen::Vector2d::Zero();
};
std::ostream& operator<<(std::ostream& os, const FrameState& state);

class TimelineSampler {
 public:
  /// Binds `timeline` to an actor's `expressions` (names, in the actor's order). Unknown
  /// expression or texture names are InputErrors at their file:line:col listing the
  /// known ones. Channels no keyframe sets: angles 0, the first expression at 1, blended
  /// texture, scale 1, offset 0, a dark grey background, open eyes (natural blinks
  /// unless the timeline says `blink: off`). Idle motion is added on top of the angles
  /// and the offset unless the timeline's idle amount is 0.
  TimelineSampler(const Timeline& timeline, std::vector<std::string> expressions);

  const Timeline& timeline() const { return timeline_; }
  const std::vector<std::string>& expressions() const { return expressions_; }

  /// The state at `seconds`: the keyframed channels, plus idle motion.
  FrameState At(double seconds) const;
  /// What idle motion adds at `seconds` (all zero with amount 0).
  IdleOffset IdleAt(double seconds) const;
  /// Expression weights at `seconds` (#E, sum 1): the one place per-frame weights come
  /// from, so that other sources (speech mouth shapes) can be mixed in here.
  Eigen::VectorXd ExpressionWeightsAt(double seconds) const;
  /// How closed the lids are at `seconds`: the keyframes' `blink` channel, and with
  /// `blink: auto` the natural blinks, which keep clear of the time between the first
  /// and the last keyframe that sets the channel. The larger of the two counts.
  double BlinkAt(double seconds) const;
  /// The natural blinks overlapping [from, to] that BlinkAt shows, in time order.
  std::vector<Blink> AutoBlinksBetween(double from, double to) const;

 private:
  Eigen::VectorXd WeightsOf(const Keyframe& key) const;
  int TextureOf(const Keyframe& key) const;

  const Timeline& timeline_;
  std::vector<std::string> expressions_;
  /// The gaze at `seconds` for a head at `pose` (with its idle motion, which the eyes
  /// make up for while they look into the lens), the idle motion's `saccade` added.
  Eigen::Vector2d GazeAt(double seconds, const Pose& pose, const Eigen::Vector2d& saccade) const;

  Track yaw_, pitch_, roll_, expression_, scale_, offset_, background_, blink_;
  Track gaze_;  // (yaw, pitch, c): c of the way toward looking into the lens
  std::optional<AutoBlinks> auto_blinks_;
  std::optional<IdleMotion> idle_;               // none with amount 0: the keyframes exactly
  std::vector<std::pair<double, int>> texture_;  // (time, texture_expression), step channel
};

}  // namespace omokage
