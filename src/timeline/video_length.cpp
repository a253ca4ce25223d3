#include "timeline/video_length.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace omokage {

VideoLength::VideoLength(const Timeline& timeline, double speech_end)
    : seconds_(timeline.duration ? *timeline.duration
                                 : std::max(timeline.keyframes.back().time, speech_end)),
      fps_(timeline.video.fps) {}

int VideoLength::FrameCount() const {
  return std::max(1, static_cast<int>(std::lround(seconds_ * fps_)));
}

int VideoLength::FrameAtTime(double time) const {
  const int count = FrameCount();
  const double end = std::max(seconds_, (count - 1) / fps_);
  if (!(time >= 0) || time > end + 1e-9) {
    std::ostringstream os;
    os << "time " << time << " s is outside the video, which lasts " << seconds_
       << " s; give a time from 0 to " << end;
    throw InputError(os.str());
  }
  return std::min(count - 1, static_cast<int>(std::lround(time * fps_)));
}

}  // namespace omokage
