#include "render/framing.h"

#include <algorithm>

namespace omokage {
namespace {

// The crown is this share of the frame's height above the anchor (the eyes lie about
// halfway down the head, so crown to chin is about twice it), and the anchor this share
// of the height from the top.
constexpr double kCrownAboveAnchor = 0.31;
constexpr double kAnchorFromTop = 0.45;
// Points this many stable-point widths above the anchor mean the actor has a crown; a
// face-only mesh reaches only the brows or the forehead, at most about half a width up.
constexpr double kCrownWidths = 0.5;

// The first photo fitted into the canvas, centred: the framing of actors without a head.
Framing PhotoFits(const Actor& actor, cv::Size canvas) {
  const cv::Size photo = actor.views.empty() ? canvas : actor.views[0].image.size();
  Framing f;
  f.scale = std::min(double(canvas.width) / photo.width, double(canvas.height) / photo.height);
  f.actor_anchor = Eigen::Vector2d(photo.width / 2.0, photo.height / 2.0);
  f.canvas_anchor = Eigen::Vector2d(canvas.width / 2.0, canvas.height / 2.0);
  return f;
}

}  // namespace

Framing VideoCallFraming(const FaceEngine& engine, cv::Size canvas) {
  const Actor& actor = engine.actor();
  const FaceGeometry& geometry = engine.geometry();
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(geometry.expression_count());
  weights[0] = 1;
  const Eigen::MatrixX2d front = geometry.Synthesize(geometry.TargetFromPose(Pose{}), weights);
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
  double left = front(actor.stable[0], 0), right = left;
  for (int i : actor.stable) {
    anchor += front.row(i).transpose();
    left = std::min(left, front(i, 0));
    right = std::max(right, front(i, 0));
  }
  anchor /= double(actor.stable.size());
  const double crown = front.col(1).minCoeff();
  const double crown_to_anchor = anchor.y() - crown;
  if (!(crown_to_anchor > kCrownWidths * (right - left))) return PhotoFits(actor, canvas);
  Framing f;
  f.scale = kCrownAboveAnchor * canvas.height / crown_to_anchor;
  f.actor_anchor = anchor;
  f.canvas_anchor = Eigen::Vector2d(canvas.width / 2.0, kAnchorFromTop * canvas.height);
  return f;
}

}  // namespace omokage
