// Frames whose head faces away from the camera show no face, or only its edge: the
// triangles facing the camera are then few or none (the rest are culled). A timeline
// may ask for that (a yaw past 90°, or an easing that overshoots far beyond its
// keyframes, as CSS allows), so it is not an error; check, render and still say so
// instead of quietly writing such frames.
#pragma once

#include <string>
#include <vector>

#include "render/frame_renderer.h"

namespace omokage {

/// One line per run of frames in [first, end) that face away, for a warning: which
/// frames, when, and how far the head turns.
std::vector<std::string> TurnedAwayFrames(const FrameRenderer& frames, int first, int end);

}  // namespace omokage
