// The default framing: a whole-person actor as in a video call; the timeline's scale
// zooms about the eyes' point and its offset moves it. Without idle motion, whose
// breathing would move the head by a pixel.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

#include "render/frame_renderer.h"
#include "timeline/timeline.h"

namespace omokage {
namespace {

const char kFront[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 640, height: 360, fps: 10}
idle: off
keyframes:
  - {time: 0, yaw: 0, scale: 1, offset: [0, 0]}
  - {time: 1, scale: 1.5, offset: [30, -10]}
)";

// The centroid of the stable points and the highest point of frame `index`.
void AnchorAndCrown(const FrameRenderer& frames, int index, Eigen::Vector2d* anchor,
                    double* crown) {
  const Eigen::MatrixX2d points = frames.engine().Points(frames.RequestAt(index, 1));
  *anchor = Eigen::Vector2d::Zero();
  for (int i : frames.engine().actor().stable) *anchor += points.row(i).transpose();
  *anchor /= double(frames.engine().actor().stable.size());
  *crown = points.col(1).minCoeff();
}

TEST(Framing, AWholePersonSitsAsInAVideoCall) {
  const Timeline timeline = ParseTimeline(kFront, "front.yaml");
  const FrameRenderer frames(timeline);
  Eigen::Vector2d anchor;
  double crown = 0;
  AnchorAndCrown(frames, 0, &anchor, &crown);
  EXPECT_NEAR(anchor.x(), 320, 1e-6);
  EXPECT_NEAR(anchor.y(), 0.45 * 360, 1e-6);
  EXPECT_NEAR(anchor.y() - crown, 0.31 * 360, 1e-6);
  // Scale 1.5 about the eyes' point, then the offset: the eyes move by the offset only.
  Eigen::Vector2d zoomed;
  double zoomed_crown = 0;
  AnchorAndCrown(frames, 10, &zoomed, &zoomed_crown);
  EXPECT_NEAR(zoomed.x(), 320 + 30, 1e-6);
  EXPECT_NEAR(zoomed.y(), 0.45 * 360 - 10, 1e-6);
  EXPECT_NEAR(zoomed.y() - zoomed_crown, 1.5 * 0.31 * 360, 1e-6);
}

}  // namespace
}  // namespace omokage
