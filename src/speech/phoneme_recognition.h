// Timing heard in a recording that comes with neither text nor a timing file
// (docs/contract.md, "Speech"; docs/method.md, "Lip sync from a recording"): English phonemes
// recognised by PocketSphinx in allphone mode, or, for other languages and without the model, the
// mouth opening that follows the loudness (mouth_opening.h).
#pragma once

#include <string>
#include <vector>

#include "speech/speech_track.h"

namespace omokage {

/// PocketSphinx's models want 16 kHz mono.
inline constexpr int kRecognitionRate = 16000;

/// A recording shorter than this holds too few 10 ms frames to hear phonemes in; such a
/// line is refused when the timeline is read (speech_line.cpp).
inline constexpr double kMinRecognisedSeconds = 0.1;

/// The folder of PocketSphinx's en-us models: $OMOKAGE_POCKETSPHINX_MODEL when set, else
/// Debian's pocketsphinx-en-us (/usr/share/pocketsphinx/model/en-us). It holds the
/// acoustic model folder en-us/ and the phone language model en-us-phone.lm.bin.
std::string PocketSphinxModelDir();

/// True when PocketSphinxModelDir() holds both the acoustic and the phone model.
bool HavePocketSphinxModel();

/// True when `language` (a language tag such as en, en-us, en-GB) is English, the only
/// language PocketSphinx's packaged model hears.
bool IsEnglishLanguage(const std::string& language);

/// The espeak-ng mnemonic (visemes.cpp reads it) of a CMU/ARPAbet phone of PocketSphinx's
/// en-us model ("AA" -> "A:", "M" -> "m"); "_" (rest) for SIL, fillers (+NSN+, +SPN+,
/// ...) and anything unknown. The table is in docs/mouth-cues.md.
std::string EspeakOfArpabet(const std::string& phone);

/// The phonemes PocketSphinx hears in `samples` (kRecognitionRate Hz mono, [-1, 1]), in
/// seconds from the first sample, as espeak-ng mnemonics; silences are "_". Events are
/// sorted, do not overlap and end by the end of the samples. Time and memory grow with
/// the length alone (the decoder keeps its lattice for one utterance). Throws
/// std::runtime_error when the decoder fails to start (a damaged model).
std::vector<PhonemeEvent> RecognisePhonemes(const std::vector<float>& samples);

/// Where `samples` (`rate` Hz) stay below their silence threshold (mouth_opening.h) for
/// 30 ms or more, `events` (tiling the samples, seconds from the first) become rest,
/// whatever was heard or aligned there: noise heard as breath, a stop's closure merged into
/// its vowel, a transcript's sounds warped into a pause. With `keep_closures`, m, b and p
/// keep their shut lips in the silence (their closure is silent). The result tiles the
/// samples, neighbours of one phoneme merged.
std::vector<PhonemeEvent> GatedBySilence(const std::vector<PhonemeEvent>& events,
                                         const std::vector<float>& samples, int rate,
                                         bool keep_closures = false);

/// How a recording without timing got its timing, and the events.
struct HeardTiming {
  std::vector<PhonemeEvent> phonemes;  ///< seconds from the start of the recording
  std::string note;                    ///< one line for `check`: how the timing was found
};

/// The timing of `samples` (kRecognitionRate Hz mono) spoken in `language`: recognised
/// phonemes for English when the model is present, else the mouth-opening model. A
/// recording without any sound above the silence threshold gives one rest event and a
/// note saying so.
HeardTiming TimingFromAudio(const std::vector<float>& samples, const std::string& language);

}  // namespace omokage
