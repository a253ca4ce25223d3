// The mouth-opening model (docs/method.md, "Lip sync from a recording"): the mouth opens as far as
// the voice is loud, and closes in silence. It knows no phonemes, so it serves any language and any
// recording, for lines PocketSphinx cannot hear (phoneme_recognition.h). The same loudness
// sizes the phonemes heard or aligned in a recording (ScaledByLoudness).
#pragma once

#include <vector>

#include "speech/speech_track.h"

namespace omokage {

/// The loudness of `samples` (`rate` Hz) in 10 ms frames: the RMS of each frame, frame i
/// covering [i * 10 ms, (i + 1) * 10 ms).
std::vector<double> LoudnessEnvelope(const std::vector<float>& samples, int rate);

/// The RMS below which a frame of `envelope` counts as silence: twice the noise floor
/// (the 10th percentile of the frames), and at least 3% of the loudest frame (-30 dB) and
/// kSilentRms.
double SilenceThreshold(const std::vector<double>& envelope);

/// An RMS below which a whole recording is silent (-80 dB of full scale).
inline constexpr double kSilentRms = 1e-4;

/// A span of time, seconds from the first sample.
struct Span {
  double start = 0;
  double end = 0;
};

/// The spans of `samples` (`rate` Hz) below SilenceThreshold for at least `min_seconds`
/// (whole 10 ms frames), in order.
std::vector<Span> SilentSpans(const std::vector<float>& samples, int rate, double min_seconds);

/// The mouth of `samples` (`rate` Hz) as events from the start of the samples: "_" (rest)
/// in silence, else one of three openings of mouth_a by the loudness in dB between the
/// silence threshold and the loudest frame (the espeak-ng mnemonics "@" 0.5, "V" 0.8,
/// "a" 1.0 of visemes.cpp), each held at least 50 ms so the mouth does not flutter.
std::vector<PhonemeEvent> MouthOpeningEvents(const std::vector<float>& samples, int rate);

/// `events` (seconds from the first of `samples`, `rate` Hz) with the mouth opening as far
/// as the voice is loud (docs/method.md, "Lip sync from a recording"): each spoken event,
/// cut into pieces of about 50 ms, gets as gain the RMS over the piece against the loud
/// level of the voice within 5 s around it (the 90th percentile of the frames above
/// SilenceThreshold), clamped to [0.2, 1]. So a loud vowel opens as wide as its viseme says,
/// a quiet one less, a mumbled consonant or a breath least. Rests and the lips' closures
/// (mouth_m, mouth_f: the lips touch however loud) stay whole with gain 1. The events
/// still tile what they tiled, in order.
std::vector<PhonemeEvent> ScaledByLoudness(const std::vector<PhonemeEvent>& events,
                                           const std::vector<float>& samples, int rate);

}  // namespace omokage
