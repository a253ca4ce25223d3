// Pearson correlation of two series at a lag, for lip-sync checks (loudness against
// mouth opening). Header-only: the test build compiles *_test.cpp files only, and the
// lip-sync benchmark (tools/bench_lipsync) measures with it too.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace omokage::testing {

/// Correlation of a[i] and b[i + lag] over the indices both have; 0 when either is flat or
/// they overlap in fewer than two.
template <typename T>
double LagCorrelation(const std::vector<T>& a, const std::vector<T>& b, int lag) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  int n = 0;
  for (int i = std::max(0, -lag); i < int(a.size()) && i + lag < int(b.size()); ++i) {
    const double x = a[i], y = b[i + lag];
    sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
    ++n;
  }
  if (n < 2) return 0;  // too little overlap to say
  const double cov = sab - sa * sb / n, va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  return va > 0 && vb > 0 ? cov / std::sqrt(va * vb) : 0;  // a flat series follows nothing
}

}  // namespace omokage::testing
