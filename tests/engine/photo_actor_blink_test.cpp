// A photo actor without photos of its eyes closed still blinks: the engine makes them
// from its open-eyed photos, closing the lids fully over lid skin, never over the open
// eye or the photo's background. Built by the real `omokage actor build` from views of
// the synthetic actor (any face dlib finds would do).
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "../landmarks/test_photos.h"
#include "actor/actor_file.h"
#include "engine/face_engine.h"

namespace omokage {
namespace {

using testing::ShellStatus;
using testing::TempDir;

const Actor& PhotoActor() {
  static const Actor actor = [] {
    TempDir dir("blink-actor");
    std::string photos;
    for (int yaw : {-25, 0, 25}) {
      const std::string photo = dir / ("view" + std::to_string(yaw + 30) + ".png");
      testing::WriteSyntheticView(photo, yaw, 0);
      photos += " " + photo;
    }
    std::string err;
    EXPECT_EQ(
        ShellStatus(
            std::string(OMOKAGE_BINARY) + " actor build" + photos + " -o " + (dir / "actor"), &err),
        0)
        << err;
    return LoadActor(dir.path() / "actor" / "actor.yaml");
  }();
  return actor;
}

FaceRequest RequestAt(const FaceEngine& engine, double yaw, double blink) {
  FaceRequest r;
  r.target = engine.geometry().TargetFromPose({yaw, 0, 0});
  r.expression_weights = Eigen::VectorXd::Unit(engine.geometry().expression_count(), 0);
  r.blink = blink;
  return r;
}

// Where the open eyes are in the picture: the iBUG eye outlines, filled.
cv::Mat OpenEyes(const Eigen::MatrixX2d& points, cv::Size size) {
  cv::Mat mask(size, CV_8U, cv::Scalar(0));
  for (int first : {36, 42}) {
    std::vector<cv::Point> outline;
    for (int i = first; i < first + 6; ++i) {
      outline.emplace_back(cvRound(points(i, 0)), cvRound(points(i, 1)));
    }
    cv::fillConvexPoly(mask, outline, cv::Scalar(255));
  }
  return mask;
}

// The share of the masked pixels that are white or grey, as an eye's white and the
// photos' background are and skin, lashes and an iris are not.
double WhiteOrGreyShare(const cv::Mat& bgr, const cv::Mat& mask) {
  int grey = 0, all = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      if (!mask.at<uchar>(y, x)) continue;
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      ++all;
      grey += hi - lo < 30 && (p[0] + p[1] + p[2]) > 3 * 110;
    }
  }
  return all ? double(grey) / all : 0;
}

TEST(PhotoActorBlink, TheEngineMakesClosedEyesViewsFromTheOpenOnes) {
  const Actor& actor = PhotoActor();
  ASSERT_EQ(actor.ExpressionIndex("blink"), -1);
  const FaceEngine engine(actor);
  EXPECT_GE(engine.actor().ExpressionIndex("blink"), 0);
  EXPECT_EQ(engine.actor().views.size(), 2 * actor.views.size());
  EXPECT_TRUE(engine.eyelids().can_blink());
  // An actor that has its own blink photos keeps them.
  const FaceEngine again(engine.actor());
  EXPECT_EQ(again.actor().views.size(), engine.actor().views.size());
}

TEST(PhotoActorBlink, ABlinkClosesTheLidsFullyOverSkin) {
  const FaceEngine engine(PhotoActor());
  for (double yaw : {-15.0, 0.0, 15.0}) {
    const Eigen::MatrixX2d open = engine.Points(RequestAt(engine, yaw, 0));
    const Eigen::MatrixX2d shut = engine.Points(RequestAt(engine, yaw, 1));
    const Eigen::MatrixX2d half = engine.Points(RequestAt(engine, yaw, 0.5));
    for (const auto& [upper, lower] : {std::pair{37, 41}, {38, 40}, {43, 47}, {44, 46}}) {
      EXPECT_GT((open.row(lower) - open.row(upper)).norm(), 3) << "yaw " << yaw;
      EXPECT_LT((shut.row(lower) - shut.row(upper)).norm(), 1) << "yaw " << yaw;
      EXPECT_NEAR((half.row(lower) - half.row(upper)).norm(),
                  0.5 * (open.row(lower) - open.row(upper)).norm(), 1)
          << "yaw " << yaw;
    }
    const cv::Mat eyes = OpenEyes(open, engine.actor().views[0].image.size());
    const MattedFace open_face = engine.RenderMatted(RequestAt(engine, yaw, 0));
    const MattedFace shut_face = engine.RenderMatted(RequestAt(engine, yaw, 1));
    EXPECT_GT(WhiteOrGreyShare(open_face.colour, eyes), 0.15) << "the eyes' white, yaw " << yaw;
    EXPECT_LT(WhiteOrGreyShare(shut_face.colour, eyes), 0.01) << "lid skin over it, yaw " << yaw;
    cv::Mat uncovered;
    cv::bitwise_and(shut_face.matte < 255, eyes, uncovered);
    EXPECT_EQ(cv::countNonZero(uncovered), 0) << "no background where the eyes were, yaw " << yaw;
  }
}

}  // namespace
}  // namespace omokage
