// libespeak-ng behind one global mutex (it is not thread-safe): voices and in-memory
// synthesis with phoneme timing.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace omokage {

/// One phoneme as espeak-ng reported it, relative to the start of its utterance.
struct EspeakPhoneme {
  double start = 0;  ///< seconds from the utterance's first sample
  std::string name;  ///< espeak-ng mnemonic, e.g. "a", "aI", "m", "_:"
};

/// Speech of one utterance: mono samples at EspeakSampleRate() and its phonemes in order.
struct EspeakUtterance {
  std::vector<float> samples;           ///< #S samples in [-1, 1]
  std::vector<EspeakPhoneme> phonemes;  ///< sorted by start
};

/// In a process just forked from one that may have started espeak-ng: a speech server
/// of its own (the one it inherited answers its parent). Call before any other thread.
void EspeakAfterFork();

/// The sample rate espeak-ng speaks at (Hz). Throws Failure when espeak-ng's data is missing.
int EspeakSampleRate();

/// Whether espeak-ng has a voice by that name ("en", "en-us", "fr", "en+f3", ...).
bool EspeakHasVoice(const std::string& voice);

/// The language identifiers of every installed voice ("af", "en-us", ...), for suggestions.
std::vector<std::string> EspeakVoiceNames();

/// Speaks `text` (UTF-8) with `voice`; `rate` in words per minute and `pitch` 0..100
/// when given. Throws Failure when espeak-ng fails.
EspeakUtterance EspeakSpeak(const std::string& text, const std::string& voice,
                            std::optional<int> rate, std::optional<int> pitch);

}  // namespace omokage
