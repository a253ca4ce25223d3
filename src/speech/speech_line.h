// One spoken line of a timeline (docs/contract.md, "Speech").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "util/error.h"

namespace omokage {

struct SpeechLine {
  double time = 0;              ///< seconds from the start of the video
  std::string text;             ///< what is said (text mode)
  std::string voice = "en";     ///< an espeak-ng voice name
  std::optional<int> rate;      ///< words per minute (espeak-ng), default when absent
  std::optional<int> pitch;     ///< 0..100 (espeak-ng), default when absent
  std::string audio_file;       ///< recorded mode: an audio file (resolved path), else empty
  std::string timing_file;      ///< recorded mode: phoneme/viseme timing file; empty when the
                                ///< recording's timing comes from aligning `text` to it, or
                                ///< from hearing it
  double timing_fps = 24;       ///< recorded mode: the frame rate of a Moho (.dat) timing file
  std::string language = "en";  ///< a recording without timing: the language it speaks
  FileLoc loc;                  ///< where the line is in the timeline, for errors

  /// A recording whose phonemes come from its transcript (`text`), not a timing file.
  bool IsAligned() const { return !audio_file.empty() && timing_file.empty() && !text.empty(); }
};

}  // namespace omokage

namespace YAML {
class Node;
}

namespace omokage {

/// Limits of a timeline's speech: the text of one line, of all lines together (the voice
/// is held in memory, about 5 MB per minute), and the latest start.
inline constexpr size_t kMaxLineTextBytes = 10000;
inline constexpr size_t kMaxSpeechTextBytes = 50000;
inline constexpr double kMaxSpeechStart = 86400;

/// The `speech:` list of a timeline: each entry's time, text, voice, rate, pitch (or a
/// recorded `audio:` file with its `timing:` file, paths relative to `timeline_file`, and
/// `timing_fps:` for a Moho switch file's frames; or a recorded `audio:` file with the
/// `text:` it says, and the voice, rate and pitch espeak-ng aligns it with; or a
/// recording alone, with its `language:`, whose timing is heard in it:
/// phoneme_recognition.h).
/// Throws InputError with the entry's file:line:col on bad entries.
std::vector<SpeechLine> ParseSpeechLines(const YAML::Node& speech,
                                         const std::string& timeline_file);

}  // namespace omokage
