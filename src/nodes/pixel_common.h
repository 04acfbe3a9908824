#pragma once
// Helpers shared by the per-pixel and neighbourhood atomic nodes (pixel_*.cpp): lookup tables
// for curve-like remaps, constant rows standing in for unconnected inputs, and neighbour indices
// that honour the node's tiling.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/image.h"
#include "engine/node_context.h"

namespace mm::pixel {

// A remap of [0, 1] tabulated at kLutSize evenly spaced points (k / (kLutSize - 1)) and read
// with linear interpolation. 4096 intervals keep smooth remaps within ~1e-6 and hit the
// quarter/half/eighth positions exactly.
inline constexpr int kLutIntervals = 4096;
inline constexpr int kLutSize = kLutIntervals + 1;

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

}  // namespace mm::pixel
