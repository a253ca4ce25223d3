// Frames whose face looks away from the camera are found, and named with their times.
#include "render/turned_away.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/core.hpp>
#include <string>

#include "timeline/timeline.h"

namespace omokage {
namespace {

TEST(TurnedAway, TheFaceLooksAwayPastNinetyDegrees) {
  EXPECT_FALSE(FacesAwayFromCamera({0, 0, 0}));
  EXPECT_FALSE(FacesAwayFromCamera({89, 0, 45}));
  EXPECT_TRUE(FacesAwayFromCamera({91, 0, 0}));
  EXPECT_TRUE(FacesAwayFromCamera({-120, 0, 0}));
  EXPECT_TRUE(FacesAwayFromCamera({0, 100, 0}));
  EXPECT_NEAR(TurnFromCamera({60, 60, 0}), 75.52, 0.01);  // acos(cos 60 cos 60)
  EXPECT_FALSE(FacesAwayFromCamera({180, 180, 0}));       // turned and tipped over: facing again
  EXPECT_FALSE(FacesAwayFromCamera({0, 0, 170}));         // roll turns the picture only
}

// Without idle motion: the frames and angles named are the easing's alone.
std::string TimelineWithYawEasing(const std::string& ease) {
  return "format: omokage-timeline/1\nactor: builtin:synthetic\n"
         "video: {width: 64, height: 64, fps: 10}\nidle: off\nkeyframes:\n"
         "  - {time: 0, yaw: -30, ease: '" +
         ease + "'}\n  - {time: 2, yaw: 30}\n";
}

TEST(TurnedAway, AnOvershootingEasingIsNamedByFramesAndTimes) {
  const Timeline overshoot =
      ParseTimeline(TimelineWithYawEasing("cubic-bezier(0.5, -10, 0.5, 10)"), "t.yaml");
  const FrameRenderer frames(overshoot);
  const std::vector<std::string> lines = TurnedAwayFrames(frames, 0, 21);
  ASSERT_EQ(lines.size(), 2u);  // out past -90 degrees, and back past +90
  EXPECT_EQ(lines[0].rfind("frames 2-8 (0.200-0.800 s) turn the head up to 175 degrees", 0), 0u)
      << lines[0];
  EXPECT_NE(lines[1].find("frames 12-18"), std::string::npos) << lines[1];
  // Each of those frames draws no face: the background, and at most the part of the back
  // of the head the mesh covers (it reaches 130 degrees round from the front).
  const cv::Mat frame = frames.Render(5, 1), first = frames.Render(0, 1);
  cv::Mat flat(frame.size(), frame.type(), cv::Scalar(frame.at<cv::Vec3b>(0, 0)));
  const auto drawn = [&](const cv::Mat& m) {
    cv::Mat differs;
    cv::absdiff(m, flat, differs);
    return cv::countNonZero(differs.reshape(1) > 10);
  };
  std::printf("turned away: %d channel values drawn, facing: %d\n", drawn(frame), drawn(first));
  EXPECT_LT(drawn(frame) * 4, drawn(first));
  EXPECT_GT(cv::norm(first, flat, cv::NORM_INF), 50);  // where the face is seen
  // Within a range, only its frames; a gentle easing, none.
  EXPECT_EQ(TurnedAwayFrames(frames, 5, 6).front().rfind("frame 5 (0.500 s) turns", 0), 0u);
  EXPECT_TRUE(TurnedAwayFrames(frames, 9, 12).empty());
  const Timeline gentle = ParseTimeline(TimelineWithYawEasing("ease-in-out"), "t.yaml");
  EXPECT_TRUE(TurnedAwayFrames(FrameRenderer(gentle), 0, 21).empty());
}

}  // namespace
}  // namespace omokage
