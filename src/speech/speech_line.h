// One spoken line of a timeline (contract.md, "Speech").
#pragma once

#include <optional>
#include <string>

#include "util/error.h"

namespace omokage {

struct SpeechLine {
  double time = 0;               ///< seconds from the start of the video
  std::string text;              ///< what is said (text mode)
  std::string voice = "en";      ///< an espeak-ng voice name
  std::optional<int> rate;       ///< words per minute (espeak-ng), default when absent
  std::optional<int> pitch;      ///< 0..100 (espeak-ng), default when absent
  std::string audio_file;        ///< recorded mode: a WAV file (resolved path), else empty
  std::string timing_file;       ///< recorded mode: phoneme/viseme timing file, else empty
  FileLoc loc;                   ///< where the line is in the timeline, for errors
};

}  // namespace omokage
