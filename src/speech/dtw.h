// Dynamic time warping of two utterances' features, with pauses (docs/method.md,
// "Alignment").
#pragma once

#include <vector>

#include "speech/mfcc.h"

namespace omokage {

/// One cell of a warping path: recording frame `rec` is matched to reference frame `ref`.
struct WarpCell {
  int rec = 0;
  int ref = 0;
  bool pause = false;  ///< a silent recording frame held where the reference has no pause
};

/// The cheapest path from both first frames to both last frames.
struct WarpPath {
  std::vector<WarpCell> cells;  ///< in order; every recording and reference frame is in it
  double speech_cost = 0;       ///< mean feature distance over the cells where both speak
  int speech_cells = 0;         ///< how many cells that mean is over
  /// The same mean with each of those recording frames matched to the reference frame
  /// nearest in sound within kNearbyFrames of its cell, in any order: what the cost
  /// would be if the order of sounds did not matter nearby. The same voice saying other
  /// words loses much more to the path's order than saying the same words does.
  double nearby_cost = 0;
};

/// How far (frames each way) nearby_cost looks for a better match: one second.
inline constexpr int kNearbyFrames = 100;

/// The slopes the path may take while both speak: between 1/kMaxSlope and kMaxSlope
/// recording frames per reference frame. Silent frames of either side may be passed at
/// any speed (pauses).
inline constexpr int kMaxSlope = 3;

/// Warps `recording` onto `reference`: steps of slope 1/3 to 3 where both speak, and
/// pauses (a recording frame held on one reference frame, or a reference frame skipped)
/// where the recording, or the reference, is silent. A pause is cheap where both pause
/// (`reference_pauses`, one per reference frame: silent and in a pause of the text, not
/// in a stop's closure), dearer where it is inserted into speech. Solved coarse to fine: the full
/// problem on frames averaged in twos until they are few, then at each finer level only
/// within a band around the coarser path, so memory and time grow with the length, not
/// its square. Returns an empty path when no path fits the slopes.
WarpPath WarpFeatures(const SpeechFeatures& recording, const SpeechFeatures& reference,
                      const std::vector<bool>& reference_pauses);

}  // namespace omokage
