// A timeline's speech as one voice track with phoneme timing, and the mouth shapes that
// follow it, so that a talking head's lips move with its voice.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "speech/speech_line.h"
#include "util/error.h"
#include "util/sound.h"

namespace omokage {

/// One phoneme (or a viseme named directly by a timing file) in video time.
struct PhonemeEvent {
  double start = 0;     ///< seconds, video time
  double end = 0;       ///< seconds, video time, > start
  std::string phoneme;  ///< espeak-ng mnemonic ("a", "@", "m", "_:"), or a viseme name
  /// How far the mouth opens, as a share of the viseme's own strength (0..1): 1 but for
  /// recordings heard without timing or aligned to their transcript, whose loudness sets
  /// it (ScaledByLoudness in mouth_opening.h).
  double gain = 1;
};

/// How well a recording's transcript was aligned to it (docs/method.md, "Alignment").
struct LineAlignment {
  FileLoc loc;            ///< the line in the timeline
  double cost = 0;        ///< mean normalised feature distance where both speak
  double excess = 0;      ///< what the text's order costs beyond the nearby best match
  double confidence = 0;  ///< 0..1: 1 - excess / the largest excess accepted
};

/// The voice of every speech line, mixed into one mono track that starts at video time 0.
struct SpeechTrack {
  Sound sound;                            ///< one span per line; sample 0 at time 0
  std::vector<PhonemeEvent> phonemes;     ///< sorted by start, not overlapping
  double end_time = 0;                    ///< seconds: the end of the last line's audio
  std::vector<LineAlignment> alignments;  ///< one per recording with a transcript, in time order
  /// One per line, in time order: "FILE:LINE:COL: " and how its timing was obtained
  /// (spoken, from its timing file, recognised, or the mouth-opening model), for `check`.
  std::vector<std::string> notes;
};

/// The voice track of `lines` (any order): text lines are spoken by espeak-ng (22050 Hz);
/// recorded lines read their audio file (audio_file.h) and timing file, or align their
/// text to the recording (alignment.h). The track's rate is the recordings' when they all
/// share one of at most 48 kHz, else 48 kHz, and espeak-ng's without recordings; every
/// line is resampled to it. Throws InputError at a line's location when it starts before
/// the previous line has finished speaking, or when its text cannot be aligned.
SpeechTrack SynthesizeSpeech(const std::vector<SpeechLine>& lines);

/// The viseme names, in the order of the table in visemes.cpp ("rest" = no mouth shape).
const std::vector<std::string>& VisemeNames();

/// Mouth-shape weights at video time t. Each phoneme is a smooth bump: it rises from 0 to
/// 1 across its start and falls back across its end, over a blend window of up to 40 ms
/// shared with its neighbour, so the bumps of neighbours sum to 1 (coarticulation: the
/// shape glides, never snaps). `visemes` holds the non-rest viseme expressions (mouth_a,
/// mouth_e, mouth_o, mouth_u, mouth_m, mouth_f, mouth_l) with weight > 0, each bump at its
/// viseme's strength times its event's gain; their weights sum to `amount`, which is 0 when silent
/// and up to 1 while fully speaking. Shapes lead their sound by 20 ms (the lips move before the
/// sound they make).
struct MouthShape {
  std::vector<std::pair<std::string, double>> visemes;
  double amount = 0;
};
MouthShape MouthShapeAt(const SpeechTrack& track, double t);

/// Share of the face expression that speech takes while fully speaking.
inline constexpr double kSpeechShare = 0.8;

/// The keyframed expression combined with speech. Rule: speech takes the mouth but not
/// the whole face: with k = kSpeechShare, the keyframed weights (normalised to sum 1 when
/// their sum is positive) are scaled by (1 - k * a) and each viseme weight w becomes k * w,
/// where a is the speech amount the actor can show. So smiling while talking stays
/// partly smiling, and the result sums to 1. A viseme the actor lacks is replaced by the
/// nearest one it has (mouth_a <-> mouth_e, mouth_o <-> mouth_u, mouth_l -> mouth_e,
/// mouth_f -> mouth_m, ...), else dropped: its share stays with the keyframed expression.
/// Names listed once, in the order: keyframed names first, then new viseme names.
std::vector<std::pair<std::string, double>> CombineWithSpeech(
    const std::vector<std::pair<std::string, double>>& keyframed, const MouthShape& mouth,
    const std::vector<std::string>& actor_expressions);

}  // namespace omokage
