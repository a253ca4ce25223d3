// Tomasi-Kanade factorization under orthographic projection with the metric upgrade
// (method §3.2.1). Internal to src/geometry.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace omokage {

struct Factorization {
  /// cameraFromHead of each view, in the frame of view 0 (rotations[0] = identity).
  /// Up to the depth-reversal (mirror) ambiguity, which the caller resolves.
  std::vector<Eigen::Matrix3d> rotations;
  /// #N by 3, pixels: the points in the frame of view 0, centred on their centroid.
  Eigen::MatrixX3d shape;
  /// True when the views show only two distinct directions: two orthographic views fix
  /// shape and directions only up to a one-parameter family (depth scale against the
  /// angle between them); the depth was then chosen by kAssumedDepthRatio.
  bool depth_assumed = false;
};

/// For two views only: the member of the family whose RMS depth is this fraction of
/// the RMS distance from the centroid in the image (about right for eye corners,
/// nose tip, ear roots and chin of a face).
inline constexpr double kAssumedDepthRatio = 0.5;

/// Factorizes the points of F >= 2 views of one rigid set of N >= 4 points.
///   views  F of #N by 2, pixels, no NaN; translations are removed by centring each row
/// Throws InputError when the views do not show three dimensions.
Factorization FactorizeOrthographic(const std::vector<Eigen::MatrixX2d>& views);

}  // namespace omokage
