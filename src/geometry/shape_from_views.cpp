#include "geometry/shape_from_views.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "geometry/camera_fit.h"
#include "geometry/pose.h"
#include "util/check.h"
#include "util/error.h"

namespace omokage {
namespace {

constexpr int kMaxRounds = 2000;
// Rounds stop when no point moved by more than this fraction of the shape's size.
constexpr double kSettled = 1e-10;
// Directions this far apart show a face's depth well above the marking noise.
constexpr double kWellApartDegrees = 10.0;

Eigen::MatrixX3d Centred(const Eigen::MatrixX3d& points) {
  return points.rowwise() - points.colwise().mean();
}

// The rotation R with b ≈ R a for the rows a of `from` and b of `to` (both centred),
// least squares, no reflection (Kabsch).
Eigen::Matrix3d RotationOnto(const Eigen::MatrixX3d& from, const Eigen::MatrixX3d& to) {
  const Eigen::Matrix3d h = from.transpose() * to;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1;
  return svd.matrixV() * d * svd.matrixU().transpose();
}

// The scaled orthographic camera nearest the affine fit of a centred view to the
// centred shape; the scale is the least-squares one for that rotation.
ViewCamera FitCamera(const Eigen::MatrixX3d& shape, const Eigen::MatrixX2d& view) {
  const Eigen::Matrix<double, 3, 2> affine_t =
      (shape.transpose() * shape).ldlt().solve(shape.transpose() * view);
  ViewCamera camera;
  camera.rotation = NearestRotation(affine_t.transpose());
  const Eigen::MatrixX2d projected = shape * camera.rotation.topRows<2>().transpose();
  camera.scale =
      (projected.array() * view.array()).sum() / std::max(projected.squaredNorm(), 1e-300);
  return camera;
}

// The least-squares shape for fixed cameras: per point, the views' back-projections and
// the prior's pull, one 3 by 3 system shared by every point (no point is missing).
Eigen::MatrixX3d SolveShape(const std::vector<Eigen::MatrixX2d>& views,
                            const std::vector<ViewCamera>& cameras, const Eigen::MatrixX3d& prior,
                            double prior_weight) {
  double mean_scale2 = 0;
  for (const ViewCamera& c : cameras) mean_scale2 += c.scale * c.scale / cameras.size();
  const double pull = prior_weight * mean_scale2;
  Eigen::Matrix3d normal = pull * Eigen::Matrix3d::Identity();
  Eigen::MatrixX3d right = pull * prior;
  for (size_t f = 0; f < views.size(); ++f) {
    const Eigen::Matrix<double, 2, 3> rows = cameras[f].rotation.topRows<2>();
    normal += cameras[f].scale * cameras[f].scale * rows.transpose() * rows;
    right += cameras[f].scale * views[f] * rows;
  }
  return right * normal.inverse();  // normal is symmetric
}

// How many cameras look from directions at least kWellApartDegrees from each other
// (greedily: each camera counts when it is that far from every one counted before).
int DistinctDirections(const std::vector<ViewCamera>& cameras) {
  std::vector<const ViewCamera*> counted;
  for (const ViewCamera& c : cameras) {
    bool apart = true;
    for (const ViewCamera* other : counted) {
      apart = apart && ViewingAngleDegrees(c.rotation, other->rotation) >= kWellApartDegrees;
    }
    if (apart) counted.push_back(&c);
  }
  return static_cast<int>(counted.size());
}

}  // namespace

ShapeFit FitShapeToViews(const std::vector<Eigen::MatrixX2d>& views, const Eigen::MatrixX3d& prior,
                         double prior_weight) {
  const Eigen::Index n = prior.rows();
  OMOKAGE_CHECK(!views.empty() && n >= 4 && prior_weight > 0,
                "FitShapeToViews needs a view, 4 or more points and a positive prior weight");
  std::vector<Eigen::MatrixX2d> centred(views.size());
  std::vector<Eigen::Vector2d> shifts(views.size());
  for (size_t f = 0; f < views.size(); ++f) {
    OMOKAGE_CHECK(views[f].rows() == n && views[f].allFinite(),
                  "FitShapeToViews: view " + std::to_string(f) + " does not match the prior");
    shifts[f] = views[f].colwise().mean().transpose();
    centred[f] = views[f].rowwise() - shifts[f].transpose();
  }
  const Eigen::MatrixX3d prior0 = Centred(prior);
  const double size = std::sqrt(prior0.squaredNorm() / n);
  Eigen::MatrixX3d shape = prior0;
  std::vector<ViewCamera> cameras(views.size());
  // First with the prior's full pull, which brings shape and cameras near the answer;
  // then with a tenth of it, so that the photos decide what they can with less bias
  // toward the average, while what they cannot decide (the two-direction family, the
  // depth of photos only a few degrees apart) still follows the prior, not the noise.
  const auto settle = [&](double pull) {
    Eigen::Matrix3d prior_turn = RotationOnto(prior0, shape);
    for (int round = 0; round < kMaxRounds; ++round) {
      for (size_t f = 0; f < views.size(); ++f) cameras[f] = FitCamera(shape, centred[f]);
      const Eigen::MatrixX3d aligned_prior = prior0 * prior_turn.transpose();
      const Eigen::MatrixX3d next = Centred(SolveShape(centred, cameras, aligned_prior, pull));
      prior_turn = RotationOnto(prior0, next);
      const double moved = (next - shape).rowwise().norm().maxCoeff();
      shape = next;
      if (moved < kSettled * size) break;
    }
  };
  settle(prior_weight);
  settle(0.1 * prior_weight);
  // Three directions well apart fix shape and directions by themselves (orthographic
  // structure from motion); then the prior keeps only the head frame, and exact views
  // give exact directions.
  if (DistinctDirections(cameras) >= 3) settle(1e-9 * prior_weight);
  for (size_t f = 0; f < views.size(); ++f) cameras[f] = FitCamera(shape, centred[f]);
  const Eigen::Matrix3d prior_turn = RotationOnto(prior0, shape);

  // Into the prior's frame: shape rows s = R h, so h = R^T s and the cameras gain R.
  ShapeFit fit;
  fit.shape = shape * prior_turn;
  double squared = 0;
  for (size_t f = 0; f < views.size(); ++f) {
    cameras[f].rotation = cameras[f].rotation * prior_turn;
    cameras[f].shift = shifts[f];
    const Eigen::MatrixX2d projected =
        cameras[f].scale * fit.shape * cameras[f].rotation.topRows<2>().transpose();
    squared += (projected - centred[f]).squaredNorm();
  }
  fit.cameras = std::move(cameras);
  fit.rms_residual = std::sqrt(squared / (n * views.size()));
  return fit;
}

}  // namespace omokage
