// Reference absent: directions and the reference points estimated by factorization.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>
#include <numbers>

#include "geometry/face_geometry.h"
#include "scene.h"

namespace omokage {
namespace {

using testing::ErrorStats;
using testing::MakeScene;
using testing::MaxRowDistance;
using testing::Scene;
using testing::TrueView;

// Angle of the rotation taking a to b, degrees.
double RotationAngleDegrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / std::numbers::pi;
}

class FactorizationTest : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(FactorizationTest, DirectionsAndNewPosesMatchTheTruthRelativeToViewZero) {
  const auto [expressions, views] = GetParam();
  ErrorStats directions, geometry_errors;
  std::mt19937 rng(400 + expressions * 10 + views);
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const Scene scene = MakeScene({.seed = seed,
                                   .expressions = expressions,
                                   .views_per_expression = views,
                                   .with_reference = false});
    const FaceGeometry geometry(scene.input);
    ASSERT_TRUE(geometry.reference_is_estimated());
    const Eigen::Matrix3d r0 = scene.rotations[0];
    for (size_t v = 0; v < scene.rotations.size(); ++v) {
      const Eigen::Matrix3d truth = scene.rotations[v] * r0.transpose();
      const Eigen::Matrix3d estimate = geometry.view_rotations()[v];
      directions.Add(ViewingAngleDegrees(estimate, truth));
      // The full rotation too: a mirrored answer would flip the signs of yaw and pitch.
      EXPECT_LT(RotationAngleDegrees(estimate, truth), 0.5) << "seed " << seed << " view " << v;
    }
    // New poses relative to view 0: the head turns about the stable centroid.
    for (int trial = 0; trial < 4; ++trial) {
      const Pose pose = testing::RandomPose(rng, 30.0);
      const Eigen::Matrix3d r = CameraFromHead(pose) * r0;
      const StableTarget target = geometry.TargetFromPose(pose);
      for (int e = 0; e < expressions; ++e) {
        Eigen::VectorXd w = Eigen::VectorXd::Zero(expressions);
        w(e) = 1.0;
        const Eigen::MatrixX2d points = geometry.Synthesize(target, w);
        // (R_pose R0 (X - c) + c).xy + t0: the centroid stays where view 0 shows it.
        const Eigen::MatrixX2d truth = TrueView(scene, e, r, scene.shifts[0]);
        geometry_errors.Add(MaxRowDistance(points, truth));
        EXPECT_LT(geometry_errors.errors.back(), 1e-6) << "seed " << seed << " pose " << pose;
      }
    }
  }
  std::cout << "[ geometry ] factorized directions (" << expressions << "x" << views
            << " views): median " << directions.Median() << " deg, max " << directions.Max()
            << " deg; new poses: median " << geometry_errors.Median() << " px, max "
            << geometry_errors.Max() << " px\n";
  EXPECT_LT(directions.Max(), 0.5);
}

// Two views in all cannot fix the depth (two orthographic views leave a one-parameter
// family); views 2 and 5 per expression with 1-3 expressions give at least 3.
INSTANTIATE_TEST_SUITE_P(ExpressionsByViews, FactorizationTest,
                         ::testing::Values(std::tuple{1, 5}, std::tuple{2, 2}, std::tuple{2, 5},
                                           std::tuple{3, 2}, std::tuple{3, 5}));

TEST(FactorizationTest, EstimatedReferenceLandsOnViewZeroAndBulgesTowardTheCamera) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Scene scene = MakeScene(
        {.seed = seed, .expressions = 2, .views_per_expression = 2, .with_reference = false});
    const FaceGeometry geometry(scene.input);
    const Eigen::MatrixX2d at_zero = ProjectAboutCentroid(geometry.reference(), {});
    const Eigen::MatrixX2d view0 = scene.input.views[0](scene.input.stable, Eigen::all);
    EXPECT_LT(MaxRowDistance(at_zero, view0), 1e-9);
    // Depth in the frame of view 0, up to an offset: the truth's, not the mirror's.
    const Eigen::VectorXd truth_z =
        (scene.shapes[0](scene.input.stable, Eigen::all) * scene.rotations[0].transpose()).col(2);
    const Eigen::VectorXd z = geometry.reference().col(2);
    const Eigen::VectorXd dz = (z.array() - z.mean()) - (truth_z.array() - truth_z.mean());
    EXPECT_LT(dz.cwiseAbs().maxCoeff(), 1e-6) << "seed " << seed;
  }
}

TEST(FactorizationTest, TwoViewsInAllGiveAConsistentFiniteAnswer) {
  ErrorStats directions;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Scene scene =
        MakeScene({.seed = seed, .views_per_expression = 2, .with_reference = false});
    const FaceGeometry geometry(scene.input);
    const std::vector<Eigen::Matrix3d>& rotations = geometry.view_rotations();
    ASSERT_EQ(rotations.size(), 2u);
    EXPECT_LT((rotations[0] - Eigen::Matrix3d::Identity()).norm(), 1e-9);
    ASSERT_TRUE(rotations[1].allFinite());
    ASSERT_TRUE(geometry.reference().allFinite());
    // Whatever depth was assumed, both photos are reproduced by their own directions.
    const StableTarget view1 = geometry.TargetFromSample(scene.input.views[1]);
    EXPECT_LT((geometry.TargetRotation(view1) - rotations[1]).norm(), 1e-6) << "seed " << seed;
    const Eigen::MatrixX2d at_zero =
        geometry.Synthesize(geometry.TargetFromPose({}), Eigen::VectorXd::Ones(1));
    EXPECT_LT(MaxRowDistance(at_zero, scene.input.views[0]), 1e-6);
    // The direction of the turn between the photos is right even if its size is not.
    const Eigen::Vector3d truth =
        (scene.rotations[1] * scene.rotations[0].transpose()).row(2).transpose();
    const Eigen::Vector3d estimate = rotations[1].row(2).transpose();
    EXPECT_GT(truth.head<2>().dot(estimate.head<2>()), 0.0) << "seed " << seed;
    directions.Add(
        ViewingAngleDegrees(rotations[1], scene.rotations[1] * scene.rotations[0].transpose()));
  }
  std::cout << "[ geometry ] two views in all (depth assumed): direction error median "
            << directions.Median() << " deg, max " << directions.Max() << " deg\n";
}

}  // namespace
}  // namespace omokage
