// Library noise generators: perlin_noise, clouds_1, clouds_2, fractal_sum_base, bnw_spots_1,
// gaussian_noise, white_noise. Our own constructions in the spirit of Substance's FX-map noises
// (stamped patterns on integer lattices, one lattice per octave); see the catalog notes.
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

using lib::kTau;

// One octave: an n × n lattice where every cell stamps `pattern` with half-size `radius` (in
// cells) and a random amplitude; the stamp centre is pushed `jitter` cells away from the cell
// centre along a random direction turned by `disorder` turns (so disorder loops with period 1).
struct Octave {
  int n = 1;
  float radius = 1.f;
  float jitter = 0.25f;
  int pattern = lib::kPyramid;
  bool signed_values = true;  // amplitudes in [-1, 1] (else [0, 1])
  float disorder = 0.f;
  lib::CellTable cells;

  void prepare(uint64_t s_val, uint64_t s_dir, ThreadPool& pool) {
    lib::CellJitter cj;
    cj.s_val = s_val;
    cj.s_dir = s_dir;
    cj.jitter = jitter;
    cj.disorder = disorder;
    cj.amp = signed_values ? lib::CellJitter::kSigned : lib::CellJitter::kUnsigned;
    cells.build(cj, n, pool);
  }

  float eval(float u, float v) const {
    float sum = 0.f;
    const float inv_r = 1.f / radius;
    lib::for_cells(u, v, n, n, radius + jitter, [&](int i, int j, float lx, float ly) {
      float ox, oy, amp;
      cells.get(i, j, ox, oy, amp);
      const float px = (lx - 0.5f - ox) * inv_r;
      const float py = (ly - 0.5f - oy) * inv_r;
      if (std::abs(px) >= 1.f || std::abs(py) >= 1.f) return;
      sum += amp * lib::pattern_profile(pattern, px, py, 0.f, 0.f);
    });
    return sum;
  }

  // eval() at the pixel centres of one row (u = (x + 0.5) / w, v), added cell by cell into
  // acc[0..w) (zeroed by the caller); cx is scratch of w floats. Each pixel receives the cells
  // eval() visits in eval()'s order (cell rows, then columns) and the cells skipped here add
  // nothing in eval() either, so the sums are bit-identical; a cell out of reach of the row
  // is dropped once instead of once per pixel.
  void eval_row(float v, int w, float* acc, float* cx) const {
    const float nn = static_cast<float>(n);
    const float iw = 1.f / static_cast<float>(w);
    for (int x = 0; x < w; ++x) cx[x] = ((static_cast<float>(x) + 0.5f) * iw) * nn;
    const float reach = radius + jitter;
    const float cy = v * nn;
    const int j0 = static_cast<int>(std::floor(cy - reach));
    const int j1 = static_cast<int>(std::floor(cy + reach));
    const int i0 = static_cast<int>(std::floor(cx[0] - reach));
    const int i1 = static_cast<int>(std::floor(cx[w - 1] + reach));
    const float inv_r = 1.f / radius;
    const float px_per_cell = static_cast<float>(w) / nn;
    for (int j = j0; j <= j1; ++j) {
      const float ly = cy - static_cast<float>(j);
      const int wj = lib::wrap(j, n);
      for (int i = i0; i <= i1; ++i) {
        float ox, oy, amp;
        cells.get(lib::wrap(i, n), wj, ox, oy, amp);
        const float py = (ly - 0.5f - oy) * inv_r;
        if (std::abs(py) >= 1.f) continue;
        // Pixels whose centre is within the stamp's half-size along x, one pixel of margin.
        const float c = static_cast<float>(i) + 0.5f + ox;
        const int xa = std::max(0, static_cast<int>(std::floor((c - radius) * px_per_cell)) - 2);
        const int xb = std::min(w - 1, static_cast<int>(std::ceil((c + radius) * px_per_cell)) + 1);
        for (int x = xa; x <= xb; ++x) {
          const float lx = cx[x] - static_cast<float>(i);
          const float px = (lx - 0.5f - ox) * inv_r;
          if (std::abs(px) >= 1.f) continue;
          acc[x] += amp * lib::pattern_profile(pattern, px, py, 0.f, 0.f);
        }
      }
    }
  }
};

// A stack of octaves at lattice sizes base·2^d for d in [d0, d1], weighted by roughness^(d-d0)
// normalised to sum 1. Octaves finer than a pixel are skipped (their mean is what the pixel
// would average to), which keeps the picture stable across resolutions.
struct Fractal {
  Octave proto;
  int base = 1, d0 = 0, d1 = 0;
  float roughness = 0.5f;
  uint32_t seed = 0;
  uint64_t salt = 0;        // per node type, so two noises with one seed do not share octaves
  int max_cells = 1 << 30;  // lattice sizes above this are finer than a pixel

  // Built once per execution by prepare(), read per pixel.
  static constexpr int kMaxOctaves = 16;
  Octave oct[kMaxOctaves];
  float weight[kMaxOctaves] = {};
  int count = 0;

  void prepare(ThreadPool& pool) {
    float wsum = 0.f;
    for (int d = d0; d <= d1; ++d) wsum += std::pow(roughness, static_cast<float>(d - d0));
    count = 0;
    for (int d = d0; d <= d1 && count < kMaxOctaves; ++d) {
      const int64_t n = static_cast<int64_t>(base) << d;
      if (n > max_cells) break;
      Octave& o = oct[count];
      o.n = static_cast<int>(n);
      o.radius = proto.radius;
      o.jitter = proto.jitter;
      o.pattern = proto.pattern;
      o.signed_values = proto.signed_values;
      o.disorder = proto.disorder;
      o.prepare(lib::stream(seed, (salt << 8) + 0x100 + 2 * d),
                lib::stream(seed, (salt << 8) + 0x101 + 2 * d), pool);
      weight[count++] = std::pow(roughness, static_cast<float>(d - d0)) / wsum;
    }
  }
  float eval(float u, float v) const {
    float sum = 0.f;
    for (int k = 0; k < count; ++k) sum += weight[k] * oct[k].eval(u, v);
    return sum;
  }
  // eval() over one row of w pixels into sum[0..w) (bit-identical); acc, cx: scratch of w.
  void eval_row(float v, int w, float* sum, float* acc, float* cx) const {
    std::fill(sum, sum + w, 0.f);
    for (int k = 0; k < count; ++k) {
      std::fill(acc, acc + w, 0.f);
      oct[k].eval_row(v, w, acc, cx);
      for (int x = 0; x < w; ++x) sum[x] += weight[k] * acc[x];
    }
  }
};

// lib::generate(c, [&](u, v) { return fn(f.eval(u, v)); }) computed row by row (identical
// values, a fraction of the cost: see Octave::eval_row).
template <class Fn>
void generate_fractal(NodeContext& c, const Fractal& f, Fn&& fn) {
  Image& out = c.new_output_uninit(0);
  const int w = out.width(), h = out.height(), ch = out.channels();
  const float ih = 1.f / static_cast<float>(h);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    std::vector<float> buf(3 * static_cast<size_t>(w));
    float* sum = buf.data();
    for (int y = y0; y < y1; ++y) {
      f.eval_row((static_cast<float>(y) + 0.5f) * ih, w, sum, sum + w, sum + 2 * w);
      float* row = out.row(y);
      for (int x = 0; x < w; ++x) {
        const float g = fn(sum[x]);
        if (ch == 1) {
          row[x] = g;
        } else {
          row[4 * x] = row[4 * x + 1] = row[4 * x + 2] = g;
          row[4 * x + 3] = 1.f;
        }
      }
    }
  });
}

int max_cells(const NodeContext& c) {
  return std::min(c.width, c.height);
}

constexpr float kRadius = 1.41f, kShift = 0.125f, kOpacity = 0.44f;  // perlin dipoles

// Perlin noise: each cell stamps a dipole, two bells displaced ±0.125 cell along a random
// direction (rotated by disorder) with opposite signs, i.e. a random directional derivative of
// a smooth bump: a gradient noise. The sum is centred on 0.5 and expanded by Levels 0.25..0.75.
void perlin_noise(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 0, 1024);
  const float disorder = c.f("disorder");
  if (scale == 0) {
    lib::generate(c, [](float, float) { return 0.5f; });
    return;
  }
  lib::CellJitter cj;
  cj.s_dir = lib::stream(c.seed, 1);
  cj.s_val = lib::stream(c.seed, 2);
  cj.jitter = kShift;  // the dipole half-offset along the random direction
  cj.disorder = disorder;
  lib::CellTable cells;
  cells.build(cj, scale, c.pool);
  lib::generate(c, [&](float u, float v) {
    float sum = 0.f;
    lib::for_cells(u, v, scale, scale, kRadius + kShift, [&](int i, int j, float lx, float ly) {
      float ox, oy, unused;
      cells.get(i, j, ox, oy, unused);
      const float dx = lx - 0.5f, dy = ly - 0.5f;
      auto bell = [](float x, float y) {
        const float t = std::min((x * x + y * y) * (1.f / (kRadius * kRadius)), 1.f) - 1.f;
        return t * t * t * t;
      };
      sum += bell(dx - ox, dy - oy) - bell(dx + ox, dy + oy);
    });
    return lib::linstep(0.25f, 0.75f, 0.5f * (kOpacity * sum + 1.f));
  });
}

// Clouds 1: soft clouds, bell stamps two cells wide per octave (smooth value noise), octaves
// 1..7 above the scale, roughness 0.55.
void clouds_1(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  Fractal f;
  f.proto.pattern = lib::kBell;
  f.proto.radius = 2.f;
  f.proto.jitter = 0.25f;
  f.proto.disorder = c.f("disorder");
  f.base = scale;
  f.d0 = 1;
  f.d1 = 7;
  f.roughness = 0.55f;
  f.seed = c.seed;
  f.salt = 1;
  f.max_cells = max_cells(c);
  f.prepare(c.pool);
  generate_fractal(c, f, [](float s) { return lib::clamp01(0.5f + 1.1f * s); });
}

// Clouds 2: rougher clouds, pyramid stamps (bilinear-like value noise with creases) at octaves
// 3..8 above the scale, roughness 0.66, then a contrast expansion.
void clouds_2(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  Fractal f;
  f.proto.pattern = lib::kPyramid;
  f.proto.radius = 1.f;
  f.proto.jitter = 0.25f;
  f.proto.disorder = c.f("disorder");
  f.base = scale;
  f.d0 = 2;
  f.d1 = 8;
  f.roughness = 0.66f;
  f.seed = c.seed;
  f.salt = 2;
  f.max_cells = max_cells(c);
  f.prepare(c.pool);
  generate_fractal(c, f, [](float s) { return lib::clamp01(0.5f + 1.6f * s); });
}

// Fractal Sum Base: positive bell stamps added from black for octaves min_level..max_level,
// weighted by roughness; global_opacity scales the sum (values above 1 burn to white) and
// contrast narrows the Levels window around 0.5.
void fractal_sum_base(NodeContext& c) {
  const float roughness = c.f("roughness");
  const int lo = lib::grid_param(c, "min_level", 0, 12);
  const int hi = lib::grid_param(c, "max_level", 0, 12);
  if (hi < lo)
    c.fail("params.max_level", "max_level (" + std::to_string(hi) +
                                   ") must not be below min_level (" + std::to_string(lo) + ")");
  if (!(roughness >= 0.f) || !std::isfinite(roughness))
    c.fail("params.roughness", "roughness must be a finite number >= 0");
  const float contrast = lib::clamp01(c.f("contrast"));
  const float opacity = c.f("global_opacity");
  Fractal f;
  f.proto.pattern = lib::kBell;
  f.proto.radius = 1.5f;
  f.proto.jitter = 0.25f;
  f.proto.signed_values = false;
  f.proto.disorder = c.f("disorder");
  f.base = 1;
  f.d0 = lo;
  f.d1 = hi;
  f.roughness = roughness;
  f.seed = c.seed;
  f.salt = 3;
  f.max_cells = max_cells(c);
  f.prepare(c.pool);
  const float win = 0.5f * contrast * 0.98f;
  // A lattice of bells of radius R sums to pi R^2 / 5 on average: divide it out so that
  // opacity 1 gives a mean near 0.5 (the mean amplitude).
  constexpr float kBellMass = 3.14159265f * 1.5f * 1.5f / 5.f;
  generate_fractal(c, f, [&](float s) {
    // Deviations from the mean amplitude are tripled so the octave sum keeps its contrast.
    const float x = lib::clamp01(opacity * (0.5f + 3.f * (s / kBellMass - 0.5f)));
    return lib::linstep(win, 1.f - win, x);
  });
}

// BnW Spots 1: paraboloid stamps with signed values at octaves 2..7 above the scale, then a
// steep Levels around 0.5 that splits the result into black and white spots.
void bnw_spots_1(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  const float roughness = c.f("roughness");
  if (!(roughness >= 0.f) || !std::isfinite(roughness))
    c.fail("params.roughness", "roughness must be a finite number >= 0");
  Fractal f;
  f.proto.pattern = lib::kParaboloid;
  f.proto.radius = 1.25f;
  f.proto.jitter = 0.3f;
  f.proto.disorder = c.f("disorder");
  f.base = scale;
  f.d0 = 2;
  f.d1 = 7;
  f.roughness = roughness;
  f.seed = c.seed;
  f.salt = 4;
  f.max_cells = max_cells(c);
  f.prepare(c.pool);
  generate_fractal(c, f, [](float s) { return lib::linstep(0.38f, 0.62f, 0.5f + 0.9f * s); });
}

// Gaussian noise: one lattice of wide bell stamps whose amplitudes are normally distributed.
void gaussian_noise(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 1024);
  const float disorder = c.f("disorder");
  constexpr float kGaussRadius = 1.6f, kJitter = 0.25f;
  lib::CellJitter cj;
  cj.s_val = lib::stream(c.seed, 11);
  cj.s_dir = lib::stream(c.seed, 12);
  cj.jitter = kJitter;
  cj.disorder = disorder;
  cj.amp = lib::CellJitter::kNormal;
  lib::CellTable cells;
  cells.build(cj, scale, c.pool);
  lib::generate(c, [&](float u, float v) {
    float sum = 0.f;
    lib::for_cells(u, v, scale, scale, kGaussRadius + kJitter,
                   [&](int i, int j, float lx, float ly) {
                     float ox, oy, amp;
                     cells.get(i, j, ox, oy, amp);
                     const float px = (lx - 0.5f - ox) / kGaussRadius;
                     const float py = (ly - 0.5f - oy) / kGaussRadius;
                     const float t = std::min(px * px + py * py, 1.f) - 1.f;
                     sum += amp * t * t * t * t;
                   });
    return lib::clamp01(0.5f + 0.22f * sum);
  });
}

// White noise: an independent uniform value per pixel (by nature it depends on the resolution).
void white_noise(NodeContext& c) {
  const uint64_t s = lib::stream(c.seed, 21);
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

}  // namespace

void register_noise_base_nodes(NodeRegistry& r) {
  r.add("perlin_noise", perlin_noise);
  r.add("clouds_1", clouds_1);
  r.add("clouds_2", clouds_2);
  r.add("fractal_sum_base", fractal_sum_base);
  r.add("bnw_spots_1", bnw_spots_1);
  r.add("gaussian_noise", gaussian_noise);
  r.add("white_noise", white_noise);
}

}  // namespace mm
