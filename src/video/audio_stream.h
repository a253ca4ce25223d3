// The AAC audio stream of an MP4 being written: resampled with libswresample, encoded
// with libavcodec's AAC encoder, interleaved with the video as it goes.
#pragma once

#include <memory>

#include "video/audio_track.h"

struct AVFormatContext;

namespace omokage {

class AudioStream {
 public:
  /// Adds the stream to `format` (before avformat_write_header). `track` must outlive this.
  AudioStream(AVFormatContext* format, const AudioTrack& track);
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
