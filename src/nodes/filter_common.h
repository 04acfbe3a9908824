#pragma once
// Helpers shared by the library spatial filters (lib_filter_*.cpp): Blur HQ built from the
// atomic directional box blur, the separable box blur, fast wrapping bilinear taps, 2x2 mip
// reduction, a wrapping exact Euclidean distance transform and small per-pixel helpers. All
// filters wrap around the image borders (materials tile), like the atomic blur.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/image.h"
#include "core/thread_pool.h"
#include "engine/node_context.h"
#include "nodes/spatial_common.h"

namespace mm::libf {

inline constexpr float kPi = 3.14159265358979323846f;

inline float clamp01(float v) {
  return v > 0.f ? (v < 1.f ? v : 1.f) : 0.f;
}
// Rec. 709 luma of an RGB(A) pixel.
inline float luma(const float* p) {
  return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
}

// Finite-number check for a float parameter; a user error naming the field otherwise.
inline float finite_param(const NodeContext& c, const char* name) {
  const float v = c.f(name);
  if (!std::isfinite(v))
    c.fail(std::string("params.") + name, std::string(name) + " must be a finite number");
  return v;
}
// Integer parameter in [lo, hi]; a user error naming the field otherwise.
inline int int_param(const NodeContext& c, const char* name, int lo, int hi) {
  const int v = c.i(name);
  if (v < lo || v > hi)
    c.fail(std::string("params.") + name, std::string(name) + " must be between " +
                                              std::to_string(lo) + " and " + std::to_string(hi) +
                                              ", got " + std::to_string(v));
  return v;
}

// Input `index`, or a black image of the node's size with the port's channel count.
inline const Image& input_or_black(const NodeContext& c, int index, Image& storage, int channels) {
  if (c.inputs[index]) return *c.inputs[index];
  storage = Image(c.width, c.height, channels);
  return storage;
}

// Separable anti-aliased box blur of half-width r pixels (the atomic Blur kernel), wrapping.
inline Image box_blur(const Image& in, double r, ThreadPool& pool) {
  if (r <= 0.5) return in;
  Image out = Image::uninitialized(in.width(), in.height(), in.channels());
  spatial::box_rows(in, out, r, pool);
  spatial::box_columns_inplace(out, r, pool);
  return out;
}

// Box-filters every column of `src` into `dst` (same size) with half-width r: the result of
// spatial::box_columns_inplace on a copy, without the copy. Bands of kMaxLanes floats are
// gathered row by row into a contiguous scratch, so memory is read and written along rows.
inline void box_columns(const Image& src, Image& dst, double r, ThreadPool& pool) {
  const int h = src.height();
  const int64_t row_floats = static_cast<int64_t>(src.width()) * src.channels();
  const int64_t bands = (row_floats + spatial::kMaxLanes - 1) / spatial::kMaxLanes;
  pool.parallel_for(bands, [&](int64_t b0, int64_t b1) {
    std::vector<float> scratch(static_cast<size_t>(h) * spatial::kMaxLanes);
    for (int64_t b = b0; b < b1; ++b) {
      const int64_t x0 = b * spatial::kMaxLanes;
      const int lanes = static_cast<int>(std::min<int64_t>(spatial::kMaxLanes, row_floats - x0));
      for (int y = 0; y < h; ++y)
        std::copy_n(src.row(y) + x0, lanes, scratch.data() + static_cast<size_t>(y) * lanes);
      spatial::StridedCursor in{scratch.data(), lanes, h};
      spatial::StridedCursor out{dst.data() + x0, row_floats, h};
      spatial::box_line(in, in, out, h, lanes, r, 0, h);
    }
  });
}

// Box along exact diagonals (s = +-w rows of rise over one width, w a multiple of h so every
// sheared row closes on itself): the generic directional blur shears the image into a buffer,
// filters its rows and unshears, walking the whole image diagonally three times (cache and TLB
// hostile at 2048², more so with 1 channel). Here bands of consecutive diagonals are gathered
// into a small scratch, filtered with the same running-sum kernel and the same half-length, and
// scattered back: the same arithmetic on the same values (the shear weights are all 0), in one
// cache-resident pass.
template <int C>
inline Image diagonal_box(const Image& in, double r, int s, ThreadPool& pool) {
  const int w = in.width(), h = in.height();
  const double slope = static_cast<double>(s) / w;
  const double rx = r / std::sqrt(1.0 + slope * slope);
  const int64_t dir = s > 0 ? 1 : -1;  // the shear's row shift at column x is dir * x
  constexpr int kPerBand = 16 / C;     // diagonals per band: 16 floats per column step
  const int bands = (h + kPerBand - 1) / kPerBand;
  Image out = Image::uninitialized(w, h, C);
  parallel_rows(pool, bands, [&](int b0, int b1) {
    std::vector<float> a(static_cast<size_t>(w) * 16), o(a.size());
    for (int b = b0; b < b1; ++b) {
      const int k0 = b * kPerBand, n = std::min(kPerBand, h - k0), lanes = n * C;
      // Sheared row k holds I(x, k + dir * x): lane l of column x reads row k0 + l + dir * x.
      for (int x = 0; x < w; ++x) {
        int row = static_cast<int>(spatial::mod(k0 + dir * x, h));
        float* d = a.data() + static_cast<size_t>(x) * lanes;
        for (int l = 0; l < n; ++l, row = row + 1 == h ? 0 : row + 1) {
          const float* p = in.row(row) + static_cast<size_t>(x) * C;
          for (int k = 0; k < C; ++k) d[l * C + k] = p[k];
        }
      }
      spatial::StridedCursor src{a.data(), lanes, w}, dst{o.data(), lanes, w};
      spatial::box_line(src, src, dst, w, lanes, rx, 0, w);
      for (int x = 0; x < w; ++x) {
        int row = static_cast<int>(spatial::mod(k0 + dir * x, h));
        const float* d = o.data() + static_cast<size_t>(x) * lanes;
        for (int l = 0; l < n; ++l, row = row + 1 == h ? 0 : row + 1) {
          float* p = out.row(row) + static_cast<size_t>(x) * C;
          for (int k = 0; k < C; ++k) p[k] = d[l * C + k];
        }
      }
    }
  });
  return out;
}

// spatial::directional_blur with cache-friendly paths for the directions Blur HQ uses: along
// rows, along columns (the generic code transposes twice) and along exact diagonals; other
// directions, and images too small for one chain per thread, take the generic code. The fast
// paths give the generic results for every finite input (same kernel, same values, same order).
inline Image directional_box(const Image& in, double r, double angle_turns, ThreadPool& pool) {
  if (r <= 0.5) return in;
  // The generic code's direction and rounding, so both pick the same lines.
  const double a = spatial::kPi * 2.0 * (angle_turns - std::floor(angle_turns * 2.0) * 0.5);
  const double dx = std::cos(a), dy = std::sin(a);
  const int w = in.width(), h = in.height();
  if (std::abs(dx) >= std::abs(dy)) {
    const int s = static_cast<int>(std::lround(dy / dx * w));
    if (s == 0) {
      Image out = Image::uninitialized(w, h, in.channels());
      spatial::box_rows(in, out, r, pool);
      return out;
    }
    // One closed chain per sheared row, and at least two per thread (the generic code then
    // filters every chain whole, as here).
    if ((s == w || s == -w) && w % h == 0 && h >= 2 * pool.size())
      return in.channels() == 4 ? diagonal_box<4>(in, r, s, pool) : diagonal_box<1>(in, r, s, pool);
  } else if (std::lround(dx / dy * h) == 0) {
    Image out = Image::uninitialized(w, h, in.channels());
    box_columns(in, out, r, pool);
    return out;
  }
  return spatial::directional_blur(in, r, angle_turns, pool);
}

// Blur HQ: four directional box blurs of half-length r chained at 0, 1/8, 1/4 and 7/8 turn;
// with `quality` a second chain at 1/16, 7/16, 3/16 and 5/16 turn runs on the input and the
// two are averaged (library_nodes.md §3). O(1) per pixel in r.
inline Image blur_hq(const Image& in, double r, bool quality, ThreadPool& pool) {
  if (r <= 0.5) return in;
  auto chain = [&](const double(&angles)[4]) {
    Image t = directional_box(in, r, angles[0], pool);
    for (int k = 1; k < 4; ++k) t = directional_box(t, r, angles[k], pool);
    return t;
  };
  static constexpr double kFirst[4] = {0.0, 0.125, 0.25, 0.875};
  static constexpr double kSecond[4] = {0.0625, 0.4375, 0.1875, 0.3125};
  Image a = chain(kFirst);
  if (!quality) return a;
  Image b = chain(kSecond);
  float* pa = a.data();
  const float* pb = b.data();
  for (size_t i = 0, n = a.size(); i < n; ++i) pa[i] = 0.5f * (pa[i] + pb[i]);
  return a;
}

// Wrapping bilinear tap at pixel-space (fx, fy), pixel centres at integers; C channels.
template <int C>
inline void tap_wrap(const Image& img, float fx, float fy, float* out) {
  const int w = img.width(), h = img.height();
  const float flx = std::floor(fx), fly = std::floor(fy);
  const float tx = fx - flx, ty = fy - fly;
  // Clamp wild coordinates before the int conversion.
  int x0 = static_cast<int>(std::clamp(flx, -1e8f, 1e8f));
  int y0 = static_cast<int>(std::clamp(fly, -1e8f, 1e8f));
  x0 = x0 >= 0 && x0 < w ? x0 : wrap_index(x0, w);
  y0 = y0 >= 0 && y0 < h ? y0 : wrap_index(y0, h);
  const int x1 = x0 + 1 == w ? 0 : x0 + 1, y1 = y0 + 1 == h ? 0 : y0 + 1;
  const float* r0 = img.row(y0);
  const float* r1 = img.row(y1);
  for (int k = 0; k < C; ++k) {
    const float a = r0[x0 * C + k] + (r0[x1 * C + k] - r0[x0 * C + k]) * tx;
    const float b = r1[x0 * C + k] + (r1[x1 * C + k] - r1[x0 * C + k]) * tx;
    out[k] = a + (b - a) * ty;
  }
}
inline float tap_wrap1(const Image& img, float fx, float fy) {
  float v;
  tap_wrap<1>(img, fx, fy, &v);
  return v;
}

// 2x2 box reduction (sizes halve, at least 1 px).
inline Image downsample2(const Image& in, ThreadPool& pool) {
  const int w = std::max(1, in.width() / 2), h = std::max(1, in.height() / 2);
  const int c = in.channels();
  Image out = Image::uninitialized(w, h, c);
  const int sx = in.width() > 1 ? 1 : 0, sy = in.height() > 1 ? 1 : 0;
  parallel_rows(pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* a = in.row(std::min(in.height() - 1, 2 * y));
      const float* b = in.row(std::min(in.height() - 1, 2 * y + sy));
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        const int xa = std::min(in.width() - 1, 2 * x), xb = std::min(in.width() - 1, 2 * x + sx);
        for (int k = 0; k < c; ++k)
          o[x * c + k] = 0.25f * (a[xa * c + k] + a[xb * c + k] + b[xa * c + k] + b[xb * c + k]);
      }
    }
  });
  return out;
}

// Squared distance transform of one periodic line (Felzenszwalb & Huttenlocher): d[i] =
// min_j ((i - j)^2 + f[j]) over the wrapped line. Sites are replicated once on each side, which
// covers every wrapped distance (at most n / 2). Scratch vectors are reused by the caller.
inline void edt_line(const float* f, float* d, int n, std::vector<float>& ff, std::vector<int>& v,
                     std::vector<float>& z) {
  const int m = 3 * n;
  ff.resize(m);
  v.resize(m);
  z.resize(m + 1);
  for (int i = 0; i < m; ++i) ff[i] = f[i % n];
  constexpr float kInf = std::numeric_limits<float>::infinity();
  int k = -1;
  for (int q = 0; q < m; ++q) {
    if (!(ff[q] < kInf)) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    float s;
    for (;;) {
      const int p = v[k];
      s = ((ff[q] + static_cast<float>(q) * q) - (ff[p] + static_cast<float>(p) * p)) /
          (2.f * static_cast<float>(q - p));
      if (s <= z[k] && k > 0)
        --k;
      else
        break;
    }
    if (s <= z[k]) {  // k == 0 and the new parabola dominates everywhere
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  if (k < 0) {
    for (int i = 0; i < n; ++i) d[i] = kInf;
    return;
  }
  int j = 0;
  for (int i = 0; i < n; ++i) {
    const float q = static_cast<float>(i + n);
    while (z[j + 1] < q) ++j;
    const float dq = q - static_cast<float>(v[j]);
    d[i] = dq * dq + ff[v[j]];
  }
}

// Exact Euclidean distance, in pixels, from every pixel to the nearest pixel where
// `inside(value)` holds, wrapping around both axes (infinity when there is none), as a gray
// image. The field and its transpose are uninitialized pooled pixel buffers (each fully written
// by its pass): fresh zero-filled vectors cost a page fault per 4 KB and a zeroing pass per call.
template <class Pred>
inline Image distance_field(const Image& img, Pred inside, ThreadPool& pool) {
  const int w = img.width(), h = img.height(), c = img.channels();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  Image g_buf = Image::uninitialized(w, h, 1);
  float* g = g_buf.data();
  // Rows, then columns (through a transposed buffer so both passes read contiguously).
  parallel_rows(pool, h, [&](int y0, int y1) {
    std::vector<float> f(w), ff, z;
    std::vector<int> v;
    for (int y = y0; y < y1; ++y) {
      const float* r = img.row(y);
      for (int x = 0; x < w; ++x) f[x] = inside(r[x * c]) ? 0.f : kInf;
      edt_line(f.data(), g + static_cast<size_t>(y) * w, w, ff, v, z);
    }
  });
  Image t_buf = Image::uninitialized(h, w, 1);
  float* t = t_buf.data();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      t[static_cast<size_t>(x) * h + y] = g[static_cast<size_t>(y) * w + x];
  parallel_rows(pool, w, [&](int x0, int x1) {
    std::vector<float> d(h), ff, z;
    std::vector<int> v;
    for (int x = x0; x < x1; ++x) {
      float* col = t + static_cast<size_t>(x) * h;
      edt_line(col, d.data(), h, ff, v, z);
      std::copy(d.begin(), d.end(), col);
    }
  });
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      g[static_cast<size_t>(y) * w + x] = std::sqrt(t[static_cast<size_t>(x) * h + y]);
  return g_buf;
}

// Gray copy of channel `k` of an image (or the luma of RGB when k < 0).
inline Image gray_of(const Image& in, int k) {
  if (in.channels() == 1) return in;
  Image out = Image::uninitialized(in.width(), in.height(), 1);
  const float* s = in.data();
  float* d = out.data();
  for (size_t i = 0, n = in.pixel_count(); i < n; ++i)
    d[i] = k < 0 ? luma(s + 4 * i) : s[4 * i + k];
  return out;
}

}  // namespace mm::libf
