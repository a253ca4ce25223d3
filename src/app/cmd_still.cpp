// omokage still TIMELINE.yaml --time SEC -o OUT.png [--background none]
// omokage still TIMELINE.yaml --times SEC,... -o STRIP.png [--tile PIXELS]
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "app/cli_args.h"
#include "app/commands.h"
#include "render/frame_renderer.h"
#include "render/render_video.h"
#include "render/turned_away.h"
#include "timeline/timeline.h"
#include "util/error.h"
#include "util/file_io.h"
#include "util/image_file.h"
#include "util/interrupt.h"
#include "util/output_file.h"
#include "util/output_guard.h"

namespace omokage {
namespace {

const char kUsage[] =
    "usage: omokage still TIMELINE.yaml --time SEC -o OUT.png [--background none]\n"
    "       omokage still TIMELINE.yaml --times SEC,... -o STRIP.png [--tile PIXELS]\n\n"
    "Writes the frame 'render' encodes at SEC seconds, before encoding: frame\n"
    "round(SEC * fps) of the video. SEC runs from 0 to the end of the video: the\n"
    "timeline's duration, or else the later of its last keyframe and the end of its speech.\n"
    "  -o OUT.png         the picture (.png or .jpg)\n"
    "  --background none  an RGBA PNG: the person, with its matte as alpha, and nothing\n"
    "                     behind (also what a timeline with `background: none` gives)\n"
    "  --times SEC,...    a strip instead: the frames at each time (up to 24), side by\n"
    "                     side, each labelled with its time\n"
    "  --tile PIXELS      the height of each frame in the strip (16..2048; default the\n"
    "                     video's height, at most 320)\n";

constexpr size_t kMaxStripFrames = 24;

// Whether the still is an RGBA picture of the person alone.
bool WantsMatte(const ParsedArgs& args, const Timeline& timeline) {
  if (const auto background = args.Get("background")) {
    if (*background != "none") {
      throw InputError(
          "--background: still takes only 'none' (an RGBA PNG of the person); "
          "the timeline's `background:` sets colours and images");
    }
    return true;
  }
  return timeline.background_none;
}

// The warning `render` gives when the actor cannot show the timeline's gaze.
void WarnIfGazeIgnored(const ParsedArgs& args, const FrameRenderer& frames) {
  if (const std::string gaze = GazeIgnoredWarning(frames); !gaze.empty()) {
    Warn(args.positional[0] + ": " + gaze);
  }
}

// The warnings `render` would give about frames [first, end).
void WarnAbout(const ParsedArgs& args, const FrameRenderer& frames, int first, int end) {
  for (const std::string& warning : TurnedAwayFrames(frames, first, end)) {
    Warn(args.positional[0] + ": " + warning);
  }
}

// `frame` scaled to `height` pixels high with its time written in its corner.
cv::Mat StripTile(const cv::Mat& frame, int height, double seconds) {
  cv::Mat tile;
  const int width = std::max(1, frame.cols * height / frame.rows);
  cv::resize(frame, tile, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  char label[32];
  std::snprintf(label, sizeof label, "%.2f s", seconds);
  const double scale = std::max(0.35, height / 400.0);
  const cv::Point corner(6, height - 8);
  cv::putText(tile, label, corner, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar::all(0), 3,
              cv::LINE_AA);  // a dark rim keeps the label readable on light backgrounds
  cv::putText(tile, label, corner, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar::all(255), 1,
              cv::LINE_AA);
  return tile;
}

// The frame index of each of `times`, errors naming --times.
std::vector<int> StripFrames(const FrameRenderer& frames, const std::vector<double>& times) {
  std::vector<int> indices;
  for (double seconds : times) {
    try {
      indices.push_back(VideoLengthOf(frames).FrameAtTime(seconds));
    } catch (const InputError& e) {
      throw InputError("--times: " + e.detail());
    }
  }
  return indices;
}

// Writes the strip of --times; the frames are those 'render' encodes.
int WriteStrip(const ParsedArgs& args, const Timeline& timeline, const std::string& output) {
  const std::vector<double> times =
      ParseNumberList("times", *args.Get("times"), 0, 1e6, kMaxStripFrames, "0,1.5,3");
  const int tile_height = args.GetInt("tile").value_or(std::min(timeline.video.height, 320));
  if (tile_height < 16 || tile_height > 2048) {
    throw InputError("--tile wants the strip's height in pixels, 16..2048; got " +
                     std::to_string(tile_height));
  }
  const FrameRenderer frames(timeline);
  CheckNotAnInput(output);
  WarnIfGazeIgnored(args, frames);
  const std::vector<int> indices = StripFrames(frames, times);
  const int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<cv::Mat> tiles;
  for (size_t i = 0; i < indices.size(); ++i) {
    WarnAbout(args, frames, indices[i], indices[i] + 1);
    tiles.push_back(StripTile(frames.Render(indices[i], threads), tile_height, times[i]));
  }
  cv::Mat strip;
  cv::hconcat(tiles, strip);
  WriteImageAtomically(output, strip);
  return 0;
}

}  // namespace

int RunStill(const Args& argv) {
  const ParsedArgs args =
      ParseArgs("still", argv, {"output", "time", "times", "tile", "background"}, {"help"});
  if (args.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (args.positional.size() != 1) {
    throw InputError("still wants one TIMELINE.yaml (see 'omokage still --help')");
  }
  const bool strip = args.Has("times");
  if (strip && args.Has("time")) {
    throw InputError(
        "still takes --time SEC for one frame or --times SEC,... for a strip, "
        "not both");
  }
  if (!strip && args.Has("tile")) throw InputError("--tile sets a strip's height: give --times");
  const auto seconds = args.GetDouble("time");
  if (!seconds && !strip) {
    throw InputError(
        "still needs --time SEC, the time of the frame in seconds (or --times "
        "SEC,... for a strip)");
  }
  const auto output = args.Get("output");
  if (!output) throw InputError("still needs -o OUT.png, the image to write");
  CheckOutputPath(*output);
  if (OutputImageFormat(*output).empty()) {
    throw InputError(FileLoc{*output},
                     "cannot write images of this type; give a .png or .jpg "
                     "name");
  }
  InstallInterruptHandlers();  // a signal then removes the temporary picture too
  Timeline timeline = LoadTimeline(args.positional[0]);
  const bool matte = WantsMatte(args, timeline);
  if (strip) {
    if (args.Has("background")) {
      throw InputError(
          "--background none makes one transparent frame; a strip is opaque "
          "(drop --background, or use --time)");
    }
    return WriteStrip(args, timeline, *output);
  }
  if (matte && OutputImageFormat(*output) != ".png") {
    throw InputError(FileLoc{*output},
                     "a picture with a transparent background is a PNG (JPEG "
                     "has no alpha); give a .png name");
  }
  if (matte) {  // --background none overrides the timeline's colours and image
    timeline.background_none = true;
    timeline.background_image.clear();
  }
  // The speech is spoken here, and the video's length depends on where it ends.
  const FrameRenderer frames(timeline);
  CheckNotAnInput(*output);  // the actor's photos and points are read by now
  WarnIfGazeIgnored(args, frames);
  int frame = 0;
  try {
    frame = VideoLengthOf(frames).FrameAtTime(*seconds);
  } catch (const InputError& e) {
    throw InputError("--time: " + e.detail());
  }
  WarnAbout(args, frames, frame, frame + 1);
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
