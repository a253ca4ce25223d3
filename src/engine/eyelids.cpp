#include "engine/eyelids.h"

#include <algorithm>

namespace omokage {

Eyelids EyelidsOf(const Actor& actor) {
  Eyelids lids;
  lids.blink_expression = actor.ExpressionIndex(kBlinkExpression);
  lids.open_expression = std::max(0, actor.ExpressionIndex("neutral"));
  if (lids.blink_expression == lids.open_expression) lids.blink_expression = -1;
  if (lids.blink_expression >= 0) return lids;
  const auto stable = [&](int i) {
    return std::find(actor.stable.begin(), actor.stable.end(), i) != actor.stable.end();
  };
  if (actor.point_count >= 68 && stable(36) && stable(45)) {
    // iBUG 68: upper lids 37, 38 and 43, 44 over lower lids 41, 40 and 47, 46. Closed
    // onto the points below them, the triangles inside an eye have no area (they are
    // cut between points above each other) and the lids' skin covers it.
    lids.lid_pairs = {{37, 41}, {38, 40}, {43, 47}, {44, 46}};
  }
  return lids;
}

Eigen::VectorXd BlinkGeometryWeights(const Eyelids& lids, const Eigen::VectorXd& weights,
                                     double blink) {
  Eigen::VectorXd w = weights;
  if (lids.blink_expression < 0 || blink == 0) return w;
  const double sum = w.sum();
  // Added on the weights' own scale, so the engine's normalisation leaves it as meant.
  w[lids.blink_expression] += blink * sum;
  w[lids.open_expression] -= blink * sum;
  return w;
}

Eigen::VectorXd BlinkTextureWeights(const Eyelids& lids, const Eigen::VectorXd& weights,
                                    double blink) {
  if (lids.blink_expression < 0 || blink == 0) return weights;
  Eigen::VectorXd w = weights.cwiseMax(0.0);
  const double sum = w.sum();
  if (sum <= 0) return weights;
  w *= (1 - blink) / sum;
  w[lids.blink_expression] += blink;
  return w;
}

void CloseLids(const Eyelids& lids, double blink, Eigen::MatrixX2d& points) {
  if (blink == 0) return;
  for (const auto& [upper, lower] : lids.lid_pairs) {
    points.row(upper) += blink * (points.row(lower) - points.row(upper));
  }
}

}  // namespace omokage
