#include "app/render_options.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "timeline/output_name.h"
#include "util/did_you_mean.h"
#include "util/error.h"
#include "util/output_guard.h"

namespace omokage {
namespace {

// A rough upper estimate of a render's memory, in bytes: libx264 keeps some 50 frames
// (its lookahead, references, B-frames and frame threads) of about 6 bytes per pixel (the
// planes, their half-pixel copies and the lookahead's quarter-size ones), and every
// synthesis thread has two BGR frames in flight, the pool a few more.
double EstimatedRenderBytes(const VideoSettings& e, int synthesis_threads) {
  const double pixels = double(e.width) * e.height;
  const double x264_frames = 50;
  const double our_frames = kFramesInFlightPerThread * synthesis_threads + 4;
  return pixels * (6 * x264_frames + 3 * our_frames);
}

double PhysicalMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0;
}

}  // namespace

// The kind of output comes from its name; a device or pipe gets MP4, and a link goes by
// its target's name.
OutputKind KindOfOutput(const std::string& path) {
  if (const auto kind = OutputKindOfName(path)) return *kind;
  if (IsSpecialFile(path)) return OutputKind::kMp4;
  if (const auto kind = OutputKindOfName(RenameTarget(path))) {
    if (*kind != OutputKind::kPngFrames) return *kind;
  }
  throw InputError(
      FileLoc{path},
      std::string("render cannot write this kind of output; give a name for ") + kOutputNames);
}

void CheckMemoryFits(const RenderJob& job, const std::string& timeline_file, int videos_at_once) {
  const int threads =
      job.threads > 0 ? job.threads : std::max(1, int(std::thread::hardware_concurrency()));
  const double needed = videos_at_once * EstimatedRenderBytes(job.encoder, threads);
  const double have = PhysicalMemoryBytes();
  if (have <= 0 || needed <= have) return;
  char text[240];
  std::snprintf(text, sizeof text,
                "%s%dx%d video%s with %d synthesis threads need%s about %.1f GB of memory to "
                "render, more than this machine's %.1f GB; make it smaller or give fewer "
                "--threads%s",
                videos_at_once == 1 ? "a " : (std::to_string(videos_at_once) + " ").c_str(),
                job.encoder.width, job.encoder.height, videos_at_once == 1 ? "" : "s", threads,
                videos_at_once == 1 ? "s" : "", needed / 1e9, have / 1e9,
                videos_at_once == 1 ? "" : " or --jobs");
  throw InputError(FileLoc{timeline_file}, text);
}

VideoSettings EncoderFor(const Timeline& t, const ParsedArgs& args) {
  VideoSettings e = t.video;
  if (auto crf = args.GetInt("crf")) {
    if (*crf < 0 || *crf > 51)
      throw InputError("--crf wants 0..51 (lower is better), got " + std::to_string(*crf));
    e.crf = *crf;
  }
  if (auto preset = args.Get("preset")) {
    const auto& presets = X264Presets();
    if (std::find(presets.begin(), presets.end(), *preset) == presets.end()) {
      throw InputError("--preset: unknown libx264 preset '" + *preset + "'" +
                       DidYouMeanHint(*preset, presets) +
                       " (ultrafast, superfast, veryfast, faster, fast, medium, slow, slower, "
                       "veryslow, placebo)");
    }
    e.preset = *preset;
  }
  return e;
}

}  // namespace omokage
