// The face layer over a background, with a feathered seam at the mesh border.
#pragma once

#include <opencv2/core.hpp>

#include "texture/warp.h"

namespace omokage {

/// Opacity of the face layer, roi-sized CV_32F in [0, 1]: 0 outside the drawn mesh and
/// rising across a seam `feather` pixels wide inside it, so the border is anti-aliased
/// and the face fades into the background. At a straight border the pixel d whole pixels
/// in gets alpha = min(1, (d + 0.5) / r), r = round(feather); it comes from a
/// (2r+1)-wide box filter of the coverage (cheap at any r). feather < 0.5: alpha is the
/// coverage itself (hard edge). The canvas edge is not a seam: a face cut by it stays
/// opaque there. The compositing below uses exactly these values.
void FaceAlpha(const FaceLayer& layer, double feather, cv::Mat& alpha);
cv::Mat FaceAlpha(const FaceLayer& layer, double feather);

/// The face layer blended into `canvas` (CV_8UC3 BGR, holding the background already),
/// in place; only the layer's roi is touched. Up to `threads` threads share its rows
/// (RunTogether), each at least 64 of them.
void CompositeOnto(const FaceLayer& layer, double feather, cv::Mat& canvas, int threads = 1);

/// The face layer over `background` (CV_8UC3, canvas-sized) into `out` (its buffer is
/// reused when it has the size already).
void CompositeInto(const FaceLayer& layer, const cv::Mat& background, double feather,
                   cv::Mat& out, int threads = 1);
/// The same as a new image.
cv::Mat Composite(const FaceLayer& layer, const cv::Mat& background, double feather);

}  // namespace omokage
