#pragma once
// Helpers shared by the library generators (lib_*.cpp): counter-based random draws keyed by
// lattice coordinates, the FX-map pattern profiles, a periodic cell scatterer and a parallel
// per-pixel fill. Every generator is a continuous function of UV in [0, 1)² evaluated at pixel
// centres, so the same graph at two sizes gives the same picture at two samplings; every
// lattice has an integer period and wraps its cell indices, so every generator tiles.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/hash.h"
#include "core/image.h"
#include "core/sampling.h"
#include "core/thread_pool.h"
#include "engine/node_context.h"
#include "nodes/pattern_kinds.h"
#include "nodes/pattern_stamp_mip.h"

namespace mm::lib {

inline constexpr float kTau = 2.f * std::numbers::pi_v<float>;

inline float clamp01(float v) {
  return v < 0.f ? 0.f : (v > 1.f ? 1.f : v);
}
inline float fract(float v) {
  return v - std::floor(v);
}
inline int wrap(int i, int n) {
  int r = i % n;
  return r < 0 ? r + n : r;
}
inline float smoothstep01(float t) {
  t = clamp01(t);
  return t * t * (3.f - 2.f * t);
}
// Linear remap of [lo, hi] to [0, 1], clamped (Levels without gamma).
inline float linstep(float lo, float hi, float v) {
  return clamp01((v - lo) / (hi - lo));
}

// Per-node random stream: the node's resolved seed mixed with a salt naming the use, so two
// draws of one node (jitter, value, rotation...) are independent.
inline uint64_t stream(uint32_t seed, uint64_t salt) {
  return hash_u64(0x6c69625f6e6f6465ULL ^ seed, salt);
}
// Uniform [0, 1) draw for lattice cell (i, j) of a stream (i, j already wrapped).
inline float rnd(uint64_t s, int i, int j) {
  const uint64_t key =
      (static_cast<uint64_t>(static_cast<uint32_t>(i)) << 32) | static_cast<uint32_t>(j);
  return hash_float(s, key);
}
inline float rnd(uint64_t s, int i) {
  return hash_float(s, static_cast<uint64_t>(static_cast<uint32_t>(i)));
}
// Pattern size (UV) of the size modes 1-4 that the cell generators share (Tile Generator, Tile
// Sampler): 1 relative to the cell, 2 relative to its shorter side, 3 absolute, 4 in pixels of
// the `res`-pixel output.
inline Float2 cell_pattern_size(int mode, float cw, float ch, Float2 rel, Float2 abs, Float2 px,
                                int res) {
  switch (mode) {
    case 1:
      return {cw * rel[0], ch * rel[1]};
    case 2: {
      const float m = std::min(cw, ch);
      return {m * rel[0], m * rel[1]};
    }
    case 3:
      return abs;
    default:
      return {px[0] / static_cast<float>(res), px[1] / static_cast<float>(res)};
  }
}
// Standard normal draw (Box-Muller on two independent uniforms of the same cell).
inline float rnd_normal(uint64_t s, int i, int j) {
  const float u1 = 1.f - rnd(s, i, j);  // (0, 1]
  const float u2 = rnd(s ^ 0x9e3779b97f4a7c15ULL, i, j);
  return std::sqrt(-2.f * std::log(u1)) * std::cos(kTau * u2);
}

// FX-map quadrant pattern indices (pattern_kinds.h; Shape adds hemisphere at the end).
using namespace pattern_kind;

// Profile of a pattern at (x, y) in pattern space [-1, 1]² (0 outside). `var` is the pattern
// specific parameter in [0, 1]; `aa` is the width of one pixel in pattern space, used to
// antialias the hard-edged profiles (0 = no smoothing).
inline float pattern_profile(int pattern, float x, float y, float var, float aa) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float r2 = x * x + y * y;
  auto edge = [aa](float signed_dist) {  // coverage of an edge at signed_dist (>0 inside)
    if (aa <= 0.f) return signed_dist >= 0.f ? 1.f : 0.f;
    return clamp01(signed_dist / aa + 0.5f);
  };
  switch (pattern) {
    case kSquare:
      return edge(1.f - std::max(ax, ay));
    case kDisc:
      return edge(1.f - std::sqrt(r2));
    case kParaboloid:
      return std::max(1.f - r2, 0.f);
    case kBell: {
      const float t = std::min(r2, 1.f) - 1.f;
      return t * t * t * t;
    }
    case kGaussian:
      return (ax <= 1.f && ay <= 1.f) ? std::exp(-r2 / 0.09f) : 0.f;
    case kThorn: {
      const float t = std::min(std::sqrt(r2), 1.f) - 1.f;
      return t * t * t * t;
    }
    case kPyramid:
      return std::max(1.f - std::max(ax, ay), 0.f);
    case kBrick: {
      // Flat plateau with cubic bevels of width `var` on every side.
      const float w = std::max(var, 1e-4f);
      const float d = 1.f - std::max(ax, ay);
      if (d <= 0.f) return 0.f;
      return var <= 0.f ? edge(d) : smoothstep01(d / w);
    }
    case kGradation:
    case kGradationOffset:
      if (ax > 1.f || ay > 1.f) return 0.f;
      return (x + 1.f) * 0.5f * (1.f - var);
    case kWaves: {
      const float base = std::max(1.f - r2, 0.f);
      const float k = (12.f * var + 3.f) * std::numbers::pi_v<float>;
      return base * (0.5f + 0.5f * std::cos(k * std::sqrt(r2)));
    }
    case kHalfBell: {
      // A bell cut in half along x: full on the right, fading to zero on the left edge.
      if (r2 >= 1.f) return 0.f;
      const float t = r2 - 1.f;
      return t * t * t * t * clamp01((x + 1.f) * 0.5f + var * 0.5f);
    }
    case kRidgedBell: {
      // A bell whose top is folded into a ridge; var sharpens the fold.
      if (r2 >= 1.f) return 0.f;
      const float t = r2 - 1.f;
      const float b = t * t * t * t;
      return 1.f - std::abs(2.f * b - 1.f) * (1.f - 0.5f * var);
    }
    case kCrescent: {
      // A ring (outer disc minus a disc shifted by var) softened by a cubic cover.
      const float r = std::sqrt(r2);
      if (r >= 1.f) return 0.f;
      const float sx = x + 0.5f * (0.2f + var), inner = std::sqrt(sx * sx + y * y);
      const float ring = edge(inner - 0.8f) * edge(1.f - r);
      return ring * smoothstep01(1.f - r * r * r);
    }
    case kCapsule: {
      // A disc stretched along x into a stadium; var sets the length of the straight part.
      const float half = 0.5f * var;
      const float dx = std::max(ax - half, 0.f) / std::max(1.f - half, 1e-3f);
      return edge(1.f - std::sqrt(dx * dx + y * y));
    }
    case kCone:
      return std::max(1.f - std::sqrt(r2), 0.f);
    case kHemisphere:
      return std::sqrt(std::max(1.f - r2, 0.f));
    default:
      return 0.f;
  }
}

// Per-cell draws of a jittered lattice: the stamp centre offset from the cell centre (jitter
// cells along a random direction turned by `disorder` turns) and an amplitude (uniform [0, 1],
// signed [-1, 1] or standard normal). at() is the definition; CellTable caches it per execution
// for lattices up to kMaxTableCells so the per-pixel loop does no trigonometry or hashing.
struct CellJitter {
  enum Amp { kUnsigned, kSigned, kNormal };
  uint64_t s_val = 0, s_dir = 0;
  float jitter = 0.25f, disorder = 0.f;
  Amp amp = kSigned;

  void at(int i, int j, float& ox, float& oy, float& a) const {
    const float ang = kTau * (rnd(s_dir, i, j) + disorder);
    ox = jitter * std::cos(ang);
    oy = jitter * std::sin(ang);
    if (amp == kNormal) {
      a = rnd_normal(s_val, i, j);
    } else {
      const float r = rnd(s_val, i, j);
      a = amp == kSigned ? 2.f * r - 1.f : r;
    }
  }
};

class CellTable {
 public:
  static constexpr int64_t kMaxTableCells = 1 << 20;

  void build(const CellJitter& cj, int n, ThreadPool& pool) {
    cj_ = cj;
    n_ = n;
    tab_.clear();
    if (static_cast<int64_t>(n) * n > kMaxTableCells) return;  // computed on the fly
    tab_.resize(static_cast<size_t>(n) * n * 3);
    parallel_rows(pool, n, [&](int j0, int j1) {
      for (int j = j0; j < j1; ++j)
        for (int i = 0; i < n; ++i) {
          float* t = &tab_[(static_cast<size_t>(j) * n + i) * 3];
          cj_.at(i, j, t[0], t[1], t[2]);
        }
    });
  }
  void get(int i, int j, float& ox, float& oy, float& a) const {
    if (tab_.empty()) return cj_.at(i, j, ox, oy, a);
    const float* t = &tab_[(static_cast<size_t>(j) * n_ + i) * 3];
    ox = t[0];
    oy = t[1];
    a = t[2];
  }

 private:
  CellJitter cj_;
  int n_ = 0;
  std::vector<float> tab_;
};

// Calls fn(ix, iy, lx, ly) for every cell of a periodic nx × ny lattice whose stamp can reach
// UV (u, v): (ix, iy) are wrapped cell indices (for random draws) and (lx, ly) the position of
// (u, v) relative to that cell's corner, in cell units, unwrapped (so stamps across the border
// are seen from both sides). `reach` is how far, in cells, a stamp extends from its cell.
template <class Fn>
inline void for_cells(float u, float v, int nx, int ny, float reach, Fn&& fn) {
  const float cx = u * static_cast<float>(nx), cy = v * static_cast<float>(ny);
  const int x0 = static_cast<int>(std::floor(cx - reach)),
            x1 = static_cast<int>(std::floor(cx + reach));
  const int y0 = static_cast<int>(std::floor(cy - reach)),
            y1 = static_cast<int>(std::floor(cy + reach));
  for (int j = y0; j <= y1; ++j)
    for (int i = x0; i <= x1; ++i)
      fn(wrap(i, nx), wrap(j, ny), cx - static_cast<float>(i), cy - static_cast<float>(j));
}

// Fills a gray output by evaluating fn(u, v) at every pixel centre, parallel over rows.
template <class Fn>
inline void fill_gray(NodeContext& c, Image& out, Fn&& fn) {
  const int w = out.width(), h = out.height();
  const float iw = 1.f / static_cast<float>(w), ih = 1.f / static_cast<float>(h);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* row = out.row(y);
      const float v = (static_cast<float>(y) + 0.5f) * ih;
      for (int x = 0; x < w; ++x) row[x] = fn((static_cast<float>(x) + 0.5f) * iw, v);
    }
  });
}

// Writes a gray result into output 0, duplicating it into RGB (alpha 1) if the engine asked
// for a color output.
template <class Fn>
inline void generate(NodeContext& c, Fn&& fn) {
  Image& out = c.new_output_uninit(0);
  if (out.channels() == 1) {
    fill_gray(c, out, fn);
    return;
  }
  Image gray = Image::uninitialized(out.width(), out.height(), 1);
  fill_gray(c, gray, fn);
  const float* s = gray.data();
  float* d = out.data();
  for (size_t i = 0, n = gray.pixel_count(); i < n; ++i) {
    d[4 * i] = d[4 * i + 1] = d[4 * i + 2] = s[i];
    d[4 * i + 3] = 1.f;
  }
}

// Samples a pattern input at stamp coordinates (qx, qy) in [-1, 1]² (the stamp's square maps onto
// the whole input), nearest, bilinear, or trilinear at level `lod` of its pyramid `mip` (the
// mipmapped filtering; the pyramid of img), into out[4]: RGBA, or a gray input's value as RGB
// with alpha 1.
inline void sample_stamp(const Image& img, bool nearest, float qx, float qy, float* out,
                         const MipPyramid* mip = nullptr, float lod = 0.f) {
  const float su = 0.5f * (qx + 1.f), sv = 0.5f * (qy + 1.f);
  out[0] = 0.f;  // the samplers write img.channels() values, which the compiler cannot bound
  if (nearest)
    std::copy_n(sample_nearest(img, su, sv), img.channels(), out);
  else if (mip)
    sample_mip(*mip, lod, su, sv, out);
  else
    sample_bilinear(img, su, sv, out);
  if (img.channels() == 1) {
    out[1] = out[2] = out[0];
    out[3] = 1.f;
  }
}

// Writes output 0 from fn(u, v, rgba) evaluated at every pixel centre, parallel over rows; a
// gray output takes the luminance of the RGB (Rec. 601 weights).
template <class Fn>
inline void generate_rgba(NodeContext& c, Fn&& fn) {
  Image& out = c.new_output_uninit(0);
  const int w = out.width(), h = out.height(), nch = out.channels();
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* row = out.row(y);
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(h);
      for (int x = 0; x < w; ++x) {
        float res[4];
        fn((static_cast<float>(x) + 0.5f) / static_cast<float>(w), v, res);
        if (nch == 1)
          row[x] = 0.299f * res[0] + 0.587f * res[1] + 0.114f * res[2];
        else
          std::copy_n(res, 4, row + 4 * x);
      }
    }
  });
}

// Checks an integer grid parameter: below `lo` is a user error naming the field.
inline int grid_param(const NodeContext& c, const char* name, int lo, int hi) {
  const int v = c.i(name);
  if (v < lo || v > hi)
    c.fail(std::string("params.") + name, std::string(name) + " must be between " +
                                              std::to_string(lo) + " and " + std::to_string(hi) +
                                              ", got " + std::to_string(v));
  return v;
}

// Width of one pixel in UV (the larger axis), for antialiasing and for dropping octaves that
// are finer than a pixel.
inline float pixel_uv(const NodeContext& c) {
  return 1.f / static_cast<float>(std::min(c.width, c.height));
}

}  // namespace mm::lib
