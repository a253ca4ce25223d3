// Silhouette points beyond the photos' directions (geometry/silhouette.h): the nearest
// covered direction, the outline carried from it, and the geometry that uses them
// leaving every covered direction as it was.
#include "geometry/silhouette.h"

#include <gtest/gtest.h>

#include <random>

#include "geometry/face_geometry.h"
#include "scene.h"
#include "util/error.h"

namespace omokage {
namespace {

using testing::MakeScene;
using testing::MaxRowDistance;
using testing::Scene;

void ExpectPose(const Pose& got, double yaw, double pitch, double roll) {
  EXPECT_NEAR(got.yaw, yaw, 1e-12);
  EXPECT_NEAR(got.pitch, pitch, 1e-12);
  EXPECT_NEAR(got.roll, roll, 1e-12);
}

TEST(NearestCoveredPoseTest, InsideThePhotosDirectionsThePoseStays) {
  const std::vector<Pose> photos = {{-30, -10, 0}, {30, -10, 0}, {0, 25, 0}};
  ExpectPose(NearestCoveredPose(photos, {5, 0, 7}), 5, 0, 7);
  ExpectPose(NearestCoveredPose(photos, {-30, -10, 0}), -30, -10, 0);  // a corner
}

TEST(NearestCoveredPoseTest, OutsideItMovesToTheNearestEdgeAndKeepsTheRoll) {
  const std::vector<Pose> photos = {{-30, -10, 0}, {30, -10, 0}, {0, 25, 0}, {0, 0, 0}};
  ExpectPose(NearestCoveredPose(photos, {10, -30, 4}), 10, -10, 4);  // below the base
  ExpectPose(NearestCoveredPose(photos, {60, -20, 0}), 30, -10, 0);  // past a corner
}

TEST(NearestCoveredPoseTest, TwoPhotosCoverTheSegmentBetweenThem) {
  const std::vector<Pose> photos = {{-2, -4, 0}, {2, 0, 0}};
  ExpectPose(NearestCoveredPose(photos, {20, 0, 0}), 2, 0, 0);
  ExpectPose(NearestCoveredPose(photos, {-20, -4, 1}), -2, -4, 1);
  ExpectPose(NearestCoveredPose(photos, {2, -4, 0}), 0, -2, 0);  // onto the middle
}

TEST(NearestCoveredPoseTest, PhotosFromOneDirectionCoverOnlyIt) {
  const std::vector<Pose> photos = {{3, 1, 0}, {3, 1, 5}};
  ExpectPose(NearestCoveredPose(photos, {-40, 10, 2}), 3, 1, 2);
}

TEST(FitAffine2DTest, RecoversAnExactAffineMap) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-100, 100);
  Eigen::MatrixX2d from(7, 2);
  for (int i = 0; i < 7; ++i) from.row(i) << unit(rng), unit(rng);
  Eigen::Matrix2d a;
  a << 1.1, -0.2, 0.3, 0.9;
  const Eigen::Vector2d t(12, -5);
  Eigen::MatrixX2d to = from * a.transpose();
  to.rowwise() += t.transpose();
  const Eigen::Matrix<double, 2, 3> fit = FitAffine2D(from, to);
  EXPECT_LT((fit.leftCols<2>() - a).norm(), 1e-12);
  EXPECT_LT((fit.col(2) - t).norm(), 1e-10);
}

// A square face (points 0..3 its corners, 4 its middle), a head outline point above it
// and body points below: one touching the chin, one far below.
Eigen::MatrixX2d SquarePerson() {
  Eigen::MatrixX2d p(8, 2);
  p << 0, 0, 100, 0, 100, 100, 0, 100, 50, 50,  // the face
      50, -40,                                  // 5: the crown
      50, 100,                                  // 6: the neck, on the chin's edge
      50, 400;                                  // 7: a shoulder, three face sizes down
  return p;
}

TEST(CarrySilhouettesTest, TheHeadMovesWithTheFaceAndTheFarBodyStays) {
  const SilhouettePoints silhouettes{{5}, {6, 7}};
  const Eigen::MatrixX2d covered = SquarePerson();
  Eigen::MatrixX2d wanted = covered;
  wanted.col(0).array() += 20;  // the face moved 20 px right (and the outline, wrongly, too)
  wanted(5, 0) += 35;
  wanted(7, 0) += 35;
  const Eigen::MatrixX2d carried = CarrySilhouettes(silhouettes, covered, wanted);
  EXPECT_LT((carried.topRows(5) - wanted.topRows(5)).norm(), 1e-12);  // the face as wanted
  EXPECT_NEAR(carried(5, 0), covered(5, 0) + 20, 1e-9);               // the crown with the face
  EXPECT_NEAR(carried(5, 1), covered(5, 1), 1e-9);
  EXPECT_NEAR(carried(6, 0), covered(6, 0) + 20, 1e-9);  // the neck where it meets the face
  EXPECT_NEAR(carried(7, 0), covered(7, 0), 1e-12);      // the shoulder where it was
  EXPECT_NEAR(carried(7, 1), covered(7, 1), 1e-12);
}

TEST(CarrySilhouettesTest, TheBodyFollowsLessTheFartherItIsFromTheFace) {
  const SilhouettePoints silhouettes{{}, {5, 6, 7}};
  Eigen::MatrixX2d covered = SquarePerson();
  covered.row(5) << 50, 120;  // 20 px below the chin
  covered.row(6) << 50, 150;  // 50 px below
  Eigen::MatrixX2d wanted = covered;
  wanted.topRows(5).col(0).array() += 10;
  const Eigen::MatrixX2d carried = CarrySilhouettes(silhouettes, covered, wanted);
  const double near = carried(5, 0) - covered(5, 0), middle = carried(6, 0) - covered(6, 0);
  EXPECT_GT(near, middle);
  EXPECT_GT(middle, 0);
  EXPECT_LT(near, 10);
}

// An exact scene whose last points are called silhouettes, as a photo actor's outline.
Scene SceneWithOutline(unsigned seed, double max_angle) {
  Scene scene = MakeScene(
      {.seed = seed, .expressions = 2, .views_per_expression = 3, .max_angle = max_angle});
  const int points = static_cast<int>(scene.input.views[0].rows());
  for (int i = points - 12; i < points; ++i) {
    if (std::find(scene.input.stable.begin(), scene.input.stable.end(), i) !=
        scene.input.stable.end())
      continue;
    (i % 2 ? scene.input.silhouettes.head : scene.input.silhouettes.body).push_back(i);
  }
  return scene;
}

TEST(SilhouetteGeometryTest, CoveredDirectionsAreSynthesizedAsWithoutTheRule) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Scene scene = SceneWithOutline(seed, 30);
    GeometryInput plain_input = scene.input;
    plain_input.silhouettes = {};
    const FaceGeometry with(scene.input), plain(plain_input);
    const Eigen::VectorXd weights = Eigen::Vector2d(0.5, 0.5);
    // The photos' own directions, and a mix of them (inside their hull).
    for (size_t v = 0; v < scene.input.views.size(); ++v) {
      const StableTarget target = with.TargetFromSample(scene.input.views[v]);
      EXPECT_EQ(with.Synthesize(target, weights), plain.Synthesize(target, weights)) << v;
    }
    Pose middle;
    for (const Eigen::Matrix3d& r : with.view_rotations()) {
      const Pose p = PoseFromRotation(r);
      middle.yaw += p.yaw / 6, middle.pitch += p.pitch / 6;
    }
    const StableTarget target = with.TargetFromPose(middle);
    EXPECT_EQ(with.Synthesize(target, weights), plain.Synthesize(target, weights));
    EXPECT_LT((with.SilhouetteRotation(target) - with.TargetRotation(target)).norm(), 1e-15);
  }
}

TEST(SilhouetteGeometryTest, BeyondThemTheOutlineIsCarriedFromTheNearestCoveredOne) {
  const Scene scene = SceneWithOutline(7, 15);
  GeometryInput plain_input = scene.input;
  plain_input.silhouettes = {};
  const FaceGeometry with(scene.input), plain(plain_input);
  std::vector<Pose> photos;
  for (const Eigen::Matrix3d& r : with.view_rotations()) photos.push_back(PoseFromRotation(r));
  const Eigen::VectorXd weights = Eigen::Vector2d(1, 0);
  const Pose far{50, -35, 3};
  const Pose covered = NearestCoveredPose(photos, far);
  ASSERT_GT(std::abs(covered.yaw - far.yaw), 10);
  // A sample target: the far pose placed elsewhere in the image, twice as large.
  StableTarget target = 2 * with.TargetFromPose(far);
  target.rowwise() += Eigen::RowVector2d(40, -25);
  const Eigen::MatrixX2d got = with.Synthesize(target, weights);
  const Eigen::MatrixX2d direct = plain.Synthesize(target, weights);
  Eigen::MatrixX2d at_covered = 2 * plain.Synthesize(with.TargetFromPose(covered), weights);
  at_covered.rowwise() += Eigen::RowVector2d(40, -25);
  EXPECT_GT(MaxRowDistance(got, direct), 1) << "beyond the photos the outline must change";
  const Eigen::MatrixX2d carried = CarrySilhouettes(scene.input.silhouettes, at_covered, direct);
  EXPECT_LT(MaxRowDistance(got, carried), 1e-6);
  EXPECT_LT((with.SilhouetteRotation(target) - CameraFromHead(covered)).norm(), 1e-9);
}

TEST(SilhouetteGeometryTest, BadOutlinesAreInputErrors) {
  Scene scene = SceneWithOutline(2, 30);
  GeometryInput stable_too = scene.input;
  stable_too.silhouettes.body.push_back(stable_too.stable[0]);
  EXPECT_THROW(FaceGeometry{stable_too}, InputError);
  GeometryInput twice = scene.input;
  twice.silhouettes.head.push_back(twice.silhouettes.body[0]);
  EXPECT_THROW(FaceGeometry{twice}, InputError);
  GeometryInput out_of_range = scene.input;
  out_of_range.silhouettes.head.push_back(-1);
  EXPECT_THROW(FaceGeometry{out_of_range}, InputError);
}

}  // namespace
}  // namespace omokage
