// The 2D triangle mesh shared by every photo of an actor.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace omokage {

/// Three point indices. The vertex order is the same in every photo, so the sign of a
/// triangle's area in the photos (where it faces the camera) tells its front side; a
/// view in which the sign is reversed sees its back.
using Triangle = std::array<int, 3>;
using TriangleMesh = std::vector<Triangle>;

/// Twice the signed area of triangle `t` at `points` (#P by 2, pixels): positive when its
/// vertices run clockwise on screen (image y points down), 0 when it is flat.
inline double SignedTriangleArea2(const Eigen::MatrixX2d& points, const Triangle& t) {
  const Eigen::RowVector2d ab = points.row(t[1]) - points.row(t[0]);
  const Eigen::RowVector2d ac = points.row(t[2]) - points.row(t[0]);
  return ab[0] * ac[1] - ab[1] * ac[0];
}

}  // namespace omokage
