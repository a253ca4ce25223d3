// Checks of a GeometryInput before the engine uses it. Internal to src/geometry.
#pragma once

#include "geometry/face_geometry.h"

namespace omokage {

/// Throws InputError (no file: the loader adds it) naming the first problem found:
/// no views, mismatched point counts, NaN or infinite coordinates, bad expression ids,
/// an expression with fewer than 2 views, fewer than 4 stable points, stable indices out
/// of range or listed twice, stable points at the same place in every view, a reference
/// of the wrong size, with NaN, or coplanar.
void CheckGeometryInput(const GeometryInput& input);

}  // namespace omokage
