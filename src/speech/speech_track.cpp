#include "speech/speech_track.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "speech/alignment.h"
#include "speech/audio_file.h"
#include "speech/espeak_voice.h"
#include "speech/mouth_opening.h"
#include "speech/phoneme_recognition.h"
#include "speech/timing_file.h"

namespace omokage {
namespace {

// One line's sound and timing, relative to the line's start.
struct Utterance {
  std::vector<float> samples;              // #S at the track's rate
  std::vector<PhonemeEvent> phonemes;      // seconds from the line's start
  std::optional<LineAlignment> alignment;  // a recording's transcript: how well it matched
  std::string note;                        // how the timing was obtained (SpeechTrack::notes)
};

// The highest rate of a track (docs/contract.md, "Speech"): speech carries little above
// 10 kHz, and the track is held in memory.
constexpr int kMaxTrackRate = 48000;

// Linear interpolation from `from` Hz to `to` Hz: espeak-ng's speech carries little above
// 5 kHz, so this is enough to join it to a recording's rate.
std::vector<float> Resampled(const std::vector<float>& in, int from, int to) {
  if (from == to || in.empty()) return in;
  const auto n = static_cast<size_t>(std::llround(double(in.size()) * to / from));
  std::vector<float> out(n);
  for (size_t i = 0; i < n; ++i) {
    const double x = double(i) * from / to;
    const size_t j = std::min(static_cast<size_t>(x), in.size() - 1);
    const double f = x - j;
    const float next = j + 1 < in.size() ? in[j + 1] : in[j];
    out[i] = static_cast<float>(in[j] * (1 - f) + next * f);
  }
  return out;
}

// Silence at the end of espeak-ng's speech is not part of the line: it would make lines
// that follow closely seem to overlap.
void TrimTrailingSilence(std::vector<float>& samples) {
  constexpr float kSilent = 1e-3f;
  size_t n = samples.size();
  while (n > 0 && std::abs(samples[n - 1]) < kSilent) --n;
  samples.resize(n);
}

Utterance Spoken(const SpeechLine& line, int rate) {
  EspeakUtterance spoken = EspeakSpeak(line.text, line.voice, line.rate, line.pitch);
  TrimTrailingSilence(spoken.samples);
  Utterance u;
  u.samples = Resampled(spoken.samples, EspeakSampleRate(), rate);
  const double seconds = double(u.samples.size()) / rate;
  for (size_t i = 0; i < spoken.phonemes.size(); ++i) {
    const double start = std::min(spoken.phonemes[i].start, seconds);
    const double end =
        i + 1 < spoken.phonemes.size() ? std::min(spoken.phonemes[i + 1].start, seconds) : seconds;
    if (end > start) u.phonemes.push_back({start, end, spoken.phonemes[i].name});
  }
  u.note = "spoken by espeak-ng (voice " + line.voice + "), its own phoneme timing";
  return u;
}

// How an aligned line's timing was obtained, and how well it matched (alignment.h).
std::string AlignmentNote(const SpeechLine& line, const AlignedSpeech& aligned) {
  char figures[96];
  std::snprintf(figures, sizeof figures, "cost %.2f, excess %.2f, confidence %.2f", aligned.cost,
                aligned.excess, aligned.confidence);
  return "timing aligned from its text, said by espeak-ng (voice " + line.voice + "): " + figures;
}

Utterance Recorded(const SpeechLine& line, int rate) {
  Utterance u;
  AudioInfo info;
  u.samples = ReadAudioMono(line.audio_file, rate, &info);
  if (line.IsAligned()) {
    // Aligned at the track's rate (the features' bands are in hertz), in the bands the
    // file itself holds.
    AlignedSpeech aligned = AlignTranscript(u.samples, rate, line, info.sample_rate);
    u.phonemes = std::move(aligned.phonemes);
    // As for a recording heard without text (docs/method.md, "Alignment"): the take's
    // pauses rest the mouth, though the text's sounds were warped into them (a closure
    // keeps its lips shut), and its loudness sets how far each sound opens.
    u.phonemes =
        ScaledByLoudness(GatedBySilence(u.phonemes, u.samples, rate, true), u.samples, rate);
    u.alignment = LineAlignment{line.loc, aligned.cost, aligned.excess, aligned.confidence};
    u.note = AlignmentNote(line, aligned);
    return u;
  }
  if (line.timing_file.empty()) {
    HeardTiming heard =
        TimingFromAudio(ReadAudioMono(line.audio_file, kRecognitionRate), line.language);
    u.phonemes = std::move(heard.phonemes);
    u.note = std::move(heard.note);
    return u;
  }
  u.phonemes = ReadTimingFile(line.timing_file, info.Duration(), line.timing_fps);
  u.note = "timing from the file " + line.timing_file;
  return u;
}

// The recordings' own rate when they share one (up to kMaxTrackRate), else kMaxTrackRate;
// espeak-ng's when there are none.
int TrackRate(const std::vector<SpeechLine>& lines) {
  int shared = 0;
  for (const auto& line : lines) {
    if (line.audio_file.empty()) continue;
    int rate = 0;
    try {
      rate = ReadAudioHeader(line.audio_file).sample_rate;
    } catch (const InputError& e) {
      throw e.WithFileIfMissing(line.loc);
    }
    if (shared != 0 && rate != shared) return kMaxTrackRate;
    shared = rate;
  }
  return shared == 0 ? EspeakSampleRate() : std::min(shared, kMaxTrackRate);
}

}  // namespace

SpeechTrack SynthesizeSpeech(const std::vector<SpeechLine>& lines) {
  SpeechTrack track;
  if (lines.empty()) return track;
  std::vector<const SpeechLine*> order;
  for (const auto& line : lines) order.push_back(&line);
  std::stable_sort(order.begin(), order.end(),
                   [](const SpeechLine* a, const SpeechLine* b) { return a->time < b->time; });
  Sound& sound = track.sound;
  sound.sample_rate = TrackRate(lines);
  const SpeechLine* previous = nullptr;
  for (const SpeechLine* line : order) {
    Utterance u;
    try {
      u = line->audio_file.empty() ? Spoken(*line, sound.sample_rate)
                                   : Recorded(*line, sound.sample_rate);
    } catch (const InputError& e) {
      throw e.WithFileIfMissing(line->loc);
    }
    const int64_t first = std::llround(line->time * sound.sample_rate);
    if (first < sound.length) {
      std::ostringstream os;
      os << "this line starts at " << line->time << " s, but the line at line "
         << previous->loc.line << " is still speaking until " << sound.Seconds()
         << " s; start it later (speech lines may not overlap)";
      throw InputError(line->loc, os.str());
    }
    sound.ExtendTo(first);
    sound.Append(first, std::move(u.samples));
    const double offset = double(first) / sound.sample_rate;
    for (const auto& p : u.phonemes) {
      track.phonemes.push_back({p.start + offset, p.end + offset, p.phoneme, p.gain});
    }
    if (u.alignment) track.alignments.push_back(*u.alignment);
    track.notes.push_back(line->loc.ToString() + ": " + u.note);
    previous = line;
  }
  track.end_time = sound.Seconds();
  return track;
}

}  // namespace omokage
