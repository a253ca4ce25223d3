#include "speech/mfcc.h"

extern "C" {
#include <libavutil/mem.h>
#include <libavutil/tx.h>
}

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include "util/error.h"

namespace omokage {
namespace {

constexpr int kMelBands = 26;
constexpr int kCepstra = 13;  // c0..c12
constexpr double kLowHz = 80;
constexpr double kPreEmphasis = 0.97;
constexpr double kSilentDb = -120;  // the energy of digital silence

double Mel(double hz) { return 2595 * std::log10(1 + hz / 700); }
double Hz(double mel) { return 700 * (std::pow(10, mel / 2595) - 1); }

// A real FFT of `size` points from libavutil.
class RealFft {
 public:
  explicit RealFft(int size) : size_(size) {
    const float scale = 1.0f;
    if (av_tx_init(&context_, &transform_, AV_TX_FLOAT_RDFT, 0, size, &scale, 0) < 0) {
      throw Failure("cannot set up an FFT of " + std::to_string(size) + " points (libavutil)");
    }
    in_ = static_cast<float*>(av_mallocz(sizeof(float) * size));
    out_ = static_cast<float*>(av_mallocz(sizeof(float) * (size + 2)));
    if (in_ == nullptr || out_ == nullptr) throw Failure("out of memory for an FFT");
  }
  ~RealFft() {
    av_tx_uninit(&context_);
    av_free(in_);
    av_free(out_);
  }
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  /// The `size` samples to transform.
  float* Input() { return in_; }
  /// The power of bins 0..size/2 of Input().
  void Power(std::vector<float>& power) {
    // FFmpeg 5.1's real transform never writes the last bin's imaginary part (always 0):
    // left as the heap had it, a NaN there once made a whole utterance's features NaN.
    std::fill(out_, out_ + size_ + 2, 0.0f);
    transform_(context_, out_, in_, sizeof(float));
    power.resize(size_ / 2 + 1);
    for (int k = 0; k <= size_ / 2; ++k) {
      power[k] = out_[2 * k] * out_[2 * k] + out_[2 * k + 1] * out_[2 * k + 1];
    }
  }

 private:
  int size_;
  AVTXContext* context_ = nullptr;
  av_tx_fn transform_ = nullptr;
  float* in_ = nullptr;
  float* out_ = nullptr;
};

// Triangular mel filters over the FFT bins: weights[band][bin].
std::vector<std::vector<float>> MelFilters(int fft_size, int sample_rate, double top_hz,
                                           double warp) {
  const int bins = fft_size / 2 + 1;
  const double low = Mel(kLowHz), high = Mel(top_hz);
  std::vector<double> edges(kMelBands + 2);
  for (int m = 0; m < kMelBands + 2; ++m) {
    edges[m] = warp * Hz(low + (high - low) * m / (kMelBands + 1));
  }
  std::vector<std::vector<float>> filters(kMelBands, std::vector<float>(bins, 0));
  for (int m = 0; m < kMelBands; ++m) {
    for (int k = 0; k < bins; ++k) {
      const double hz = double(k) * sample_rate / fft_size;
      double w = 0;
      if (hz > edges[m] && hz <= edges[m + 1]) w = (hz - edges[m]) / (edges[m + 1] - edges[m]);
      if (hz > edges[m + 1] && hz < edges[m + 2])
        w = (edges[m + 2] - hz) / (edges[m + 2] - edges[m + 1]);
      filters[m][k] = static_cast<float>(w);
    }
  }
  return filters;
}

int NextPowerOfTwo(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}

// Mean 0 and variance 1 of column `c` over the speech frames (all frames when too few
// are speech), in place.
void NormaliseColumn(SpeechFeatures& f, int c) {
  const int n = f.Frames();
  int count = 0;
  for (int t = 0; t < n; ++t) count += f.silent[t] ? 0 : 1;
  const bool all = count < 2;
  double sum = 0, sum2 = 0;
  int used = 0;
  for (int t = 0; t < n; ++t) {
    if (!all && f.silent[t]) continue;
    const double v = f.values[size_t(t) * f.dims + c];
    sum += v;
    sum2 += v * v;
    ++used;
  }
  if (used == 0) return;
  const double mean = sum / used;
  const double sd = std::sqrt(std::max(sum2 / used - mean * mean, 1e-12));
  for (int t = 0; t < n; ++t) {
    float& v = f.values[size_t(t) * f.dims + c];
    v = static_cast<float>((v - mean) / sd);
  }
}

// Column `to` = the regression slope of column `from` over ±2 frames.
void Delta(SpeechFeatures& f, int from, int to) {
  const int n = f.Frames();
  const auto at = [&](int t) { return f.values[size_t(std::clamp(t, 0, n - 1)) * f.dims + from]; };
  for (int t = 0; t < n; ++t) {
    const double d = (at(t + 1) - at(t - 1)) + 2 * (at(t + 2) - at(t - 2));
    f.values[size_t(t) * f.dims + to] = static_cast<float>(d / 10);
  }
}

}  // namespace

double Loudness(const std::vector<float>& energy_db) {
  if (energy_db.empty()) return kSilentDb;
  std::vector<float> sorted = energy_db;
  std::sort(sorted.begin(), sorted.end());
  return sorted[static_cast<size_t>(0.95 * double(sorted.size() - 1))];
}

double SilenceThreshold(const std::vector<float>& energy_db) {
  if (energy_db.empty()) return 0;
  std::vector<float> sorted = energy_db;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double q) { return sorted[static_cast<size_t>(q * (sorted.size() - 1))]; };
  return std::max(double(at(0.10)) + 6, double(at(0.95)) - 40);
}

SpeechFeatures ComputeSpeechFeatures(const std::vector<float>& samples, int sample_rate,
                                     double top_hz, double warp, std::optional<double> silence_db) {
  const int window = static_cast<int>(std::lround(kFeatureWindow * sample_rate));
  const int fft_size = NextPowerOfTwo(window);
  const double hop = kFeatureHop * sample_rate;  // fractional: frame k starts at round(k * hop)
  const auto length = static_cast<long long>(samples.size());
  const int frames =
      length <= window ? 1 : 1 + static_cast<int>(std::floor(double(length - window) / hop));
  RealFft fft(fft_size);
  const auto filters = MelFilters(fft_size, sample_rate, top_hz, warp);
  std::vector<float> hamming(window);
  for (int n = 0; n < window; ++n) {
    hamming[n] =
        static_cast<float>(0.54 - 0.46 * std::cos(2 * std::numbers::pi * n / (window - 1)));
  }
  SpeechFeatures f;
  f.dims = 2 * kCepstra;
  f.values.assign(size_t(frames) * f.dims, 0);
  f.energy_db.resize(frames);
  std::vector<float> power;
  std::vector<double> log_mel(kMelBands);
  for (int t = 0; t < frames; ++t) {
    const long long first = std::llround(t * hop);
    const auto sample = [&](long long i) { return i >= 0 && i < length ? samples[i] : 0.0f; };
    double energy = 0;
    float* in = fft.Input();
    std::fill(in, in + fft_size, 0.0f);
    for (int n = 0; n < window; ++n) {
      const float s = sample(first + n);
      energy += double(s) * s;
      in[n] = static_cast<float>((s - kPreEmphasis * sample(first + n - 1)) * hamming[n]);
    }
    f.energy_db[t] =
        static_cast<float>(std::max(10 * std::log10(energy / window + 1e-30), kSilentDb));
    fft.Power(power);
    for (int m = 0; m < kMelBands; ++m) {
      double e = 0;
      for (size_t k = 0; k < power.size(); ++k) e += double(filters[m][k]) * power[k];
      log_mel[m] = std::log(e + 1e-8);
    }
    for (int c = 0; c < kCepstra; ++c) {
      double sum = 0;
      for (int m = 0; m < kMelBands; ++m) {
        sum += log_mel[m] * std::cos(std::numbers::pi * c * (m + 0.5) / kMelBands);
      }
      f.values[size_t(t) * f.dims + c] = static_cast<float>(sum);
    }
  }
  f.silence_db = silence_db ? *silence_db : SilenceThreshold(f.energy_db);
  f.silent.resize(frames);
  for (int t = 0; t < frames; ++t) f.silent[t] = f.energy_db[t] < f.silence_db;
  for (int c = 0; c < kCepstra; ++c) NormaliseColumn(f, c);
  for (int c = 0; c < kCepstra; ++c) {
    Delta(f, c, kCepstra + c);
    NormaliseColumn(f, kCepstra + c);
  }
  return f;
}

}  // namespace omokage
