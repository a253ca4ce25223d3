// The built-in synthetic actor: a procedural 3D head rendered orthographically, whose
// true view and true feature points are known at every pose and expression. It is the
// out-of-the-box demo actor (`actor: builtin:synthetic`) and the ground truth for every
// quality number.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "actor/actor.h"
#include "geometry/pose.h"

namespace omokage {

/// Expression weights by name, e.g. {{"smiling", 0.5}, {"neutral", 0.5}}. Weights are
/// normalised to sum 1 (as the geometry engine does); mixing is linear in the
/// expressions' displacement fields, so weights outside [0, 1] extrapolate.
using ExpressionMix = std::vector<std::pair<std::string, double>>;

/// One photo of the synthetic actor.
struct SyntheticView {
  Pose pose;
  ExpressionMix expression;  ///< the photo is labelled with the largest-weight name
};

struct SyntheticActorOptions {
  int size = 512;                    ///< photos are size by size pixels
  std::vector<SyntheticView> views;  ///< empty: DefaultSyntheticViews()
};

/// The expressions the head can make, in this order (the first is neutral):
/// neutral, smiling, angry, surprised, mouth_a, mouth_e, mouth_o, mouth_u, mouth_m,
/// mouth_f, mouth_l, blink (the eyes closed), sad, afraid, disgusted, and eyes_left,
/// eyes_right, eyes_up, eyes_down (the eyes turned 15 deg in the picture). With smiling
/// (happiness), angry and surprised, the last three make the six basic emotions.
std::vector<std::string> SyntheticExpressionNames();

/// Each expression from two directions, like the paper's Fig. 6: yaw -30 deg with
/// pitch +5 deg, then yaw +30 deg with pitch -5 deg; neutral first, and neutral also
/// straight ahead tipped forward and back (pitch -25 deg, then +25 deg), and the eyes_*
/// expressions also straight ahead: 44 photos.
std::vector<SyntheticView> DefaultSyntheticViews();

/// Parses the `--views` syntax: comma-separated NAME:YAW:PITCH[:ROLL], degrees, e.g.
/// "neutral:-30:5,neutral:30:-5,smiling:-30:5,smiling:30:-5". Throws InputError on an
/// unknown name, a bad number or an empty list.
std::vector<SyntheticView> ParseSyntheticViews(const std::string& list);

/// The actor in memory: photos (size by size, BGR), their .pts, the shared mesh, the
/// stable points and their 3D reference coordinates. Deterministic: the same options
/// give bit-identical images and points. Throws InputError on bad options.
Actor MakeSyntheticActor(const SyntheticActorOptions& options = {});

/// MakeSyntheticActor() with default options, built once on first use (thread-safe).
const Actor& BuiltinSyntheticActor();

/// A true view of the head.
struct TrueView {
  cv::Mat image;            ///< CV_8UC3 BGR, size by size
  Eigen::MatrixX2d points;  ///< #P by 2, pixels: the exact projections of the feature points
  /// CV_8U, the person's matte: 255 where the view shows the person (skin, hair, eyes,
  /// mouth, ears, neck, shoulders; whatever is not background), 0 elsewhere. The
  /// feature-point mesh covers the person, so it is also where `frame` synthesizes.
  cv::Mat mask;
  /// CV_8U, the face region: 255 where the view shows the surface inside the front-facing
  /// triangles of the face's own points (the 100 of the face, without the lip band), 0
  /// elsewhere; where the face's quality is measured.
  cv::Mat face;
};

/// What RenderTrueView draws behind the person, alone, at size by size pixels (CV_8UC3
/// BGR): a synthesized view drawn over it differs from the true view only where either
/// shows the person.
cv::Mat TrueBackground(int size = 512);

/// Renders the head at `pose` with the expression mix (empty: neutral) at size by size
/// pixels, in the contract's pixel frame and angle convention. Throws InputError on an
/// unknown expression name, weights summing to ~0 or a size outside [16, 4096].
TrueView RenderTrueView(const Pose& pose, const ExpressionMix& expression, int size = 512);

/// Which feature points the true view at `pose` and `mix` shows (#P): nothing of the
/// head's 3D surface lies nearer the camera than the point, its z-buffer within one
/// pixel of it more than size/256 pixels nearer everywhere (docs/frame-data.md). Throws
/// as RenderTrueView.
std::vector<bool> TrueVisiblePoints(const Pose& pose, const ExpressionMix& expression,
                                    int size = 512);

/// The feature points (#P by 3, pixels, head frame at `size`) with the expression mix,
/// before any rotation; the stable points never move.
Eigen::MatrixX3d SyntheticFeaturePoints3d(const ExpressionMix& expression, int size = 512);

}  // namespace omokage
