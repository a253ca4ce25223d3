// The speech lines as subtitles: each line's text from the moment its voice starts to the
// moment it ends, in the video's time; inside an MP4 (a mov_text track) and, with
// `render --subtitles FILE.srt|FILE.vtt`, as a file.
#pragma once

#include <string>
#include <vector>

#include "render/frame_renderer.h"
#include "video/subtitle_stream.h"

namespace omokage {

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
