#include "texture/contributions.h"

#include <algorithm>
#include <cmath>

#include "texture/span_kernel.h"
#include "texture/texture_weights.h"

namespace omokage {

void ChooseContributions(const TextureSource& source, const Eigen::VectorXd& weights, int t,
                         double output_area, GroupSums& groups,
                         std::vector<std::pair<int, double>>& chosen) {
  chosen.clear();
  groups.before.assign(source.group_count(), 0.0);
  groups.after.assign(source.group_count(), 0.0);
  for (int v = 0; v < source.view_count(); ++v) {
    if (!(weights[v] > 0 && source.Visible(v, t))) continue;
    if (source.NormalisedArea(v, t) < kCollapsedArea * output_area) continue;
    const double w = weights[v] * ForeshorteningWeight(source.Foreshortening(v, t));
    chosen.emplace_back(v, w);
    groups.before[source.group(v)] += weights[v];
    groups.after[source.group(v)] += w;
  }
  for (auto& [v, w] : chosen) {
    const int g = source.group(v);
    if (groups.after[g] > 0) w *= groups.before[g] / groups.after[g];
  }
  if (chosen.empty()) {
    // No weighted photo sees it: the photo that shows it largest for its scale (and from
    // the front).
    int best = -1;
    for (int v = 0; v < source.view_count(); ++v) {
      if (source.Visible(v, t) &&
          (best < 0 || source.NormalisedArea(v, t) > source.NormalisedArea(best, t))) {
        best = v;
      }
    }
    if (best >= 0) chosen.emplace_back(best, 1.0);
  }
  if (static_cast<int>(chosen.size()) > span::kMaxSamplers) {
    std::partial_sort(chosen.begin(), chosen.begin() + span::kMaxSamplers, chosen.end(),
                      [](const auto& a, const auto& b) { return a.second > b.second; });
    chosen.resize(span::kMaxSamplers);
  }
  double total = 0;
  for (const auto& c : chosen) total += c.second;
  for (auto& c : chosen) c.second /= total;
}

void QuantiseShares(std::vector<std::pair<int, double>>& chosen, std::vector<int16_t>& shares) {
  constexpr int kWhole = 1 << span::kWeightBits;
  shares.clear();
  size_t kept = 0;  // chosen[0, kept) have a share; compacted in place, no allocation
  int sum = 0, largest = 0;
  for (const auto& c : chosen) {
    const int w = static_cast<int>(std::lround(c.second * kWhole));
    if (w <= 0) continue;
    if (shares.empty() || w > shares[largest]) largest = static_cast<int>(shares.size());
    chosen[kept++] = c;
    shares.push_back(static_cast<int16_t>(std::min(w, kWhole)));
    sum += shares.back();
  }
  chosen.resize(kept);
  if (!shares.empty()) shares[largest] = static_cast<int16_t>(shares[largest] + kWhole - sum);
}

}  // namespace omokage
