#include "geometry/dense_shape.h"

#include <Eigen/SVD>
#include <algorithm>
#include <numeric>

#include "geometry/convex_hull.h"

namespace omokage {

Eigen::MatrixX3d TriangulateAll(const GeometryInput& input, const std::vector<int>& views,
                                const std::vector<Projection23>& cameras,
                                const Eigen::RowVector3d& centroid) {
  const Eigen::Index p = input.views[0].rows();
  const Eigen::VectorXi stable = Eigen::Map<const Eigen::VectorXi>(
      input.stable.data(), static_cast<Eigen::Index>(input.stable.size()));
  Eigen::MatrixXd stacked(2 * views.size(), 3);
  Eigen::MatrixXd rows(2 * views.size(), p);
  for (size_t k = 0; k < views.size(); ++k) {
    const Eigen::MatrixX2d& view = input.views[views[k]];
    const Eigen::RowVector2d stable_centroid = view(stable, Eigen::all).colwise().mean();
    stacked.middleRows<2>(2 * k) = cameras[views[k]];
    rows.middleRows<2>(2 * k) = (view.rowwise() - stable_centroid).transpose();
  }
  const Eigen::MatrixXd shape =
      Eigen::JacobiSVD<Eigen::MatrixXd>(stacked, Eigen::ComputeThinU | Eigen::ComputeThinV)
          .solve(rows);
  return shape.transpose().rowwise() + centroid;
}

bool BulgesTowardCamera(const Eigen::VectorXd& depth, const Eigen::MatrixX2d& view) {
  const std::vector<int> hull = ConvexHull(view);
  std::vector<bool> on_hull(view.rows(), false);
  for (int i : hull) on_hull[i] = true;
  double hull_sum = 0.0, inside_sum = 0.0;
  int inside = 0;
  for (Eigen::Index i = 0; i < view.rows(); ++i) {
    if (on_hull[i]) {
      hull_sum += depth(i);
    } else {
      inside_sum += depth(i);
      ++inside;
    }
  }
  if (inside == 0 || hull.empty()) return true;
  return inside_sum / inside < hull_sum / static_cast<double>(hull.size());
}

void MirrorDepth(Eigen::MatrixX3d& reference, Eigen::MatrixX3d& dense,
                 std::vector<Eigen::Matrix3d>& rotations) {
  const double centre = reference.col(2).mean();
  reference.col(2) = (2.0 * centre - reference.col(2).array()).matrix();
  dense.col(2) = (2.0 * centre - dense.col(2).array()).matrix();
  const Eigen::Matrix3d d = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  for (Eigen::Matrix3d& r : rotations) r = d * r * d;
}

}  // namespace omokage
