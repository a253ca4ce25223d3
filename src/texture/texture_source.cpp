#include "texture/texture_source.h"

#include <cmath>
#include <opencv2/core.hpp>
#include <string>

#include "util/error.h"

namespace omokage {
namespace {

// Triangles smaller than this (pixels²) show no usable texture and no usable front side.
constexpr double kMinArea2 = 1e-6;

void CheckInputs(const std::vector<cv::Mat>& images, const std::vector<Eigen::MatrixX2d>& points,
                 const TriangleMesh& mesh) {
  if (images.size() != points.size() || images.empty()) {
    throw InputError("the texture needs one point set per photo and at least one photo");
  }
  const Eigen::Index count = points[0].rows();
  for (size_t v = 0; v < images.size(); ++v) {
    if (images[v].empty() || images[v].type() != CV_8UC3) {
      throw InputError("photo " + std::to_string(v) + " is empty or not 8-bit colour; "
                       "give a readable colour image");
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

}  // namespace

double SignedTriangleArea2(const Eigen::MatrixX2d& points, const Triangle& t) {
  const Eigen::Vector2d a = points.row(t[0]), b = points.row(t[1]), c = points.row(t[2]);
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

TextureSource::TextureSource(const std::vector<cv::Mat>& images,
                             const std::vector<Eigen::MatrixX2d>& points, TriangleMesh mesh)
    : mesh_(std::move(mesh)), points_(points) {
  CheckInputs(images, points, mesh_);
  point_count_ = static_cast<int>(points[0].rows());
  const size_t views = images.size(), triangles = mesh_.size();
  padded_.resize(views);
  visible_.assign(views, std::vector<char>(triangles, 0));
  area_.assign(views, std::vector<double>(triangles, 0.0));
  for (size_t v = 0; v < views; ++v) {
    cv::copyMakeBorder(images[v], padded_[v], 0, 1, 0, 2, cv::BORDER_REPLICATE);
    sizes_.push_back(images[v].size());
  }
  front_sign_.assign(triangles, 1);
  for (size_t t = 0; t < triangles; ++t) {
    // The front side is what most photos show; on a tie, the larger total area wins.
    int votes = 0;
    double total = 0;
    for (size_t v = 0; v < views; ++v) {
      const double a2 = SignedTriangleArea2(points_[v], mesh_[t]);
      area_[v][t] = std::abs(a2) / 2;
      total += a2;
      if (std::abs(a2) >= kMinArea2) votes += a2 > 0 ? 1 : -1;
    }
    front_sign_[t] = votes > 0 || (votes == 0 && total >= 0) ? 1 : -1;
    for (size_t v = 0; v < views; ++v) {
      const double a2 = SignedTriangleArea2(points_[v], mesh_[t]);
      visible_[v][t] = std::abs(a2) >= kMinArea2 && (a2 > 0) == (front_sign_[t] > 0);
    }
  }
}

}  // namespace omokage
