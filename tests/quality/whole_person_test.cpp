// The whole person against the synthetic actor's truth: the mesh covers the hair, ears,
// neck and the inside of the mouth, so the synthesized person (over the true view's own
// background) is scored over the true matte and its own coverage together, and its
// coverage against the true matte. Prints the table; asserts floors a little under what
// this code measures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "engine/face_engine.h"
#include "synthetic/head_model.h"
#include "synthetic/truth_comparison.h"

namespace omokage {
namespace {

// Measured at 512 px (see the printed table): worst person PSNR 20.3 dB and worst IoU
// 0.964, at pitch -20 and yaw -30 where the photos turned 30 degrees put their own
// background's colour on the shoulders they see outside their frame; at pitch 0 and +20
// the worst are 21.9 dB and 0.965. Face median 31.9 dB. With the 3-pixel seam: 19.7,
// 0.952; 21.1, 0.952. Before the shoulders' outline, the ears' joins and the photos
// tipped forward and back: 16.8, 0.926; 20.1, 0.941; 30.5.
constexpr double kWorstPersonPsnrFloor = 20.0;
constexpr double kLevelPersonPsnrFloor = 21.6;  // pitch 0 and +20
constexpr double kWorstIouFloor = 0.96;
constexpr double kLevelIouFloor = 0.96;  // pitch 0 and +20
constexpr double kMedianFacePsnrFloor = 31.5;

struct Case {
  Pose pose;
  ExpressionMix mix;
};

TEST(WholePerson, PosesAndExpressionsAgainstTheTrueMatte) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  std::vector<Case> cases;
  for (double yaw : {-30.0, 0.0, 30.0}) {
    for (double pitch : {-20.0, 0.0, 20.0}) cases.push_back({{yaw, pitch, 0}, {{"neutral", 1}}});
  }
  cases.push_back({{10, 5, 0}, {{"smiling", 0.5}, {"neutral", 0.5}}});
  cases.push_back({{-15, 10, 0}, {{"mouth_a", 1}}});
  std::printf("%6s %6s  %-22s %9s %7s %8s\n", "yaw", "pitch", "expression", "person dB", "IoU",
              "face dB");
  double worst_psnr = 1e9, worst_iou = 1e9, level_psnr = 1e9, level_iou = 1e9;
  std::vector<double> face;
  for (const Case& c : cases) {
    const TruthComparison s = CompareWithTruth(actor, engine, c.pose, c.mix);
    std::string mix;
    for (const auto& [name, w] : c.mix) mix += (mix.empty() ? "" : "+") + name;
    std::printf("%6.0f %6.0f  %-22s %9.2f %7.4f %8.2f\n", c.pose.yaw, c.pose.pitch, mix.c_str(),
                s.person_psnr, s.matte_iou, s.psnr);
    worst_psnr = std::min(worst_psnr, s.person_psnr);
    worst_iou = std::min(worst_iou, s.matte_iou);
    if (c.pose.pitch >= 0) {
      level_psnr = std::min(level_psnr, s.person_psnr);
      level_iou = std::min(level_iou, s.matte_iou);
    }
    face.push_back(s.psnr);
  }
  std::nth_element(face.begin(), face.begin() + face.size() / 2, face.end());
  const double median_face = face[face.size() / 2];
  std::printf(
      "worst person PSNR %.2f dB (%.2f at pitch >= 0), worst IoU %.4f (%.4f), "
      "median face PSNR %.2f dB\n",
      worst_psnr, level_psnr, worst_iou, level_iou, median_face);
  EXPECT_GE(worst_psnr, kWorstPersonPsnrFloor);
  EXPECT_GE(level_psnr, kLevelPersonPsnrFloor);
  EXPECT_GE(worst_iou, kWorstIouFloor);
  EXPECT_GE(level_iou, kLevelIouFloor);
  EXPECT_GE(median_face, kMedianFacePsnrFloor);
}

// The open mouth in a true view: inside its inner-lip contour (the corners and the inner
// lip points), CV_8U 0/255.
cv::Mat MouthOpening(const TrueView& truth) {
  const std::vector<synthetic::FeaturePoint>& f = synthetic::Head().features;
  std::vector<int> upper, lower, corners;
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i].name == "upper_lip_inner") upper.push_back(static_cast<int>(i));
    if (f[i].name == "lower_lip_inner") lower.push_back(static_cast<int>(i));
    if (f[i].name.find("mouth_corner") != std::string::npos) corners.push_back(static_cast<int>(i));
  }
  std::vector<int> contour = {corners[0]};
  contour.insert(contour.end(), upper.begin(), upper.end());
  contour.push_back(corners[1]);
  contour.insert(contour.end(), lower.rbegin(), lower.rend());
  std::vector<cv::Point> polygon;
  for (int i : contour) {
    polygon.emplace_back(static_cast<int>(std::lround(truth.points(i, 0))),
                         static_cast<int>(std::lround(truth.points(i, 1))));
  }
  cv::Mat mouth(truth.mask.size(), CV_8U, cv::Scalar(0));
  cv::fillPoly(mouth, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255));
  return mouth;
}

// An open mouth is filled (teeth, tongue, its dark inside): over pure green, no green
// shows inside the open mouth, and hardly any inside the whole true matte (its rim).
TEST(WholePerson, OpenMouthShowsNoBackground) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  for (const char* expression : {"mouth_a", "mouth_o", "surprised", "smiling"}) {
    for (const Pose& pose : {Pose{0, 0, 0}, Pose{-20, 10, 0}}) {
      FaceRequest r;
      r.target = engine.geometry().TargetFromPose(pose);
      r.expression_weights =
          Eigen::VectorXd::Zero(static_cast<Eigen::Index>(actor.expressions.size()));
      r.expression_weights[actor.ExpressionIndex(expression)] = 1;
      r.background.colour = cv::Scalar(0, 255, 0);
      const cv::Mat out = engine.Render(r);
      const TrueView truth = RenderTrueView(pose, {{expression, 1}}, out.cols);
      cv::Mat green;
      cv::inRange(out, cv::Scalar(0, 250, 0), cv::Scalar(5, 255, 5), green);
      const cv::Mat mouth = MouthOpening(truth);
      const int mouth_area = cv::countNonZero(mouth & truth.mask);
      const int in_mouth = cv::countNonZero(green & mouth & truth.mask);
      const double in_matte =
          cv::countNonZero(green & truth.mask) / static_cast<double>(cv::countNonZero(truth.mask));
      std::printf(
          "%-10s yaw %+3.0f: %d of %d pixels of the open mouth green, %.4f of the "
          "matte\n",
          expression, pose.yaw, in_mouth, mouth_area, in_matte);
      EXPECT_GT(mouth_area, 200) << expression << " " << pose;  // the mouth is open
      EXPECT_EQ(in_mouth, 0) << expression << " " << pose;
      // Measured 0.010 frontal, 0.023 at yaw -20: where the mesh falls short of the silhouette.
      EXPECT_LT(in_matte, 0.03) << expression << " " << pose;
    }
  }
}

// A mouth partly open, between the neutral photos (shut) and mouth_a's (open): its inside
// comes from the open photos alone, not from the shut photos' seam of lips stretched over
// it. PSNR inside the true opening, synthesized over the true view.
TEST(WholePerson, PartlyOpenMouthIsTexturedByTheOpenPhotos) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  const ExpressionMix mix = {{"neutral", 0.3}, {"mouth_a", 0.7}};
  const TrueView truth = RenderTrueView({}, mix, actor.views[0].image.cols);
  FaceRequest r;
  r.target = engine.geometry().TargetFromPose({});
  r.expression_weights = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(actor.expressions.size()));
  r.expression_weights[actor.ExpressionIndex("neutral")] = 0.3;
  r.expression_weights[actor.ExpressionIndex("mouth_a")] = 0.7;
  r.background.image = truth.image;
  const cv::Mat out = engine.Render(r);
  const cv::Mat mouth = MouthOpening(truth);
  cv::Mat diff;
  cv::absdiff(out, truth.image, diff);
  diff.convertTo(diff, CV_64F);
  diff = diff.mul(diff);
  const cv::Scalar sum = cv::sum(diff.setTo(0, mouth == 0));
  const double mse = (sum[0] + sum[1] + sum[2]) / (3.0 * cv::countNonZero(mouth));
  const double psnr = 10 * std::log10(255.0 * 255.0 / mse);
  std::printf("0.7 mouth_a + 0.3 neutral: %d pixels of open mouth, PSNR %.2f dB\n",
              cv::countNonZero(mouth), psnr);
  // Measured 21.5 dB; 19.5 when the shut photos' lip band counted with their weight.
  EXPECT_GE(psnr, 21.0);
}

}  // namespace
}  // namespace omokage
