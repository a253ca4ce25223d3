#include "speech/alignment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <optional>
#include <sstream>

#include "speech/dtw.h"
#include "speech/mfcc.h"
#include "util/error.h"

namespace omokage {
namespace {

// Mel bands stop here: espeak-ng's voice carries little above it, a telephone's nothing.
constexpr double kTopHz = 6000;
// The recording's spectrum is read at these multiples of the reference's frequencies and
// the best-matching one kept: voices differ by the length of their vocal tract.
constexpr double kWarps[] = {0.88, 0.94, 1.0, 1.06, 1.12, 1.19};
constexpr double kLargestWarp = kWarps[std::size(kWarps) - 1];

// Time of a frame edge (edge e lies between frames e-1 and e): frame k's window covers
// [k hop, k hop + window), and the hop-long middle of it is the frame's own time.
constexpr double kEdgeOffset = (kFeatureWindow - kFeatureHop) / 2;
double EdgeTime(double edge) { return edge * kFeatureHop + kEdgeOffset; }
double EdgeOf(double seconds) { return (seconds - kEdgeOffset) / kFeatureHop; }

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

int SpeechFrames(const SpeechFeatures& f) {
  return static_cast<int>(std::count(f.silent.begin(), f.silent.end(), false));
}

// Whether an utterance has speech in it: not when it is all quiet, nor when it is about
// as loud everywhere (steady noise).
bool HasSpeech(const SpeechFeatures& f) {
  std::vector<float> sorted = f.energy_db;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double q) { return sorted[static_cast<size_t>(q * (sorted.size() - 1))]; };
  constexpr double kQuietDb = -60;    // the loudest frames of a whisper at a sane level are above
  constexpr double kContrastDb = 10;  // speech is this much above the quietest tenth
  return at(0.95) > kQuietDb && at(0.95) - at(0.10) > kContrastDb;
}

bool IsPause(const std::string& phoneme) { return !phoneme.empty() && phoneme[0] == '_'; }

// The reference's frames that are silent within a pause of the text ("_", "_:"), where
// a longer pause of the recording is no surprise (unlike inside a stop's closure).
std::vector<bool> PauseFrames(const EspeakUtterance& reference, const SpeechFeatures& features) {
  std::vector<bool> pauses(features.Frames(), false);
  size_t k = 0;
  for (int t = 0; t < features.Frames(); ++t) {
    const double centre = t * kFeatureHop + kFeatureWindow / 2;
    while (k + 1 < reference.phonemes.size() && reference.phonemes[k + 1].start <= centre) ++k;
    pauses[t] = features.silent[t] && IsPause(reference.phonemes[k].name);
  }
  return pauses;
}

// The reference with a pause frame before and after it: the silence that opens and
// closes the recording is held there, not inside the first or last word.
void AddEndPauses(SpeechFeatures& f, std::vector<bool>& pauses) {
  f.values.insert(f.values.begin(), f.dims, 0.0f);
  f.values.insert(f.values.end(), f.dims, 0.0f);
  f.energy_db.insert(f.energy_db.begin(), -120.0f);
  f.energy_db.push_back(-120.0f);
  f.silent.insert(f.silent.begin(), true);
  f.silent.push_back(true);
  pauses.insert(pauses.begin(), true);
  pauses.push_back(true);
}

// Piecewise-linear map from reference frame edges to recording frame edges, and the
// recording's pauses, read from a warping path.
struct EdgeMap {
  std::vector<double> rec_edge;  // reference edge j -> recording edge, j = 0..N (padded)
  std::vector<std::pair<double, double>> pauses;  // recording seconds [start, end)

  double Map(double ref_seconds) const {
    // Edge 0 of the reference's own frames is edge 1 of the padded ones (AddEndPauses).
    const double x = std::clamp(EdgeOf(ref_seconds) + 1, 1.0, double(rec_edge.size() - 2));
    const auto j = std::min(static_cast<size_t>(x), rec_edge.size() - 2);
    const double f = x - double(j);
    return EdgeTime(rec_edge[j] * (1 - f) + rec_edge[j + 1] * f);
  }
};

EdgeMap MapOf(const WarpPath& path, int ref_frames) {
  std::vector<int> first(ref_frames, -1), last(ref_frames, -1);
  EdgeMap map;
  int pause_start = -1;
  const auto end_pause = [&](int end) {
    if (pause_start >= 0 && EdgeTime(end) - EdgeTime(pause_start) >= kMinInsertedPause) {
      map.pauses.emplace_back(EdgeTime(pause_start), EdgeTime(end));
    }
    pause_start = -1;
  };
  for (const WarpCell& c : path.cells) {
    if (c.pause) {
      if (pause_start < 0) pause_start = c.rec;
      continue;
    }
    end_pause(c.rec);
    if (first[c.ref] < 0) first[c.ref] = c.rec;
    last[c.ref] = c.rec;
  }
  end_pause(path.cells.back().rec + 1);
  map.rec_edge.resize(ref_frames + 1);
  map.rec_edge[0] = first[0];
  for (int j = 1; j < ref_frames; ++j) map.rec_edge[j] = 0.5 * (last[j - 1] + 1 + first[j]);
  map.rec_edge[ref_frames] = last[ref_frames - 1] + 1;
  return map;
}

// `events` with the pauses cut out of them and added as "_" events, in order.
std::vector<PhonemeEvent> WithPauses(const std::vector<PhonemeEvent>& events,
                                     const std::vector<std::pair<double, double>>& pauses) {
  constexpr double kShortest = 1e-3;
  std::vector<PhonemeEvent> out;
  for (const PhonemeEvent& e : events) {
    double start = e.start;
    for (const auto& [ps, pe] : pauses) {
      if (pe <= start || ps >= e.end) continue;
      if (ps - start >= kShortest) out.push_back({start, ps, e.phoneme});
      start = std::max(start, pe);
    }
    if (e.end - start >= kShortest) out.push_back({start, e.end, e.phoneme});
  }
  for (const auto& [ps, pe] : pauses) out.push_back({ps, pe, "_"});
  std::sort(out.begin(), out.end(),
            [](const PhonemeEvent& a, const PhonemeEvent& b) { return a.start < b.start; });
  return out;
}

// Moves the phoneme starts `starts` (with the end last) out of a recording pause
// [ps, pe): a pause phoneme of the text that meets it takes it whole, and is true when
// one did; otherwise the phonemes inside start after it (and it becomes a "_" of its own).
bool AbsorbPause(const EspeakUtterance& reference, double ps, double pe,
                 std::vector<double>& starts) {
  const size_t n = reference.phonemes.size();
  std::optional<size_t> taker;
  for (size_t k = 0; k < n; ++k) {
    if (starts[k] < pe && starts[k + 1] > ps && IsPause(reference.phonemes[k].name)) taker = k;
  }
  for (size_t k = 0; k <= n; ++k) {
    if (starts[k] <= ps || starts[k] >= pe) continue;
    starts[k] = taker && k <= *taker ? ps : pe;
  }
  return taker.has_value();
}

void MapPhonemes(const EspeakUtterance& reference, int reference_rate, const EdgeMap& map,
                 double recording_seconds, AlignedSpeech& aligned) {
  const double reference_seconds = double(reference.samples.size()) / reference_rate;
  const size_t n = reference.phonemes.size();
  std::vector<double> starts(n + 1);
  for (size_t k = 0; k < n; ++k) {
    const double t = std::min(reference.phonemes[k].start, reference_seconds);
    starts[k] = std::clamp(map.Map(t), 0.0, recording_seconds);
  }
  starts[n] = recording_seconds;
  std::vector<std::pair<double, double>> inserted;
  for (const auto& [ps, pe] : map.pauses) {
    if (!AbsorbPause(reference, ps, pe, starts)) inserted.emplace_back(ps, pe);
  }
  std::vector<PhonemeEvent> events;
  for (size_t k = 0; k < n; ++k) {
    if (starts[k + 1] > starts[k]) {
      events.push_back({starts[k], starts[k + 1], reference.phonemes[k].name});
    }
  }
  aligned.starts.assign(starts.begin(), starts.end() - 1);
  aligned.phonemes = WithPauses(events, inserted);
}

// Refuses a recording whose speech is too short or too long for the text to be aligned
// within the warping's slopes.
void CheckLengths(const SpeechFeatures& rec, const SpeechFeatures& ref,
                  const std::string& recording_name, AlignedSpeech& aligned) {
  const int ref_speech = std::max(SpeechFrames(ref), 1);
  aligned.speech_ratio = double(SpeechFrames(rec)) / ref_speech;
  if (aligned.speech_ratio >= 1.0 / kMaxSlope && aligned.speech_ratio <= kMaxSlope) return;
  throw InputError(
      "the recording " + recording_name + " has " + Seconds(SpeechFrames(rec) * kFeatureHop) +
      " of speech, but espeak-ng says the text in " + Seconds(ref_speech * kFeatureHop) +
      "; they must be within a factor of 3 of each other (is this the take of "
      "this text? rate: sets espeak-ng's speed)");
}

// The cheapest path over the frequency warps of the recording (`rec` is its unwarped
// features), or an empty one when none fits.
WarpPath BestWarp(const std::vector<float>& recording, int recording_rate, double top_hz,
                  const SpeechFeatures& rec, const SpeechFeatures& ref,
                  const std::vector<bool>& ref_pauses) {
  WarpPath best;
  for (double warp : kWarps) {
    const SpeechFeatures warped =
        warp == 1 ? rec
                  : ComputeSpeechFeatures(recording, recording_rate, top_hz, warp, rec.silence_db);
    WarpPath path = WarpFeatures(warped, ref, ref_pauses);
    if (!path.cells.empty() && (best.cells.empty() || path.speech_cost < best.speech_cost)) {
      best = std::move(path);
    }
  }
  return best;
}

// Refuses a match beyond `limits`: other words than the text, or no likeness at all.
void CheckMatch(const AlignedSpeech& aligned, const AlignmentLimits& limits,
                const std::string& recording_name) {
  if (aligned.excess <= limits.max_excess && aligned.cost <= limits.max_cost) return;
  std::ostringstream os;
  os.precision(2);
  os << std::fixed << "the recording " << recording_name << " does not sound like the text ";
  if (aligned.excess > limits.max_excess) {
    os << "(its sounds come in another order: excess cost " << aligned.excess << ", at most "
       << limits.max_excess << " matches)";
  } else {
    os << "(alignment cost " << aligned.cost << ", at most " << limits.max_cost << " matches)";
  }
  os << "; check that it is the take of this text and its language (voice:)";
  throw InputError(os.str());
}

}  // namespace

AlignedSpeech AlignToReference(const std::vector<float>& recording, int recording_rate,
                               const EspeakUtterance& reference, int reference_rate,
                               const std::string& recording_name, const AlignmentLimits& limits,
                               int source_rate) {
  const int recorded_rate =
      source_rate > 0 ? std::min(source_rate, recording_rate) : recording_rate;
  const double top_hz =
      std::min(kTopHz, 0.45 * std::min(recorded_rate, reference_rate) / kLargestWarp);
  const SpeechFeatures own = ComputeSpeechFeatures(reference.samples, reference_rate, top_hz);
  if (reference.phonemes.empty() || reference.samples.empty() || !HasSpeech(own)) {
    throw InputError(
        "the text has nothing espeak-ng says (only spaces or punctuation?), so there is "
        "nothing to align to " +
        recording_name + "; write the words that are said");
  }
  const SpeechFeatures rec = ComputeSpeechFeatures(recording, recording_rate, top_hz);
  if (!HasSpeech(rec)) {
    throw InputError("the recording " + recording_name +
                     " has no speech in it (silence or steady noise only) to align the text "
                     "to; give the take of this line");
  }
  // Silence in both at the same depth under their loudness: a soft sound the recording's
  // noise hides is silent in the reference too.
  const double depth = rec.silence_db - Loudness(rec.energy_db);
  const SpeechFeatures ref = ComputeSpeechFeatures(reference.samples, reference_rate, top_hz, 1,
                                                   Loudness(own.energy_db) + depth);
  AlignedSpeech aligned;
  CheckLengths(rec, ref, recording_name, aligned);
  std::vector<bool> pauses = PauseFrames(reference, ref);
  SpeechFeatures padded = ref;
  AddEndPauses(padded, pauses);
  const WarpPath path = BestWarp(recording, recording_rate, top_hz, rec, padded, pauses);
  if (path.cells.empty()) {
    throw InputError("the speech of " + recording_name +
                     " cannot be matched to the text within the allowed changes of speed; "
                     "check that it is the take of this text");
  }
  aligned.cost = path.speech_cost;
  aligned.excess = path.speech_cost - path.nearby_cost;
  aligned.confidence = std::clamp(1 - aligned.excess / limits.max_excess, 0.0, 1.0);
  CheckMatch(aligned, limits, recording_name);
  const double recording_seconds = double(recording.size()) / recording_rate;
  MapPhonemes(reference, reference_rate, MapOf(path, padded.Frames()), recording_seconds, aligned);
  return aligned;
}

AlignedSpeech AlignTranscript(const std::vector<float>& recording, int recording_rate,
                              const SpeechLine& line, int source_rate) {
  const EspeakUtterance reference = EspeakSpeak(line.text, line.voice, line.rate, line.pitch);
  return AlignToReference(recording, recording_rate, reference, EspeakSampleRate(), line.audio_file,
                          {}, source_rate);
}

}  // namespace omokage
