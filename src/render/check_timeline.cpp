#include "render/check_timeline.h"

#include <algorithm>

#include "render/frame_renderer.h"
#include "render/render_video.h"
#include "render/turned_away.h"
#include "timeline/sweep.h"
#include "timeline/timeline.h"
#include "util/file_io.h"

namespace omokage {
namespace {

// Binding loads the actor, the background image and the speech, and checks every
// expression and texture name against the actor.
void CheckBound(const Timeline& timeline, std::shared_ptr<const FaceEngine> engine,
                const std::string& prefix, TimelineCheck& check) {
  const FrameRenderer frames(timeline, std::move(engine));
  const int count = VideoLengthOf(frames).FrameCount();
  if (const std::string gaze = GazeIgnoredWarning(frames); !gaze.empty()) {
    check.warnings.push_back(prefix + gaze);
  }
  for (const std::string& warning : TurnedAwayFrames(frames, 0, count)) {
    check.warnings.push_back(prefix + warning);
  }
  // A sweep's variations mostly share their speech: each note is listed once.
  if (const SpeechTrack* speech = frames.speech()) {
    for (const std::string& note : speech->notes) {
      if (std::find(check.notes.begin(), check.notes.end(), note) == check.notes.end()) {
        check.notes.push_back(note);
      }
    }
  }
  check.frames += count;
  check.fps = timeline.video.fps;
}

}  // namespace

TimelineCheck CheckTimelineFile(const std::string& path) {
  TimelineCheck check;
  const std::string text = ReadWholeFile(path);
  if (!IsSweepText(text)) {
    const Timeline timeline = ParseTimeline(text, path);
    CheckBound(timeline, LoadEngine(timeline), "", check);
    return check;
  }
  const Sweep sweep = ParseSweep(text, path);
  EngineCache engines;
  for (int k = 0; k < sweep.count; ++k) {
    const Variation variation = MakeVariation(sweep, k);
    CheckBound(variation.timeline, engines.For(variation.timeline),
               "variation " + std::to_string(k) + ": ", check);
  }
  check.variations = sweep.count;
  return check;
}

}  // namespace omokage
