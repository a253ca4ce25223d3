// Random exact scenes for the geometry tests: a face-like 3D point set per expression
// (deformations zero on the stable points), views under unknown rotations and
// translations, exact orthographic projection.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "geometry/face_geometry.h"
#include "geometry/pose.h"

namespace omokage::testing {

struct SceneSpec {
  unsigned seed = 1;
  int points = 80;
  int stable = 6;
  int expressions = 1;
  int views_per_expression = 2;
  bool with_reference = true;
  double max_angle = 40.0;  ///< degrees, for yaw, pitch and roll of every view
};

struct Scene {
  GeometryInput input;
  std::vector<Eigen::MatrixX3d> shapes;    ///< per expression: #P by 3, pixels, frontal frame
  std::vector<Eigen::Matrix3d> rotations;  ///< per view: true cameraFromHead
  std::vector<Eigen::RowVector2d> shifts;  ///< per view: true image translation
  Eigen::RowVector3d centroid;             ///< of the stable points
};

/// A random angle triple within +-max degrees.
inline Pose RandomPose(std::mt19937& rng, double max) {
  std::uniform_real_distribution<double> angle(-max, max);
  return Pose{angle(rng), angle(rng), angle(rng)};
}

/// Expression `e`'s points seen with rotation R about the centroid, then shifted:
/// (R (X - c) + c).xy + shift; #P by 2.
inline Eigen::MatrixX2d TrueView(const Scene& scene, int e, const Eigen::Matrix3d& r,
                                 const Eigen::RowVector2d& shift) {
  const Eigen::MatrixX3d moved =
      ((scene.shapes[e].rowwise() - scene.centroid) * r.transpose()).rowwise() + scene.centroid;
  return moved.leftCols<2>().rowwise() + shift;
}

/// Depth (Z) of expression e's points under R about the centroid; #P.
inline Eigen::VectorXd TrueDepth(const Scene& scene, int e, const Eigen::Matrix3d& r) {
  const Eigen::MatrixX3d moved =
      ((scene.shapes[e].rowwise() - scene.centroid) * r.transpose()).rowwise() + scene.centroid;
  return moved.col(2);
}

/// Points on a face-like cap: a disc in X, Y bulging toward the camera (Z < 0 inside).
inline Eigen::MatrixX3d FaceCap(std::mt19937& rng, int points) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::MatrixX3d shape(points, 3);
  for (int i = 0; i < points; ++i) {
    double u, v;
    do {
      u = unit(rng);
      v = unit(rng);
    } while (u * u + v * v > 1.0);
    const double bulge = std::sqrt(1.0 - u * u - v * v);
    shape.row(i) << 200.0 + 100.0 * u, 220.0 + 120.0 * v, -60.0 * bulge + 5.0 * unit(rng);
  }
  return shape;
}

inline Scene MakeScene(const SceneSpec& spec) {
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Scene scene;
  const Eigen::MatrixX3d base = FaceCap(rng, spec.points);
  for (int s = 0; s < spec.stable; ++s) scene.input.stable.push_back(s * 7 % spec.points);
  Eigen::VectorXi stable = Eigen::Map<Eigen::VectorXi>(scene.input.stable.data(), spec.stable);
  for (int e = 0; e < spec.expressions; ++e) {
    scene.input.expressions.push_back("expression" + std::to_string(e));
    Eigen::MatrixX3d shape = base;
    if (e > 0) {
      for (int i = 0; i < spec.points; ++i) {
        shape.row(i) += Eigen::RowVector3d(unit(rng), unit(rng), unit(rng)) * 8.0;
      }
      shape(stable, Eigen::all) = base(stable, Eigen::all);  // stable points do not move
    }
    scene.shapes.push_back(shape);
  }
  scene.centroid = base(stable, Eigen::all).colwise().mean();
  for (int e = 0; e < spec.expressions; ++e) {
    for (int k = 0; k < spec.views_per_expression; ++k) {
      const Eigen::Matrix3d r = CameraFromHead(RandomPose(rng, spec.max_angle));
      const Eigen::RowVector2d shift(30.0 * unit(rng), 30.0 * unit(rng));
      scene.rotations.push_back(r);
      scene.shifts.push_back(shift);
      scene.input.views.push_back(TrueView(scene, e, r, shift));
      scene.input.view_expression.push_back(e);
    }
  }
  if (spec.with_reference) scene.input.reference = base(stable, Eigen::all);
  return scene;
}

/// Median and maximum of a list of errors.
struct ErrorStats {
  std::vector<double> errors;
  void Add(double e) { errors.push_back(e); }
  double Max() const {
    return errors.empty() ? 0.0 : *std::max_element(errors.begin(), errors.end());
  }
  double Median() const {
    if (errors.empty()) return 0.0;
    std::vector<double> sorted = errors;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    return sorted[sorted.size() / 2];
  }
};

/// Largest distance between corresponding rows, pixels.
inline double MaxRowDistance(const Eigen::MatrixX2d& a, const Eigen::MatrixX2d& b) {
  return (a - b).rowwise().norm().maxCoeff();
}

}  // namespace omokage::testing
