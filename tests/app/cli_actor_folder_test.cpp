// An actor's folder stands for its actor.yaml wherever an actor is named: `frame`,
// `points`, `check` and a timeline's `actor:`.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"
#include "util/image_file.h"

namespace omokage {
namespace {

using testing::ExactActor;
using testing::ExactActorSpec;
using testing::ExpectOneLineError;
using testing::RunOmokageArgs;
using testing::TempDir;
using testing::WriteText;

TEST(CliActorFolder, PointsReadsTheFoldersManifest) {
  TempDir dir("cli-folder");
  const ExactActor actor(ExactActorSpec{}, dir.path() / "actor");
  const std::vector<std::string> pose = {"--yaw", "12", "--pitch", "-7"};
  std::vector<std::string> by_file = {"points", actor.manifest()};
  std::vector<std::string> by_folder = {"points", dir.File("actor")};
  by_file.insert(by_file.end(), pose.begin(), pose.end());
  by_folder.insert(by_folder.end(), pose.begin(), pose.end());
  const auto file_run = RunOmokageArgs(by_file);
  const auto folder_run = RunOmokageArgs(by_folder);
  ASSERT_EQ(file_run.status, 0) << file_run.err;
  ASSERT_EQ(folder_run.status, 0) << folder_run.err;
  EXPECT_EQ(folder_run.out, file_run.out);
  EXPECT_LT((testing::PointsFromJson(folder_run.out) - actor.Truth(Pose{12, -7, 0}, 0))
                .cwiseAbs()
                .maxCoeff(),
            1e-6);
}

TEST(CliActorFolder, FrameReadsTheFoldersManifest) {
  TempDir dir("cli-folder");
  const auto synth = RunOmokageArgs({"actor", "synth", "--out", dir.File("synthetic"), "--size",
                                     "128", "--views", "neutral:-30:5,neutral:30:-5"});
  ASSERT_EQ(synth.status, 0) << synth.err;
  const auto by_file = RunOmokageArgs(
      {"frame", dir.File("synthetic/actor.yaml"), "--yaw", "10", "-o", dir.File("file.png")});
  const auto by_folder =
      RunOmokageArgs({"frame", dir.File("synthetic"), "--yaw", "10", "-o", dir.File("folder.png")});
  ASSERT_EQ(by_file.status, 0) << by_file.err;
  ASSERT_EQ(by_folder.status, 0) << by_folder.err;
  const cv::Mat a = ReadImageFile(dir.File("file.png")), b = ReadImageFile(dir.File("folder.png"));
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a, cv::NORM_INF), 0);  // a face was drawn, not an empty canvas
}

TEST(CliActorFolder, TimelineActorMayBeAFolder) {
  TempDir dir("cli-folder");
  const ExactActor actor(ExactActorSpec{}, dir.path() / "actor");
  const std::string header =
      "format: omokage-timeline/1\nvideo: {width: 32, height: 32, fps: 5}\n"
      "keyframes:\n  - {time: 0, yaw: -10}\n  - {time: 1, yaw: 10}\n";
  WriteText(dir.File("t.yaml"), header + "actor: actor\n");
  const auto run = RunOmokageArgs({"check", dir.File("t.yaml")});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "ok: timeline " + dir.File("t.yaml") + ", 5 frames at 5 fps (1 s)\n");
  std::filesystem::create_directory(dir.File("empty"));
  WriteText(dir.File("e.yaml"), header + "actor: empty\n");
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("e.yaml")}),
                     "empty: is a folder without actor.yaml");
  WriteText(dir.File("n.yaml"), header + "actor: none\n");
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("n.yaml")}), "does not exist");
}

// A folder without actor.yaml is named in a one-line error by every command.
TEST(CliActorFolder, AFolderWithoutManifestIsAnError) {
  TempDir dir("cli-folder");
  std::filesystem::create_directory(dir.File("empty"));
  const std::string says = dir.File("empty") + ": is a folder without actor.yaml";
  ExpectOneLineError(RunOmokageArgs({"points", dir.File("empty"), "--yaw", "5"}), says);
  ExpectOneLineError(RunOmokageArgs({"frame", dir.File("empty"), "-o", dir.File("x.png")}), says);
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("empty")}), says);
  ExpectOneLineError(
      RunOmokageArgs({"actor", "sheet", dir.File("empty"), "-o", dir.File("sheet.png")}), says);
  EXPECT_FALSE(std::filesystem::exists(dir.File("x.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.File("sheet.png")));
}

}  // namespace
}  // namespace omokage
