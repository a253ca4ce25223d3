#include "texture/warp.h"

#include <immintrin.h>

#include <Eigen/LU>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <thread>
#include <vector>

#include "util/error.h"

namespace omokage {
namespace {

constexpr int kFracBits = 16;  // source coordinates in 48.16 fixed point
constexpr double kOne = 1 << kFracBits;
constexpr double kSampleOne = 1 << 14;  // a bilinear sample of value 1
constexpr int kChunkRows = 16;  // rows handed to a thread at a time

// One photo's contribution to one output triangle: sourceFromOutput and its weight.
struct Contribution {
  int view;
  float weight;  // texture weight / 2^14 (bilinear samples carry 14 fraction bits)
  double a[6];   // src = (a0 x + a1 y + a2, a3 x + a4 y + a5)
};

// An output triangle ready to draw.
struct DrawTriangle {
  Eigen::Vector2d v[3];  // sorted by (y, x)
  double z[3];           // depth plane: z = z0 x + z1 y + z2
  double depth;          // mean depth, for the draw order
  int first, count;      // its slice of the contributions
};

// outputFromBarycentric inverse: M with [x y 1] M = values, for 3 vertices.
bool PlaneThrough(const Eigen::Vector2d p[3], const double values[3], double out[3]) {
  Eigen::Matrix3d m;
  for (int k = 0; k < 3; ++k) m.row(k) << p[k].x(), p[k].y(), 1.0;
  const double det = m.determinant();
  if (!(std::abs(det) > 1e-12)) return false;
  const Eigen::Vector3d sol = m.inverse() * Eigen::Vector3d(values[0], values[1], values[2]);
  for (int k = 0; k < 3; ++k) out[k] = sol[k];
  return true;
}

// The photos that texture triangle t, with weights renormalised over the visible ones.
void ChooseContributions(const TextureSource& source, const Eigen::VectorXd& weights, int t,
                         std::vector<std::pair<int, double>>& chosen) {
  chosen.clear();
  double total = 0;
  for (int v = 0; v < source.view_count(); ++v) {
    if (weights[v] > 0 && source.Visible(v, t)) {
      chosen.emplace_back(v, weights[v]);
      total += weights[v];
    }
  }
  if (chosen.empty()) {
    // No weighted photo sees it: the photo that shows it largest (and from the front).
    int best = -1;
    for (int v = 0; v < source.view_count(); ++v) {
      if (source.Visible(v, t) && (best < 0 || source.Area(v, t) > source.Area(best, t))) best = v;
    }
    if (best >= 0) chosen.emplace_back(best, 1.0), total = 1.0;
  }
  for (auto& c : chosen) c.second /= total;
}

// Everything needed to draw the triangles, in draw order (near to far with depth).
void PrepareTriangles(const TextureSource& source, const WarpRequest& request,
                      std::vector<DrawTriangle>& draw, std::vector<Contribution>& contributions) {
  const TriangleMesh& mesh = source.mesh();
  const bool depth = request.depth.size() > 0;
  std::vector<std::pair<int, double>> chosen;
  for (int t = 0; t < static_cast<int>(mesh.size()); ++t) {
    const double a2 = SignedTriangleArea2(request.points, mesh[t]);
    if (!(std::abs(a2) > 1e-9) || (a2 > 0) != (source.front_sign(t) > 0)) continue;  // culled
    ChooseContributions(source, request.weights, t, chosen);
    if (chosen.empty()) continue;
    DrawTriangle d;
    Eigen::Vector2d out[3];
    double z[3];
    for (int k = 0; k < 3; ++k) {
      out[k] = request.points.row(mesh[t][k]);
      z[k] = depth ? request.depth[mesh[t][k]] : 0.0;
    }
    if (!PlaneThrough(out, z, d.z)) continue;
    d.depth = (z[0] + z[1] + z[2]) / 3;
    d.first = static_cast<int>(contributions.size());
    for (const auto& [view, weight] : chosen) {
      Contribution c{view, static_cast<float>(weight / kSampleOne), {}};
      double sx[3], sy[3];
      for (int k = 0; k < 3; ++k) {
        sx[k] = source.points(view)(mesh[t][k], 0);
        sy[k] = source.points(view)(mesh[t][k], 1);
      }
      PlaneThrough(out, sx, c.a);
      PlaneThrough(out, sy, c.a + 3);
      contributions.push_back(c);
    }
    d.count = static_cast<int>(chosen.size());
    std::copy(out, out + 3, d.v);
    std::sort(d.v, d.v + 3, [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
      return p.y() < q.y() || (p.y() == q.y() && p.x() < q.x());
    });
    draw.push_back(d);
  }
  // Near first: hidden pixels then fail the depth test before they are sampled.
  if (depth) {
    std::stable_sort(draw.begin(), draw.end(),
                     [](const DrawTriangle& a, const DrawTriangle& b) { return a.depth < b.depth; });
  }
}

// x of the edge p-q (p above q) at row y; the same arithmetic for both triangles that
// share the edge, so their spans meet exactly.
inline double EdgeX(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double y) {
  return p.x() + (y - p.y()) * (q.x() - p.x()) / (q.y() - p.y());
}

// Per-thread buffers for one row span.
struct Scratch {
  std::vector<float> acc;   // 4 per pixel (B, G, R, unused)
  std::vector<uint8_t> pass;
};

// Bilinear weights carry 7 fraction bits per axis, so the four products (sum 2^14) fit
// the 16-bit lanes of _mm_madd_epi16; samples then carry 14 fraction bits.
constexpr int kBilinearBits = 7;
constexpr int kBilinearOne = 1 << kBilinearBits;

// Adds w * the bilinear sample at source (u, v) (48.16 fixed point) to acc[0..2].
inline void AddSample(const uint8_t* base, size_t stride, int64_t u, int64_t v, float w,
                      float* acc) {
  const int32_t fx = (u >> (kFracBits - kBilinearBits)) & (kBilinearOne - 1);
  const int32_t fy = (v >> (kFracBits - kBilinearBits)) & (kBilinearOne - 1);
  const uint8_t* p = base + (v >> kFracBits) * stride + (u >> kFracBits) * 3;
  const int32_t w00 = (kBilinearOne - fx) * (kBilinearOne - fy), w01 = fx * (kBilinearOne - fy);
  const int32_t w10 = (kBilinearOne - fx) * fy, w11 = fx * fy;
  for (int ch = 0; ch < 3; ++ch) {
    const int32_t s =
        p[ch] * w00 + p[3 + ch] * w01 + p[stride + ch] * w10 + p[stride + 3 + ch] * w11;
    acc[ch] += static_cast<float>(s) * w;
  }
}

// The same with SSE4.1 (same integers, same float operations: the same result); reads
// two bytes beyond the second pixel of each row, which the source's padding holds.
__attribute__((target("sse4.1"))) void SpanSse41(const uint8_t* base, size_t stride,
                                                  int64_t u, int64_t v, int64_t du,
                                                  int64_t dv, int n, float w, float* acc) {
  // Bytes B0 B1 G0 G1 R0 R1 of two neighbouring pixels, each widened to 16 bits.
  const __m128i pairs = _mm_setr_epi8(0, -1, 3, -1, 1, -1, 4, -1, 2, -1, 5, -1, -1, -1, -1, -1);
  const __m128 weight = _mm_set1_ps(w);
  for (int k = 0; k < n; ++k, u += du, v += dv) {
    const int32_t fx = (u >> (kFracBits - kBilinearBits)) & (kBilinearOne - 1);
    const int32_t fy = (v >> (kFracBits - kBilinearBits)) & (kBilinearOne - 1);
    const uint8_t* p = base + (v >> kFracBits) * stride + (u >> kFracBits) * 3;
    const int32_t top = ((fx * (kBilinearOne - fy)) << 16) | ((kBilinearOne - fx) * (kBilinearOne - fy));
    const int32_t bottom = ((fx * fy) << 16) | ((kBilinearOne - fx) * fy);
    const __m128i row0 = _mm_shuffle_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)), pairs);
    const __m128i row1 =
        _mm_shuffle_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p + stride)), pairs);
    const __m128i sum = _mm_add_epi32(_mm_madd_epi16(row0, _mm_set1_epi32(top)),
                                      _mm_madd_epi16(row1, _mm_set1_epi32(bottom)));
    float* a = acc + 4 * k;
    _mm_storeu_ps(a, _mm_add_ps(_mm_loadu_ps(a), _mm_mul_ps(_mm_cvtepi32_ps(sum), weight)));
  }
}

bool HasSse41() {
  static const bool has = [] {
    __builtin_cpu_init();  // static initialisation may run before libgcc's own
    return __builtin_cpu_supports("sse4.1") != 0;
  }();
  return has;
}

// Adds weight * bilinear sample of one photo along a span of n pixels (acc: 4 per pixel).
void AccumulateSpan(const cv::Mat& image, cv::Size size, const Contribution& c, double x0,
                    double y, int n, float* acc) {
  const int64_t max_u = static_cast<int64_t>(size.width - 1) << kFracBits;
  const int64_t max_v = static_cast<int64_t>(size.height - 1) << kFracBits;
  int64_t u = std::llround((c.a[0] * x0 + c.a[1] * y + c.a[2]) * kOne);
  int64_t v = std::llround((c.a[3] * x0 + c.a[4] * y + c.a[5]) * kOne);
  const int64_t du = std::llround(c.a[0] * kOne), dv = std::llround(c.a[3] * kOne);
  const uint8_t* base = image.ptr<uint8_t>(0);
  const size_t stride = image.step[0];
  const float w = c.weight;
  // The path is a straight line: when both ends lie in the image, every sample does.
  const int64_t u_end = u + du * (n - 1), v_end = v + dv * (n - 1);
  const auto inside = [&](int64_t a, int64_t hi) { return a >= 0 && a <= hi; };
  if (inside(u, max_u) && inside(v, max_v) && inside(u_end, max_u) && inside(v_end, max_v)) {
    if (HasSse41()) return SpanSse41(base, stride, u, v, du, dv, n, w, acc);
    for (int k = 0; k < n; ++k, u += du, v += dv) AddSample(base, stride, u, v, w, acc + 4 * k);
    return;
  }
  for (int k = 0; k < n; ++k, u += du, v += dv) {
    AddSample(base, stride, std::clamp<int64_t>(u, 0, max_u), std::clamp<int64_t>(v, 0, max_v),
              w, acc + 4 * k);
  }
}

struct Target {
  cv::Rect roi;
  cv::Mat colour, coverage;
  std::vector<float>& zbuf;  // roi-sized, row-major
  bool depth_test;
};

// Draws one triangle's span on row y from x0 to x1 (exclusive, canvas coordinates).
void DrawSpan(const TextureSource& source, const std::vector<Contribution>& contributions,
              const DrawTriangle& d, int y, int x0, int x1, Target& target, Scratch& s) {
  const int n = x1 - x0;
  const int ry = y - target.roi.y, rx = x0 - target.roi.x;
  float* z = target.zbuf.data() + static_cast<size_t>(ry) * target.roi.width + rx;
  bool any = false;
  for (int k = 0; k < n; ++k) {
    const float depth = static_cast<float>(d.z[0] * (x0 + k) + d.z[1] * y + d.z[2]);
    s.pass[k] = !target.depth_test || depth < z[k];
    if (s.pass[k]) z[k] = depth, any = true;
  }
  if (!any) return;
  std::fill(s.acc.begin(), s.acc.begin() + 4 * n, 0.0f);
  for (int i = d.first; i < d.first + d.count; ++i) {
    const Contribution& c = contributions[i];
    AccumulateSpan(source.padded_image(c.view), source.image_size(c.view), c, x0, y, n,
                   s.acc.data());
  }
  uint8_t* out = target.colour.ptr<uint8_t>(ry) + 3 * rx;
  uint8_t* cover = target.coverage.ptr<uint8_t>(ry) + rx;
  for (int k = 0; k < n; ++k) {
    if (!s.pass[k]) continue;
    for (int ch = 0; ch < 3; ++ch) {
      out[3 * k + ch] = static_cast<uint8_t>(std::min(s.acc[4 * k + ch] + 0.5f, 255.0f));
    }
    cover[k] = 255;
  }
}

// Rasterises one triangle over rows [row_begin, row_end).
void DrawTriangleRows(const TextureSource& source, const std::vector<Contribution>& contributions,
                      const DrawTriangle& d, int row_begin, int row_end, Target& target,
                      Scratch& s) {
  const Eigen::Vector2d &a = d.v[0], &b = d.v[1], &c = d.v[2];
  const int y_lo = std::max(row_begin, static_cast<int>(std::ceil(std::max(a.y(), -1e9))));
  const int y_hi = std::min(row_end, static_cast<int>(std::ceil(std::min(c.y(), 1e9))));
  const int x_min = target.roi.x, x_max = target.roi.x + target.roi.width;
  for (int y = y_lo; y < y_hi; ++y) {
    const double x_long = EdgeX(a, c, y);
    const double x_short = y < b.y() ? EdgeX(a, b, y) : EdgeX(b, c, y);
    const double left = std::clamp(std::min(x_long, x_short), -1e9, 1e9);
    const double right = std::clamp(std::max(x_long, x_short), -1e9, 1e9);
    const int x0 = std::max(x_min, static_cast<int>(std::ceil(left)));
    const int x1 = std::min(x_max, static_cast<int>(std::ceil(right)));
    if (x0 < x1) DrawSpan(source, contributions, d, y, x0, x1, target, s);
  }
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
  return cv::Rect(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
}

}  // namespace

FaceLayer WarpFace(const TextureSource& source, const WarpRequest& request) {
  FaceLayer layer;
  WarpFace(source, request, layer);
  return layer;
}

void WarpFace(const TextureSource& source, const WarpRequest& request, FaceLayer& layer) {
  if (request.points.rows() != source.point_count() ||
      request.weights.size() != source.view_count() ||
      (request.depth.size() != 0 && request.depth.size() != source.point_count())) {
    throw InputError("the output needs " + std::to_string(source.point_count()) + " points, " +
                     std::to_string(source.view_count()) + " weights and as many depths as points");
  }
  if (!request.points.allFinite() || !request.weights.allFinite() || !request.depth.allFinite()) {
    throw Failure("the synthesized points, weights or depths are not finite numbers");
  }
  if (request.canvas.width <= 0 || request.canvas.height <= 0) {
    throw InputError("the output canvas is empty; give a positive width and height");
  }
  // Buffers are reused from call to call: fresh pages cost more than the warp itself.
  thread_local std::vector<float> zbuf;
  Target target{request.points.rows() > 0 ? LayerRoi(request.points, request.canvas) : cv::Rect(),
                {}, {}, zbuf, request.depth.size() > 0};
  layer.roi = target.roi;
  layer.colour.create(target.roi.size(), CV_8UC3);
  layer.coverage.create(target.roi.size(), CV_8U);
  layer.coverage.setTo(0);
  target.colour = layer.colour;
  target.coverage = layer.coverage;
  if (target.roi.area() == 0) return;
  zbuf.assign(static_cast<size_t>(target.roi.area()), std::numeric_limits<float>::max());

  std::vector<DrawTriangle> draw;
  std::vector<Contribution> contributions;
  PrepareTriangles(source, request, draw, contributions);

  // Threads take chunks of rows; every row belongs to one chunk, so no two threads
  // write the same pixel.
  const int chunks = (target.roi.height + kChunkRows - 1) / kChunkRows;
  std::atomic<int> next{0};
  const auto work = [&] {
    Scratch s;
    s.acc.resize(4 * static_cast<size_t>(target.roi.width));
    s.pass.resize(target.roi.width);
    for (int chunk; (chunk = next.fetch_add(1)) < chunks;) {
      const int row_begin = target.roi.y + chunk * kChunkRows;
      const int row_end = std::min(row_begin + kChunkRows, target.roi.y + target.roi.height);
      for (const DrawTriangle& d : draw) {
        if (d.v[2].y() < row_begin || d.v[0].y() >= row_end) continue;
        DrawTriangleRows(source, contributions, d, row_begin, row_end, target, s);
      }
    }
  };
  const int threads = std::clamp(request.threads, 1, std::max(1, chunks));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

}  // namespace omokage
