// A recording and its transcript: the phonemes of the text, as espeak-ng says them,
// placed on the recording's clock by warping espeak-ng's speech onto it (docs/method.md,
// "Alignment"; the line form is in docs/contract.md, "Speech").
#pragma once

#include <string>
#include <vector>

#include "speech/espeak_voice.h"
#include "speech/speech_line.h"
#include "speech/speech_track.h"

namespace omokage {

/// When a recording matches its text (docs/performance.md, "Alignment"). The cost is the
/// mean feature distance along the path where both speak; its excess is what the path
/// loses to keeping the text's order, against each frame's best match within a second
/// (WarpPath::nearby_cost). Another voice raises both, other words the excess: espeak-ng's
/// other voices saying the text lose 0.01–0.14, saying other words 0.26 and more (0.17
/// under noise at 10 dB SNR).
struct AlignmentLimits {
  double max_excess = 0.2;  ///< refused above: other words
  double max_cost = 1.25;   ///< refused above: no likeness at all (other voices 0.3–0.95)
};

/// A pause in the recording at least this long (seconds) that the text has no pause for
/// becomes a pause ("_", mouth at rest) of its own.
inline constexpr double kMinInsertedPause = 0.1;

/// The phonemes of a recording, and how well its speech matched.
struct AlignedSpeech {
  std::vector<PhonemeEvent> phonemes;  ///< seconds from the recording's first sample
  /// Where each of espeak-ng's phonemes starts in the recording (seconds; one per
  /// phoneme of the reference, in its order, a start inside a pause moved to its end).
  std::vector<double> starts;
  double cost = 0;          ///< mean normalised feature distance where both speak
  double excess = 0;        ///< cost - the nearby best (AlignmentLimits)
  double confidence = 0;    ///< 1 - excess / max_excess, in [0, 1]
  double speech_ratio = 0;  ///< seconds of speech in the recording per second of espeak-ng's
};

/// Aligns `reference` (espeak-ng's utterance of the text, at `reference_rate` Hz) to
/// `recording` (mono, `recording_rate` Hz), named `recording_name` in errors. Throws
/// InputError without a location when it cannot: the text has nothing to say, the
/// recording has no speech, its speech lasts less than a third or more than three times
/// espeak-ng's, or the match is beyond `limits`. `source_rate`, when not 0, is the rate
/// the recording was made at before it was resampled to `recording_rate`: the features
/// use no band above what it holds.
AlignedSpeech AlignToReference(const std::vector<float>& recording, int recording_rate,
                               const EspeakUtterance& reference, int reference_rate,
                               const std::string& recording_name,
                               const AlignmentLimits& limits = {}, int source_rate = 0);

/// Aligns the text of `line` (spoken by espeak-ng with the line's voice, rate and pitch)
/// to `recording`, its audio file's samples at `recording_rate` Hz (the file itself at
/// `source_rate`). Errors as AlignToReference.
AlignedSpeech AlignTranscript(const std::vector<float>& recording, int recording_rate,
                              const SpeechLine& line, int source_rate);

}  // namespace omokage
