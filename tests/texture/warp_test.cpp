#include "texture/warp.h"

#include <gtest/gtest.h>

#include <random>

#include "texture/composite.h"
#include "texture/texture_source.h"
#include "texture_test_util.h"
#include "util/check.h"
#include "util/error.h"

namespace omokage {
namespace {

using testing::Bgr;
using testing::BgrAt;
using testing::Grid;
using testing::MakeGrid;
using testing::MakePhoto;

const cv::Size kSize(160, 120);

// The layer pasted on a black canvas-sized image, and its coverage likewise.
cv::Mat OnCanvas(const cv::Mat& part, const cv::Rect& roi, cv::Size canvas) {
  cv::Mat full = cv::Mat::zeros(canvas, part.type());
  part.copyTo(full(roi));
  return full;
}

WarpRequest Request(const Eigen::MatrixX2d& points, Eigen::VectorXd weights, cv::Size canvas) {
  WarpRequest r;
  r.points = points;
  r.weights = std::move(weights);
  r.canvas = canvas;
  return r;
}

TEST(WarpFace, IdentityIsBitExact) {
  const Grid g = MakeGrid(6, 5, {10.5, 7.25, 130.3, 100.1});
  const cv::Mat photo = MakePhoto(kSize, 1), other = MakePhoto(kSize, 2);
  const TextureSource source({photo, other}, {g.points, g.points}, g.mesh);
  const FaceLayer layer = WarpFace(source, Request(g.points, Eigen::Vector2d(1, 0), kSize));
  const cv::Mat colour = OnCanvas(Bgr(layer.colour), layer.roi, kSize);
  const cv::Mat coverage = OnCanvas(layer.coverage, layer.roi, kSize);
  // Every pixel centre inside the rectangle, by the top-left rule: x in [11, 140], y in [8, 107].
  EXPECT_EQ(cv::countNonZero(coverage), 130 * 100);
  EXPECT_EQ(coverage.at<uint8_t>(8, 11), 255);
  EXPECT_EQ(coverage.at<uint8_t>(7, 11), 0);
  EXPECT_EQ(coverage.at<uint8_t>(107, 140), 255);
  EXPECT_EQ(coverage.at<uint8_t>(107, 141), 0);
  cv::Mat diff;
  cv::absdiff(colour, photo, diff);
  diff.setTo(0, coverage == 0);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
}

TEST(WarpFace, IntegerTranslationIsBitExactAndHalfPixelIsTheAverage) {
  const Grid g = MakeGrid(4, 4, {20, 20, 100, 80});
  const cv::Mat photo = MakePhoto(kSize, 3);
  const TextureSource source({photo}, {g.points}, g.mesh);
  Eigen::MatrixX2d moved = g.points;
  moved.col(0).array() += 17;
  moved.col(1).array() -= 9;
  const FaceLayer shifted = WarpFace(source, Request(moved, Eigen::VectorXd::Ones(1), kSize));
  moved.col(0).array() += 0.5;
  const FaceLayer half = WarpFace(source, Request(moved, Eigen::VectorXd::Ones(1), kSize));
  int checked = 0;
  for (int y = 12; y < 90; ++y) {
    for (int x = 38; x < 117; ++x) {
      const cv::Point in_shifted(x - shifted.roi.x, y - shifted.roi.y);
      ASSERT_EQ(shifted.coverage.at<uint8_t>(in_shifted), 255) << x << "," << y;
      EXPECT_EQ(BgrAt(shifted.colour, in_shifted), photo.at<cv::Vec3b>(y + 9, x - 17));
      // Output x samples source x - 17.5: the mean of two neighbours, within rounding.
      const cv::Point in_half(x - half.roi.x, y - half.roi.y);
      ASSERT_EQ(half.coverage.at<uint8_t>(in_half), 255);
      for (int ch = 0; ch < 3; ++ch) {
        const double mean =
            (photo.at<cv::Vec3b>(y + 9, x - 18)[ch] + photo.at<cv::Vec3b>(y + 9, x - 17)[ch]) / 2.0;
        EXPECT_NEAR(BgrAt(half.colour, in_half)[ch], mean, 0.51);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 5000);
}

TEST(WarpFace, WeightsAverageThePhotos) {
  const Grid g = MakeGrid(3, 3, {10, 10, 120, 90});
  const cv::Mat a(kSize, CV_8UC3, cv::Scalar(200, 100, 0)),
      b(kSize, CV_8UC3, cv::Scalar(0, 50, 100));
  const TextureSource source({a, b}, {g.points, g.points}, g.mesh);
  WarpRequest request = Request(g.points, Eigen::Vector2d(0.75, 0.25), kSize);
  request.match_colours = false;  // the plain average (colour_match_test: the matched one)
  const FaceLayer layer = WarpFace(source, request);
  const cv::Vec3b expected(150, 88, 25);  // 0.75 a + 0.25 b, rounded (87.5 -> 88)
  for (int y = 0; y < layer.roi.height; ++y) {
    for (int x = 0; x < layer.roi.width; ++x) {
      if (layer.coverage.at<uint8_t>(y, x)) {
        ASSERT_EQ(BgrAt(layer.colour, {x, y}), expected);
      }
    }
  }
}

// Coverage of the whole mesh, and the sum of each triangle's own coverage.
std::pair<int, int> CoverageCounts(const Eigen::MatrixX2d& src, const Eigen::MatrixX2d& out,
                                   const TriangleMesh& mesh, const cv::Mat& photo) {
  const TextureSource whole({photo}, {src}, mesh);
  const FaceLayer all = WarpFace(whole, Request(out, Eigen::VectorXd::Ones(1), photo.size()));
  int separate = 0;
  for (const Triangle& t : mesh) {
    const TextureSource one({photo}, {src}, {t});
    separate += cv::countNonZero(
        WarpFace(one, Request(out, Eigen::VectorXd::Ones(1), photo.size())).coverage);
  }
  return {cv::countNonZero(all.coverage), separate};
}

TEST(WarpFace, FlatInputGivesAFlatFaceWithoutCracksOrDoubleCover) {
  const cv::Size size(200, 200);
  const cv::Scalar flat(30, 160, 220);
  const cv::Mat photo(size, CV_8UC3, flat);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-6.0, 6.0);
  for (int trial = 0; trial < 10; ++trial) {
    const Grid g = MakeGrid(7, 7, {20.3, 15.7, 160.1, 170.9});
    Eigen::MatrixX2d out = g.points;
    for (int r = 1; r < 6; ++r) {
      for (int c = 1; c < 6; ++c)
        out.row(r * 7 + c) += Eigen::RowVector2d(jitter(rng), jitter(rng));
    }
    const auto [union_count, sum_count] = CoverageCounts(g.points, out, g.mesh, photo);
    // The border is the same rectangle: x in [21, 180], y in [16, 186].
    EXPECT_EQ(union_count, 160 * 171) << "trial " << trial;
    EXPECT_EQ(sum_count, union_count) << "trial " << trial;
    const TextureSource source({photo}, {g.points}, g.mesh);
    const FaceLayer layer = WarpFace(source, Request(out, Eigen::VectorXd::Ones(1), size));
    cv::Mat off;
    cv::inRange(Bgr(layer.colour), flat, flat, off);
    EXPECT_EQ(cv::countNonZero(layer.coverage & ~off), 0) << "trial " << trial;
    // The composited face has no background inside the mesh.
    const cv::Mat composed = Composite(layer, cv::Mat(size, CV_8UC3, cv::Scalar(0, 0, 255)), 0);
    cv::Mat face;
    cv::inRange(composed(cv::Rect(21, 16, 160, 171)), flat, flat, face);
    EXPECT_EQ(cv::countNonZero(face), 160 * 171) << "trial " << trial;
  }
}

TEST(WarpFace, BackFacingOutputTrianglesAreCulled) {
  const Grid g = MakeGrid(3, 2, {10, 10, 100, 50});  // 4 triangles
  const cv::Mat photo = MakePhoto(kSize, 4);
  const TextureSource source({photo}, {g.points}, g.mesh);
  // Mirror the output left to right: every triangle is now seen from the back.
  Eigen::MatrixX2d mirrored = g.points;
  mirrored.col(0) = (150.0 - mirrored.col(0).array()).matrix();
  EXPECT_EQ(cv::countNonZero(
                WarpFace(source, Request(mirrored, Eigen::VectorXd::Ones(1), kSize)).coverage),
            0);
  // Fold only the right column over the left one: its two triangles vanish.
  Eigen::MatrixX2d folded = g.points;
  folded(2, 0) = folded(5, 0) = 20;  // x 110 -> 20: right half reversed
  const FaceLayer layer = WarpFace(source, Request(folded, Eigen::VectorXd::Ones(1), kSize));
  const FaceLayer left_only = WarpFace(TextureSource({photo}, {g.points}, {g.mesh[0], g.mesh[1]}),
                                       Request(folded, Eigen::VectorXd::Ones(1), kSize));
  cv::Mat diff;
  cv::absdiff(layer.coverage, left_only.coverage, diff);
  EXPECT_EQ(cv::countNonZero(diff), 0);
  EXPECT_GT(cv::countNonZero(layer.coverage), 0);
}

TEST(WarpFace, DepthOrderLetsTheNearSurfaceWin) {
  // Two front-facing triangles overlap on screen; the far one (red) comes later in the
  // mesh, so drawing in mesh order would paint it over the near one (green).
  cv::Mat photo(kSize, CV_8UC3, cv::Scalar(0, 0, 255));
  photo(cv::Rect(0, 0, 80, 120)).setTo(cv::Scalar(0, 255, 0));
  Eigen::MatrixX2d src(6, 2);
  src << 10, 10, 70, 10, 10, 100,  // near triangle, left (green) half of the photo
      90, 10, 150, 10, 90, 100;    // far triangle, right (red) half
  Eigen::MatrixX2d out = src;
  out.bottomRows(3).col(0).array() -= 60;  // the far one moves onto the near one
  const TextureSource source({photo}, {src}, {{0, 1, 2}, {3, 4, 5}});
  WarpRequest request = Request(out, Eigen::VectorXd::Ones(1), kSize);
  const cv::Point overlap(40, 30);  // inside both
  const auto colour_at = [&](const FaceLayer& l) { return BgrAt(l.colour, overlap - l.roi.tl()); };
  EXPECT_EQ(colour_at(WarpFace(source, request)), cv::Vec3b(0, 0, 255));  // no depth: last wins
  request.depth = (Eigen::VectorXd(6) << 0, 0, 0, 10, 10, 10).finished();
  EXPECT_EQ(colour_at(WarpFace(source, request)), cv::Vec3b(0, 255, 0));
  request.depth = -request.depth;  // now red is nearer
  EXPECT_EQ(colour_at(WarpFace(source, request)), cv::Vec3b(0, 0, 255));
}

TEST(WarpFace, TrianglesHiddenInAWeightedPhotoComeFromThePhotosThatSeeThem) {
  const Grid g = MakeGrid(3, 2, {10, 10, 100, 50});
  const cv::Mat red(kSize, CV_8UC3, cv::Scalar(0, 0, 255)),
      blue(kSize, CV_8UC3, cv::Scalar(255, 0, 0));
  // In the red photo the right column is folded back: those triangles face away there.
  Eigen::MatrixX2d folded = g.points;
  folded(2, 0) = folded(5, 0) = 20;
  const TextureSource source({red, blue, blue}, {folded, g.points, g.points}, g.mesh);
  EXPECT_FALSE(source.Visible(0, 2));
  EXPECT_TRUE(source.Visible(0, 0));
  // Red alone is wanted; where red cannot see, blue (the only other) must fill in.
  WarpRequest request = Request(g.points, Eigen::Vector3d(1, 0, 0), kSize);
  request.match_colours = false;  // blue stays blue, to tell the photos apart
  const FaceLayer layer = WarpFace(source, request);
  EXPECT_EQ(BgrAt(layer.colour, cv::Point(30, 30) - layer.roi.tl()), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(BgrAt(layer.colour, cv::Point(90, 30) - layer.roi.tl()), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(cv::countNonZero(layer.coverage), 100 * 50);
}

// Photos for the foreshortening tests: red sees the right column of a 3 x 2 grid nearly
// edge-on (at 1% of its area), blue sees the grid as the output does.
struct EdgeOnScene {
  Grid grid = MakeGrid(3, 2, {10, 10, 100, 50});
  cv::Mat red = cv::Mat(kSize, CV_8UC3, cv::Scalar(0, 0, 255));
  cv::Mat blue = cv::Mat(kSize, CV_8UC3, cv::Scalar(255, 0, 0));
  Eigen::MatrixX2d squeezed = grid.points;
  EdgeOnScene() { squeezed(2, 0) = squeezed(5, 0) = 60.5; }
  // Blue's share (0..1) of the output at `p` (the blue channel over 255).
  double BlueShare(const TextureSource& source, const Eigen::Vector2d& weights, cv::Point p) const {
    WarpRequest request = Request(grid.points, weights, kSize);
    request.match_colours = false;  // the photos' own colours tell their shares
    const FaceLayer layer = WarpFace(source, request);
    return BgrAt(layer.colour, p - layer.roi.tl())[0] / 255.0;
  }
};

TEST(WarpFace, ATriangleNearlyEdgeOnInOnePhotoTakesItsTextureFromTheOther) {
  const EdgeOnScene scene;
  const TextureSource source({scene.red, scene.blue}, {scene.squeezed, scene.grid.points},
                             scene.grid.mesh);
  EXPECT_NEAR(source.Foreshortening(0, 2), 0.0198, 1e-3);  // against blue, scale-normalised
  EXPECT_EQ(source.Foreshortening(1, 2), 1.0);
  // Red is wanted nine times as much as blue. Where red sees the surface as squarely as
  // blue (the left column, larger for its scale than in blue), red gives 0.9 / (0.9 +
  // 0.1 * 0.525) of the colour; where it sees it nearly edge-on, at 0.02 of the output's
  // size for it (under kCollapsedArea), blue gives it all (by the angles alone it would
  // give 0.1, with foreshortening alone 0.1 / (0.1 + 0.9 * 0.0198)).
  const Eigen::Vector2d weights(0.9, 0.1);
  EXPECT_NEAR(scene.BlueShare(source, weights, {35, 30}), 0.055, 0.005);
  EXPECT_NEAR(scene.BlueShare(source, weights, {85, 30}), 1.0, 0.005);
}

TEST(WarpFace, ForeshorteningMovesWeightWithinAGroupNotBetweenGroups) {
  const EdgeOnScene scene;
  // Red and blue show different expressions: each keeps its expression's share...
  const TextureSource source({scene.red, scene.blue}, {scene.squeezed, scene.grid.points},
                             scene.grid.mesh, {0, 1});
  EXPECT_EQ(source.Foreshortening(0, 2), 1.0);  // no other photo of its group shows it
  const Eigen::Vector2d weights(0.5, 0.5);
  EXPECT_NEAR(scene.BlueShare(source, weights, {35, 30}), 0.5, 0.005);
  // ...but where red has collapsed the triangle (it shows it at 0.02 of the output's
  // size, as a shut mouth shows an open one's inside), blue's expression takes it.
  EXPECT_NEAR(scene.BlueShare(source, weights, {85, 30}), 1.0, 0.005);
}

TEST(WarpFace, ASurfaceSeenFromBehindInMostPhotosKeepsItsFront) {
  // Photos 1 and 2 fold the right column back (a cheek turned away); photo 0 faces it.
  // The mesh is one consistently ordered surface, so its front is one side throughout,
  // and the right column is drawn, from photo 0.
  const Grid g = MakeGrid(3, 2, {10, 10, 100, 50});
  Eigen::MatrixX2d folded = g.points;
  folded(2, 0) = folded(5, 0) = 20;
  const cv::Mat red(kSize, CV_8UC3, cv::Scalar(0, 0, 255)),
      blue(kSize, CV_8UC3, cv::Scalar(255, 0, 0));
  const TextureSource source({red, blue, blue}, {g.points, folded, folded}, g.mesh);
  for (int t = 0; t < 4; ++t) EXPECT_EQ(source.front_sign(t), 1) << t;
  EXPECT_TRUE(source.Visible(0, 2));
  EXPECT_FALSE(source.Visible(1, 2));
  WarpRequest request = Request(g.points, Eigen::Vector3d(0, 0.5, 0.5), kSize);
  request.match_colours = false;
  const FaceLayer layer = WarpFace(source, request);
  EXPECT_EQ(cv::countNonZero(layer.coverage), 100 * 50);
  EXPECT_EQ(BgrAt(layer.colour, cv::Point(90, 30) - layer.roi.tl()), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(BgrAt(layer.colour, cv::Point(30, 30) - layer.roi.tl()), cv::Vec3b(255, 0, 0));
}

TEST(WarpFace, ThreadsGiveTheSameImage) {
  const Grid g = MakeGrid(9, 9, {5.5, 3.5, 150, 110});
  const cv::Mat a = MakePhoto(kSize, 5), b = MakePhoto(kSize, 6);
  Eigen::MatrixX2d out = g.points * 0.9;
  out.col(0).array() += 9.3;
  const TextureSource source({a, b}, {g.points, out}, g.mesh);
  WarpRequest request = Request(out, Eigen::Vector2d(0.3, 0.7), kSize);
  request.depth = out.col(0);
  const FaceLayer one = WarpFace(source, request);
  request.threads = 4;
  const FaceLayer four = WarpFace(source, request);
  cv::Mat diff;
  cv::absdiff(Bgr(one.colour), Bgr(four.colour), diff);
  diff.setTo(0, one.coverage == 0);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
  EXPECT_EQ(cv::countNonZero(one.coverage != four.coverage), 0);
}

TEST(WarpFace, AFaceFarSmallerThanItsPhotoIsSmoothNotAliased) {
  // Columns alternately black and white: sampled every fourth pixel without a
  // smaller level, the face would come out all black or all white.
  const cv::Size size(400, 300);
  cv::Mat photo(size, CV_8UC3, cv::Scalar::all(0));
  for (int x = 1; x < size.width; x += 2) photo.col(x).setTo(cv::Scalar::all(255));
  const Grid g = MakeGrid(5, 4, {0, 0, 399, 299});
  const TextureSource source({photo}, {g.points}, g.mesh);
  ASSERT_GE(source.level_count(0), 3);
  const Eigen::MatrixX2d small = g.points * 0.25;
  const FaceLayer layer = WarpFace(source, Request(small, Eigen::VectorXd::Ones(1), {100, 75}));
  cv::Scalar mean, deviation;
  cv::meanStdDev(Bgr(layer.colour), mean, deviation, layer.coverage);
  EXPECT_GT(cv::countNonZero(layer.coverage), 5000);
  EXPECT_NEAR(mean[0], 127.5, 2.0);
  EXPECT_LT(deviation[0], 2.0);
}

TEST(WarpFace, FarOutsideTheCanvasIsClippedNotCrashed) {
  const Grid g = MakeGrid(3, 3, {10, 10, 100, 80});
  const cv::Mat photo = MakePhoto(kSize, 8);
  const TextureSource source({photo}, {g.points}, g.mesh);
  Eigen::MatrixX2d huge = g.points * 1e7;
  const FaceLayer layer = WarpFace(source, Request(huge, Eigen::VectorXd::Ones(1), kSize));
  EXPECT_LE(layer.roi.width, kSize.width);
  Eigen::MatrixX2d away = g.points;
  away.col(0).array() += 5000;
  const FaceLayer gone = WarpFace(source, Request(away, Eigen::VectorXd::Ones(1), kSize));
  EXPECT_EQ(gone.roi.area(), 0);
  // A face wholly off the canvas (a small --size) composites to the bare background.
  const cv::Mat background = MakePhoto(kSize, 9);
  cv::Mat out;
  CompositeInto(gone, background, 3.0, out);
  EXPECT_EQ(cv::norm(out, background, cv::NORM_INF), 0);
}

TEST(WarpFace, RejectsMismatchedSizes) {
  const Grid g = MakeGrid(3, 3, {10, 10, 100, 80});
  const TextureSource source({MakePhoto(kSize, 9)}, {g.points}, g.mesh);
  // Sizes that do not match are the caller's bug, not bad input.
  EXPECT_THROW(WarpFace(source, Request(g.points.topRows(4), Eigen::VectorXd::Ones(1), kSize)),
               InternalError);
  EXPECT_THROW(WarpFace(source, Request(g.points, Eigen::VectorXd::Ones(2), kSize)), InternalError);
  Eigen::MatrixX2d nan = g.points;
  nan(0, 0) = NAN;
  EXPECT_THROW(WarpFace(source, Request(nan, Eigen::VectorXd::Ones(1), kSize)), Failure);
  EXPECT_THROW(TextureSource({MakePhoto(kSize, 9)}, {g.points}, {{0, 1, 99}}), InputError);
}

}  // namespace
}  // namespace omokage
