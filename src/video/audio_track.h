// Sound for a video's audio track.
#pragma once

#include <vector>

namespace omokage {

/// Mono samples in [-1, 1] at `sample_rate` Hz; sample 0 plays at video time 0.
struct AudioTrack {
  std::vector<float> samples;
  int sample_rate = 22050;
};

}  // namespace omokage
