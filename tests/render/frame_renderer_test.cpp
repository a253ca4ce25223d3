// Frames from reused buffers equal frames drawn from scratch.
#include "render/frame_renderer.h"

#include <gtest/gtest.h>

#include <deque>
#include <set>
#include <string>

#include "timeline/timeline.h"

namespace omokage {
namespace {

// A head turn over a background colour that changes half way and then holds.
const char* kTimeline = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 320, height: 240, fps: 10}
keyframes:
  - {time: 0, yaw: -30, scale: 0.5, background: "#102030"}
  - {time: 1, yaw: 30, pitch: 10, scale: 0.7, offset: [40, -20], background: "#102030"}
  - {time: 1.5, yaw: 0, background: "#405060"}
  - {time: 2.5, yaw: -20, scale: 0.6}
)";

cv::Mat FromScratch(const FrameRenderer& frames, int index) {
  return frames.engine().Render(frames.RequestAt(index, 1));
}

TEST(FrameRenderer, ReusedBuffersGiveTheSameFramesAsNewOnes) {
  const Timeline timeline = ParseTimeline(kTimeline, "pool.yaml");
  const FrameRenderer frames(timeline);
  // Frames are let go in turn, a few kept in flight like the encoder's queue does.
  for (int in_flight : {0, 1, 3}) {
    std::deque<cv::Mat> held;
    std::set<const uchar*> buffers;
    for (int index = 0; index < 26; ++index) {
      held.push_back(frames.Render(index, 1));
      buffers.insert(held.back().data);
      ASSERT_EQ(cv::norm(held.back(), FromScratch(frames, index), cv::NORM_INF), 0)
          << "frame " << index << " with " << in_flight << " in flight";
      while (static_cast<int>(held.size()) > in_flight) held.pop_front();
    }
    EXPECT_LE(static_cast<int>(buffers.size()), in_flight + 1);  // they were reused
  }
}

TEST(FrameRenderer, FramesStillHeldAreNotOverwritten) {
  const Timeline timeline = ParseTimeline(kTimeline, "pool.yaml");
  const FrameRenderer frames(timeline);
  std::vector<cv::Mat> kept;
  for (int index = 0; index < 20; ++index) kept.push_back(frames.Render(index, 1));
  for (int index = 0; index < 20; ++index) {
    EXPECT_EQ(cv::norm(kept[index], FromScratch(frames, index), cv::NORM_INF), 0) << index;
  }
}

}  // namespace
}  // namespace omokage
