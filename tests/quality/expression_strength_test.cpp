// The synthetic actor's six basic emotions read: at full weight each moves its
// characteristic feature points clearly from neutral (docs/method.md, "The synthetic
// actor's expressions"), and the engine synthesizes each at a novel pose about as well
// as the other expressions, against its true view.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "engine/face_engine.h"
#include "synthetic/head_model.h"
#include "synthetic/truth_comparison.h"

namespace omokage {
namespace {

// At least this share of the eye distance (between the outer eye corners).
constexpr double kClearMove = 0.06;

int PointIndex(const std::string& name, int nth = 0) {
  const auto& features = synthetic::Head().features;
  for (size_t i = 0; i < features.size(); ++i) {
    if (features[i].name == name && nth-- == 0) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no feature point " << name;
  return 0;
}

// The head-frame points (pixels, y down) of one expression at full weight.
Eigen::MatrixX3d PointsOf(const std::string& expression) {
  return SyntheticFeaturePoints3d({{expression, 1.0}});
}

double EyeDistance() {
  const Eigen::MatrixX3d p = PointsOf("neutral");
  return (p.row(PointIndex("right_eye_outer")) - p.row(PointIndex("left_eye_outer"))).norm();
}

// How far the named points move on average from neutral along `direction` (x right,
// y down), as a share of the eye distance; for sided names, x is mirrored on the left.
double MoveAlong(const std::string& expression, const std::vector<std::string>& names,
                 const Eigen::Vector2d& direction) {
  const Eigen::MatrixX3d neutral = PointsOf("neutral"), moved = PointsOf(expression);
  double total = 0;
  for (const std::string& name : names) {
    const int i = PointIndex(name);
    Eigen::Vector2d d = (moved.row(i) - neutral.row(i)).head<2>().transpose();
    if (name.rfind("left_", 0) == 0) d.x() = -d.x();
    total += d.dot(direction);
  }
  return total / static_cast<double>(names.size()) / EyeDistance();
}

// The lips' inner opening at the middle, as a share of the eye distance.
double MouthOpening(const std::string& expression) {
  const Eigen::MatrixX3d p = PointsOf(expression);
  return (p(PointIndex("lower_lip_inner", 1), 1) - p(PointIndex("upper_lip_inner", 1), 1)) /
         EyeDistance();
}

// How far the middle of the upper lip's border rises from neutral, as a share of the eye
// distance.
double UpperLipRise(const std::string& expression) {
  const int middle = PointIndex("upper_lip_outer", 2);
  return (PointsOf("neutral")(middle, 1) - PointsOf(expression)(middle, 1)) / EyeDistance();
}

const std::vector<std::string> kCorners = {"left_mouth_corner", "right_mouth_corner"};
// The brows' inner ends (the first brow point of each side is at |x| = 0.12).
const std::vector<std::string> kInnerBrows = {"left_brow", "right_brow"};

TEST(ExpressionStrength, EachBasicEmotionMovesItsFeaturesClearly) {
  const Eigen::Vector2d up(0, -1), down(0, 1), outward(1, 0);
  struct Check {
    std::string expression, what;
    double move;
  };
  const std::vector<Check> checks = {
      {"smiling", "lip corners up", MoveAlong("smiling", kCorners, up)},
      {"sad", "inner brows up", MoveAlong("sad", kInnerBrows, up)},
      {"angry", "inner brows down", MoveAlong("angry", kInnerBrows, down)},
      {"surprised", "mouth opening", MouthOpening("surprised") - MouthOpening("neutral")},
      {"disgusted", "upper lip up", UpperLipRise("disgusted")},
      {"afraid", "lip corners outward", MoveAlong("afraid", kCorners, outward)},
  };
  for (const Check& c : checks) {
    std::printf("%-10s %-20s %5.1f %% of the eye distance\n", c.expression.c_str(), c.what.c_str(),
                100 * c.move);
    EXPECT_GE(c.move, kClearMove) << c.expression << ": " << c.what;
  }
  // The smile also pulls the corners back into the face and raises the cheeks.
  const Eigen::MatrixX3d neutral = PointsOf("neutral"), smile = PointsOf("smiling");
  EXPECT_GT(smile(PointIndex("right_mouth_corner"), 2),
            neutral(PointIndex("right_mouth_corner"), 2));
  EXPECT_LT(smile(PointIndex("right_cheekbone"), 1), neutral(PointIndex("right_cheekbone"), 1));
}

TEST(ExpressionStrength, StablePointsStayPutInEveryEmotion) {
  const Eigen::MatrixX3d neutral = PointsOf("neutral");
  for (const char* e : {"smiling", "sad", "angry", "surprised", "afraid", "disgusted"}) {
    const Eigen::MatrixX3d moved = PointsOf(e);
    for (int s : synthetic::Head().stable) {
      EXPECT_LT((moved.row(s) - neutral.row(s)).norm(), 1e-9) << e << " moves a stable point";
    }
  }
}

// The worst face PSNR of the existing expressions at this pose, less a little (the
// printed table gives the numbers).
constexpr double kEmotionPsnrFloor = 30.0;

TEST(ExpressionStrength, EachBasicEmotionSynthesizesLikeItsTrueView) {
  const Actor& actor = BuiltinSyntheticActor();
  const FaceEngine engine(actor);
  const Pose pose{10, 5, 0};
  std::printf("%-10s %8s %7s  (yaw 10, pitch 5)\n", "expression", "PSNR dB", "SSIM");
  for (const char* e : {"neutral", "smiling", "angry", "surprised", "sad", "afraid", "disgusted"}) {
    const TruthComparison s = CompareWithTruth(actor, engine, pose, {{e, 1.0}});
    std::printf("%-10s %8.2f %7.4f\n", e, s.psnr, s.ssim);
    EXPECT_GE(s.psnr, kEmotionPsnrFloor) << e;
  }
}

}  // namespace
}  // namespace omokage
