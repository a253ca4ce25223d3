// The 2D triangle mesh shared by every photo of an actor.
#pragma once

#include <array>
#include <vector>

namespace omokage {

/// Three point indices; the order is the same in every photo (counter-clockwise on
/// screen, y down, for a front-facing triangle), so a reversed order means back-facing.
using Triangle = std::array<int, 3>;
using TriangleMesh = std::vector<Triangle>;

}  // namespace omokage
