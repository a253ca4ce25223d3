#include "timeline/track.h"

#include <algorithm>
#include <cmath>

namespace omokage {
namespace {

// Fritsch-Carlson tangents for one component: the three-point estimate, zeroed at
// local extrema and limited so that the cubic stays within each segment's range.
std::vector<double> MonotoneTangents(const std::vector<double>& t, const std::vector<double>& v) {
  const size_t n = t.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;  // a single segment eases in and out: zero end velocities
  std::vector<double> slope(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) slope[k] = (v[k + 1] - v[k]) / (t[k + 1] - t[k]);
  for (size_t k = 1; k + 1 < n; ++k) {
    if (slope[k - 1] * slope[k] <= 0) continue;  // extremum or flat: stop there
    const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
    // Weighted harmonic mean (Fritsch-Butland): monotone and C1 for uneven spacing.
    const double w0 = 2 * h1 + h0, w1 = h1 + 2 * h0;
    m[k] = (w0 + w1) / (w0 / slope[k - 1] + w1 / slope[k]);
  }
  return m;
}

}  // namespace

Track::Track(std::vector<TrackKey> keys, bool smooth) : keys_(std::move(keys)), smooth_(smooth) {
  if (!smooth_ || keys_.empty()) return;
  const size_t n = keys_.size();
  const Eigen::Index dims = keys_[0].value.size();
  tangents_.assign(n, Eigen::VectorXd::Zero(dims));
  std::vector<double> t(n), v(n);
  for (size_t k = 0; k < n; ++k) t[k] = keys_[k].time;
  for (Eigen::Index d = 0; d < dims; ++d) {
    for (size_t k = 0; k < n; ++k) v[k] = keys_[k].value[d];
    const std::vector<double> m = MonotoneTangents(t, v);
    for (size_t k = 0; k < n; ++k) tangents_[k][d] = m[k];
  }
}

Eigen::VectorXd Track::At(double time) const {
  if (!(time > keys_.front().time)) return keys_.front().value;
  if (time >= keys_.back().time) return keys_.back().value;
  // The segment [k, k+1] holding `time`.
  const auto after = std::upper_bound(keys_.begin(), keys_.end(), time,
                                      [](double t, const TrackKey& key) { return t < key.time; });
  const size_t k = static_cast<size_t>(after - keys_.begin()) - 1;
  const TrackKey& a = keys_[k];
  const TrackKey& b = keys_[k + 1];
  const double h = b.time - a.time;
  const double u = (time - a.time) / h;
  if (a.ease.kind() == Easing::Kind::kStep) return a.value;
  if (!smooth_) return a.value + a.ease(u) * (b.value - a.value);
  // Cubic Hermite with the tangents scaled to the segment's length.
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u;
  const double h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  return h00 * a.value + h10 * h * tangents_[k] + h01 * b.value + h11 * h * tangents_[k + 1];
}

}  // namespace omokage
