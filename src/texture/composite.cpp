#include "texture/composite.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <vector>

#include "texture/span_kernel.h"
#include "util/error.h"
#include "util/run_together.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define OMOKAGE_HAVE_AVX2_PATH 1
#endif

namespace omokage {
namespace {

// Alpha from the box sum S of the coverage (0 or 255 per pixel) over (2r+1)^2 pixels.
// At a straight border the box mean is (r + 1 + d) / (2r + 1) for the pixel d pixels in.
class SeamAlpha {
 public:
  explicit SeamAlpha(double feather)
      : radius_(static_cast<int>(std::lround(std::clamp(feather, 0.0, 1000.0)))) {
    if (radius_ < 1) return;
    const int64_t side = 2 * radius_ + 1;
    scale_ = 1.0f / static_cast<float>(255 * side * side);
    gain_ = static_cast<float>(side) / static_cast<float>(radius_);
    // The smallest sum that is fully opaque (alpha rises with the sum).
    int64_t lo = 0, hi = 255 * side * side;
    while (lo < hi) {
      const int64_t mid = (lo + hi) / 2;
      if (At(mid) >= 1.0f) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    opaque_from_ = lo;
  }
  /// Box width is 2 radius + 1; 0: no seam (the hard edge of the coverage).
  int radius() const { return radius_; }
  float At(int64_t sum) const {
    return std::clamp((static_cast<float>(sum) * scale_ - 0.5f) * gain_, 0.0f, 1.0f);
  }
  int64_t opaque_from() const { return opaque_from_; }
  float scale() const { return scale_; }
  float gain() const { return gain_; }

 private:
  int radius_;
  float scale_ = 0, gain_ = 0;
  int64_t opaque_from_ = 0;
};

// The span kernel's choice, so that OMOKAGE_SIMD rules out the vector code here too.
bool HasAvx2() { return span::FastestPath() >= span::Path::kAvx2; }

// Box sums of the coverage over (2r+1)^2 pixels, one roi row at a time: the column sums
// (over 2r+1 rows) are kept and moved down a row, a row's sums add 2r+1 neighbouring
// columns. The roi keeps an undrawn margin where it is inside the canvas, so replicating
// its border (as the sums do) adds undrawn pixels there and drawn ones where the canvas
// edge cuts the face. Sum: uint16_t while 255 (2r+1)^2 fits, else int64_t.
template <typename Sum>
class BoxSums {
 public:
  /// Ready for row `first`.
  BoxSums(const cv::Mat& coverage, int radius, int first)
      : coverage_(coverage),
        radius_(radius),
        first_(first),
        columns_(coverage.cols + 2 * radius, 0) {
    for (int dy = -radius; dy <= radius; ++dy) Move(RowAt(first + dy), nullptr);
  }

  /// Row y's sums (y = first, first + 1, ... in turn), in `sums` (roi wide).
  void Next(int y, Sum* sums) {
    if (y > first_) Move(RowAt(y + radius_), RowAt(y - radius_ - 1));
    const int w = coverage_.cols, side = 2 * radius_ + 1;
    std::fill(columns_.begin(), columns_.begin() + radius_, columns_[radius_]);
    std::fill(columns_.end() - radius_, columns_.end(), columns_[radius_ + w - 1]);
    int x = 0;
#ifdef OMOKAGE_HAVE_AVX2_PATH
    if constexpr (sizeof(Sum) == 2) {
      if (HasAvx2()) x = RowSums16(columns_.data(), side, w, sums);
    }
#endif
    for (; x < w; ++x) {
      Sum total = 0;
      for (int j = 0; j < side; ++j) total = static_cast<Sum>(total + columns_[x + j]);
      sums[x] = total;
    }
  }

 private:
  const uint8_t* RowAt(int y) const {
    return coverage_.ptr<uint8_t>(std::clamp(y, 0, coverage_.rows - 1));
  }
  // Adds row `in` to the column sums and takes row `out` (or nothing) away.
  void Move(const uint8_t* in, const uint8_t* out) {
    Sum* columns = columns_.data() + radius_;
    int x = 0;
#ifdef OMOKAGE_HAVE_AVX2_PATH
    if constexpr (sizeof(Sum) == 2) {
      if (HasAvx2() && out) x = MoveColumns16(columns, in, out, coverage_.cols);
    }
#endif
    for (; x < coverage_.cols; ++x) {
      columns[x] = static_cast<Sum>(columns[x] + in[x] - (out ? out[x] : 0));
    }
  }

#ifdef OMOKAGE_HAVE_AVX2_PATH
  // The vector part of Move and Next: the pixels done.
  __attribute__((target("avx2"))) static int MoveColumns16(Sum* columns, const uint8_t* in,
                                                           const uint8_t* out, int w) {
    int x = 0;
    for (; x + 16 <= w; x += 16) {
      auto* at = reinterpret_cast<__m256i*>(columns + x);
      const __m256i add =
          _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(in + x)));
      const __m256i sub =
          _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(out + x)));
      _mm256_storeu_si256(at, _mm256_sub_epi16(_mm256_add_epi16(_mm256_loadu_si256(at), add), sub));
    }
    return x;
  }
  __attribute__((target("avx2"))) static int RowSums16(const Sum* columns, int side, int w,
                                                       Sum* sums) {
    int x = 0;
    for (; x + 16 <= w; x += 16) {
      __m256i total = _mm256_setzero_si256();
      for (int j = 0; j < side; ++j) {
        total = _mm256_add_epi16(
            total, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(columns + x + j)));
      }
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(sums + x), total);
    }
    return x;
  }
#endif

  const cv::Mat& coverage_;
  int radius_, first_;
  std::vector<Sum> columns_;  // padded by radius replicated columns on both sides
};

// One row's pixels in and out: the face layer's colour (4 bytes a pixel) and coverage,
// the box sums (null without a seam), the backdrop behind (BGR) and the canvas row
// written (BGR). `back` may be `dst` itself (a canvas that holds the backdrop), else
// they do not overlap.
template <typename Sum>
struct RowIo {
  const uint8_t* face;
  const uint8_t* cover;
  const Sum* sums;
  const uint8_t* back;
  uint8_t* dst;

  RowIo At(int x) const {
    return {face + 4 * x, cover + x, sums ? sums + x : nullptr, back + 3 * x, dst + 3 * x};
  }
  // The backdrop of pixels [0, n) where the canvas does not hold it already.
  void CopyBack(int n) const {
    if (back != dst) std::memcpy(dst, back, 3 * static_cast<size_t>(n));
  }
};

inline void BlendPixel(const uint8_t* face, float alpha, const uint8_t* back, uint8_t* dst) {
  for (int ch = 0; ch < 3; ++ch) {
    const float mixed = back[ch] + alpha * (face[ch] - back[ch]);
    dst[ch] = static_cast<uint8_t>(std::clamp(mixed + 0.5f, 0.0f, 255.0f));
  }
}

// One pixel of a row: undrawn is the backdrop, covered and opaque the face, partly
// opaque a mix.
template <typename Sum>
inline void CompositePixel(const RowIo<Sum>& io, const SeamAlpha& seam) {
  if (io.cover[0] == 0) return io.CopyBack(1);
  if (seam.radius() == 0 || io.sums[0] >= seam.opaque_from()) {
    std::memcpy(io.dst, io.face, 3);
    return;
  }
  BlendPixel(io.face, seam.At(io.sums[0]), io.back, io.dst);
}

template <typename Sum>
void CompositeRowPortable(const RowIo<Sum>& io, int n, const SeamAlpha& seam) {
  for (int x = 0; x < n; ++x) CompositePixel(io.At(x), seam);
}

#ifdef OMOKAGE_HAVE_AVX2_PATH
// Eight pixels of 4 bytes (B, G, R, unused) stored as 24 bytes of BGR.
__attribute__((target("avx2"), always_inline)) inline void StoreBgr8(__m256i bgrx, uint8_t* dst) {
  const __m256i drop = _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1, 0,
                                        1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
  const __m256i packed = _mm256_permutevar8x32_epi32(_mm256_shuffle_epi8(bgrx, drop),
                                                     _mm256_setr_epi32(0, 1, 2, 4, 5, 6, 7, 7));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(dst), _mm256_castsi256_si128(packed));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(dst + 16), _mm256_extracti128_si256(packed, 1));
}

// Eight BGR pixels (24 bytes) as 4 bytes each, the fourth 0.
__attribute__((target("avx2"), always_inline)) inline __m256i LoadBgr8(const uint8_t* src) {
  const __m128i first = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src));
  const __m128i rest = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(src + 16));
  // Pixels 0..3 from bytes 0..11 and pixels 4..7 from bytes 12..23.
  const __m256i both =
      _mm256_inserti128_si256(_mm256_castsi128_si256(first), _mm_alignr_epi8(rest, first, 12), 1);
  const __m256i spread = _mm256_setr_epi8(0, 1, 2, -1, 3, 4, 5, -1, 6, 7, 8, -1, 9, 10, 11, -1, 0,
                                          1, 2, -1, 3, 4, 5, -1, 6, 7, 8, -1, 9, 10, 11, -1);
  return _mm256_shuffle_epi8(both, spread);
}

// Channel `shift` / 8 of eight 4-byte pixels, as floats.
__attribute__((target("avx2"), always_inline)) inline __m256 Channel(__m256i pixels, int shift) {
  return _mm256_cvtepi32_ps(
      _mm256_and_si256(_mm256_srli_epi32(pixels, shift), _mm256_set1_epi32(0xff)));
}

// Eight seam pixels: BlendPixel with alpha = SeamAlpha::At(sum) where covered and 0
// elsewhere, in the same float operations. At alpha 1 the blend gives the face exactly,
// at 0 the background, so the opaque and the undrawn pixels come out as CompositePixel
// leaves them.
__attribute__((target("avx2"), always_inline)) inline void BlendSeam8(const RowIo<uint16_t>& io,
                                                                      float scale, float gain) {
  const uint16_t* sums = io.sums;
  const __m256 sum = _mm256_cvtepi32_ps(
      _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(sums))));
  const __m256 ramp =
      _mm256_mul_ps(_mm256_sub_ps(_mm256_mul_ps(sum, _mm256_set1_ps(scale)), _mm256_set1_ps(0.5f)),
                    _mm256_set1_ps(gain));
  const __m256i covered = _mm256_cmpgt_epi32(
      _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(io.cover))),
      _mm256_setzero_si256());
  // std::clamp(x, 0, 1) is max(0, min(x, 1)) for every x but NaN, which sums never give.
  const __m256 alpha =
      _mm256_and_ps(_mm256_max_ps(_mm256_min_ps(ramp, _mm256_set1_ps(1.0f)), _mm256_setzero_ps()),
                    _mm256_castsi256_ps(covered));
  const __m256i front = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(io.face));
  const __m256i back = LoadBgr8(io.back);
  __m256i out = _mm256_setzero_si256();
  for (int shift = 0; shift <= 16; shift += 8) {
    const __m256 b = Channel(back, shift);
    const __m256 mixed =
        _mm256_add_ps(b, _mm256_mul_ps(alpha, _mm256_sub_ps(Channel(front, shift), b)));
    const __m256 rounded = _mm256_min_ps(
        _mm256_max_ps(_mm256_add_ps(mixed, _mm256_set1_ps(0.5f)), _mm256_setzero_ps()),
        _mm256_set1_ps(255.0f));
    out = _mm256_or_si256(out, _mm256_slli_epi32(_mm256_cvttps_epi32(rounded), shift));
  }
  StoreBgr8(out, io.dst);
}

// Whether all eight sums reach `threshold`.
__attribute__((target("avx2"), always_inline)) inline bool AllOpaque(const uint16_t* sums,
                                                                     int64_t threshold) {
  const __m128i s = _mm_loadu_si128(reinterpret_cast<const __m128i*>(sums));
  const __m128i t = _mm_set1_epi16(static_cast<int16_t>(std::min<int64_t>(threshold, 65535)));
  return _mm_movemask_epi8(_mm_cmpeq_epi16(_mm_max_epu16(s, t), s)) == 0xffff;
}
inline bool AllOpaque(const int64_t* sums, int64_t threshold) {
  for (int k = 0; k < 8; ++k) {
    if (sums[k] < threshold) return false;
  }
  return true;
}

// Blocks of eight: all covered and opaque are copied, none covered are skipped, the
// rest (the seam) are blended; the same pixels as the portable row.
template <typename Sum>
__attribute__((target("avx2"))) void CompositeRowAvx2(const RowIo<Sum>& row, int n,
                                                      const SeamAlpha& seam) {
  int x = 0;
  for (; x + 8 <= n; x += 8) {
    const RowIo<Sum> io = row.At(x);
    uint64_t block;
    std::memcpy(&block, io.cover, 8);
    if (block == 0) {
      io.CopyBack(8);
      continue;
    }
    if (block == ~uint64_t{0} && (!io.sums || AllOpaque(io.sums, seam.opaque_from()))) {
      StoreBgr8(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(io.face)), io.dst);
      continue;
    }
    if constexpr (sizeof(Sum) == 2) {
      if (io.sums) {
        BlendSeam8(io, seam.scale(), seam.gain());
        continue;
      }
    }
    CompositeRowPortable(io, 8, seam);
  }
  CompositeRowPortable(row.At(x), n - x, seam);
}

#define OMOKAGE_AVX512 __attribute__((target("avx512f,avx512bw,avx512vl"), always_inline)) inline

// Sixteen pixels of 4 bytes (B, G, R, unused) stored as 48 bytes of BGR.
// (The zero-masked forms: GCC 12 warns of the plain ones' undefined start, bug 105593.)
OMOKAGE_AVX512 void StoreBgr16(__m512i bgrx, uint8_t* dst) {
  const __m512i drop = _mm512_maskz_broadcast_i32x4(
      0xffff, _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1));
  const __m512i packed = _mm512_maskz_permutexvar_epi32(
      0xffff, _mm512_setr_epi32(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15, 15, 15, 15),
      _mm512_shuffle_epi8(bgrx, drop));
  _mm512_mask_storeu_epi32(dst, 0x0fff, packed);
}

// Whether all sixteen sums reach `threshold`.
OMOKAGE_AVX512 bool AllOpaque16(const uint16_t* sums, int64_t threshold) {
  const __m256i t = _mm256_set1_epi16(static_cast<int16_t>(std::min<int64_t>(threshold, 65535)));
  return _mm256_cmpge_epu16_mask(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(sums)), t) ==
         0xffff;
}
inline bool AllOpaque16(const int64_t* sums, int64_t threshold) {
  return AllOpaque(sums, threshold) && AllOpaque(sums + 8, threshold);
}

// Blocks of sixteen, the opaque and the undrawn ones at once; the others (the seam) as
// two blocks of eight on the AVX2 path. The interior is most of a face, so this halves
// the per-block work of most of the layer.
template <typename Sum>
__attribute__((target("avx512f,avx512bw,avx512vl"))) void CompositeRowAvx512(
    const RowIo<Sum>& row, int n, const SeamAlpha& seam) {
  int x = 0;
  for (; x + 16 <= n; x += 16) {
    const RowIo<Sum> io = row.At(x);
    const __m128i block = _mm_loadu_si128(reinterpret_cast<const __m128i*>(io.cover));
    const __mmask16 covered = _mm_test_epi8_mask(block, block);
    if (covered == 0) {
      io.CopyBack(16);
      continue;
    }
    if (covered == 0xffff && (!io.sums || AllOpaque16(io.sums, seam.opaque_from()))) {
      StoreBgr16(_mm512_loadu_si512(io.face), io.dst);
      continue;
    }
    CompositeRowAvx2(io, 16, seam);
  }
  CompositeRowAvx2(row.At(x), n - x, seam);
}

bool HasAvx512() { return span::FastestPath() >= span::Path::kAvx512; }
#endif

template <typename Sum>
void CompositeRow(const RowIo<Sum>& io, int n, const SeamAlpha& seam) {
#ifdef OMOKAGE_HAVE_AVX2_PATH
  if (HasAvx512()) return CompositeRowAvx512(io, n, seam);
  if (HasAvx2()) return CompositeRowAvx2(io, n, seam);
#endif
  CompositeRowPortable(io, n, seam);
}

// The backdrop's BGR row behind canvas row y, from the roi's first column on: the
// image's own row, or one row of the colour (for every y).
class BackdropRows {
 public:
  BackdropRows(const Background& backdrop, const cv::Rect& roi)
      : image_(backdrop.image), x_(roi.x) {
    if (!image_.empty()) return;
    colour_.resize(3 * static_cast<size_t>(roi.width));
    for (size_t i = 0; i < colour_.size(); ++i) {
      colour_[i] = cv::saturate_cast<uint8_t>(backdrop.colour[static_cast<int>(i % 3)]);
    }
  }
  const uint8_t* At(int y) const {
    return colour_.empty() ? image_.ptr(y) + 3 * x_ : colour_.data();
  }

 private:
  const cv::Mat& image_;
  int x_;
  std::vector<uint8_t> colour_;  // empty when there is an image
};

// Rows [begin, end) of the roi: the layer over the backdrop, into the canvas.
template <typename Sum>
void CompositeRows(const FaceLayer& layer, const SeamAlpha& seam, const BackdropRows& back,
                   int begin, int end, cv::Mat& canvas) {
  const cv::Rect& roi = layer.roi;
  const auto io = [&](int y, const Sum* sums) {
    return RowIo<Sum>{layer.colour.ptr<uint8_t>(y), layer.coverage.ptr<uint8_t>(y), sums,
                      back.At(roi.y + y), canvas.ptr<uint8_t>(roi.y + y) + 3 * roi.x};
  };
  if (seam.radius() < 1) {
    for (int y = begin; y < end; ++y) CompositeRow(io(y, nullptr), roi.width, seam);
    return;
  }
  BoxSums<Sum> box(layer.coverage, seam.radius(), begin);
  std::vector<Sum> sums(roi.width);
  for (int y = begin; y < end; ++y) {
    box.Next(y, sums.data());
    CompositeRow(io(y, sums.data()), roi.width, seam);
  }
}

// Rows are shared out in bands, one a thread; a band starts its box sums afresh, which
// costs 2 radius + 1 rows of column sums.
constexpr int kMinRowsPerThread = 64;

template <typename Sum>
void CompositeRoi(const FaceLayer& layer, const SeamAlpha& seam, const Background& backdrop,
                  int threads, cv::Mat& canvas) {
  const BackdropRows back(backdrop, layer.roi);
  const int rows = layer.roi.height;
  const int bands = std::clamp(rows / kMinRowsPerThread, 1, std::max(1, threads));
  // The threads take bands in turn: RunTogether may run fewer of them than asked for.
  std::atomic<int> next{0};
  RunTogether(bands, [&](int) {
    for (int band; (band = next.fetch_add(1)) < bands;) {
      CompositeRows<Sum>(layer, seam, back, rows * band / bands, rows * (band + 1) / bands, canvas);
    }
  });
}

// Whether the box sums of this seam fit 16 bits.
bool SumsFit16(const SeamAlpha& seam) {
  const int64_t side = 2 * seam.radius() + 1;
  return 255 * side * side <= 65535;
}

// `area` of the canvas put back to the backdrop.
void Restore(const Background& backdrop, const cv::Rect& area, cv::Mat& canvas) {
  if (area.area() == 0) return;
  if (backdrop.image.empty()) {
    canvas(area).setTo(backdrop.colour);
  } else if (backdrop.image.data != canvas.data) {
    backdrop.image(area).copyTo(canvas(area));
  }
}

// The parts of `stale` outside `roi` put back to the backdrop: the rows above and below
// the roi, and beside it on its rows.
void RestoreAround(const Background& backdrop, const cv::Rect& stale, const cv::Rect& roi,
                   cv::Mat& canvas) {
  const cv::Rect inside = stale & cv::Rect(0, 0, canvas.cols, canvas.rows);
  if (roi.area() == 0) return Restore(backdrop, inside, canvas);
  const int w = canvas.cols, h = canvas.rows, right = roi.x + roi.width,
            bottom = roi.y + roi.height;
  const cv::Rect rows(0, roi.y, w, roi.height);
  Restore(backdrop, inside & cv::Rect(0, 0, w, roi.y), canvas);
  Restore(backdrop, inside & cv::Rect(0, bottom, w, h - bottom), canvas);
  Restore(backdrop, inside & rows & cv::Rect(0, 0, roi.x, h), canvas);
  Restore(backdrop, inside & rows & cv::Rect(right, 0, w - right, h), canvas);
}

}  // namespace

void FaceAlpha(const FaceLayer& layer, double feather, cv::Mat& alpha) {
  const SeamAlpha seam(feather);
  if (seam.radius() < 1 || layer.roi.area() == 0) {
    layer.coverage.convertTo(alpha, CV_32F, 1.0 / 255);
    return;
  }
  alpha.create(layer.coverage.size(), CV_32F);
  BoxSums<int64_t> box(layer.coverage, seam.radius(), 0);
  std::vector<int64_t> sums(alpha.cols);
  for (int y = 0; y < alpha.rows; ++y) {
    box.Next(y, sums.data());
    const uint8_t* cover = layer.coverage.ptr<uint8_t>(y);
    float* a = alpha.ptr<float>(y);
    for (int x = 0; x < alpha.cols; ++x) a[x] = cover[x] ? seam.At(sums[x]) : 0.0f;
  }
}

cv::Mat FaceAlpha(const FaceLayer& layer, double feather) {
  cv::Mat alpha;
  FaceAlpha(layer, feather, alpha);
  return alpha;
}

void CompositeFrame(const FaceLayer& layer, const Background& backdrop, double feather,
                    const cv::Rect& stale, cv::Mat& canvas, int threads) {
  if (canvas.type() != CV_8UC3 || layer.colour.type() != CV_8UC4 ||
      (layer.roi & cv::Rect(0, 0, canvas.cols, canvas.rows)) != layer.roi) {
    throw Failure("Composite: the canvas must be 8-bit colour and hold the face layer");
  }
  if (!backdrop.image.empty() &&
      (backdrop.image.type() != CV_8UC3 || backdrop.image.size() != canvas.size())) {
    throw Failure("Composite: the backdrop image must be 8-bit colour and canvas-sized");
  }
  RestoreAround(backdrop, stale, layer.roi, canvas);
  if (layer.roi.area() == 0) return;
  const SeamAlpha seam(feather);
  if (SumsFit16(seam)) {
    CompositeRoi<uint16_t>(layer, seam, backdrop, threads, canvas);
  } else {
    CompositeRoi<int64_t>(layer, seam, backdrop, threads, canvas);
  }
}

void CompositeInto(const FaceLayer& layer, const cv::Mat& background, double feather, cv::Mat& out,
                   int threads) {
  if (background.type() != CV_8UC3) {
    throw Failure("Composite: the background must be 8-bit colour");
  }
  // Over itself: the canvas holds its backdrop already, nothing is stale.
  if (background.data == out.data) {
    return CompositeFrame(layer, Background{{}, out}, feather, cv::Rect(), out, threads);
  }
  out.create(background.size(), CV_8UC3);
  CompositeFrame(layer, Background{{}, background}, feather, cv::Rect(0, 0, out.cols, out.rows),
                 out, threads);
}

cv::Mat Composite(const FaceLayer& layer, const cv::Mat& background, double feather) {
  cv::Mat out;
  CompositeInto(layer, background, feather, out);
  return out;
}

}  // namespace omokage
