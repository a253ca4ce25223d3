// What a video is made at: its size, rate and libx264 options. The timeline's `video:`
// section reads into it and every encoder is set up from it, so both speak of one type.
#pragma once

#include <ostream>
#include <string>

namespace omokage {

struct VideoSettings {
  int width = 640;                ///< pixels, even (yuv420p)
  int height = 640;               ///< pixels, even
  double fps = 30;                ///< frames per second, (0, 240]; the time base is 1/fps
  int crf = 18;                   ///< libx264 constant rate factor, 0 (lossless) .. 51
  std::string preset = "medium";  ///< libx264 preset
  int threads = 0;                ///< encoder threads, 0 = its own choice (not a timeline key)
};

/// "640x640 at 30 fps, crf 18, preset medium".
std::ostream& operator<<(std::ostream& os, const VideoSettings& video);

}  // namespace omokage
