#pragma once
// Helpers shared by the per-pixel and neighbourhood atomic nodes (pixel_*.cpp): lookup tables
// for curve-like remaps, constant rows standing in for unconnected inputs, and neighbour indices
// that honour the node's tiling.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "engine/node_context.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>  // _MM_TRANSPOSE4_PS
#define MM_PIXEL_SSE 1
#else
#define MM_PIXEL_SSE 0
#endif

namespace mm::pixel {

// A remap of [0, 1] tabulated at kLutSize evenly spaced points (k / (kLutSize - 1)) and read
// with linear interpolation. 4096 intervals keep smooth remaps within ~1e-6 and hit the
// quarter/half/eighth positions exactly.
inline constexpr int kLutIntervals = 4096;
inline constexpr int kLutSize = kLutIntervals + 1;

// Clamp to [0, 1] written as selects (vectorizes; NaN becomes 0).
inline float clamp01(float v) {
  float r = v > 0.f ? v : 0.f;
  return r < 1.f ? r : 1.f;
}

// Index and fraction of v in a table over [0, 1]; v must already be in [0, 1].
inline void lut_locate(float v, int& i, float& t) {
  float f = v * static_cast<float>(kLutIntervals);
  int k = static_cast<int>(f);
  k = k < 0 ? 0 : (k > kLutIntervals - 1 ? kLutIntervals - 1 : k);
  i = k;
  t = f - static_cast<float>(k);
}

inline float lut_read(const float* lut, float v) {
  int i;
  float t;
  lut_locate(v, i, t);
  return lut[i] + (lut[i + 1] - lut[i]) * t;
}

// Folds an out-of-range value into [0, 1] (repeat addressing) or clamps it; values already in
// [0, 1] (including 1) are unchanged. NaN becomes 0.
inline float address(float v, bool repeat) {
  if (v >= 0.f && v <= 1.f) return v;
  if (!repeat || !std::isfinite(v)) return v > 1.f ? 1.f : 0.f;
  return v - std::floor(v);
}

// address() over a row, written branch-free so it vectorizes.
inline void address_row(const float* __restrict in, float* __restrict out, size_t n, bool repeat) {
  if (!repeat) {
    for (size_t i = 0; i < n; ++i) out[i] = clamp01(in[i]);
    return;
  }
  for (size_t i = 0; i < n; ++i) {
    float v = in[i];
    float fr = v - std::floor(v);
    float r = (v >= 0.f && v <= 1.f) ? v : fr;
    out[i] = r == r && std::isfinite(v) ? r : 0.f;
  }
}

// The identity remap as a table (for lanes without their own table in a vector lookup).
inline const std::vector<float>& identity_table() {
  static const std::vector<float> t = [] {
    std::vector<float> v(kLutSize);
    for (int k = 0; k < kLutSize; ++k) v[k] = static_cast<float>(k) / kLutIntervals;
    return v;
  }();
  return t;
}

// A row of `n` floats of value `v`, used for an unconnected input.
inline std::vector<float> constant_row(size_t n, float v) {
  return std::vector<float>(n, v);
}

// Neighbour row/column index along an axis: wraps when the axis tiles, clamps to the edge
// otherwise.
inline int neighbour(int i, int n, bool wrap) {
  if (wrap) return wrap_index(i, n);
  return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

inline bool tiles_x(const NodeContext& c) {
  return (c.tiling & 1) != 0;
}
inline bool tiles_y(const NodeContext& c) {
  return (c.tiling & 2) != 0;
}

#if MM_PIXEL_SSE
// Four-lane helpers (SSE2, part of every x86-64 CPU): a pixel's RGBA, or four gray pixels.
namespace simd {
inline __m128 clamp01(__m128 v) {
  // max(v, 0) returns 0 for NaN lanes (the second operand), like the scalar clamp01.
  return _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.f));
}
inline __m128 select(__m128 mask, __m128 a, __m128 b) {
  return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}
// Lane mask of the alpha channel of an RGBA pixel.
inline __m128 alpha_lane() {
  return _mm_castsi128_ps(_mm_set_epi32(-1, 0, 0, 0));
}
inline __m128 broadcast_alpha(__m128 v) {
  return _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 3, 3));
}

// Table lookup with linear interpolation per lane (lane k reads table k); v in [0, 1].
inline __m128 lut_read4(const float* const tables[4], __m128 v) {
  __m128 f = _mm_mul_ps(v, _mm_set1_ps(static_cast<float>(kLutIntervals)));
  __m128i i = _mm_cvttps_epi32(_mm_min_ps(f, _mm_set1_ps(kLutIntervals - 1.f)));
  __m128 t = _mm_sub_ps(f, _mm_cvtepi32_ps(i));
  alignas(16) int32_t idx[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(idx), i);
  __m128 a =
      _mm_setr_ps(tables[0][idx[0]], tables[1][idx[1]], tables[2][idx[2]], tables[3][idx[3]]);
  __m128 b = _mm_setr_ps(tables[0][idx[0] + 1], tables[1][idx[1] + 1], tables[2][idx[2] + 1],
                         tables[3][idx[3] + 1]);
  return _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), t));
}
}  // namespace simd
#endif

}  // namespace mm::pixel
