// The audio stream of a video being written: resampled with libswresample, encoded
// with libavcodec's AAC encoder (MP4, MOV) or libopus (WebM), interleaved with the video
// as it goes.
#pragma once

#include <memory>

#include "util/sound.h"

struct AVFormatContext;

namespace omokage {

enum class AudioCodec {
  kAac,   ///< libavcodec's own AAC-LC, 96 kbit/s
  kOpus,  ///< libopus at 48 kHz, 96 kbit/s: what WebM carries (it takes no AAC)
};

class AudioStream {
 public:
  /// Adds the stream to `format` (before avformat_write_header). `track` must outlive this.
  AudioStream(AVFormatContext* format, const Sound& track, AudioCodec codec = AudioCodec::kAac);
  ~AudioStream();
  AudioStream(const AudioStream&) = delete;
  AudioStream& operator=(const AudioStream&) = delete;

  /// Call after avformat_write_header (the muxer may change the stream time base).
  void Open();
  /// Encodes and writes (av_interleaved_write_frame) the audio up to `seconds` of
  /// video time, so that memory stays bounded however long the video is.
  void WriteUntil(double seconds);
  /// Writes the rest of the track (up to `end_seconds`, cut there) and flushes the encoder.
  void Finish(double end_seconds);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace omokage
