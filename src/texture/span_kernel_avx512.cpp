// The span kernel's AVX-512 path: sixteen pixels at a time, masked loads and stores at
// the ends of rows, twice the registers of AVX2 (no spills with two photos). The
// arithmetic is the AVX2 path's, lane for lane. Texel pairs are loaded one by one:
// gathers were slower on the CPUs measured (AMD Zen 5).

// GCC 12's AVX-512 headers start vectors as `__m512i __Y = __Y;` and then warn of it
// (GCC bug 105593, fixed in 13); it must be off before the headers are read.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "texture/span_kernel_paths.h"

#ifdef OMOKAGE_HAVE_X86_PATHS

namespace omokage::span::paths {
namespace {

#define OMOKAGE_AVX512 __attribute__((target("avx512f,avx512bw,avx512vl"), always_inline)) inline

// Sixteen pixels' samples of one photo, value << 7 in 16-bit lanes: `lo` holds pixels
// 0..7 and `hi` pixels 8..15 (left zero when the block has only eight pixels to draw).
struct Samples16 {
  __m512i lo, hi;
};

// Each of the 16 lanes' 32-bit value, twice: the lo pixels' values then the hi pixels'.
OMOKAGE_AVX512 __m512i PerPixelLo(__m512i lanes) {
  return _mm512_permutexvar_epi32(_mm512_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7),
                                  lanes);
}
OMOKAGE_AVX512 __m512i PerPixelHi(__m512i lanes) {
  return _mm512_permutexvar_epi32(
      _mm512_setr_epi32(8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13, 14, 14, 15, 15), lanes);
}

// Gathered texel pairs (B0 G0 R0 B1 G1 R1 and two bytes beyond, per pixel), interleaved
// per channel with zeros for the fourth (B0 B1 G0 G1 R0 R1 0 0), minus 128 each (see the
// AVX2 path's Signed).
OMOKAGE_AVX512 __m512i Interleaved(__m512i pairs) {
  const __m512i interleave =
      _mm512_broadcast_i32x4(_mm_setr_epi8(0, 3, 1, 4, 2, 5, -1, -1, 8, 11, 9, 12, 10, 13, -1, -1));
  return _mm512_xor_si512(_mm512_shuffle_epi8(pairs, interleave), _mm512_set1_epi8(-128));
}

// The texel pairs of eight pixels, at the offsets (bytes, two per entry) `offsets[0..3]`
// from `row`.
OMOKAGE_AVX512 __m512i LoadPairs8(const uint8_t* row, const uint64_t* offsets) {
  const auto two = [row, offsets](int k) {
    const __m128i first =
        _mm_loadl_epi64(reinterpret_cast<const __m128i*>(AtLowHalf(row, offsets[k])));
    return _mm_castpd_si128(_mm_loadh_pd(
        _mm_castsi128_pd(first), reinterpret_cast<const double*>(AtHighHalf(row, offsets[k]))));
  };
  const __m256i low = _mm256_inserti128_si256(_mm256_castsi128_si256(two(0)), two(1), 1);
  const __m256i high = _mm256_inserti128_si256(_mm256_castsi128_si256(two(2)), two(3), 1);
  return _mm512_inserti64x4(_mm512_castsi256_si512(low), high, 1);
}

// Texel columns x as byte offsets in their row (3 bytes a texel).
OMOKAGE_AVX512 __m512i ColumnBytes(__m512i x) {
  return _mm512_add_epi32(x, _mm512_slli_epi32(x, 1));
}

// Eight pixels' bilinear samples from the texel pairs at `offsets[0..3]` (see LoadPairs8) in rows
// `top` and top + stride, with the weight pairs `wx` and vertical fractions `wy`.
OMOKAGE_AVX512 __m512i Bilinear8(const uint8_t* top, int32_t stride, const uint64_t* offsets,
                                 __m512i wx, __m512i wy) {
  const __m512i h0 = _mm512_maddubs_epi16(wx, Interleaved(LoadPairs8(top, offsets)));
  const __m512i h1 = _mm512_maddubs_epi16(wx, Interleaved(LoadPairs8(top + stride, offsets)));
  const __m512i s = _mm512_add_epi16(h0, _mm512_mulhrs_epi16(_mm512_sub_epi16(h1, h0), wy));
  return _mm512_add_epi16(s, _mm512_set1_epi16(128 << 7));
}

// The samples at sixteen positions (the first eight only when `eight`), clamped into
// the photo when `kClamp`.
template <bool kClamp>
OMOKAGE_AVX512 Samples16 Bilinear16(const Sampler& s, __m512i u, __m512i v, bool eight) {
  if (kClamp) {
    u = _mm512_min_epi32(_mm512_max_epi32(u, _mm512_setzero_si512()), _mm512_set1_epi32(s.max_u));
    v = _mm512_min_epi32(_mm512_max_epi32(v, _mm512_setzero_si512()), _mm512_set1_epi32(s.max_v));
  }
  const __m512i mask = _mm512_set1_epi32(kFractionMask);
  const __m512i fx = _mm512_and_si512(_mm512_srli_epi32(u, kFractionShift), mask);
  const __m512i fy =
      _mm512_slli_epi32(_mm512_and_si512(_mm512_srli_epi32(v, kFractionShift), mask), 8);
  // Per lane the byte pair (128 - fx, fx) twice, and fy << 8 twice.
  const __m512i wx =
      _mm512_or_si512(_mm512_slli_epi32(fx, 8), _mm512_sub_epi32(_mm512_set1_epi32(128), fx));
  const __m512i wx2 = _mm512_or_si512(wx, _mm512_slli_epi32(wx, 16));
  const __m512i wy2 = _mm512_or_si512(fy, _mm512_slli_epi32(fy, 16));
  alignas(64) uint64_t offsets[8];
  _mm512_store_si512(offsets,
                     _mm512_add_epi32(_mm512_mullo_epi32(_mm512_srli_epi32(v, kPositionBits),
                                                         _mm512_set1_epi32(s.stride)),
                                      ColumnBytes(_mm512_srli_epi32(u, kPositionBits))));
  Samples16 out;
  out.lo = Bilinear8(s.texels, s.stride, offsets, PerPixelLo(wx2), PerPixelLo(wy2));
  out.hi = eight ? _mm512_setzero_si512()
                 : Bilinear8(s.texels, s.stride, offsets + 4, PerPixelHi(wx2), PerPixelHi(wy2));
  return out;
}

// A photo's positions along a row, sixteen pixels at a time.
struct Walk {
  __m512i u, v;
};

// Two photos' source planes times 1 << 16 (exact: a power of two), in the lanes
// (u of the first, v of the first, u of the second, v of the second).
struct PlanePair {
  __m256d a, b, c;
};

OMOKAGE_AVX512 PlanePair PlanesOf(const Sampler& first, const Sampler& second) {
  constexpr double k = 1 << kPositionBits;
  return {_mm256_setr_pd(first.u.a * k, first.v.a * k, second.u.a * k, second.v.a * k),
          _mm256_setr_pd(first.u.b * k, first.v.b * k, second.u.b * k, second.v.b * k),
          _mm256_setr_pd(first.u.c * k, first.v.c * k, second.u.c * k, second.v.c * k)};
}

// FixedAt of the four planes at pixel (x, y): a row's starts in one evaluation, without
// the trips through general registers that scalar conversions and broadcasts take.
OMOKAGE_AVX512 __m512i StartsAt(const PlanePair& p, __m256d x, __m256d y) {
  const __m256d t = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(p.a, x), _mm256_mul_pd(p.b, y)), p.c);
  return _mm512_zextsi128_si512(_mm256_cvtpd_epi32(t));
}

// Lane `k` of `lanes` in every lane.
OMOKAGE_AVX512 __m512i Broadcast(__m512i lanes, int k) {
  return _mm512_permutexvar_epi32(_mm512_set1_epi32(k), lanes);
}

// The weighted sum of the photos' samples of a block, in lo and hi (left as the sample
// itself for a lone photo when not kWeighted).
template <bool kClamp, int kCount, bool kWeighted>
OMOKAGE_AVX512 void SampleAll(const Sampler* samplers, const Walk* walks, const __m512i* weight,
                              int count, bool eight, __m512i& lo, __m512i& hi) {
#pragma GCC unroll 2
  for (int i = 0; i < count; ++i) {
    const Samples16 sample = Bilinear16<kClamp>(samplers[i], walks[i].u, walks[i].v, eight);
    if (!kWeighted) {
      lo = sample.lo, hi = sample.hi;
    } else {
      lo = _mm512_add_epi16(lo, _mm512_mulhrs_epi16(sample.lo, weight[i]));
      hi = _mm512_add_epi16(hi, _mm512_mulhrs_epi16(sample.hi, weight[i]));
    }
  }
}

// The rows with `count` photos (kCount of them when it is not 0), their source
// positions clamped into the photos when `kClamp`, their samples weighted when kWeighted.
template <int kCount, bool kWeighted, bool kClamp>
__attribute__((target("avx512f,avx512bw,avx512vl"))) void DrawAvx512(const Row* rows, int row_count,
                                                                     const Sampler* samplers,
                                                                     int count,
                                                                     const Plane& depth_plane) {
  if (kCount != 0) count = kCount;
  constexpr int kSlots = kCount != 0 ? kCount : kMaxSamplers;
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  // Per photo, what is the same on every row: the steps and the weight.
  __m512i lane_du[kSlots], lane_dv[kSlots], du16[kSlots], dv16[kSlots], weight[kSlots];
  for (int i = 0; i < count; ++i) {
    const int32_t du = Fixed(samplers[i].u.a), dv = Fixed(samplers[i].v.a);
    lane_du[i] = _mm512_mullo_epi32(lane, _mm512_set1_epi32(du));
    lane_dv[i] = _mm512_mullo_epi32(lane, _mm512_set1_epi32(dv));
    du16[i] = _mm512_set1_epi32(Times(du, 16));
    dv16[i] = _mm512_set1_epi32(Times(dv, 16));
    weight[i] = _mm512_set1_epi64(WeightLanes(samplers[i]));
  }
  const __m512 dz = _mm512_set1_ps(static_cast<float>(depth_plane.a));
  constexpr int kBits = kWeighted ? kWeightedBits : kSampleBits;
  const __m512i half = _mm512_set1_epi16(kWeighted ? kHalfWeighted : kHalfSample);
  // packs works per 128-bit lane (pixel pairs 0 4 1 5 2 6 3 7); this restores them.
  const __m512i pair_order = _mm512_setr_epi64(0, 2, 4, 6, 1, 3, 5, 7);
  PlanePair planes[(kSlots + 1) / 2];
  for (int i = 0; i < count; i += 2) {
    planes[i / 2] = PlanesOf(samplers[i], samplers[i + 1 < count ? i + 1 : i]);
  }
  Walk walks[kSlots];
  for (const Row* row = rows; row != rows + row_count; ++row) {
    const int n = row->x1 - row->x0;
    const __m256d x = _mm256_set1_pd(row->x0), y = _mm256_set1_pd(row->y);
    for (int i = 0; i < count; i += 2) {
      const __m512i starts = StartsAt(planes[i / 2], x, y);
      walks[i] = {_mm512_add_epi32(Broadcast(starts, 0), lane_du[i]),
                  _mm512_add_epi32(Broadcast(starts, 1), lane_dv[i])};
      if (i + 1 < count) {
        walks[i + 1] = {_mm512_add_epi32(Broadcast(starts, 2), lane_du[i + 1]),
                        _mm512_add_epi32(Broadcast(starts, 3), lane_dv[i + 1])};
      }
    }
    const __m512 z0 = _mm512_set1_ps(DepthAt(depth_plane, row->x0, row->y));
    for (int k = 0; k < n; k += 16) {
      const __m512i index = _mm512_add_epi32(_mm512_set1_epi32(k), lane);
      __mmask16 pass = _mm512_cmpgt_epi32_mask(_mm512_set1_epi32(n), index);
      if (row->depth) {
        const __m512 z = _mm512_add_ps(z0, _mm512_mul_ps(_mm512_cvtepi32_ps(index), dz));
        const __m512 old = _mm512_maskz_loadu_ps(pass, row->depth + k);
        pass = _mm512_mask_cmp_ps_mask(pass, z, old, _CMP_LT_OQ);
        _mm512_mask_storeu_ps(row->depth + k, pass, z);
      }
      if (pass != 0) {
        const bool eight = pass < 256;  // the short ends of rows
        __m512i lo = _mm512_setzero_si512(), hi = _mm512_setzero_si512();
        SampleAll<kClamp, kCount, kWeighted>(samplers, walks, weight, count, eight, lo, hi);
        const __m512i pixels = _mm512_permutexvar_epi64(
            pair_order, _mm512_packus_epi16(_mm512_srai_epi16(_mm512_add_epi16(lo, half), kBits),
                                            _mm512_srai_epi16(_mm512_add_epi16(hi, half), kBits)));
        _mm512_mask_storeu_epi32(row->colour + 4 * k, pass, pixels);
        _mm_mask_storeu_epi8(row->coverage + k, pass, _mm_set1_epi8(-1));
      }
#pragma GCC unroll 2
      for (int i = 0; i < count; ++i) {
        walks[i].u = _mm512_add_epi32(walks[i].u, du16[i]);
        walks[i].v = _mm512_add_epi32(walks[i].v, dv16[i]);
      }
    }
  }
}

}  // namespace

void DrawRowsAvx512(const Row* rows, int row_count, const Sampler* samplers, int count,
                    const Plane& depth_plane) {
  const bool inside =
      std::all_of(samplers, samplers + count, [](const Sampler& s) { return s.inside; });
  WithCountConstant(samplers, count, [&](auto photos, auto weighted) {
    constexpr int kCount = decltype(photos)::value;
    constexpr bool kWeighted = decltype(weighted)::value;
    if (inside) {
      DrawAvx512<kCount, kWeighted, false>(rows, row_count, samplers, count, depth_plane);
    } else {
      DrawAvx512<kCount, kWeighted, true>(rows, row_count, samplers, count, depth_plane);
    }
  });
}

}  // namespace omokage::span::paths

#endif
