// The real `omokage actor build` and `omokage actor sheet` on real files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <random>

#include "actor/actor_file.h"
#include "actor/file_io.h"
#include "actor/pts_file.h"
#include "landmarks/head_outline.h"
#include "landmarks/landmark_detector.h"
#include "util/image_file.h"
#include "test_photos.h"

namespace omokage {
namespace {

namespace fs = std::filesystem;
using testing::RunShell;
using testing::TempDir;

const std::string kBinary = OMOKAGE_BINARY;

// Three photos of the astronaut: as is, turned left, turned right.
std::vector<std::string> WritePhotos(const TempDir& dir) {
  const cv::Mat photo = testing::AstronautPhoto();
  std::vector<std::string> paths = {dir / "front.png", dir / "left.png", dir / "right.png"};
  WriteImageAtomically(paths[0], photo);
  WriteImageAtomically(paths[1], testing::Rotated(photo, 12));
  WriteImageAtomically(paths[2], testing::Rotated(photo, -12));
  return paths;
}

int Build(const std::string& args, std::string* err) {
  return RunShell(kBinary + " actor build " + args, err);
}

bool OneLine(const std::string& text) {
  return !text.empty() && text.find('\n') == text.size() - 1;
}

TEST(ActorBuildCliTest, BuildsALoadableActorAndASheet) {
  TempDir dir;
  const std::vector<std::string> photos = WritePhotos(dir);
  std::string err;
  ASSERT_EQ(Build(photos[0] + " " + photos[1] + " " + photos[2] + ":smiling " + photos[2] +
                      ":smiling -o " + (dir / "actor"),
                  &err),
            0)
      << err;
  const Actor actor = LoadActor(dir / "actor/actor.yaml");
  EXPECT_EQ(actor.point_count, kExtendedPointCount);
  ASSERT_EQ(actor.views.size(), 4u);
  EXPECT_EQ(actor.expressions, (std::vector<std::string>{"neutral", "smiling"}));
  EXPECT_EQ(actor.stable, DefaultStablePoints());
  ASSERT_TRUE(actor.reference.has_value());
  EXPECT_GT(actor.triangles.size(), 100u);
  EXPECT_NE(actor.views[2].image_file, actor.views[3].image_file);  // same photo twice
  for (const fs::path& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.filename().string().find(".actor."), std::string::npos) << "left behind";
  }

  const std::string sheet = dir / "sheet.png";
  ASSERT_EQ(RunShell(kBinary + " actor sheet " + (dir / "actor") + " -o " + sheet + " --tile 300",
                     &err),
            0)
      << err;
  const cv::Mat image = ReadImageFile(sheet);
  ASSERT_FALSE(image.empty());
  EXPECT_GE(image.cols, 2 * 300);
  EXPECT_GE(image.rows, 2 * 300);
  // Every point is drawn as a yellow dot: far more such pixels than in the photos.
  auto yellow = [](const cv::Mat& m) {
    int n = 0;
    for (auto it = m.begin<cv::Vec3b>(); it != m.end<cv::Vec3b>(); ++it) {
      n += (*it)[0] < 60 && (*it)[1] > 200 && (*it)[2] > 230;
    }
    return n;
  };
  EXPECT_LT(yellow(testing::AstronautPhoto()), 50);
  EXPECT_GT(yellow(image), 4 * kExtendedPointCount);
}

TEST(ActorBuildCliTest, SeveralFacesUsesTheLargestAndSaysSo) {
  TempDir dir;
  const cv::Mat photo = testing::AstronautPhoto();
  cv::Mat big;
  cv::resize(photo, big, cv::Size(), 1.3, 1.3, cv::INTER_LINEAR);
  cv::Mat wide(big.rows, photo.cols + big.cols, CV_8UC3, cv::Scalar(90, 90, 90));
  photo.copyTo(wide(cv::Rect(0, 0, photo.cols, photo.rows)));
  big.copyTo(wide(cv::Rect(photo.cols, 0, big.cols, big.rows)));
  WriteImageAtomically(dir / "two.png", wide);
  WriteImageAtomically(dir / "one.png", photo);
  std::string err;
  ASSERT_EQ(Build((dir / "two.png") + " " + (dir / "one.png") + " -o " + (dir / "out"), &err), 0)
      << err;
  EXPECT_NE(err.find("two.png: 2 faces found; the largest is used"), std::string::npos) << err;
  // The larger face was kept: its points are the original's, scaled by 1.3 and shifted.
  const Eigen::MatrixX2d two = LoadPts(dir / "out/two.pts");
  Eigen::MatrixX2d expected = (LoadPts(dir / "out/one.pts").array() + 0.5) * 1.3 - 0.5;
  expected.col(0).array() += photo.cols;
  EXPECT_LT((two - expected).rowwise().norm().mean(), 4.0);
}

TEST(ActorBuildCliTest, PhotoWithoutAFaceIsExit2NamingIt) {
  TempDir dir;
  const std::vector<std::string> photos = WritePhotos(dir);
  WriteImageAtomically(dir / "wall.png", cv::Mat(400, 400, CV_8UC3, cv::Scalar(200, 180, 160)));
  std::string err;
  EXPECT_EQ(Build(photos[0] + " " + (dir / "wall.png") + " -o " + (dir / "out"), &err), 2);
  EXPECT_TRUE(OneLine(err)) << err;
  EXPECT_NE(err.find("wall.png: no face found"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(ActorBuildCliTest, MissingModelIsExit2WithTheInstallHint) {
  TempDir dir;
  const std::vector<std::string> photos = WritePhotos(dir);
  std::string err;
  EXPECT_EQ(Build(photos[0] + " " + photos[1] + " --model " + (dir / "none.dat") + " -o " +
                      (dir / "out"),
                  &err),
            2);
  EXPECT_TRUE(OneLine(err)) << err;
  EXPECT_NE(err.find("apt-get install libdlib-data"), std::string::npos) << err;
}

TEST(ActorBuildCliTest, MirroredPointsAmongOthersIsExit2NamingThePhoto) {
  TempDir dir;
  const std::vector<std::string> photos = WritePhotos(dir);
  // Points of a mirrored photo whose labels were not swapped (left eye where the right is).
  const LandmarkDetector detector;
  Eigen::MatrixX2d p = detector.Detect(ReadImageFile(photos[1]), photos[1]).points;
  p.col(0) = 511.0 - p.col(0).array();
  WriteImageAtomically(dir / "flipped.png", testing::Mirrored(ReadImageFile(photos[1])));
  SavePts(dir / "flipped.pts", p);
  std::string err;
  EXPECT_EQ(Build(photos[0] + " " + photos[2] + " " + (dir / "flipped.png") + " -o " +
                      (dir / "out"),
                  &err),
            2);
  EXPECT_TRUE(OneLine(err)) << err;
  EXPECT_NE(err.find("flipped.png: the face's points are mirrored"), std::string::npos) << err;
}

// A flipped photo whose points dlib found (and so labelled as usual): only its picture
// tells, which is a warning, not a stop.
TEST(ActorBuildCliTest, FlippedPhotoWithFoundPointsIsAWarningNamingIt) {
  TempDir dir;
  const std::vector<std::string> photos = WritePhotos(dir);
  WriteImageAtomically(dir / "flipped.png",
              testing::Mirrored(testing::Rotated(testing::AstronautPhoto(), 5)));
  std::string err;
  ASSERT_EQ(Build(photos[0] + " " + photos[1] + " " + photos[2] + " " + (dir / "flipped.png") +
                      " -o " + (dir / "out"),
                  &err),
            0)
      << err;
  EXPECT_NE(err.find("flipped.png: the photo looks mirrored"), std::string::npos) << err;
  EXPECT_EQ(err.find("front.png: the photo looks mirrored"), std::string::npos) << err;
  EXPECT_EQ(err.find("left.png: the photo looks mirrored"), std::string::npos) << err;
  EXPECT_EQ(err.find("right.png: the photo looks mirrored"), std::string::npos) << err;
}

// Photos of any scheme: 12 points per photo in .pts files beside them.
TEST(ActorBuildCliTest, ImportsPtsFilesAsTheyAre) {
  TempDir dir;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(40, 280);
  Eigen::MatrixX2d base(12, 2);
  for (Eigen::Index i = 0; i < base.size(); ++i) base.data()[i] = u(rng);
  std::string args;
  std::vector<Eigen::MatrixX2d> written;
  for (int k = 0; k < 3; ++k) {
    const std::string name = dir / ("p" + std::to_string(k) + ".png");
    WriteImageAtomically(name, cv::Mat(320, 320, CV_8UC3, cv::Scalar(60 * k, 100, 140)));
    Eigen::MatrixX2d p = base;
    p.col(0).array() += 4.0 * k;
    SavePts(dir / ("p" + std::to_string(k) + ".pts"), p);
    written.push_back(p);
    args += name + " ";
  }
  std::string err;
  ASSERT_EQ(Build(args + "-o " + (dir / "auto"), &err), 0) << err;
  const Actor automatic = LoadActor(dir / "auto/actor.yaml");
  EXPECT_EQ(automatic.point_count, 12);
  EXPECT_EQ(automatic.stable.size(), 6u);
  EXPECT_FALSE(automatic.reference.has_value());
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(automatic.views[k].points.isApprox(written[k]));
  EXPECT_FALSE(automatic.triangles.empty());

  std::ofstream(dir / "mesh.tri") << "0 1 2\n2 3 4\n";
  ASSERT_EQ(Build(args + "--mesh " + (dir / "mesh.tri") + " --stable 0,3,5,7 -o " +
                      (dir / "given"),
                  &err),
            0)
      << err;
  const Actor given = LoadActor(dir / "given/actor.yaml");
  EXPECT_EQ(given.triangles, (TriangleMesh{{0, 1, 2}, {2, 3, 4}}));
  EXPECT_EQ(given.stable, (std::vector<int>{0, 3, 5, 7}));

  std::ofstream(dir / "bad.tri") << "0 1 2\n2 3 40\n";
  EXPECT_EQ(Build(args + "--mesh " + (dir / "bad.tri") + " -o " + (dir / "bad"), &err), 2);
  EXPECT_NE(err.find("bad.tri:2"), std::string::npos) << err;
}

TEST(ActorBuildCliTest, BadUsageIsExit2AndWritesNothing) {
  TempDir dir;
  const std::vector<std::string> photos = WritePhotos(dir);
  std::string err;
  // One photo of an expression.
  EXPECT_EQ(Build(photos[0] + " " + photos[1] + " " + photos[2] + ":angry -o " + (dir / "out"),
                  &err),
            2);
  EXPECT_NE(err.find("'angry' has 1 photo"), std::string::npos) << err;
  // A non-empty destination without --force.
  fs::create_directories(dir / "full");
  std::ofstream(dir / "full/keep.txt") << "mine";
  EXPECT_EQ(Build(photos[0] + " " + photos[1] + " -o " + (dir / "full"), &err), 2);
  EXPECT_TRUE(OneLine(err)) << err;
  EXPECT_TRUE(fs::exists(dir / "full/keep.txt"));
  // A photo that is not there.
  EXPECT_EQ(Build(photos[0] + " " + (dir / "nope.png") + " -o " + (dir / "out"), &err), 2);
  EXPECT_NE(err.find("nope.png"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // --force replaces.
  EXPECT_EQ(Build(photos[0] + " " + photos[1] + " --force -o " + (dir / "full"), &err), 0) << err;
  EXPECT_FALSE(fs::exists(dir / "full/keep.txt"));
  EXPECT_TRUE(fs::exists(dir / "full/actor.yaml"));
}

}  // namespace
}  // namespace omokage
