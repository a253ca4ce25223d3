// The whole person, not a face mask: the person's matte on a real photo, the outline
// points on its edge, the mesh out to them with area in every photo, frames that show
// the hair and the shoulders, and, on the synthetic head, outline points near its true
// silhouette.
#include "landmarks/person_outline.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "actor/actor_file.h"
#include "geometry/face_geometry.h"
#include "landmarks/actor_builder.h"
#include "landmarks/head_outline.h"
#include "landmarks/landmark_detector.h"
#include "landmarks/shape_mesh.h"
#include "test_photos.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/image_file.h"

namespace omokage {
namespace {

using testing::TempDir;

const LandmarkDetector& Detector() {
  static const LandmarkDetector detector;
  return detector;
}

Eigen::MatrixX2d ExtendedPoints(const cv::Mat& photo) {
  return ExtendIbugPoints(Detector().Detect(photo, "photo").points);
}

// The astronaut photo, written with its mirror image as dir/astronaut.png and
// dir/mirrored.png; empty (and a failure) when the photo is missing.
cv::Mat WriteAstronautAndMirror(const TempDir& dir) {
  const cv::Mat photo = testing::AstronautPhoto();
  if (photo.empty()) return photo;
  WriteImageAtomically(dir / "astronaut.png", photo);
  WriteImageAtomically(dir / "mirrored.png", testing::Mirrored(photo));
  return photo;
}

// The share of `region`'s pixels (inside the image) that `matte` marks as the person.
double Covered(const cv::Mat& matte, cv::Rect region) {
  region &= cv::Rect(0, 0, matte.cols, matte.rows);
  if (region.area() == 0) return 0;
  return cv::countNonZero(matte(region)) / static_cast<double>(region.area());
}

// A square of side 2r + 1 about p.
cv::Rect Around(const Eigen::RowVector2d& p, int r) {
  return {static_cast<int>(std::lround(p[0])) - r, static_cast<int>(std::lround(p[1])) - r,
          2 * r + 1, 2 * r + 1};
}

// Distance from each point to the nearest pixel of the matte's outer edge (its border
// pixels on the person, the image's edge included).
std::vector<double> DistancesToEdge(const cv::Mat& matte, const Eigen::MatrixX2d& points) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(matte.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<double> out;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    double nearest = 1e300;
    for (const auto& contour : contours) {
      for (const cv::Point& c : contour) {
        nearest = std::min(nearest, std::hypot(c.x - points(i, 0), c.y - points(i, 1)));
      }
    }
    out.push_back(nearest);
  }
  return out;
}

TEST(PersonMatteTest, AstronautMatteCoversTheFaceAndHairNotTheTopCorners) {
  const cv::Mat photo = testing::AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  const Eigen::MatrixX2d points = ExtendedPoints(photo);
  const cv::Mat matte = PersonMatte(photo, points);
  ASSERT_EQ(matte.size(), photo.size());
  ASSERT_EQ(matte.type(), CV_8U);
  const FaceFrame frame = FaceFrameOf(points);
  const int r = static_cast<int>(0.04 * frame.scale);
  // The face: every point, and the surroundings of those inside it.
  for (int i = 0; i < kExtendedPointCount; ++i) {
    const bool inner = i >= 17 && i < 68;
    EXPECT_GT(Covered(matte, Around(points.row(i), inner ? 1 : 0)), 0.99) << "point " << i;
  }
  // The hair: above the forehead arc's top, and beside the temples.
  const Eigen::RowVector2d crown = points.row(75) + 0.3 * frame.scale * frame.up;
  const double hair = Covered(matte, Around(crown, r));
  const Eigen::RowVector2d temple_left = points.row(68) - 0.12 * frame.scale * frame.right;
  const Eigen::RowVector2d temple_right = points.row(82) + 0.12 * frame.scale * frame.right;
  const double temples =
      0.5 * (Covered(matte, Around(temple_left, r)) + Covered(matte, Around(temple_right, r)));
  // The neck's collar and the shoulders.
  const Eigen::RowVector2d neck = points.row(8) - 0.35 * frame.scale * frame.up;
  const Eigen::RowVector2d shoulder =
      points.row(8) - 1.2 * frame.scale * frame.up - 1.0 * frame.scale * frame.right;
  const double body = 0.5 * (Covered(matte, Around(neck, r)) + Covered(matte, Around(shoulder, r)));
  const int corner = photo.cols / 8;
  const double corners = 0.5 * (Covered(matte, {0, 0, corner, corner}) +
                                Covered(matte, {photo.cols - corner, 0, corner, corner}));
  std::printf("  matte: hair %.2f, temples %.2f, neck and shoulder %.2f, top corners %.3f\n", hair,
              temples, body, corners);
  EXPECT_GT(hair, 0.95);
  EXPECT_GT(temples, 0.95);
  EXPECT_GT(body, 0.95);
  EXPECT_LT(corners, 0.01);
  // The same photo gives the same matte.
  EXPECT_EQ(cv::countNonZero(matte != PersonMatte(photo, points)), 0);
}

TEST(PersonOutlineTest, OutlinePointsLieOnTheMatteEdge) {
  const cv::Mat photo = testing::AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  for (const cv::Mat& image : {photo, testing::Mirrored(photo), testing::Rotated(photo, 15)}) {
    cv::Mat matte;
    const Eigen::MatrixX2d all = AddPersonOutline(image, ExtendedPoints(image), &matte);
    ASSERT_EQ(all.rows(), kPersonPointCount);
    const Eigen::MatrixX2d outline = all.bottomRows(kOutlinePointCount);
    const std::vector<double> distance = DistancesToEdge(matte, outline);
    const FaceFrame frame = FaceFrameOf(all);
    for (int k = 0; k < kOutlinePointCount; ++k) {
      // On the edge; or, where the person's edge is the face's own, just beyond the face
      // point it is tied to.
      const Eigen::RowVector2d anchor = all.row(kOutlineAnchors[k]);
      const double beyond = (outline.row(k) - anchor).norm();
      EXPECT_TRUE(distance[k] <= 1.0 || std::abs(beyond - 0.03 * frame.scale) < 1e-6)
          << "outline point " << k << " at " << outline.row(k) << ": " << distance[k]
          << " px from the matte's edge, " << beyond << " px beyond its face point";
      EXPECT_GE(beyond, 0.03 * frame.scale - 1e-6) << "outline point " << k;
      EXPECT_GE(outline(k, 0), 0);
      EXPECT_LE(outline(k, 0), image.cols - 1);
      EXPECT_GE(outline(k, 1), 0);
      EXPECT_LE(outline(k, 1), image.rows - 1);
      // On the ray from its face point in its direction of the face's frame.
      const Eigen::RowVector2d d = outline.row(k) - anchor;
      EXPECT_GT(d.normalized().dot(OutlineDirection(frame, k)), 0.9999) << "outline point " << k;
    }
    // The crown's point is above the forehead, in the hair.
    EXPECT_GT((outline.row(0) - all.row(75)).dot(frame.up), 0.15 * frame.scale);
  }
}

// The actor's mesh covers the person, and every triangle has area in every photo: the
// photo, its mirror image, and both turned in the picture's plane.
TEST(PersonOutlineTest, AstronautMeshHasAreaInEveryPhoto) {
  const cv::Mat photo = testing::AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  TempDir dir;
  const std::vector<std::pair<std::string, cv::Mat>> images = {
      {"as-is", photo},
      {"mirrored", testing::Mirrored(photo)},
      {"rotated", testing::Rotated(photo, 12)},
      {"mirrored-rotated", testing::Rotated(testing::Mirrored(photo), -12)}};
  std::vector<PhotoInput> inputs;
  for (const auto& [name, image] : images) {
    inputs.push_back({dir / (name + ".png"), "neutral"});
    WriteImageAtomically(inputs.back().path, image);
  }
  BuildLog log;  // (mirror images are found out by the picture, and warned about)
  const Actor actor = BuildActorFromPhotos(inputs, {}, &log);
  ASSERT_EQ(actor.point_count, kPersonPointCount);
  int outer = 0;
  for (const Triangle& t : actor.triangles) {
    outer += *std::max_element(t.begin(), t.end()) >= kExtendedPointCount;
  }
  // Each outline point and each face border edge in one triangle of the strip, at least.
  EXPECT_GE(outer, 2 * kOutlinePointCount);
  for (size_t v = 0; v < actor.views.size(); ++v) {
    const Eigen::MatrixX2d& p = actor.views[v].points;
    const double eyes = (p.row(45) - p.row(36)).norm();
    for (const Triangle& t : actor.triangles) {
      if (*std::max_element(t.begin(), t.end()) < kExtendedPointCount) continue;  // the face's
      EXPECT_GT(SignedTriangleArea2(p, t), 1e-3 * eyes * eyes)
          << images[v].first << ": triangle " << t[0] << " " << t[1] << " " << t[2];
    }
  }
}

// An outline point is a silhouette, not a fixed spot: it cannot be a stable point.
TEST(PersonOutlineTest, OutlinePointsAreNeverStable) {
  TempDir dir;
  const cv::Mat photo = WriteAstronautAndMirror(dir);
  ASSERT_FALSE(photo.empty());
  BuildOptions options;
  options.stable = {27, 30, 33, 36, 39, 42, 45, kExtendedPointCount + 3};
  BuildLog log;
  try {
    BuildActorFromPhotos({{dir / "astronaut.png", "neutral"}, {dir / "mirrored.png", "neutral"}},
                         options, &log);
    ADD_FAILURE() << "an outline point was taken as a stable point";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point 86 is on the person's outline"), std::string::npos)
        << e.what();
  }
}

// The astronaut and her mirror image are two photos a few degrees apart: a view 20 or
// 40 degrees away extrapolated their outlines (the helmet beside one of them, the
// matte's differences) several times over and sheared the body. Beyond the photos the
// outline is drawn as at the nearest direction they cover: the shoulders stay put and
// the hair moves with the face.
TEST(PersonOutlineTest, BeyondThePhotosTheShouldersStayAndTheHairMovesWithTheFace) {
  TempDir dir;
  const cv::Mat photo = WriteAstronautAndMirror(dir);
  ASSERT_FALSE(photo.empty());
  BuildLog log;
  const Actor actor = BuildActorFromPhotos(
      {{dir / "astronaut.png", "neutral"}, {dir / "mirrored.png", "neutral"}}, {}, &log);
  const SilhouettePoints expected = PersonSilhouettes();
  ASSERT_EQ(actor.silhouettes.head, expected.head);
  ASSERT_EQ(actor.silhouettes.body, expected.body);
  EXPECT_EQ(expected.head.size() + expected.body.size(), size_t{kOutlinePointCount});

  const FaceGeometry geometry = BuildFaceGeometry(actor);
  const Eigen::VectorXd neutral = Eigen::VectorXd::Ones(1);
  const auto at = [&](double yaw) {
    return geometry.Synthesize(geometry.TargetFromPose({yaw, 0, 0}), neutral);
  };
  const Eigen::MatrixX2d near = at(20), far = at(40);
  const Eigen::MatrixX2d& front = actor.views[0].points;
  const double eyes = (front.row(45) - front.row(36)).norm();
  int far_from_face = 0;
  for (int i : actor.silhouettes.body) {
    const double below_chin = near(i, 1) - near(8, 1);
    if (below_chin < 2.5 * eyes) continue;  // the neck follows the face a little
    ++far_from_face;
    EXPECT_LT((far.row(i) - near.row(i)).norm(), 1e-6 * eyes) << "point " << i;
  }
  EXPECT_GE(far_from_face, 5);
  // The crown moves as the forehead does, not as a point extrapolated on its own.
  const int crown = kExtendedPointCount;                   // outline point 0, straight up
  const double forehead_moved = far(75, 0) - near(75, 0);  // the arc's middle
  EXPECT_GT(std::abs(forehead_moved), 0.05 * eyes);
  EXPECT_NEAR(far(crown, 0) - near(crown, 0), forehead_moved, 0.5 * std::abs(forehead_moved));
}

// With --mattes the photos' traced mattes are kept and cut their backgrounds out: over
// green, a frame at a photo's own pose shows the person where its matte does and green
// where it does not (a pixel's width of seam aside), and over the photo itself it gives
// the photo back.
TEST(PersonOutlineTest, KeptMattesCutThePhotosBackgroundsOut) {
  TempDir dir;
  const cv::Mat photo = WriteAstronautAndMirror(dir);
  ASSERT_FALSE(photo.empty());
  const std::string omokage = OMOKAGE_BINARY;
  std::string err;
  ASSERT_EQ(testing::ShellStatus(omokage + " actor build " + (dir / "astronaut.png") + " " +
                                     (dir / "mirrored.png") + " --mattes -o " + (dir / "actor"),
                                 &err),
            0)
      << err;
  const Actor actor = LoadActor(dir / "actor/actor.yaml");
  ASSERT_EQ(actor.views[0].matte_file, "astronaut.matte.png");
  cv::Mat matte = actor.views[0].matte;
  ASSERT_EQ(matte.size(), photo.size());
  const std::string own_pose = " --sample " + (dir / "actor/astronaut.pts");
  ASSERT_EQ(testing::ShellStatus(omokage + " frame " + (dir / "actor") + own_pose +
                                     " --background '#00ff00' -o " + (dir / "green.png"),
                                 &err),
            0)
      << err;
  const cv::Mat made = ReadImageFile(dir / "green.png");
  ASSERT_EQ(made.size(), photo.size());
  cv::Mat green;
  cv::inRange(made, cv::Scalar(0, 250, 0), cv::Scalar(5, 255, 5), green);
  const cv::Mat ring = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5));
  cv::Mat inside, outside;
  cv::erode(matte, inside, ring);
  cv::dilate(matte, outside, ring);
  outside = outside == 0;
  // The mesh ends at the outline, so part of the matte may be left undrawn; none of
  // the background inside the mesh is drawn.
  const int background_drawn = cv::countNonZero(outside & (green == 0));
  const double person_drawn =
      cv::countNonZero(inside & (green == 0)) / static_cast<double>(cv::countNonZero(inside));
  std::printf("  background pixels drawn: %d; the matte's person drawn: %.3f\n", background_drawn,
              person_drawn);
  EXPECT_EQ(background_drawn, 0);
  EXPECT_GT(person_drawn, 0.97);

  ASSERT_EQ(
      testing::ShellStatus(omokage + " frame " + (dir / "actor") + own_pose + " --background " +
                               (dir / "actor/astronaut.png") + " -o " + (dir / "own.png"),
                           &err),
      0)
      << err;
  const cv::Mat own = ReadImageFile(dir / "own.png");
  EXPECT_GE(cv::PSNR(own, photo), 45.0);

  // Without --mattes nothing is cut: the same frame draws background between the points.
  ASSERT_EQ(testing::ShellStatus(omokage + " actor build " + (dir / "astronaut.png") + " " +
                                     (dir / "mirrored.png") + " -o " + (dir / "plain"),
                                 &err),
            0)
      << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "plain/astronaut.matte.png"));
  ASSERT_EQ(testing::ShellStatus(omokage + " frame " + (dir / "plain") + " --sample " +
                                     (dir / "plain/astronaut.pts") + " --background '#00ff00' -o " +
                                     (dir / "plain.png"),
                                 &err),
            0)
      << err;
  cv::inRange(ReadImageFile(dir / "plain.png"), cv::Scalar(0, 250, 0), cv::Scalar(5, 255, 5),
              green);
  EXPECT_GT(cv::countNonZero(outside & (green == 0)), 100);
}

// The picture's colour at `p`, as a vector.
Eigen::Vector3d ColourAt(const cv::Mat& image, const Eigen::RowVector2d& p) {
  const cv::Vec3b c =
      image.at<cv::Vec3b>(static_cast<int>(std::lround(p[1])), static_cast<int>(std::lround(p[0])));
  return Eigen::Vector3d(c[0], c[1], c[2]);
}

// An actor of the astronaut and her mirror image, and its frontal frame over a pure
// green that neither photo has near the person: the hair above the forehead and the
// shoulders below the chin are drawn, in the colours of the photo there.
TEST(PersonOutlineTest, AstronautFrameShowsTheHairAndTheShoulders) {
  TempDir dir;
  const cv::Mat photo = WriteAstronautAndMirror(dir);
  ASSERT_FALSE(photo.empty());
  std::string err;
  ASSERT_EQ(
      testing::ShellStatus(std::string(OMOKAGE_BINARY) + " actor build " + (dir / "astronaut.png") +
                               " " + (dir / "mirrored.png") + " -o " + (dir / "actor"),
                           &err),
      0)
      << err;
  ASSERT_EQ(testing::ShellStatus(std::string(OMOKAGE_BINARY) + " frame " + (dir / "actor") +
                                     " --yaw 0 --pitch 0 --background '#00ff00' -o " +
                                     (dir / "front.png"),
                                 &err),
            0)
      << err;
  const cv::Mat frame = ReadImageFile(dir / "front.png");
  ASSERT_EQ(frame.size(), photo.size());
  const Actor actor = LoadActor(dir / "actor/actor.yaml");
  ASSERT_EQ(actor.point_count, kPersonPointCount);
  const FaceGeometry geometry(GeometryInputOf(actor));
  const Eigen::MatrixX2d points = geometry.Synthesize(
      geometry.TargetFromPose({0, 0, 0}), Eigen::VectorXd::Unit(geometry.expression_count(), 0));
  const FaceFrame face = FaceFrameOf(points);
  const Eigen::Vector3d green(0, 255, 0);
  int drawn = 0, tried = 0;
  auto drawn_at = [&](const Eigen::RowVector2d& p) {
    ++tried;
    const bool shown = (ColourAt(frame, p) - green).norm() > 60;
    drawn += shown;
    return shown;
  };
  // Half way from every forehead point out to its outline point; and the shoulders,
  // below the chin and out to the sides.
  for (int k = 0; k < kOutlinePointCount; ++k) {
    const int anchor = kOutlineAnchors[k];
    if (anchor < 68) continue;
    const Eigen::RowVector2d p = 0.5 * (points.row(anchor) + points.row(kExtendedPointCount + k));
    EXPECT_TRUE(drawn_at(p)) << "above forehead point " << anchor;
  }
  for (double side : {-1.0, -0.5, 0.5, 1.0}) {
    const Eigen::RowVector2d p =
        points.row(8) - 1.2 * face.scale * face.up + side * face.scale * face.right;
    EXPECT_TRUE(drawn_at(p)) << "shoulder at " << side;
  }
  std::printf("  frontal frame: %d of %d points above the forehead and on the shoulders drawn\n",
              drawn, tried);
  // What is drawn above the forehead is the photo's hair: a colour the photo has near the
  // same place of the mesh (half way from the arc's middle to the crown's outline point;
  // the hair's strands vary, and the frame blends the photo with its mirror image).
  const Eigen::MatrixX2d& own = actor.views[0].points;
  const Eigen::RowVector2d in_frame = 0.5 * (points.row(75) + points.row(kExtendedPointCount));
  const Eigen::RowVector2d in_photo = 0.5 * (own.row(75) + own.row(kExtendedPointCount));
  double nearest = 1e300;
  for (int dy = -4; dy <= 4; ++dy) {
    for (int dx = -4; dx <= 4; ++dx) {
      nearest = std::min(nearest, (ColourAt(frame, in_frame) -
                                   ColourAt(photo, in_photo + Eigen::RowVector2d(dx, dy)))
                                      .norm());
    }
  }
  std::printf("  hair above the forehead: %.1f from the photo's colours there\n", nearest);
  EXPECT_LT(nearest, 30);
}

// The synthetic head's true views at three directions, through the builder (dlib, the
// matte, the outline): the outline points lie near the true silhouette.
//
// The true person: what differs from the render's background, a smooth gradient, found
// by fitting a quadratic per colour to the pixels not yet taken for the person; joined
// with the true mask (the surface the head's mesh covers, at least).
cv::Mat TruePerson(const cv::Mat& image, const cv::Mat& mask) {
  const int n = image.rows * image.cols;
  Eigen::MatrixXd basis(n, 6);
  Eigen::MatrixXd colour(n, 3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const double u = double(x) / image.cols - 0.5, v = double(y) / image.rows - 0.5;
      basis.row(y * image.cols + x) << 1, u, v, u * u, u * v, v * v;
      const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
      colour.row(y * image.cols + x) << c[0], c[1], c[2];
    }
  }
  cv::Mat person = mask.clone();
  for (int round = 0; round < 4; ++round) {
    std::vector<int> rows;
    for (int i = 0; i < n; ++i) {
      if (!person.data[i]) rows.push_back(i);
    }
    Eigen::MatrixXd a(rows.size(), 6), b(rows.size(), 3);
    for (size_t k = 0; k < rows.size(); ++k)
      a.row(k) = basis.row(rows[k]), b.row(k) = colour.row(rows[k]);
    const Eigen::MatrixXd fit = (a.transpose() * a).ldlt().solve(a.transpose() * b);
    const Eigen::MatrixXd residual = colour - basis * fit;
    for (int i = 0; i < n; ++i) {
      person.data[i] = mask.data[i] || residual.row(i).cwiseAbs().maxCoeff() > 12 ? 255 : 0;
    }
  }
  cv::morphologyEx(person, person, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3)));
  return person;
}

// The synthetic head's true view at `yaw` written to `path`, and its true person.
cv::Mat TrueView(const TempDir& dir, int yaw, const std::string& path) {
  const std::string mask = dir / ("mask" + std::to_string(yaw) + ".png");
  std::string err;
  EXPECT_EQ(testing::ShellStatus(std::string(OMOKAGE_BINARY) + " actor synth --truth --yaw " +
                                     std::to_string(yaw) + " -o " + path + " --mask " + mask,
                                 &err),
            0)
      << err;
  cv::Mat m = ReadImageFile(mask);
  if (m.channels() == 3) cv::cvtColor(m, m, cv::COLOR_BGR2GRAY);
  return TruePerson(ReadImageFile(path), m > 127);
}

TEST(PersonOutlineTest, SyntheticOutlineFollowsTheTrueSilhouette) {
  TempDir dir;
  std::vector<PhotoInput> inputs;
  std::vector<cv::Mat> truths;
  for (int yaw : {-30, 0, 30}) {
    inputs.push_back({dir / ("view" + std::to_string(yaw) + ".png"), "neutral"});
    truths.push_back(TrueView(dir, yaw, inputs.back().path));
  }
  BuildLog log;
  const Actor actor = BuildActorFromPhotos(inputs, {}, &log);
  ASSERT_EQ(actor.point_count, kPersonPointCount);
  for (size_t v = 0; v < inputs.size(); ++v) {
    const Eigen::MatrixX2d& p = actor.views[v].points;
    const std::vector<double> distance =
        DistancesToEdge(truths[v], p.bottomRows(kOutlinePointCount));
    double sum = 0, worst = 0;
    for (double d : distance) sum += d, worst = std::max(worst, d);
    const double mean = sum / distance.size();
    const double scale = FaceFrameOf(p).scale;
    std::printf(
        "  %s: outline points %.2f px from the true silhouette on average, %.1f at most "
        "(face size %.0f px)\n",
        inputs[v].path.c_str(), mean, worst, scale);
    EXPECT_LT(mean, 0.02 * scale);
    EXPECT_LT(worst, 0.1 * scale);
    const double eyes = (p.row(45) - p.row(36)).norm();
    for (const Triangle& t : actor.triangles) {
      if (*std::max_element(t.begin(), t.end()) < kExtendedPointCount) continue;
      EXPECT_GT(SignedTriangleArea2(p, t), 1e-4 * eyes * eyes)
          << inputs[v].path << ": triangle " << t[0] << " " << t[1] << " " << t[2];
    }
  }
  // Views between the photos cover the true person, not only its face (which alone
  // would be about 0.65 of it): drawn over pure green, what is not green against the
  // true person at that direction.
  SaveActor(actor, dir / "actor");
  for (int yaw : {-15, 15}) {
    const cv::Mat truth = TrueView(dir, yaw, dir / "truth.png");
    std::string err;
    ASSERT_EQ(testing::ShellStatus(std::string(OMOKAGE_BINARY) + " frame " + (dir / "actor") +
                                       " --yaw " + std::to_string(yaw) +
                                       " --background '#00ff00' -o " + (dir / "made.png"),
                                   &err),
              0)
        << err;
    const cv::Mat made = ReadImageFile(dir / "made.png");
    cv::Mat green;
    cv::inRange(made, cv::Scalar(0, 215, 0), cv::Scalar(40, 255, 40), green);
    const cv::Mat drawn = green == 0;
    const double iou = cv::countNonZero(drawn & truth) / double(cv::countNonZero(drawn | truth));
    std::printf("  yaw %d: drawn region against the true person: IoU %.3f\n", yaw, iou);
    EXPECT_GT(iou, 0.8);
  }
}

}  // namespace
}  // namespace omokage
