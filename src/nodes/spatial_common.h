#pragma once
// Helpers shared by the spatial atomic nodes (spatial_*.cpp): the running-sum box filter that
// makes blurs O(1) per pixel in the radius, line cursors for it, wrap/clamp/matte-aware bilinear
// taps, transposition and small numeric helpers.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/image.h"
#include "core/thread_pool.h"
#include "engine/node_context.h"

namespace mm::spatial {

inline constexpr double kPi = 3.14159265358979323846;

// Pixel-like parameters are given in pixels of a 256 px image.
inline double pixel_scale(const NodeContext& c) {
  return c.width / 256.0;
}

inline int64_t floor_div(int64_t a, int64_t b) {
  int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}
inline int64_t mod(int64_t a, int64_t b) {
  return a - floor_div(a, b) * b;
}

// The input in `slot`, or a transparent black image of the node's size (Designer reads an
// unconnected image input as black).
inline const Image& input_or_zero(const NodeContext& c, int index, Image& storage, int channels) {
  if (c.inputs[index]) return *c.inputs[index];
  storage = Image(c.width, c.height, channels);
  return storage;
}

// Outputs input `index` unchanged (shared, no copy), or `fallback` when it is unconnected.
inline void pass_through(NodeContext& c, int index, const Image& fallback) {
  if (ImagePtr ref = c.input_ref(index))
    c.set_output(0, std::move(ref));
  else
    c.set_output(0, std::make_shared<Image>(fallback));
}

// A position along a line of n samples, each `lanes` contiguous floats, sample p at
// base + p * stride; advancing past the end wraps to the start.
struct StridedCursor {
  float* base;
  int64_t stride;
  int64_t n;
  int64_t p = 0;
  void seek(int64_t q) { p = q; }
  float* get() const { return base + p * stride; }
  void next() {
    if (++p == n) p = 0;
  }
};

// A position along a chain of image rows: row r is followed by row (r + shift) mod h, so a
// sheared line that leaves the right edge continues where it re-enters on the left.
struct ChainCursor {
  float* img;
  int w, h, channels;
  int shift;
  int row0;  // first row of the chain
  int x = 0, row = 0;
  void seek(int64_t p) {
    int64_t k = p / w;
    x = static_cast<int>(p - k * w);
    row = static_cast<int>(mod(row0 + k * shift, h));
  }
  float* get() const { return img + (static_cast<size_t>(row) * w + x) * channels; }
  void next() {
    if (++x == w) {
      x = 0;
      row += shift;
      // |shift| may exceed h (a slope near 1 on an image wider than tall): reduce fully.
      if (row >= h || row < 0) row = static_cast<int>(mod(row, h));
    }
  }
};

inline constexpr int kMaxLanes = 64;

// Anti-aliased box of half-width r (> 0) on a periodic line of n samples: out(i) is the mean of
// the piecewise-constant line over [i + 0.5 - r, i + 0.5 + r], i.e. the kernel
// clamp(r + 0.5 - |k|, 0, 1) / 2r. A running sum makes the cost O(1) per sample whatever r;
// radii over the line length add whole periods. Computes outputs [i0, i1); `lanes` <= kMaxLanes
// interleaved channels are filtered independently. r < 0.5 degenerates to the identity.
template <class Src, class Dst>
void box_line(Src a, Src b, Dst o, int64_t n, int lanes, double r, int64_t i0, int64_t i1) {
  const int64_t ja = static_cast<int64_t>(std::floor(0.5 + r));
  const int64_t jb = static_cast<int64_t>(std::floor(0.5 - r));
  const double ta = 0.5 + r - static_cast<double>(ja);
  const double tb = 0.5 - r - static_cast<double>(jb);
  const double inv = 1.0 / (2.0 * r);
  const int64_t cnt = ja - jb;  // samples fully inside the window: [i + jb, i + ja)
  const int64_t full = cnt / n, rem = cnt % n;
  double acc[kMaxLanes];
  for (int l = 0; l < lanes; ++l) acc[l] = 0.0;
  if (full > 0) {
    a.seek(0);
    for (int64_t k = 0; k < n; ++k, a.next()) {
      const float* p = a.get();
      for (int l = 0; l < lanes; ++l) acc[l] += p[l];
    }
    for (int l = 0; l < lanes; ++l) acc[l] *= static_cast<double>(full);
  }
  a.seek(mod(i0 + jb, n));
  for (int64_t k = 0; k < rem; ++k, a.next()) {
    const float* p = a.get();
    for (int l = 0; l < lanes; ++l) acc[l] += p[l];
  }
  // `a` now sits at i0 + ja (cnt = full * n + rem).
  b.seek(mod(i0 + jb, n));
  o.seek(i0);
  for (int64_t i = i0; i < i1; ++i) {
    const float* pa = a.get();
    const float* pb = b.get();
    float* po = o.get();
    for (int l = 0; l < lanes; ++l) {
      po[l] = static_cast<float>((acc[l] + ta * pa[l] - tb * pb[l]) * inv);
      acc[l] += static_cast<double>(pa[l]) - static_cast<double>(pb[l]);
    }
    a.next();
    b.next();
    o.next();
  }
}

// Box-filters every row of `src` into `dst` (same size) with half-width r pixels, wrapping.
inline void box_rows(const Image& src, Image& dst, double r, ThreadPool& pool) {
  const int w = src.width(), c = src.channels();
  float* s = const_cast<float*>(src.data());
  parallel_rows(pool, src.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* row = s + static_cast<size_t>(y) * w * c;
      StridedCursor in{row, c, w}, out{dst.row(y), c, w};
      box_line(in, in, out, w, c, r, 0, w);
    }
  });
}

// Box-filters every column in place: bands of up to kMaxLanes floats are copied to a small
// contiguous scratch (rows walk together, so memory is read row by row) and filtered back.
inline void box_columns_inplace(Image& img, double r, ThreadPool& pool) {
  const int h = img.height();
  const int64_t row_floats = static_cast<int64_t>(img.width()) * img.channels();
  const int64_t bands = (row_floats + kMaxLanes - 1) / kMaxLanes;
  pool.parallel_for(bands, [&](int64_t b0, int64_t b1) {
    std::vector<float> scratch(static_cast<size_t>(h) * kMaxLanes);
    for (int64_t b = b0; b < b1; ++b) {
      const int64_t x0 = b * kMaxLanes;
      const int lanes = static_cast<int>(std::min<int64_t>(kMaxLanes, row_floats - x0));
      for (int y = 0; y < h; ++y)
        std::memcpy(scratch.data() + static_cast<size_t>(y) * lanes, img.row(y) + x0,
                    sizeof(float) * lanes);
      StridedCursor in{scratch.data(), lanes, h};
      StridedCursor out{img.data() + x0, row_floats, h};
      box_line(in, in, out, h, lanes, r, 0, h);
    }
  });
}

// Transposed copy of rows [x0, x1) of the output (source columns), C channels.
template <int C>
void transpose_band(const Image& src, Image& out, int x0, int x1) {
  constexpr int kTile = 16;
  const int h = src.height();
  for (int ya = 0; ya < h; ya += kTile) {
    const int yb = std::min(h, ya + kTile);
    for (int x = x0; x < x1; ++x) {
      float* o = out.row(x);
      for (int y = ya; y < yb; ++y) {
        const float* s = src.at(x, y);
        for (int k = 0; k < C; ++k) o[y * C + k] = s[k];
      }
    }
  }
}

// Transposed copy (w x h -> h x w).
inline Image transpose(const Image& src, ThreadPool& pool) {
  Image out = Image::uninitialized(src.height(), src.width(), src.channels());
  constexpr int kBand = 16;
  const int bands = (src.width() + kBand - 1) / kBand;
  parallel_rows(pool, bands, [&](int b0, int b1) {
    for (int b = b0; b < b1; ++b) {  // one band at a time keeps both sides in cache
      const int x0 = b * kBand, x1 = std::min(src.width(), x0 + kBand);
      if (src.channels() == 4)
        transpose_band<4>(src, out, x0, x1);
      else
        transpose_band<1>(src, out, x0, x1);
    }
  });
  return out;
}

// Box blur of half-length r pixels along the direction `angle_turns` (turns, y down), wrapping;
// the kernel of the atomic Directional Blur, O(1) per pixel in r. r <= 0.5 returns a copy.
Image directional_blur(const Image& in, double r, double angle_turns, ThreadPool& pool);

// How a bilinear tap outside the image along one axis is resolved.
enum class Edge : uint8_t { Wrap, Clamp, Matte };

// Index of tap i along an axis of n pixels; -1 means "outside, use the matte".
inline int edge_index(int i, int n, Edge e) {
  if (i >= 0 && i < n) return i;
  switch (e) {
    case Edge::Wrap:
      return wrap_index(i, n);
    case Edge::Clamp:
      return i < 0 ? 0 : n - 1;
    case Edge::Matte:
      return -1;
  }
  return -1;
}

// Bilinear sample at pixel-space position (fx, fy), pixel centres at integers. `matte` holds
// `channels` floats for Edge::Matte axes (may be null otherwise).
inline void bilinear_tap(const Image& img, double fx, double fy, Edge ex, Edge ey,
                         const float* matte, float* out) {
  const int w = img.width(), h = img.height(), c = img.channels();
  const double flx = std::floor(fx), fly = std::floor(fy);
  const float tx = static_cast<float>(fx - flx), ty = static_cast<float>(fy - fly);
  // Clamp huge coordinates before the int conversion (a wild warp must not overflow).
  const double lim = 1e9;
  const int x0 = static_cast<int>(std::clamp(flx, -lim, lim));
  const int y0 = static_cast<int>(std::clamp(fly, -lim, lim));
  const int xa = edge_index(x0, w, ex), xb = edge_index(x0 + 1, w, ex);
  const int ya = edge_index(y0, h, ey), yb = edge_index(y0 + 1, h, ey);
  auto px = [&](int x, int y) { return (x < 0 || y < 0) ? matte : img.at(x, y); };
  const float* p00 = px(xa, ya);
  const float* p10 = px(xb, ya);
  const float* p01 = px(xa, yb);
  const float* p11 = px(xb, yb);
  for (int k = 0; k < c; ++k) {
    float top = p00[k] + (p10[k] - p00[k]) * tx;
    float bot = p01[k] + (p11[k] - p01[k]) * tx;
    out[k] = top + (bot - top) * ty;
  }
}

// Wrap on tiled axes (ctx.tiling: 1 horizontal, 2 vertical, 3 both), `other` elsewhere.
inline Edge edge_x(int tiling, Edge other) {
  return (tiling & 1) ? Edge::Wrap : other;
}
inline Edge edge_y(int tiling, Edge other) {
  return (tiling & 2) ? Edge::Wrap : other;
}

}  // namespace mm::spatial

namespace mm {
// What the Bitmap node draws for a resource that cannot be found: 8 x 8 magenta and black
// squares (white and black in gray).
Image missing_resource_image(int width, int height, int channels);
}  // namespace mm
