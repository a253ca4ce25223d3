// `omokage points` end to end on exact actors: the real binary, real files, compared with
// the true orthographic projections.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "actor/pts_file.h"
#include "cli_run.h"

namespace omokage {
namespace {

using testing::ExactActor;
using testing::ExactActorSpec;
using testing::PointsFromJson;
using testing::RunOmokageArgs;
using testing::TempDir;

constexpr double kTolerance = 1e-6;  // pixels

double MaxError(const Eigen::MatrixX2d& a, const Eigen::MatrixX2d& b) {
  if (a.rows() != b.rows()) return std::numeric_limits<double>::infinity();
  return (a - b).cwiseAbs().maxCoeff();
}

std::vector<std::string> AngleArgs(const std::string& manifest, const Pose& pose) {
  return {"points",
          manifest,
          "--yaw",
          std::to_string(pose.yaw),
          "--pitch",
          std::to_string(pose.pitch),
          "--roll=" + std::to_string(pose.roll)};
}

TEST(CliPoints, AnglesMatchTheTrueProjection) {
  TempDir dir("cli-points");
  const ExactActor actor(ExactActorSpec{}, dir.path() / "actor");
  for (const Pose pose :
       {Pose{0, 0, 0}, Pose{-30, 20, 0}, Pose{25, -10, 5}, Pose{12.5, 7.25, -8}}) {
    const auto run = RunOmokageArgs(AngleArgs(actor.manifest(), pose));
    ASSERT_EQ(run.status, 0) << run.err;
    const Eigen::MatrixX2d points = PointsFromJson(run.out);
    EXPECT_LT(MaxError(points, actor.Truth(pose, 0)), kTolerance) << pose << "\n" << run.out;
  }
}

TEST(CliPoints, MixedExpressionsMatchTheMixedTruth) {
  TempDir dir("cli-points");
  const ExactActor actor(ExactActorSpec{14, {"neutral", "smiling", "angry"}, 2, 4}, dir.path());
  const Pose pose{20, 10, 0};
  auto args = AngleArgs(actor.manifest(), pose);
  args.push_back("--expression");
  args.push_back("smiling=0.5,neutral=0.25,angry=0.25");
  const auto run = RunOmokageArgs(args);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_LT(MaxError(PointsFromJson(run.out), actor.MixedTruth(pose, {0.25, 0.5, 0.25})),
            kTolerance)
      << run.out;
  // Unnormalised weights are normalised: 2:2 is halfway.
  args.back() = "angry=2,smiling=2";
  const auto halfway = RunOmokageArgs(args);
  ASSERT_EQ(halfway.status, 0) << halfway.err;
  EXPECT_LT(MaxError(PointsFromJson(halfway.out), actor.MixedTruth(pose, {0, 0.5, 0.5})),
            kTolerance);
}

TEST(CliPoints, SampleWithAHiddenPointMatchesTheTruth) {
  TempDir dir("cli-points");
  // Five views per expression and no reference: the sample alone fixes the pose.
  const ExactActor actor(ExactActorSpec{12, {"neutral", "smiling"}, 5, 9, false}, dir.path());
  const Pose pose{-15, 12, 3};
  Eigen::MatrixX2d truth = actor.Truth(pose, 1);
  truth.col(0).array() += 17.5;  // a sample photo framed differently
  truth.col(1).array() -= 4.25;
  Eigen::MatrixX2d sample = truth.topRows(ExactActor::kStableCount);
  sample.row(3).setConstant(std::numeric_limits<double>::quiet_NaN());
  SavePts(dir.File("sample.pts"), sample);
  const auto run = RunOmokageArgs({"points", actor.manifest(), "--sample", dir.File("sample.pts"),
                                   "--expression", "smiling=1"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_LT(MaxError(PointsFromJson(run.out), truth), kTolerance) << run.out;
  // A sample with all #P points (hidden ones too) works the same.
  Eigen::MatrixX2d full = truth;
  full.row(7).setConstant(std::numeric_limits<double>::quiet_NaN());
  SavePts(dir.File("full.pts"), full);
  const auto all = RunOmokageArgs(
      {"points", actor.manifest(), "--sample", dir.File("full.pts"), "--expression", "smiling=1"});
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_LT(MaxError(PointsFromJson(all.out), truth), kTolerance) << all.out;
}

TEST(CliPoints, DefaultIsTheFirstExpressionFrontal) {
  TempDir dir("cli-points");
  const ExactActor actor(ExactActorSpec{}, dir.path());
  const auto run = RunOmokageArgs({"points", actor.manifest()});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_LT(MaxError(PointsFromJson(run.out), actor.Truth(Pose{}, 0)), kTolerance);
}

TEST(CliPoints, HelpGoesToStdout) {
  TempDir dir("cli-points");
  const auto run = RunOmokageArgs({"points", "--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("usage: omokage points ACTOR.yaml POSE [EXPR]"), std::string::npos);
  EXPECT_TRUE(run.err.empty());
}

struct BadRun {
  std::vector<std::string> args;  // after "points MANIFEST"; "@" is replaced by the temp dir
  std::string says;
};

TEST(CliPoints, BadInputsExitTwoWithOneLine) {
  TempDir dir("cli-points");
  const ExactActor actor(ExactActorSpec{}, dir.path() / "a");
  testing::WriteText(dir.File("short.pts"), "version: 1\nn_points: 2\n{\n1 2\n3 4\n}\n");
  testing::WriteText(dir.File("broken.pts"), "version: 1\nn_points: 5\n{\n1 2\n");
  // Every stable point in one spot: no head direction, so no face to place.
  std::string same = "version: 1\nn_points: " + std::to_string(ExactActor::kStableCount) + "\n{\n";
  for (int i = 0; i < ExactActor::kStableCount; ++i) same += "10 10\n";
  testing::WriteText(dir.File("same.pts"), same + "}\n");
  std::filesystem::create_directory(dir.File("folder.pts"));
  const std::vector<BadRun> cases = {
      {{"--yaw", "ten"}, "--yaw wants a finite number, got 'ten'"},
      {{"--yaw", "nan"}, "--yaw wants a finite number"},
      {{"--yaw", "10", "--sample", "@/short.pts"}, "not both"},
      {{"--yew", "10"}, "did you mean --yaw?"},
      {{"--expression", "happy=1"}, "no expression 'happy'"},
      {{"--expression", "smilng=1"}, "did you mean 'smiling'?"},
      {{"--expression", "neutral"}, "NAME=W"},
      {{"--expression", "neutral=x"}, "must be a finite number"},
      {{"--expression", "neutral=1,neutral=2"}, "twice"},
      {{"--expression", "neutral=1,smiling=-1"}, "sum to 0"},
      {{"--sample", "@/none.pts"}, "none.pts: no such file"},
      {{"--sample", "@/folder.pts"}, "folder.pts: is a folder, not a file"},
      {{"--sample", "@/short.pts"}, "short.pts"},
      {{"--sample", "@/broken.pts"}, "broken.pts:5:1: missing '}'"},
      {{"--sample", "@/same.pts"}, "same.pts: a view's points do not determine a head direction"},
      {{"--expression", "neutral=11"}, "give a weight from -10 to 10"},
      {{"--yaw"}, "--yaw needs a value"},
      {{"extra.yaml"}, "exactly one actor manifest"},
  };
  for (const BadRun& c : cases) {
    std::vector<std::string> args = {"points", actor.manifest()};
    for (std::string arg : c.args) {
      if (const size_t at = arg.find('@'); at != std::string::npos)
        arg.replace(at, 1, dir.path().string());
      args.push_back(arg);
    }
    const auto run = RunOmokageArgs(args);
    EXPECT_EQ(run.status, 2) << c.says << ": " << run.err;
    EXPECT_EQ(run.err.rfind("omokage: error: ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find(c.says), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
}

TEST(CliPoints, MissingActorExitsTwo) {
  TempDir dir("cli-points");
  const auto run = RunOmokageArgs({"points", dir.File("none.yaml"), "--yaw", "10"});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("none.yaml: no such file"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace omokage
