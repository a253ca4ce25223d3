// Is a photo mirrored? A face detector labels a flipped photo's points as if it were
// not (its left eye is always the image's right one), so the points alone cannot tell;
// the picture can. Shading and marks are not symmetric (light comes from one side, hair
// parts on one side), so a photo that was flipped matches the others better when it is
// flipped back. Each photo's face is warped onto one symmetric shape, blurred so that
// only the broad shading counts, and correlated with the others' as it is and flipped.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace omokage {

/// The photo's point that is the mirror image of each point of the extended scheme
/// (68 iBUG points and the forehead arc, head_outline.h): e.g. 36 (right eye's outer
/// corner) ↔ 45 (left eye's outer corner), 30 (nose tip) ↔ 30.
const std::vector<int>& ExtendedMirrorPartner();

/// How much better photo i's face agrees with each other photo's when flipped, in
/// correlation of blurred grey levels: flipped minus as-is; about 0 for symmetric
/// lighting, clearly positive for a mirrored photo. #V by #V, diagonal 0.
///   images  #V, CV_8UC3 BGR
///   points  #V, each kExtendedPointCount by 2, pixels
Eigen::MatrixXd MirrorEvidence(const std::vector<cv::Mat>& images,
                               const std::vector<Eigen::MatrixX2d>& points);

/// The evidence above which one comparison votes "mirrored".
inline constexpr double kMirrorEvidence = 0.1;

}  // namespace omokage
