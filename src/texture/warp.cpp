#include "texture/warp.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "texture/colour_match.h"
#include "texture/contributions.h"
#include "texture/span_kernel.h"
#include "util/check.h"
#include "util/error.h"
#include "util/run_together.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define OMOKAGE_HAVE_X86_PATHS 1
#endif

namespace omokage {
namespace {

constexpr int kChunkRows = 16;  // rows handed to a thread at a time
// Source positions (pixels) the 16.16 kernel takes; beyond, each pixel is clamped alone.
constexpr double kKernelReach = 30000;

// One photo's contribution to one output triangle: its texels and share, and
// sourceFromOutput (the planes u and v).
using Contribution = span::Sampler;

// An output triangle ready to draw.
struct DrawTriangle {
  Eigen::Vector2d top, middle, bottom;  // its vertices sorted by (y, x)
  // dx/dy of its edges top-bottom, top-middle and middle-bottom. A shared edge has the
  // same ends in the same order in both triangles, so both get the same x on every row
  // and their spans meet exactly.
  double long_slope, upper_slope, lower_slope;
  span::Plane z;      // its depth
  double depth;       // mean depth, for the draw order
  int first, count;   // its slice of the contributions
  bool within_reach;  // every source position fits the kernel's 16.16 integers
};

// Solves for the affine functions through the three vertices of an output triangle, by
// Cramer's rule on the edges from the first vertex (exact for a map that is the
// identity: its coefficients come out 1 and 0).
class AffineThrough {
 public:
  explicit AffineThrough(const Eigen::Vector2d p[3])
      : origin_(p[0]), e1_(p[1] - p[0]), e2_(p[2] - p[0]) {
    det_ = e1_.x() * e2_.y() - e2_.x() * e1_.y();
    ok_ = std::abs(det_) > 1e-12;
  }
  bool ok() const { return ok_; }
  /// c with c0 x + c1 y + c2 = values[k] at vertex k.
  span::Plane Solve(const double values[3]) const {
    const double d1 = values[1] - values[0], d2 = values[2] - values[0];
    const double a = (d1 * e2_.y() - d2 * e1_.y()) / det_;
    const double b = (d2 * e1_.x() - d1 * e2_.x()) / det_;
    return {a, b, values[0] - a * origin_.x() - b * origin_.y()};
  }

 private:
  Eigen::Vector2d origin_, e1_, e2_;
  double det_ = 0;
  bool ok_ = false;
};

DrawTriangle SortedForRows(const Eigen::Vector2d out[3]) {
  DrawTriangle d{};
  Eigen::Vector2d v[3] = {out[0], out[1], out[2]};
  std::sort(v, v + 3, [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return p.y() < q.y() || (p.y() == q.y() && p.x() < q.x());
  });
  d.top = v[0], d.middle = v[1], d.bottom = v[2];
  const auto slope = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return q.y() > p.y() ? (q.x() - p.x()) / (q.y() - p.y()) : 0.0;
  };
  d.long_slope = slope(d.top, d.bottom);
  d.upper_slope = slope(d.top, d.middle);
  d.lower_slope = slope(d.middle, d.bottom);
  return d;
}

// The sampler of a level of photo `view` with its share times its colour gain per channel;
// its planes are set per triangle.
span::Sampler SamplerOf(const TextureSource& source, int view, int level, int16_t share,
                        const cv::Vec3d& gain) {
  const cv::Mat& texels = source.texels(view, level);
  const cv::Size size = source.level_size(view, level);
  span::Sampler s{};
  s.texels = texels.ptr<uint8_t>(0);
  s.stride = static_cast<int32_t>(texels.step[0]);
  s.max_u = (size.width - 1) << span::kPositionBits;
  s.max_v = (size.height - 1) << span::kPositionBits;
  for (int c = 0; c < 3; ++c) {
    s.weight[c] = static_cast<int16_t>(std::min<long>(std::lround(share * gain[c]), INT16_MAX));
  }
  s.weight[3] = 0;
  return s;
}

// The level to sample where the source moves `u` and `v` (photo pixels) per output
// pixel: the largest whose texels are still no bigger than an output pixel (as in
// mipmapping, from the longer of the two derivative vectors), 0 at the photo's own scale.
int LevelFor(const span::Plane& u, const span::Plane& v, int level_count) {
  // Squared lengths: std::hypot, careful of overflow these values never reach, was
  // 3% of a frame.
  const double reach2 = std::max(u.a * u.a + v.a * v.a, u.b * u.b + v.b * v.b);
  int level = 0;
  // Level k + 1 from a reach of 2^(k+1), a squared reach of 4^(k+1): exact in doubles.
  for (double next = 4; level + 1 < level_count && reach2 >= next; next *= 4) ++level;
  return level;
}

// The planes of a level-0 position in level `level`, whose texel i covers photo pixels
// i 2^level .. (i + 1) 2^level - 1.
span::Plane AtLevel(const span::Plane& p, int level) {
  const double scale = 1.0 / (1 << level), offset = ((1 << level) - 1) / 2.0;
  return {p.a * scale, p.b * scale, (p.c - offset) * scale};
}

// Whether the source triangle with corners (sx, sy) in level-0 pixels lies far enough
// inside level `level` of its photo (`size` texels) for span::Sampler::inside, where
// the planes `u` and `v` (at that level) step a row's pixels: the positions of the
// output triangle's pixels lie in it (up to the rounding of their 16.16 steps), and
// those up to 15 pixels past a row's end at most 15 steps from it.
bool WellInside(const double sx[3], const double sy[3], int level, cv::Size size,
                const span::Plane& u, const span::Plane& v) {
  const double scale = 1.0 / (1 << level), offset = ((1 << level) - 1) / 2.0;
  const double margin_u = 1 + 15 * std::abs(u.a), margin_v = 1 + 15 * std::abs(v.a);
  for (int k = 0; k < 3; ++k) {
    const double tu = (sx[k] - offset) * scale, tv = (sy[k] - offset) * scale;
    if (!(tu >= margin_u && tv >= margin_v && tu <= size.width - 1 - margin_u &&
          tv <= size.height - 1 - margin_v)) {
      return false;
    }
  }
  return true;
}

// Everything needed to draw the triangles, in draw order (near to far with depth).
void PrepareTriangles(const TextureSource& source, const WarpRequest& request,
                      std::vector<DrawTriangle>& draw, std::vector<Contribution>& contributions) {
  const TriangleMesh& mesh = source.mesh();
  const bool depth = request.depth.size() > 0;
  const ColourGains gains(
      source, request.match_colours ? request.weights : Eigen::VectorXd::Zero(source.view_count()));
  std::vector<std::pair<int, double>> chosen;
  std::vector<int16_t> shares;
  GroupSums groups;
  const auto shown = [&](double a2, int t) {
    return std::abs(a2) > 1e-9 && (a2 > 0) == (source.front_sign(t) > 0);  // else culled
  };
  // The output's scale², as a photo's (TextureSource::NormalisedArea).
  double scale2 = 0;
  for (int t = 0; t < static_cast<int>(mesh.size()); ++t) {
    const double a2 = SignedTriangleArea2(request.points, mesh[t]);
    if (shown(a2, t)) scale2 += std::abs(a2) / 2;
  }
  for (int t = 0; t < static_cast<int>(mesh.size()); ++t) {
    const double a2 = SignedTriangleArea2(request.points, mesh[t]);
    if (!shown(a2, t)) continue;
    const bool silhouette =
        !request.silhouette_triangles.empty() && request.silhouette_triangles[t];
    ChooseContributions(source, silhouette ? request.silhouette_weights : request.weights, t,
                        std::abs(a2) / 2 / scale2, groups, chosen);
    QuantiseShares(chosen, shares);
    if (chosen.empty()) continue;
    Eigen::Vector2d out[3];
    double z[3];
    for (int k = 0; k < 3; ++k) {
      out[k] = request.points.row(mesh[t][k]);
      z[k] = depth ? request.depth[mesh[t][k]] : 0.0;
    }
    const AffineThrough plane(out);
    if (!plane.ok()) continue;
    DrawTriangle d = SortedForRows(out);
    d.z = plane.Solve(z);
    d.depth = (z[0] + z[1] + z[2]) / 3;
    d.first = static_cast<int>(contributions.size());
    d.count = static_cast<int>(chosen.size());
    // Pixel centres inside the output triangle map inside the source triangles.
    d.within_reach = true;
    for (size_t i = 0; i < chosen.size(); ++i) {
      const int view = chosen[i].first;
      double sx[3], sy[3];
      for (int k = 0; k < 3; ++k) {
        sx[k] = source.points(view)(mesh[t][k], 0);
        sy[k] = source.points(view)(mesh[t][k], 1);
        d.within_reach = d.within_reach && std::abs(sx[k]) < kKernelReach - 1 &&
                         std::abs(sy[k]) < kKernelReach - 1;
      }
      const span::Plane u = plane.Solve(sx), v = plane.Solve(sy);
      const int level = LevelFor(u, v, source.level_count(view));
      Contribution c = SamplerOf(source, view, level, shares[i], gains.Of(view));
      c.u = AtLevel(u, level);
      c.v = AtLevel(v, level);
      c.inside = WellInside(sx, sy, level, source.level_size(view, level), c.u, c.v);
      contributions.push_back(c);
    }
    draw.push_back(d);
  }
  // Near first: hidden pixels then fail the depth test before they are sampled.
  if (depth) {
    std::stable_sort(draw.begin(), draw.end(), [](const DrawTriangle& a, const DrawTriangle& b) {
      return a.depth < b.depth;
    });
  }
}

// The smallest integer >= x, for |x| < 2^31, without a library call.
inline int CeilToInt(double x) {
  const int i = static_cast<int>(x);
  return i + (x > i);
}

// Where the rows of one chunk go: the layer's buffers (roi-sized, shared by the threads,
// which write disjoint chunks) and the chunk's own depth buffer (a depth is only
// compared within its pixel, so it need not outlive the chunk).
struct Target {
  cv::Rect roi;
  cv::Mat colour, coverage;
  float* depth;   // the chunk's rows, roi wide; null without a depth test
  int depth_row;  // the canvas row of depth's first row

  uint8_t* ColourAt(int x, int y) const {
    return colour.data + (y - roi.y) * colour.step[0] + 4 * static_cast<size_t>(x - roi.x);
  }
  uint8_t* CoverageAt(int x, int y) const {
    return coverage.data + (y - roi.y) * coverage.step[0] + static_cast<size_t>(x - roi.x);
  }
  float* DepthAt(int x, int y) const {
    return depth ? depth + static_cast<size_t>(y - depth_row) * roi.width + (x - roi.x) : nullptr;
  }
};

// Draws the triangle's pixels of rows [row_begin, row_end), given as `rows`, when some
// source position lies far outside its photo: each pixel on its own, clamped (the kernel
// takes 16.16 integers).
void DrawFarRows(const std::vector<Contribution>& contributions, const DrawTriangle& d,
                 const span::Row* rows, int row_count) {
  span::Sampler samplers[span::kMaxSamplers];
  const double limit = kKernelReach / 2;
  const auto clamped = [limit](const span::Plane& p, int x, int y) {
    return span::Plane{0, 0, std::clamp(p.a * x + p.b * y + p.c, -limit, limit)};
  };
  for (const span::Row* row = rows; row != rows + row_count; ++row) {
    for (int x = row->x0; x < row->x1; ++x) {
      const int k = x - row->x0;
      const span::Row one{row->y,
                          x,
                          x + 1,
                          row->colour + 4 * k,
                          row->coverage + k,
                          row->depth ? row->depth + k : nullptr};
      for (int i = 0; i < d.count; ++i) {
        samplers[i] = contributions[d.first + i];
        samplers[i].inside = false;  // clamped far away, not into the photo
        samplers[i].u = clamped(samplers[i].u, x, row->y);
        samplers[i].v = clamped(samplers[i].v, x, row->y);
      }
      span::DrawRows(&one, 1, samplers, d.count, d.z);
    }
  }
}

// Whether a contribution's photo has more than 2 MB of texels: too large to stay in the
// core's caches from one frame to the next.
bool OutgrowsCaches(const Contribution& c) {
  constexpr int64_t kCacheBytes = 2 << 20;
  return int64_t{c.stride} * ((c.max_v >> span::kPositionBits) + 2) > kCacheBytes;
}

inline double EdgeX(const Eigen::Vector2d& p, double slope, double y) {
  return p.x() + (y - p.y()) * slope;
}

// Where row y crosses the triangle's upper or lower short edge, whichever it meets.
inline double ShortEdgeX(const DrawTriangle& d, double y) {
  return y < d.middle.y() ? EdgeX(d.top, d.upper_slope, y) : EdgeX(d.middle, d.lower_slope, y);
}

// The columns [x0, x1] the triangle covers between rows y0 and y1 (within it): the
// extremes of its edges there, and the middle vertex when it lies between.
void ColumnsWithin(const DrawTriangle& d, double y0, double y1, double& x0, double& x1) {
  const double xs[4] = {EdgeX(d.top, d.long_slope, y0), EdgeX(d.top, d.long_slope, y1),
                        ShortEdgeX(d, y0), ShortEdgeX(d, y1)};
  x0 = std::min({xs[0], xs[1], xs[2], xs[3]});
  x1 = std::max({xs[0], xs[1], xs[2], xs[3]});
  if (d.middle.y() >= y0 && d.middle.y() <= y1) {
    x0 = std::min(x0, d.middle.x());
    x1 = std::max(x1, d.middle.x());
  }
}

// Asks for the texels that triangle `d` will read on rows [row_begin, row_end) from its
// large photos, to come into the core's cache while other rows are drawn; they do not
// stay in the caches from one frame to the next. Per photo it takes the source rectangle
// of the columns the triangle covers in those rows (its corners mapped through the
// planes), which holds more than the triangle reads but is cheap to find. Inlined: GCC
// drops calls to a function that only prefetches, as if it did nothing.
__attribute__((always_inline)) inline void PrefetchTriangle(
    const DrawTriangle& d, const std::vector<Contribution>& contributions, int row_begin,
    int row_end) {
  constexpr int kTexelsPerLine = 21;  // 64-byte lines of 3-byte texels
  const double y0 = std::max<double>(row_begin, d.top.y());
  const double y1 = std::min<double>(row_end, d.bottom.y());
  double x0, x1;
  ColumnsWithin(d, y0, y1, x0, x1);
  for (int i = d.first; i < d.first + d.count; ++i) {
    const Contribution& c = contributions[i];
    if (!OutgrowsCaches(c)) continue;  // still cached from the frame before
    const auto range = [&](const span::Plane& p, int32_t max) {
      const double a = p.a * x0 + p.c, b = p.a * x1 + p.c;
      const double lo = std::min(a, b) + std::min(p.b * y0, p.b * y1);
      const double hi = std::max(a, b) + std::max(p.b * y0, p.b * y1);
      const double last = max >> span::kPositionBits;
      return std::pair<int, int>(static_cast<int>(std::clamp(std::floor(lo), 0.0, last)),
                                 static_cast<int>(std::clamp(std::floor(hi) + 1, 0.0, last)));
    };
    const auto [u0, u1] = range(c.u, c.max_u);
    const auto [v0, v1] = range(c.v, c.max_v);
    for (int v = v0; v <= v1; ++v) {
      const uint8_t* line = c.texels + static_cast<ptrdiff_t>(v) * c.stride;
      for (int u = u0; u < u1 + kTexelsPerLine; u += kTexelsPerLine) {
        __builtin_prefetch(line + 3 * static_cast<ptrdiff_t>(std::min(u, u1 + 1)), 0, 2);
      }
    }
  }
}

bool Overlaps(const DrawTriangle& d, int row_begin, int row_end) {
  return d.bottom.y() >= row_begin && d.top.y() < row_end;
}

// Row y's span of the triangle, [x0, x1) clipped to [x_min, x_max): the pixel centres
// inside, or on a left edge.
inline void RowSpan(const DrawTriangle& d, int y, int x_min, int x_max, int& x0, int& x1) {
  const double x_long = EdgeX(d.top, d.long_slope, y);
  const double x_short = ShortEdgeX(d, y);
  const double left = std::clamp(std::min(x_long, x_short), -1e9, 1e9);
  const double right = std::clamp(std::max(x_long, x_short), -1e9, 1e9);
  x0 = std::max(x_min, CeilToInt(left));
  x1 = std::min(x_max, CeilToInt(right));
}

#ifdef OMOKAGE_HAVE_X86_PATHS
#define OMOKAGE_AVX __attribute__((target("avx"), always_inline)) inline

// EdgeX on four rows.
OMOKAGE_AVX __m256d EdgeX4(const Eigen::Vector2d& p, double slope, __m256d rows) {
  return _mm256_add_pd(
      _mm256_set1_pd(p.x()),
      _mm256_mul_pd(_mm256_sub_pd(rows, _mm256_set1_pd(p.y())), _mm256_set1_pd(slope)));
}

// std::ceil of x clamped to +-1e9, as integers (CeilToInt's values).
OMOKAGE_AVX __m128i ClampedCeil4(__m256d x) {
  const __m256d clamped =
      _mm256_min_pd(_mm256_max_pd(x, _mm256_set1_pd(-1e9)), _mm256_set1_pd(1e9));
  return _mm256_cvttpd_epi32(_mm256_ceil_pd(clamped));
}

// Four rows' spans (y .. y + 3) at once, the same doubles as RowSpan: the rounding of a
// scalar row is a chain of conversions that made rasterising a tenth of a frame.
__attribute__((target("avx"))) void RowSpans4(const DrawTriangle& d, int y, int x_min, int x_max,
                                              int* x0, int* x1) {
  const __m256d rows = _mm256_add_pd(_mm256_set1_pd(y), _mm256_setr_pd(0, 1, 2, 3));
  const __m256d x_long = EdgeX4(d.top, d.long_slope, rows);
  const __m256d upper = _mm256_cmp_pd(rows, _mm256_set1_pd(d.middle.y()), _CMP_LT_OQ);
  const __m256d x_short = _mm256_blendv_pd(EdgeX4(d.middle, d.lower_slope, rows),
                                           EdgeX4(d.top, d.upper_slope, rows), upper);
  // std::min(a, b) is b < a ? b : a, which _mm256_min_pd(b, a) matches, NaN aside.
  const __m128i left = ClampedCeil4(_mm256_min_pd(x_short, x_long));
  const __m128i right = ClampedCeil4(_mm256_max_pd(x_short, x_long));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(x0), _mm_max_epi32(left, _mm_set1_epi32(x_min)));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(x1), _mm_min_epi32(right, _mm_set1_epi32(x_max)));
}

// With the span kernel's choice (AVX2 has AVX), so that OMOKAGE_SIMD rules it out too.
bool HasAvx() { return span::FastestPath() >= span::Path::kAvx2; }
#endif

// Rasterises one triangle over rows [row_begin, row_end). Pixel (x, y) is drawn when its
// centre lies inside, or on a left or top edge.
void DrawTriangleRows(const std::vector<Contribution>& contributions, const DrawTriangle& d,
                      int row_begin, int row_end, const Target& target) {
  const int y_lo = std::max(row_begin, CeilToInt(std::max(d.top.y(), -1e9)));
  const int y_hi = std::min(row_end, CeilToInt(std::min(d.bottom.y(), 1e9)));
  const int x_min = target.roi.x, x_max = target.roi.x + target.roi.width;
  int x0[kChunkRows + 3], x1[kChunkRows + 3];
  int y = y_lo;
#ifdef OMOKAGE_HAVE_X86_PATHS
  if (HasAvx()) {
    for (; y < y_hi; y += 4) RowSpans4(d, y, x_min, x_max, x0 + (y - y_lo), x1 + (y - y_lo));
  }
#endif
  for (; y < y_hi; ++y) RowSpan(d, y, x_min, x_max, x0[y - y_lo], x1[y - y_lo]);
  span::Row rows[kChunkRows];
  int row_count = 0;
  for (y = y_lo; y < y_hi; ++y) {
    const int a = x0[y - y_lo], b = x1[y - y_lo];
    if (a >= b) continue;
    rows[row_count++] = {
        y, a, b, target.ColourAt(a, y), target.CoverageAt(a, y), target.DepthAt(a, y)};
  }
  if (row_count == 0) return;
  if (!d.within_reach) return DrawFarRows(contributions, d, rows, row_count);
  span::DrawRows(rows, row_count, &contributions[d.first], d.count, d.z);
}

cv::Rect LayerRoi(const Eigen::MatrixX2d& points, cv::Size canvas) {
  const Eigen::Vector2d lo = points.colwise().minCoeff(), hi = points.colwise().maxCoeff();
  const auto clampi = [](double v, int limit) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(limit)));
  };
  const int x0 = clampi(std::floor(lo.x()) - 2, canvas.width);
  const int y0 = clampi(std::floor(lo.y()) - 2, canvas.height);
  const int x1 = clampi(std::ceil(hi.x()) + 3, canvas.width);
  const int y1 = clampi(std::ceil(hi.y()) + 3, canvas.height);
  // Wholly off the canvas: the empty rectangle, which every canvas holds (an empty one
  // at the canvas edge, say (x, height), would not be inside it).
  if (x1 <= x0 || y1 <= y0) return cv::Rect();
  return cv::Rect(x0, y0, x1 - x0, y1 - y0);
}

void CheckRequest(const TextureSource& source, const WarpRequest& request) {
  OMOKAGE_CHECK(request.silhouette_triangles.empty() ||
                    (request.silhouette_triangles.size() == source.mesh().size() &&
                     request.silhouette_weights.size() == source.view_count() &&
                     request.silhouette_weights.allFinite()),
                "silhouette weights need one flag per triangle and one weight per photo");
  OMOKAGE_CHECK(request.points.rows() == source.point_count() &&
                    request.weights.size() == source.view_count() &&
                    (request.depth.size() == 0 || request.depth.size() == source.point_count()),
                "the output needs " + std::to_string(source.point_count()) + " points, " +
                    std::to_string(source.view_count()) + " weights and as many depths as points");
  if (!request.points.allFinite() || !request.weights.allFinite() || !request.depth.allFinite()) {
    throw Failure("the synthesized points, weights or depths are not finite numbers");
  }
  if (request.canvas.width <= 0 || request.canvas.height <= 0) {
    throw InputError("the output canvas is empty; give a positive width and height");
  }
}

}  // namespace

FaceLayer WarpFace(const TextureSource& source, const WarpRequest& request) {
  FaceLayer layer;
  WarpFace(source, request, layer);
  return layer;
}

void WarpFace(const TextureSource& source, const WarpRequest& request, FaceLayer& layer) {
  CheckRequest(source, request);
  const cv::Rect roi =
      request.points.rows() > 0 ? LayerRoi(request.points, request.canvas) : cv::Rect();
  layer.roi = roi;
  layer.colour.create(roi.size(), CV_8UC4);
  layer.coverage.create(roi.size(), CV_8U);
  if (roi.area() == 0) return;
  const bool depth_test = request.depth.size() > 0;
  std::vector<DrawTriangle> draw;
  std::vector<Contribution> contributions;
  draw.reserve(source.mesh().size());
  PrepareTriangles(source, request, draw, contributions);

  static_assert(kChunkRows <= 64, "a triangle's rows of a chunk are gathered on the stack");
  // Threads take chunks of rows; every row belongs to one chunk, so no two threads
  // write the same pixel. A chunk clears its own rows first, while they are in cache.
  const int chunks = (roi.height + kChunkRows - 1) / kChunkRows;
  std::atomic<int> next{0};
  // As many as will run: a thread's next chunk, fetched ahead, is `threads` chunks on.
  const int threads = std::min(RunTogetherWidth(request.threads), std::max(1, chunks));
  const auto work = [&] {
    std::vector<float> depth(depth_test ? static_cast<size_t>(kChunkRows) * roi.width : 0);
    Target target{roi, layer.colour, layer.coverage, depth_test ? depth.data() : nullptr, 0};
    for (int chunk; (chunk = next.fetch_add(1)) < chunks;) {
      const int row_begin = roi.y + chunk * kChunkRows;
      const int row_end = std::min(row_begin + kChunkRows, roi.y + roi.height);
      std::memset(target.CoverageAt(roi.x, row_begin), 0,
                  target.CoverageAt(roi.x, row_end) - target.CoverageAt(roi.x, row_begin));
      target.depth_row = row_begin;
      // Bytes 0x7f make 3.4e38: farther than any face, and a plain memset.
      if (depth_test) std::memset(depth.data(), 0x7f, depth.size() * sizeof(float));
      // About this thread's next chunk, fetched a triangle at a time between the draws.
      const int ahead = row_begin + threads * kChunkRows;
      for (const DrawTriangle& d : draw) {
        if (d.within_reach && Overlaps(d, ahead, ahead + kChunkRows)) {
          PrefetchTriangle(d, contributions, ahead, ahead + kChunkRows);
        }
        if (Overlaps(d, row_begin, row_end))
          DrawTriangleRows(contributions, d, row_begin, row_end, target);
      }
    }
  };
  RunTogether(threads, [&](int) { work(); });
}

}  // namespace omokage
