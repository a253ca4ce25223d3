// The photos and their points agree: each point lies on the rendered feature it names.
// Checked against the renderer's own per-sample buffers (visible part, skin parameters).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "synthetic/head_model.h"
#include "synthetic/head_render.h"
#include "synthetic/head_shape.h"

namespace omokage::synthetic {
namespace {

constexpr int kSize = 512;
constexpr int kSs = 3;

Eigen::VectorXd Weights(int expression) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ExpressionNames().size()));
  w[expression] = 1;
  return w;
}

Eigen::Vector2d SampleToPixel(int i, int j) {
  return {(i + 0.5) / kSs - 0.5, (j + 0.5) / kSs - 0.5};
}

Eigen::Vector2f ParamOf(const FeaturePoint& f) {
  const MeshPart& skin = Head().parts[0];
  const std::array<int, 3>& t = skin.triangles[f.triangle];
  return static_cast<float>(f.bary[0]) * skin.uv[t[0]] +
         static_cast<float>(f.bary[1]) * skin.uv[t[1]] +
         static_cast<float>(f.bary[2]) * skin.uv[t[2]];
}

// Of the skin samples within `radius` pixels of `p`, the one showing the surface point
// nearest (in parameters) to `param`: where the render shows `param` (refined between
// samples with the local parameter gradient) and the parameter distance of that sample.
std::pair<Eigen::Vector2d, double> NearestSurfaceSample(const HeadRender& r,
                                                        const Eigen::Vector2d& p,
                                                        const Eigen::Vector2f& param,
                                                        double radius) {
  std::pair<Eigen::Vector2d, double> best{p, 1e9};
  int bi = -1, bj = -1;
  const int i0 = static_cast<int>(std::floor((p.x() - radius + 0.5) * kSs));
  const int j0 = static_cast<int>(std::floor((p.y() - radius + 0.5) * kSs));
  for (int j = std::max(0, j0); j <= std::min(r.param.rows - 1, j0 + int(2 * radius * kSs) + 1);
       ++j) {
    for (int i = std::max(0, i0); i <= std::min(r.param.cols - 1, i0 + int(2 * radius * kSs) + 1);
         ++i) {
      const cv::Vec2f st = r.param.at<cv::Vec2f>(j, i);
      if (st[0] < 0) continue;
      const double d = std::hypot(st[0] - param.x(), st[1] - param.y());
      if (d < best.second) {
        best = {SampleToPixel(i, j), d};
        bi = i, bj = j;
      }
    }
  }
  if (bi < 0) return best;
  // Parameters per pixel from the neighbouring samples (skin on the same side).
  auto st = [&](int i, int j) {
    const cv::Vec2f v = r.param.at<cv::Vec2f>(std::clamp(j, 0, r.param.rows - 1),
                                              std::clamp(i, 0, r.param.cols - 1));
    return Eigen::Vector2d(v[0], v[1]);
  };
  const Eigen::Vector2d c = st(bi, bj);
  Eigen::Matrix2d jac;
  const int di = st(bi + 1, bj).x() >= 0 ? 1 : -1, dj = st(bi, bj + 1).x() >= 0 ? 1 : -1;
  jac.col(0) = (st(bi + di, bj) - c) * di * kSs;
  jac.col(1) = (st(bi, bj + dj) - c) * dj * kSs;
  if (std::abs(jac.determinant()) > 1e-14) {
    const Eigen::Vector2d step = jac.inverse() * (param.cast<double>() - c);
    if (step.norm() < 1.0) best.first += step;
  }
  return best;
}

int FeatureIndex(const std::string& name, int nth = 0) {
  for (size_t i = 0; i < Head().features.size(); ++i) {
    if (Head().features[i].name == name && nth-- == 0) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no feature " << name;
  return 0;
}

struct Case {
  Pose pose;
  int expression;
};

// Readable, deterministic test names (the default prints the struct's raw bytes).
void PrintTo(const Case& c, std::ostream* os) {
  *os << "yaw " << c.pose.yaw << " pitch " << c.pose.pitch << " expression " << c.expression;
}

class FeatureTruth : public ::testing::TestWithParam<Case> {};

// Every visible point is where the renderer draws the surface point it stands for.
TEST_P(FeatureTruth, VisiblePointsSitOnTheirSurfacePoints) {
  const Case c = GetParam();
  const HeadRender r = RenderHead(c.pose, Weights(c.expression), {kSize, kSs, true});
  int visible = 0;
  double worst = 0;
  for (size_t i = 0; i < Head().features.size(); ++i) {
    // Inner lip points sit on a fold when the lips are closed; MouthPointsBoundTheOpenMouth
    // checks them on the open mouth.
    if (Head().features[i].name.find("lip_inner") != std::string::npos) continue;
    if (Head().features[i].part != 0) continue;  // EyeballPointsSitOnTheBalls
    const Eigen::Vector2d p = r.points.row(static_cast<Eigen::Index>(i)).transpose();
    const auto [at, param_distance] = NearestSurfaceSample(r, p, ParamOf(Head().features[i]), 1.5);
    if (param_distance > 0.004) continue;  // hidden in this view
    ++visible;
    worst = std::max(worst, (at - p).norm());
    // Points on the rim of an eye hole can sit on an occluding fold of the lid at steep
    // views, and the points round the rest of the head near the silhouette, where the
    // surface turns away: the sub-sample estimate is coarser there.
    const bool rim = Head().features[i].name.find("eye_") != std::string::npos;
    const bool beyond_face = i >= static_cast<size_t>(synthetic::kFacePoints);
    EXPECT_LT((at - p).norm(), beyond_face ? 2.5
                               : rim       ? 1.0
                                           : 0.5)
        << Head().features[i].name << " at " << p.transpose();
  }
  EXPECT_GE(visible, 66);
  std::printf("pose %s, %s: %d visible points, farthest %.3f px from their surface points\n",
              ([&] {
                std::ostringstream s;
                s << c.pose;
                return s.str();
              })()
                  .c_str(),
              ExpressionNames()[c.expression].c_str(), visible, worst);
}

// The points on the eyeballs lie on the balls' front and show there; the iris centres
// show the pupil.
TEST_P(FeatureTruth, EyeballPointsSitOnTheBalls) {
  const Case c = GetParam();
  const HeadRender r = RenderHead(c.pose, Weights(c.expression), {kSize, kSs, true});
  const Eigen::MatrixX3d model = FeaturePositions(Head(), Head().parts[0].neutral);
  int checked = 0;
  for (size_t i = 0; i < Head().features.size(); ++i) {
    const FeaturePoint& f = Head().features[i];
    if (Head().parts[f.part].part != Part::kEyeball) continue;
    const Eigen::Vector3d q = model.row(static_cast<Eigen::Index>(i)).transpose();
    const Eigen::Vector3d ball = EyeballCentre(f.name.rfind("left_", 0) == 0 ? -1 : 1);
    EXPECT_NEAR((q - ball).norm(), kEyeballRadius, 1e-3) << f.name;  // facets sag a little
    EXPECT_LT(q.z(), ball.z()) << f.name << " is not on the front of its ball";
    const Eigen::Vector2d p = r.points.row(static_cast<Eigen::Index>(i)).transpose();
    const int si = static_cast<int>(std::lround((p.x() + 0.5) * kSs - 0.5));
    const int sj = static_cast<int>(std::lround((p.y() + 0.5) * kSs - 0.5));
    const bool shows_ball =
        r.part.at<unsigned char>(sj, si) == static_cast<unsigned char>(Part::kEyeball);
    // At steep views the lids and the nose hide part of the far side of a ball.
    if (std::abs(c.pose.yaw) <= 15) {
      EXPECT_TRUE(shows_ball) << f.name << " at " << p.transpose();
    }
    if (!shows_ball) continue;
    ++checked;
    if (f.name.find("iris_centre") != std::string::npos) {
      const cv::Vec3b bgr = r.image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y())),
                                                  static_cast<int>(std::lround(p.x())));
      EXPECT_LT(std::max({bgr[0], bgr[1], bgr[2]}), 60) << f.name << " is not on the pupil";
    }
  }
  EXPECT_GE(checked, 6);
}

// The eye corners are the ends of the visible eyeball.
TEST_P(FeatureTruth, EyeCornersAreTheEndsOfTheOpenEye) {
  const Case c = GetParam();
  // At steeper views the lids and the nose hide part of the opening next to a corner.
  if (std::abs(c.pose.yaw) > 15) GTEST_SKIP() << "corners are checked at near-frontal views";
  const HeadRender r = RenderHead(c.pose, Weights(c.expression), {kSize, kSs, true});
  for (const char* side : {"left_", "right_"}) {
    const int outer = FeatureIndex(std::string(side) + "eye_outer");
    const int inner = FeatureIndex(std::string(side) + "eye_inner");
    const Eigen::Vector2d po = r.points.row(outer).transpose(),
                          pi = r.points.row(inner).transpose();
    const Eigen::Vector2d axis = (po - pi).normalized();
    // Eyeball samples of this eye: near the segment between its corners.
    double lo = 1e9, hi = -1e9;
    for (int j = 0; j < r.part.rows; ++j) {
      for (int i = 0; i < r.part.cols; ++i) {
        // The open eye: whatever shows through the eye hole (the ball, or past it the socket).
        const auto seen = static_cast<Part>(r.part.at<unsigned char>(j, i));
        if (seen != Part::kEyeball && seen != Part::kSocket) continue;
        const Eigen::Vector2d q = SampleToPixel(i, j);
        const double along = (q - pi).dot(axis);
        const double across = std::abs((q - pi).x() * axis.y() - (q - pi).y() * axis.x());
        if (along < -10 || along > (po - pi).norm() + 10 || across > 20) continue;
        lo = std::min(lo, along);
        hi = std::max(hi, along);
      }
    }
    const auto visible = [&](int k) {
      return NearestSurfaceSample(r, r.points.row(k).transpose(), ParamOf(Head().features[k]), 1.5)
                 .second <= 0.004;
    };
    if (visible(outer)) {
      EXPECT_NEAR(hi, (po - pi).norm(), 0.5) << side << "outer " << c.pose;
    }
    if (visible(inner)) {
      EXPECT_NEAR(lo, 0.0, 0.5) << side << "inner " << c.pose;
    }
  }
}

// With the mouth open, the mouth corners are the ends of the visible mouth interior, and
// the inner lip points are on its border.
TEST(FeatureTruthMouth, MouthPointsBoundTheOpenMouth) {
  const int mouth_a = 4;
  ASSERT_EQ(ExpressionNames()[mouth_a], "mouth_a");
  const HeadRender r = RenderHead({12, 4, 0}, Weights(mouth_a), {kSize, kSs, true});
  auto interior = [&](int i, int j) {
    const auto p = static_cast<Part>(r.part.at<unsigned char>(j, i));
    return p == Part::kMouth || p == Part::kUpperTeeth || p == Part::kLowerTeeth ||
           p == Part::kTongue;
  };
  const Eigen::Vector2d left = r.points.row(FeatureIndex("left_mouth_corner")).transpose();
  const Eigen::Vector2d right = r.points.row(FeatureIndex("right_mouth_corner")).transpose();
  const Eigen::Vector2d axis = (right - left).normalized();
  double lo = 1e9, hi = -1e9;
  for (int j = 0; j < r.part.rows; ++j) {
    for (int i = 0; i < r.part.cols; ++i) {
      if (!interior(i, j)) continue;
      const double along = (SampleToPixel(i, j) - left).dot(axis);
      lo = std::min(lo, along);
      hi = std::max(hi, along);
    }
  }
  EXPECT_NEAR(lo, 0.0, 0.5);
  EXPECT_NEAR(hi, (right - left).norm(), 0.5);
  for (const char* name : {"upper_lip_inner", "lower_lip_inner"}) {
    for (int nth = 0; nth < 3; ++nth) {
      const Eigen::Vector2d p = r.points.row(FeatureIndex(name, nth)).transpose();
      bool skin = false, hole = false;
      for (int dj = -2; dj <= 2; ++dj) {
        for (int di = -2; di <= 2; ++di) {
          const int i = static_cast<int>(std::lround((p.x() + 0.5) * kSs - 0.5)) + di;
          const int j = static_cast<int>(std::lround((p.y() + 0.5) * kSs - 0.5)) + dj;
          if (interior(i, j)) hole = true;
          if (r.part.at<unsigned char>(j, i) == static_cast<unsigned char>(Part::kSkin))
            skin = true;
        }
      }
      EXPECT_TRUE(skin && hole) << name << " " << nth << " is not on the lip's inner edge";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Photos, FeatureTruth,
                         ::testing::Values(Case{{-30, 5, 0}, 0}, Case{{30, -5, 0}, 0},
                                           Case{{-30, 5, 0}, 1}, Case{{30, -5, 0}, 3},
                                           Case{{0, 0, 0}, 2}, Case{{30, -5, 0}, 4},
                                           Case{{10, -3, 0}, 1}, Case{{-12, 4, 0}, 0},
                                           Case{{-30, 5, 0}, 12}, Case{{30, -5, 0}, 13},
                                           Case{{10, -3, 0}, 14}, Case{{0, 0, 0}, 12}));

}  // namespace
}  // namespace omokage::synthetic
