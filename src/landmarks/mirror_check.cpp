#include "landmarks/mirror_check.h"

#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "landmarks/head_outline.h"
#include "landmarks/shape_mesh.h"
#include "texture/texture_source.h"
#include "texture/warp.h"

namespace omokage {
namespace {

constexpr int kCanvas = 128;          // the common face is drawn this many pixels wide
constexpr double kBlurSigma = 4.0;    // pixels on the canvas: keeps the broad shading only
constexpr double kMinOverlap = 0.25;  // of the canvas: less cannot be compared

// The mean shape made exactly symmetric about the canvas's vertical centre line.
Eigen::MatrixX2d SymmetricShape(const std::vector<Eigen::MatrixX2d>& points) {
  Eigen::MatrixX2d mean = MeanShape(points);
  const Eigen::RowVector2d lo = mean.colwise().minCoeff(), hi = mean.colwise().maxCoeff();
  const double scale = 0.85 * kCanvas / (hi - lo).maxCoeff();
  mean = ((mean.rowwise() - 0.5 * (lo + hi)) * scale).rowwise() +
         Eigen::RowVector2d::Constant(0.5 * (kCanvas - 1));
  const std::vector<int>& partner = ExtendedMirrorPartner();
  Eigen::MatrixX2d symmetric(mean.rows(), 2);
  for (Eigen::Index r = 0; r < mean.rows(); ++r) {
    const Eigen::RowVector2d m = mean.row(partner[r]);
    symmetric(r, 0) = 0.5 * (mean(r, 0) + (kCanvas - 1) - m[0]);
    symmetric(r, 1) = 0.5 * (mean(r, 1) + m[1]);
  }
  return symmetric;
}

struct Face {
  cv::Mat grey;  // CV_32F, blurred
  cv::Mat mask;  // CV_8U, 255 where the photo shows that part of the face
};

Face WarpedFace(const TextureSource& source, const Eigen::MatrixX2d& shape, int view) {
  WarpRequest request;
  request.points = shape;
  request.weights = Eigen::VectorXd::Unit(source.view_count(), view);
  request.canvas = cv::Size(kCanvas, kCanvas);
  const FaceLayer layer = WarpFace(source, request);
  cv::Mat colour(request.canvas, layer.colour.type(), cv::Scalar::all(0));
  Face face{cv::Mat(), cv::Mat(request.canvas, CV_8U, cv::Scalar(0))};
  layer.colour.copyTo(colour(layer.roi), layer.coverage);
  // Only what this photo shows itself (the warp fills its hidden triangles from others).
  const TriangleMesh& mesh = source.mesh();
  for (size_t t = 0; t < mesh.size(); ++t) {
    if (!source.Visible(view, static_cast<int>(t))) continue;
    cv::Point corners[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Index r = mesh[t][k];
      corners[k] = cv::Point(static_cast<int>(std::lround(shape(r, 0) * 16)),
                             static_cast<int>(std::lround(shape(r, 1) * 16)));
    }
    cv::fillConvexPoly(face.mask, corners, 3, cv::Scalar(255), cv::LINE_8, 4);
  }
  cv::Mat coverage(request.canvas, CV_8U, cv::Scalar(0));
  layer.coverage.copyTo(coverage(layer.roi));
  cv::bitwise_and(face.mask, coverage, face.mask);
  cv::cvtColor(colour, face.grey,
               colour.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  face.grey.convertTo(face.grey, CV_32F);
  // Blur inside the mask only (normalised), so the background does not bleed in.
  cv::Mat weight;
  face.mask.convertTo(weight, CV_32F, 1.0 / 255);
  cv::GaussianBlur(face.grey.mul(weight), face.grey, cv::Size(), kBlurSigma);
  cv::GaussianBlur(weight, weight, cv::Size(), kBlurSigma);
  face.grey /= cv::max(weight, 1e-3);
  cv::erode(face.mask, face.mask, cv::Mat(), cv::Point(-1, -1), 2);  // drop the blurred rim
  return face;
}

Face Flipped(const Face& face) {
  Face out;
  cv::flip(face.grey, out.grey, 1);
  cv::flip(face.mask, out.mask, 1);
  return out;
}

// Zero-mean normalised correlation of a and b where both masks are set; NaN when they
// overlap too little.
double Correlation(const Face& a, const Face& b) {
  cv::Mat both;
  cv::bitwise_and(a.mask, b.mask, both);
  const int n = cv::countNonZero(both);
  if (n < kMinOverlap * kCanvas * kCanvas) return std::nan("");
  cv::Scalar mean_a, std_a, mean_b, std_b;
  cv::meanStdDev(a.grey, mean_a, std_a, both);
  cv::meanStdDev(b.grey, mean_b, std_b, both);
  if (std_a[0] < 1e-6 || std_b[0] < 1e-6) return std::nan("");
  cv::Mat product = (a.grey - mean_a[0]).mul(b.grey - mean_b[0]);
  return cv::mean(product, both)[0] / (std_a[0] * std_b[0]);
}

}  // namespace

const std::vector<int>& ExtendedMirrorPartner() {
  static const std::vector<int> partner = [] {
    std::vector<int> p(kExtendedPointCount);
    std::iota(p.begin(), p.end(), 0);
    auto pair = [&](int a, int b) { p[a] = b, p[b] = a; };
    for (int k = 0; k < 8; ++k) pair(k, 16 - k);       // jaw
    for (int k = 0; k < 5; ++k) pair(17 + k, 26 - k);  // brows
    for (int k = 0; k < 2; ++k) pair(31 + k, 35 - k);  // nostrils
    for (int k = 0; k < 4; ++k) pair(36 + k, 45 - k);  // eyes, upper lids
    pair(40, 47), pair(41, 46);                        // lower lids
    for (int k = 0; k < 3; ++k) pair(48 + k, 54 - k);  // outer lips, upper
    pair(55, 59), pair(56, 58);                        // outer lips, lower
    pair(60, 64), pair(61, 63), pair(65, 67);          // inner lips
    for (int k = 0; k < kForeheadPointCount / 2; ++k)
      pair(68 + k, 68 + kForeheadPointCount - 1 - k);
    return p;
  }();
  return partner;
}

Eigen::MatrixXd MirrorEvidence(const std::vector<cv::Mat>& images,
                               const std::vector<Eigen::MatrixX2d>& points) {
  const Eigen::MatrixX2d shape = SymmetricShape(points);
  const TextureSource source(images, points, DelaunayMesh(shape));
  std::vector<Face> faces, flipped;
  for (int v = 0; v < source.view_count(); ++v) {
    faces.push_back(WarpedFace(source, shape, v));
    flipped.push_back(Flipped(faces.back()));
  }
  const auto n = static_cast<Eigen::Index>(faces.size());
  Eigen::MatrixXd evidence = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (i == j) continue;
      const double gain = Correlation(flipped[i], faces[j]) - Correlation(faces[i], faces[j]);
      evidence(i, j) = std::isnan(gain) ? 0 : gain;
    }
  }
  return evidence;
}

}  // namespace omokage
