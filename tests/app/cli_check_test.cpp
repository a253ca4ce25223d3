// `omokage check` through the real binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"

namespace omokage {
namespace {

using testing::ExactActor;
using testing::ExactActorSpec;
using testing::ExpectOneLineError;
using testing::RunOmokageArgs;
using testing::TempDir;
using testing::WriteText;

std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(CliCheck, AGoodActorIsOk) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{12, {"neutral", "smiling", "angry"}, 2, 5}, dir.path());
  const auto run = RunOmokageArgs({"check", actor.manifest()});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(FirstLine(run.out), "ok: actor exact, 6 views, 3 expressions, 12 points");
  EXPECT_TRUE(run.err.empty()) << run.err;
}

TEST(CliCheck, AnActorWithoutReferenceIsOk) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{12, {"neutral"}, 3, 6, false}, dir.path());
  const auto run = RunOmokageArgs({"check", actor.manifest()});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(FirstLine(run.out), "ok: actor exact, 3 views, 1 expressions, 12 points");
}

// What a line of the listing says about one photo.
struct ListedView {
  std::string file, expression;
  Pose pose;
};

std::vector<ListedView> ListedViews(const std::string& out) {
  std::vector<ListedView> views;
  for (const std::string& line : Lines(out)) {
    std::istringstream in(line);
    ListedView v;
    std::string yaw, pitch, roll;
    if (in >> v.file >> v.expression >> yaw >> v.pose.yaw >> pitch >> v.pose.pitch >> roll >>
            v.pose.roll &&
        yaw == "yaw" && pitch == "pitch" && roll == "roll") {
      views.push_back(v);
    }
  }
  return views;
}

// Each photo on a line of its own, in manifest order, columns aligned, then the line on
// where the reference comes from.
TEST(CliCheck, ListsEveryPhotoInAlignedColumns) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{12, {"neutral", "smiling", "angry"}, 2, 5}, dir.path());
  const auto run = RunOmokageArgs({"check", actor.manifest()});
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> lines = Lines(run.out);
  ASSERT_EQ(lines.size(), 1u + 6u + 1u) << run.out;
  const std::vector<std::string> files = {"neutral-0.png", "neutral-1.png", "smiling-0.png",
                                          "smiling-1.png", "angry-0.png",   "angry-1.png"};
  for (size_t v = 0; v < files.size(); ++v) {
    const std::string& line = lines[1 + v];
    EXPECT_EQ(line.rfind("  " + files[v] + " ", 0), 0u) << line;
    // The same columns on every line: the angles' words start at the same places.
    for (const char* word : {" yaw ", " pitch ", " roll "}) {
      EXPECT_EQ(line.find(word), lines[1].find(word)) << line << "\n" << lines[1];
    }
    EXPECT_EQ(line.size(), lines[1].size()) << line;
  }
  const std::vector<ListedView> listed = ListedViews(run.out);
  ASSERT_EQ(listed.size(), files.size());
  for (size_t v = 0; v < files.size(); ++v) {
    EXPECT_EQ(listed[v].file, files[v]);
    EXPECT_EQ(listed[v].expression, files[v].substr(0, files[v].find('-')));
  }
  EXPECT_EQ(lines.back(), "  3D reference of the stable points: given in the manifest");
}

// The largest difference of the listed angles from the poses the photos were taken at.
double LargestAngleError(const std::vector<ListedView>& listed, const std::vector<Pose>& truth) {
  double largest = 0;
  for (size_t v = 0; v < listed.size() && v < truth.size(); ++v) {
    largest = std::max({largest, std::abs(listed[v].pose.yaw - truth[v].yaw),
                        std::abs(listed[v].pose.pitch - truth[v].pitch),
                        std::abs(listed[v].pose.roll - truth[v].roll)});
  }
  return largest;
}

// The listing shows one decimal; the synthetic actor's exact reference makes the
// estimated directions right to well under that.
constexpr double kListedAngleTolerance = 0.051;  // degrees

// The synthetic actor as `actor synth --out` writes it, given as its folder: every
// expression at yaw -30/pitch 5 (the "-0" photo) and yaw 30/pitch -5 (the "-1" photo),
// neutral straight ahead at pitch -25 and 25 ("neutral-2", "neutral-3"), and the eyes
// turned straight ahead ("eyes_left-2", ...).
TEST(CliCheck, SyntheticActorPhotosAreListedAtTheirDirections) {
  TempDir dir("cli-check");
  const auto synth = RunOmokageArgs({"actor", "synth", "--out", dir.File("synthetic")});
  ASSERT_EQ(synth.status, 0) << synth.err;
  const auto run = RunOmokageArgs({"check", dir.File("synthetic")});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(FirstLine(run.out), "ok: actor synthetic, 44 views, 19 expressions, 437 points");
  const std::vector<ListedView> listed = ListedViews(run.out);
  ASSERT_EQ(listed.size(), 44u) << run.out;
  const std::vector<Pose> directions = {{-30, 5, 0}, {30, -5, 0}, {0, -25, 0}, {0, 25, 0}};
  std::vector<Pose> truth;
  for (const ListedView& v : listed) {
    const size_t dash = v.file.rfind('-');
    ASSERT_NE(dash, std::string::npos) << v.file;
    EXPECT_EQ(v.file.substr(0, dash), v.expression);
    const int nth = std::atoi(v.file.c_str() + dash + 1);
    const bool eyes = v.expression.rfind("eyes_", 0) == 0;
    ASSERT_LT(nth, v.expression == "neutral" ? 4 : eyes ? 3 : 2) << v.file;
    EXPECT_EQ(v.file, v.expression + "-" + std::to_string(nth) + ".png");
    truth.push_back(eyes && nth == 2 ? Pose{0, 0, 0} : directions[nth]);
  }
  const double error = LargestAngleError(listed, truth);
  std::printf("  synthetic actor: largest listed angle error %.3f degrees\n", error);
  EXPECT_LE(error, kListedAngleTolerance) << run.out;
  EXPECT_EQ(Lines(run.out).back(), "  3D reference of the stable points: given in the manifest");
}

// The manifest without its `reference` block, for the estimated case.
std::string WithoutReference(const std::string& manifest) {
  std::string kept;
  bool in_reference = false;
  for (const std::string& line : Lines(manifest)) {
    if (line.rfind("reference:", 0) == 0) {
      in_reference = true;
      continue;
    }
    if (in_reference && !line.empty() && line[0] == ' ') continue;
    in_reference = false;
    kept += line + "\n";
  }
  return kept;
}

// Photos from three directions (one frontal, one with roll), with and without the
// manifest's reference: given, the angles are the photos' own; estimated, they are
// relative to the first photo, here the frontal one, so the same.
TEST(CliCheck, DirectionsWithGivenAndEstimatedReference) {
  TempDir dir("cli-check");
  const std::vector<Pose> truth = {{0, 0, 0}, {-25, 10, 6}, {20, -8, -4}};
  std::string views;
  for (const Pose& p : truth) {
    views += (views.empty() ? "neutral:" : ",neutral:") + std::to_string(p.yaw) + ":" +
             std::to_string(p.pitch) + ":" + std::to_string(p.roll);
  }
  const auto synth = RunOmokageArgs(
      {"actor", "synth", "--out", dir.File("three"), "--size", "256", "--views", views});
  ASSERT_EQ(synth.status, 0) << synth.err;
  const auto given = RunOmokageArgs({"check", dir.File("three/actor.yaml")});
  ASSERT_EQ(given.status, 0) << given.err;
  ASSERT_EQ(ListedViews(given.out).size(), 3u) << given.out;
  const double given_error = LargestAngleError(ListedViews(given.out), truth);
  EXPECT_LE(given_error, kListedAngleTolerance) << given.out;

  const std::string manifest = testing::ReadText(dir.File("three/actor.yaml"));
  ASSERT_NE(manifest.find("reference:"), std::string::npos);
  WriteText(dir.File("three/estimated.yaml"), WithoutReference(manifest));
  const auto estimated = RunOmokageArgs({"check", dir.File("three/estimated.yaml")});
  ASSERT_EQ(estimated.status, 0) << estimated.err;
  ASSERT_EQ(ListedViews(estimated.out).size(), 3u) << estimated.out;
  const double estimated_error = LargestAngleError(ListedViews(estimated.out), truth);
  std::printf(
      "  three directions: largest listed angle error %.3f (reference given), %.3f "
      "(estimated) degrees\n",
      given_error, estimated_error);
  EXPECT_LE(estimated_error, kListedAngleTolerance) << estimated.out;
  EXPECT_NE(Lines(estimated.out).back().find("estimated from the photos"), std::string::npos)
      << estimated.out;
  EXPECT_NE(Lines(estimated.out).back().find("relative to the first photo"), std::string::npos);
}

TEST(CliCheck, AnActorFolderIsItsManifest) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{}, dir.path() / "actor");
  const auto by_file = RunOmokageArgs({"check", actor.manifest()});
  ASSERT_EQ(by_file.status, 0) << by_file.err;
  for (const std::string& folder : {dir.File("actor"), dir.File("actor") + "/"}) {
    const auto by_folder = RunOmokageArgs({"check", folder});
    EXPECT_EQ(by_folder.status, 0) << by_folder.err;
    EXPECT_EQ(by_folder.out, by_file.out);
  }
  std::filesystem::create_directory(dir.File("empty"));
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("empty")}),
                     dir.File("empty") + ": is a folder without actor.yaml");
}

TEST(CliCheck, ManifestErrorsAreLocated) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{}, dir.path());
  std::string text = actor.ManifestText();
  text.replace(text.find("points: 12"), 10, "points: 13");
  WriteText(dir.File("bad.yaml"), text);
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("bad.yaml")}),
                     dir.File("bad.yaml") + ":14:13: 'neutral-0.pts' has 12 points");
}

TEST(CliCheck, CoplanarStablePointsAreLocatedAtTheManifest) {
  TempDir dir("cli-check");
  ExactActorSpec spec;
  spec.flat_stable = true;
  const ExactActor actor(spec, dir.path());
  ExpectOneLineError(RunOmokageArgs({"check", actor.manifest()}), actor.manifest() + ":5:");
}

TEST(CliCheck, IdenticalViewsAreAnError) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{}, dir.path());
  std::string text = actor.ManifestText();
  text.replace(text.find("points: neutral-1.pts"), 21, "points: neutral-0.pts");
  WriteText(dir.File("same.yaml"), text);
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("same.yaml")}), dir.File("same.yaml") + ":");
}

TEST(CliCheck, FormatErrorsListTheKnownFormats) {
  TempDir dir("cli-check");
  WriteText(dir.File("a.yaml"), "format: omokage-actor/9\nname: x\n");
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("a.yaml")}),
                     ":1:9: unknown format 'omokage-actor/9'; check reads omokage-actor/1");
  WriteText(dir.File("b.yaml"), "name: x\n");
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("b.yaml")}), "omokage-timeline/1");
  WriteText(dir.File("c.yaml"), "format: [omokage-actor/1\n");
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("c.yaml")}), "not valid YAML");
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("none.yaml")}), "none.yaml: no such file");
  std::filesystem::create_directory(dir.File("folder.yaml"));
  ExpectOneLineError(RunOmokageArgs({"check", dir.File("folder.yaml")}),
                     "folder.yaml: is a folder without actor.yaml");
  ExpectOneLineError(RunOmokageArgs({"render", dir.File("folder.yaml")}),
                     "folder.yaml: is a folder, not a file");
  ExpectOneLineError(RunOmokageArgs({"check"}), "give a file to check");
  ExpectOneLineError(RunOmokageArgs({"check", "--frobnicate", dir.File("a.yaml")}),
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
  const auto run = RunOmokageArgs({"check", dir.File("t.yaml")});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "ok: timeline " + dir.File("t.yaml") + ", 20 frames at 10 fps (2 s)\n");
  EXPECT_NE(
      run.err.find("omokage: warning: " + dir.File("t.yaml") + ": frames 2-8 (0.200-0.800 s)"),
      std::string::npos)
      << run.err;
}

TEST(CliCheck, SeveralFilesStopAtTheFirstBadOne) {
  TempDir dir("cli-check");
  const ExactActor actor(ExactActorSpec{}, dir.path());
  WriteText(dir.File("bad.yaml"), "format: omokage-actor/1\npoints: 12\n");
  const auto run =
      RunOmokageArgs({"check", actor.manifest(), dir.File("bad.yaml"), actor.manifest()});
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(FirstLine(run.out), "ok: actor exact, 4 views, 2 expressions, 12 points");
  EXPECT_EQ(run.out.find("ok:", 1), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("bad.yaml:1:1: missing key 'stable'"), std::string::npos) << run.err;
}

TEST(CliCheck, Help) {
  TempDir dir("cli-check");
  const auto run = RunOmokageArgs({"check", "--help"});
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("usage: omokage check FILE.yaml"), std::string::npos);
}

}  // namespace
}  // namespace omokage
