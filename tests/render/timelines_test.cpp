// The shipped timelines load, bind to their actor, and render a frame.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/check_timeline.h"
#include "render/frame_renderer.h"
#include "render/render_video.h"
#include "timeline/sweep.h"
#include "timeline/timeline.h"
#include "util/file_io.h"

namespace omokage {
namespace {

TEST(TimelinesTest, EveryShippedTimelineChecksAndRenders) {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(OMOKAGE_SOURCE_DIR) + "/timelines")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    ASSERT_NO_THROW(CheckTimelineFile(path));
    // A sweep's variations are timelines too (docs/sweeps.md): its first stands for it.
    const bool sweep = IsSweepText(ReadWholeFile(path));
    const Timeline t = sweep ? MakeVariation(LoadSweep(path), 0).timeline : LoadTimeline(path);
    const FrameRenderer frames(t);
    const VideoLength length = VideoLengthOf(frames);
    EXPECT_GE(length.seconds(), 5);
    const cv::Mat mid = frames.Render(length.FrameCount() / 2, 2);
    EXPECT_EQ(mid.cols, t.video.width);
    EXPECT_EQ(mid.rows, t.video.height);
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(TimelinesTest, Fig5ShowsThreeTextureModesInTurn) {
  const Timeline t =
      LoadTimeline(std::string(OMOKAGE_SOURCE_DIR) + "/timelines/fig5-neutral-to-angry.yaml");
  const FrameRenderer frames(t);
  const auto& names = frames.sampler().expressions();
  const int angry =
      static_cast<int>(std::find(names.begin(), names.end(), "angry") - names.begin());
  const int neutral =
      static_cast<int>(std::find(names.begin(), names.end(), "neutral") - names.begin());
  EXPECT_EQ(frames.sampler().At(1).texture_expression, neutral);
  EXPECT_EQ(frames.sampler().At(4).texture_expression, angry);
  EXPECT_EQ(frames.sampler().At(7).texture_expression, -1);
  // Each pass goes from neutral to fully angry.
  for (double start : {0.0, 3.0, 6.0}) {
    EXPECT_NEAR(frames.sampler().At(start).expression_weights[neutral], 1, 1e-9);
    EXPECT_NEAR(frames.sampler().At(start + 2.5).expression_weights[angry], 1, 1e-9);
  }
}

}  // namespace
}  // namespace omokage
