// The engine's synthesis of the built-in actor set beside the actor's true view: the
// quality test's measurement and the picture of it in docs/performance.md.
#pragma once

#include <opencv2/core.hpp>

#include "engine/face_engine.h"
#include "synthetic/synthetic_actor.h"

namespace omokage {

struct TruthComparison {
  TrueView truth;
  cv::Mat synthesized;  ///< the engine's person over the true view's background
  cv::Mat coverage;     ///< CV_8U 0/255: where the synthesized person covers more than half
  /// dB, colour, over the face (truth.face), with the person drawn over the true view
  /// itself (the paper's Fig. 4), so that only the face's own pixels count
  double psnr = 0;
  double ssim = 0;         ///< mean SSIM (grey, 11x11 Gaussian window, sigma 1.5) there
  double person_psnr = 0;  ///< dB, colour, over the true matte and the coverage together
  double matte_iou = 0;    ///< the coverage against the true matte: intersection / union
};

/// Synthesizes `actor` (the built-in one, through `engine`) at `pose` and `mix`, at the
/// size of its photos, over the background of the true view, and scores it against the
/// true view there. With a `gaze` (degrees, FaceRequest::gaze), the engine is asked for
/// it and the truth's eyeballs turn by it exactly.
TruthComparison CompareWithTruth(const Actor& actor, const FaceEngine& engine, const Pose& pose,
                                 const ExpressionMix& mix,
                                 const Eigen::Vector2d& gaze = Eigen::Vector2d::Zero());

}  // namespace omokage
