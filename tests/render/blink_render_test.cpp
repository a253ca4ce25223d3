// A minute of natural blinks as the frames draw them: the eye opening of the engine's
// points per frame (the synthetic actor's lids), not the blink channel.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "render/frame_renderer.h"
#include "timeline/timeline.h"

namespace omokage {
namespace {

// The synthetic actor's lid points: upper over lower, both eyes (head_model.h order).
constexpr int kLids[][2] = {{1, 7}, {2, 6}, {3, 5}, {14, 20}, {15, 19}, {16, 18}};

double EyeOpening(const Eigen::MatrixX2d& points) {
  double sum = 0;
  for (const auto& [upper, lower] : kLids) sum += points(lower, 1) - points(upper, 1);
  return sum / std::size(kLids);
}

TEST(BlinkRender, AMinuteOfNaturalBlinksAsTheFramesShowThem) {
  const Timeline timeline = ParseTimeline(
      "format: omokage-timeline/1\nactor: builtin:synthetic\n"
      "video: {width: 256, height: 256, fps: 30}\nduration: 60\n"
      "keyframes:\n  - {time: 0, yaw: -15}\n  - {time: 60, yaw: 15}\n",
      "minute.yaml");
  const FrameRenderer frames(timeline);
  std::vector<double> opening;
  for (int i = 0; i < 1800; ++i)
    opening.push_back(EyeOpening(frames.engine().Points(frames.RequestAt(i, 1))));
  const double open = *std::max_element(opening.begin(), opening.end());
  ASSERT_GT(open, 4);
  // A blink: a run of frames with the eyes less than half open, reaching shut.
  std::vector<std::pair<int, int>> blinks;
  double least = 1e9;
  for (int i = 0; i < 1800; ++i) {
    if (opening[i] >= 0.5 * open) continue;
    if (blinks.empty() || blinks.back().second != i) blinks.push_back({i, i + 1});
    blinks.back().second = i + 1;
    least = std::min(least, opening[i]);
  }
  EXPECT_GE(blinks.size(), 15u);
  EXPECT_LE(blinks.size(), 20u);
  EXPECT_LT(least, 0.1 * open) << "the lids shut";
  for (const auto& [first, end] : blinks) {
    const double ms = (end - first) * 1000.0 / 30;
    EXPECT_GE(ms, 80) << "at frame " << first;
    EXPECT_LE(ms, 400) << "at frame " << first;
  }
}

}  // namespace
}  // namespace omokage
