// Detection on a real photo, the head outline, the default mesh, shapes and the
// plausibility checks.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <map>
#include <random>

#include "landmarks/head_outline.h"
#include "landmarks/landmark_detector.h"
#include "landmarks/plausibility.h"
#include "landmarks/shape_mesh.h"
#include "test_photos.h"
#include "util/error.h"

namespace omokage {
namespace {

using testing::AstronautPhoto;

const LandmarkDetector& Detector() {
  static const LandmarkDetector detector;
  return detector;
}

double MeanY(const Eigen::MatrixX2d& p, int first, int last) {
  return p.middleRows(first, last - first + 1).col(1).mean();
}

// Lips and mouth: their triangles thin out to nothing where the lips' outer and inner
// lines meet, and close when the mouth closes.
const std::vector<int> kLipsAndMouth = {48, 49, 50, 51, 52, 53, 54, 55, 56, 57,
                                        58, 59, 60, 61, 62, 63, 64, 65, 66, 67};

TEST(LandmarkDetectorTest, RealPhotoGivesPlausiblePoints) {
  const cv::Mat photo = AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  const FaceDetection face = Detector().Detect(photo, "astronaut.png");
  EXPECT_EQ(face.faces_found, 1);
  ASSERT_EQ(face.points.rows(), 68);
  const Eigen::MatrixX2d& p = face.points;
  const double eyes = MeanY(p, 36, 47), nose = p(30, 1), mouth = MeanY(p, 48, 67);
  EXPECT_LT(eyes, nose);
  EXPECT_LT(nose, mouth);
  EXPECT_LT(mouth, p(8, 1));                               // chin below the mouth
  EXPECT_LT(p.middleRows(36, 6).col(0).mean(), p(30, 0));  // subject's right eye on the left
  EXPECT_GT(p.middleRows(42, 6).col(0).mean(), p(30, 0));
  // Eyes, nose and mouth inside the detector's box; the jaw may reach just past it.
  const cv::Rect box = face.box;
  for (int i = 17; i < 68; ++i) {
    EXPECT_TRUE(box.contains(cv::Point(int(p(i, 0)), int(p(i, 1))))) << "point " << i;
  }
  EXPECT_EQ(IbugOrientation(p), 1);
}

TEST(LandmarkDetectorTest, FlatImageHasNoFace) {
  const cv::Mat flat(300, 300, CV_8UC3, cv::Scalar(128, 128, 128));
  try {
    Detector().Detect(flat, "flat.png");
    FAIL() << "a flat image gave a face";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, "flat.png");
    EXPECT_NE(std::string(e.what()).find("no face found"), std::string::npos);
  }
}

TEST(LandmarkDetectorTest, MissingModelSaysHowToInstall) {
  try {
    LandmarkDetector detector("/nonexistent/shape_predictor.dat");
    FAIL() << "a missing model was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("apt-get install libdlib-data"), std::string::npos);
  }
}

// A similarity (scale, rotation, shift) applied to rows of points.
Eigen::MatrixX2d Similar(const Eigen::MatrixX2d& p, double scale, double degrees, double dx,
                         double dy) {
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  Eigen::Matrix2d turn;
  turn << c, s, -s, c;  // row-vector form
  return ((p * turn) * scale).rowwise() + Eigen::RowVector2d(dx, dy);
}

TEST(HeadOutlineTest, ForeheadIsAboveTheBrowsAndMovesWithTheFace) {
  const cv::Mat photo = AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  const Eigen::MatrixX2d ibug = Detector().Detect(photo, "astronaut.png").points;
  const Eigen::MatrixX2d all = ExtendIbugPoints(ibug);
  ASSERT_EQ(all.rows(), kExtendedPointCount);
  EXPECT_TRUE(all.topRows(68).isApprox(ibug));
  const double brows = ibug.middleRows(17, 10).col(1).minCoeff();
  const double face_height = ibug(8, 1) - brows;
  // The middle of the arc is well above the brows, below the top of the head.
  const double top = all.bottomRows(kForeheadPointCount).col(1).minCoeff();
  EXPECT_LT(top, brows - 0.25 * face_height);
  EXPECT_GT(top, brows - 0.9 * face_height);
  // Derived consistently: extending a moved face equals moving the extended face.
  for (double degrees : {-25.0, 10.0, 40.0}) {
    const Eigen::MatrixX2d moved = Similar(ibug, 0.7, degrees, 31, -12);
    EXPECT_TRUE(ExtendIbugPoints(moved).isApprox(Similar(all, 0.7, degrees, 31, -12), 1e-9))
        << degrees << " degrees";
  }
}

// Every triangle faces the same way and has a real area in `points`, except the lips'.
void ExpectMeshValid(const Eigen::MatrixX2d& points, const TriangleMesh& mesh,
                     const std::string& what) {
  const double eyes = (points.row(45) - points.row(36)).norm();
  const std::vector<int> lips = TrianglesWithin(mesh, kLipsAndMouth);
  for (size_t t = 0; t < mesh.size(); ++t) {
    if (std::find(lips.begin(), lips.end(), int(t)) != lips.end()) continue;
    EXPECT_GT(SignedTriangleArea2(points, mesh[t]), 1e-3 * eyes * eyes)
        << what << ": triangle " << mesh[t][0] << " " << mesh[t][1] << " " << mesh[t][2];
  }
}

TEST(DefaultMeshTest, ValidOnTheRealPhotoMirroredAndRotated) {
  const cv::Mat photo = AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  std::map<std::string, cv::Mat> photos = {{"as is", photo},
                                           {"mirrored", testing::Mirrored(photo)}};
  for (double degrees : {-30.0, -15.0, 15.0, 30.0}) {
    photos["rotated " + std::to_string(int(degrees))] = testing::Rotated(photo, degrees);
    photos["mirrored, rotated " + std::to_string(int(degrees))] =
        testing::Rotated(testing::Mirrored(photo), degrees);
  }
  std::map<std::string, Eigen::MatrixX2d> shapes;
  std::vector<Eigen::MatrixX2d> all;
  for (const auto& [name, image] : photos) {
    shapes[name] = ExtendIbugPoints(Detector().Detect(image, name).points);
    all.push_back(shapes[name]);
  }
  const TriangleMesh mesh = DelaunayMesh(MeanShape(all));
  EXPECT_GT(mesh.size(), 120u);
  EXPECT_LT(mesh.size(), 2u * kExtendedPointCount);
  for (const auto& [name, points] : shapes) ExpectMeshValid(points, mesh, name);
  for (const Finding& f : CheckPlausible([&] {
         std::vector<PhotoShape> ps;
         for (const auto& [name, points] : shapes) ps.push_back({name, points, {}, true, {}});
         return ps;
       }())) {
    ADD_FAILURE() << "photo " << f.photo << ": " << f.message;
  }
}

TEST(ShapeTest, AlignSimilarUndoesASimilarity) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixX2d p(12, 2);
    for (Eigen::Index i = 0; i < p.size(); ++i) p.data()[i] = u(rng);
    const Eigen::MatrixX2d q = Similar(p, 0.3 + (u(rng) + 100) / 50, u(rng) * 1.7, u(rng), u(rng));
    EXPECT_TRUE(AlignSimilar(p, q).isApprox(q, 1e-9));
    EXPECT_LT(ShapeDistance(p, q), 1e-9);
    Eigen::MatrixX2d mirrored = p;
    mirrored.col(0) *= -1;
    EXPECT_GT(ShapeDistance(mirrored, q), 0.1);  // no reflection allowed
  }
}

TEST(ShapeTest, DelaunayMeshIsOrientedAndManifold) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 400);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::MatrixX2d p(40, 2);
    for (Eigen::Index i = 0; i < p.size(); ++i) p.data()[i] = u(rng);
    const TriangleMesh mesh = DelaunayMesh(p);
    std::map<std::pair<int, int>, int> directed;
    std::vector<bool> used(p.rows(), false);
    for (const Triangle& t : mesh) {
      EXPECT_GT(SignedTriangleArea2(p, t), 0.0);
      for (int k = 0; k < 3; ++k) {
        ++directed[{t[k], t[(k + 1) % 3]}];
        used[t[k]] = true;
      }
    }
    for (const auto& [edge, n] : directed) {
      EXPECT_EQ(n, 1) << "edge used twice in one direction: mesh folds over";
    }
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
    EXPECT_EQ(DelaunayMesh(p), mesh);  // deterministic
  }
}

TEST(PlausibilityTest, MirroredPointsAreAnError) {
  const cv::Mat photo = AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  const Eigen::MatrixX2d p = ExtendIbugPoints(Detector().Detect(photo, "a").points);
  Eigen::MatrixX2d flipped = p;
  flipped.col(0) = (photo.cols - 1) - flipped.col(0).array();  // image flipped, labels kept
  const std::vector<PhotoShape> photos = {{"a", p, {}, true, {}},
                                          {"b", Similar(p, 0.9, 5, 3, 4), {}, true, {}},
                                          {"c", flipped, {}, true, {}}};
  const std::vector<Finding> findings = CheckPlausible(photos);
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].photo, 2);
  EXPECT_TRUE(findings[0].error);
  EXPECT_NE(findings[0].message.find("mirrored"), std::string::npos);
  // The same without the iBUG labels: found by comparing with the other photos.
  std::vector<PhotoShape> generic = photos;
  generic.push_back({"d", Similar(p, 1.1, -4, -8, 2), {}, false, {}});
  for (PhotoShape& s : generic) s.ibug = false;
  const std::vector<Finding> by_vote = CheckPlausible(generic);
  ASSERT_EQ(by_vote.size(), 1u);
  EXPECT_EQ(by_vote[0].photo, 2);
  EXPECT_TRUE(by_vote[0].error);
}

TEST(PlausibilityTest, ScrambledShapeIsAWarning) {
  const cv::Mat photo = AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  const Eigen::MatrixX2d p = ExtendIbugPoints(Detector().Detect(photo, "a").points);
  Eigen::MatrixX2d bad = p;
  bad.middleRows(48, 20).rowwise() += Eigen::RowVector2d(0, 90);  // mouth on the neck
  bad.middleRows(0, 17).rowwise() += Eigen::RowVector2d(0, 60);
  const std::vector<PhotoShape> photos = {{"a", p, {}, true, {}},
                                          {"b", Similar(p, 0.9, 5, 3, 4), {}, true, {}},
                                          {"c", Similar(p, 1.2, -3, 9, 1), {}, true, {}},
                                          {"bad", bad, {}, true, {}}};
  const std::vector<Finding> findings = CheckPlausible(photos);
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(findings[0].photo, 3);
  EXPECT_FALSE(findings[0].error);
}

}  // namespace
}  // namespace omokage
