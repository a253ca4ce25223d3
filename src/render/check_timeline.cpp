#include "render/check_timeline.h"

#include "render/frame_renderer.h"
#include "timeline/timeline.h"

namespace omokage {

void CheckTimelineFile(const std::string& path) {
  const Timeline timeline = LoadTimeline(path);
  // Binding loads the actor, the background image and the speech, and checks every
  // expression and texture name against the actor.
  const FrameRenderer frames(timeline);
  (void)frames;
}

}  // namespace omokage
