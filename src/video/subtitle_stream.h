// Subtitles inside an MP4: timed text (mov_text, what MP4 players read as a subtitle
// track), encoded with libavcodec and interleaved by the muxer.
#pragma once

#include <memory>
#include <string>
#include <vector>

struct AVFormatContext;

namespace omokage {

struct SubtitleCue {
  double start = 0;  ///< seconds, video time
  double end = 0;    ///< seconds, > start
  std::string text;  ///< one line of text
};

class SubtitleStream {
 public:
  /// Adds a mov_text stream to `format` (before avformat_write_header). Failure when
  /// libavcodec has no mov_text encoder.
  explicit SubtitleStream(AVFormatContext* format);
  ~SubtitleStream();
  SubtitleStream(const SubtitleStream&) = delete;
  SubtitleStream& operator=(const SubtitleStream&) = delete;

  /// Encodes and writes every cue (after avformat_write_header); the muxer holds them
  /// until the video reaches their time.
  void Write(const std::vector<SubtitleCue>& cues);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace omokage
