#include "engine/gaze.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "util/error.h"

namespace omokage {

GazeExpressions GazeExpressionsOf(const Actor& actor) {
  GazeExpressions eyes;
  eyes.left = actor.ExpressionIndex("eyes_left");
  eyes.right = actor.ExpressionIndex("eyes_right");
  eyes.up = actor.ExpressionIndex("eyes_up");
  eyes.down = actor.ExpressionIndex("eyes_down");
  eyes.open_expression = std::max(0, actor.ExpressionIndex("neutral"));
  return eyes;
}

namespace {

// The eyes_* expression toward which `degrees` turns along one axis, and by how many
// steps.
std::pair<int, double> Toward(int negative, int positive, double degrees) {
  return {degrees < 0 ? negative : positive, std::abs(degrees) / kGazeStep};
}

}  // namespace

Eigen::VectorXd GazeGeometryWeights(const GazeExpressions& eyes, const Eigen::VectorXd& weights,
                                    const Eigen::Vector2d& gaze) {
  Eigen::VectorXd w = weights;
  if (!eyes.can_look() || gaze.isZero()) return w;
  const double sum = w.sum();  // added on the weights' own scale, as a blink is
  for (const auto& [expression, steps] :
       {Toward(eyes.left, eyes.right, gaze.x()), Toward(eyes.down, eyes.up, gaze.y())}) {
    w[expression] += steps * sum;
    w[eyes.open_expression] -= steps * sum;
  }
  return w;
}

Eigen::VectorXd GazeTextureWeights(const GazeExpressions& eyes, const Eigen::VectorXd& weights,
                                   const Eigen::Vector2d& gaze) {
  if (!eyes.can_look() || gaze.isZero()) return weights;
  Eigen::VectorXd w = weights.cwiseMax(0.0);
  const double sum = w.sum();
  if (sum <= 0) return weights;
  auto [sideways, across] = Toward(eyes.left, eyes.right, gaze.x());
  auto [vertical, along] = Toward(eyes.down, eyes.up, gaze.y());
  across = std::min(across, 1.0);
  along = std::min(along, 1.0);
  const double turned = std::max(1.0, across + along);  // together at most the whole
  across /= turned;
  along /= turned;
  w *= (1 - across - along) / sum;
  w[sideways] += across;
  w[vertical] += along;
  return w;
}

void CheckGaze(const Eigen::Vector2d& gaze) {
  if (!(std::abs(gaze.x()) <= kMaxGazeYaw && std::abs(gaze.y()) <= kMaxGazePitch)) {
    throw InputError("the gaze must lie within ±" + std::to_string(int(kMaxGazeYaw)) +
                     " degrees sideways and ±" + std::to_string(int(kMaxGazePitch)) +
                     " up or down (eyes turn no further)");
  }
}

}  // namespace omokage
