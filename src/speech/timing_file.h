// Timing files: when each phoneme or viseme of a recording is said.
//
// Format (text, one entry a line; a '#' at the start of a word starts a comment, so
// mnemonics such as a# keep theirs; blank lines are ignored):
//
//     # seconds from the start of the recording, then a viseme name or an espeak-ng phoneme
//     0.00  rest
//     0.12  m
//     0.20  a
//     0.41  mouth_o
//
// Each entry holds until the next entry's time; the last one until the end of the recording.
// Times are >= 0, strictly increasing, and before the end of the recording. A symbol is a
// viseme name (rest, mouth_a, mouth_e, mouth_o, mouth_u, mouth_m, mouth_f, mouth_l) or
// an espeak-ng phoneme mnemonic (e.g. a, @, aI, m, f, l, _), mapped by the viseme table,
// or an animator's shape as rhubarb:B or blair:MBP (docs/mouth-cues.md).
//
// The same `timing:` key reads the cue files of Rhubarb Lip Sync (TSV, JSON) and Moho
// switch files (.dat): see cue_files.h for how the format is chosen.
#pragma once

#include <string>
#include <vector>

#include "speech/cue_files.h"
#include "speech/speech_track.h"

namespace omokage {

/// The events of the timing file at `path`, in seconds from the start of its recording, which
/// lasts `wav_seconds`; a Moho file's frames are at `moho_fps`. `format`, when not null,
/// gets the format read. Throws InputError with the file:line:col of a bad entry.
std::vector<PhonemeEvent> ReadTimingFile(const std::string& path, double wav_seconds,
                                         double moho_fps = kDefaultMohoFps,
                                         TimingFormat* format = nullptr);

}  // namespace omokage
