// The extended point scheme of actors built from photos: dlib's 68 iBUG points, then a
// forehead arc that closes the head region above the brows, derived from the 68 alone
// so that it is placed the same way in every photo.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace omokage {

/// Forehead points added after the 68: over each jaw point 1..15, at its place along the
/// line through the jaw ends 0 and 16 (near the ear roots), a half ellipse above that
/// line whose height is set by the chin's depth below it.
inline constexpr int kForeheadPointCount = 15;
inline constexpr int kExtendedPointCount = 68 + kForeheadPointCount;

/// The 68 iBUG points followed by the forehead arc (from the subject's right temple,
/// image left, to the left temple).
///   ibug      68 by 2, pixels
///   returns   kExtendedPointCount by 2, pixels; rows 0..67 are `ibug` unchanged
Eigen::MatrixX2d ExtendIbugPoints(const Eigen::MatrixX2d& ibug);

/// Default representative points of the extended scheme: outer and inner eye corners
/// (36, 39, 42, 45), nose tip (30), chin (8). Not coplanar on a head.
const std::vector<int>& DefaultStablePoints();

/// An average face's 3D shape at the default stable points, in millimetres; head frame
/// X right, Y down, Z away from the camera; DefaultStablePoints() order.
///   returns  #S by 3, millimetres
Eigen::MatrixX3d AverageFaceStableMillimetres();

/// The average face scaled to a person: millimetres to pixels by the outer eye corners'
/// distance (36-45) in `frontal`, placed so that its X, Y centroid is that of the
/// photo's stable points (the head frame's origin where the contract wants it).
///   frontal  #P by 2, pixels: the extended points of the most frontal photo
///   returns  #S by 3, pixels, frontal frame
Eigen::MatrixX3d ScaledReference(const Eigen::MatrixX2d& frontal);

/// How far a photo is from frontal, from its points alone: the nose tip's offset from
/// the middle of the eye corners, relative to the eye-corner distance (0 = frontal).
double FrontalOffset(const Eigen::MatrixX2d& ibug);

}  // namespace omokage
