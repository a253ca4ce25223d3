// `omokage render SWEEP.yaml`: every variation to its own video and data file and a
// manifest of what each got; the same bytes again, with any --jobs, or one variation
// alone; bad sweeps refused before anything is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "../video/mp4_probe.h"
#include "render_cli.h"
#include "timeline/idle_motion.h"

namespace omokage {
namespace {

using testing::Bytes;
using testing::JsonNumberAt;
using testing::Lines;
using SweepCliTest = testing::RenderCliFixture;
using testing::CommandResult;
using testing::RunOmokage;

// The timeline of every variation; the sweep varies where the head turns to, the
// expression it turns with and the line it speaks.
const char kTimeline[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 64, height: 64, fps: 10, preset: ultrafast}
duration: 0.5
keyframes:
  - {time: 0, yaw: 0, expression: {neutral: 1}}
  - {time: 0.4, yaw: 10, expression: {smiling: 1}}
speech:
  - {time: 0.05, text: "Hi", voice: en}
)";

const char kSweep[] = R"(sweep:
  count: 3
  seed: 11
  variables:
    turn: {path: keyframes.1.yaw, range: [-25, 25]}
    mood: {path: keyframes.1.expression, list: [{angry: 1}, {surprised: 1}]}
    line: {path: speech.0.text, list: ["Hi", "Oh no"]}
)";

TEST_F(SweepCliTest, EveryVariationGetsItsVideoAndDataAndTheManifestListsThem) {
  const std::string sweep = Write("s.yaml", std::string(kTimeline) + kSweep);
  const CommandResult r = RunOmokage("render " + sweep + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> manifest = Lines(Path("s/manifest.jsonl"));
  ASSERT_EQ(manifest.size(), 4u);
  EXPECT_NE(manifest[0].find("\"format\": \"omokage-sweep-manifest/1\""), std::string::npos);
  EXPECT_NE(manifest[0].find("\"variables\": [\"turn\", \"mood\", \"line\"]"), std::string::npos);
  for (int k = 0; k < 3; ++k) {
    const std::string& row = manifest[k + 1];
    const std::string name = "00" + std::to_string(k);
    EXPECT_NE(row.find("\"variation\": " + std::to_string(k) + ", \"video\": \"" + name +
                       ".mp4\", \"data\": \"" + name + ".jsonl\""),
              std::string::npos)
        << row;
    const double turn = JsonNumberAt(row, "turn");
    EXPECT_GE(turn, -25);
    EXPECT_LE(turn, 25);
    const testing::ProbedVideo video = testing::ProbeVideo(Path("s/" + name + ".mp4"));
    EXPECT_EQ(video.frames.size(), 5u);
    EXPECT_EQ(video.width, 64);
    EXPECT_EQ(video.streams, testing::kVideoVoiceAndSubtitles);
    // The data's last frame, at the second keyframe, shows the variation's turn, with
    // the default idle motion (seed 0, amount 1) on top.
    const std::vector<std::string> data = Lines(Path("s/" + name + ".jsonl"));
    ASSERT_EQ(data.size(), 6u) << "a header and five frames";
    EXPECT_NEAR(JsonNumberAt(data.back(), "yaw"), turn + IdleMotion(0, 1).At(0.4).yaw, 1e-6);
    const bool angry = row.find("\"mood\": {\"angry\": 1}") != std::string::npos;
    EXPECT_TRUE(angry || row.find("\"mood\": {\"surprised\": 1}") != std::string::npos) << row;
    EXPECT_GT(JsonNumberAt(data.back(), angry ? "angry" : "surprised"), 0.1) << data.back();
  }
}

// A variation is the timeline it describes: rendered as a plain timeline with its
// values, the video has the same bytes.
TEST_F(SweepCliTest, AVariationIsItsTimelineRenderedAlone) {
  const std::string sweep = Write("s.yaml", std::string(kTimeline) + kSweep);
  ASSERT_EQ(RunOmokage("render " + sweep + " --quiet --variation 1 -o " + Path("v/%d.mp4")).status,
            0);
  EXPECT_FALSE(std::filesystem::exists(Path("v/manifest.jsonl"))) << "one variation: no manifest";
  ASSERT_EQ(
      RunOmokage("render " + sweep + " --quiet --manifest-only -o " + Path("v/%d.mp4")).status, 0);
  EXPECT_FALSE(std::filesystem::exists(Path("v/0.mp4"))) << "--manifest-only renders nothing";
  const std::string row = Lines(Path("v/manifest.jsonl")).at(2);
  std::ostringstream plain;
  plain << "format: omokage-timeline/1\nactor: builtin:synthetic\n"
           "video: {width: 64, height: 64, fps: 10, preset: ultrafast}\nduration: 0.5\n"
           "keyframes:\n  - {time: 0, yaw: 0, expression: {neutral: 1}}\n"
        << "  - {time: 0.4, yaw: "
        << row.substr(row.find("\"turn\": ") + 8,
                      row.find(", \"mood\"") - row.find("\"turn\": ") - 8)
        << ", expression: {" << (row.find("\"angry\"") != std::string::npos ? "angry" : "surprised")
        << ": 1}}\n"
        << "speech:\n  - {time: 0.05, text: \""
        << (row.find("\"line\": \"Hi\"") != std::string::npos ? "Hi" : "Oh no")
        << "\", voice: en}\n";
  const std::string timeline = Write("plain.yaml", plain.str());
  ASSERT_EQ(RunOmokage("render " + timeline + " --quiet -o " + Path("plain.mp4")).status, 0);
  const std::string alone = Bytes(Path("v/1.mp4"));
  ASSERT_GT(alone.size(), 1000u);
  EXPECT_TRUE(alone == Bytes(Path("plain.mp4"))) << plain.str();
}

TEST_F(SweepCliTest, RerunsWithAnyJobsGiveTheSameBytes) {
  const std::string sweep = Write("s.yaml", std::string(kTimeline) + kSweep);
  ASSERT_EQ(RunOmokage("render " + sweep + " --quiet -o " + Path("a/%03d.mp4")).status, 0);
  const CommandResult r =
      RunOmokage("render " + sweep + " --quiet --jobs 3 -o " + Path("b/%03d.mp4") + " --manifest " +
                 Path("b/manifest.jsonl"));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name :
       {"000.mp4", "001.mp4", "002.mp4", "000.jsonl", "002.jsonl", "manifest.jsonl"}) {
    const std::string a = Bytes(Path(std::string("a/") + name));
    ASSERT_GT(a.size(), 100u) << name;
    EXPECT_TRUE(a == Bytes(Path(std::string("b/") + name))) << name << " differs";
  }
}

// One worker renders the variations one after another; libx264 reads memory it has not
// written in a video's first frame, which made the later ones' bytes differ from those
// rendered alone at this size (docs/sweeps.md#cost).
TEST_F(SweepCliTest, AWorkersLaterVideosAreTheirVariationsRenderedAlone) {
  const std::string sweep = Write("s.yaml", R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 480, height: 480, fps: 30}
duration: 1
smooth: true
keyframes:
  - {time: 0, yaw: 0, expression: {neutral: 1}}
  - {time: 0.5, yaw: 20, pitch: 5, expression: {smiling: 1}}
  - {time: 1, yaw: -20, pitch: -5, expression: {neutral: 1}}
speech:
  - {time: 0.1, text: "Hello there.", voice: en}
sweep:
  count: 3
  seed: 1
  variables:
    amplitude: {paths: [keyframes.1.yaw, -keyframes.2.yaw], range: [5, 30]}
    mood: {path: keyframes.1.expression, list: [{angry: 1}, {surprised: 1}]}
)");
  ASSERT_EQ(RunOmokage("render " + sweep + " --quiet --jobs 1 -o " + Path("one/%d.mp4")).status, 0);
  ASSERT_EQ(
      RunOmokage("render " + sweep + " --quiet --variation 2 -o " + Path("alone/%d.mp4")).status,
      0);
  const std::string third = Bytes(Path("one/2.mp4"));
  ASSERT_GT(third.size(), 1000u);
  EXPECT_TRUE(third == Bytes(Path("alone/2.mp4"))) << "the worker's third video differs";
}

TEST_F(SweepCliTest, AManifestInCsvNamesEachValue) {
  const std::string sweep = Write("s.yaml", std::string(kTimeline) + kSweep);
  ASSERT_EQ(RunOmokage("render " + sweep + " --manifest-only --manifest " + Path("m.csv")).status,
            0);
  const std::vector<std::string> rows = Lines(Path("m.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], "variation,video,data,turn,mood,line");
  EXPECT_EQ(rows[1].rfind("0,\"s/000.mp4\",\"s/000.jsonl\",\"", 0), 0u) << rows[1];
  EXPECT_NE(rows[1].find(",\"{"), std::string::npos) << "the expression as YAML: " << rows[1];
}

// Refused before any work: exit 2, one located line, nothing written.
TEST_F(SweepCliTest, BadSweepsWriteNothing) {
  const struct {
    const char* sweep;
    const char* options;
    const char* message;
  } cases[] = {
      {"sweep:\n  count: 2\n  variables:\n    t: {path: keyframes.1.yow, list: [1]}\n", "",
       "s.yaml:13:15: path 'keyframes.1.yow': keyframes[1] has no 'yow'; did you mean 'yaw'?"},
      {"sweep:\n  count: 2\n  variables:\n    t: {path: keyframes.1.yaw, list: []}\n", "",
       "s.yaml:13:38: variable 't' has an empty list"},
      {"sweep:\n  count: 20000\n  variables:\n    t: {path: keyframes.1.yaw, list: [1]}\n", "",
       "s.yaml:11:10: count 20000 is more than the 10000 variations"},
      {"sweep:\n  count: 2\n  variables:\n    t: {path: keyframes.1.yaw, list: [1, 100]}\n", "",
       "s.yaml:13:42: yaw is 100"},
      {kSweep, "--variation 3", "--variation 3 is not one of the sweep's 3 variations"},
      {kSweep, "--jobs 0", "--jobs wants 1..8"},
      {kSweep, "--frames 0:2", "--frames cuts one video"},
      {kSweep,
       "-o "
       "out.mp4",
       "needs its number"},
  };
  for (const auto& c : cases) {
    const std::string sweep = Write("s.yaml", std::string(kTimeline) + c.sweep);
    const CommandResult r = RunOmokage("render " + sweep + " " + c.options);
    EXPECT_EQ(r.status, 2) << c.message;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(Files().empty()) << c.message << ": " << Files().front();
  }
}

TEST_F(SweepCliTest, SweepOptionsOnAPlainTimelineAreRefused) {
  const std::string timeline = Write("t.yaml", kTimeline);
  const CommandResult r = RunOmokage("render " + timeline + " --jobs 2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--jobs is for a sweep"), std::string::npos) << r.err;
  EXPECT_TRUE(Files().empty());
}

}  // namespace
}  // namespace omokage
