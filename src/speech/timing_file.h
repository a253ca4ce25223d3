// Timing files: when each phoneme or viseme of a recorded WAV is said.
//
// Format (text, one entry a line; a '#' at the start of a word starts a comment, so
// mnemonics such as a# keep theirs; blank lines are ignored):
//
//     # seconds from the start of the WAV, then a viseme name or an espeak-ng phoneme
//     0.00  rest
//     0.12  m
//     0.20  a
//     0.41  mouth_o
//
// Each entry holds until the next entry's time; the last one until the end of the WAV.
// Times are >= 0, strictly increasing, and before the end of the WAV. A symbol is a
// viseme name (rest, mouth_a, mouth_e, mouth_o, mouth_u, mouth_m, mouth_f, mouth_l) or
// an espeak-ng phoneme mnemonic (e.g. a, @, aI, m, f, l, _), mapped by the viseme table.
#pragma once

#include <string>
#include <vector>

#include "speech/speech_track.h"

namespace omokage {

/// The events of the timing file at `path`, in seconds from the start of its WAV, which
/// lasts `wav_seconds`. Throws InputError with the file:line:col of a bad entry.
std::vector<PhonemeEvent> ReadTimingFile(const std::string& path, double wav_seconds);

}  // namespace omokage
