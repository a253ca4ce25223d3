#include "render/check_timeline.h"

#include "render/frame_renderer.h"
#include "render/render_video.h"
#include "render/turned_away.h"
#include "timeline/timeline.h"

namespace omokage {

std::vector<std::string> CheckTimelineFile(const std::string& path) {
  const Timeline timeline = LoadTimeline(path);
  // Binding loads the actor, the background image and the speech, and checks every
  // expression and texture name against the actor.
  const FrameRenderer frames(timeline);
  return TurnedAwayFrames(frames, 0, VideoLengthOf(frames).FrameCount());
}

}  // namespace omokage
