// The input photos as texture: images, their feature points and the shared mesh, with
// what can be known once per actor (each triangle's front side, where it is visible).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "geometry/mesh.h"

namespace omokage {

class TextureSource {
 public:
  /// Throws InputError on images that are empty or not 8-bit BGR, point matrices of
  /// different sizes or with non-finite values, or triangle indices out of range.
  ///   images  #V, CV_8UC3 BGR
  ///   points  #V, each #P by 2, pixels in its image
  ///   mesh    #T triangles over the #P points
  TextureSource(const std::vector<cv::Mat>& images, const std::vector<Eigen::MatrixX2d>& points,
                TriangleMesh mesh);

  int view_count() const { return static_cast<int>(points_.size()); }
  int point_count() const { return point_count_; }
  const TriangleMesh& mesh() const { return mesh_; }
  const Eigen::MatrixX2d& points(int view) const { return points_[view]; }
  /// The image with one replicated row at the bottom and two columns at the right, so
  /// that a bilinear sample at the last pixel (read 8 bytes at a time) stays inside.
  const cv::Mat& padded_image(int view) const { return padded_[view]; }
  cv::Size image_size(int view) const { return sizes_[view]; }

  /// +1 or -1: the sign of triangle t's area in most photos (its front side).
  int front_sign(int t) const { return front_sign_[t]; }
  /// Whether photo `view` sees triangle t from the front (non-degenerate, front sign).
  bool Visible(int view, int t) const { return visible_[view][t] != 0; }
  /// |area| of triangle t in photo `view`, pixels².
  double Area(int view, int t) const { return area_[view][t]; }

 private:
  int point_count_ = 0;
  TriangleMesh mesh_;
  std::vector<Eigen::MatrixX2d> points_;
  std::vector<cv::Mat> padded_;
  std::vector<cv::Size> sizes_;
  std::vector<int> front_sign_;
  std::vector<std::vector<char>> visible_;
  std::vector<std::vector<double>> area_;
};

/// Twice the signed area of triangle t at `points` (#P by 2): positive when its vertices
/// run clockwise on screen (y down).
double SignedTriangleArea2(const Eigen::MatrixX2d& points, const Triangle& t);

}  // namespace omokage
