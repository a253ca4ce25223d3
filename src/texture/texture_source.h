// The input photos as texture: images, their feature points and the shared mesh, with
// what can be known once per actor (each triangle's front side, where it is visible).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <vector>

#include "geometry/mesh.h"

namespace omokage {

class TextureSource {
 public:
  /// Throws InputError on images that are empty, not 8-bit BGR or over 16384 pixels a
  /// side, point matrices of different sizes or with non-finite values, or triangle
  /// indices out of range.
  ///   images  #V, CV_8UC3 BGR; shared, not copied (texels are made from them later),
  ///           so they must not change afterwards
  ///   points  #V, each #P by 2, pixels in its image
  ///   mesh    #T triangles over the #P points
  ///   groups  #V group of each photo (an actor's expressions: photos of one expression are
  ///           compared for Foreshortening), or empty: all photos in one group
  TextureSource(const std::vector<cv::Mat>& images, const std::vector<Eigen::MatrixX2d>& points,
                TriangleMesh mesh, std::vector<int> groups = {});

  int view_count() const { return static_cast<int>(points_.size()); }
  int point_count() const { return point_count_; }
  const TriangleMesh& mesh() const { return mesh_; }
  const Eigen::MatrixX2d& points(int view) const { return points_[view]; }
  /// How many levels photo `view` has: level 0 is the photo, each next one half the size
  /// of the one before (2x2 averages), down to at least 8 pixels a side. A face drawn
  /// much smaller than a photo shows it samples a smaller level: smooth instead of
  /// aliased, and fewer texels to read.
  int level_count(int view) const { return static_cast<int>(level_sizes_[view].size()); }
  /// Level `level` of photo `view` as 3-byte texels (B, G, R), CV_8UC3, with replicated
  /// rows below and columns at the right (span_kernel.h: a bilinear sample at the last
  /// pixel reads its neighbours). Three bytes, not four: a face drawn from large photos
  /// waits on memory, and reads a quarter less.
  /// A photo's levels are made when first asked for (thread-safe): a render that never
  /// uses a photo never pays for them.
  const cv::Mat& texels(int view, int level = 0) const { return LevelsOf(view)[level]; }
  /// The size of a level, without the padding.
  cv::Size level_size(int view, int level) const { return level_sizes_[view][level]; }
  cv::Size image_size(int view) const { return level_size(view, 0); }

  /// +1 or -1: the sign of triangle t's area seen from its front side (front_side.h).
  int front_sign(int t) const { return front_sign_[t]; }
  /// Whether photo `view` sees triangle t from the front (non-degenerate, front sign).
  bool Visible(int view, int t) const { return visible_[view][t] != 0; }
  /// |area| of triangle t in photo `view`, pixels².
  double Area(int view, int t) const { return area_[view][t]; }
  /// Triangle t's area in photo `view` over the photo's scale²: how large the photo shows
  /// it for its distance (photos may be at different scales). The scale² is the summed
  /// area of the triangles the photo sees.
  double NormalisedArea(int view, int t) const { return normalised_area_[view][t]; }
  /// How squarely photo `view` sees triangle t, 0..1: its NormalisedArea over the largest
  /// in the photos of its group (1: none shows it larger; near 0: nearly edge-on); 0 where
  /// it does not see it.
  double Foreshortening(int view, int t) const { return foreshortening_[view][t]; }
  int group(int view) const { return groups_[view]; }
  int group_count() const { return group_count_; }

  /// Whether the photos share triangles that every one of them sees squarely enough to
  /// compare their colours there (FaceColour).
  bool has_face_colours() const { return !colour_triangles_.empty(); }
  /// Photo `view`'s mean colour (B, G, R, 0..255) over those triangles, each counted by
  /// its mean NormalisedArea: the same part of the face in every photo, so that photos
  /// differ in it by exposure and white balance, not by what they show. Made when first
  /// asked for (thread-safe). Zeros without has_face_colours().
  const cv::Vec3d& FaceColour(int view) const;

 private:
  int point_count_ = 0;
  TriangleMesh mesh_;
  std::vector<Eigen::MatrixX2d> points_;
  std::vector<cv::Mat> images_;
  std::vector<std::vector<cv::Size>> level_sizes_;
  struct LazyLevels {
    std::once_flag made;
    std::vector<cv::Mat> texels;
  };
  // Pointers, so that a TextureSource can move although a once_flag cannot.
  std::vector<std::unique_ptr<LazyLevels>> levels_;
  const std::vector<cv::Mat>& LevelsOf(int view) const;
  std::vector<int> front_sign_;
  std::vector<std::vector<char>> visible_;
  std::vector<std::vector<double>> area_;
  std::vector<std::vector<double>> normalised_area_;
  std::vector<std::vector<double>> foreshortening_;
  std::vector<int> groups_;
  int group_count_ = 1;
  // #T weight of each triangle in FaceColour (0: not counted), and its triangles.
  std::vector<double> colour_weight_;
  std::vector<int> colour_triangles_;
  struct LazyColour {
    std::once_flag made;
    cv::Vec3d colour;
  };
  std::vector<std::unique_ptr<LazyColour>> colours_;
  void MeasureAreas();
  void ChooseColourTriangles();
};

}  // namespace omokage
