#include "speech/dtw.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace omokage {
namespace {

constexpr float kInfinite = std::numeric_limits<float>::infinity();

// Local costs, in units of the normalised feature distance (about 0.8 for the same sound
// said by two voices, 1.4 for unrelated frames).
constexpr float kSilentMatch = 0.2f;      // both silent
constexpr float kSilenceMismatch = 1.6f;  // one silent, one speaking
constexpr float kPauseCost = 1.0f;        // a silent frame passed as a pause in speech

// The coarsest level is solved whole: when both sides have at most kCoarsest frames, or
// one side has fewer than kFewest (halving it further would leave nothing to guide by).
constexpr int kCoarsest = 160;
constexpr int kFewest = 32;
// Half-width, in frames, of the band around the coarser path at each finer level.
constexpr int kRadius = 10;

// The features the warping reads, at one resolution.
struct Frames {
  int dims = 0;
  std::vector<float> values;
  std::vector<bool> silent;
  std::vector<bool> pause;  // silent, and where a pause may be lengthened cheaply
  int Count() const { return static_cast<int>(silent.size()); }
  const float* Row(int t) const { return values.data() + size_t(t) * dims; }
};

Frames FromFeatures(const SpeechFeatures& f, const std::vector<bool>& pause) {
  return {f.dims, f.values, f.silent, pause};
}

// Frames averaged in twos; a pair is silent (a pause) when both are.
Frames Halved(const Frames& f) {
  Frames h;
  h.dims = f.dims;
  const int n = (f.Count() + 1) / 2;
  h.values.resize(size_t(n) * f.dims);
  h.silent.resize(n);
  h.pause.resize(n);
  for (int t = 0; t < n; ++t) {
    const int a = 2 * t, b = std::min(2 * t + 1, f.Count() - 1);
    for (int c = 0; c < f.dims; ++c) {
      h.values[size_t(t) * f.dims + c] = 0.5f * (f.Row(a)[c] + f.Row(b)[c]);
    }
    h.silent[t] = f.silent[a] && f.silent[b];
    h.pause[t] = f.pause[a] && f.pause[b];
  }
  return h;
}

float Local(const Frames& rec, int i, const Frames& ref, int j) {
  const bool a = rec.silent[i], b = ref.silent[j];
  if (a && b) return kSilentMatch;
  if (a != b) return kSilenceMismatch;
  const float* x = rec.Row(i);
  const float* y = ref.Row(j);
  float sum = 0;
  for (int c = 0; c < rec.dims; ++c) sum += (x[c] - y[c]) * (x[c] - y[c]);
  return std::sqrt(sum / float(rec.dims));
}

// The cells the DP may visit: for each recording frame i, reference frames lo[i]..hi[i].
struct Band {
  std::vector<int> lo, hi;
  std::vector<size_t> offset;  // where row i's cells start in the cell arrays
  size_t cells = 0;
  void Index() {
    offset.resize(lo.size());
    cells = 0;
    for (size_t i = 0; i < lo.size(); ++i) {
      offset[i] = cells;
      cells += size_t(std::max(0, hi[i] - lo[i] + 1));
    }
  }
  bool Has(int i, int j) const { return i >= 0 && i < int(lo.size()) && j >= lo[i] && j <= hi[i]; }
  size_t At(int i, int j) const { return offset[i] + size_t(j - lo[i]); }
};

Band FullBand(int rec_frames, int ref_frames) {
  Band band;
  band.lo.assign(rec_frames, 0);
  band.hi.assign(rec_frames, ref_frames - 1);
  band.Index();
  return band;
}

// The band at a level twice as fine as `coarse` path's, `radius` frames around it.
Band BandAround(const std::vector<WarpCell>& coarse, int rec_frames, int ref_frames, int radius) {
  std::vector<int> lo(rec_frames, ref_frames), hi(rec_frames, -1);
  for (const WarpCell& c : coarse) {
    for (int i = 2 * c.rec; i <= std::min(2 * c.rec + 1, rec_frames - 1); ++i) {
      lo[i] = std::min(lo[i], 2 * c.ref);
      hi[i] = std::max(hi[i], std::min(2 * c.ref + 1, ref_frames - 1));
    }
  }
  Band band;
  band.lo.resize(rec_frames);
  band.hi.resize(rec_frames);
  for (int i = 0; i < rec_frames; ++i) {
    int l = ref_frames, h = -1;
    for (int k = std::max(0, i - radius); k <= std::min(rec_frames - 1, i + radius); ++k) {
      l = std::min(l, lo[k]);
      h = std::max(h, hi[k]);
    }
    band.lo[i] = std::max(0, l - radius);
    band.hi[i] = std::min(ref_frames - 1, h + radius);
  }
  band.Index();
  return band;
}

// How a cell was reached: a step of (recording, reference) frames.
enum Step : uint8_t { kStart, k11, k21, k31, k12, k13, kHoldPause, kSkipPause, kNone };

struct StepShape {
  int rec, ref;
};
constexpr StepShape kShapes[] = {{0, 0}, {1, 1}, {2, 1}, {3, 1}, {1, 2}, {1, 3}, {1, 0}, {0, 1}};

// The cumulative costs of a band's cells and the step that reached each.
struct Table {
  const Band& band;
  std::vector<float> total;
  std::vector<uint8_t> how;
  explicit Table(const Band& b) : band(b), total(b.cells, kInfinite), how(b.cells, kNone) {}
  float At(int i, int j) const { return band.Has(i, j) ? total[band.At(i, j)] : kInfinite; }
};

// The cheapest way into cell (i, j) from cells already filled: its cost and step.
std::pair<float, uint8_t> BestStep(const Frames& rec, const Frames& ref, const Table& table, int i,
                                   int j) {
  const float d = Local(rec, i, ref, j);
  float best = kInfinite;
  uint8_t step = kNone;
  const auto consider = [&](uint8_t s, float from, float cost) {
    if (from + cost < best) {
      best = from + cost;
      step = s;
    }
  };
  if (i == 0 && j == 0) {
    best = 2 * d;
    step = kStart;
  }
  // Symmetric weights: a step of (a, b) frames costs a + b times its cells' mean.
  consider(k11, table.At(i - 1, j - 1), 2 * d);
  if (i >= 2) {
    const float d1 = Local(rec, i - 1, ref, j);
    consider(k21, table.At(i - 2, j - 1), 1.5f * (d1 + d));
    if (i >= 3) {
      const float d2 = Local(rec, i - 2, ref, j);
      consider(k31, table.At(i - 3, j - 1), (4.0f / 3) * (d2 + d1 + d));
    }
  }
  if (j >= 2) {
    const float d1 = Local(rec, i, ref, j - 1);
    consider(k12, table.At(i - 1, j - 2), 1.5f * (d1 + d));
    if (j >= 3) {
      const float d2 = Local(rec, i, ref, j - 2);
      consider(k13, table.At(i - 1, j - 3), (4.0f / 3) * (d2 + d1 + d));
    }
  }
  // A pause is longer or shorter where the other side pauses too (cheap, as matching
  // silence is), or is inserted where it speaks.
  if (rec.silent[i]) {
    consider(kHoldPause, table.At(i - 1, j), ref.pause[j] ? kSilentMatch : kPauseCost);
  }
  if (ref.silent[j]) {
    consider(kSkipPause, table.At(i, j - 1), rec.silent[i] ? kSilentMatch : kPauseCost);
  }
  return {best, step};
}

// The path back from the last cell of a filled table, with its mean cost where both speak.
WarpPath Trace(const Frames& rec, const Frames& ref, const Table& table) {
  const int m = rec.Count(), n = ref.Count();
  WarpPath path;
  if (!std::isfinite(table.At(m - 1, n - 1))) return path;
  double speech_sum = 0;
  for (int i = m - 1, j = n - 1;;) {
    const uint8_t step = table.how[table.band.At(i, j)];
    const StepShape shape = kShapes[step];
    // The cells the step covers, last first: (i, j), then back along its longer side.
    const int covered = std::max({shape.rec, shape.ref, 1});
    for (int k = 0; k < covered; ++k) {
      const int ci = shape.rec > 1 ? i - k : i, cj = shape.ref > 1 ? j - k : j;
      // Only a pause where the reference has none is the recording's own.
      const bool pause = step == kHoldPause && !ref.pause[cj];
      path.cells.push_back({ci, cj, pause});
      if (!pause && step != kSkipPause && !rec.silent[ci] && !ref.silent[cj]) {
        speech_sum += Local(rec, ci, ref, cj);
        ++path.speech_cells;
      }
    }
    if (step == kStart) break;
    i -= shape.rec;
    j -= shape.ref;
  }
  std::reverse(path.cells.begin(), path.cells.end());
  path.speech_cost = path.speech_cells > 0 ? speech_sum / path.speech_cells : 0;
  return path;
}

WarpPath Solve(const Frames& rec, const Frames& ref, const Band& band) {
  Table table(band);
  for (int i = 0; i < rec.Count(); ++i) {
    for (int j = band.lo[i]; j <= band.hi[i]; ++j) {
      const auto [cost, step] = BestStep(rec, ref, table, i, j);
      table.total[band.At(i, j)] = cost;
      table.how[band.At(i, j)] = step;
    }
  }
  return Trace(rec, ref, table);
}

WarpPath WarpLevels(const Frames& rec, const Frames& ref) {
  if (std::max(rec.Count(), ref.Count()) <= kCoarsest ||
      std::min(rec.Count(), ref.Count()) < kFewest) {
    return Solve(rec, ref, FullBand(rec.Count(), ref.Count()));
  }
  const WarpPath coarse = WarpLevels(Halved(rec), Halved(ref));
  if (coarse.cells.empty()) return coarse;
  // A band that cuts off every path is widened: the coarse path is a guide, not a bound.
  for (int radius = kRadius; radius <= 8 * kRadius; radius *= 2) {
    WarpPath fine = Solve(rec, ref, BandAround(coarse.cells, rec.Count(), ref.Count(), radius));
    if (!fine.cells.empty()) return fine;
  }
  return {};
}

double NearbyCost(const Frames& rec, const Frames& ref, const WarpPath& path) {
  double sum = 0;
  int count = 0;
  for (const WarpCell& c : path.cells) {
    if (c.pause || rec.silent[c.rec] || ref.silent[c.ref]) continue;
    float best = kInfinite;
    const int last = std::min(ref.Count() - 1, c.ref + kNearbyFrames);
    for (int j = std::max(0, c.ref - kNearbyFrames); j <= last; ++j) {
      if (!ref.silent[j]) best = std::min(best, Local(rec, c.rec, ref, j));
    }
    if (std::isfinite(best)) {
      sum += best;
      ++count;
    }
  }
  return count ? sum / count : 0;
}

}  // namespace

WarpPath WarpFeatures(const SpeechFeatures& recording, const SpeechFeatures& reference,
                      const std::vector<bool>& reference_pauses) {
  if (recording.Frames() == 0 || reference.Frames() == 0 ||
      int(reference_pauses.size()) != reference.Frames()) {
    return {};
  }
  const Frames rec = FromFeatures(recording, recording.silent);
  const Frames ref = FromFeatures(reference, reference_pauses);
  WarpPath path = WarpLevels(rec, ref);
  path.nearby_cost = NearbyCost(rec, ref, path);
  return path;
}

}  // namespace omokage
