// The review sheet: every photo of an actor with its feature points, their indices and
// the mesh, so that a person sees at a glance which point is wrong (and then edits that
// row of the photo's .pts: row k is point k).
#pragma once

#include <opencv2/core.hpp>

#include "actor/actor.h"

namespace omokage {

struct SheetOptions {
  int tile = 640;  ///< each photo is scaled to fit a tile of this many pixels square
};

/// The sheet, CV_8UC3 BGR: tiles in a near-square grid, each with the photo's file name
/// and expression above it. Mesh in thin green, points in yellow with their index in a
/// small font on a dark outline, stable points ringed in red; back-facing triangles
/// (opposite order to most) in red. For an actor with the person's outline
/// (person_outline.h), the outline points in magenta and the edge of the person's matte,
/// found again from each photo, in cyan: the outline points should sit on it.
cv::Mat DrawReviewSheet(const Actor& actor, const SheetOptions& options = {});

}  // namespace omokage
