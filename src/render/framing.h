// Where a frame puts the actor at the timeline's framing scale 1, offset 0: as in a video
// call, the head and shoulders fill the frame — crown to chin about 60% of its height,
// the eyes a little above the middle. The timeline's scale zooms about that eye point
// and its offset moves it in output pixels.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "engine/face_engine.h"

namespace omokage {

struct Framing {
  double scale = 1;                                         ///< output px per actor px
  Eigen::Vector2d actor_anchor = Eigen::Vector2d::Zero();   ///< actor pixels
  Eigen::Vector2d canvas_anchor = Eigen::Vector2d::Zero();  ///< output pixels
};

/// The framing of `engine`'s actor on `canvas`, from its points at the front (yaw, pitch
/// and roll 0, the first expression): the anchor is its stable points' centroid (about
/// the eyes), the crown its highest point. An actor with no points well above its stable
/// ones (a face without the head) is framed as its first photo fits the canvas.
Framing VideoCallFraming(const FaceEngine& engine, cv::Size canvas);

}  // namespace omokage
