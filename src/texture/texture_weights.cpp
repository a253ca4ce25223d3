#include "texture/texture_weights.h"

#include <algorithm>
#include <cmath>

#include "util/check.h"
#include "util/error.h"

namespace omokage {

namespace {

// b_j clamped to >= 0 and normalised; uniform when none is positive.
Eigen::VectorXd TextureExpressionShares(const Eigen::VectorXd& expression_weights) {
  Eigen::VectorXd shares = expression_weights.cwiseMax(0.0);
  for (Eigen::Index j = 0; j < shares.size(); ++j) {
    if (!std::isfinite(shares[j])) throw InputError("an expression weight is not a finite number");
  }
  const double total = shares.sum();
  if (total <= 0) return Eigen::VectorXd::Constant(shares.size(), 1.0 / shares.size());
  return shares / total;
}

void DropNegligible(Eigen::VectorXd& weights) {
  for (Eigen::Index i = 0; i < weights.size(); ++i) {
    if (weights[i] < kNegligibleWeight) weights[i] = 0;
  }
  const double total = weights.sum();
  if (total > 0) weights /= total;
}

}  // namespace

Eigen::VectorXd BlendWeights(const Eigen::VectorXd& view_angles,
                             const std::vector<int>& view_expression,
                             const Eigen::VectorXd& expression_weights) {
  const Eigen::Index views = view_angles.size();
  const Eigen::Index expressions = expression_weights.size();
  OMOKAGE_CHECK(static_cast<Eigen::Index>(view_expression.size()) == views && expressions > 0,
                "BlendWeights: one expression per view and at least one expression needed");
  const Eigen::VectorXd shares = TextureExpressionShares(expression_weights);
  // Per photo its pose weight; per expression the sum over its photos. A photo at the
  // wanted direction makes every other photo of its expression count for nothing.
  Eigen::VectorXd pose(views);
  Eigen::VectorXi exact = Eigen::VectorXi::Zero(expressions);
  for (Eigen::Index i = 0; i < views; ++i) {
    const int e = view_expression[i];
    OMOKAGE_CHECK(e >= 0 && e < expressions, "BlendWeights: view expression out of range");
    pose[i] = PoseWeight(view_angles[i]);
    if (std::abs(view_angles[i]) < kSameDirectionDegrees) exact[e] = 1;
  }
  for (Eigen::Index i = 0; i < views; ++i) {
    if (exact[view_expression[i]] && std::abs(view_angles[i]) >= kSameDirectionDegrees) {
      pose[i] = 0;
    }
  }
  Eigen::VectorXd group = Eigen::VectorXd::Zero(expressions);
  for (Eigen::Index i = 0; i < views; ++i) group[view_expression[i]] += pose[i];
  Eigen::VectorXd weights(views);
  for (Eigen::Index i = 0; i < views; ++i) {
    const int e = view_expression[i];
    weights[i] = group[e] > 0 ? shares[e] * pose[i] / group[e] : 0.0;
  }
  // An expression with a share but no photo would lose its share: renormalise.
  const double total = weights.sum();
  OMOKAGE_CHECK(total > 0, "BlendWeights: no photo can take the texture weight");
  weights /= total;
  DropNegligible(weights);
  return weights;
}

Eigen::VectorXd NearestWeights(const Eigen::VectorXd& weights) {
  Eigen::VectorXd nearest = Eigen::VectorXd::Zero(weights.size());
  if (weights.size() == 0) return nearest;
  Eigen::Index best = 0;
  weights.maxCoeff(&best);
  nearest[best] = 1;
  return nearest;
}

double ForeshorteningWeight(double foreshortening) {
  return std::pow(std::clamp(foreshortening, 0.0, 1.0), kForeshorteningPower);
}

}  // namespace omokage
