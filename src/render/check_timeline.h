// Validation of a timeline file without rendering it (omokage check).
#pragma once

#include <string>
#include <vector>

namespace omokage {

/// What checking a timeline found: how long its video is, and what is allowed but likely
/// unmeant, as warnings (frames that show no face).
struct TimelineCheck {
  std::vector<std::string> warnings;
  int frames = 0;  ///< the video's frames (of a sweep: of all its variations)
  double fps = 0;
  int variations = 0;  ///< of a sweep; 0 for a plain timeline
  /// One per speech line: where it is and how its timing was obtained (SpeechTrack::notes);
  /// of a sweep, each different note once.
  std::vector<std::string> notes;
};

/// Loads the timeline at `path` and everything it names (its actor, images, speech);
/// throws InputError (file:line:col and the fix) on the first problem. A sweep
/// (timeline/sweep.h) has every variation checked.
TimelineCheck CheckTimelineFile(const std::string& path);

}  // namespace omokage
