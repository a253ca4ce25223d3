// How an actor closes its eyes (docs/method.md, "Blinks"): with photos of its closed
// eyes when it has them (the `blink` expression), else by moving its upper-lid points
// onto the lower lids, so that the lid skin above each eye stretches over it.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "actor/actor.h"

namespace omokage {

/// The expression name whose photos show an actor's eyes closed.
inline constexpr const char* kBlinkExpression = "blink";

struct Eyelids {
  /// The actor's `blink` expression, or -1.
  int blink_expression = -1;
  /// What the blink photos differ from only in the lids: `neutral`, else the first.
  int open_expression = 0;
  /// Without blink photos: each upper-lid point and the lower-lid point it closes onto.
  /// Empty when the actor's points are of no scheme known here: it does not blink.
  std::vector<std::pair<int, int>> lid_pairs;

  bool can_blink() const { return blink_expression >= 0 || !lid_pairs.empty(); }
};

/// The eyelids of `actor`. Without a blink expression, the iBUG 68 points that `actor
/// build` makes are recognised by an actor with at least 68 points whose stable points
/// include the outer eye corners, 36 and 45.
Eyelids EyelidsOf(const Actor& actor);

/// Geometry weights (#E) with the lids closed by `blink` (0..1): the blink photos'
/// difference from the open expression added, so whatever else the face does stays.
Eigen::VectorXd BlinkGeometryWeights(const Eyelids& lids, const Eigen::VectorXd& weights,
                                     double blink);
/// Texture weights (#E) with the blink photos mixed in by `blink`.
Eigen::VectorXd BlinkTextureWeights(const Eyelids& lids, const Eigen::VectorXd& weights,
                                    double blink);
/// Moves each upper-lid point of `points` (#P by 2) toward its lower-lid point by
/// `blink` (1: onto it); nothing without lid pairs.
void CloseLids(const Eyelids& lids, double blink, Eigen::MatrixX2d& points);

}  // namespace omokage
