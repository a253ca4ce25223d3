// `omokage check` through the real binary.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"

namespace omokage {
namespace {

using testing::ExactActor;
using testing::ExactActorSpec;
using testing::RunOmokage;
using testing::TempDir;
using testing::WriteText;

void ExpectOneLineError(const testing::RunResult& run, const std::string& says) {
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_EQ(run.err.rfind("omokage: error: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find(says), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
}

TEST(CliCheck, AGoodActorIsOk) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{12, {"neutral", "smiling", "angry"}, 2, 5}, dir.path());
  const auto run = RunOmokage({"check", actor.manifest()}, dir);
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "ok: actor exact, 6 views, 3 expressions, 12 points\n");
}

TEST(CliCheck, AnActorWithoutReferenceIsOk) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{12, {"neutral"}, 3, 6, false}, dir.path());
  const auto run = RunOmokage({"check", actor.manifest()}, dir);
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "ok: actor exact, 3 views, 1 expressions, 12 points\n");
}

TEST(CliCheck, ManifestErrorsAreLocated) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{}, dir.path());
  std::string text = actor.ManifestText();
  text.replace(text.find("points: 12"), 10, "points: 13");
  WriteText(dir.File("bad.yaml"), text);
  ExpectOneLineError(RunOmokage({"check", dir.File("bad.yaml")}, dir),
                     dir.File("bad.yaml") + ":14:13: 'neutral-0.pts' has 12 points");
}

TEST(CliCheck, CoplanarStablePointsAreLocatedAtTheManifest) {
  TempDir dir("cli-check");
  ExactActorSpec spec;
  spec.flat_stable = true;
  const ExactActor actor(spec, dir.path());
  ExpectOneLineError(RunOmokage({"check", actor.manifest()}, dir), actor.manifest() + ":5:");
}

TEST(CliCheck, IdenticalViewsAreAnError) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{}, dir.path());
  std::string text = actor.ManifestText();
  text.replace(text.find("points: neutral-1.pts"), 21, "points: neutral-0.pts");
  WriteText(dir.File("same.yaml"), text);
  ExpectOneLineError(RunOmokage({"check", dir.File("same.yaml")}, dir), dir.File("same.yaml") + ":");
}

TEST(CliCheck, FormatErrorsListTheKnownFormats) {
  TempDir dir("cli-check");
  WriteText(dir.File("a.yaml"), "format: omokage-actor/9\nname: x\n");
  ExpectOneLineError(RunOmokage({"check", dir.File("a.yaml")}, dir),
                     ":1:9: unknown format 'omokage-actor/9'; check reads omokage-actor/1");
  WriteText(dir.File("b.yaml"), "name: x\n");
  ExpectOneLineError(RunOmokage({"check", dir.File("b.yaml")}, dir), "omokage-timeline/1");
  WriteText(dir.File("c.yaml"), "format: [omokage-actor/1\n");
  ExpectOneLineError(RunOmokage({"check", dir.File("c.yaml")}, dir), "not valid YAML");
  ExpectOneLineError(RunOmokage({"check", dir.File("none.yaml")}, dir), "none.yaml: no such file");
  std::filesystem::create_directory(dir.File("folder.yaml"));
  ExpectOneLineError(RunOmokage({"check", dir.File("folder.yaml")}, dir),
                     "folder.yaml: is a folder, not a file");
  ExpectOneLineError(RunOmokage({"render", dir.File("folder.yaml")}, dir),
                     "folder.yaml: is a folder, not a file");
  ExpectOneLineError(RunOmokage({"check"}, dir), "give a file to check");
  ExpectOneLineError(RunOmokage({"check", "--frobnicate", dir.File("a.yaml")}, dir),
                     "unknown option '--frobnicate'");
}

// Allowed but likely unmeant: an easing that turns the head past 90 degrees. The
// timeline is ok, with a warning naming the frames that show no face.
TEST(CliCheck, FramesThatShowNoFaceAreAWarning) {
  TempDir dir("cli-check");
  WriteText(dir.File("t.yaml"),
            "format: omokage-timeline/1\nactor: builtin:synthetic\n"
            "video: {width: 64, height: 64, fps: 10}\nkeyframes:\n"
            "  - {time: 0, yaw: -30, ease: 'cubic-bezier(0.5, -10, 0.5, 10)'}\n"
            "  - {time: 2, yaw: 30}\n");
  const auto run = RunOmokage({"check", dir.File("t.yaml")}, dir);
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "ok: timeline " + dir.File("t.yaml") + "\n");
  EXPECT_NE(
      run.err.find("omokage: warning: " + dir.File("t.yaml") + ": frames 2-8 (0.200-0.800 s)"),
      std::string::npos)
      << run.err;
}

TEST(CliCheck, SeveralFilesStopAtTheFirstBadOne) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{}, dir.path());
  WriteText(dir.File("bad.yaml"), "format: omokage-actor/1\npoints: 12\n");
  const auto run = RunOmokage({"check", actor.manifest(), dir.File("bad.yaml"), actor.manifest()}, dir);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.out, "ok: actor exact, 4 views, 2 expressions, 12 points\n");
  EXPECT_NE(run.err.find("bad.yaml:1:1: missing key 'stable'"), std::string::npos) << run.err;
}

TEST(CliCheck, Help) {
  TempDir dir("cli-check");
  const auto run = RunOmokage({"check", "--help"}, dir);
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("usage: omokage check FILE.yaml"), std::string::npos);
}

}  // namespace
}  // namespace omokage
