#include "texture/texture_source.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <string>

#include "texture/colour_match.h"
#include "texture/front_side.h"
#include "texture/span_kernel.h"
#include "util/error.h"

namespace omokage {
namespace {

// Triangles smaller than this (pixels²) show no usable texture and no usable front side.
constexpr double kMinArea2 = 1e-6;
// The warp addresses texels with 32-bit integers (16.16 positions).
constexpr int kMaxPhotoSide = 16384;

void CheckInputs(const std::vector<cv::Mat>& images, const std::vector<Eigen::MatrixX2d>& points,
                 const TriangleMesh& mesh) {
  if (images.size() != points.size() || images.empty()) {
    throw InputError("the texture needs one point set per photo and at least one photo");
  }
  const Eigen::Index count = points[0].rows();
  for (size_t v = 0; v < images.size(); ++v) {
    if (images[v].empty() || images[v].type() != CV_8UC3) {
      throw InputError("photo " + std::to_string(v) +
                       " is empty or not 8-bit colour; "
                       "give a readable colour image");
    }
    if (images[v].cols > kMaxPhotoSide || images[v].rows > kMaxPhotoSide) {
      throw InputError("photo " + std::to_string(v) + " is " + std::to_string(images[v].cols) +
                       "x" + std::to_string(images[v].rows) + " pixels; give photos of at most " +
                       std::to_string(kMaxPhotoSide) + " pixels a side");
    }
    if (points[v].rows() != count || !points[v].allFinite()) {
      throw InputError("photo " + std::to_string(v) + " has " + std::to_string(points[v].rows()) +
                       " points or non-finite ones; every photo needs the same " +
                       std::to_string(count) + " finite points");
    }
  }
  for (size_t t = 0; t < mesh.size(); ++t) {
    for (int k : mesh[t]) {
      if (k < 0 || k >= count) {
        throw InputError("triangle " + std::to_string(t) + " uses point " + std::to_string(k) +
                         ", but points are numbered 0.." + std::to_string(count - 1));
      }
    }
  }
}

// Levels stop before a side would drop below this.
constexpr int kSmallestLevelSide = 8;

// Plain loops below: they run once per photo, and OpenCV's would first start its
// thread pool.

// The photo as padded texels, in one pass.
cv::Mat TexelsOf(const cv::Mat& image) {
  const int w = image.cols, h = image.rows;
  cv::Mat texels(h + span::kTexelPaddingBelow, w + span::kTexelPaddingRight, CV_8UC3);
  for (int y = 0; y < texels.rows; ++y) {
    const uint8_t* in = image.ptr<uint8_t>(std::min(y, h - 1));
    uint8_t* out = texels.ptr<uint8_t>(y);
    for (int x = 0; x < texels.cols; ++x) {
      const uint8_t* p = in + 3 * std::min(x, w - 1);
      out[3 * x] = p[0], out[3 * x + 1] = p[1], out[3 * x + 2] = p[2];
    }
  }
  return texels;
}

// The next level: each texel the rounded mean of a 2x2 block (an odd last row or column
// pairs with its replicated padding), padded again.
cv::Mat HalfOf(const cv::Mat& texels, cv::Size size, cv::Size half) {
  cv::Mat out(half.height + span::kTexelPaddingBelow, half.width + span::kTexelPaddingRight,
              CV_8UC3);
  for (int y = 0; y < out.rows; ++y) {
    const int y0 = std::min(2 * y, size.height - 1), y1 = std::min(2 * y + 1, size.height);
    const uint8_t* top = texels.ptr<uint8_t>(y0);
    const uint8_t* bottom = texels.ptr<uint8_t>(y1);
    uint8_t* row = out.ptr<uint8_t>(y);
    for (int x = 0; x < out.cols; ++x) {
      const int x0 = 3 * std::min(2 * x, size.width - 1), x1 = 3 * std::min(2 * x + 1, size.width);
      for (int c = 0; c < 3; ++c) {
        row[3 * x + c] = static_cast<uint8_t>(
            (top[x0 + c] + top[x1 + c] + bottom[x0 + c] + bottom[x1 + c] + 2) >> 2);
      }
    }
  }
  return out;
}

// Level 0's size, then each next level's, while its shorter side stays at least
// kSmallestLevelSide.
std::vector<cv::Size> LevelSizes(cv::Size photo) {
  std::vector<cv::Size> sizes = {photo};
  for (;;) {
    const cv::Size half((sizes.back().width + 1) / 2, (sizes.back().height + 1) / 2);
    if (std::min(half.width, half.height) < kSmallestLevelSide) return sizes;
    sizes.push_back(half);
  }
}

}  // namespace

TextureSource::TextureSource(const std::vector<cv::Mat>& images,
                             const std::vector<Eigen::MatrixX2d>& points, TriangleMesh mesh,
                             std::vector<int> groups)
    : mesh_(std::move(mesh)), points_(points), images_(images), groups_(std::move(groups)) {
  CheckInputs(images, points, mesh_);
  if (groups_.empty()) groups_.assign(images.size(), 0);
  if (groups_.size() != images.size() ||
      std::any_of(groups_.begin(), groups_.end(), [](int g) { return g < 0; })) {
    throw InputError("the texture needs one group (0 or more) per photo");
  }
  group_count_ = *std::max_element(groups_.begin(), groups_.end()) + 1;
  point_count_ = static_cast<int>(points[0].rows());
  const size_t views = images.size(), triangles = mesh_.size();
  visible_.assign(views, std::vector<char>(triangles, 0));
  area_.assign(views, std::vector<double>(triangles, 0.0));
  level_sizes_.resize(views);
  for (size_t v = 0; v < views; ++v) {
    level_sizes_[v] = LevelSizes(images[v].size());
    levels_.push_back(std::make_unique<LazyLevels>());
  }
  std::vector<std::vector<double>> signed_area2(views, std::vector<double>(triangles));
  for (size_t v = 0; v < views; ++v) {
    for (size_t t = 0; t < triangles; ++t) {
      signed_area2[v][t] = SignedTriangleArea2(points_[v], mesh_[t]);
      area_[v][t] = std::abs(signed_area2[v][t]) / 2;
    }
  }
  front_sign_ = FrontSigns(mesh_, signed_area2, kMinArea2);
  for (size_t v = 0; v < views; ++v) {
    for (size_t t = 0; t < triangles; ++t) {
      const double a2 = signed_area2[v][t];
      visible_[v][t] = std::abs(a2) >= kMinArea2 && (a2 > 0) == (front_sign_[t] > 0);
    }
  }
  MeasureAreas();
  ChooseColourTriangles();
  for (size_t v = 0; v < views; ++v) colours_.push_back(std::make_unique<LazyColour>());
}

void TextureSource::MeasureAreas() {
  const int views = view_count(), triangles = static_cast<int>(mesh_.size());
  normalised_area_.assign(views, std::vector<double>(triangles, 0.0));
  foreshortening_.assign(views, std::vector<double>(triangles, 0.0));
  for (int v = 0; v < views; ++v) {
    double scale2 = 0;
    for (int t = 0; t < triangles; ++t) scale2 += Visible(v, t) ? area_[v][t] : 0.0;
    if (!(scale2 > 0)) continue;  // sees nothing: every triangle stays at 0
    for (int t = 0; t < triangles; ++t) {
      normalised_area_[v][t] = Visible(v, t) ? area_[v][t] / scale2 : 0.0;
    }
  }
  std::vector<double> largest(group_count_);
  for (int t = 0; t < triangles; ++t) {
    std::fill(largest.begin(), largest.end(), 0.0);
    for (int v = 0; v < views; ++v) {
      largest[groups_[v]] = std::max(largest[groups_[v]], normalised_area_[v][t]);
    }
    for (int v = 0; v < views; ++v) {
      if (normalised_area_[v][t] > 0) {
        foreshortening_[v][t] = normalised_area_[v][t] / largest[groups_[v]];
      }
    }
  }
}

void TextureSource::ChooseColourTriangles() {
  // Seen by every photo at least this squarely against the photo that shows it largest:
  // the same surface in all of them, and not a sliver of a closed mouth.
  constexpr double kSquarelySeen = 0.5;
  const int views = view_count(), triangles = static_cast<int>(mesh_.size());
  colour_weight_.assign(triangles, 0.0);
  for (int t = 0; t < triangles; ++t) {
    double largest = 0, smallest = INFINITY, total = 0;
    for (int v = 0; v < views; ++v) {
      largest = std::max(largest, normalised_area_[v][t]);
      smallest = std::min(smallest, normalised_area_[v][t]);
      total += normalised_area_[v][t];
    }
    if (largest > 0 && smallest >= kSquarelySeen * largest) {
      colour_weight_[t] = total / views;
      colour_triangles_.push_back(t);
    }
  }
}

const cv::Vec3d& TextureSource::FaceColour(int view) const {
  LazyColour& lazy = *colours_[view];
  std::call_once(lazy.made, [&] {
    lazy.colour = has_face_colours() ? MeanColourOver(images_[view], points_[view], mesh_,
                                                      colour_triangles_, colour_weight_)
                                     : cv::Vec3d(0, 0, 0);
  });
  return lazy.colour;
}

const std::vector<cv::Mat>& TextureSource::LevelsOf(int view) const {
  LazyLevels& lazy = *levels_[view];
  std::call_once(lazy.made, [&] {
    const std::vector<cv::Size>& sizes = level_sizes_[view];
    lazy.texels.push_back(TexelsOf(images_[view]));
    for (size_t k = 1; k < sizes.size(); ++k) {
      lazy.texels.push_back(HalfOf(lazy.texels.back(), sizes[k - 1], sizes[k]));
    }
  });
  return lazy.texels;
}

}  // namespace omokage
