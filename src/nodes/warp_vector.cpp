// Library warps and tiling helpers: Vector Warp, Vector Morph, Multi Directional Warp, Mosaic,
// Noise Upscale 1 and 2, Make It Tile Photo and Make It Tile Patch. All displacements are in
// UV (resolution independent) and wrap on tiled axes.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/hash.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/xform_common.h"

namespace mm {
namespace {

using spatial::Edge;
using xform::kTau;

// ---------------------------------------------------------------------------------------------
// Vector Warp: the vector map's RG decoded as v = 2 RG - 1 (OpenGL maps flip G) moves the sample
// point by v |v| intensity in UV.

void vector_warp(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const Image* vec = c.inputs[1];
  const bool gl = xform::choice(c, "vector_format", 0, 1) == 1;
  const double intensity = xform::finite_f(c, "intensity");
  if (!vec || intensity == 0.0) {
    spatial::pass_through(c, 0, in);
    return;
  }
  const int vc = vec->channels();
  Image& out = c.new_output_uninit(0);
  const xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  const int w = c.width;
  xform::remap(c, in, out, s, nullptr, [&](double u, double v, double& su, double& sv) {
    const int x = std::min(static_cast<int>(u * w), w - 1),
              y = std::min(static_cast<int>(v * c.height), c.height - 1);
    const float* p = vec->at(x, y);
    const double vx = 2.0 * p[0] - 1.0;
    const double vy = (2.0 * p[vc > 1 ? 1 : 0] - 1.0) * (gl ? -1.0 : 1.0);
    const double len = std::hypot(vx, vy);
    su = u + vx * len * intensity;
    sv = v + vy * len * intensity;
    return true;
  });
}

// ---------------------------------------------------------------------------------------------
// Vector Morph: the sample point is advected through the vector field in 16 steps of
// (RG - 0.5) amount / 16, re-reading the field at every step, so the image flows along it.

void vector_morph(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const Image* field = c.inputs[1];
  const double amount = xform::finite_f(c, "amount");
  if (!field || amount == 0.0) {
    spatial::pass_through(c, 0, in);
    return;
  }
  constexpr int kSteps = 16;
  const int fc = field->channels();
  Image& out = c.new_output_uninit(0);
  const xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  const double step = amount / kSteps;
  xform::remap(c, in, out, s, nullptr, [&](double u, double v, double& su, double& sv) {
    float px[4];
    for (int i = 0; i < kSteps; ++i) {
      s(*field, su, sv, px);
      su += (px[0] - 0.5) * step;
      sv += (px[fc > 1 ? 1 : 0] - 0.5) * step;
    }
    (void)u;
    (void)v;
    return true;
  });
}

// ---------------------------------------------------------------------------------------------
// Multi Directional Warp: Directional Warp (out(p) = in(p + m(p) d), |d| = intensity / 256 UV)
// along opposite directions so the image stays centred. Axis sets: 1 = the angle, 2 = plus its
// perpendicular, 4 = plus the diagonals; the input is warped both ways along every axis and the
// copies are averaged, or combined by max / min (then, with 4 directions, only the diagonal
// pair); chain warps through all eight directions in turn.

Image dir_warp(NodeContext& c, const Image& in, const Image& mask, double dx, double dy) {
  Image out = Image::uninitialized(in.width(), in.height(), in.channels());
  const xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  const int w = in.width(), h = in.height(), ch = in.channels();
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* m = mask.row(y);
      float* o = out.row(y);
      const double v = (y + 0.5) / h;
      for (int x = 0; x < w; ++x)
        s(in, (x + 0.5) / w + m[x] * dx, v + m[x] * dy, o + static_cast<size_t>(x) * ch);
    }
  });
  return out;
}

void multi_directional_warp(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const int mode = c.i("mode");
  if (mode != 0 && mode != 5 && mode != 6 && mode != 10)
    c.fail("params.mode",
           "unknown mode " + std::to_string(mode) + " (0 average, 5 max, 6 min, 10 chain)");
  const int dirs = c.i("directions");
  if (dirs != 1 && dirs != 2 && dirs != 4)
    c.fail("params.directions", "directions must be 1, 2 or 4");
  const double intensity = xform::finite_f(c, "intensity");
  const double angle = xform::finite_f(c, "warp_angle");
  const Image* mask = c.inputs[1];
  if (!mask || intensity == 0.0) {  // an unconnected intensity map reads as 0: no shift
    spatial::pass_through(c, 0, in);
    return;
  }
  const double len = intensity / 256.0;
  auto warp_along = [&](const Image& src, double a) {
    return dir_warp(c, src, *mask, len * std::cos(kTau * a), len * std::sin(kTau * a));
  };
  Image result;
  if (mode == 10) {
    result = in;
    for (int q = 0; q < 8; ++q) result = warp_along(result, angle + q / 8.0);
  } else {
    std::vector<double> axes = {angle};
    if (dirs >= 2) axes.push_back(angle + 0.25);
    if (dirs == 4) {
      if (mode != 0) axes.clear();
      axes.push_back(angle + 0.125);
      axes.push_back(angle + 0.375);
    }
    // Both senses of every axis, each warped from the input, then combined.
    size_t count = 0;
    for (double a : axes)
      for (double sense : {0.0, 0.5}) {
        Image r = warp_along(in, a + sense);
        if (count++ == 0) {
          result = std::move(r);
          continue;
        }
        float* d = result.data();
        const float* e = r.data();
        for (size_t q = 0, n = result.size(); q < n; ++q)
          d[q] =
              mode == 0 ? d[q] + e[q] : (mode == 5 ? std::max(d[q], e[q]) : std::min(d[q], e[q]));
      }
    if (mode == 0) {
      const float inv = 1.f / static_cast<float>(count);
      for (size_t q = 0, n = result.size(); q < n; ++q) result.data()[q] *= inv;
    }
  }
  c.set_output(0, std::make_shared<Image>(std::move(result)));
}

// ---------------------------------------------------------------------------------------------
// Mosaic: a multi-pass Warp. The sample point climbs the Effect map's gradient in `Samples`
// steps (the gradient re-read at each step), so every slope flows to its crest and the image
// breaks into flat facets; Intensity is the total travel (0.2 UV per unit of slope at 1).

void mosaic(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const int samples = c.i("Samples");
  if (samples < 0 || samples > 64) c.fail("params.Samples", "Samples must be between 0 and 64");
  const double intensity = xform::finite_f(c, "Intensity");
  const Image* effect = c.inputs[1];
  if (!effect || samples == 0 || intensity == 0.0) {
    spatial::pass_through(c, 0, in);
    return;
  }
  const int w = c.width, h = c.height;
  const bool wx = c.tiling & 1, wy = c.tiling & 2;
  // Central-difference gradient (in UV units) of the effect map, as a two-channel pair.
  Image grad = Image::uninitialized(w, h, 4);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* up = effect->row(wy ? wrap_index(y - 1, h) : std::max(y - 1, 0));
      const float* dn = effect->row(wy ? wrap_index(y + 1, h) : std::min(y + 1, h - 1));
      const float* row = effect->row(y);
      float* g = grad.row(y);
      for (int x = 0; x < w; ++x) {
        const int xl = wx ? wrap_index(x - 1, w) : std::max(x - 1, 0);
        const int xr = wx ? wrap_index(x + 1, w) : std::min(x + 1, w - 1);
        g[4 * x] = 0.5f * (row[xr] - row[xl]) * w;
        g[4 * x + 1] = 0.5f * (dn[x] - up[x]) * h;
        g[4 * x + 2] = g[4 * x + 3] = 0.f;
      }
    }
  });
  const double step = 0.2 * intensity / samples;
  Image& out = c.new_output_uninit(0);
  const xform::Sampler s = xform::tiled_sampler(c, Edge::Clamp);
  xform::remap(c, in, out, s, nullptr, [&](double, double, double& su, double& sv) {
    float g[4];
    for (int i = 0; i < samples; ++i) {
      s(grad, su, sv, g);
      su += g[0] * step;
      sv += g[1] * step;
    }
    return true;
  });
}

// ---------------------------------------------------------------------------------------------
// Noise Upscale: two copies of the input at twice the frequency (tiled 2 x 2, so the output has
// twice the detail per UV), the first slid by Offset1 for the top and bottom parts, the second
// by Offset2 plus half a tile for the left and right parts, joined by a soft X-shaped mask.
// Upscale 1 cuts between them (copy blend: the input's contrast); Upscale 2 joins them through
// max and min (lower contrast).

float x_mask(double u, double v) {
  // 1 in the top and bottom triangles of the X, 0 in the left and right ones, soft along the
  // diagonals; periodic in u and v.
  const double d = std::abs(v - 0.5) - std::abs(u - 0.5);
  return lib::smoothstep01(static_cast<float>(d / 0.1 + 0.5));
}

template <bool kMaxMin>
void noise_upscale(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const double o1x = xform::finite_f(c, "Offset1X"), o1y = xform::finite_f(c, "Offset1Y");
  const double o2x = xform::finite_f(c, "Offset2X") + 0.5,
               o2y = xform::finite_f(c, "Offset2Y") + 0.5;
  const int w = c.width, h = c.height, ch = c.output_channels[0];
  Image& out = c.new_output_uninit(0);
  xform::Sampler s;  // the doubled copies always wrap (they are tiles of the input)
  Image mip_storage;
  const Image& src = xform::mip(in, 1, mip_storage, c.pool);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    float a[4], b[4];
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      const double v = (y + 0.5) / h;
      for (int x = 0; x < w; ++x) {
        const double u = (x + 0.5) / w;
        s(src, 2.0 * u + o1x, 2.0 * v + o1y, a);
        s(src, 2.0 * u + o2x, 2.0 * v + o2y, b);
        const float m = x_mask(u, v);
        float* d = o + static_cast<size_t>(x) * ch;
        for (int k = 0; k < ch; ++k) {
          const float lo = kMaxMin ? std::min(a[k], b[k]) : b[k];
          const float hi = kMaxMin ? std::max(a[k], b[k]) : a[k];
          d[k] = lo + (hi - lo) * m;
        }
      }
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Make It Tile Photo: fixes the seams of a photo. A copy rolled by half the image (its seams in
// the middle, its middle on the borders) is blended over the borders through a band mask of
// Mask_Size_H around the left/right border, then the result the same way vertically. Precision
// hardens the band's edge; Warping bends it by the image's luminance.

float band_mask(double dist, double size, double precision) {
  // dist: distance from the border (0 at the border, 0.5 in the middle).
  const double soft = std::max(1e-3, size * (1.0 - std::clamp(precision, 0.0, 1.0)));
  return lib::smoothstep01(static_cast<float>((size - dist) / soft + 0.5));
}

void make_it_tile_photo(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const double warp_h = xform::finite_f(c, "Mask_Warping_H"),
               warp_v = xform::finite_f(c, "Mask_Warping_V");
  const double size_h = xform::finite_f(c, "Mask_Size_H"),
               size_v = xform::finite_f(c, "Mask_Size_V");
  const double prec_h = xform::finite_f(c, "Mask_Precision_H"),
               prec_v = xform::finite_f(c, "Mask_Precision_V");
  const int w = c.width, h = c.height, ch = in.channels();
  auto lum = [&](const Image& img, int x, int y) {
    const float* p = img.at(x, y);
    return ch == 1 ? p[0] : (p[0] + p[1] + p[2]) / 3.f;
  };
  auto pass = [&](const Image& src, bool horizontal) {
    Image out = Image::uninitialized(w, h, ch);
    const double size = horizontal ? size_h : size_v, prec = horizontal ? prec_h : prec_v;
    const double warp = horizontal ? warp_h : warp_v;
    parallel_rows(c.pool, h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        float* o = out.row(y);
        for (int x = 0; x < w; ++x) {
          const int rx = horizontal ? (x + w / 2) % w : x, ry = horizontal ? y : (y + h / 2) % h;
          const float* a = src.at(x, y);
          const float* b = src.at(rx, ry);
          const double t = horizontal ? (x + 0.5) / w : (y + 0.5) / h;
          // Warp by the luminance of both layers (symmetric, so the mask is periodic).
          const double l = 0.5 * (lum(src, x, y) + lum(src, rx, ry)) - 0.5;
          const double dist = std::abs(t - 0.5);  // 0.5 at the border
          const float m = band_mask(0.5 - dist + 0.25 * warp * l, size, prec);
          for (int k = 0; k < ch; ++k) o[x * ch + k] = a[k] + (b[k] - a[k]) * m;
        }
      }
    });
    return out;
  };
  if (size_h <= 0.0 && size_v <= 0.0) {
    spatial::pass_through(c, 0, in);
    return;
  }
  Image hpass = size_h > 0.0 ? pass(in, true) : in;
  Image result = size_v > 0.0 ? pass(hpass, false) : std::move(hpass);
  c.set_output(0, std::make_shared<Image>(std::move(result)));
}

// ---------------------------------------------------------------------------------------------
// Make It Tile Patch: stamps copies of the input's centre (Pattern_size % of a cell wide) on two
// interleaved grids of 2^Octave cells per side, each copy cut out by a round mask (Mask_Size of
// the copy, soft by 1 - Mask_Precision, its edge bent by the copy's luminance times
// Mask_Warping), randomly offset (Disorder), scaled (Size_Variation), turned (Rotation and
// Rotation_Variation, degrees) and darkened (Color/Luminosity_Variation), over the background.
// Copies are composited in a per-copy random order, so the result tiles.

struct Stamp {
  float priority;  // compositing order
  float ox, oy;    // centre offset from the cell centre, cells
  float scale, ca, sa, dim;
};

void make_it_tile_patch(NodeContext& c) {
  Image zero;
  const Image& in = xform::input(c, 0, zero);
  const int octave = c.i("Octave");
  if (octave < 0 || octave > 6) c.fail("params.Octave", "Octave must be between 0 and 6");
  const double mask_size = xform::finite_f(c, "Mask_Size"),
               precision = xform::finite_f(c, "Mask_Precision");
  const double mask_warp = xform::finite_f(c, "Mask_Warping");
  const double pw = xform::finite_f(c, "Pattern_size_width") / 100.0,
               ph = xform::finite_f(c, "Pattern_size_height") / 100.0;
  if (pw <= 0.0 || ph <= 0.0) c.fail("params.Pattern_size_width", "pattern sizes must be positive");
  const double disorder = xform::finite_f(c, "Disorder"),
               size_var = xform::finite_f(c, "Size_Variation");
  const double rot = xform::finite_f(c, "Rotation") / 360.0,
               rot_var = xform::finite_f(c, "Rotation_Variation") / 360.0;
  const int ch = c.output_channels[0];
  const bool color = ch == 4;
  float bg[4];
  if (color) {
    const Float4 b = xform::finite_f4(c, "Background_color");
    for (int k = 0; k < 4; ++k) bg[k] = b[k];
  } else {
    bg[0] = xform::finite_f(c, "Background_color");
  }
  const double var = xform::finite_f(c, color ? "Color_Variation" : "Luminosity_Variation");
  const int n = 1 << octave;
  const uint64_t s_pri = lib::stream(c.seed, 0x7072), s_off = lib::stream(c.seed, 0x6f66),
                 s_ang = lib::stream(c.seed, 0x616e), s_size = lib::stream(c.seed, 0x737a),
                 s_rot = lib::stream(c.seed, 0x726f), s_dim = lib::stream(c.seed, 0x646d);
  // Per-copy draws of both grids (grid g at cell (i, j): index (g n + j) n + i).
  std::vector<Stamp> stamps(static_cast<size_t>(2) * n * n);
  for (int g = 0; g < 2; ++g)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int jj = g * n + j;
        Stamp& st = stamps[static_cast<size_t>(jj) * n + i];
        st.priority = lib::rnd(s_pri, i, jj);
        const double a = kTau * lib::rnd(s_ang, i, jj), r = 0.5 * disorder * lib::rnd(s_off, i, jj);
        st.ox = static_cast<float>(r * std::cos(a));
        st.oy = static_cast<float>(r * std::sin(a));
        st.scale = static_cast<float>(std::max(0.05, 1.0 - size_var * lib::rnd(s_size, i, jj)));
        const double turn = rot + rot_var * (2.0 * lib::rnd(s_rot, i, jj) - 1.0);
        st.ca = static_cast<float>(std::cos(kTau * turn));
        st.sa = static_cast<float>(std::sin(kTau * turn));
        st.dim = static_cast<float>(1.0 - std::clamp(var, 0.0, 1.0) * lib::rnd(s_dim, i, jj));
      }
  const double soft = std::max(1e-3, 1.0 - std::clamp(precision, 0.0, 1.0));
  const double reach = 0.5 * std::max(pw, ph) * std::sqrt(2.0) + 0.5 * disorder + 1.0;
  const xform::Sampler s;  // the patch is read from the input, wrapping
  const int w = c.width, h = c.height;
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    struct Hit {
      float priority, mask;
      float px[4];
    };
    std::vector<Hit> hits;
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      const double v = (y + 0.5) / h;
      for (int x = 0; x < w; ++x) {
        const double u = (x + 0.5) / w;
        hits.clear();
        for (int g = 0; g < 2; ++g) {
          const double shift = 0.5 * g;  // the second grid sits on the first one's corners
          lib::for_cells(
              static_cast<float>(u - shift / n), static_cast<float>(v - shift / n), n, n,
              static_cast<float>(reach), [&](int i, int j, float lx, float ly) {
                const Stamp& st = stamps[static_cast<size_t>(g * n + j) * n + i];
                // Position in the copy's frame, in copy widths (-0.5..0.5 inside).
                const double dx = lx - 0.5 - st.ox, dy = ly - 0.5 - st.oy;
                const double rx = (st.ca * dx + st.sa * dy) / (pw * st.scale);
                const double ry = (-st.sa * dx + st.ca * dy) / (ph * st.scale);
                if (std::abs(rx) > 0.5 || std::abs(ry) > 0.5) return;
                Hit hit;
                hit.priority = st.priority;
                s(in, 0.5 + rx * 0.5, 0.5 + ry * 0.5, hit.px);  // the input's centre half
                const float l = ch == 1 ? hit.px[0] : (hit.px[0] + hit.px[1] + hit.px[2]) / 3.f;
                const double r = 2.0 * std::hypot(rx, ry) / std::max(mask_size, 1e-3);
                const double edge = 1.0 - r + mask_warp * (l - 0.5);
                hit.mask = lib::smoothstep01(static_cast<float>(edge / soft + 0.5));
                if (hit.mask <= 0.f) return;
                for (int k = 0; k < std::min(ch, 3); ++k) hit.px[k] *= st.dim;
                hits.push_back(hit);
              });
        }
        std::sort(hits.begin(), hits.end(),
                  [](const Hit& a, const Hit& b) { return a.priority < b.priority; });
        float* d = o + static_cast<size_t>(x) * ch;
        for (int k = 0; k < ch; ++k) d[k] = bg[k];
        for (const Hit& hit : hits)
          for (int k = 0; k < ch; ++k) d[k] += (hit.px[k] - d[k]) * hit.mask;
      }
    }
  });
}

}  // namespace

void register_warp_vector_nodes(NodeRegistry& r) {
  r.add("vector_warp", vector_warp);
  r.add("vector_warp_grayscale", vector_warp);
  r.add("vector_morph", vector_morph);
  r.add("vector_morph_grayscale", vector_morph);
  r.add("multi_directional_warp_color", multi_directional_warp);
  r.add("multi_directional_warp_grayscale", multi_directional_warp);
  r.add("mosaic", mosaic);
  r.add("mosaic_grayscale", mosaic);
  r.add("make_it_tile_photo", make_it_tile_photo);
  r.add("make_it_tile_photo_grayscale", make_it_tile_photo);
  r.add("make_it_tile_patch", make_it_tile_patch);
  r.add("make_it_tile_patch_grayscale", make_it_tile_patch);
  r.add("noise_upscale_1", noise_upscale<false>);
  r.add("noise_upscale_2", noise_upscale<true>);
}

}  // namespace mm
