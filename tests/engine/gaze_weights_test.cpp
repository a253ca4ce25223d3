// How a gaze becomes expression weights: the eyes_* photos' differences from neutral
// added by the gaze's share of their step, for the geometry; mixed in, for the texture.
#include <gtest/gtest.h>

#include "engine/gaze.h"
#include "util/error.h"

namespace omokage {
namespace {

Actor WithExpressions(std::vector<std::string> names) {
  Actor actor;
  actor.expressions = std::move(names);
  return actor;
}

const std::vector<std::string> kNames = {"smiling",    "neutral", "eyes_left",
                                         "eyes_right", "eyes_up", "eyes_down"};

TEST(GazeWeights, FindsTheTurnedEyesPhotos) {
  const GazeExpressions eyes = GazeExpressionsOf(WithExpressions(kNames));
  EXPECT_TRUE(eyes.can_look());
  EXPECT_EQ(eyes.open_expression, 1);
  EXPECT_EQ(eyes.left, 2);
  EXPECT_EQ(eyes.down, 5);
  EXPECT_FALSE(
      GazeExpressionsOf(WithExpressions({"neutral", "eyes_left", "eyes_right"})).can_look());
}

TEST(GazeWeights, GeometryAddsEachTurnsShareOfItsStep) {
  const GazeExpressions eyes = GazeExpressionsOf(WithExpressions(kNames));
  Eigen::VectorXd smiling = Eigen::VectorXd::Zero(6);
  smiling << 0.5, 0.5, 0, 0, 0, 0;
  const Eigen::VectorXd w = GazeGeometryWeights(eyes, smiling, {7.5, -15});
  Eigen::VectorXd expected(6);
  expected << 0.5, 0.5 - 0.5 - 1, 0, 0.5, 0, 1;
  EXPECT_TRUE(w.isApprox(expected)) << w.transpose();
  EXPECT_NEAR(w.sum(), 1, 1e-12);  // still a mix
  // Beyond the step it extrapolates; to the other side it takes the other photo.
  const Eigen::VectorXd far = GazeGeometryWeights(eyes, smiling, {-22.5, 0});
  EXPECT_NEAR(far[2], 1.5, 1e-12);
  EXPECT_NEAR(far[3], 0, 1e-12);
  // Straight ahead, or an actor that cannot look: the weights as they were.
  EXPECT_EQ(GazeGeometryWeights(eyes, smiling, {0, 0}), smiling);
  const GazeExpressions none = GazeExpressionsOf(WithExpressions({"smiling", "neutral"}));
  EXPECT_EQ(GazeGeometryWeights(none, smiling.head(2), {10, 5}), smiling.head(2));
}

TEST(GazeWeights, TextureMixesThePhotosInByAtMostTheWhole) {
  const GazeExpressions eyes = GazeExpressionsOf(WithExpressions(kNames));
  Eigen::VectorXd neutral = Eigen::VectorXd::Unit(6, 1);
  const Eigen::VectorXd w = GazeTextureWeights(eyes, neutral, {7.5, 0});
  EXPECT_NEAR(w[1], 0.5, 1e-12);
  EXPECT_NEAR(w[3], 0.5, 1e-12);
  const Eigen::VectorXd corner = GazeTextureWeights(eyes, neutral, {25, 15});
  EXPECT_NEAR(corner[1], 0, 1e-12);  // both turns in full: the two photos half each
  EXPECT_NEAR(corner[3], 0.5, 1e-12);
  EXPECT_NEAR(corner[4], 0.5, 1e-12);
  EXPECT_GE(corner.minCoeff(), 0);
  EXPECT_NEAR(corner.sum(), 1, 1e-12);
}

TEST(GazeWeights, OutOfRangeIsAnInputError) {
  EXPECT_NO_THROW(CheckGaze({kMaxGazeYaw, -kMaxGazePitch}));
  EXPECT_THROW(CheckGaze({kMaxGazeYaw + 0.1, 0}), InputError);
  EXPECT_THROW(CheckGaze({0, -kMaxGazePitch - 0.1}), InputError);
  EXPECT_THROW(CheckGaze({std::nan(""), 0}), InputError);
}

}  // namespace
}  // namespace omokage
