// H.264 (libx264) in MP4 through libavformat/libavcodec/libswscale: BGR frames in, a
// yuv420p video out, moov atom first (+faststart), optional AAC audio alongside.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "util/sound.h"
#include "util/video_settings.h"
#include "video/subtitle_stream.h"

struct AVCodecContext;

namespace omokage {

/// Sets what every video encoder of omokage shares on `c`: the size, one tick per frame
/// (pts = frame number), the threads, and the colour tags of the BGR conversion (BT.601
/// coefficients in limited range, sRGB primaries and transfer, so that players do not
/// guess BT.709 for HD sizes and shift the colours). `global_header`: the container keeps
/// the codec's headers (MP4's avcC), not every keyframe.
void SetUpVideoEncoder(AVCodecContext* c, const VideoSettings& s, int pixel_format,
                       bool global_header);

/// Writes one MP4 file. Frame n is shown at n / fps seconds (timestamps start at 0).
/// Nothing is valid at `path` until Finish() returns: write to a temporary path
/// (OutputFile) and rename.
class Mp4Writer {
 public:
  /// Opens `path` for writing and sets the encoder up. `audio` (may be null) becomes an
  /// AAC track and must outlive the writer; `subtitles` (may be empty) a mov_text track.
  /// Failure when libav cannot do it; InputError on settings libx264 rejects.
  Mp4Writer(const std::string& path, const VideoSettings& settings, const Sound* audio = nullptr,
            const std::vector<SubtitleCue>& subtitles = {});
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  /// Encodes the next frame. `bgr`: height rows of width 8-bit BGR pixels, `stride` bytes
  /// apart.
  void WriteBgr(const std::uint8_t* bgr, int stride);
  /// Flushes the encoder, finishes the audio, writes the trailer (moving the moov atom
  /// to the front) and closes the file.
  void Finish();

  int frames_written() const { return static_cast<int>(next_pts_); }
  const VideoSettings& settings() const { return settings_; }

 private:
  struct Impl;
  /// Sends `frame` (null: flush) and writes every packet the encoder gives back.
  void Encode(bool flush);

  VideoSettings settings_;
  std::int64_t next_pts_ = 0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace omokage
