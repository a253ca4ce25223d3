// The geometry engine (method §2): where every feature point lands for any head
// direction and any mix of expressions, from a few views and no 3D model.
// Pure computation on Eigen types: no files, no images.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/silhouette.h"

namespace omokage {

/// Everything the geometry engine needs to know about an actor.
struct GeometryInput {
  std::vector<std::string> expressions;       ///< names; the index is the expression id
  std::vector<Eigen::MatrixX2d> views;        ///< per photo: #P by 2, pixels
  std::vector<int> view_expression;           ///< per photo: its expression id
  std::vector<int> stable;                    ///< #S indices of the representative points
  std::optional<Eigen::MatrixX3d> reference;  ///< #S by 3, pixels, frontal frame (optional)
  /// Outline points traced on each photo (geometry/silhouette.h); none for exact points.
  SilhouettePoints silhouettes;
};

/// The stable (representative) points as the wanted view shows them: #S by 2, pixels,
/// in `stable` order; a row of NaN is a point hidden in that view.
using StableTarget = Eigen::MatrixX2d;

class FaceGeometry {
 public:
  /// Builds every expression's basis and the views' directions.
  /// Throws InputError (without a file; the caller adds it) on input the method cannot
  /// use: too few views or stable points, nearly identical view directions, coplanar
  /// stable points.
  explicit FaceGeometry(GeometryInput input);

  int point_count() const;
  int expression_count() const;
  const GeometryInput& input() const { return input_; }

  /// #S by 3 reference points: as given, or estimated by factorization (frame of the
  /// first view) when the input had none.
  const Eigen::MatrixX3d& reference() const { return reference_; }
  bool reference_is_estimated() const { return !input_.reference.has_value(); }

  /// The stable points at a head pose ("angles" mode).
  StableTarget TargetFromPose(const Pose& pose) const;
  /// The stable points of a sample: either all #P points or exactly #S (stable order);
  /// NaN rows are hidden. Throws InputError on a wrong count or fewer than 4 visible.
  StableTarget TargetFromSample(const Eigen::MatrixX2d& sample) const;

  /// All feature points (#P by 2, pixels) at the target with expression weights
  /// (#E, normalised here to sum 1; eq 14-15), plus the photos' residuals blended by
  /// direction. Beyond the directions the photos cover, the silhouette points are
  /// those of the nearest covered direction, carried along (geometry/silhouette.h).
  /// Throws InputError when the weights sum to ~0.
  Eigen::MatrixX2d Synthesize(const StableTarget& target,
                              const Eigen::VectorXd& expression_weights) const;

  /// cameraFromHead of each photo (in `views` order), estimated by factorization.
  const std::vector<Eigen::Matrix3d>& view_rotations() const { return view_rotations_; }
  /// cameraFromHead of a target, in the same frame as view_rotations().
  Eigen::Matrix3d TargetRotation(const StableTarget& target) const;
  /// cameraFromHead of the direction the silhouette points are drawn from at a target:
  /// the nearest one the photos cover (NearestCoveredPose), TargetRotation inside them.
  Eigen::Matrix3d SilhouetteRotation(const StableTarget& target) const;

  /// A rough depth for every feature point at the target (#P, pixels, larger = farther
  /// from the camera), for ordering overlapping triangles; not exact geometry.
  Eigen::VectorXd RoughDepth(const StableTarget& target) const;

 private:
  /// One expression's linear-combination-of-views basis (method §2.1, eq 10-11).
  struct ExpressionBasis {
    /// #P by 4: [p1 p2 p3 1]; p_i are the first right singular vectors of the
    /// expression's 2V row-centred x and y rows, the constant column is translation.
    Eigen::MatrixX4d basis;
    /// #P by #S: basis * pinv(basis at the stable rows); maps a fully visible target
    /// straight to all points, so Synthesize costs one small product per expression.
    Eigen::MatrixXd from_stable;
    std::vector<int> views;                   ///< the expression's photos
    std::vector<Eigen::MatrixX2d> residuals;  ///< per photo: its points - their basis fit
  };
  /// The residuals of an expression's photos blended by direction for a target whose
  /// cameraFromHead is `target`: #P by 2, pixels.
  Eigen::MatrixX2d BlendedResidual(int expression, const Eigen::Matrix3d& target) const;
  ExpressionBasis BuildBasis(int expression) const;
  /// Expression `expression`'s points (#P by 2) fitted to the target's `visible` rows.
  Eigen::MatrixX2d FitExpression(int expression, const StableTarget& target,
                                 const Eigen::VectorXi& visible) const;
  /// Synthesize without the silhouettes' rule.
  Eigen::MatrixX2d SynthesizeDirect(const StableTarget& target, const Eigen::VectorXd& b) const;
  /// The stable points at the direction `covered`, in the frame (place, size, in-plane
  /// turn) of `target`, whose direction is `pose`.
  StableTarget CoveredTarget(const StableTarget& target, const Pose& pose,
                             const Pose& covered) const;
  /// The largest angle (degrees) between two views of the expression.
  double DirectionSpread(int expression) const;
  /// Sets view_rotations_, reference_ (when estimated) and rough_shape_.
  void EstimateDirections();

  GeometryInput input_;
  Eigen::MatrixX3d reference_;
  std::vector<Eigen::Matrix3d> view_rotations_;
  std::vector<Pose> view_poses_;  // the same as poses, for NearestCoveredPose
  Eigen::MatrixX3d rough_shape_;  // #P by 3, pixels, reference frame
  std::vector<ExpressionBasis> bases_;
  bool has_residuals_ = false;  // whether any photo's points leave a residual
};

}  // namespace omokage
