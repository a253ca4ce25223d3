// How an actor closes its eyes (docs/method.md, "Blinks"): with photos of its closed
// eyes (the `blink` expression), its own or made from its open-eyed photos by moving the
// upper-lid points onto the lower lids and stretching the lid skin over the eyes.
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
/// `actor` with a `blink` expression: itself when it has one or no lid pairs; else with
/// a closed-eyes view made from each photo of its open expression. Its points have each
/// upper-lid point on the lower-lid point below it; its picture has the lid skin above
/// each eye stretched down over the eye to past the lower lid, with a lash line where
/// the lids meet, so that no part of the open eye shows. Views without a picture (an
/// actor loaded for its points only) get the points alone.
Actor WithBlinkPhotos(const Actor& actor);

}  // namespace omokage
