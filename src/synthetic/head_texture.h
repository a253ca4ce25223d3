// Procedural, deterministic textures of the synthetic head with baked soft lighting
// (a key light from the upper left front, a fill from the right, ambient): the surface
// looks the same from every view.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace omokage::synthetic {

constexpr int kSkinTextureSize = 1024;  // texels over the skin's (s, t) square
constexpr int kEyeTextureSize = 256;    // texels over an eyeball's front (x, y) in [-1, 1]

/// The skin texture (CV_8UC3 BGR) of an expression: the neutral skin plus that
/// expression's own wrinkles. Built on first use (thread-safe); the reference stays valid.
const cv::Mat& SkinTexture(int expression);
/// The eyeball texture (CV_8UC3 BGR): sclera, iris, pupil, a highlight.
const cv::Mat& EyeTexture();

/// Baked lighting: the colour (BGR, [0, 1]) of a surface with RGB albedo and unit normal
/// (head frame: X right, Y down, Z away from the camera).
Eigen::Vector3f ShadeToBgr(const Eigen::Vector3d& normal, const Eigen::Vector3f& albedo_rgb);

}  // namespace omokage::synthetic
