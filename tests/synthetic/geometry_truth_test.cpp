// The geometry engine (method §2) against the synthetic actor's true points, at the
// paper's Fig. 3 grid of directions, with the 2-view-per-expression built-in actor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "actor/actor.h"
#include "geometry/face_geometry.h"
#include "synthetic/synthetic_actor.h"

namespace omokage {
namespace {

// The true points: the 3D feature points projected as docs/contract.md ("Angles") says
// (RenderTrueView gives the same points; synthetic_actor_test checks that).
Eigen::MatrixX2d TruePoints(const Pose& pose, const ExpressionMix& mix) {
  const Eigen::MatrixX3d q = SyntheticFeaturePoints3d(mix, 512);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int k : BuiltinSyntheticActor().stable) c += q.row(k).transpose();
  c /= static_cast<double>(BuiltinSyntheticActor().stable.size());
  const Eigen::Matrix3d r = CameraFromHead(pose);
  Eigen::MatrixX2d out(q.rows(), 2);
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    out.row(i) = (r * (q.row(i).transpose() - c) + c).head<2>().transpose();
  }
  return out;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

TEST(GeometryTruth, EngineMatchesTruePointsOnThePaperGrid) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceGeometry geometry(GeometryInputOf(actor));
  ASSERT_EQ(geometry.expression_count(), static_cast<int>(SyntheticExpressionNames().size()));
  std::printf("geometry engine error vs truth, px (max / median over %d points)\n",
              geometry.point_count());
  std::printf("%-10s %-6s %-19s %-19s %-19s\n", "expression", "pitch", "yaw -30", "yaw 0",
              "yaw 30");
  double worst = 0;
  for (const std::string name :
       {"neutral", "smiling", "angry", "surprised", "mouth_a", "sad", "afraid", "disgusted"}) {
    const int e = actor.ExpressionIndex(name);
    ASSERT_GE(e, 0) << name;
    Eigen::VectorXd weights = Eigen::VectorXd::Zero(geometry.expression_count());
    weights[e] = 1;
    for (double pitch : {-20.0, 0.0, 20.0}) {
      std::printf("%-10s %-6.0f", name.c_str(), pitch);
      for (double yaw : {-30.0, 0.0, 30.0}) {
        const Pose pose{yaw, pitch, 0};
        const Eigen::MatrixX2d got = geometry.Synthesize(geometry.TargetFromPose(pose), weights);
        const Eigen::VectorXd error = (got - TruePoints(pose, {{name, 1}})).rowwise().norm();
        std::vector<double> v(error.data(), error.data() + error.size());
        std::printf(" %8.2e/%8.2e ", error.maxCoeff(), Median(v));
        worst = std::max(worst, error.maxCoeff());
      }
      std::printf("\n");
    }
  }
  // The points are exact projections and the stable points truly stable, so the linear
  // combination of views is exact up to rounding.
  EXPECT_LT(worst, 1e-6);
}

TEST(GeometryTruth, ExpressionMixIsExactToo) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceGeometry geometry(GeometryInputOf(actor));
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(geometry.expression_count());
  weights[actor.ExpressionIndex("smiling")] = 0.5;
  weights[actor.ExpressionIndex("neutral")] = 0.5;
  const Pose pose{12, -7, 3};
  const Eigen::MatrixX2d got = geometry.Synthesize(geometry.TargetFromPose(pose), weights);
  const Eigen::MatrixX2d truth = TruePoints(pose, {{"smiling", 0.5}, {"neutral", 0.5}});
  EXPECT_LT((got - truth).rowwise().norm().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace omokage
