// The synthetic head's software renderer: z-buffered, supersampled, orthographic, in the
// contract's pixel frame (head frame in pixels; a point Q is shown at (R (Q - c) + c).xy,
// c = centroid of the stable points, which sits at the image centre).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "geometry/pose.h"

namespace omokage::synthetic {

struct RenderOptions {
  int size = 512;             ///< output is size by size pixels
  int supersample = 3;        ///< samples per pixel along each axis (odd: one sits at the centre)
  bool keep_samples = false;  ///< fill HeadRender::part and ::param
};

struct HeadRender {
  cv::Mat image;              ///< CV_8UC3 BGR, size by size
  cv::Mat mask;               ///< CV_8U 0/255: the person's matte (TrueView::mask)
  cv::Mat face;               ///< CV_8U 0/255: the face region (TrueView::face)
  Eigen::MatrixX2d points;    ///< #P by 2, pixels
  Eigen::MatrixX3d points3d;  ///< #P by 3, pixels, head frame (before rotation)
  // Per sample (size*supersample square), when keep_samples: sample (i, j) sits at pixel
  // ((i + 0.5) / supersample - 0.5, (j + 0.5) / supersample - 0.5).
  cv::Mat part;   ///< CV_8U: the visible Part (head_expressions.h)
  cv::Mat param;  ///< CV_32FC2: the visible skin's (s, t), -1 elsewhere
  /// #P, when keep_samples: whether the view shows the feature point, nothing of the
  /// head in front of it (PointShownBy).
  std::vector<bool> visible;
};

/// Pixels per model unit at an image size.
double PixelsPerUnit(int size);
/// What a render shows where the person is not, alone: CV_8UC3 BGR, size by size.
cv::Mat BackgroundImage(int size);
/// A model-unit point in the head frame, pixels, at an image size.
Eigen::Vector3d HeadFromModel(const Eigen::Vector3d& model, int size);

/// Renders the head at `pose` with expression weights (#E, in ExpressionNames() order,
/// summing to 1; texture weights are clamped to >= 0 and renormalised).
HeadRender RenderHead(const Pose& pose, const Eigen::VectorXd& weights,
                      const RenderOptions& options = {});

/// The feature points as RenderHead(pose, weights, {size}).points gives them, without
/// rendering.
Eigen::MatrixX2d HeadViewPoints(const Pose& pose, const Eigen::VectorXd& weights, int size);

/// The feature points (#P by 3, pixels, head frame) with expression weights.
Eigen::MatrixX3d HeadFeaturePoints(const Eigen::VectorXd& weights, int size);

}  // namespace omokage::synthetic
