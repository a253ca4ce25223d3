// Silhouette points beyond the photos' directions (docs/method.md, "Outline points are
// silhouettes"). An outline traced on each photo's matte is where the person's edge lay
// in that photo, not a point of the person: between the photos' directions the linear
// combination interpolates it well, beyond them it extrapolates the photos' differences
// (a moved arm, a matte that went astray) and shears the outline. So beyond the
// directions the photos cover, the outline is drawn as at the nearest covered direction:
// on the head it moves with the face, on the body (neck, shoulders) it stays put, the
// nearer the face the more it follows it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/pose.h"

namespace omokage {

/// Which feature points are silhouette points, by point index.
struct SilhouettePoints {
  std::vector<int> head;  ///< the head's outline (hair, crown, ears): moves with the face
  std::vector<int> body;  ///< the neck's and shoulders' outline: stays with the body
  bool empty() const { return head.empty() && body.empty(); }
};

/// The direction nearest `pose` among those the photos span: its (yaw, pitch) moved into
/// the convex hull of the photos' (yaw, pitch) (a segment for two photos), its roll kept.
/// `pose` itself when it lies inside.
Pose NearestCoveredPose(const std::vector<Pose>& photos, const Pose& pose);

/// The 2D affine map (least squares) that takes `from` to `to` (n by 2 each, n >= 3 not
/// all on a line), as a 2 by 3 matrix [A | t]: to ≈ from A^T + t^T.
Eigen::Matrix<double, 2, 3> FitAffine2D(const Eigen::MatrixX2d& from, const Eigen::MatrixX2d& to);

/// The silhouette points of `covered` (the synthesis at the nearest covered direction,
/// in the same frame as `wanted`) carried into `wanted` (the synthesis at the wanted
/// direction, #P by 2): head points by the affine motion of the face's border (the
/// other points' convex hull) from `covered` to `wanted`, body points by that motion
/// faded out with their distance from the face, over one face size. The other points
/// of `wanted` are kept.
Eigen::MatrixX2d CarrySilhouettes(const SilhouettePoints& silhouettes,
                                  const Eigen::MatrixX2d& covered, const Eigen::MatrixX2d& wanted);

}  // namespace omokage
