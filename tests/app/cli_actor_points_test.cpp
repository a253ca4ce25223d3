// `omokage actor points` through the real binary, on a real photo: its points are a
// sample that `points` and `frame` take for an actor built from photos.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "../landmarks/test_photos.h"
#include "actor/pts_file.h"
#include "cli_run.h"
#include "landmarks/head_outline.h"
#include "landmarks/person_outline.h"

namespace omokage {
namespace {

using testing::ExpectOneLineError;
namespace fs = std::filesystem;
using testing::kAstronautPhoto;
using testing::PointsFromJson;
using testing::RunOmokageArgs;
using testing::TempDir;

// The distance of the outer eye corners: the face's scale, for tolerances.
double EyeDistance(const Eigen::MatrixX2d& points) {
  return (points.row(45) - points.row(36)).norm();
}

double MeanDistance(const Eigen::MatrixX2d& a, const Eigen::MatrixX2d& b) {
  return (a - b).rowwise().norm().mean();
}

TEST(CliActorPoints, AstronautGivesTheExtendedPointsAndThePlain68) {
  TempDir dir("cli-actor-points");
  ASSERT_FALSE(testing::AstronautPhoto().empty());
  const auto run = RunOmokageArgs({"actor", "points", kAstronautPhoto, "-o", dir / "a.pts"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find("wrote " + (dir / "a.pts") + ": 115 points"), std::string::npos)
      << run.err;
  const Eigen::MatrixX2d extended = LoadPts(dir / "a.pts");
  ASSERT_EQ(extended.rows(), kPersonPointCount);

  const auto plain =
      RunOmokageArgs({"actor", "points", kAstronautPhoto, "--ibug68", "-o", dir / "a68.pts"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const Eigen::MatrixX2d ibug = LoadPts(dir / "a68.pts");
  ASSERT_EQ(ibug.rows(), 68);
  EXPECT_TRUE(extended.topRows(68) == ibug);
  // The forehead arc is above the brows; the face lies inside the 512 by 512 photo.
  const double brows = ibug.middleRows(17, 10).col(1).minCoeff();
  EXPECT_LT(extended.middleRows(68, kForeheadPointCount).col(1).maxCoeff(), brows);
  EXPECT_GT(extended.topRows(kExtendedPointCount).minCoeff(), 0);
  EXPECT_GE(extended.minCoeff(), 0);  // the outline may reach the photo's edge
  EXPECT_LT(extended.maxCoeff(), 512);
  EXPECT_GT(EyeDistance(ibug), 40);                              // a face, not a dot
  EXPECT_LT(ibug.middleRows(36, 6).col(0).mean(), ibug(30, 0));  // right eye on the left
}

// An actor built from photos: the synthetic head's true views from the front and turned
// 20 degrees either way (the astronaut and her mirror image are too close in direction
// for an actor: `actor build` refuses them).
std::string BuildSyntheticPhotoActor(const TempDir& dir) {
  std::vector<std::string> args = {"actor", "build"};
  for (int yaw : {0, -20, 20}) {
    args.push_back(dir / ("view" + std::to_string(yaw) + ".png"));
    testing::WriteSyntheticView(args.back(), yaw);
  }
  args.push_back("-o");
  args.push_back(dir / "actor");
  const auto build = RunOmokageArgs(args);
  EXPECT_EQ(build.status, 0) << build.err;
  return dir / "actor";
}

// The points of one of the actor's photos, and of a view from a new direction, given as
// the sample, bring back the 83 face points to within a few pixels (the sample fixes
// the pose by its stable points; the other points, forehead arc included, come from the
// actor's photos, which dlib placed as it placed the sample's; not exactly, as the three
// photos' detected points are not exactly one rigid shape).
TEST(CliActorPoints, PointsOfAPhotoAreASampleForAnActorFromPhotos) {
  TempDir dir("cli-actor-points");
  const std::string actor = BuildSyntheticPhotoActor(dir);
  testing::WriteSyntheticView(dir / "new.png", 10, 6);
  for (const std::string& name : {dir / "view0.png", dir / "new.png"}) {
    const auto found = RunOmokageArgs({"actor", "points", name, "-o", dir / "sample.pts"});
    ASSERT_EQ(found.status, 0) << found.err;
    const Eigen::MatrixX2d sample = LoadPts(dir / "sample.pts");
    const auto points = RunOmokageArgs({"points", actor, "--sample", dir / "sample.pts"});
    ASSERT_EQ(points.status, 0) << points.err;
    const Eigen::MatrixX2d synthesized = PointsFromJson(points.out);
    ASSERT_EQ(synthesized.rows(), kPersonPointCount) << points.out;
    // (The outline after them is the person's silhouette in each photo, not points of
    // the face: method.md, "The whole person".)
    const double error =
        MeanDistance(synthesized.topRows(kExtendedPointCount), sample.topRows(kExtendedPointCount));
    std::printf(
        "  %s: synthesized points %.3f px from the sample on average (eye distance "
        "%.1f px)\n",
        fs::path(name).filename().c_str(), error, EyeDistance(sample));
    EXPECT_LT(error, 0.05 * EyeDistance(sample));
  }
}

// The astronaut's 115 points are a sample for any actor built from photos; her 68 are
// not.
TEST(CliActorPoints, AstronautPointsAreASampleForAnActorFromPhotos) {
  TempDir dir("cli-actor-points");
  ASSERT_FALSE(testing::AstronautPhoto().empty());
  const std::string actor = BuildSyntheticPhotoActor(dir);
  ASSERT_EQ(RunOmokageArgs({"actor", "points", kAstronautPhoto, "-o", dir / "a.pts"}).status, 0);
  const auto points = RunOmokageArgs({"points", actor, "--sample", dir / "a.pts"});
  ASSERT_EQ(points.status, 0) << points.err;
  EXPECT_EQ(PointsFromJson(points.out).rows(), kPersonPointCount);
  const auto frame =
      RunOmokageArgs({"frame", actor, "--sample", dir / "a.pts", "-o", dir / "frame.png"});
  ASSERT_EQ(frame.status, 0) << frame.err;
  EXPECT_FALSE(ReadImageFile(dir / "frame.png").empty());
  ASSERT_EQ(
      RunOmokageArgs({"actor", "points", kAstronautPhoto, "--ibug68", "-o", dir / "68.pts"}).status,
      0);
  ExpectOneLineError(RunOmokageArgs({"points", actor, "--sample", dir / "68.pts"}),
                     "the sample has 68 points; give all 115");
}

TEST(CliActorPoints, SeveralFacesUseTheLargestWithAWarning) {
  TempDir dir("cli-actor-points");
  const cv::Mat photo = testing::AstronautPhoto();
  ASSERT_FALSE(photo.empty());
  // The photo beside a larger copy of itself (a face under about 80 pixels is not found).
  cv::Mat big;
  cv::resize(photo, big, cv::Size(), 1.5, 1.5, cv::INTER_LINEAR);
  cv::Mat two(big.rows, photo.cols + big.cols, CV_8UC3, cv::Scalar(90, 90, 90));
  photo.copyTo(two(cv::Rect(0, 0, photo.cols, photo.rows)));
  big.copyTo(two(cv::Rect(photo.cols, 0, big.cols, big.rows)));
  WriteImageAtomically(dir / "two.png", two);
  const auto run = RunOmokageArgs({"actor", "points", dir / "two.png", "-o", dir / "two.pts"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("omokage: warning: " + (dir / "two.png") +
                         ": 2 faces found; the largest is used"),
            std::string::npos)
      << run.err;
  ASSERT_EQ(RunOmokageArgs({"actor", "points", kAstronautPhoto, "-o", dir / "one.pts"}).status, 0);
  // The larger face's points: the photo's, scaled by 1.5 (about pixel centres) and shifted.
  Eigen::MatrixX2d expected = (LoadPts(dir / "one.pts").array() + 0.5) * 1.5 - 0.5;
  expected.col(0).array() += photo.cols;
  const Eigen::MatrixX2d found = LoadPts(dir / "two.pts");
  ASSERT_EQ(found.rows(), kPersonPointCount);
  // The face's points (the outline follows each picture's own matte).
  EXPECT_LT(MeanDistance(found.topRows(kExtendedPointCount), expected.topRows(kExtendedPointCount)),
            0.05 * EyeDistance(expected));
}

TEST(CliActorPoints, BadInputsExitTwoWithOneLineAndWriteNothing) {
  TempDir dir("cli-actor-points");
  ASSERT_FALSE(testing::AstronautPhoto().empty());
  fs::copy_file(kAstronautPhoto, dir / "photo.png");
  fs::create_symlink(dir / "photo.png", dir / "link.pts");
  testing::WriteText(dir / "text.png", "not a picture\n");
  WriteImageAtomically(dir / "wall.png", cv::Mat(300, 300, CV_8UC3, cv::Scalar(200, 180, 160)));
  fs::create_directory(dir / "folder.png");
  testing::WriteText(dir / "garbage.dat", std::string(4096, 'x'));
  const std::string out = dir / "out.pts";
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{dir / "none.png", "-o", out}, dir / "none.png" + ": no such file"},
      {{dir / "text.png", "-o", out}, dir / "text.png" + ": cannot read the photo"},
      {{dir / "folder.png", "-o", out}, dir / "folder.png" + ": is a folder, not a file"},
      {{dir / "wall.png", "-o", out}, dir / "wall.png" + ": no face found"},
      {{dir / "photo.png", "-o", dir / "photo.png"}, dir / "photo.png" + ": this file is one of"},
      {{dir / "photo.png", "-o", dir / "link.pts"}, dir / "link.pts" + ": this file is one of"},
      {{dir / "photo.png", "-o", dir / "points.png"}, "give a name ending in .pts"},
      {{dir / "photo.png", "-o", dir / "folder.png"}, "this is a folder"},
      {{dir / "photo.png", "-o", dir / "no/such/folder/x.pts"}, "does not exist"},
      {{dir / "photo.png"}, "-o PHOTO.pts is missing"},
      {{"-o", out}, "give exactly one photo"},
      {{dir / "photo.png", dir / "wall.png", "-o", out}, "give exactly one photo"},
      {{dir / "photo.png", "--ibug", "-o", out}, "unknown option '--ibug'"},
      {{dir / "photo.png", "--model", dir / "none.dat", "-o", out}, "apt-get install libdlib-data"},
      // dlib explains a bad model in several lines; the error stays one.
      {{dir / "photo.png", "--model", dir / "garbage.dat", "-o", out},
       "not a dlib shape predictor"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"actor", "points"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    SCOPED_TRACE(c.says);
    ExpectOneLineError(RunOmokageArgs(args), c.says);
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir / "points.png"));
  // The photo is intact, and no temporary file was left beside it.
  EXPECT_EQ(testing::ReadText(dir / "photo.png"), testing::ReadText(kAstronautPhoto));
  for (const fs::path& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.filename().string().find(".tmp-"), std::string::npos) << entry;
  }
}

TEST(CliActorPoints, HelpAndTheCommandLists) {
  TempDir dir("cli-actor-points");
  const auto help = RunOmokageArgs({"actor", "points", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_EQ(help.out.rfind("usage: omokage actor points PHOTO -o PHOTO.pts", 0), 0u) << help.out;
  EXPECT_TRUE(help.err.empty());
  const auto all = RunOmokageArgs({"--help"});
  EXPECT_EQ(all.status, 0);
  EXPECT_NE(all.out.find("actor points"), std::string::npos) << all.out;
  const auto actor = RunOmokageArgs({"actor", "--help"});
  EXPECT_EQ(actor.status, 0) << actor.err;
  for (const char* sub : {"actor synth", "actor build", "actor points", "actor sheet"}) {
    EXPECT_NE(actor.out.find(sub), std::string::npos) << sub << "\n" << actor.out;
  }
  const auto bare = RunOmokageArgs({"actor"});
  EXPECT_EQ(bare.status, 2);
  EXPECT_NE(bare.err.find("actor points"), std::string::npos) << bare.err;
}

}  // namespace
}  // namespace omokage
