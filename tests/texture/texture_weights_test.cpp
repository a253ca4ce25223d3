#include "texture/texture_weights.h"

#include <gtest/gtest.h>

#include <random>

namespace omokage {
namespace {

TEST(PoseWeight, InverseSquareOfTheAngle) {
  EXPECT_DOUBLE_EQ(PoseWeight(10.0), 0.01);
  EXPECT_DOUBLE_EQ(PoseWeight(-10.0), 0.01);
  EXPECT_DOUBLE_EQ(PoseWeight(20.0) * 4, PoseWeight(10.0));
  EXPECT_DOUBLE_EQ(PoseWeight(0.0), PoseWeight(kSameDirectionDegrees));
}

TEST(BlendWeights, OneExpressionSplitsByInverseSquareAngle) {
  const Eigen::VectorXd w = BlendWeights(Eigen::Vector2d(10, 20), {0, 0}, Eigen::VectorXd::Ones(1));
  // 1/100 : 1/400 = 4 : 1.
  EXPECT_NEAR(w[0], 0.8, 1e-12);
  EXPECT_NEAR(w[1], 0.2, 1e-12);
}

TEST(BlendWeights, EachExpressionsShareIsSplitAmongItsOwnPhotos) {
  // Expression 0 has two photos, expression 1 one; b = (0.25, 0.75).
  const Eigen::VectorXd w =
      BlendWeights(Eigen::Vector3d(10, 20, 40), {0, 0, 1}, Eigen::Vector2d(0.25, 0.75));
  EXPECT_NEAR(w[0], 0.25 * 0.8, 1e-12);
  EXPECT_NEAR(w[1], 0.25 * 0.2, 1e-12);
  // A far photo still carries its expression's whole share: it is that expression's only one.
  EXPECT_NEAR(w[2], 0.75, 1e-12);
}

TEST(BlendWeights, SumToOneOverRandomInputs) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 60.0), b(-0.5, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    const int expressions = 1 + trial % 4;
    std::vector<int> view_expression;
    for (int e = 0; e < expressions; ++e) view_expression.insert(view_expression.end(), {e, e});
    Eigen::VectorXd angles(view_expression.size()), weights(expressions);
    for (Eigen::Index i = 0; i < angles.size(); ++i) angles[i] = angle(rng);
    for (int e = 0; e < expressions; ++e) weights[e] = b(rng);
    weights[0] = 1.0;  // at least one positive
    const Eigen::VectorXd w = BlendWeights(angles, view_expression, weights);
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
    EXPECT_GE(w.minCoeff(), 0.0);
    // Expressions with a negative b get nothing.
    for (Eigen::Index i = 0; i < w.size(); ++i) {
      if (weights[view_expression[i]] <= 0) {
        EXPECT_EQ(w[i], 0.0) << "trial " << trial;
      }
    }
  }
}

TEST(BlendWeights, ZeroAngleTakesItsExpressionsWholeShare) {
  const Eigen::VectorXd w =
      BlendWeights(Eigen::Vector4d(0.0, 25, 1e-5, 30), {0, 0, 1, 1}, Eigen::Vector2d(0.5, 0.5));
  EXPECT_DOUBLE_EQ(w[0], 0.5);
  EXPECT_EQ(w[1], 0.0);
  EXPECT_DOUBLE_EQ(w[2], 0.5);
  EXPECT_EQ(w[3], 0.0);
  // Approaching zero is continuous with the limit: a tiny but not-zero angle dominates.
  const Eigen::VectorXd near =
      BlendWeights(Eigen::Vector2d(0.2, 25), {0, 0}, Eigen::VectorXd::Ones(1));
  EXPECT_GT(near[0], 0.999);
  EXPECT_EQ(near[1], 0.0);  // below kNegligibleWeight: dropped
}

TEST(BlendWeights, OwnDirectionAndExpressionIsThatPhotoAlone) {
  const Eigen::VectorXd w =
      BlendWeights(Eigen::Vector4d(0.0, 60, 5, 55), {0, 0, 1, 1}, Eigen::Vector2d(1, 0));
  EXPECT_EQ(w, Eigen::Vector4d(1, 0, 0, 0));
}

TEST(BlendWeights, NegativeExpressionWeightsAreClampedThenNormalised) {
  // b = (1.5, -0.5): extrapolated geometry, texture only from expression 0.
  const Eigen::VectorXd w =
      BlendWeights(Eigen::Vector4d(10, 10, 10, 10), {0, 0, 1, 1}, Eigen::Vector2d(1.5, -0.5));
  EXPECT_NEAR(w[0], 0.5, 1e-12);
  EXPECT_NEAR(w[1], 0.5, 1e-12);
  EXPECT_EQ(w[2], 0.0);
  EXPECT_EQ(w[3], 0.0);
  // Scale does not matter.
  const Eigen::VectorXd scaled =
      BlendWeights(Eigen::Vector4d(10, 20, 10, 20), {0, 0, 1, 1}, Eigen::Vector2d(3, 1));
  const Eigen::VectorXd unit =
      BlendWeights(Eigen::Vector4d(10, 20, 10, 20), {0, 0, 1, 1}, Eigen::Vector2d(0.75, 0.25));
  EXPECT_TRUE(scaled.isApprox(unit, 1e-12));
}

TEST(BlendWeights, NoPositiveExpressionWeightMeansEveryExpressionCountsEqually) {
  const Eigen::VectorXd w =
      BlendWeights(Eigen::Vector4d(10, 10, 10, 10), {0, 0, 1, 1}, Eigen::Vector2d(-1, 0));
  EXPECT_TRUE(w.isApprox(Eigen::Vector4d::Constant(0.25), 1e-12));
}

TEST(NearestWeights, OneHotAtTheLargest) {
  EXPECT_EQ(NearestWeights(Eigen::Vector3d(0.2, 0.5, 0.3)), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(NearestWeights(Eigen::Vector3d(0.5, 0.5, 0.0)), Eigen::Vector3d(1, 0, 0));
}

}  // namespace
}  // namespace omokage
