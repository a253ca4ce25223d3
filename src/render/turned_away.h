// Frames whose head faces away from the camera show no face: every triangle of the
// mesh is then back-facing and culled, and the frame is background only. A timeline
// may ask for that (a yaw past 90°, or an easing that overshoots far beyond its
// keyframes, as CSS allows), so it is not an error; check and render say so instead
// of quietly writing such frames.
#pragma once

#include <string>
#include <vector>

#include "geometry/pose.h"
#include "render/frame_renderer.h"

namespace omokage {

/// Whether a head at `pose` faces away from the camera: its frontal direction (the
/// nose's, -Z in the head frame) points into the picture or along it.
bool FacesAway(const Pose& pose);

/// One line per run of frames in [first, end) that face away, for a warning: which
/// frames, when, and how far the head turns.
std::vector<std::string> TurnedAwayFrames(const FrameRenderer& frames, int first, int end);

}  // namespace omokage
