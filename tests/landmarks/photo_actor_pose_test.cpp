// The angle convention on actors built from photos: the pose whose synthesized points
// best fit a frontal photo's own points is yaw 0, pitch 0, whether or not that photo is
// part of the actor; and photos turned the contract's way come out so. The photos are
// the synthetic actor's true views with their points found by dlib, and a real photo
// with its mirror image.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "actor/actor.h"
#include "actor/actor_file.h"
#include "actor/pts_file.h"
#include "geometry/face_geometry.h"
#include "landmarks/actor_builder.h"
#include "landmarks/head_outline.h"
#include "landmarks/landmark_detector.h"
#include "landmarks/person_outline.h"
#include "test_photos.h"
#include "util/image_file.h"

namespace omokage {
namespace {

struct Fit {
  Pose pose;
  double rms = 0;  // pixels
};

// The (yaw, pitch) on a 0.5 degree grid whose synthesized points are nearest `points`
// (RMS over the face's points, after the best shift: where the face sits is not the
// pose; the person's outline after them is a silhouette, not a point to fit).
Fit BestPose(const FaceGeometry& geometry, const Eigen::MatrixX2d& points) {
  Fit best{{}, 1e300};
  const Eigen::VectorXd weights = Eigen::VectorXd::Unit(geometry.expression_count(), 0);
  for (double yaw = -40; yaw <= 40; yaw += 0.5) {
    for (double pitch = -30; pitch <= 30; pitch += 0.5) {
      const Pose pose{yaw, pitch, 0};
      Eigen::MatrixX2d made =
          geometry.Synthesize(geometry.TargetFromPose(pose), weights).topRows(points.rows());
      made.rowwise() += points.colwise().mean() - made.colwise().mean();
      const double rms = std::sqrt((made - points).squaredNorm() / points.rows());
      if (rms < best.rms) best = {pose, rms};
    }
  }
  return best;
}

std::string WriteView(const testing::TempDir& dir, int yaw, int pitch) {
  const std::string path =
      dir / ("view_" + std::to_string(yaw) + "_" + std::to_string(pitch) + ".png");
  testing::WriteSyntheticView(path, yaw, pitch);
  return path;
}

Eigen::MatrixX2d FoundPoints(const std::string& path) {
  static const LandmarkDetector detector;
  return ExtendIbugPoints(detector.Detect(ReadImageFile(path), path).points);
}

TEST(PhotoActorPoseTest, FrontalPhotoIsAtYawAndPitchZero) {
  testing::TempDir dir;
  const std::string left = WriteView(dir, -30, 0), front = WriteView(dir, 0, 0),
                    right = WriteView(dir, 30, 0);
  BuildLog log;
  const Actor three =
      BuildActorFromPhotos({{left, "neutral"}, {front, "neutral"}, {right, "neutral"}}, {}, &log);
  const Fit inside = BestPose(FaceGeometry(GeometryInputOf(three)), FoundPoints(front));
  std::printf("[ pose ] frontal photo in the actor: best yaw %.1f, pitch %.1f (%.2f px)\n",
              inside.pose.yaw, inside.pose.pitch, inside.rms);
  EXPECT_LE(std::abs(inside.pose.yaw), 1.0);
  EXPECT_LE(std::abs(inside.pose.pitch), 1.0);

  const Actor sides = BuildActorFromPhotos({{left, "neutral"}, {right, "neutral"}}, {}, &log);
  const Fit outside = BestPose(FaceGeometry(GeometryInputOf(sides)), FoundPoints(front));
  std::printf(
      "[ pose ] frontal photo, actor of the two 30-degree photos: best yaw %.1f, "
      "pitch %.1f (%.2f px)\n",
      outside.pose.yaw, outside.pose.pitch, outside.rms);
  EXPECT_LE(std::abs(outside.pose.yaw), 3.0);
  EXPECT_LE(std::abs(outside.pose.pitch), 5.0);
}

TEST(PhotoActorPoseTest, TurnedViewsComeOutTurnedTheContractsWay) {
  testing::TempDir dir;
  const std::string front = WriteView(dir, 0, 0), left = WriteView(dir, -30, 0),
                    right = WriteView(dir, 30, 0), up = WriteView(dir, 0, 15);
  BuildLog log;
  const Actor actor =
      BuildActorFromPhotos({{left, "neutral"}, {front, "neutral"}, {right, "neutral"}}, {}, &log);
  const FaceGeometry geometry(GeometryInputOf(actor));
  const Fit fit_up = BestPose(geometry, FoundPoints(up));
  std::printf("[ pose ] synthetic pitch 15 through dlib: best yaw %.1f, pitch %.1f\n",
              fit_up.pose.yaw, fit_up.pose.pitch);
  EXPECT_NEAR(fit_up.pose.pitch, 15, 5.0);
  EXPECT_NEAR(fit_up.pose.yaw, 0, 3.0);
  const Fit fit_right = BestPose(geometry, FoundPoints(right));
  EXPECT_NEAR(fit_right.pose.yaw, 30, 4.0);
}

// PSNR (dB) of `a` against `b` where `mask` is set.
double MaskedPsnr(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  diff.convertTo(diff, CV_64FC3);
  diff = diff.mul(diff);
  const cv::Scalar mean = cv::mean(diff, mask);
  const double mse = (mean[0] + mean[1] + mean[2]) / 3;
  return 10 * std::log10(255.0 * 255.0 / std::max(mse, 1e-12));
}

// The frontal view made from the two 30-degree photos alone, posed by the frontal
// photo's own points as a sample, against that photo, over the face (the hull of its
// 68 points, less a 4-pixel rim); and the same with the frontal photo in the actor.
TEST(PhotoActorPoseTest, FrontalViewFromTheSidesLooksLikeTheFrontalPhoto) {
  testing::TempDir dir;
  const std::string left = WriteView(dir, -30, 0), front = WriteView(dir, 0, 0),
                    right = WriteView(dir, 30, 0);
  BuildLog log;
  SaveActor(BuildActorFromPhotos({{left, "neutral"}, {right, "neutral"}}, {}, &log), dir / "sides");
  SaveActor(
      BuildActorFromPhotos({{left, "neutral"}, {front, "neutral"}, {right, "neutral"}}, {}, &log),
      dir / "three");
  const Eigen::MatrixX2d points = FoundPoints(front);
  SavePts(dir / "front.pts", AddPersonOutline(ReadImageFile(front), points));
  std::string err;
  ASSERT_EQ(
      testing::ShellStatus(std::string(OMOKAGE_BINARY) + " frame " + (dir / "sides/actor.yaml") +
                               " --sample " + (dir / "front.pts") + " -o " + (dir / "made.png"),
                           &err),
      0)
      << err;
  std::vector<cv::Point> outline;
  for (int i = 0; i < 68; ++i) outline.emplace_back(int(points(i, 0)), int(points(i, 1)));
  std::vector<cv::Point> hull;
  cv::convexHull(outline, hull);
  const cv::Mat truth = ReadImageFile(front);
  cv::Mat mask(truth.size(), CV_8U, cv::Scalar(0));
  cv::fillConvexPoly(mask, hull, cv::Scalar(255));
  // Not the outline itself: there the face is feathered into the background.
  cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
  const double psnr = MaskedPsnr(ReadImageFile(dir / "made.png"), truth, mask);
  std::printf("[ pose ] frontal view from the two 30-degree photos: face PSNR %.2f dB\n", psnr);
  EXPECT_GE(psnr, 22.5);  // measured 23.4 dB; the aim for real photos is 26
  ASSERT_EQ(testing::ShellStatus(std::string(OMOKAGE_BINARY) + " frame " + (dir / "three") +
                                     " --yaw 0 --pitch 0 -o " + (dir / "own.png"),
                                 &err),
            0)
      << err;
  const double own = MaskedPsnr(ReadImageFile(dir / "own.png"), truth, mask);
  std::printf("[ pose ] yaw 0, pitch 0 with the frontal photo in the actor: face PSNR %.2f dB\n",
              own);
  EXPECT_GE(own, 45.0);
}

}  // namespace
}  // namespace omokage
