#include "geometry/pose.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <sstream>

namespace omokage {
namespace {

TEST(PoseTest, CameraFromHeadIsARotation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  for (int i = 0; i < 200; ++i) {
    const Pose pose{angle(rng), angle(rng), angle(rng)};
    const Eigen::Matrix3d r = CameraFromHead(pose);
    EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12) << pose;
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12) << pose;
  }
}

TEST(PoseTest, NoseMovesAsTheContractSays) {
  // The nose tip is in front of the face: Z < 0 relative to the centroid.
  Eigen::MatrixX3d reference(4, 3);
  reference << 100, 100, 0,  //
      200, 100, 0,           //
      150, 150, -40,         //
      150, 200, 20;
  const Eigen::MatrixX2d still = ProjectAboutCentroid(reference, {});
  EXPECT_LT((still - reference.leftCols<2>()).norm(), 1e-12);
  const Eigen::MatrixX2d yawed = ProjectAboutCentroid(reference, {20, 0, 0});
  EXPECT_GT(yawed(2, 0), still(2, 0));  // right for positive yaw
  const Eigen::MatrixX2d pitched = ProjectAboutCentroid(reference, {0, 20, 0});
  EXPECT_LT(pitched(2, 1), still(2, 1));  // up (smaller y) for positive pitch
  // Positive roll turns the face clockwise on screen (y down): the right eye goes down.
  const Eigen::MatrixX2d rolled = ProjectAboutCentroid(reference, {0, 0, 20});
  EXPECT_GT(rolled(1, 1), still(1, 1));
  EXPECT_LT(rolled(0, 1), still(0, 1));
  // The centroid does not move.
  EXPECT_LT((yawed.colwise().mean() - still.colwise().mean()).norm(), 1e-12);
}

TEST(PoseTest, ViewingAngleIgnoresRoll) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-60.0, 60.0);
  for (int i = 0; i < 100; ++i) {
    const double yaw = angle(rng);
    const double roll = angle(rng);
    const Eigen::Matrix3d a = CameraFromHead({0, 0, 0});
    const Eigen::Matrix3d b = CameraFromHead({yaw, 0, roll});
    EXPECT_NEAR(ViewingAngleDegrees(a, b), std::abs(yaw), 1e-9);
    const Eigen::Matrix3d c = CameraFromHead({0, yaw, 0});
    EXPECT_NEAR(ViewingAngleDegrees(a, c), std::abs(yaw), 1e-9);
  }
  EXPECT_NEAR(ViewingAngleDegrees(CameraFromHead({0.001, 0, 0}), Eigen::Matrix3d::Identity()),
              0.001, 1e-12);
}

TEST(PoseTest, PoseFromRotationInvertsCameraFromHead) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> turn(-179.0, 179.0), tilt(-89.0, 89.0);
  for (int i = 0; i < 200; ++i) {
    const Pose pose{turn(rng), tilt(rng), turn(rng)};
    const Pose back = PoseFromRotation(CameraFromHead(pose));
    EXPECT_NEAR(back.yaw, pose.yaw, 1e-7) << pose;
    EXPECT_NEAR(back.pitch, pose.pitch, 1e-7) << pose;
    EXPECT_NEAR(back.roll, pose.roll, 1e-7) << pose;
  }
  // Looking straight up: yaw and roll merge; the rotation is still reproduced.
  const Eigen::Matrix3d up = CameraFromHead({25, 90, 10});
  EXPECT_LT((CameraFromHead(PoseFromRotation(up)) - up).norm(), 1e-7);
}

// Eyes turned by GazeAtCamera inside a head at any pose look straight into the lens.
TEST(PoseTest, GazeAtCameraPointsTheEyesAtTheLens) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> yaw(-80.0, 80.0), pitch(-80.0, 80.0), roll(-180, 180);
  for (int i = 0; i < 200; ++i) {
    const Pose head{yaw(rng), pitch(rng), roll(rng)};
    const Eigen::Vector2d gaze = GazeAtCamera(head);
    const Eigen::Vector3d eyes_front = CameraFromHead(head) *
                                       CameraFromHead(Pose{gaze.x(), gaze.y(), 0}) *
                                       Eigen::Vector3d(0, 0, -1);
    EXPECT_LT((eyes_front - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12) << head;
  }
  // Only a turn of the head needs one of the eyes: facing the camera, they look ahead.
  EXPECT_LT(GazeAtCamera(Pose{0, 0, 35}).norm(), 1e-12);
  EXPECT_NEAR(GazeAtCamera(Pose{20, 0, 0}).x(), -20, 1e-12);
  EXPECT_NEAR(GazeAtCamera(Pose{0, -12, 0}).y(), 12, 1e-12);
}

TEST(PoseTest, PrintsItsAngles) {
  std::ostringstream os;
  os << Pose{1.5, -2, 3};
  EXPECT_EQ(os.str(), "{yaw 1.5, pitch -2, roll 3}");
}

}  // namespace
}  // namespace omokage
