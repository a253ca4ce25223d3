#include "geometry/camera_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "util/error.h"

namespace omokage {
namespace {

// Below this flatness the visible points cannot fix a camera (the fit would amplify
// marking noise more than 1000-fold); a nose tip in front of eye corners and ear roots
// gives ~0.3. The stricter check of the whole stable set is done once, at construction.
constexpr double kMinCameraFlatness = 1e-3;

}  // namespace

double Flatness(const Eigen::MatrixX3d& points) {
  if (points.rows() < 3) return 0.0;
  const Eigen::MatrixX3d centred = points.rowwise() - points.colwise().mean();
  // Singular values squared are the eigenvalues of the 3 by 3 scatter: cheaper than an
  // SVD of #N by 3, exact enough for a threshold of 1e-3 (coplanar points give ~1e-8).
  const Eigen::Matrix3d scatter = centred.transpose() * centred;
  const Eigen::Vector3d ev =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(ev(2) > 0.0)) return 0.0;
  return std::sqrt(std::max(ev(0), 0.0) / ev(2));
}

Eigen::VectorXi VisibleRows(const Eigen::MatrixX2d& points) {
  Eigen::VectorXi rows(points.rows());
  int count = 0;
  for (int i = 0; i < points.rows(); ++i) {
    if (std::isfinite(points(i, 0)) && std::isfinite(points(i, 1))) rows(count++) = i;
  }
  rows.conservativeResize(count);
  return rows;
}

Projection23 FitAffineCamera(const Eigen::MatrixX3d& reference, const Eigen::MatrixX2d& points) {
  const Eigen::VectorXi rows = VisibleRows(points);
  if (rows.size() < 4) {
    throw InputError("only " + std::to_string(rows.size()) +
                     " representative points are visible; at least 4, not coplanar, are "
                     "needed to find the head direction");
  }
  const Eigen::MatrixX3d q = reference(rows, Eigen::all);
  const Eigen::MatrixX2d x = points(rows, Eigen::all);
  if (Flatness(q) < kMinCameraFlatness) {
    throw InputError(
        "the visible representative points are nearly coplanar in 3D, so they cannot fix "
        "the head direction; mark a point off their plane (such as the nose tip)");
  }
  const Eigen::MatrixX3d qc = q.rowwise() - q.colwise().mean();
  const Eigen::MatrixX2d xc = x.rowwise() - x.colwise().mean();
  // Solve qc * M^T = xc for M^T (3 by 2).
  const Eigen::Matrix<double, 3, 2> mt = qc.colPivHouseholderQr().solve(xc);
  return mt.transpose();
}

Eigen::Matrix3d NearestRotation(const Projection23& projection) {
  const Eigen::Vector3d r0 = projection.row(0).transpose();
  const Eigen::Vector3d r1 = projection.row(1).transpose();
  const double scale = 0.5 * (r0.norm() + r1.norm());
  const Eigen::Vector3d normal = r0.cross(r1);
  if (!(scale > 0.0) || !(normal.norm() > 1e-9 * scale * scale)) {
    throw InputError(
        "a view's points do not determine a head direction (its projection is degenerate); "
        "check that the representative points are marked correctly");
  }
  Eigen::Matrix3d m;
  m.row(0) = r0.transpose() / scale;
  m.row(1) = r1.transpose() / scale;
  m.row(2) = normal.normalized().transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d rotation = svd.matrixU() * svd.matrixV().transpose();
  if (rotation.determinant() < 0.0) {
    // Only for badly skewed input: flip the weakest direction to stay a rotation.
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) = -u.col(2);
    rotation = u * svd.matrixV().transpose();
  }
  return rotation;
}

}  // namespace omokage
