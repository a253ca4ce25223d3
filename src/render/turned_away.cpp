#include "render/turned_away.h"

#include <algorithm>
#include <cstdio>

namespace omokage {
namespace {

std::string Describe(const Timeline& timeline, int first, int last, double widest) {
  char which[64], text[320];
  const bool one = first == last;
  if (one) {
    std::snprintf(which, sizeof which, "frame %d (%.3f s) turns", first, timeline.FrameTime(first));
  } else {
    std::snprintf(which, sizeof which, "frames %d-%d (%.3f-%.3f s) turn", first, last,
                  timeline.FrameTime(first), timeline.FrameTime(last));
  }
  std::snprintf(text, sizeof text,
                "%s the head up to %.0f degrees from the camera, so the face looks away: %s "
                "at most its edge; check the angles and easing of the keyframes around %s",
                which, widest, one ? "it shows" : "they show", one ? "it" : "them");
  return text;
}

}  // namespace

std::vector<std::string> TurnedAwayFrames(const FrameRenderer& frames, int first, int end) {
  constexpr size_t kMostRuns = 3;  // a spinning head would list every turn
  std::vector<std::string> lines;
  int run_start = -1, runs = 0;
  double widest = 0;
  for (int index = first; index <= end; ++index) {
    const Pose pose = index < end ? frames.StateAt(index).pose : Pose{};
    if (index < end && FacesAwayFromCamera(pose)) {
      if (run_start < 0) {
        run_start = index;
        widest = 0;
      }
      widest = std::max(widest, TurnFromCamera(pose));
    } else if (run_start >= 0) {
      if (++runs <= static_cast<int>(kMostRuns)) {
        lines.push_back(Describe(frames.timeline(), run_start, index - 1, widest));
      }
      run_start = -1;
    }
  }
  if (runs > static_cast<int>(kMostRuns)) {
    lines.push_back("and " + std::to_string(runs - kMostRuns) + " more runs of such frames");
  }
  return lines;
}

}  // namespace omokage
