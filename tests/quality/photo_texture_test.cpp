// Texture from photos that differ as real ones do, on the synthetic actor whose true views
// are known: exposure and white balance that change from photo to photo, and views beyond
// the photos' directions (the near cheek).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/face_engine.h"
#include "synthetic/synthetic_actor.h"

namespace omokage {
namespace {

const cv::Scalar kMagenta(255, 0, 255);  // a background no face pixel has

Actor ActorWithViews(const std::string& views) {
  SyntheticActorOptions options;
  options.views = ParseSyntheticViews(views);
  return MakeSyntheticActor(options);
}

// The face at `pose` (neutral) over magenta without a seam.
FaceRequest At(const FaceEngine& engine, const Pose& pose) {
  FaceRequest r;
  r.target = engine.geometry().TargetFromPose(pose);
  r.expression_weights = Eigen::VectorXd::Unit(engine.geometry().expression_count(), 0);
  r.background.colour = kMagenta;
  r.feather = 0;
  return r;
}

cv::Mat FaceOf(const cv::Mat& frame) {
  cv::Mat background;
  cv::inRange(frame, kMagenta, kMagenta, background);
  return background == 0;
}

// The photo of `view` darkened and tinted per channel, as by another exposure and white
// balance.
void Retint(Actor& actor, int view, const cv::Scalar& gains) {
  cv::Mat tinted;
  cv::multiply(actor.views[view].image, gains, tinted);
  actor.views[view].image = tinted;
}

// How much the per-channel ratio `frame / reference` varies over the face (its 5th to
// 95th percentile, the largest over the channels): 0 when the frame is the reference times
// one colour everywhere, large when it changes from one triangle to the next.
double RatioSpread(const cv::Mat& frame, const cv::Mat& reference, const cv::Mat& face) {
  double spread = 0;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> ratios;
    for (int y = 0; y < frame.rows; ++y) {
      for (int x = 0; x < frame.cols; ++x) {
        const double r = reference.at<cv::Vec3b>(y, x)[c];
        if (face.at<uint8_t>(y, x) && r >= 40) ratios.push_back(frame.at<cv::Vec3b>(y, x)[c] / r);
      }
    }
    std::sort(ratios.begin(), ratios.end());
    spread = std::max(spread, ratios[ratios.size() * 95 / 100] - ratios[ratios.size() * 5 / 100]);
  }
  return spread;
}

TEST(PhotoTexture, ExposureAndWhiteBalanceAreMatchedAcrossTheBlend) {
  const std::string views = "neutral:-30:0,neutral:30:0";
  const FaceEngine clean(ActorWithViews(views));
  Actor tinted_actor = ActorWithViews(views);
  Retint(tinted_actor, 1, cv::Scalar(0.65, 0.8, 0.95));
  const FaceEngine tinted(tinted_actor);
  for (double yaw : {-15.0, 0.0, 15.0}) {
    const FaceRequest request = At(clean, {yaw, 0, 0});
    const cv::Mat reference = clean.Render(request);
    const cv::Mat matched = tinted.Render(request);
    FaceRequest unmatched_request = request;
    unmatched_request.match_colours = false;
    const cv::Mat unmatched = tinted.Render(unmatched_request);
    cv::Mat face = FaceOf(reference) & FaceOf(matched) & FaceOf(unmatched);
    cv::erode(face, face, cv::Mat(), cv::Point(-1, -1), 2);
    ASSERT_GT(cv::countNonZero(face), 20000);
    const double with = RatioSpread(matched, reference, face);
    const double without = RatioSpread(unmatched, reference, face);
    std::printf("yaw %+.0f: colour ratio spread over the face %.3f matched, %.3f unmatched\n", yaw,
                with, without);
    EXPECT_LT(with, 0.05) << "yaw " << yaw;
    EXPECT_GT(without, 2 * with) << "yaw " << yaw;
  }
}

TEST(PhotoTexture, APhotosOwnPoseGivesItBackExactlyWhateverTheOthersExposure) {
  Actor actor = ActorWithViews("neutral:-30:0,neutral:30:0");
  Retint(actor, 1, cv::Scalar(0.65, 0.8, 0.95));
  const FaceEngine engine(actor);
  for (int view = 0; view < 2; ++view) {
    FaceRequest r = At(engine, {});
    r.target = engine.geometry().TargetFromSample(actor.views[view].points);
    const cv::Mat out = engine.Render(r);
    cv::Mat face = FaceOf(out);
    cv::erode(face, face, cv::Mat(), cv::Point(-1, -1), 1);
    ASSERT_GT(cv::countNonZero(face), 20000);
    cv::Mat diff;
    cv::absdiff(out, actor.views[view].image, diff);
    diff.setTo(0, face == 0);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "view " << view << ": not bit-exact";
  }
}

// From a frontal photo and one from the other side, the view turned 30 degrees the
// other way: its near cheek faces away from the side photo, and only the frontal one
// shows it.
TEST(PhotoTexture, ExtrapolationCoversTheNearCheek) {
  struct Case {
    std::string views;
    double yaw;
  };
  for (const Case& c :
       {Case{"neutral:0:0,neutral:-30:0", 30}, Case{"neutral:0:0,neutral:30:0", -30}}) {
    const FaceEngine engine(ActorWithViews(c.views));
    const cv::Mat face = FaceOf(engine.Render(At(engine, {c.yaw, 0, 0})));
    const TrueView truth = RenderTrueView({c.yaw, 0, 0}, {});
    const double covered =
        cv::countNonZero(face & truth.face) / static_cast<double>(cv::countNonZero(truth.face));
    std::printf("%s at yaw %+.0f: %.4f of the true face covered\n", c.views.c_str(), c.yaw,
                covered);
    // Measured 0.9995 (0.9525 when the front side of a triangle was what most photos show).
    EXPECT_GE(covered, 0.995) << c.views;
  }
}

}  // namespace
}  // namespace omokage
