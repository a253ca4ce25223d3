// The synthetic actor's eye region, where blinks and gazes show: each eye's outline
// (corner, upper lid, corner, lower lid) widened by 6 px.
#pragma once

#include <cmath>
#include <opencv2/core.hpp>

#include "synthetic/truth_comparison.h"

namespace omokage::testing {

// The points of each eye's outline: [first, end) in the synthetic actor's points.
inline constexpr int kEyeOutlines[2][2] = {{0, 8}, {13, 21}};

// Colour PSNR (dB) of the synthesis against the truth in the eye region.
inline double EyeRegionPsnr(const TruthComparison& c) {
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
  const cv::Scalar mean = cv::mean(diff, mask);
  const double mse = mean[0] + mean[1] + mean[2];
  return 10 * std::log10(255.0 * 255.0 / (mse / 3));
}

}  // namespace omokage::testing
