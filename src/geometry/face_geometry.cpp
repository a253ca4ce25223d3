// The geometry engine (docs/method.md, "Geometry"). Where the paper leaves a choice open:
//  - Translation: each expression's basis is [p1 p2 p3 1]; p_i come from the SVD of its
//    views' x and y rows after removing each row's mean, the constant column carries
//    the translation of the wanted view.
//  - Coefficients: least squares of the basis at the visible stable points against the
//    target, separately for x and y (eq 10-11), then mixed with weights normalised to
//    sum 1 (eq 14-15).
//  - Angles mode: the target is ProjectAboutCentroid(reference, pose).
//  - Residuals (beyond the paper): what an expression's three components cannot express
//    of its own photos (marking noise, the outline that slides over the face as it
//    turns, points that are not quite rigid) is added back, blended by the photos'
//    directions as the texture is: at a photo's own direction its points come back as
//    marked. Exact views have no residual.
//  - Directions: with a reference, each view's rotation is the nearest rotation to its
//    affine camera fitted to the reference (resection); without one, Tomasi-Kanade
//    factorization of the stable points over all views, in the frame of view 0.
#include "geometry/face_geometry.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "geometry/camera_fit.h"
#include "geometry/dense_shape.h"
#include "geometry/factorization.h"
#include "geometry/input_checks.h"
#include "util/error.h"

namespace omokage {
namespace {

// Views of one expression whose third principal component is below this fraction of the
// first show (numerically) one direction only. Two exact views 0.5 degrees apart of a
// face half as deep as wide give about sin(0.5°) * 0.5 ~ 4e-3, well above: that case
// still works exactly. Identical views give ~1e-16.
constexpr double kMinDirectionSpread = 1e-4;
// Residuals below this fraction of the views' extent are rounding, not marking.
constexpr double kNegligibleResidual = 1e-9;
// Views this many degrees apart (by their estimated directions) show the face's depth
// well above the marking noise of real photos. Views closer than that are still taken
// when their third component stands out of the noise that the fourth one measures by
// kMinNoiseGap (exact views, which have no noise, 0.5 degrees apart). The gap alone would
// refuse real photos far apart: points that slide over the face as it turns (the jaw
// line) or move with the expression's details make the fourth component large too.
constexpr double kMinViewSpreadDegrees = 3.0;
constexpr double kMinNoiseGap = 2.0;
// Below this flatness the stable points are coplanar (see Flatness): noise in marked
// photos gives truly coplanar points ~1e-3..1e-2, a face's nose tip against its eye
// corners and ear roots ~0.3.
constexpr double kMinStableFlatness = 1e-2;
// Run-time fits to a sample with hidden points accept flatter subsets (the fit is only
// over what is visible), but not degenerate ones.
constexpr double kMinVisibleFlatness = 1e-3;

std::vector<int> ViewsOf(const GeometryInput& input, int expression) {
  std::vector<int> views;
  for (size_t v = 0; v < input.views.size(); ++v) {
    if (input.view_expression[v] == expression) views.push_back(static_cast<int>(v));
  }
  return views;
}

Eigen::VectorXi StableIndices(const GeometryInput& input) {
  return Eigen::Map<const Eigen::VectorXi>(input.stable.data(),
                                           static_cast<Eigen::Index>(input.stable.size()));
}

std::string CoplanarMessage() {
  return "the stable points are (nearly) coplanar in 3D, so they cannot fix the head "
         "direction; add a representative point off their plane (such as the nose tip)";
}

}  // namespace

FaceGeometry::FaceGeometry(GeometryInput input) : input_(std::move(input)) {
  CheckGeometryInput(input_);
  EstimateDirections();
  for (const Eigen::Matrix3d& rotation : view_rotations_) {
    view_poses_.push_back(PoseFromRotation(rotation));
  }
  for (int e = 0; e < expression_count(); ++e) bases_.push_back(BuildBasis(e));
  // Exact views (the synthetic actor's) leave nothing to add: skip the work per frame.
  double extent = 0, largest = 0;
  for (const Eigen::MatrixX2d& view : input_.views) {
    extent = std::max(extent, (view.colwise().maxCoeff() - view.colwise().minCoeff()).norm());
  }
  for (const ExpressionBasis& basis : bases_) {
    for (const Eigen::MatrixX2d& r : basis.residuals)
      largest = std::max(largest, r.cwiseAbs().maxCoeff());
  }
  has_residuals_ = largest > kNegligibleResidual * extent;
}

double FaceGeometry::DirectionSpread(int expression) const {
  const std::vector<int> views = ViewsOf(input_, expression);
  double spread = 0;
  for (size_t a = 0; a < views.size(); ++a) {
    for (size_t b = a + 1; b < views.size(); ++b) {
      spread = std::max(spread,
                        ViewingAngleDegrees(view_rotations_[views[a]], view_rotations_[views[b]]));
    }
  }
  return spread;
}

int FaceGeometry::point_count() const { return static_cast<int>(input_.views[0].rows()); }

int FaceGeometry::expression_count() const { return static_cast<int>(input_.expressions.size()); }

FaceGeometry::ExpressionBasis FaceGeometry::BuildBasis(int expression) const {
  const std::vector<int> views = ViewsOf(input_, expression);
  const int p = point_count();
  Eigen::MatrixXd rows(2 * views.size(), p);
  for (size_t k = 0; k < views.size(); ++k) {
    rows.middleRows<2>(2 * k) = input_.views[views[k]].transpose();
  }
  rows.colwise() -= rows.rowwise().mean();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(rows, Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double noise = sv.size() > 3 ? sv(3) : 0.0;
  const double spread = DirectionSpread(expression);
  if (!(sv(2) >= kMinDirectionSpread * sv(0)) ||
      !(spread >= kMinViewSpreadDegrees || sv(2) >= kMinNoiseGap * noise)) {
    char apart[64];
    std::snprintf(apart, sizeof apart, " (they are %.1f degrees apart)", spread);
    throw InputError("views of expression '" + input_.expressions[expression] +
                     "' are from nearly the same direction" + apart +
                     "; add a view from a direction at least 10 degrees away");
  }
  ExpressionBasis result;
  result.basis.resize(p, 4);
  result.basis.leftCols<3>() = svd.matrixV().leftCols<3>();
  result.basis.col(3).setOnes();
  const Eigen::MatrixX4d at_stable = result.basis(StableIndices(input_), Eigen::all);
  if (Flatness(at_stable.leftCols<3>()) < kMinStableFlatness) {
    throw InputError(CoplanarMessage() + " (seen in expression '" + input_.expressions[expression] +
                     "')");
  }
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(at_stable.rows(), at_stable.rows());
  const Eigen::MatrixXd pinv =
      Eigen::JacobiSVD<Eigen::MatrixXd>(at_stable, Eigen::ComputeThinU | Eigen::ComputeThinV)
          .solve(identity);
  result.from_stable = result.basis * pinv;
  for (int v : views) {
    const Eigen::MatrixX2d& view = input_.views[v];
    const Eigen::MatrixX2d fitted = result.from_stable * view(StableIndices(input_), Eigen::all);
    result.views.push_back(v);
    result.residuals.push_back(view - fitted);
  }
  return result;
}

Eigen::MatrixX2d FaceGeometry::BlendedResidual(int expression,
                                               const Eigen::Matrix3d& target) const {
  const ExpressionBasis& basis = bases_[expression];
  Eigen::VectorXd angles(static_cast<Eigen::Index>(basis.views.size()));
  for (size_t k = 0; k < basis.views.size(); ++k) {
    angles[k] = ViewingAngleDegrees(view_rotations_[basis.views[k]], target);
  }
  // As the texture's pose weights: 1 / angle^2, and a view at the target's direction
  // (within kSameDirectionDegrees) alone.
  const bool exact = (angles.array() < kSameDirectionDegrees).any();
  Eigen::MatrixX2d blended = Eigen::MatrixX2d::Zero(point_count(), 2);
  double total = 0;
  for (size_t k = 0; k < basis.views.size(); ++k) {
    if (exact && !(angles[k] < kSameDirectionDegrees)) continue;
    const double weight = PoseWeight(angles[k]);
    blended += weight * basis.residuals[k];
    total += weight;
  }
  return blended / total;
}

void FaceGeometry::EstimateDirections() {
  const Eigen::VectorXi stable = StableIndices(input_);
  const int view_count = static_cast<int>(input_.views.size());
  std::vector<Eigen::MatrixX2d> stable_views(view_count);
  for (int v = 0; v < view_count; ++v) stable_views[v] = input_.views[v](stable, Eigen::all);

  std::vector<Projection23> cameras(view_count);
  view_rotations_.resize(view_count);
  if (input_.reference) {
    reference_ = *input_.reference;
    for (int v = 0; v < view_count; ++v) {
      cameras[v] = FitAffineCamera(reference_, stable_views[v]);
      view_rotations_[v] = NearestRotation(cameras[v]);
    }
  } else {
    const Factorization factorization = FactorizeOrthographic(stable_views);
    view_rotations_ = factorization.rotations;
    for (int v = 0; v < view_count; ++v) cameras[v] = view_rotations_[v].topRows<2>();
    // At zero angles each reference point lands exactly on its own place in view 0.
    reference_.resize(stable.size(), 3);
    reference_.leftCols<2>() = stable_views[0];
    reference_.col(2) = factorization.shape.col(2);
  }
  rough_shape_ = TriangulateAll(input_, ViewsOf(input_, input_.view_expression[0]), cameras,
                                reference_.colwise().mean());
  if (!input_.reference && !BulgesTowardCamera(rough_shape_.col(2), input_.views[0])) {
    MirrorDepth(reference_, rough_shape_, view_rotations_);
  }
}

StableTarget FaceGeometry::TargetFromPose(const Pose& pose) const {
  return ProjectAboutCentroid(reference_, pose);
}

StableTarget FaceGeometry::TargetFromSample(const Eigen::MatrixX2d& sample) const {
  const Eigen::Index s = static_cast<Eigen::Index>(input_.stable.size());
  StableTarget target;
  if (sample.rows() == point_count()) {
    target = sample(StableIndices(input_), Eigen::all);
  } else if (sample.rows() == s) {
    target = sample;
  } else {
    throw InputError("the sample has " + std::to_string(sample.rows()) + " points; give all " +
                     std::to_string(point_count()) + " feature points or exactly the " +
                     std::to_string(s) + " stable points in 'stable' order");
  }
  int visible = 0;
  for (Eigen::Index i = 0; i < target.rows(); ++i) {
    if (std::isinf(target(i, 0)) || std::isinf(target(i, 1))) {
      throw InputError("the sample has an infinite coordinate; mark hidden points 'nan nan'");
    }
    if (std::isnan(target(i, 0)) || std::isnan(target(i, 1))) {
      target.row(i).setConstant(std::nan(""));
    } else {
      ++visible;
    }
  }
  if (visible < 4) {
    throw InputError("the sample shows only " + std::to_string(visible) +
                     " stable points; at least 4, not coplanar, must be visible");
  }
  return target;
}

Eigen::MatrixX2d FaceGeometry::FitExpression(int expression, const StableTarget& target,
                                             const Eigen::VectorXi& visible) const {
  const Eigen::MatrixX4d& basis = bases_[expression].basis;
  const Eigen::VectorXi rows = StableIndices(input_)(visible);
  const Eigen::MatrixX4d at_visible = basis(rows, Eigen::all);
  if (Flatness(at_visible.leftCols<3>()) < kMinVisibleFlatness) {
    throw InputError(
        "the visible stable points of the target are (nearly) coplanar in 3D; show or mark "
        "a point off their plane (such as the nose tip)");
  }
  // Full column rank (checked above), so QR is exact enough and much cheaper than SVD.
  const Eigen::Matrix<double, 4, 2> coefficients =
      at_visible.colPivHouseholderQr().solve(target(visible, Eigen::all));
  return basis * coefficients;
}

Eigen::MatrixX2d FaceGeometry::Synthesize(const StableTarget& target,
                                          const Eigen::VectorXd& expression_weights) const {
  const Eigen::Index s = static_cast<Eigen::Index>(input_.stable.size());
  if (target.rows() != s) {
    throw InputError("the target has " + std::to_string(target.rows()) + " points but there are " +
                     std::to_string(s) + " stable points");
  }
  if (expression_weights.size() != expression_count() || !expression_weights.allFinite()) {
    throw InputError("give one finite weight per expression (" +
                     std::to_string(expression_count()) + ")");
  }
  const double sum = expression_weights.sum();
  if (!(std::abs(sum) >= 1e-9) || !std::isfinite(sum)) {
    throw InputError(
        "the expression weights sum to 0 or beyond the largest number; give "
        "weights with a nonzero, finite sum");
  }
  const Eigen::VectorXd b = expression_weights / sum;
  Eigen::MatrixX2d points = SynthesizeDirect(target, b);
  if (input_.silhouettes.empty()) return points;
  const Pose pose = PoseFromRotation(TargetRotation(target));
  const Pose covered = NearestCoveredPose(view_poses_, pose);
  if (covered.yaw == pose.yaw && covered.pitch == pose.pitch) return points;
  const Eigen::MatrixX2d at_covered = SynthesizeDirect(CoveredTarget(target, pose, covered), b);
  return CarrySilhouettes(input_.silhouettes, at_covered, points);
}

StableTarget FaceGeometry::CoveredTarget(const StableTarget& target, const Pose& pose,
                                         const Pose& covered) const {
  // The affine map from the pose's own target to `target` is its frame (the identity
  // for a target made by TargetFromPose); the covered direction's target goes through it.
  const Eigen::VectorXi visible = VisibleRows(target);
  const Eigen::Matrix<double, 2, 3> frame =
      FitAffine2D(TargetFromPose(pose)(visible, Eigen::all), target(visible, Eigen::all));
  StableTarget moved = TargetFromPose(covered) * frame.leftCols<2>().transpose();
  moved.rowwise() += frame.col(2).transpose();
  return moved;
}

Eigen::MatrixX2d FaceGeometry::SynthesizeDirect(const StableTarget& target,
                                                const Eigen::VectorXd& b) const {
  const Eigen::Index s = static_cast<Eigen::Index>(input_.stable.size());
  const Eigen::VectorXi visible = VisibleRows(target);
  if (visible.size() < 4) {
    throw InputError("only " + std::to_string(visible.size()) +
                     " stable points are visible in the target; at least 4 are needed");
  }
  Eigen::MatrixX2d points;
  if (visible.size() == s) {
    // Mixing the maps first (axpy over #P by #S each) measured ~1.3-1.8x faster than one
    // stacked #P by #S*#E product.
    Eigen::MatrixXd mixed = Eigen::MatrixXd::Zero(point_count(), s);
    for (int e = 0; e < expression_count(); ++e) {
      if (b(e) != 0.0) mixed.noalias() += b(e) * bases_[e].from_stable;
    }
    points.noalias() = mixed * target;
  } else {
    points = Eigen::MatrixX2d::Zero(point_count(), 2);
    for (int e = 0; e < expression_count(); ++e) {
      if (b(e) != 0.0) points += b(e) * FitExpression(e, target, visible);
    }
  }
  if (has_residuals_) {
    const Eigen::Matrix3d rotation = TargetRotation(target);
    for (int e = 0; e < expression_count(); ++e) {
      if (b(e) != 0.0) points += b(e) * BlendedResidual(e, rotation);
    }
  }
  if (!points.allFinite()) throw Failure("the synthesized feature points are not finite");
  return points;
}

Eigen::Matrix3d FaceGeometry::TargetRotation(const StableTarget& target) const {
  return NearestRotation(FitAffineCamera(reference_, target));
}

Eigen::Matrix3d FaceGeometry::SilhouetteRotation(const StableTarget& target) const {
  const Eigen::Matrix3d rotation = TargetRotation(target);
  if (input_.silhouettes.empty()) return rotation;
  const Pose pose = PoseFromRotation(rotation);
  const Pose covered = NearestCoveredPose(view_poses_, pose);
  if (covered.yaw == pose.yaw && covered.pitch == pose.pitch) return rotation;
  return CameraFromHead(covered);
}

Eigen::VectorXd FaceGeometry::RoughDepth(const StableTarget& target) const {
  const Eigen::Matrix3d rotation = TargetRotation(target);
  const Eigen::RowVector3d centroid = reference_.colwise().mean();
  const Eigen::MatrixX3d moved = (rough_shape_.rowwise() - centroid) * rotation.transpose();
  return moved.col(2).array() + centroid(2);
}

}  // namespace omokage
