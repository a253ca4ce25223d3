// The rough dense shape (all feature points in 3D) and the depth-reversal rule.
// Internal to src/geometry.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/camera_fit.h"
#include "geometry/face_geometry.h"

namespace omokage {

/// Least-squares 3D positions of all feature points from the given views with known
/// affine cameras: view - (its stable centroid) = camera (X - centroid).
///   views     indices into input.views (at least 2 directions)
///   cameras   per view of input.views: 2 by 3 (only those in `views` are used)
///   centroid  of the reference points, pixels
///   returns   #P by 3, pixels, reference frame
Eigen::MatrixX3d TriangulateAll(const GeometryInput& input, const std::vector<int>& views,
                                const std::vector<Projection23>& cameras,
                                const Eigen::RowVector3d& centroid);

/// The depth-reversal rule: a face bulges toward the camera, so the feature points
/// inside the 2D convex hull of a view are on average nearer (smaller Z) than the
/// points on the hull (the outline). True when `depth` agrees, or when no point is
/// inside the hull.
///   depth  #P, pixels, Z away from the camera of `view`
///   view   #P by 2, pixels
bool BulgesTowardCamera(const Eigen::VectorXd& depth, const Eigen::MatrixX2d& view);

/// Applies the mirror D = diag(1, 1, -1): reflects the reference and the dense shape
/// in depth about the reference centroid, and turns each rotation R into D R D (yaw
/// and pitch change sign, roll stays); image projections are unchanged.
void MirrorDepth(Eigen::MatrixX3d& reference, Eigen::MatrixX3d& dense,
                 std::vector<Eigen::Matrix3d>& rotations);

}  // namespace omokage
