// The synthetic actor's blinks against its true views: the eyes shut and half shut,
// with the head turned up to 20 degrees, scored in the eye region (each eye's outline
// widened by 6 px), where a blink shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/face_engine.h"
#include "synthetic/truth_comparison.h"

namespace omokage {
namespace {

// The synthetic actor's eye outlines: corner, upper lid, corner, lower lid, per eye.
constexpr int kEyeOutlines[2][2] = {{0, 8}, {13, 21}};

double EyeRegionPsnr(const TruthComparison& c) {
  cv::Mat mask(c.truth.image.size(), CV_8U, cv::Scalar(0));
  for (const auto& [first, end] : kEyeOutlines) {
    Eigen::Vector2d lo = c.truth.points.row(first).transpose(), hi = lo;
    for (int i = first; i < end; ++i) {
      lo = lo.cwiseMin(c.truth.points.row(i).transpose());
      hi = hi.cwiseMax(c.truth.points.row(i).transpose());
    }
    const cv::Point a(static_cast<int>(std::floor(lo.x() - 6)),
                      static_cast<int>(std::floor(lo.y() - 6)));
    const cv::Point b(static_cast<int>(std::ceil(hi.x() + 6)),
                      static_cast<int>(std::ceil(hi.y() + 6)));
    mask(cv::Rect(a, b) & cv::Rect(cv::Point(0, 0), mask.size())).setTo(255);
  }
  cv::Mat diff;
  cv::absdiff(c.synthesized, c.truth.image, diff);
  diff.convertTo(diff, CV_64FC3);
  diff = diff.mul(diff);
  const double mse = cv::mean(diff, mask)[0] + cv::mean(diff, mask)[1] + cv::mean(diff, mask)[2];
  return 10 * std::log10(255.0 * 255.0 / (mse / 3));
}

TEST(BlinkQuality, ShutAndHalfShutEyesAgainstTheTruth) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  std::printf("%6s %10s %10s %10s\n", "yaw", "open dB", "half dB", "shut dB");
  for (double yaw : {-20.0, 0.0, 20.0}) {
    const Pose pose{yaw, 0, 0};
    const double open = EyeRegionPsnr(CompareWithTruth(actor, engine, pose, {{"neutral", 1}}));
    const double half =
        EyeRegionPsnr(CompareWithTruth(actor, engine, pose, {{"neutral", 0.5}, {"blink", 0.5}}));
    const double shut = EyeRegionPsnr(CompareWithTruth(actor, engine, pose, {{"blink", 1}}));
    std::printf("%6.0f %10.2f %10.2f %10.2f\n", yaw, open, half, shut);
    EXPECT_GE(shut, 28) << "yaw " << yaw;
    // The half-shut eye shows the open eye's iris and white, drawn about as well as the
    // open eye is (measured: open 22.6..23.6 dB, half 22.6..22.9 dB).
    EXPECT_GE(half, std::min(open, 22.0) - 0.5) << "yaw " << yaw;
  }
}

}  // namespace
}  // namespace omokage
