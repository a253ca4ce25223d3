// Points from angles and from samples against the exact truth (method §2.1-2.3).
#include <gtest/gtest.h>

#include <iostream>

#include "geometry/face_geometry.h"
#include "scene.h"
#include "util/error.h"

namespace omokage {
namespace {

using testing::ErrorStats;
using testing::MakeScene;
using testing::MaxRowDistance;
using testing::Scene;
using testing::SceneSpec;
using testing::TrueView;

constexpr double kExact = 1e-6;  // pixels

Eigen::VectorXd OneHot(int size, int i) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(size);
  w(i) = 1.0;
  return w;
}

// Truth of a weighted mix (weights normalised to sum 1) at rotation r and shift.
Eigen::MatrixX2d TrueMix(const Scene& scene, const Eigen::VectorXd& weights,
                         const Eigen::Matrix3d& r, const Eigen::RowVector2d& shift) {
  Eigen::MatrixX2d sum = Eigen::MatrixX2d::Zero(scene.shapes[0].rows(), 2);
  for (int e = 0; e < weights.size(); ++e) sum += weights(e) * TrueView(scene, e, r, shift);
  return sum / weights.sum();
}

void Report(const char* what, const ErrorStats& stats) {
  std::cout << "[ geometry ] " << what << ": median " << stats.Median() << " px, max "
            << stats.Max() << " px over " << stats.errors.size() << " syntheses\n";
  ::testing::Test::RecordProperty(std::string(what) + "_max_px", std::to_string(stats.Max()));
}

class SynthesisTest : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(SynthesisTest, AnglesMatchTheTrueProjection) {
  const auto [expressions, views] = GetParam();
  ErrorStats stats;
  std::mt19937 rng(100 + expressions * 10 + views);
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const Scene scene =
        MakeScene({.seed = seed, .expressions = expressions, .views_per_expression = views});
    const FaceGeometry geometry(scene.input);
    for (int trial = 0; trial < 5; ++trial) {
      const Pose pose = testing::RandomPose(rng, 40.0);
      const StableTarget target = geometry.TargetFromPose(pose);
      for (int e = 0; e < expressions; ++e) {
        const Eigen::MatrixX2d points = geometry.Synthesize(target, OneHot(expressions, e));
        const Eigen::MatrixX2d truth = TrueView(scene, e, CameraFromHead(pose), {0, 0});
        stats.Add(MaxRowDistance(points, truth));
        ASSERT_LT(stats.errors.back(), kExact) << "seed " << seed << " pose " << pose;
      }
    }
  }
  Report("angles", stats);
}

TEST_P(SynthesisTest, SamplesWithHiddenPointsMatchTheTruth) {
  const auto [expressions, views] = GetParam();
  ErrorStats stats;
  std::mt19937 rng(200 + expressions * 10 + views);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (unsigned seed = 1; seed <= 12; ++seed) {
    // Samples need no reference: run both with and without one.
    const Scene scene = MakeScene({.seed = seed,
                                   .expressions = expressions,
                                   .views_per_expression = views,
                                   .with_reference = seed % 2 == 0});
    const FaceGeometry geometry(scene.input);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Matrix3d r = CameraFromHead(testing::RandomPose(rng, 40.0));
      const Eigen::RowVector2d shift(50 * unit(rng), 50 * unit(rng));
      // A sample of any expression shows the same stable points.
      Eigen::MatrixX2d sample = TrueView(scene, trial % expressions, r, shift);
      const int hidden = trial % 3;  // 0, 1 or 2 of the 6 stable points hidden
      for (int h = 0; h < hidden; ++h) sample.row(scene.input.stable[2 * h + 1]).setConstant(NAN);
      const bool stable_only = trial % 2 == 1;
      const Eigen::MatrixX2d given =
          stable_only ? Eigen::MatrixX2d(sample(scene.input.stable, Eigen::all)) : sample;
      const StableTarget target = geometry.TargetFromSample(given);
      for (int e = 0; e < expressions; ++e) {
        const Eigen::MatrixX2d points = geometry.Synthesize(target, OneHot(expressions, e));
        stats.Add(MaxRowDistance(points, TrueView(scene, e, r, shift)));
        ASSERT_LT(stats.errors.back(), kExact) << "seed " << seed << " hidden " << hidden;
      }
    }
  }
  Report("samples", stats);
}

TEST_P(SynthesisTest, MixedExpressionsMatchTheMixedTruth) {
  const auto [expressions, views] = GetParam();
  ErrorStats stats;
  std::mt19937 rng(300 + expressions * 10 + views);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const Scene scene =
        MakeScene({.seed = seed, .expressions = expressions, .views_per_expression = views});
    const FaceGeometry geometry(scene.input);
    const Pose pose = testing::RandomPose(rng, 40.0);
    const StableTarget target = geometry.TargetFromPose(pose);
    Eigen::VectorXd summing_to_one(expressions);
    for (int e = 0; e < expressions; ++e) summing_to_one(e) = unit(rng);
    summing_to_one /= summing_to_one.sum();
    Eigen::VectorXd extrapolating = Eigen::VectorXd::Zero(expressions);
    extrapolating(0) = 1.5;
    extrapolating(expressions - 1) += -0.5;
    for (const Eigen::VectorXd& w :
         {summing_to_one, Eigen::VectorXd(3.7 * summing_to_one), extrapolating}) {
      const Eigen::MatrixX2d points = geometry.Synthesize(target, w);
      stats.Add(MaxRowDistance(points, TrueMix(scene, w, CameraFromHead(pose), {0, 0})));
      ASSERT_LT(stats.errors.back(), kExact) << "seed " << seed << " weights " << w.transpose();
    }
  }
  Report("mixed", stats);
}

INSTANTIATE_TEST_SUITE_P(ExpressionsByViews, SynthesisTest,
                         ::testing::Combine(::testing::Values(1, 2, 3), ::testing::Values(2, 5)));

TEST(SynthesisTest, AnInputViewComesBackExactly) {
  const Scene scene = MakeScene({.seed = 5, .expressions = 3, .views_per_expression = 2});
  const FaceGeometry geometry(scene.input);
  for (size_t v = 0; v < scene.input.views.size(); ++v) {
    const int e = scene.input.view_expression[v];
    const Eigen::MatrixX2d points =
        geometry.Synthesize(geometry.TargetFromSample(scene.input.views[v]), OneHot(3, e));
    EXPECT_LT(MaxRowDistance(points, scene.input.views[v]), kExact) << "view " << v;
  }
}

TEST(SynthesisTest, RoughDepthAndTargetRotationAreExactForExactViews) {
  std::mt19937 rng(17);
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Scene scene = MakeScene({.seed = seed, .expressions = 2, .views_per_expression = 2});
    const FaceGeometry geometry(scene.input);
    for (int trial = 0; trial < 4; ++trial) {
      const Pose pose = testing::RandomPose(rng, 40.0);
      const Eigen::Matrix3d r = CameraFromHead(pose);
      const StableTarget target = geometry.TargetFromPose(pose);
      EXPECT_LT((geometry.TargetRotation(target) - r).norm(), 1e-9) << pose;
      const Eigen::VectorXd depth = geometry.RoughDepth(target);
      EXPECT_LT((depth - testing::TrueDepth(scene, 0, r)).cwiseAbs().maxCoeff(), 1e-6) << pose;
    }
  }
}

TEST(SynthesisTest, NearlyDependentViewsGiveAStableAnswerOrAClearError) {
  std::mt19937 rng(23);
  ErrorStats stats;
  int errors = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    for (bool with_reference : {true, false}) {
      Scene scene =
          MakeScene({.seed = seed, .views_per_expression = 2, .with_reference = with_reference});
      const Pose first = testing::RandomPose(rng, 30.0);
      const Pose second{first.yaw + 0.5, first.pitch, first.roll};  // 0.5 degrees apart
      scene.rotations = {CameraFromHead(first), CameraFromHead(second)};
      for (int v = 0; v < 2; ++v) {
        scene.input.views[v] = TrueView(scene, 0, scene.rotations[v], scene.shifts[v]);
      }
      try {
        const FaceGeometry geometry(scene.input);
        const Eigen::Matrix3d r = CameraFromHead(testing::RandomPose(rng, 40.0));
        Eigen::MatrixX2d sample = TrueView(scene, 0, r, {3, 4});
        const Eigen::MatrixX2d points =
            geometry.Synthesize(geometry.TargetFromSample(sample), OneHot(1, 0));
        ASSERT_TRUE(points.allFinite());
        stats.Add(MaxRowDistance(points, sample));
        EXPECT_LT(stats.errors.back(), 1e-3) << "seed " << seed;
        if (with_reference) {
          const Pose pose = testing::RandomPose(rng, 40.0);
          const Eigen::MatrixX2d from_angles =
              geometry.Synthesize(geometry.TargetFromPose(pose), OneHot(1, 0));
          stats.Add(MaxRowDistance(from_angles, TrueView(scene, 0, CameraFromHead(pose), {0, 0})));
          EXPECT_LT(stats.errors.back(), 1e-3) << "seed " << seed;
        }
        for (const Eigen::Matrix3d& rotation : geometry.view_rotations()) {
          EXPECT_TRUE(rotation.allFinite());
        }
        EXPECT_TRUE(geometry.reference().allFinite());
      } catch (const InputError& e) {
        ++errors;
        EXPECT_NE(std::string(e.what()).find("nearly the same direction"), std::string::npos)
            << e.what();
      }
    }
  }
  std::cout << "[ geometry ] views 0.5 degrees apart: " << errors << " of 20 rejected; "
            << "accepted ones: median " << stats.Median() << " px, max " << stats.Max() << " px\n";
}

}  // namespace
}  // namespace omokage
