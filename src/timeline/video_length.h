// How long a timeline's video lasts, and which frame shows a given time: the one rule
// that `render`, `still --time` and `--frames` share.
#pragma once

#include "timeline/timeline.h"

namespace omokage {

/// Rule: a written `duration:` is obeyed, and speech running past it is cut (its voice
/// and mouth); without one, the video lasts until the later of the last keyframe's time
/// and the end of the speech.
class VideoLength {
 public:
  /// `speech_end`: seconds at which the timeline's voice ends (SpeechTrack::end_time),
  /// 0 without speech. The speech is known only once spoken, hence not in Timeline.
  VideoLength(const Timeline& timeline, double speech_end);

  /// Seconds.
  double seconds() const { return seconds_; }
  /// Frames in the video: round(seconds() * fps), at least 1.
  int FrameCount() const;
  /// The frame `still --time` makes: round(time * fps), the last frame for times in
  /// (its time, seconds()]. InputError for times outside [0, seconds()].
  int FrameAtTime(double time) const;

 private:
  double seconds_;
  double fps_;
};

}  // namespace omokage
