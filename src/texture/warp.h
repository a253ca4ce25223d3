// The face layer (method §3.3): every front-facing output triangle filled with the
// weighted average of the photos' bilinear samples through per-triangle affine maps.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "texture/texture_source.h"

namespace omokage {

/// One face to warp.
struct WarpRequest {
  Eigen::MatrixX2d points;  ///< #P by 2, output pixels (pixel centres at integers)
  Eigen::VectorXd weights;  ///< #V texture weights, >= 0 (renormalised per triangle)
  /// #P rough depths (larger = farther, any unit). Where front-facing triangles overlap
  /// the nearest surface wins (per-pixel test on the interpolated depth). Empty: no
  /// depth test, later triangles of the mesh cover earlier ones.
  Eigen::VectorXd depth;
  cv::Size canvas;  ///< output size, pixels
  int threads = 1;
  /// Each photo's colours mapped per channel onto the weighted mean face colour of the
  /// photos that contribute (colour_match.h: exposure and white balance), so that the
  /// blend shows no seams where it changes photos. A photo alone keeps its own pixels.
  bool match_colours = true;
  /// Triangles textured by `silhouette_weights` (#V) instead of `weights`: one flag per
  /// mesh triangle, or empty for none (the outline beyond the photos' directions is drawn
  /// as at the nearest covered one, geometry/silhouette.h, and so is its texture).
  std::vector<bool> silhouette_triangles = {};
  Eigen::VectorXd silhouette_weights = {};
};

/// The warped face: only the part of the canvas it can touch is stored.
struct FaceLayer {
  cv::Rect roi;      ///< where colour and coverage sit on the canvas
  cv::Mat colour;    ///< roi-sized CV_8UC4: B, G, R, unused; undefined where coverage is 0
  cv::Mat coverage;  ///< roi-sized CV_8U: 255 where a triangle was drawn, 0 elsewhere
};

/// Rasterises the output mesh. A triangle is drawn when its output area has its front
/// sign (back faces are culled). Its pixels average the photos that see it from the
/// front, with `weights` times ForeshorteningWeight (texture_weights.h; within each
/// group of photos, the group's total kept) renormalised over them; when none of the
/// weighted photos sees it, the photo that shows it largest for its scale is used alone.
/// Pixel (x, y) belongs to a triangle
/// when its centre lies inside, or on a left or top edge (no cracks, no double cover).
/// Throws InputError on sizes that do not match the source, Failure on non-finite points.
FaceLayer WarpFace(const TextureSource& source, const WarpRequest& request);
/// The same into `layer`, reusing its buffers when the sizes allow (for frame loops).
void WarpFace(const TextureSource& source, const WarpRequest& request, FaceLayer& layer);

}  // namespace omokage
