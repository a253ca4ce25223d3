// The main job's pipeline: synthesis threads make frames ahead of the encoder, which
// writes them in order; a bounded queue between them keeps memory flat whatever the
// video's length.
#pragma once

#include <string>

#include "render/frame_renderer.h"
#include "timeline/output_name.h"
#include "timeline/video_length.h"
#include "video/mp4_writer.h"

namespace omokage {

struct RenderJob {
  std::string output;  ///< the destination: a video file, or a PNG sequence's pattern
  OutputKind kind = OutputKind::kMp4;  ///< what to write there
  int first_frame = 0;                 ///< range of timeline frames [first_frame, end_frame)
  int end_frame = 0;
  int threads = 0;  ///< synthesis threads, 0 = one per core
  VideoSettings encoder;
  bool quiet = false;  ///< no progress on stderr
};

/// How long the video of `frames` lasts: VideoLength's rule with the end of the
/// timeline's voice. `render`, `still` and `--frames` all take the length from here.
VideoLength VideoLengthOf(const FrameRenderer& frames);

/// Frames in flight between synthesis and the encoder, per synthesis thread.
inline constexpr int kFramesInFlightPerThread = 2;

/// Renders `job`'s frames of `frames` to job.output; timestamps start at 0 at
/// job.first_frame and the voice is cut to the same frames, so ranges rendered apart can
/// be concatenated. A PNG sequence has no sound, and its files are numbered by the
/// timeline's frames, so pieces fill one folder. The output appears only when complete.
/// Returns 0, or 128 + the signal when SIGINT/SIGTERM arrived (after
/// InstallInterruptHandlers), with nothing written at the destination.
int RenderVideo(const FrameRenderer& frames, const RenderJob& job);

}  // namespace omokage
