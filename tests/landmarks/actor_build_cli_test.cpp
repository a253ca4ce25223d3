// The real `omokage actor build` and `omokage actor sheet` on real files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <random>

#include "actor/actor_file.h"
#include "actor/pts_file.h"
#include "landmarks/head_outline.h"
#include "landmarks/landmark_detector.h"
#include "landmarks/person_outline.h"
#include "landmarks/person_reference.h"
#include "test_photos.h"
#include "util/file_io.h"
#include "util/image_file.h"

namespace omokage {
namespace {

namespace fs = std::filesystem;
using testing::ShellStatus;
using testing::TempDir;

const std::string kBinary = OMOKAGE_BINARY;

// Three views of the synthetic actor: from the front, turned left, turned right (an
// actor needs views from different directions; `actor build` refuses one that `check`
// would).
std::vector<std::string> WritePhotos(const TempDir& dir) {
  std::vector<std::string> paths = {dir / "front.png", dir / "left.png", dir / "right.png"};
  testing::WriteSyntheticView(paths[0], 0);
  testing::WriteSyntheticView(paths[1], -20);
  testing::WriteSyntheticView(paths[2], 20);
  return paths;
}

int Build(const std::string& args, std::string* err) {
  return ShellStatus(kBinary + " actor build " + args, err);
}

bool OneLine(const std::string& text) {
  return !text.empty() && text.find('\n') == text.size() - 1;
}

TEST(ActorBuildCliTest, BuildsALoadableActorAndASheet) {
  TempDir dir;
  const std::vector<std::string> photos = WritePhotos(dir);
  std::string err;
  ASSERT_EQ(Build(photos[0] + " " + photos[1] + " " + photos[1] + ":smiling " + photos[2] +
                      ":smiling " + photos[2] + ":smiling -o " + (dir / "actor"),
                  &err),
            0)
      << err;
  const Actor actor = LoadActor(dir / "actor/actor.yaml");
  EXPECT_EQ(actor.point_count, kPersonPointCount);
  ASSERT_EQ(actor.views.size(), 5u);
  EXPECT_EQ(actor.expressions, (std::vector<std::string>{"neutral", "smiling"}));
  EXPECT_EQ(actor.stable, DefaultStablePoints());
  ASSERT_TRUE(actor.reference.has_value());
  EXPECT_GT(actor.triangles.size(), 100u);
  EXPECT_NE(actor.views[3].image_file, actor.views[4].image_file);  // same photo twice
  EXPECT_EQ(ShellStatus(kBinary + " check " + (dir / "actor/actor.yaml"), &err), 0) << err;
  for (const fs::path& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.filename().string().find(".actor."), std::string::npos) << "left behind";
  }

  const std::string sheet = dir / "sheet.png";
  ASSERT_EQ(ShellStatus(
                kBinary + " actor sheet " + (dir / "actor") + " -o " + sheet + " --tile 300", &err),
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
  EXPECT_LT(yellow(ReadImageFile(photos[0])), 50);
  EXPECT_GT(yellow(image), 4 * kExtendedPointCount);
  // The person's outline points as magenta dots, the matte's edge as a cyan line.
  auto count = [](const cv::Mat& m, const cv::Scalar& lo, const cv::Scalar& hi) {
    cv::Mat in;
    cv::inRange(m, lo, hi, in);
    return cv::countNonZero(in);
  };
  const cv::Scalar magenta_lo(230, 50, 230), magenta_hi(255, 110, 255);
  const cv::Scalar cyan_lo(230, 190, 0), cyan_hi(255, 245, 40);
  const cv::Mat photo = ReadImageFile(photos[0]);
  EXPECT_LT(count(photo, magenta_lo, magenta_hi), 20);
  EXPECT_LT(count(photo, cyan_lo, cyan_hi), 20);
  EXPECT_GT(count(image, magenta_lo, magenta_hi), 5 * kOutlinePointCount);
  EXPECT_GT(count(image, cyan_lo, cyan_hi), 5 * 300);  // an edge round each of 5 people

  // Below the photos, the actor as frames draw it at five yaws over grey; --turns none
  // leaves that row out and the rest as it was.
  const std::string bare = dir / "bare.png";
  ASSERT_EQ(ShellStatus(kBinary + " actor sheet " + (dir / "actor") + " -o " + bare +
                            " --tile 300 --turns none",
                        &err),
            0)
      << err;
  const cv::Mat without = ReadImageFile(bare);
  ASSERT_EQ(without.cols, image.cols);
  ASSERT_GT(image.rows, without.rows + 50);
  EXPECT_EQ(cv::norm(image(cv::Rect(0, 0, without.cols, without.rows)), without, cv::NORM_INF), 0);
  const cv::Mat row = image(cv::Rect(0, without.rows, image.cols, image.rows - without.rows));
  for (int k = 0; k < 5; ++k) {
    const cv::Mat view = row(cv::Rect(k * row.cols / 5, 0, row.cols / 5, row.rows));
    cv::Mat grey;
    cv::inRange(view, cv::Scalar::all(127), cv::Scalar::all(129), grey);
    const double person = 1 - cv::countNonZero(grey) / static_cast<double>(view.total());
    EXPECT_GT(person, 0.1) << "view " << k;
    EXPECT_LT(person, 0.9) << "view " << k;
  }
  for (const char* bad : {"100", "a", "0,,10", ""}) {
    EXPECT_EQ(ShellStatus(kBinary + " actor sheet " + (dir / "actor") + " -o " + (dir / "bad.png") +
                              " --turns '" + bad + "'",
                          &err),
              2)
        << bad;
    EXPECT_NE(err.find("--turns"), std::string::npos) << err;
  }
}

// Ordinary photo sets build without a single warning, and the build tells each photo's
// direction: the synthetic actor's views at -30, 0 and 30 degrees through dlib (the
// frontal one taken as the front), and a real photo with its mirror image.
TEST(ActorBuildCliTest, OrdinaryPhotoSetsBuildWithoutWarnings) {
  TempDir dir;
  const std::string left = dir / "left30.png", front = dir / "front.png",
                    right = dir / "right30.png";
  testing::WriteSyntheticView(left, -30);
  testing::WriteSyntheticView(front, 0);
  testing::WriteSyntheticView(right, 30);
  std::string err;
  ASSERT_EQ(Build(left + " " + front + " " + right + " -o " + (dir / "three"), &err), 0) << err;
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
  EXPECT_NE(err.find("front.png: yaw 0.0, pitch 0.0, roll 0.0 (taken as the front)"),
            std::string::npos)
      << err;
  ASSERT_EQ(Build(left + " " + right + " -o " + (dir / "two"), &err), 0) << err;
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;

  const std::string photo = dir / "astronaut.png", mirrored = dir / "mirrored.png";
  WriteImageAtomically(photo, testing::AstronautPhoto());
  WriteImageAtomically(mirrored, testing::Mirrored(testing::AstronautPhoto()));
  ASSERT_EQ(Build(photo + " " + mirrored + " -o " + (dir / "real"), &err), 0) << err;
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
}

TEST(ActorBuildCliTest, SeveralFacesUsesTheLargestAndSaysSo) {
  TempDir dir;
  const std::vector<std::string> photos = WritePhotos(dir);
  // Beside a smaller face from the front, the face turned left, larger.
  const cv::Mat front = ReadImageFile(photos[0]), photo = ReadImageFile(photos[1]);
  cv::Mat small, big;
  cv::resize(front, small, cv::Size(), 0.8, 0.8, cv::INTER_AREA);
  cv::resize(photo, big, cv::Size(), 1.3, 1.3, cv::INTER_LINEAR);
  cv::Mat wide(big.rows, photo.cols + big.cols, CV_8UC3, cv::Scalar(90, 90, 90));
  small.copyTo(wide(cv::Rect(0, 0, small.cols, small.rows)));
  big.copyTo(wide(cv::Rect(photo.cols, 0, big.cols, big.rows)));
  WriteImageAtomically(dir / "two.png", wide);
  WriteImageAtomically(dir / "one.png", photo);
  std::string err;
  ASSERT_EQ(
      Build((dir / "two.png") + " " + (dir / "one.png") + " " + photos[2] + " -o " + (dir / "out"),
            &err),
      0)
      << err;
  EXPECT_NE(err.find("two.png: 2 faces found; the largest is used"), std::string::npos) << err;
  // The larger face was kept: its points are the original's, scaled by 1.3 and shifted.
  const Eigen::MatrixX2d two = LoadPts(dir / "out/two.pts");
  Eigen::MatrixX2d expected = (LoadPts(dir / "out/one.pts").array() + 0.5) * 1.3 - 0.5;
  expected.col(0).array() += photo.cols;
  // (The smaller face's points lie hundreds of pixels away.)
  EXPECT_LT((two - expected).rowwise().norm().mean(), 15.0);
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
  EXPECT_EQ(
      Build(photos[0] + " " + photos[1] + " --model " + (dir / "none.dat") + " -o " + (dir / "out"),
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
  p.col(0) = (ReadImageFile(photos[1]).cols - 1.0) - p.col(0).array();
  WriteImageAtomically(dir / "flipped.png", testing::Mirrored(ReadImageFile(photos[1])));
  SavePts(dir / "flipped.pts", p);
  std::string err;
  EXPECT_EQ(
      Build(photos[0] + " " + photos[2] + " " + (dir / "flipped.png") + " -o " + (dir / "out"),
            &err),
      2);
  EXPECT_TRUE(OneLine(err)) << err;
  EXPECT_NE(err.find("flipped.png: the face's points are mirrored"), std::string::npos) << err;
}

// `image` lit from the right: darker to the left of the middle, where the face is. The synthetic
// actor is shaded symmetrically, and real light is not.
cv::Mat LitFromTheRight(const cv::Mat& image) {
  cv::Mat out = image.clone();
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) {
      out.at<cv::Vec3b>(y, x) *= std::clamp(0.5 + 1.5 * (x / (out.cols - 1.0) - 0.5), 0.2, 1.0);
    }
  }
  return out;
}

// A flipped photo whose points dlib found (and so labelled as usual): only its picture
// tells, which is a warning, not a stop.
TEST(ActorBuildCliTest, FlippedPhotoWithFoundPointsIsAWarningNamingIt) {
  TempDir dir;
  std::vector<std::string> photos;
  for (const std::string& photo : WritePhotos(dir)) {
    photos.push_back(dir / ("lit-" + fs::path(photo).filename().string()));
    WriteImageAtomically(photos.back(), LitFromTheRight(ReadImageFile(photo)));
  }
  testing::WriteSyntheticView(dir / "turned.png", 10, 5);
  WriteImageAtomically(dir / "flipped.png",
                       testing::Mirrored(LitFromTheRight(ReadImageFile(dir / "turned.png"))));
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

// Photos of any scheme: 12 points per photo in .pts files beside them, the views of
// random 3D points turned by -20, 0 and 20 degrees.
TEST(ActorBuildCliTest, ImportsPtsFilesAsTheyAre) {
  TempDir dir;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-100, 100);
  Eigen::MatrixX3d shape(12, 3);
  for (Eigen::Index i = 0; i < shape.size(); ++i) shape.data()[i] = u(rng);
  std::string args;
  std::vector<Eigen::MatrixX2d> written;
  for (int k = 0; k < 3; ++k) {
    const std::string name = dir / ("p" + std::to_string(k) + ".png");
    WriteImageAtomically(name, cv::Mat(320, 320, CV_8UC3, cv::Scalar(60 * k, 100, 140)));
    const double yaw = (k - 1) * 20 * M_PI / 180;
    Eigen::MatrixX2d p(12, 2);
    p.col(0) = std::cos(yaw) * shape.col(0) - std::sin(yaw) * shape.col(2);
    p.col(1) = shape.col(1);
    p.array() += 160;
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
  ASSERT_EQ(Build(args + "--mesh " + (dir / "mesh.tri") + " --stable 0,3,5,7 -o " + (dir / "given"),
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
  EXPECT_EQ(
      Build(photos[0] + " " + photos[1] + " " + photos[2] + ":angry -o " + (dir / "out"), &err), 2);
  EXPECT_NE(err.find("'angry' has 1 photo"), std::string::npos) << err;
  // The same photo twice: one direction, an actor `check` would refuse.
  EXPECT_EQ(Build(photos[1] + " " + photos[1] + " -o " + (dir / "out"), &err), 2);
  EXPECT_TRUE(OneLine(err.substr(err.find("error:")))) << err;
  EXPECT_NE(err.find("views of expression 'neutral' are from nearly the same direction"),
            std::string::npos)
      << err;
  // No actor, but what was found, to correct: the photos, their points, the mesh, the
  // review sheet, and the reason; the message says so.
  EXPECT_FALSE(fs::exists(dir / "out/actor.yaml"));
  EXPECT_TRUE(fs::exists(dir / "out/BUILD-REFUSED.txt"));
  EXPECT_TRUE(fs::exists(dir / "out/review.png"));
  EXPECT_TRUE(fs::exists(dir / "out/mesh.tri"));
  EXPECT_NE(err.find("review.png are in " + (dir / "out")), std::string::npos) << err;
  EXPECT_NE(err.find("omokage actor build " + (dir / "out/")), std::string::npos) << err;
  // A refused build's draft may be replaced with --force.
  EXPECT_EQ(Build(photos[0] + " " + photos[1] + " --force -o " + (dir / "out"), &err), 0) << err;
  EXPECT_TRUE(fs::exists(dir / "out/actor.yaml"));
  EXPECT_FALSE(fs::exists(dir / "out/BUILD-REFUSED.txt"));
  fs::remove_all(dir / "out");
  // A non-empty destination without --force.
  fs::create_directories(dir / "full");
  std::ofstream(dir / "full/keep.txt") << "mine";
  EXPECT_EQ(Build(photos[0] + " " + photos[1] + " -o " + (dir / "full"), &err), 2);
  EXPECT_TRUE(OneLine(err)) << err;
  EXPECT_TRUE(fs::exists(dir / "full/keep.txt"));
  // A photo that is not there.
  EXPECT_EQ(Build(photos[0] + " " + (dir / "nope.png") + " -o " + (dir / "out"), &err), 2);
  EXPECT_NE(err.find("nope.png: no such file"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // A folder given as a photo.
  fs::create_directories(dir / "folder.png");
  EXPECT_EQ(Build(photos[0] + " " + (dir / "folder.png") + " -o " + (dir / "out"), &err), 2);
  EXPECT_NE(err.find("folder.png: is a folder, not a file"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // --force replaces an actor, but never a folder of other files, nor one that holds
  // the input photos.
  EXPECT_EQ(Build(photos[0] + " " + photos[1] + " --force -o " + (dir / "full"), &err), 2);
  EXPECT_NE(err.find("holds files other than an actor's"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir / "full/keep.txt"));
  fs::remove(dir / "full/keep.txt");
  EXPECT_EQ(Build(photos[0] + " " + photos[1] + " --force -o " + (dir / "full"), &err), 0) << err;
  EXPECT_TRUE(fs::exists(dir / "full/actor.yaml"));
  EXPECT_EQ(Build(photos[0] + " " + photos[1] + " --force -o " + (dir / "full"), &err), 0) << err;
  fs::create_directories(dir / "inputs");
  fs::copy_file(photos[0], dir / "inputs/a.png");
  fs::copy_file(photos[1], dir / "inputs/b.png");
  std::ofstream(dir / "inputs/actor.yaml") << "format: omokage-actor/1\n";  // looks like an actor
  EXPECT_EQ(Build((dir / "inputs/a.png") + " " + (dir / "inputs/b.png") + " --force -o " +
                      (dir / "inputs"),
                  &err),
            2);
  EXPECT_NE(err.find("is inside the output folder"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir / "inputs/a.png"));
}

}  // namespace
}  // namespace omokage
