// Library filters on heightmaps and normal maps: Height to Normal World Units, Ambient
// Occlusion (HBAO and the deprecated multi-scale one), Curvature, Curvature Sobel, Curvature
// Smooth and Facing Normal. Normals are tangent-space RGB = n / 2 + 0.5; DirectX (green points
// down the image) unless the node's format says OpenGL. Every neighbour wraps.
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/filter_common.h"

namespace mm {
namespace {

using libf::clamp01;
using libf::finite_param;

inline int wl(int x, int n) {
  return x == 0 ? n - 1 : x - 1;
}
inline int wr(int x, int n) {
  return x + 1 == n ? 0 : x + 1;
}

// Writes the normal of slopes (gx, gy) (DirectX: +y down the image) as RGBA.
inline void put_normal(float* o, float gx, float gy) {
  const float inv = 1.f / std::sqrt(gx * gx + gy * gy + 1.f);
  o[0] = 0.5f * gx * inv + 0.5f;
  o[1] = 0.5f * gy * inv + 0.5f;
  o[2] = 0.5f * inv + 0.5f;
  o[3] = 1.f;
}

// Height to Normal World Units: the slope is delta_h x height_depth / (surface_size / N), i.e.
// physically correct for a surface of surface_size cm whose full height range is height_depth
// cm. Standard sampling is the atomic Normal's backward difference; Sobel uses the 3x3 Sobel
// kernels (centred, cross-smoothed).
void height_to_normal_world_units(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, 1);
  const float size = finite_param(c, "surface_size");
  const float depth = finite_param(c, "height_depth");
  if (!(size > 0.f)) c.fail("params.surface_size", "surface_size must be > 0 cm");
  const bool gl = c.i("normal_format") == 1;
  const bool sobel = c.i("sampling") == 1;
  const int w = c.width, h = c.height;
  const float sx = depth / size * static_cast<float>(w);
  const float sy = depth / size * static_cast<float>(h) * (gl ? -1.f : 1.f);
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* r = in.row(y);
      const float* u = in.row(wl(y, h));
      const float* d = in.row(wr(y, h));
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        const int xl = wl(x, w), xr = wr(x, w);
        float gx, gy;
        if (sobel) {
          gx = ((u[xl] + 2.f * r[xl] + d[xl]) - (u[xr] + 2.f * r[xr] + d[xr])) * 0.125f;
          gy = ((u[xl] + 2.f * u[x] + u[xr]) - (d[xl] + 2.f * d[x] + d[xr])) * 0.125f;
        } else {
          gx = r[xl] - r[x];
          gy = u[x] - r[x];
        }
        put_normal(o + 4 * x, sx * gx, sy * gy);
      }
    }
  });
}

// HBAO after diffmat's reconstruction (library_nodes.md §5): a mip stack of the height; for each
// of `samples` directions and each level k the horizon slope (h_k(p + 2^(k+1) px dir) - h(p)) /
// 2^(k+1) is weighted by clamp(radius 2^(L - k - 1) - 1, 0, 1) and the running maximum kept;
// the slope times the depth in pixels gives the occlusion s / sqrt(s^2 + 1), averaged over the
// directions; the output is 1 minus that (flat = white).
void hbao(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, 1);
  const bool world = c.b("use_world_units");
  const int dirs = libf::int_param(c, "samples", 1, 64);
  const float radius = finite_param(c, "radius");
  const int w = c.width, h = c.height;
  const int res = std::min(w, h);
  float depth;
  if (world) {
    const float size = finite_param(c, "surface_size");
    if (!(size > 0.f)) c.fail("params.surface_size", "surface_size must be > 0 cm");
    depth = finite_param(c, "height_depth_cm") / size * static_cast<float>(res);
  } else {
    depth = finite_param(c, "height_depth") * static_cast<float>(res);
  }
  const int levels = static_cast<int>(std::lround(std::log2(static_cast<double>(res))));
  struct Level {
    const Image* img;
    float scale;  // level pixels per base pixel
    float dist;   // tap distance in base pixels
    float weight;
  };
  std::vector<Image> mips;
  mips.reserve(levels);
  std::vector<Level> used;
  const Image* prev = &in;
  for (int k = 0; k < levels; ++k) {
    const float wk = clamp01(radius * std::ldexp(1.f, levels - k - 1) - 1.f);
    if (k > 0) {
      mips.push_back(libf::downsample2(*prev, c.pool));
      prev = &mips.back();
    }
    if (wk > 0.f) used.push_back({prev, std::ldexp(1.f, -k), std::ldexp(2.f, k), wk});
  }
  std::vector<float> dx(dirs), dy(dirs);
  for (int d = 0; d < dirs; ++d) {
    const float a = 2.f * libf::kPi * static_cast<float>(d) / static_cast<float>(dirs);
    dx[d] = std::cos(a);
    dy[d] = std::sin(a);
  }
  Image& out = c.new_output_uninit(0);
  const float inv_dirs = 1.f / static_cast<float>(dirs);
  // Row by row, direction by direction, level by level, so that the per-row work of a tap (its
  // level rows and vertical weight) is hoisted out of the pixel loop and the running maximum and
  // the occlusion sum run over contiguous rows. Every pixel's value is computed by the same
  // float operations in the same order as a per-pixel loop (the division by the tap distance,
  // a power of two, is an exact multiplication by its inverse).
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    std::vector<float> smax(w), occ(w);
    for (int y = y0; y < y1; ++y) {
      const float* r = in.row(y);
      std::fill(occ.begin(), occ.end(), 0.f);
      for (int d = 0; d < dirs; ++d) {
        std::fill(smax.begin(), smax.end(), 0.f);
        for (const Level& l : used) {
          const Image& img = *l.img;
          const int lw = img.width(), lh = img.height();
          // Level pixel centres sit at (i + 0.5) 2^k - 0.5 in base pixels.
          const float fy = (y + 0.5f + l.dist * dy[d]) * l.scale - 0.5f;
          const float fly = std::floor(fy);
          const float ty = fy - fly;
          int ya = static_cast<int>(std::clamp(fly, -1e8f, 1e8f));
          ya = ya >= 0 && ya < lh ? ya : wrap_index(ya, lh);
          const float* r0 = img.row(ya);
          const float* r1 = img.row(ya + 1 == lh ? 0 : ya + 1);
          const float ox = l.dist * dx[d], scale = l.scale;
          const float inv_dist = 1.f / l.dist, weight = l.weight;
          float* m = smax.data();
          for (int x = 0; x < w; ++x) {
            const float fx = (x + 0.5f + ox) * scale - 0.5f;
            const float flx = std::floor(fx);
            const float tx = fx - flx;
            int x0 = static_cast<int>(std::clamp(flx, -1e8f, 1e8f));
            x0 = x0 >= 0 && x0 < lw ? x0 : wrap_index(x0, lw);
            const int x1 = x0 + 1 == lw ? 0 : x0 + 1;
            const float ta = r0[x0] + (r0[x1] - r0[x0]) * tx;
            const float tb = r1[x0] + (r1[x1] - r1[x0]) * tx;
            const float v = ta + (tb - ta) * ty;
            m[x] = std::max(m[x], (v - r[x]) * inv_dist * weight);
          }
        }
        for (int x = 0; x < w; ++x) {
          const float s = smax[x] * depth;
          occ[x] += s / std::sqrt(s * s + 1.f);
        }
      }
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) o[x] = 1.f - occ[x] * inv_dirs;
    }
  });
}

// Deprecated Ambient Occlusion: cavities measured against three blurred copies of the height
// (radii spreading x {1/4, 1/2, 1} of the image), each band scaled by 2^equalizer, summed,
// turned into 1 - occlusion and remapped by Levels (low, mid, high).
void ambient_occlusion_2(NodeContext& c) {
  Image zero;
  const Image& in = libf::input_or_black(c, 0, zero, 1);
  const float spreading = finite_param(c, "spreading");
  const Float3 eq = c.f3("equalizer");
  const Float3 lv = c.f3("levels");
  if (spreading < 0.f) c.fail("params.spreading", "spreading must be >= 0");
  if (!(lv[2] > lv[0])) c.fail("params.levels", "levels high must be above levels low");
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(eq[k])) c.fail("params.equalizer", "equalizer must be finite");
  const int w = c.width, h = c.height;
  const double base = spreading * std::min(w, h);
  static constexpr double kBand[3] = {1.0, 0.5, 0.25};  // low, mid, high frequency radii
  // Gains normalised so a unit-depth pit of the band's size reaches full occlusion.
  static constexpr float kGain[3] = {2.f, 3.f, 4.f};
  Image& out = c.new_output_uninit(0);
  std::vector<float> occ(static_cast<size_t>(w) * h, 0.f);
  for (int b = 0; b < 3; ++b) {
    const double r = base * kBand[b];
    if (r <= 0.5) continue;
    // Two boxes of r / sqrt(2): a smooth, tent-like weighting of the neighbourhood.
    Image bl =
        libf::box_blur(libf::box_blur(in, r / std::sqrt(2.0), c.pool), r / std::sqrt(2.0), c.pool);
    const float g = kGain[b] * std::exp2(eq[b]) / 3.f;
    for (size_t i = 0; i < occ.size(); ++i)
      occ[i] += g * std::max(bl.data()[i] - in.data()[i], 0.f);
  }
  // Levels: in range [low, high], midtone `mid` maps to 0.5 through a gamma.
  const float lo = lv[0], hi = lv[2];
  const float mid = std::clamp((lv[1] - lo) / (hi - lo), 0.01f, 0.99f);
  const float gamma = std::log(0.5f) / std::log(mid);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        const float ao = 1.f - clamp01(occ[i]);
        out.row(y)[x] = std::pow(clamp01((ao - lo) / (hi - lo)), gamma);
      }
  });
}

// Decoded normal slopes: nx (right) and ny (down the image) in [-0.5, 0.5] encoded units. Pooled
// uninitialized pixel buffers, fully written here: fresh zero-filled vectors cost a page fault
// per 4 KB and a serial zeroing pass on every call.
struct NormalXY {
  Image x, y;
};
NormalXY normal_xy(const Image& n, bool gl, ThreadPool& pool) {
  NormalXY r{Image::uninitialized(n.width(), n.height(), 1),
             Image::uninitialized(n.width(), n.height(), 1)};
  const float* p = n.data();
  float* rx = r.x.data();
  float* ry = r.y.data();
  parallel_rows(pool, n.height(), [&](int y0, int y1) {
    for (size_t i = static_cast<size_t>(y0) * n.width(); i < static_cast<size_t>(y1) * n.width();
         ++i) {
      rx[i] = p[4 * i] - 0.5f;
      ry[i] = gl ? 0.5f - p[4 * i + 1] : p[4 * i + 1] - 0.5f;
    }
  });
  return r;
}

// A flat normal map (0.5, 0.5, 1) for an unconnected normal input.
const Image& normal_or_flat(const NodeContext& c, int index, Image& storage) {
  if (c.inputs[index]) return *c.inputs[index];
  storage = Image(c.width, c.height, 4);
  for (size_t i = 0; i < storage.pixel_count(); ++i) {
    float* p = storage.data() + 4 * i;
    p[0] = p[1] = 0.5f;
    p[2] = p[3] = 1.f;
  }
  return storage;
}

// Curvature: divergence of the normal with forward differences, 0.5 + 0.8 x intensity x div
// (diffmat's constants fold to this resolution-independent gain; library_nodes.md §5).
void curvature(NodeContext& c) {
  Image flat;
  const Image& n = normal_or_flat(c, 0, flat);
  const float intensity = finite_param(c, "intensity");
  const NormalXY nxy = normal_xy(n, c.i("normal_format") == 1, c.pool);
  const float* vx = nxy.x.data();
  const float* vy = nxy.y.data();
  const int w = c.width, h = c.height;
  const float g = 0.8f * intensity;
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const size_t row = static_cast<size_t>(y) * w, down = static_cast<size_t>(wr(y, h)) * w;
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        const float div = (vx[row + wr(x, w)] - vx[row + x]) + (vy[down + x] - vy[row + x]);
        o[x] = clamp01(0.5f + g * div);
      }
    }
  });
}

// Curvature Sobel: Sobel X of the red slope plus Sobel Y of the green one (OpenGL flipped
// first), 0.5 + 0.5 x intensity x result.
void curvature_sobel(NodeContext& c) {
  Image flat;
  const Image& n = normal_or_flat(c, 0, flat);
  const float intensity = finite_param(c, "intensity");
  const NormalXY nxy = normal_xy(n, c.i("input_normal_type") == 1, c.pool);
  const float* vx = nxy.x.data();
  const float* vy = nxy.y.data();
  const int w = c.width, h = c.height;
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const size_t r = static_cast<size_t>(y) * w, u = static_cast<size_t>(wl(y, h)) * w,
                   d = static_cast<size_t>(wr(y, h)) * w;
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        const int xl = wl(x, w), xr = wr(x, w);
        const float sx = (vx[u + xr] + 2.f * vx[r + xr] + vx[d + xr]) -
                         (vx[u + xl] + 2.f * vx[r + xl] + vx[d + xl]);
        const float sy = (vy[d + xl] + 2.f * vy[d + x] + vy[d + xr]) -
                         (vy[u + xl] + 2.f * vy[u + x] + vy[u + xr]);
        o[x] = clamp01(0.5f + 0.5f * intensity * (sx + sy));
      }
    }
  });
}

// Curvature Smooth: the normal's divergence (centred differences) at every level of a mip
// pyramid down to 16 px, upsampled and summed: fine creases and broad bulges both show, flat
// stays 50% gray.
void curvature_smooth(NodeContext& c) {
  Image flat;
  const Image& n = normal_or_flat(c, 0, flat);
  const bool gl = c.i("normal_format") == 1;
  const int w = c.width, h = c.height;
  // Level images hold the decoded slopes in two channels of a 4-channel image (R: x, G: y).
  Image lvl = Image::uninitialized(w, h, 4);
  for (size_t i = 0; i < n.pixel_count(); ++i) {
    const float* p = n.data() + 4 * i;
    float* q = lvl.data() + 4 * i;
    q[0] = p[0] - 0.5f;
    q[1] = gl ? 0.5f - p[1] : p[1] - 0.5f;
    q[2] = q[3] = 0.f;
  }
  std::vector<float> sum(static_cast<size_t>(w) * h, 0.f);
  int count = 0;
  for (;;) {
    const int lw = lvl.width(), lh = lvl.height();
    Image div = Image::uninitialized(lw, lh, 1);
    for (int y = 0; y < lh; ++y)
      for (int x = 0; x < lw; ++x) {
        const float dxv = lvl.at(wr(x, lw), y)[0] - lvl.at(wl(x, lw), y)[0];
        const float dyv = lvl.at(x, wr(y, lh))[1] - lvl.at(x, wl(y, lh))[1];
        *div.at(x, y) = 0.5f * (dxv + dyv);
      }
    const float s = static_cast<float>(lw) / static_cast<float>(w);
    parallel_rows(c.pool, h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < w; ++x)
          sum[static_cast<size_t>(y) * w + x] +=
              libf::tap_wrap1(div, (x + 0.5f) * s - 0.5f, (y + 0.5f) * s - 0.5f);
    });
    ++count;
    if (lw <= 16 || lh <= 16) break;
    lvl = libf::downsample2(lvl, c.pool);
  }
  Image& out = c.new_output_uninit(0);
  const float g = 2.f / static_cast<float>(count);
  for (size_t i = 0; i < sum.size(); ++i) out.data()[i] = clamp01(0.5f + g * sum[i]);
}

// Facing Normal: how much each normal faces the viewer, the z of the normalised decoded normal
// (flat = white, a normal lying in the plane = black).
void facing_normal(NodeContext& c) {
  Image flat;
  const Image& n = normal_or_flat(c, 0, flat);
  Image& out = c.new_output_uninit(0);
  const float* p = n.data();
  float* o = out.data();
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (size_t i = static_cast<size_t>(y0) * c.width; i < static_cast<size_t>(y1) * c.width; ++i) {
      const float x = 2.f * p[4 * i] - 1.f, y = 2.f * p[4 * i + 1] - 1.f,
                  z = 2.f * p[4 * i + 2] - 1.f;
      const float len = std::sqrt(x * x + y * y + z * z);
      o[i] = len > 0.f ? clamp01(z / len) : 0.f;
    }
  });
}

}  // namespace

void register_filter_height_nodes(NodeRegistry& r) {
  r.add("height_to_normal_world_units_2", height_to_normal_world_units);
  r.add("hbao", hbao);
  r.add("ambient_occlusion_2", ambient_occlusion_2);
  r.add("curvature", curvature);
  r.add("curvature_sobel", curvature_sobel);
  r.add("curvature_smooth", curvature_smooth);
  r.add("facing_normal", facing_normal);
}

}  // namespace mm
