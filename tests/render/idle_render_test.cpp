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
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + Path("whole.mp4") + " --data " +
                       Path("whole.jsonl") + " --quiet")
                .status,
            0);
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + Path("piece.mp4") +
                       " --frames 20:30 --data " + Path("piece.jsonl") + " --quiet")
                .status,
            0);
  const std::vector<std::string> whole = Lines(Path("whole.jsonl"));
  const std::vector<std::string> piece = Lines(Path("piece.jsonl"));
  ASSERT_EQ(whole.size(), 1u + 36u);  // header, 3 s at 12 fps
  ASSERT_EQ(piece.size(), 1u + 10u);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(piece[1 + k], whole[1 + 20 + k]) << "frame " << 20 + k;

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

}  // namespace
}  // namespace omokage
