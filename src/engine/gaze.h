// Where the eyes look, relative to the head (docs/method.md, "Gaze"): an actor with photos
// of its eyes turned (the expressions eyes_left, eyes_right, eyes_up and eyes_down, each
// the eyes turned kGazeStep degrees without the head) mixes them in like any expression,
// by the gaze's share of that step.
#pragma once

#include <Eigen/Core>

#include "actor/actor.h"

namespace omokage {

/// How far the eyes are turned in the eyes_* photos, degrees.
inline constexpr double kGazeStep = 15;
/// How far the eyes turn at most: sideways, and up or down (degrees).
inline constexpr double kMaxGazeYaw = 25;
inline constexpr double kMaxGazePitch = 15;

/// The gaze expressions of an actor, -1 where it has none.
struct GazeExpressions {
  int left = -1, right = -1, up = -1, down = -1;  ///< irises toward that side of the picture
  /// What the eyes_* photos differ from only in the eyes: `neutral`, else the first.
  int open_expression = 0;

  /// Whether the actor can look sideways and up and down.
  bool can_look() const { return left >= 0 && right >= 0 && up >= 0 && down >= 0; }
};

GazeExpressions GazeExpressionsOf(const Actor& actor);

/// Geometry weights (#E) with the eyes turned by `gaze` (yaw, pitch; degrees): each
/// eyes_* photo's difference from the open expression added by the gaze's share of
/// kGazeStep (beyond it, extrapolated), so whatever else the face does stays. Unchanged
/// when the actor cannot look.
Eigen::VectorXd GazeGeometryWeights(const GazeExpressions& eyes, const Eigen::VectorXd& weights,
                                    const Eigen::Vector2d& gaze);
/// Texture weights (#E) with the eyes_* photos mixed in by the gaze's share of kGazeStep
/// (at most all of it).
Eigen::VectorXd GazeTextureWeights(const GazeExpressions& eyes, const Eigen::VectorXd& weights,
                                   const Eigen::Vector2d& gaze);

/// What `check`, `frame` and `render` say when a gaze is asked of an actor that cannot look.
inline constexpr char kNoGazeWarning[] =
    "the actor has no photos of its eyes turned (eyes_left, eyes_right, eyes_up, eyes_down), "
    "so its eyes look straight ahead: the gaze is ignored";

/// InputError unless `gaze` lies within ±kMaxGazeYaw, ±kMaxGazePitch.
void CheckGaze(const Eigen::Vector2d& gaze);

}  // namespace omokage
