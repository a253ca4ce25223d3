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

/// What shows behind the face: an image or, when that is empty, a colour. The engine
/// takes any 8-bit image and resizes it to its canvas (FaceEngine); CompositeFrame wants
/// it CV_8UC3 and canvas-sized already.
struct Background {
  cv::Scalar colour{0, 0, 0};  ///< B, G, R, 0..255; used when `image` is empty
  cv::Mat image;
};

/// One frame of a sequence drawn into the same canvas (CV_8UC3 BGR): `canvas` shows the
/// backdrop everywhere but perhaps within `stale` (the rectangle the face was drawn in
/// last time; the whole canvas when it holds anything else). Afterwards it shows the face
/// layer over the backdrop. Only `stale` and the layer's roi are written, each pixel once:
/// under the face the backdrop is read only where the seam or no triangle lets it show.
/// Up to `threads` threads share the roi's rows (RunTogether), each at least 64 of them.
void CompositeFrame(const FaceLayer& layer, const Background& backdrop, double feather,
                    const cv::Rect& stale, cv::Mat& canvas, int threads = 1);

/// The face layer over `background` (CV_8UC3, canvas-sized) into `out` (its buffer is
/// reused when it has the size already; `out` may be `background` itself).
void CompositeInto(const FaceLayer& layer, const cv::Mat& background, double feather, cv::Mat& out,
                   int threads = 1);
/// The same as a new image.
cv::Mat Composite(const FaceLayer& layer, const cv::Mat& background, double feather);

}  // namespace omokage
