// Nods on stressed syllables (docs/contract.md, "Timeline": `idle: {nods: true}`): a
// speaker's head dips a little on the syllables the voice leans on. Stress is read from
// the voice itself, so spoken, aligned, heard and timed lines all nod alike.
#pragma once

#include <vector>

#include "speech/speech_track.h"

namespace omokage {

/// At amount 1 a nod tips the head this far down (degrees) and back, over kNodSeconds.
inline constexpr double kNodDegrees = 1.5;
inline constexpr double kNodSeconds = 0.4;
/// Two nods start at least this far apart (seconds).
inline constexpr double kNodGap = 0.6;

/// The start times (seconds, video time, in order) of the stressed syllables of `track`:
/// its vowels taken loudest first (RMS of the voice over each), each at least kNodGap
/// from those taken before, down to 0.8 of the loud level of its vowels (their 80th
/// percentile).
std::vector<double> StressedSyllables(const SpeechTrack& track);

/// The pitch the nods add at `seconds`, degrees (< 0: the head tips down, as in
/// docs/contract.md's angles): each nod is a raised cosine of depth kNodDegrees × amount
/// that starts 0.1 s before its syllable and lasts kNodSeconds; 0 between nods.
double NodPitchAt(const std::vector<double>& stresses, double seconds, double amount);

}  // namespace omokage
