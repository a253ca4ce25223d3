// A small actor made for tests: random 3D points seen by exact orthographic projections
// (random rotations and translations), written to a fresh folder as a real manifest,
// .pts files and tiny PNGs. The stable points do not move with expression, so the
// manifest's `reference` is their exact 3D position in the frontal frame.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "../common/temp_dir.h"
#include "actor/pts_file.h"
#include "geometry/pose.h"
#include "util/file_io.h"
#include "util/image_file.h"

namespace omokage::testing {

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct ExactActorSpec {
  int points = 12;
  std::vector<std::string> expressions = {"neutral", "smiling"};
  int views_per_expression = 2;
  unsigned seed = 1;
  bool with_reference = true;  ///< write `reference` (else the engine estimates it)
  bool flat_stable = false;    ///< stable points coplanar in 3D (an input the method rejects)
};

class ExactActor {
 public:
  static constexpr int kStableCount = 5;

  ExactActor(const ExactActorSpec& spec, const std::filesystem::path& dir)
      : spec_(spec), dir_(dir) {
    std::filesystem::create_directories(dir_);
    std::mt19937 rng(spec.seed);
    std::uniform_real_distribution<double> xy(150, 350), z(-80, 80), bump(-15, 15);
    Eigen::MatrixX3d base(spec.points, 3);
    for (int i = 0; i < spec.points; ++i) base.row(i) << xy(rng), xy(rng), z(rng);
    if (spec.flat_stable) base.topRows(kStableCount).col(2).setZero();
    for (size_t e = 0; e < spec.expressions.size(); ++e) {
      Eigen::MatrixX3d shape = base;
      // Expressions move every point except the stable ones (0..kStableCount-1).
      for (int i = kStableCount; i < spec.points && e > 0; ++i) {
        shape.row(i) += Eigen::RowVector3d(bump(rng), bump(rng), bump(rng));
      }
      shapes_.push_back(shape);
    }
    Write(rng);
  }

  std::string manifest() const { return (dir_ / "actor.yaml").string(); }
  const std::filesystem::path& dir() const { return dir_; }

  /// The true points (#P by 2) of expression `e` at `pose` (contract's convention).
  Eigen::MatrixX2d Truth(const Pose& pose, int e) const { return TruthOf(shapes_[e], pose); }

  /// The truth for a mix of expressions (weights sum to 1): geometry mixes linearly.
  Eigen::MatrixX2d MixedTruth(const Pose& pose, const std::vector<double>& weights) const {
    Eigen::MatrixX3d shape = Eigen::MatrixX3d::Zero(spec_.points, 3);
    for (size_t e = 0; e < weights.size(); ++e) shape += weights[e] * shapes_[e];
    return TruthOf(shape, pose);
  }

  /// The manifest's text, for tests that change one line of it.
  std::string ManifestText() const { return ReadText(manifest()); }

 private:
  Eigen::MatrixX2d TruthOf(const Eigen::MatrixX3d& shape, const Pose& pose) const {
    const Eigen::RowVector3d c = shapes_[0].topRows(kStableCount).colwise().mean();
    const Eigen::Matrix3d r = CameraFromHead(pose);
    Eigen::MatrixX2d points(spec_.points, 2);
    for (int i = 0; i < spec_.points; ++i) {
      const Eigen::Vector3d p = r * (shape.row(i) - c).transpose() + c.transpose();
      points.row(i) << p.x(), p.y();
    }
    return points;
  }

  void Write(std::mt19937& rng) {
    std::uniform_real_distribution<double> angle(-25, 25), shift(-30, 30);
    std::string views;
    for (size_t e = 0; e < spec_.expressions.size(); ++e) {
      for (int k = 0; k < spec_.views_per_expression; ++k) {
        // Directions well apart: yaw alternates sides, plus random jitter.
        const Pose pose{(k % 2 ? 1 : -1) * (15 + std::abs(angle(rng))) + 3 * k, angle(rng),
                        angle(rng) / 3};
        Eigen::MatrixX2d points = TruthOf(shapes_[e], pose);
        points.col(0).array() += shift(rng);
        points.col(1).array() += shift(rng);
        std::string stem = spec_.expressions[e] + "-" + std::to_string(k);
        std::replace(stem.begin(), stem.end(), '/', '_');
        SavePts((dir_ / (stem + ".pts")).string(), points);
        WriteImageAtomically((dir_ / (stem + ".png")).string(),
                             cv::Mat(8, 8, CV_8UC3, cv::Scalar(40.0 * k, 90, 200)));
        views += "  - image: " + stem + ".png\n    points: " + stem +
                 ".pts\n    expression: " + spec_.expressions[e] + "\n";
      }
    }
    std::string mesh;
    for (int i = 0; i + 2 < spec_.points; ++i) {
      mesh += std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 2) + "\n";
    }
    WriteText((dir_ / "mesh.tri").string(), mesh);
    char buffer[128];
    std::string reference;
    for (int s = 0; s < kStableCount; ++s) {
      std::snprintf(buffer, sizeof buffer, "  %d: [%.17g, %.17g, %.17g]\n", s, shapes_[0](s, 0),
                    shapes_[0](s, 1), shapes_[0](s, 2));
      reference += buffer;
    }
    WriteText(manifest(),
              "format: omokage-actor/1\nname: exact\npoints: " + std::to_string(spec_.points) +
                  "\ntriangles: mesh.tri\nstable: [0, 1, 2, 3, 4]\n" +
                  (spec_.with_reference ? "reference:\n" + reference : "") + "views:\n" + views);
  }

  ExactActorSpec spec_;
  std::filesystem::path dir_;
  std::vector<Eigen::MatrixX3d> shapes_;  // per expression: #P by 3, frontal frame, pixels
};

}  // namespace omokage::testing
