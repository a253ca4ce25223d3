// The 2D triangle mesh shared by every photo of an actor.
#pragma once

#include <array>
#include <vector>

namespace omokage {

/// Three point indices. The vertex order is the same in every photo, so the sign of a
/// triangle's area in the photos (where it faces the camera) tells its front side; a
/// view in which the sign is reversed sees its back.
using Triangle = std::array<int, 3>;
using TriangleMesh = std::vector<Triangle>;

}  // namespace omokage
