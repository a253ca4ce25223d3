// Mouth-cue files of animators' tools, read as a recorded line's `timing:` and written by
// `omokage cues` (docs/mouth-cues.md):
//
//   Rhubarb TSV    SECONDS<TAB>SHAPE lines, shapes A-H and X; each holds until the next
//   Rhubarb JSON   {"metadata": {...}, "mouthCues": [{"start": S, "end": E, "value": "A"}]}
//   Moho switch    "MohoSwitch1", then FRAME SHAPE lines (frame 1 at 0 s; 24 fps unless
//                  the line says timing_fps:), Preston Blair names or Rhubarb letters
//
// A cue at or after the end of the recording is allowed only when it closes the mouth
// (X, rest: the tools write one at the end) and is dropped; every other rule of the
// hand-made timing file holds (times from 0, increasing, a known shape).
#pragma once

#include <string>
#include <vector>

#include "speech/speech_track.h"
#include "speech/visemes.h"

namespace omokage {

/// Moho counts frames at this rate unless told otherwise (Papagayo's and Rhubarb's
/// default).
inline constexpr double kDefaultMohoFps = 24;

/// The kinds of timing file a `timing:` key reads.
enum class TimingFormat { kSymbols, kRhubarbTsv, kRhubarbJson, kMohoSwitch };

/// The format of the timing file `path` holding `text`: by extension (.json, .dat, .tsv),
/// else by content: "MohoSwitch1" first, '{' first, or entries whose symbols are all
/// Rhubarb's letters (A-H, X) are that format; anything else is the hand-made
/// SECONDS SYMBOL format (timing_file.h).
TimingFormat TimingFormatOf(const std::string& path, const std::string& text);

/// The events of a Rhubarb TSV file's `text` (read from `path`) for a recording of
/// `wav_seconds`. InputError at file:line:col of a bad entry.
std::vector<PhonemeEvent> ParseRhubarbTsv(const std::string& text, const std::string& path,
                                          double wav_seconds);

/// The events of a Rhubarb JSON file's `text`; cues keep their own ends (a gap between
/// two cues shows no shape). InputError at file:line:col of a bad cue.
std::vector<PhonemeEvent> ParseRhubarbJson(const std::string& text, const std::string& path,
                                           double wav_seconds);

/// The events of a Moho switch file's `text`, whose frames are at `fps`. InputError at
/// file:line:col of a bad line.
std::vector<PhonemeEvent> ParseMohoSwitch(const std::string& text, const std::string& path,
                                          double wav_seconds, double fps);

/// One mouth shape from `start` to `end` seconds.
struct MouthCue {
  double start = 0;
  double end = 0;
  VisemeTarget target;  ///< rest for a closed, idle mouth
};

/// The cues of `events` (sorted, not overlapping) up to `end_time`: one per event, and a
/// rest cue wherever no event is (before the first, in gaps), so they tile [0, end_time].
std::vector<MouthCue> MouthCuesOf(const std::vector<PhonemeEvent>& events, double end_time);

/// Whether `path` names a cue file `omokage cues` writes: .tsv, .json or .dat, any case.
bool IsCueFileName(const std::string& path);

/// `cues` as the text of the cue file `path` names (IsCueFileName); `fps` counts a .dat
/// file's frames. Times are written in the fewest digits that read back as the same
/// numbers; a .dat's are rounded to the nearest frame (a later cue on the same frame
/// wins), its closing rest to the frame at or after the end.
std::string FormatMouthCues(const std::vector<MouthCue>& cues, const std::string& path, double fps);

}  // namespace omokage
