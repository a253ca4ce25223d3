#include "util/video_settings.h"

namespace omokage {

std::ostream& operator<<(std::ostream& os, const VideoSettings& v) {
  return os << v.width << "x" << v.height << " at " << v.fps << " fps, crf " << v.crf << ", preset "
            << v.preset;
}

}  // namespace omokage
