// The speech lines as subtitles (`render --subtitles FILE.srt|FILE.vtt`): each line's
// text from the moment its voice starts to the moment it ends, in the video's time.
#pragma once

#include <string>
#include <vector>

#include "render/frame_renderer.h"

namespace omokage {

struct SubtitleCue {
  double start = 0;  ///< seconds, video time (0 at the first frame written)
  double end = 0;    ///< seconds, > start
  std::string text;  ///< one line of text
};

/// When each line with text is heard, in timeline time (its voice's first to last
/// sample), in time order. The voice track holds one span per line, in time order.
std::vector<SubtitleCue> SpokenLines(const FrameRenderer& frames);

/// The cues of the speech heard in frames [first, end): lines with text whose voice plays
/// then, cut to those frames, in time order. Recorded lines without text have none.
std::vector<SubtitleCue> SubtitleCues(const FrameRenderer& frames, int first, int end);

/// Whether `path` names a subtitle file: .srt (SubRip) or .vtt (WebVTT), any case.
bool IsSubtitleFileName(const std::string& path);

/// The cues as a SubRip or WebVTT file's text, by `path`'s extension.
std::string FormatSubtitles(const std::vector<SubtitleCue>& cues, const std::string& path);

}  // namespace omokage
