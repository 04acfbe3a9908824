// Composite library noises, built from the blocks of noise_composite_blocks.h: perlin_noise_zoom,
// perlin_noise_1/2, bnw_spots_2/3, cells_2/3/4,
// creased, clouds_3, white_noise_fast, fractal_sum_1..4, crystal_2, gaussian_spots_1/2,
// plasma, vertical_noise, directional_noise_4, directionnal_noise, blue_noise_fast, fluid,
// liquid. Our own constructions from the blocks of noise_composite_blocks.h; the catalog notes say
// what each follows and what is guessed.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/noise_composite_blocks.h"

namespace mm {
namespace {

using lib::clamp01;
using lib::kTau;
using lib::linstep;
namespace n2 = lib::n2;

int max_cells(const NodeContext& c) {
  return std::min(c.width, c.height);
}
// Finite float parameter, else a user error naming it.
float finite_param(const NodeContext& c, const char* name) {
  const float v = c.f(name);
  if (!std::isfinite(v))
    c.fail(std::string("params.") + name, std::string(name) + " must be a finite number");
  return v;
}

// Runs the implementation registered under `name` (an entry with the same parameters).
void delegate(NodeContext& c, const char* name) {
  NodeFn fn = find_node_impl(name);
  MM_INTERNAL_ASSERT(fn != nullptr);
  fn(c);
}

// Perlin Noise Zoom: (2·Distance + 1)² soft gaussian-like bells (radius 1.8 cells) with random
// amplitudes, pushed up to 1.5 cells from their cell centre in a direction turned by Disorder,
// summed and expanded around 0.5.
void perlin_noise_zoom(NodeContext& c) {
  const int distance = lib::grid_param(c, "Distance", 0, 256);
  const float disorder = finite_param(c, "Disorder");
  n2::SpotStyle st;
  st.pattern = lib::kBell;
  st.size = 1.8f;
  st.jitter = 1.5f;
  st.amp = n2::SpotStyle::kUniform;
  n2::Scatter sc;
  sc.build(lib::stream(c.seed, 201), 2 * distance + 1, st, disorder, 0.f);
  // Mean of the sum: density 1 × amplitude 1/2 × bell mass pi R² / 5.
  constexpr float kMean = 0.5f * 3.14159265f * 1.8f * 1.8f / 5.f;
  lib::generate(c,
                [&](float u, float v) { return clamp01(0.5f + 0.55f * (sc.sum(u, v) - kMean)); });
}

// Legacy packages of Perlin Noise: the same node under its old graph identifiers.
void perlin_noise_1(NodeContext& c) {
  delegate(c, "perlin_noise");
}
void directionnal_noise(NodeContext& c) {
  delegate(c, "directional_noise");
}

// BnW Spots 2: a gradient fractal (5 octaves from 4·scale, roughness 0.45) cut by a soft
// threshold at 0 into rounded black and white spots.
void bnw_spots_2(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  n2::Fbm f;
  f.basis = n2::Basis::Gradient;
  f.build(lib::stream(c.seed, 202), 4 * scale, 4 * scale, 5, 0.45f, c.f("disorder"), max_cells(c));
  const float k = 0.08f * f.spread();
  lib::generate(c, [&](float u, float v) { return linstep(-k, k, f.eval(u, v)); });
}

// BnW Spots 3: three bands of signed paraboloid stamps (low: lattices 4·s, 8·s; mid: 16·s,
// 32·s; high: 64·s, 128·s) on 0.5; mid is add-subbed on low at 0.5, levelled to
// [0.136, 0.861], then high is add-subbed at 0.35.
void bnw_spots_3(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  const float disorder = c.f("disorder");
  n2::SpotStyle st;
  st.pattern = lib::kParaboloid;
  st.size = 1.25f;
  st.jitter = 0.3f;
  st.amp = n2::SpotStyle::kSigned;
  constexpr int kLevels = 6;
  n2::Scatter sc[kLevels];
  int count = 0;
  for (int d = 0; d < kLevels; ++d) {
    const int64_t n = static_cast<int64_t>(scale) << (d + 2);
    if (n > max_cells(c)) break;
    sc[count++].build(lib::stream(c.seed, 210 + d), static_cast<int>(n), st, disorder, 0.f);
  }
  auto band = [&](int b, float u, float v) {
    float s = 0.f;
    for (int d = 2 * b; d < 2 * b + 2 && d < count; ++d) s += sc[d].sum(u, v);
    return clamp01(0.5f + 0.45f * 0.5f * s);
  };
  auto add_sub = [](float dst, float src, float op) {
    return clamp01(dst + (2.f * src - 1.f) * op);
  };
  lib::generate(c, [&](float u, float v) {
    float x = add_sub(band(0, u, v), band(1, u, v), 0.5f);
    x = linstep(0.136f, 0.861f, x);
    return add_sub(x, band(2, u, v), 0.35f);
  });
}

// Cells 2: a binary cell mask; walls of `edge_width` cells (distance to the bisector of the two
// nearest points, about (F2 - F1) / 2) are black, cells white, antialiased over one pixel.
void cells_2(NodeContext& c) {
  n2::Worley w;
  w.build(lib::stream(c.seed, 220), lib::grid_param(c, "scale", 1, 256), 1.f, c.f("disorder"));
  const float half = 0.5f * std::max(c.f("edge_width"), 0.f);
  const bool invert = c.b("invert");
  const float aa = static_cast<float>(w.n()) * lib::pixel_uv(c);
  lib::generate(c, [&](float u, float v) {
    const n2::Worley::Hit h = w.eval(u, v);
    const float x = clamp01((0.5f * (h.f2 - h.f1) - half) / aa + 0.5f);
    return invert ? 1.f - x : x;
  });
}

// Cells 3: thin dark walls whose softness differs per cell: (F2 - F1) ramps to white over a
// per-cell width drawn in [0.05, 0.6] cells, narrowed by Hardness.
void cells_3(NodeContext& c) {
  n2::Worley w;
  w.build(lib::stream(c.seed, 221), lib::grid_param(c, "scale", 1, 256), 1.f, c.f("disorder"));
  const float hardness = clamp01(c.f("hardness"));
  const bool invert = c.b("invert");
  const float aa = static_cast<float>(w.n()) * lib::pixel_uv(c);
  lib::generate(c, [&](float u, float v) {
    const n2::Worley::Hit h = w.eval(u, v);
    const float soft = std::max((0.05f + 0.55f * h.id) * (1.f - 0.95f * hardness), aa);
    const float x = std::sqrt(clamp01((h.f2 - h.f1) / soft));
    return invert ? 1.f - x : x;
  });
}

// Cells 4: flat cells, each filled with its own uniform random gray (Voronoi of one point per
// cell).
void cells_4(NodeContext& c) {
  n2::Worley w;
  w.build(lib::stream(c.seed, 222), lib::grid_param(c, "scale", 1, 1024), 1.f, c.f("disorder"));
  lib::generate(c, [&](float u, float v) { return w.eval(u, v).id; });
}

// Creased: ridged gradient fractal (1 - |g| per octave, 6 octaves from 2·scale) under a soft
// domain warp, squared: sharp bright creases between smooth dark slopes.
void creased(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  const float disorder = c.f("disorder");
  n2::Fbm f;
  f.basis = n2::Basis::Gradient;
  f.fold = n2::Fold::Ridge;
  f.build(lib::stream(c.seed, 230), 2 * scale, 2 * scale, 6, 0.55f, disorder, max_cells(c));
  n2::Warp w;
  w.build(lib::stream(c.seed, 231), 2 * scale, 3, 0.5f, disorder, max_cells(c), 0.35f / scale);
  lib::generate(c, [&](float u, float v) {
    w.apply(u, v);
    const float r = f.eval(u, v);
    return clamp01(r * r * 1.25f);
  });
}

// Clouds 3: soft billowed clouds: a gradient fractal of |g| octaves (8 from 2·scale,
// roughness 0.55), inverted so the billows are bright, expanded around 0.5.
void clouds_3(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  n2::Fbm f;
  f.basis = n2::Basis::Gradient;
  f.fold = n2::Fold::Abs;
  f.build(lib::stream(c.seed, 240), 2 * scale, 2 * scale, 8, 0.55f, c.f("disorder"), max_cells(c));
  const float k = 0.9f / f.spread();
  lib::generate(c, [&](float u, float v) { return clamp01(0.5f - k * (f.eval(u, v) - 0.3f)); });
}

// Per-pixel uniform values of one stream (white_noise_fast).
void white_noise_fast(NodeContext& c) {
  const uint64_t s = lib::stream(c.seed, 250);
  Image& out = c.new_output_uninit(0);
  const int w = out.width(), ch = out.channels();
  parallel_rows(c.pool, out.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* row = out.row(y);
      for (int x = 0; x < w; ++x) {
        const float r = lib::rnd(s, x, y);
        if (ch == 1) {
          row[x] = r;
        } else {
          row[4 * x] = row[4 * x + 1] = row[4 * x + 2] = r;
          row[4 * x + 3] = 1.f;
        }
      }
    }
  });
}

// Blue noise: white noise minus its 3 × 3 wrapped mean (a high-pass, so neighbours
// anticorrelate and there are no clumps), then ranked so the values are uniform in [0, 1).
void blue_noise_fast(NodeContext& c) {
  const uint64_t s = lib::stream(c.seed, 251);
  const int w = c.width, h = c.height;
  const size_t n = static_cast<size_t>(w) * h;
  // White and high-passed noise in pooled uninitialized buffers (fully written below): fresh
  // zero-filled vectors cost a page fault per 4 KB and a serial zeroing pass on every call.
  Image white_buf = Image::uninitialized(w, h, 1), high_buf = Image::uninitialized(w, h, 1);
  float* white = white_buf.data();
  float* high = high_buf.data();
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) white[static_cast<size_t>(y) * w + x] = lib::rnd(s, x, y);
  });
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        float m = 0.f;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            m += white[static_cast<size_t>(lib::wrap(y + dy, h)) * w + lib::wrap(x + dx, w)];
        high[static_cast<size_t>(y) * w + x] = white[static_cast<size_t>(y) * w + x] - m / 9.f;
      }
  });
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  // Ties broken by index, so the ranking (and the output) does not depend on the sort.
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return high[a] < high[b] || (high[a] == high[b] && a < b);
  });
  // Ranks in a pooled buffer too (every pixel gets one).
  Image ranked_buf = Image::uninitialized(w, h, 1);
  float* ranked = ranked_buf.data();
  const float inv = 1.f / static_cast<float>(n);
  for (size_t r = 0; r < n; ++r) ranked[order[r]] = (static_cast<float>(r) + 0.5f) * inv;
  Image& out = c.new_output_uninit(0);
  const int ch = out.channels();
  for (size_t i = 0; i < n; ++i) {
    if (ch == 1) {
      out.data()[i] = ranked[i];
    } else {
      float* d = out.data() + 4 * i;
      d[0] = d[1] = d[2] = ranked[i];
      d[3] = 1.f;
    }
  }
}

// Fractal Sum 1..4: presets of a value-noise fractal (base lattice, octave count, roughness),
// expanded to the same contrast; only Disorder is exposed.
void fractal_sum(NodeContext& c, int base, int octaves, float roughness, uint64_t salt) {
  n2::Fbm f;
  f.build(lib::stream(c.seed, salt), base, base, octaves, roughness, c.f("disorder"), max_cells(c));
  const float k = 1.1f / f.spread();
  lib::generate(c, [&](float u, float v) { return clamp01(0.5f + k * (f.eval(u, v) - 0.5f)); });
}
void fractal_sum_1(NodeContext& c) {
  fractal_sum(c, 2, 10, 0.5f, 261);
}
void fractal_sum_2(NodeContext& c) {
  fractal_sum(c, 2, 9, 0.7f, 262);
}
void fractal_sum_3(NodeContext& c) {
  fractal_sum(c, 3, 4, 0.4f, 263);
}
void fractal_sum_4(NodeContext& c) {
  fractal_sum(c, 8, 6, 0.6f, 264);
}

// Crystal 2: half-bell stamps stretched 1:4 and turned ±0.07 turn around horizontal, with
// signed amplitudes on 0.5, at lattices 8·s, 16·s, 32·s weighted by roughness 0.18.
void crystal_2(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 64);
  const float disorder = c.f("disorder");
  n2::SpotStyle st;
  st.pattern = lib::kHalfBell;
  st.size = 0.6f;
  st.aspect = 4.f;
  st.angle_random = 0.07f;
  st.jitter = 0.3f;
  st.amp = n2::SpotStyle::kSigned;
  n2::Scatter sc[3];
  float w[3];
  int count = 0;
  for (int d = 0; d < 3; ++d) {
    const int64_t n = static_cast<int64_t>(scale) << (d + 3);
    if (n > max_cells(c)) break;
    sc[count].build(lib::stream(c.seed, 270 + d), static_cast<int>(n), st, disorder,
                    lib::pixel_uv(c));
    w[count++] = std::pow(0.18f, static_cast<float>(d));
  }
  lib::generate(c, [&](float u, float v) {
    float s = 0.f;
    for (int k = 0; k < count; ++k) s += w[k] * sc[k].sum(u, v);
    return clamp01(0.5f + 0.5f * s);
  });
}

// Gaussian Spots 1: few, separate soft gaussian spots of random size and brightness on black
// (half of the cells of a 4·scale lattice hold one; overlaps keep the brightest).
void gaussian_spots_1(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  n2::SpotStyle st;
  st.pattern = lib::kGaussian;
  st.size = 1.1f;
  st.size_random = 0.5f;
  st.jitter = 0.5f;
  st.density = 0.5f;
  st.amp = n2::SpotStyle::kUniform;
  n2::Scatter sc;
  sc.build(lib::stream(c.seed, 280), 4 * scale, st, c.f("disorder"), 0.f);
  lib::generate(c, [&](float u, float v) { return clamp01(sc.max(u, v)); });
}

// Gaussian Spots 2: dense gaussian spots of normally distributed signed amplitude on 0.5.
void gaussian_spots_2(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  n2::SpotStyle st;
  st.pattern = lib::kGaussian;
  st.size = 0.9f;
  st.jitter = 0.4f;
  st.amp = n2::SpotStyle::kNormal;
  n2::Scatter sc;
  sc.build(lib::stream(c.seed, 281), 8 * scale, st, c.f("disorder"), 0.f);
  lib::generate(c, [&](float u, float v) { return clamp01(0.5f + 0.3f * sc.sum(u, v)); });
}

// Plasma: turbulence of a gradient fractal (|g|, 6 octaves from the scale, roughness 0.5):
// bright plasma with long dark valleys where the noise crosses zero.
void plasma(NodeContext& c) {
  const int scale = lib::grid_param(c, "Distance", 1, 256);
  n2::Fbm f;
  f.basis = n2::Basis::Gradient;
  f.fold = n2::Fold::Abs;
  f.build(lib::stream(c.seed, 290), scale, scale, 6, 0.5f, c.f("disorder"), max_cells(c));
  const float k = 1.6f / (f.spread() + 0.6f);
  lib::generate(c, [&](float u, float v) { return clamp01(std::sqrt(clamp01(k * f.eval(u, v)))); });
}

// Vertical noise: a value fractal on lattices 16 times finer across than along, so it forms
// vertical streaks (6 octaves, roughness 0.5).
void vertical_noise(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  n2::Fbm f;
  f.build(lib::stream(c.seed, 300), 16 * scale, scale, 6, 0.5f, c.f("disorder"), max_cells(c));
  const float k = 0.9f / f.spread();
  lib::generate(c, [&](float u, float v) { return clamp01(0.5f + k * (f.eval(u, v) - 0.5f)); });
}

// Directional Noise 4: fine scratch-like streaks: three octaves of thin bells stretched 12:1
// along Angle (± Angle random per streak), signed amplitudes on 0.5.
void directional_noise_4(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  const float disorder = c.f("disorder");
  n2::SpotStyle st;
  st.pattern = lib::kBell;
  st.size = 0.3f;
  st.aspect = 12.f;
  st.angle = finite_param(c, "angle");
  st.angle_random = finite_param(c, "angle_random");
  st.jitter = 0.4f;
  st.amp = n2::SpotStyle::kSigned;
  n2::Scatter sc[3];
  int count = 0;
  for (int d = 0; d < 3; ++d) {
    const int64_t n = static_cast<int64_t>(scale) << d;
    if (n > max_cells(c)) break;
    sc[count++].build(lib::stream(c.seed, 310 + d), static_cast<int>(n), st, disorder,
                      lib::pixel_uv(c));
  }
  lib::generate(c, [&](float u, float v) {
    float s = 0.f, w = 1.f;
    for (int k = 0; k < count; ++k, w *= 0.6f) s += w * sc[k].sum(u, v);
    return clamp01(0.5f + 0.45f * s);
  });
}

// Fluid: a value fractal warped twice by itself (q = f(p), r = f(p + a·q), out = f(p + a·r)):
// swirling, folded flow lines.
void fluid(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  const float disorder = c.f("disorder");
  n2::Fbm f[5];
  for (int k = 0; k < 5; ++k)
    f[k].build(lib::stream(c.seed, 320 + k), 2 * scale, 2 * scale, 5, 0.5f, disorder, max_cells(c));
  const float a = 0.6f / scale;
  const float k = 0.9f / f[4].spread();
  lib::generate(c, [&](float u, float v) {
    const float qx = f[0].eval(u, v) - 0.5f, qy = f[1].eval(u, v) - 0.5f;
    const float rx = f[2].eval(u + a * qx, v + a * qy) - 0.5f;
    const float ry = f[3].eval(u + a * qx, v + a * qy) - 0.5f;
    return clamp01(0.5f + k * (f[4].eval(u + a * rx, v + a * ry) - 0.5f));
  });
}

// Liquid: smooth concentric bands (a cosine of a warped value fractal, 3 bands over its
// range): rippling liquid-like contours.
void liquid(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  const float disorder = c.f("disorder");
  n2::Fbm f;
  f.build(lib::stream(c.seed, 330), 2 * scale, 2 * scale, 4, 0.45f, disorder, max_cells(c));
  n2::Warp w;
  w.build(lib::stream(c.seed, 331), 2 * scale, 3, 0.5f, disorder, max_cells(c), 0.4f / scale);
  const float k = 3.f / f.spread();
  lib::generate(c, [&](float u, float v) {
    w.apply(u, v);
    return 0.5f + 0.5f * std::cos(kTau * k * (f.eval(u, v) - 0.5f));
  });
}

}  // namespace

void register_noise_composite_nodes(NodeRegistry& r) {
  r.add("perlin_noise_zoom", perlin_noise_zoom);
  r.add("perlin_noise_1", perlin_noise_1);
  r.add("perlin_noise_2", perlin_noise_1);
  r.add("directionnal_noise", directionnal_noise);
  r.add("bnw_spots_2", bnw_spots_2);
  r.add("bnw_spots_3", bnw_spots_3);
  r.add("cells_2", cells_2);
  r.add("cells_3", cells_3);
  r.add("cells_4", cells_4);
  r.add("creased", creased);
  r.add("clouds_3", clouds_3);
  r.add("white_noise_fast", white_noise_fast);
  r.add("blue_noise_fast", blue_noise_fast);
  r.add("fractal_sum_1", fractal_sum_1);
  r.add("fractal_sum_2", fractal_sum_2);
  r.add("fractal_sum_3", fractal_sum_3);
  r.add("fractal_sum_4", fractal_sum_4);
  r.add("crystal_2", crystal_2);
  r.add("gaussian_spots_1", gaussian_spots_1);
  r.add("gaussian_spots_2", gaussian_spots_2);
  r.add("plasma", plasma);
  r.add("vertical_noise", vertical_noise);
  r.add("directional_noise_4", directional_noise_4);
  r.add("fluid", fluid);
  r.add("liquid", liquid);
}

}  // namespace mm
