// Test inputs for the texture stage: drawn photos and grid meshes with exact points.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "geometry/mesh.h"

namespace omokage::testing {

/// A cols x rows grid of points over `rect` (#P by 2, row-major) and its triangles,
/// each with positive SignedTriangleArea2.
struct Grid {
  Eigen::MatrixX2d points;
  TriangleMesh mesh;
};

inline Grid MakeGrid(int cols, int rows, cv::Rect2d rect) {
  Grid g;
  g.points.resize(cols * rows, 2);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      g.points.row(r * cols + c) << rect.x + rect.width * c / (cols - 1),
          rect.y + rect.height * r / (rows - 1);
    }
  }
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < cols; ++c) {
      const int p = r * cols + c;
      g.mesh.push_back({p, p + 1, p + cols});
      g.mesh.push_back({p + 1, p + cols + 1, p + cols});
    }
  }
  return g;
}

/// A photo with detail everywhere: seeded noise under drawn shapes.
inline cv::Mat MakePhoto(cv::Size size, uint64_t seed) {
  cv::Mat image(size, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
  cv::GaussianBlur(image, image, cv::Size(5, 5), 1.5);
  for (int i = 0; i < 12; ++i) {
    const cv::Point centre(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const cv::Scalar colour(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256));
    cv::circle(image, centre, rng.uniform(5, size.width / 4), colour, 3, cv::LINE_AA);
  }
  return image;
}

/// A face layer's colour (4-byte pixels: B, G, R, unused) as a BGR image.
inline cv::Mat Bgr(const cv::Mat& bgrx) {
  cv::Mat bgr;
  cv::cvtColor(bgrx, bgr, cv::COLOR_BGRA2BGR);
  return bgr;
}

/// One pixel of a face layer's colour as BGR.
inline cv::Vec3b BgrAt(const cv::Mat& bgrx, cv::Point p) {
  const cv::Vec4b c = bgrx.at<cv::Vec4b>(p);
  return {c[0], c[1], c[2]};
}

/// Peak signal-to-noise ratio (dB) of `a` against `b` over the pixels where `mask` != 0.
inline double Psnr(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  diff.convertTo(diff, CV_64F);
  diff = diff.mul(diff);
  const double pixels = cv::countNonZero(mask);
  const cv::Scalar sum = cv::sum(diff.setTo(0, mask == 0));
  const double mse = (sum[0] + sum[1] + sum[2]) / (3 * pixels);
  return mse == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace omokage::testing
