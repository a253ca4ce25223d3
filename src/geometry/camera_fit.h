// Small fits shared by the geometry engine: affine cameras, nearest rotations, flatness.
// Internal to src/geometry.
#pragma once

#include <Eigen/Core>

namespace omokage {

using Projection23 = Eigen::Matrix<double, 2, 3>;

/// How far from a plane a set of 3D points is: sigma3 / sigma1 of the centred points
/// (0 for points on a plane or a line, about 1 for a round cloud).
///   points  #N by 3, any unit
double Flatness(const Eigen::MatrixX3d& points);

/// Indices of the rows of `points` whose x and y are both finite.
///   points  #N by 2
Eigen::VectorXi VisibleRows(const Eigen::MatrixX2d& points);

/// The affine camera M (2 by 3, pixels per pixel) with
/// points - mean(points) ~ (reference - mean(reference)) M^T over the visible rows only,
/// by least squares; the means are over the visible rows too.
///   reference  #S by 3, pixels
///   points     #S by 2, pixels; NaN rows are skipped
/// Throws InputError when fewer than 4 rows are visible or they are nearly coplanar.
Projection23 FitAffineCamera(const Eigen::MatrixX3d& reference, const Eigen::MatrixX2d& points);

/// The rotation whose first two rows are nearest to a (possibly scaled, possibly
/// skewed) orthographic projection: the third row is the normalised cross product,
/// rows rescaled to their mean length, then orthonormalised by SVD (U V^T).
/// Throws InputError when the two rows are (nearly) parallel.
Eigen::Matrix3d NearestRotation(const Projection23& projection);

}  // namespace omokage
