// The engine's `shown` flags (FaceEngine::PointsShown, the frame data's `shown`) against
// the synthetic actor's true visibility (TrueVisiblePoints: its 3D surface's z-buffer)
// over a grid of poses and expressions: the far cheek, eye and ear that a turned head
// hides behind its nose and cheek are hidden in both. Prints the agreement per yaw, over
// the face's own points and over all, and the same for the flags without the depth
// test (a point shown wherever it is on a camera-facing triangle); asserts floors a
// little under what this code measures (docs/frame-data.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "engine/face_engine.h"
#include "synthetic/head_model.h"
#include "synthetic/synthetic_actor.h"

namespace omokage {
namespace {

// Measured on this grid: all points 96.8 % (91.6 % without the depth test), the face's
// own 97.9 % (96.1 %). What still disagrees: points at the silhouette (the head's sides,
// the neck and shoulders, the jaw line turning away), where the 2D mesh's triangles turn
// over a few degrees from where the true surface does, and the far eye's inner corner,
// whose rough depth (from two photos) lies too deep behind the lids.
constexpr double kAllFloor = 0.965;
constexpr double kFaceFloor = 0.975;
constexpr double kGainFloor = 0.04;  // over the flags without the depth test, all points

FaceRequest RequestAt(const Actor& actor, const FaceEngine& engine, const Pose& pose,
                      const ExpressionMix& mix) {
  FaceRequest r;
  r.target = engine.geometry().TargetFromPose(pose);
  r.expression_weights = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(actor.expressions.size()));
  for (const auto& [name, w] : mix) r.expression_weights[actor.ExpressionIndex(name)] = w;
  return r;
}

struct Tally {
  int agree = 0, agree_without_depth = 0, total = 0, truly_hidden = 0, hidden_both = 0;
  double Share() const { return static_cast<double>(agree) / total; }
  double ShareWithoutDepth() const { return static_cast<double>(agree_without_depth) / total; }
};

TEST(PointVisibility, ShownFlagsAgreeWithTheTrueZBuffer) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  const int size = actor.views.at(0).image.cols;
  const std::vector<ExpressionMix> mixes = {
      {{"neutral", 1}}, {{"smiling", 1}}, {{"mouth_a", 1}}, {{"surprised", 0.5}, {"neutral", 0.5}}};
  std::vector<bool> on_mesh(static_cast<size_t>(actor.point_count), false);
  for (const Triangle& t : actor.triangles) {
    for (int i : t) on_mesh[static_cast<size_t>(i)] = true;
  }
  std::map<double, Tally> by_yaw;
  Tally all, face;
  for (double yaw = -40; yaw <= 40; yaw += 10) {
    for (double pitch : {-25.0, -12.0, 0.0, 12.0, 25.0}) {
      for (const ExpressionMix& mix : mixes) {
        const Pose pose{yaw, pitch, 0};
        const FaceRequest request = RequestAt(actor, engine, pose, mix);
        const Eigen::MatrixX2d points = engine.Points(request);
        const std::vector<bool> shown = engine.PointsShown(request, points);
        // Without the depth test: inside the frame, and on a drawn triangle or on none.
        std::vector<bool> drawn = engine.PointsDrawn(points);
        for (size_t i = 0; i < drawn.size(); ++i) {
          const Eigen::Index k = static_cast<Eigen::Index>(i);
          const bool inside =
              points(k, 0) >= 0 && points(k, 1) >= 0 && points(k, 0) < size && points(k, 1) < size;
          drawn[i] = inside && (drawn[i] || !on_mesh[i]);
        }
        const std::vector<bool> truth = TrueVisiblePoints(pose, mix, size);
        ASSERT_EQ(shown.size(), truth.size());
        for (size_t i = 0; i < truth.size(); ++i) {
          for (Tally* t : {&by_yaw[yaw], &all,
                           static_cast<int>(i) < synthetic::kFacePoints ? &face : nullptr}) {
            if (t == nullptr) continue;
            t->total += 1;
            t->agree += shown[i] == truth[i];
            t->agree_without_depth += drawn[i] == truth[i];
            t->truly_hidden += !truth[i];
            t->hidden_both += !truth[i] && !shown[i];
          }
        }
      }
    }
  }
  std::printf("%6s %10s %14s %14s %14s\n", "yaw", "agreement", "without depth", "truly hidden",
              "hidden in both");
  for (const auto& [yaw, t] : by_yaw) {
    std::printf("%6.0f %9.2f%% %13.2f%% %14d %14d\n", yaw, 100 * t.Share(),
                100 * t.ShareWithoutDepth(), t.truly_hidden, t.hidden_both);
  }
  std::printf(
      "all %d points: %.2f%% agree (%.2f%% without the depth test); the face's own: %.2f%% "
      "(%.2f%%); %d truly hidden, %d of them hidden in both\n",
      all.total, 100 * all.Share(), 100 * all.ShareWithoutDepth(), 100 * face.Share(),
      100 * face.ShareWithoutDepth(), all.truly_hidden, all.hidden_both);
  EXPECT_GE(all.Share(), kAllFloor);
  EXPECT_GE(face.Share(), kFaceFloor);
  EXPECT_GE(all.Share() - all.ShareWithoutDepth(), kGainFloor);
  // Something is hidden on this grid, and most of it is found hidden: agreement alone
  // would pass with every point shown if hidden points were rare.
  EXPECT_GT(all.truly_hidden, all.total / 5);
  EXPECT_GE(all.hidden_both, 0.9 * all.truly_hidden);
}

}  // namespace
}  // namespace omokage
