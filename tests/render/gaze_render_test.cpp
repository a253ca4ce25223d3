// A timeline's gaze through the real render: the data rows say where the eyes looked,
// `camera` keeps them on the lens as the head turns, and the synthetic actor's irises
// are drawn where its true ones are; an actor without photos of its eyes turned says so.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "render_cli.h"
#include "timeline/idle_motion.h"

namespace omokage {
namespace {

using GazeRender = testing::RenderCliFixture;
using testing::CommandResult;
using testing::JsonNumberAt;
using testing::JsonPoints;
using testing::Lines;
using testing::RunOmokage;

// The synthetic actor's iris centres (tests/quality/gaze_quality_test.cpp).
constexpr int kIrisCentres[] = {92, 97};

// The row's "gaze": [yaw, pitch].
Eigen::Vector2d GazeOf(const std::string& row) {
  const size_t at = row.find("\"gaze\": [");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no gaze in " << row.substr(0, 80);
    return {};
  }
  size_t used = 0;
  const double yaw = std::stod(row.substr(at + 9), &used);
  const double pitch = std::stod(row.substr(at + 9 + used + 1));
  return {yaw, pitch};
}

std::string Turning(const std::string& actor, const std::string& gaze) {
  return "format: omokage-timeline/1\nactor: " + actor +
         "\nvideo: {width: 256, height: 256, fps: 5, preset: veryfast}\nduration: 2\n"
         "blink: off\nkeyframes:\n"
         "  - {time: 0, yaw: -20, pitch: 8, expression: {neutral: 1}, gaze: " +
         gaze +
         "}\n"
         "  - {time: 2, yaw: 20, pitch: -4}\n";
}

TEST_F(GazeRender, CameraKeepsTheEyesOnTheLensAndTheIrisesOnTheTruth) {
  const std::string timeline = Write("t.yaml", Turning("builtin:synthetic", "camera"));
  const CommandResult r = RunOmokage("render " + timeline + " -o " + Path("t.mp4") + " --data " +
                                     Path("t.jsonl") + " --truth --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> rows = Lines(Path("t.jsonl"));
  ASSERT_EQ(rows.size(), 11u);
  for (size_t k = 1; k < rows.size(); ++k) {
    SCOPED_TRACE("row " + std::to_string(k));
    // The pose written includes the idle sway, which the eyes make up for too; the idle
    // saccades move them a little about the lens.
    const Pose pose{JsonNumberAt(rows[k], "yaw"), JsonNumberAt(rows[k], "pitch"),
                    JsonNumberAt(rows[k], "roll")};
    const Eigen::Vector2d gaze = GazeOf(rows[k]);
    EXPECT_LE((gaze - GazeAtCamera(pose)).norm(), std::hypot(kSaccadeYawPeak, kSaccadePitchPeak))
        << gaze.transpose();
    const Eigen::MatrixX2d drawn = JsonPoints(rows[k]);
    const Eigen::MatrixX2d truth = JsonPoints(rows[k], "true_points");
    ASSERT_EQ(drawn.rows(), truth.rows());
    for (int i : kIrisCentres) EXPECT_LT((drawn.row(i) - truth.row(i)).norm(), 0.5) << i;
  }
  // Over the turn the irises move against the head: ahead of the head at the start
  // (looking back right), behind it at the end.
  EXPECT_GT(GazeOf(rows[1]).x(), 12);
  EXPECT_LT(GazeOf(rows.back()).x(), -12);
}

TEST_F(GazeRender, AnActorThatCannotLookSaysSoAndDrawsTheEyesAhead) {
  // The synthetic actor written with neutral photos only has no eyes_* photos.
  ASSERT_EQ(RunOmokage("actor synth --out " + Path("plain") +
                       " --size 256 --views "
                       "neutral:-30:5,neutral:30:-5,neutral:0:-25,neutral:0:25")
                .status,
            0);
  const std::string looking = Write("look.yaml", Turning("plain", "[15, 5]"));
  const std::string ahead = Write("ahead.yaml", Turning("plain", "[0, 0]"));
  const CommandResult check = RunOmokage("check " + looking);
  EXPECT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.err.find("no photos of its eyes turned"), std::string::npos) << check.err;
  EXPECT_EQ(RunOmokage("check " + ahead).err.find("eyes turned"), std::string::npos);
  for (const char* name : {"look", "ahead"}) {
    const CommandResult r =
        RunOmokage(std::string("still ") + Path(name) + ".yaml --time 1 -o " + Path(name) + ".png");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_EQ(testing::Bytes(Path("look.png")), testing::Bytes(Path("ahead.png")));
}

}  // namespace
}  // namespace omokage
