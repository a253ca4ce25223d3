// Mel-frequency cepstral features of speech, for matching two utterances of the same
// text (docs/method.md, "Alignment").
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace omokage {

/// Analysis frames: a 25 ms window every 10 ms; frame k's window starts at k * kHop s.
inline constexpr double kFeatureHop = 0.010;
inline constexpr double kFeatureWindow = 0.025;

/// Features of one utterance, one row per frame.
struct SpeechFeatures {
  int dims = 0;                  ///< values per frame
  std::vector<float> values;     ///< frames × dims, row-major
  std::vector<float> energy_db;  ///< frame energy, dB relative to full scale
  std::vector<bool> silent;      ///< frames too quiet to be speech
  double silence_db = 0;         ///< the energy below which a frame is silent
  int Frames() const { return static_cast<int>(energy_db.size()); }
  const float* Row(int frame) const { return values.data() + size_t(frame) * dims; }
};

/// Features of `samples` at `sample_rate` Hz, mel bands up to `top_hz` (the same for
/// both utterances being compared): 13 cepstral coefficients (c0..c12) and their deltas.
/// The bands are at `warp` times their frequencies: a voice with a shorter vocal tract
/// (higher formants, e.g. a woman's against a man's) matches another at warp > 1.
/// Each coefficient is normalised over the frames that are speech (mean 0, variance 1),
/// so a different voice, microphone or level still matches. Frames are marked silent by
/// their energy: below `silence_db` when given, else below SilenceThreshold of the
/// utterance's own frames. Throws Failure when the FFT cannot be set up.
SpeechFeatures ComputeSpeechFeatures(const std::vector<float>& samples, int sample_rate,
                                     double top_hz, double warp = 1,
                                     std::optional<double> silence_db = std::nullopt);

/// How loud the speech of an utterance is: the energy (dB) its loudest twentieth of
/// frames reach.
double Loudness(const std::vector<float>& energy_db);

/// The energy (dB) below which a frame is silence: a little above the quietest tenth of
/// the frames (the noise floor) and at most 40 dB under the loudest (a clean recording).
double SilenceThreshold(const std::vector<float>& energy_db);

}  // namespace omokage
