// Idle motion as rendered: videos of one seed are the same bytes, the data file writes
// the pose each frame was drawn at, `--frames` pieces, stills and `check` see the motion
// of the whole video, and bad `idle:` values stop every command with a located error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "render/frame_renderer.h"
#include "render/render_video.h"
#include "render/turned_away.h"
#include "render_cli.h"
#include "speech/nods.h"
#include "timeline/timeline.h"
#include "util/image_file.h"

namespace omokage {
namespace {

using testing::Bytes;
using testing::JsonNumberAt;
using testing::JsonPoints;
using testing::Lines;
using IdleRender = testing::RenderCliFixture;
using testing::CommandResult;
using testing::RunOmokage;

// A head held still by its keyframes: whatever moves is idle motion.
std::string Held(const std::string& idle) {
  return "format: omokage-timeline/1\nactor: builtin:synthetic\n"
         "video: {width: 160, height: 160, fps: 12, preset: veryfast}\nduration: 3\n" +
         idle + "\nkeyframes:\n  - {time: 0, yaw: 10, pitch: 4, expression: {neutral: 1}}\n";
}

TEST_F(IdleRender, ASeedRendersTheSameBytesTwiceAndAnotherSeedOthers) {
  const std::string seven = Write("seven.yaml", Held("idle: {amount: 2, seed: 7}"));
  const std::string eight = Write("eight.yaml", Held("idle: {amount: 2, seed: 8}"));
  for (const auto& [timeline, out] : std::vector<std::pair<std::string, std::string>>{
           {seven, "a.mp4"}, {seven, "b.mp4"}, {eight, "c.mp4"}}) {
    const CommandResult r = RunOmokage("render " + timeline + " -o " + Path(out) + " --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const std::string a = Bytes(Path("a.mp4")), b = Bytes(Path("b.mp4")), c = Bytes(Path("c.mp4"));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "two renders of one seed differ (" << a.size() << " and " << b.size()
                      << " bytes)";
  EXPECT_FALSE(a == c) << "seeds 7 and 8 render the same video";
}

TEST_F(IdleRender, DataWritesThePoseDrawnAndPiecesAndStillsAgreeWithTheWhole) {
  const std::string timeline = Write("t.yaml", Held("idle: {amount: 3, seed: 2}"));
  const std::vector<std::string> whole = DataOfWholeMatchingPiece(timeline, 20, 30);
  ASSERT_EQ(whole.size(), 1u + 36u);  // header, 3 s at 12 fps

  // The pose written is the keyframes' plus the idle motion, and the points written (the
  // engine's, as drawn) are those of that pose, not of the keyframes'.
  const Timeline with_idle = LoadTimeline(timeline);
  Timeline without = with_idle;
  without.idle.amount = 0;
  const FrameRenderer moving(with_idle), held(without);
  double widest_yaw = 0, widest_move = 0;
  for (int frame = 0; frame < 36; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const std::string& row = whole[1 + frame];
    const IdleOffset idle = moving.sampler().IdleAt(with_idle.FrameTime(frame));
    EXPECT_NEAR(JsonNumberAt(row, "yaw"), 10 + idle.yaw, 1e-7);  // ten significant digits
    EXPECT_NEAR(JsonNumberAt(row, "pitch"), 4 + idle.pitch, 1e-7);
    EXPECT_NEAR(JsonNumberAt(row, "roll"), idle.roll, 1e-7);
    widest_yaw = std::max(widest_yaw, std::abs(JsonNumberAt(row, "yaw") - 10));
    const Eigen::MatrixX2d written = JsonPoints(row);
    const Eigen::MatrixX2d drawn = moving.engine().Points(moving.RequestAt(frame, 1));
    const Eigen::MatrixX2d keyframed = held.engine().Points(held.RequestAt(frame, 1));
    ASSERT_EQ(written.rows(), drawn.rows());
    EXPECT_LT((written - drawn).cwiseAbs().maxCoeff(), 1e-5);  // ten significant digits
    widest_move = std::max(widest_move, (drawn - keyframed).rowwise().norm().maxCoeff());
  }
  EXPECT_GT(widest_yaw, 1.0);
  EXPECT_GT(widest_move, 1.0) << "the idle motion moves the drawn points by a pixel or more";

  // A still at a frame's time is that frame, drawn at the idle pose, not the keyframes'.
  const CommandResult r = RunOmokage("still " + timeline + " --time 1.25 -o " + Path("still.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat still = ReadImageFile(Path("still.png"));
  const cv::Mat frame15 = moving.Render(15, 1).clone();
  ASSERT_EQ(still.size(), frame15.size());
  EXPECT_EQ(cv::norm(still, frame15, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(still, held.Render(15, 1), cv::NORM_INF), 0);
}

TEST_F(IdleRender, CheckAndRenderNameTheSameFramesSwayedPastNinetyDegrees) {
  // Held at 89 degrees, the keyframes alone never look away; swayed by up to 9 degrees,
  // some frames do, and check, render and the in-process scan name the same ones.
  const std::string body =
      "format: omokage-timeline/1\nactor: builtin:synthetic\n"
      "video: {width: 64, height: 64, fps: 10, preset: ultrafast}\nduration: 6\n"
      "keyframes:\n  - {time: 0, yaw: 89}\n";
  const std::string swayed = Write("swayed.yaml", body + "idle: {amount: 5, seed: 1}\n");
  const std::string still = Write("still.yaml", body + "idle: off\n");
  const Timeline timeline = LoadTimeline(swayed);
  const FrameRenderer frames(timeline);
  const std::vector<std::string> expected =
      TurnedAwayFrames(frames, 0, VideoLengthOf(frames).FrameCount());
  ASSERT_FALSE(expected.empty());
  const CommandResult check = RunOmokage("check " + swayed);
  const CommandResult render = RunOmokage("render " + swayed + " -o " + Path("s.mp4") + " --quiet");
  EXPECT_EQ(check.status, 0) << check.err;
  EXPECT_EQ(render.status, 0) << render.err;
  for (const std::string& line : expected) {
    EXPECT_NE(check.err.find(line), std::string::npos) << "check does not say: " << line;
    EXPECT_NE(render.err.find(line), std::string::npos) << "render does not say: " << line;
  }
  const CommandResult quiet = RunOmokage("check " + still);
  EXPECT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("looks away"), std::string::npos) << quiet.err;
}

TEST_F(IdleRender, BadIdleValuesStopEveryCommandWithALocatedError) {
  const struct {
    std::string idle;
    std::string where;
    std::string words;
  } cases[] = {
      {"idle: {amount: -1}", ":5:16: ", "it must be between 0 and 5"},
      {"idle: {amount: .NaN}", ":5:16: ", "is NaN; give a finite number"},
      {"idle: {amount: 1e9}", ":5:16: ", "it must be between 0 and 5"},
      {"idle: {amonut: 1}", ":5:8: ", "did you mean 'amount'"},
      {"idle: {seed: 2.5}", ":5:14: ", "idle seed must be a whole number"},
      {"idle: yes please", ":5:7: ", "idle is `on`, `off`"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.idle);
    const std::string timeline = Write("bad.yaml", Held(c.idle));
    for (const std::string& command :
         {"check " + timeline, "render " + timeline + " -o " + Path("bad.mp4") + " --quiet",
          "still " + timeline + " --time 0 -o " + Path("bad.png")}) {
      const CommandResult r = RunOmokage(command);
      EXPECT_EQ(r.status, 2) << command << ": " << r.err;
      EXPECT_EQ(r.err.rfind("omokage: error: " + timeline + c.where, 0), 0u) << r.err;
      EXPECT_NE(r.err.find(c.words), std::string::npos) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_TRUE(Files().empty()) << "a refused timeline wrote something";
  }
}

// With `nods: true` a speaking head dips on its stressed syllables: only while it speaks,
// never deeper than the stated nod, the frames' data carrying the pitch drawn, and a
// piece nodding as the whole does.
TEST_F(IdleRender, NodsDipTheHeadOnStressedSyllablesWhileItSpeaks) {
  const auto speaking = [](const std::string& nods) {
    return "format: omokage-timeline/1\nactor: builtin:synthetic\n"
           "video: {width: 96, height: 96, fps: 30, preset: veryfast}\nduration: 4.5\n"
           "idle: {amount: 1, seed: 2" +
           nods +
           "}\nkeyframes:\n  - {time: 0, yaw: 5, expression: {neutral: 1}}\n"
           "speech:\n  - {time: 0.5, text: \"Hello, I am a virtual actor, and I nod as I "
           "speak.\", voice: en}\n";
  };
  const std::string timeline = Write("nods.yaml", speaking(", nods: true"));
  const Timeline with_nods = LoadTimeline(timeline);
  const Timeline without = LoadTimeline(Write("still.yaml", speaking("")));
  const FrameRenderer nodding(with_nods), steady(without);
  ASSERT_NE(nodding.speech(), nullptr);
  const double speech_end = nodding.speech()->end_time;
  double deepest = 0;
  int dips = 0;
  bool in_dip = false;
  for (int frame = 0; frame < 135; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const double t = with_nods.FrameTime(frame);
    const double nod = nodding.StateAt(frame).pose.pitch - steady.StateAt(frame).pose.pitch;
    EXPECT_LE(nod, 1e-12) << "a nod tips the head down";
    EXPECT_GE(nod, -kNodDegrees - 1e-9);
    if (t < 0.4 || t > speech_end + kNodSeconds) {
      EXPECT_EQ(nod, 0) << "a nod without speech";
    }
    deepest = std::min(deepest, nod);
    if (nod < -1e-9 && !in_dip) ++dips;
    in_dip = nod < -1e-9;
  }
  EXPECT_LT(deepest, -0.9 * kNodDegrees);
  EXPECT_GE(dips, 2) << "a sentence of a dozen syllables stresses more than one";
  EXPECT_LE(dips, 8) << "not every syllable is stressed";

  const std::vector<std::string> whole = DataOfWholeMatchingPiece(timeline, 40, 60);
  ASSERT_EQ(whole.size(), 1u + 135u);
  for (int frame = 0; frame < 135; ++frame) {
    EXPECT_NEAR(JsonNumberAt(whole[1 + frame], "pitch"), nodding.StateAt(frame).pose.pitch, 1e-6)
        << "frame " << frame;
  }
}

}  // namespace
}  // namespace omokage
