// Video with an alpha channel, for compositing: ProRes 4444 (prores_ks, yuva444p10le) in
// MOV with AAC audio, or VP9 (libvpx-vp9, yuva420p; the alpha travels as a second VP9
// stream in the WebM blocks' BlockAdditional) in WebM with Opus audio. BGR frames and
// their matte in; straight (not premultiplied) alpha out.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "util/sound.h"
#include "video/mp4_writer.h"

namespace omokage {

enum class AlphaCodec {
  kProRes4444,  ///< .mov; near lossless, alpha kept exactly (16 bits per sample)
  kVp9,         ///< .webm; lossy at VideoSettings::crf (VP9's constant quality)
};

/// Writes one video file with alpha. Frame n is shown at n / fps seconds. Nothing is
/// valid at `path` until Finish() returns: write to a temporary path (OutputFile) and
/// rename.
class AlphaVideoWriter {
 public:
  /// Opens `path` for writing and sets the encoder up: settings' size, fps and threads
  /// (and crf for VP9; ProRes has no quality setting, preset is libx264's). `audio` (may
  /// be null) becomes an AAC (MOV) or Opus (WebM) track and must outlive the writer.
  /// Failure when libav cannot do it.
  AlphaVideoWriter(const std::string& path, AlphaCodec codec, const VideoSettings& settings,
                   const Sound* audio = nullptr);
  ~AlphaVideoWriter();
  AlphaVideoWriter(const AlphaVideoWriter&) = delete;
  AlphaVideoWriter& operator=(const AlphaVideoWriter&) = delete;

  /// Encodes the next frame: `bgr` height rows of width 8-bit BGR pixels `bgr_stride`
  /// bytes apart, and its opacity `alpha`, height rows of width bytes (0 transparent,
  /// 255 opaque) `alpha_stride` apart.
  void Write(const std::uint8_t* bgr, int bgr_stride, const std::uint8_t* alpha, int alpha_stride);
  /// Flushes the encoder, finishes the audio, writes the trailer and closes the file.
  void Finish();

  int frames_written() const { return static_cast<int>(next_pts_); }

 private:
  struct Impl;
  void Encode(bool flush);
  void FillAlpha(const std::uint8_t* alpha, int stride);

  AlphaCodec codec_;
  VideoSettings settings_;
  std::int64_t next_pts_ = 0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace omokage
