#include "texture/composite.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "util/error.h"

namespace omokage {

void FaceAlpha(const FaceLayer& layer, double feather, cv::Mat& alpha) {
  layer.coverage.convertTo(alpha, CV_32F, 1.0 / 255);
  const int r = static_cast<int>(std::lround(std::min(feather, 1000.0)));
  if (layer.roi.area() == 0 || r < 1) return;
  // The roi keeps an undrawn margin where it is inside the canvas, so replicating its
  // border adds undrawn pixels there and drawn ones where the canvas edge cuts the face.
  thread_local cv::Mat blurred;
  cv::boxFilter(alpha, blurred, CV_32F, cv::Size(2 * r + 1, 2 * r + 1), cv::Point(-1, -1), true,
                cv::BORDER_REPLICATE);
  // At a straight border, blurred = (r + 1 + d) / (2r + 1) for the pixel d pixels in.
  const float gain = (2.0f * r + 1) / r;
  for (int y = 0; y < alpha.rows; ++y) {
    float* a = alpha.ptr<float>(y);
    const float* b = blurred.ptr<float>(y);
    for (int x = 0; x < alpha.cols; ++x) {
      a[x] = a[x] > 0 ? std::clamp((b[x] - 0.5f) * gain, 0.0f, 1.0f) : 0.0f;
    }
  }
}

cv::Mat FaceAlpha(const FaceLayer& layer, double feather) {
  cv::Mat alpha;
  FaceAlpha(layer, feather, alpha);
  return alpha;
}

void CompositeInto(const FaceLayer& layer, const cv::Mat& background, double feather,
                   cv::Mat& out) {
  if (background.type() != CV_8UC3 ||
      (layer.roi & cv::Rect(0, 0, background.cols, background.rows)) != layer.roi) {
    throw Failure("Composite: the background must be 8-bit colour and hold the face layer");
  }
  background.copyTo(out);
  if (layer.roi.area() == 0) return;
  thread_local cv::Mat alpha;
  FaceAlpha(layer, feather, alpha);
  cv::Mat region = out(layer.roi);
  for (int y = 0; y < region.rows; ++y) {
    const float* a = alpha.ptr<float>(y);
    const uint8_t* face = layer.colour.ptr<uint8_t>(y);
    uint8_t* dst = region.ptr<uint8_t>(y);
    for (int x = 0; x < region.cols; ++x) {
      if (a[x] <= 0) continue;
      for (int ch = 0; ch < 3; ++ch) {
        const float mixed = dst[3 * x + ch] + a[x] * (face[3 * x + ch] - dst[3 * x + ch]);
        dst[3 * x + ch] = static_cast<uint8_t>(std::clamp(mixed + 0.5f, 0.0f, 255.0f));
      }
    }
  }
}

cv::Mat Composite(const FaceLayer& layer, const cv::Mat& background, double feather) {
  cv::Mat out;
  CompositeInto(layer, background, feather, out);
  return out;
}

}  // namespace omokage
