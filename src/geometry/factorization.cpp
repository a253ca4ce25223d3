#include "geometry/factorization.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <string>

#include "geometry/camera_fit.h"
#include "util/error.h"

namespace omokage {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using RowVector6d = Eigen::Matrix<double, 1, 6>;

// Below this ratio of the metric system's smallest to largest singular value, the
// system has a null direction: the two-view family.
constexpr double kMetricNullRatio = 1e-7;

// Coefficients of a Q b^T in the unknowns (Q00, Q01, Q02, Q11, Q12, Q22) of symmetric Q.
RowVector6d MetricRow(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b) {
  RowVector6d row;
  row << a(0) * b(0), a(0) * b(1) + a(1) * b(0), a(0) * b(2) + a(2) * b(0), a(1) * b(1),
      a(1) * b(2) + a(2) * b(1), a(2) * b(2);
  return row;
}

Eigen::Matrix3d SymmetricFrom(const Vector6d& q) {
  Eigen::Matrix3d m;
  m << q(0), q(1), q(2), q(1), q(3), q(4), q(2), q(4), q(5);
  return m;
}

// A with A A^T = Q, for the nearest positive definite Q (eigenvalues clipped to a small
// floor). The eigen square root is used instead of a Cholesky factor: it differs only
// by a rotation, which the alignment to view 0 removes, and it cannot fail.
Eigen::Matrix3d CorrectionFrom(const Eigen::Matrix3d& q) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(q);
  const double top = std::max(eig.eigenvalues().maxCoeff(), 1e-300);
  const Eigen::Vector3d clipped = eig.eigenvalues().cwiseMax(1e-9 * top);
  return eig.eigenvectors() * clipped.cwiseSqrt().asDiagonal();
}

// Motion M = Mhat A (2F by 3) and shape S = A^-1 Shat, then each view's nearest
// rotation, all expressed in the frame of view 0.
Factorization Upgrade(const Eigen::MatrixX3d& motion_hat, const Eigen::Matrix3Xd& shape_hat,
                      const Eigen::Matrix3d& a) {
  const Eigen::MatrixX3d motion = motion_hat * a;
  const Eigen::Matrix3Xd shape = a.inverse() * shape_hat;
  const int views = static_cast<int>(motion.rows() / 2);
  Factorization result;
  result.rotations.resize(views);
  for (int f = 0; f < views; ++f) {
    result.rotations[f] = NearestRotation(motion.middleRows<2>(2 * f));
  }
  const Eigen::Matrix3d frame = result.rotations[0];
  for (Eigen::Matrix3d& r : result.rotations) r = r * frame.transpose();
  result.rotations[0].setIdentity();
  result.shape = (frame * shape).transpose();
  return result;
}

// RMS depth over RMS image distance from the centroid.
double DepthRatio(const Eigen::MatrixX3d& shape) {
  const double lateral = shape.leftCols<2>().norm();
  return lateral > 0.0 ? shape.col(2).norm() / lateral : 0.0;
}

// The two-view family Q(t) = Q0 + t N: scans t over a wide logarithmic range on both
// sides and keeps the positive definite member whose depth ratio is nearest the prior.
Factorization PickFromFamily(const Eigen::MatrixX3d& motion_hat, const Eigen::Matrix3Xd& shape_hat,
                             const Vector6d& q0, const Vector6d& null) {
  const double scale = std::max(q0.norm(), 1e-300);
  Factorization best;
  double best_miss = std::numeric_limits<double>::infinity();
  for (int k = -1; k <= 720; ++k) {
    // k = -1: t = 0; then t = +-scale * 10^e for e from -6 to 3.
    const double magnitude = k < 0 ? 0.0 : scale * std::pow(10.0, -6.0 + (k / 2) / 40.0);
    const double t = (k % 2 == 0) ? magnitude : -magnitude;
    const Eigen::Matrix3d q = SymmetricFrom(q0 + t * null);
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(q).eigenvalues();
    if (!(ev(0) > 1e-9 * ev(2))) continue;
    Factorization candidate = Upgrade(motion_hat, shape_hat, CorrectionFrom(q));
    const double ratio = DepthRatio(candidate.shape);
    if (!(ratio > 0.0)) continue;
    const double miss = std::abs(std::log(ratio / kAssumedDepthRatio));
    if (miss < best_miss) {
      best_miss = miss;
      best = std::move(candidate);
    }
  }
  if (best.rotations.empty())
    best = Upgrade(motion_hat, shape_hat, CorrectionFrom(SymmetricFrom(q0)));
  best.depth_assumed = true;
  return best;
}

}  // namespace

Factorization FactorizeOrthographic(const std::vector<Eigen::MatrixX2d>& views) {
  const int f_count = static_cast<int>(views.size());
  const int n = f_count > 0 ? static_cast<int>(views[0].rows()) : 0;
  const std::string no_depth =
      "the views of the representative points show no depth (all from one direction, or "
      "the points are coplanar); add a photo from a direction at least 10 degrees away";
  if (f_count < 2 || n < 4) throw InputError(no_depth);
  Eigen::MatrixXd w(2 * f_count, n);
  for (int f = 0; f < f_count; ++f) {
    w.middleRows<2>(2 * f) = views[f].transpose();
  }
  w.colwise() -= w.rowwise().mean();  // translation: centre every row on the centroid
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(w, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (!(sv(2) > 1e-9 * sv(0))) throw InputError(no_depth);
  const Eigen::Vector3d root = sv.head<3>().cwiseSqrt();
  const Eigen::MatrixX3d motion_hat = svd.matrixU().leftCols<3>() * root.asDiagonal();
  const Eigen::Matrix3Xd shape_hat = root.asDiagonal() * svd.matrixV().leftCols<3>().transpose();

  // Metric constraints per view: |m_x|^2 = |m_y|^2 = 1 (unit scale), m_x . m_y = 0.
  Eigen::MatrixXd g(3 * f_count, 6);
  Eigen::VectorXd h(3 * f_count);
  for (int f = 0; f < f_count; ++f) {
    const Eigen::RowVector3d mx = motion_hat.row(2 * f);
    const Eigen::RowVector3d my = motion_hat.row(2 * f + 1);
    g.row(3 * f) = MetricRow(mx, mx);
    g.row(3 * f + 1) = MetricRow(my, my);
    g.row(3 * f + 2) = MetricRow(mx, my);
    h.segment<3>(3 * f) << 1.0, 1.0, 0.0;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> metric(g, Eigen::ComputeThinU | Eigen::ComputeFullV);
  const Eigen::VectorXd& msv = metric.singularValues();
  if (!(msv(5) > kMetricNullRatio * msv(0))) {
    metric.setThreshold(kMetricNullRatio);
    const Vector6d q0 = metric.solve(h);
    return PickFromFamily(motion_hat, shape_hat, q0, metric.matrixV().col(5));
  }
  const Vector6d q = metric.solve(h);
  return Upgrade(motion_hat, shape_hat, CorrectionFrom(SymmetricFrom(q)));
}

}  // namespace omokage
