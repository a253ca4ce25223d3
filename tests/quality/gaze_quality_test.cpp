// The synthetic actor's gaze against its true views: the eyes turned up to 15 degrees
// (and 25 sideways), the head turned up to 20: the irises' centres where the truth's
// are, and the eye region drawn about as well as the open eye looking ahead (measured at
// pitch 5: 20.6..29.2 dB turned, 22.3..23.8 dB ahead; the diagonal 10,10 is the worst).
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/face_engine.h"
#include "eye_region.h"
#include "synthetic/truth_comparison.h"

namespace omokage {
namespace {

// The synthetic actor's iris centres (its points across each eyeball: white, iris edge,
// centre, iris edge, white; the left eye's from 90).
constexpr int kIrisCentres[] = {92, 97};

Eigen::MatrixX2d EnginePoints(const FaceEngine& engine, const Pose& pose,
                              const Eigen::Vector2d& gaze) {
  FaceRequest r;
  r.target = engine.geometry().TargetFromPose(pose);
  r.expression_weights = Eigen::VectorXd::Unit(engine.geometry().expression_count(),
                                               engine.actor().ExpressionIndex("neutral"));
  r.gaze = gaze;
  return engine.Points(r);
}

TEST(GazeQuality, TheIrisesGoWhereTheTruthsGo) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  ASSERT_TRUE(engine.gaze_expressions().can_look());
  // Only the irises' points move with the gaze: these are its centres.
  const Eigen::MatrixX2d ahead = RenderTrueView({0, 0, 0}, {{"neutral", 1}}).points;
  const Eigen::MatrixX2d right = RenderTrueView({0, 0, 0}, {{"eyes_right", 1}}).points;
  for (int i = 0; i < ahead.rows(); ++i) {
    const bool iris = (i >= 91 && i <= 93) || (i >= 96 && i <= 98);
    EXPECT_EQ((right.row(i) - ahead.row(i)).norm() > 1, iris) << "point " << i;
  }
  double worst = 0;
  for (double yaw : {-20.0, -10.0, 10.0, 20.0}) {
    for (const Eigen::Vector2d& gaze :
         {Eigen::Vector2d(15, 0), Eigen::Vector2d(-15, 0), Eigen::Vector2d(0, 15),
          Eigen::Vector2d(0, -15), Eigen::Vector2d(10, 10), Eigen::Vector2d(-25, 0)}) {
      const Pose pose{yaw, 5, 0};
      const Eigen::MatrixX2d drawn = EnginePoints(engine, pose, gaze);
      const TruthComparison c = CompareWithTruth(actor, engine, pose, {{"neutral", 1}}, gaze);
      for (int i : kIrisCentres) {
        const double error = (drawn.row(i) - c.truth.points.row(i)).norm();
        worst = std::max(worst, error);
        EXPECT_LT(error, 1.0) << "yaw " << yaw << " gaze " << gaze.transpose();
      }
      // And the gaze moved them: several pixels at 512 px.
      EXPECT_GT((drawn.row(kIrisCentres[0]) -
                 EnginePoints(engine, pose, Eigen::Vector2d::Zero()).row(kIrisCentres[0]))
                    .norm(),
                3);
    }
  }
  std::printf("worst iris centre error: %.3f px\n", worst);
}

TEST(GazeQuality, TheTurnedEyesAreDrawnAboutAsWellAsTheOpenOnes) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  std::printf("%6s %9s %9s %9s %9s %9s %9s\n", "yaw", "ahead", "15,0", "-15,0", "0,15", "0,-15",
              "10,10");
  for (double yaw : {-20.0, -10.0, 10.0, 20.0}) {
    const Pose pose{yaw, 5, 0};
    const double ahead =
        testing::EyeRegionPsnr(CompareWithTruth(actor, engine, pose, {{"neutral", 1}}));
    std::printf("%6.0f %9.2f", yaw, ahead);
    for (const Eigen::Vector2d& gaze :
         {Eigen::Vector2d(15, 0), Eigen::Vector2d(-15, 0), Eigen::Vector2d(0, 15),
          Eigen::Vector2d(0, -15), Eigen::Vector2d(10, 10)}) {
      const double turned =
          testing::EyeRegionPsnr(CompareWithTruth(actor, engine, pose, {{"neutral", 1}}, gaze));
      std::printf(" %9.2f", turned);
      EXPECT_GE(turned, ahead - 3) << "yaw " << yaw << " gaze " << gaze.transpose();
    }
    std::printf("\n");
  }
}

}  // namespace
}  // namespace omokage
