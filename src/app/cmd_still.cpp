// omokage still TIMELINE.yaml --time SEC -o OUT.png [--background none]
#include <cstdio>
#include <thread>

#include "util/file_io.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "render/frame_renderer.h"
#include "render/render_video.h"
#include "render/turned_away.h"
#include "timeline/timeline.h"
#include "util/error.h"
#include "util/image_file.h"
#include "util/interrupt.h"
#include "util/output_guard.h"
#include "util/output_file.h"

namespace omokage {
namespace {

const char kUsage[] =
    "usage: omokage still TIMELINE.yaml --time SEC -o OUT.png [--background none]\n\n"
    "Writes the frame 'render' encodes at SEC seconds, before encoding: frame\n"
    "round(SEC * fps) of the video. SEC runs from 0 to the end of the video: the\n"
    "timeline's duration, or else the later of its last keyframe and the end of its speech.\n"
    "  -o OUT.png         the picture (.png or .jpg)\n"
    "  --background none  an RGBA PNG: the person, with its matte as alpha, and nothing\n"
    "                     behind (also what a timeline with `background: none` gives)\n";

// Whether the still is an RGBA picture of the person alone.
bool WantsMatte(const ParsedArgs& args, const Timeline& timeline) {
  if (const auto background = args.Get("background")) {
    if (*background != "none") {
      throw InputError("--background: still takes only 'none' (an RGBA PNG of the person); "
                       "the timeline's `background:` sets colours and images");
    }
    return true;
  }
  return timeline.background_none;
}

}  // namespace

int RunStill(const Args& argv) {
  const ParsedArgs args = ParseArgs("still", argv, {"output", "time", "background"}, {"help"});
  if (args.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (args.positional.size() != 1) {
    throw InputError("still wants one TIMELINE.yaml (see 'omokage still --help')");
  }
  const auto seconds = args.GetDouble("time");
  if (!seconds) throw InputError("still needs --time SEC, the time of the frame in seconds");
  const auto output = args.Get("output");
  if (!output) throw InputError("still needs -o OUT.png, the image to write");
  CheckOutputPath(*output);
  if (OutputImageFormat(*output).empty()) {
    throw InputError(FileLoc{*output}, "cannot write images of this type; give a .png or .jpg "
                                       "name");
  }
  InstallInterruptHandlers();  // a signal then removes the temporary picture too
  Timeline timeline = LoadTimeline(args.positional[0]);
  const bool matte = WantsMatte(args, timeline);
  if (matte && OutputImageFormat(*output) != ".png") {
    throw InputError(FileLoc{*output}, "a picture with a transparent background is a PNG (JPEG "
                                       "has no alpha); give a .png name");
  }
  if (matte) {  // --background none overrides the timeline's colours and image
    timeline.background_none = true;
    timeline.background_image.clear();
  }
  // The speech is spoken here, and the video's length depends on where it ends.
  const FrameRenderer frames(timeline);
  CheckNotAnInput(*output);  // the actor's photos and points are read by now
  int frame = 0;
  try {
    frame = VideoLengthOf(frames).FrameAtTime(*seconds);
  } catch (const InputError& e) {
    throw InputError("--time: " + e.detail());
  }
  for (const std::string& warning : TurnedAwayFrames(frames, frame, frame + 1)) {
    Warn(args.positional[0] + ": " + warning);
  }
  const int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (!matte) {
    WriteImageAtomically(*output, frames.Render(frame, threads));
    return 0;
  }
  cv::Mat alpha;
  const cv::Mat colour = frames.RenderMatted(frame, threads, alpha);
  cv::Mat bgra;
  const cv::Mat planes[] = {colour, alpha};
  cv::merge(planes, 2, bgra);
  WriteImageAtomically(*output, bgra);
  return 0;
}

}  // namespace omokage
