// The timeline's gaze channel: degrees relative to the head or `camera`, interpolated
// between keyframes, resolved per frame against the head's pose.
#include "engine/gaze.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../common/located_error.h"
#include "timeline/timeline.h"
#include "timeline/timeline_sampler.h"

namespace omokage {
namespace {

const std::vector<std::string> kExpressions = {"neutral", "smiling"};

std::string Timeline(const std::string& keyframes) {
  return "format: omokage-timeline/1\nactor: builtin:synthetic\n"
         "video: {width: 64, height: 48, fps: 10}\nidle: off\nblink: off\nkeyframes:\n" +
         keyframes;
}

FrameState StateAt(const std::string& keyframes, double seconds) {
  const omokage::Timeline t = ParseTimeline(Timeline(keyframes), "t.yaml");
  return TimelineSampler(t, kExpressions).At(seconds);
}

TEST(GazeTimeline, DegreesInterpolateAndHold) {
  const std::string keys = "  - {time: 0, gaze: [10, -5]}\n  - {time: 2, gaze: [-20, 5]}\n";
  EXPECT_TRUE(StateAt(keys, 0).gaze.isApprox(Eigen::Vector2d(10, -5)));
  EXPECT_TRUE(StateAt(keys, 1).gaze.isApprox(Eigen::Vector2d(-5, 0)));
  EXPECT_TRUE(StateAt(keys, 5).gaze.isApprox(Eigen::Vector2d(-20, 5)));  // held after
  // No keyframe sets it: straight ahead.
  EXPECT_TRUE(StateAt("  - {time: 0, yaw: 20}\n", 0).gaze.isZero());
}

TEST(GazeTimeline, CameraLooksIntoTheLensWhileTheHeadTurns) {
  const std::string keys =
      "  - {time: 0, yaw: -20, pitch: 10, gaze: camera}\n  - {time: 2, yaw: 20, pitch: -5}\n";
  for (double t : {0.0, 0.5, 1.0, 2.0}) {
    const FrameState s = StateAt(keys, t);
    EXPECT_TRUE(s.gaze.isApprox(GazeAtCamera(s.pose), 1e-12)) << t;
    EXPECT_NEAR(s.gaze.x(), -s.pose.yaw, 1.5) << t;  // roughly the turn undone
  }
  // From `camera` toward fixed degrees: the share of each follows the easing.
  const std::string toward =
      "  - {time: 0, yaw: 20, gaze: camera}\n  - {time: 2, yaw: 20, gaze: [10, 0]}\n";
  const FrameState half = StateAt(toward, 1);
  const Eigen::Vector2d expected = 0.5 * GazeAtCamera(half.pose) + 0.5 * Eigen::Vector2d(10, 0);
  EXPECT_TRUE(half.gaze.isApprox(expected, 1e-12)) << half.gaze.transpose();
}

TEST(GazeTimeline, TheEyesStopWhereTheyTurnNoFurther) {
  // The head turned 60 degrees: looking into the lens would need 60; the eyes give 25.
  const FrameState s = StateAt("  - {time: 0, yaw: 60, pitch: -40, gaze: camera}\n", 0);
  EXPECT_DOUBLE_EQ(s.gaze.x(), -kMaxGazeYaw);
  EXPECT_DOUBLE_EQ(s.gaze.y(), kMaxGazePitch);
  // An easing that overshoots is held at the limit too.
  const FrameState over = StateAt(
      "  - {time: 0, gaze: [0, 0], ease: 'cubic-bezier(0.3, 3, 0.7, 3)'}\n"
      "  - {time: 2, gaze: [25, 15]}\n",
      1);
  EXPECT_LE(over.gaze.x(), kMaxGazeYaw);
  EXPECT_LE(over.gaze.y(), kMaxGazePitch);
  EXPECT_GT(over.gaze.x(), 12.5);  // it did overshoot the halfway point
}

InputError ErrorOf(const std::string& keyframes) {
  try {
    ParseTimeline(Timeline(keyframes), "t.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << keyframes;
  return InputError("none");
}

TEST(GazeTimeline, BadGazesAreLocatedErrors) {
  // Line 7 holds the first keyframe (after the header's six lines).
  testing::ExpectLocated(ErrorOf("  - {time: 0, gaze: [30, 0]}\n"), "t.yaml", 7, 22, "gaze yaw");
  testing::ExpectLocated(ErrorOf("  - {time: 0, gaze: [0, -16]}\n"), "t.yaml", 7, 25, "gaze pitch");
  testing::ExpectLocated(ErrorOf("  - {time: 0, gaze: [1, 2, 3]}\n"), "t.yaml", 7, 21,
                         "[yaw, pitch]");
  testing::ExpectLocated(ErrorOf("  - {time: 0, gaze: lens}\n"), "t.yaml", 7, 21, "camera");
  testing::ExpectLocated(ErrorOf("  - {time: 0, gaze: [.nan, 0]}\n"), "t.yaml", 7, 22, "gaze yaw");
  testing::ExpectLocated(ErrorOf("  - {time: 0, gaze: {yaw: 3}}\n"), "t.yaml", 7, 21,
                         "[yaw, pitch]");
}

}  // namespace
}  // namespace omokage
