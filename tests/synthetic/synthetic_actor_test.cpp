// The synthetic actor's truth: exact projections, stable points that never move, photos
// whose points sit on the features they name, a sound feature mesh.
#include "synthetic/synthetic_actor.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "geometry/pose.h"
#include "synthetic/head_model.h"
#include "synthetic/head_render.h"
#include "util/error.h"

namespace omokage {
namespace {

using synthetic::Head;
using synthetic::Part;

// (R (Q - c) + c).xy with c the centroid of the stable rows, straight from docs/contract.md
// ("Angles").
Eigen::MatrixX2d Project(const Eigen::MatrixX3d& q, const std::vector<int>& stable,
                         const Pose& pose) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int k : stable) c += q.row(k).transpose();
  c /= static_cast<double>(stable.size());
  const Eigen::Matrix3d r = CameraFromHead(pose);
  Eigen::MatrixX2d out(q.rows(), 2);
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    out.row(i) = (r * (q.row(i).transpose() - c) + c).head<2>().transpose();
  }
  return out;
}

TEST(SyntheticActor, ExpressionNamesInContractOrder) {
  const std::vector<std::string> expected = {
      "neutral",   "smiling",   "angry",      "surprised", "mouth_a",  "mouth_e", "mouth_o",
      "mouth_u",   "mouth_m",   "mouth_f",    "mouth_l",   "blink",    "sad",     "afraid",
      "disgusted", "eyes_left", "eyes_right", "eyes_up",   "eyes_down"};
  EXPECT_EQ(SyntheticExpressionNames(), expected);
}

TEST(SyntheticActor, EveryEmotionHasItsTwoPhotosAndTheyAreItsTrueViews) {
  const Actor& actor = BuiltinSyntheticActor();
  const std::vector<SyntheticView> views = DefaultSyntheticViews();
  ASSERT_EQ(actor.views.size(), views.size());
  for (const char* name : {"sad", "afraid", "disgusted"}) {
    const int e = actor.ExpressionIndex(name);
    ASSERT_GE(e, 0) << name;
    std::vector<const ActorView*> photos;
    for (const ActorView& v : actor.views) {
      if (v.expression == e) photos.push_back(&v);
    }
    std::vector<Pose> poses;
    for (const SyntheticView& v : views) {
      if (v.expression.front().first == name) poses.push_back(v.pose);
    }
    ASSERT_EQ(photos.size(), 2u) << name;
    ASSERT_EQ(poses.size(), 2u) << name;
    EXPECT_NE(poses[0].yaw, poses[1].yaw) << name;
    for (size_t k = 0; k < 2; ++k) {
      const TrueView truth = RenderTrueView(poses[k], {{name, 1.0}});
      EXPECT_EQ(cv::norm(photos[k]->image, truth.image, cv::NORM_INF), 0) << name << " " << k;
      EXPECT_LT((photos[k]->points - truth.points).cwiseAbs().maxCoeff(), 1e-6) << name << " " << k;
    }
    // Each looks unlike neutral from the same direction.
    const TrueView neutral = RenderTrueView(poses[0], {});
    EXPECT_GT(cv::norm(photos[0]->image, neutral.image, cv::NORM_L1) / neutral.image.total(), 0.5)
        << name;
  }
}

TEST(SyntheticActor, TruePointsAreExactProjectionsAtNovelPoses) {
  const std::vector<int>& stable = Head().stable;
  const struct {
    Pose pose;
    ExpressionMix mix;
  } cases[] = {{{17, -11, 7}, {{"smiling", 0.3}, {"mouth_o", 0.7}}},
               {{-42, 23, -5}, {{"surprised", 1}}},
               {{3, 0, 0}, {{"angry", 2}, {"neutral", -1}}}};  // extrapolation
  for (const auto& c : cases) {
    const TrueView view = RenderTrueView(c.pose, c.mix, 200);
    const Eigen::MatrixX2d expected = Project(SyntheticFeaturePoints3d(c.mix, 200), stable, c.pose);
    ASSERT_EQ(view.points.rows(), expected.rows());
    EXPECT_LT((view.points - expected).cwiseAbs().maxCoeff(), 1e-9) << c.pose;
  }
}

TEST(SyntheticActor, StablePointsDoNotMoveWithAnyExpression) {
  const Eigen::MatrixX3d neutral = SyntheticFeaturePoints3d({}, 512);
  double largest_motion = 0;
  for (const std::string& name : SyntheticExpressionNames()) {
    const Eigen::MatrixX3d moved = SyntheticFeaturePoints3d({{name, 1}}, 512);
    for (int k : Head().stable) {
      EXPECT_LT((moved.row(k) - neutral.row(k)).norm(), 1e-12) << name << " point " << k;
    }
    largest_motion = std::max(largest_motion, (moved - neutral).rowwise().norm().maxCoeff());
  }
  // ...while the expressions do move the face (by pixels, not by rounding).
  EXPECT_GT(largest_motion, 10.0);
}

TEST(SyntheticActor, StableCentroidIsTheImageCentre) {
  for (int size : {128, 512}) {
    const Eigen::MatrixX3d q = SyntheticFeaturePoints3d({}, size);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k : Head().stable) c += q.row(k).transpose();
    c /= static_cast<double>(Head().stable.size());
    EXPECT_NEAR(c.x(), size / 2.0, 1e-9);
    EXPECT_NEAR(c.y(), size / 2.0, 1e-9);
  }
}

TEST(SyntheticActor, StablePointsAreNotCoplanar) {
  const Eigen::MatrixX3d q = SyntheticFeaturePoints3d({}, 512);
  Eigen::MatrixX3d s(Head().stable.size(), 3);
  for (size_t k = 0; k < Head().stable.size(); ++k) s.row(k) = q.row(Head().stable[k]);
  const Eigen::MatrixX3d centred = s.rowwise() - s.colwise().mean();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
  // The thinnest direction still spans tens of pixels (the nose tip stands out).
  EXPECT_GT(svd.singularValues()(2), 20.0);
}

double SignedArea(const Eigen::MatrixX2d& p, const Triangle& t) {
  const Eigen::Vector2d a = p.row(t[0]), b = p.row(t[1]), c = p.row(t[2]);
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// The middle one of the three points named `name`.
int MouthPoint(const std::string& name) {
  std::vector<int> found;
  for (size_t i = 0; i < Head().features.size(); ++i) {
    if (Head().features[i].name == name) found.push_back(static_cast<int>(i));
  }
  EXPECT_EQ(found.size(), 3u) << name;
  return found.at(1);
}

// The middle of the mouth: between the middle inner-lip points.
Eigen::Vector2d MouthCentre(const Eigen::MatrixX2d& p) {
  std::vector<int> upper, lower;
  for (size_t i = 0; i < Head().features.size(); ++i) {
    if (Head().features[i].name == "upper_lip_inner") upper.push_back(static_cast<int>(i));
    if (Head().features[i].name == "lower_lip_inner") lower.push_back(static_cast<int>(i));
  }
  EXPECT_EQ(upper.size(), 3u);
  return 0.5 * (p.row(upper[1]) + p.row(lower[1])).transpose();
}

// Whether triangle t (positive area at p) covers the point q.
bool Covers(const Eigen::MatrixX2d& p, const Triangle& t, const Eigen::Vector2d& q) {
  Eigen::MatrixX2d m(4, 2);
  m << p.row(t[0]), p.row(t[1]), p.row(t[2]), q.transpose();
  return SignedArea(m, {0, 1, 3}) > 0 && SignedArea(m, {1, 2, 3}) > 0 &&
         SignedArea(m, {2, 0, 3}) > 0;
}

double MinAngle(const Eigen::MatrixX2d& p, const Triangle& t) {
  double least = 180;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d a = p.row(t[k]), b = p.row(t[(k + 1) % 3]), c = p.row(t[(k + 2) % 3]);
    const double cosine = (b - a).normalized().dot((c - a).normalized());
    least = std::min(least, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / M_PI);
  }
  return least;
}

// The face's own mesh, as the whole mesh was before it covered the person: every
// triangle well shaped in the frontal view, none across the open mouth.
TEST(SyntheticActor, FaceMeshIsSoundAndSplitsTheMouth) {
  const TriangleMesh& mesh = Head().face_mesh;
  EXPECT_GE(mesh.size(), 140u);
  EXPECT_LE(mesh.size(), 200u);
  const Eigen::MatrixX2d frontal = RenderTrueView({}, {{"mouth_a", 1}}, 512).points;
  std::vector<int> uses(synthetic::kFacePoints, 0);
  for (const Triangle& t : mesh) {
    EXPECT_GT(SignedArea(frontal, t), 1.0) << t[0] << " " << t[1] << " " << t[2];
    EXPECT_GT(MinAngle(frontal, t), 4.0) << t[0] << " " << t[1] << " " << t[2];
    for (int i : t) {
      ASSERT_LT(i, synthetic::kFacePoints);
      ++uses[i];
    }
  }
  for (size_t i = 0; i < uses.size(); ++i) EXPECT_GT(uses[i], 0) << Head().features[i].name;
  const Eigen::Vector2d centre = MouthCentre(frontal);
  const Eigen::Vector2d opening =
      (frontal.row(MouthPoint("lower_lip_inner")) - frontal.row(MouthPoint("upper_lip_inner")))
          .transpose();
  EXPECT_GT(opening.norm(), 12.0);  // the mouth is open
  for (const Triangle& t : mesh) EXPECT_FALSE(Covers(frontal, t, centre)) << t[0] << " " << t[1];
}

// The whole mesh: every point in it, one consistently oriented surface (each edge run
// once each way by at most two triangles), positive in the layout it was made in and in
// the frontal view wherever the face's points span it, and across the open mouth.
TEST(SyntheticActor, WholeMeshIsOneSurfaceOverThePersonAndTheMouth) {
  const TriangleMesh& mesh = Head().mesh;
  const std::vector<synthetic::FeaturePoint>& f = Head().features;
  EXPECT_GT(f.size(), 250u);
  EXPECT_GT(mesh.size(), 2 * Head().face_mesh.size());
  const Eigen::MatrixX2d frontal = RenderTrueView({}, {{"mouth_a", 1}}, 512).points;
  std::vector<int> uses(f.size(), 0);
  std::map<std::pair<int, int>, int> directed;
  for (const Triangle& t : mesh) {
    const Eigen::Vector2d a = f[t[0]].design, b = f[t[1]].design, c = f[t[2]].design;
    EXPECT_GT((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x(), 0) << t[0] << " " << t[1];
    if (std::max({t[0], t[1], t[2]}) < synthetic::kFacePoints) {
      EXPECT_GT(SignedArea(frontal, t), 0.0) << t[0] << " " << t[1] << " " << t[2];
    }
    for (int k = 0; k < 3; ++k) {
      ++uses[t[k]];
      const std::pair<int, int> edge(t[k], t[(k + 1) % 3]);
      EXPECT_EQ(++directed[edge], 1) << edge.first << " " << edge.second;
    }
  }
  for (size_t i = 0; i < uses.size(); ++i) EXPECT_GT(uses[i], 0) << i << " " << f[i].name;
  // Points beyond the face on the hair, the ears, the neck and the shoulders.
  std::map<Part, int> parts;
  for (const synthetic::FeaturePoint& p : f) ++parts[Head().parts[p.part].part];
  EXPECT_GE(parts[Part::kEar], 6);
  EXPECT_GE(parts[Part::kNeck], 20);
  EXPECT_GE(parts[Part::kSkin], 200);
  // The open mouth's middle lies in a triangle of the inner-lip contour.
  const Eigen::Vector2d centre = MouthCentre(frontal);
  int covering = 0;
  for (const Triangle& t : mesh) {
    if (!Covers(frontal, t, centre)) continue;
    ++covering;
    for (int i : t) EXPECT_NE(f[i].name.find("lip_inner"), std::string::npos) << f[i].name;
  }
  EXPECT_EQ(covering, 1);
}

TEST(SyntheticActor, MaskIsThePersonsMatteAndFaceItsFace) {
  const TrueView view = RenderTrueView({10, 5, 0}, {{"mouth_a", 1}}, 256);
  ASSERT_EQ(view.mask.type(), CV_8U);
  ASSERT_EQ(view.face.type(), CV_8U);
  const double person = cv::countNonZero(view.mask) / (256.0 * 256.0);
  const double face = cv::countNonZero(view.face) / (256.0 * 256.0);
  EXPECT_GT(person, 0.25);
  EXPECT_LT(person, 0.7);
  EXPECT_GT(face, 0.12);
  EXPECT_LT(face, 0.45);
  EXPECT_EQ(cv::countNonZero(view.face & ~view.mask), 0);  // the face is in the matte
  // The matte is what is not background: the true view differs from the background
  // alone there, and nowhere else.
  cv::Mat differs;
  cv::absdiff(view.image, TrueBackground(256), differs);
  cv::cvtColor(differs, differs, cv::COLOR_BGR2GRAY);
  // (Pixels the person only partly covers, by the edge, may lie either side.)
  EXPECT_LT(cv::countNonZero((differs > 0) & ~view.mask), 0.02 * cv::countNonZero(view.mask));
  EXPECT_LT(cv::countNonZero(view.mask & (differs == 0)), 20);
  EXPECT_EQ(view.mask.at<unsigned char>(2, 2), 0);  // background
  const Eigen::MatrixX2d& p = view.points;
  auto at = [&](const cv::Mat& m, const Eigen::Vector2d& q) {
    return m.at<unsigned char>(static_cast<int>(std::lround(q.y())),
                               static_cast<int>(std::lround(q.x())));
  };
  std::map<std::string, Eigen::Vector2d> named;
  for (size_t i = 0; i < Head().features.size(); ++i) {
    named[Head().features[i].name] = p.row(static_cast<Eigen::Index>(i)).transpose();
  }
  EXPECT_EQ(at(view.face, named["nose_bridge"]), 255);
  EXPECT_EQ(at(view.face, 0.5 * (named["nose_tip"] + named["right_cheekbone"])), 255);
  // The hair point over the middle of the forehead, and the front of the neck.
  const auto nth = [&](const std::string& name, int n) {
    for (size_t i = 0; i < Head().features.size(); ++i) {
      if (Head().features[i].name == name && n-- == 0) {
        return Eigen::Vector2d(p.row(static_cast<Eigen::Index>(i)).transpose());
      }
    }
    ADD_FAILURE() << "no " << name;
    return Eigen::Vector2d(0, 0);
  };
  EXPECT_EQ(at(view.mask, nth("hair", 3)), 255);
  EXPECT_EQ(at(view.face, nth("hair", 3)), 0);
  EXPECT_EQ(at(view.mask, nth("neck", 2)), 255);
  EXPECT_EQ(at(view.face, nth("neck", 2)), 0);
  // The open mouth is in the matte, not in the face.
  const Eigen::Vector2d mouth = MouthCentre(p);
  EXPECT_EQ(at(view.mask, mouth), 255);
  EXPECT_EQ(at(view.face, mouth), 0);
  // Only 0 and 255.
  for (const cv::Mat& m : {view.mask, view.face}) {
    cv::Mat other;
    cv::inRange(m, 1, 254, other);
    EXPECT_EQ(cv::countNonZero(other), 0);
  }
}

TEST(SyntheticActor, RejectsBadRequests) {
  EXPECT_THROW(RenderTrueView({}, {{"grinning", 1}}, 64), InputError);
  EXPECT_THROW(RenderTrueView({}, {{"neutral", 1}, {"smiling", -1}}, 64), InputError);
  EXPECT_THROW(RenderTrueView({}, {}, 8), InputError);
  EXPECT_THROW(RenderTrueView({NAN, 0, 0}, {}, 64), InputError);
  EXPECT_THROW(ParseSyntheticViews("neutral:-30"), InputError);
  EXPECT_THROW(ParseSyntheticViews("neutral:x:5"), InputError);
  EXPECT_THROW(ParseSyntheticViews("smirk:10:5"), InputError);
  const std::vector<SyntheticView> v = ParseSyntheticViews("smiling:-30:5,neutral:30:-5:2.5");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1].pose.roll, 2.5);
  EXPECT_EQ(v[0].expression[0].first, "smiling");
}

}  // namespace
}  // namespace omokage
