// The convex hull of points in the plane (Andrew's monotone chain), shared by the
// geometry that needs a shape's border or the region a set of directions covers.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace omokage {

/// The z of (a − o) × (b − o): > 0 when o → a → b turns counter-clockwise (y up), 0 when
/// the three lie on a line.
inline double Turn(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

/// Indices of the hull's corners, counter-clockwise (y up), without repeats or points on
/// an edge. One index for coinciding points, two for points on a line, none for none.
std::vector<int> ConvexHull(const std::vector<Eigen::Vector2d>& points);
/// The same for the rows of `points` (#P by 2).
std::vector<int> ConvexHull(const Eigen::MatrixX2d& points);

}  // namespace omokage
