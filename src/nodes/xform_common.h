#pragma once
// Helpers shared by the library transform, warp and normal nodes (lib_xform*.cpp,
// lib_normal*.cpp): inverse-mapped resampling of an input through a UV -> UV function, mip
// reductions for minifying transforms, per-row pixel loops and tangent-space normal coding.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/image.h"
#include "core/thread_pool.h"
#include "engine/node_context.h"
#include "nodes/spatial_common.h"

namespace mm::xform {

inline constexpr double kTau = 2.0 * std::numbers::pi;

// The input in slot `index` at the node's size and the output's channel count, or transparent
// black when unconnected.
inline const Image& input(const NodeContext& c, int index, Image& storage) {
  return spatial::input_or_zero(c, index, storage, c.output_channels[0]);
}

// Checks that a float parameter is finite (a NaN would silently poison every pixel).
inline float finite_f(const NodeContext& c, const char* name) {
  const float v = c.f(name);
  if (!std::isfinite(v))
    c.fail(std::string("params.") + name, std::string(name) + " must be a finite number");
  return v;
}
inline Float2 finite_f2(const NodeContext& c, const char* name) {
  const Float2 v = c.f2(name);
  if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
    c.fail(std::string("params.") + name, std::string(name) + " must be finite numbers");
  return v;
}
inline Float4 finite_f4(const NodeContext& c, const char* name) {
  const Float4 v = c.f4(name);
  for (float x : v)
    if (!std::isfinite(x))
      c.fail(std::string("params.") + name, std::string(name) + " must be finite numbers");
  return v;
}
// An enum (or small int) parameter that must lie in [lo, hi].
inline int choice(const NodeContext& c, const char* name, int lo, int hi) {
  const int v = c.i(name);
  if (v < lo || v > hi)
    c.fail(std::string("params.") + name, "unknown " + std::string(name) + " " + std::to_string(v) +
                                              " (expected " + std::to_string(lo) + ".." +
                                              std::to_string(hi) + ")");
  return v;
}

// One 2x2 box reduction (an axis of one pixel stays one pixel).
inline Image halve(const Image& src, ThreadPool& pool) {
  const int w = src.width(), h = src.height(), ch = src.channels();
  const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
  const int sx = w / nw, sy = h / nh;
  const float norm = 1.f / static_cast<float>(sx * sy);
  Image out = Image::uninitialized(nw, nh, ch);
  parallel_rows(pool, nh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      for (int x = 0; x < nw; ++x)
        for (int k = 0; k < ch; ++k) {
          float acc = 0.f;
          for (int j = 0; j < sy; ++j)
            for (int i = 0; i < sx; ++i) acc += src.at(x * sx + i, y * sy + j)[k];
          o[x * ch + k] = acc * norm;
        }
    }
  });
  return out;
}

// Mip level `level` of `in` (0 = `in` itself) in `storage`.
inline const Image& mip(const Image& in, int level, Image& storage, ThreadPool& pool) {
  const Image* src = &in;
  for (int l = 0; l < level && (src->width() > 1 || src->height() > 1); ++l) {
    storage = halve(*src, pool);
    src = &storage;
  }
  return *src;
}

// Mip level whose texel matches a minification by `scale` (log2, rounded, never negative).
inline int mip_level_for(double scale) {
  if (!(scale > 1.0)) return 0;
  return std::clamp(static_cast<int>(std::floor(std::log2(scale) + 0.5)), 0, 13);
}

// How a resampling reads outside the unit square.
struct Sampler {
  bool nearest = false;
  spatial::Edge ex = spatial::Edge::Wrap, ey = spatial::Edge::Wrap;
  const float* matte = nullptr;  // channels floats, for Edge::Matte axes

  // Sample of `img` at UV (u, v).
  void operator()(const Image& img, double u, double v, float* out) const {
    // A non-finite coordinate (from NaN or infinite inputs) reads the origin rather than
    // reaching an undefined float-to-int conversion.
    if (!std::isfinite(u)) u = 0.0;
    if (!std::isfinite(v)) v = 0.0;
    const int w = img.width(), h = img.height(), ch = img.channels();
    if (nearest) {
      const double lim = 1e9;
      const int ix =
          spatial::edge_index(static_cast<int>(std::clamp(std::floor(u * w), -lim, lim)), w, ex);
      const int iy =
          spatial::edge_index(static_cast<int>(std::clamp(std::floor(v * h), -lim, lim)), h, ey);
      const float* p = (ix < 0 || iy < 0) ? matte : img.at(ix, iy);
      for (int k = 0; k < ch; ++k) out[k] = p[k];
      return;
    }
    spatial::bilinear_tap(img, u * w - 0.5, v * h - 0.5, ex, ey, matte, out);
  }
};

// Wrap-around sampler on tiled axes, `other` (clamp or matte) on the others.
inline Sampler tiled_sampler(const NodeContext& c, spatial::Edge other,
                             const float* matte = nullptr) {
  Sampler s;
  s.ex = spatial::edge_x(c.tiling, other);
  s.ey = spatial::edge_y(c.tiling, other);
  s.matte = matte;
  return s;
}

// out(p) = src(map(p)) for every pixel centre p in UV. map(u, v, su, sv) returns false where the
// output shows `background` instead (channels floats; may be null when map never fails).
template <class Map>
inline void remap(NodeContext& c, const Image& src, Image& out, const Sampler& s,
                  const float* background, Map&& map) {
  const int w = out.width(), h = out.height(), ch = out.channels();
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      const double v = (y + 0.5) / h;
      for (int x = 0; x < w; ++x) {
        const double u = (x + 0.5) / w;
        double su = u, sv = v;
        float* dst = o + static_cast<size_t>(x) * ch;
        if (map(u, v, su, sv))
          s(src, su, sv, dst);
        else
          for (int k = 0; k < ch; ++k) dst[k] = background[k];
      }
    }
  });
}

// Background of `channels` floats from a colour (gray: its first component).
struct Background {
  float v[4];
  Background(const Float4& col, int channels) {
    for (int k = 0; k < 4; ++k) v[k] = col[k];
    if (channels == 1) v[0] = col[0];
  }
  Background(float gray) { v[0] = v[1] = v[2] = gray, v[3] = 1.f; }
};

// Tangent-space normal coding: n = 2 c - 1; OpenGL maps store green flipped (DirectX default).
struct Vec3 {
  float x, y, z;
};
inline Vec3 decode_normal(const float* p, bool opengl) {
  return {2.f * p[0] - 1.f, (2.f * p[1] - 1.f) * (opengl ? -1.f : 1.f), 2.f * p[2] - 1.f};
}
inline Vec3 normalized(Vec3 n) {
  const float l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  if (!(l > 1e-12f)) return {0.f, 0.f, 1.f};
  return {n.x / l, n.y / l, n.z / l};
}
inline void encode_normal(Vec3 n, bool opengl, float* out) {
  out[0] = 0.5f * n.x + 0.5f;
  out[1] = 0.5f * n.y * (opengl ? -1.f : 1.f) + 0.5f;
  out[2] = 0.5f * n.z + 0.5f;
}

// Calls fn(x, y) for every pixel of the node's size, parallel over rows.
template <class Fn>
inline void for_pixels(NodeContext& c, Fn&& fn) {
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < c.width; ++x) fn(x, y);
  });
}

}  // namespace mm::xform
