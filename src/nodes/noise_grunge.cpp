// Library dirt and grunge generators: dirt_1..6, dirt_gradient, grunge_map_001..015. Each is
// its own composite of the blocks of noise_composite_blocks.h (fractals, Worley cells, scattered
// stamps, warps) chosen for a distinct look (grain, speckles, stains, clumps, streaks,
// scratches, cracks, fibres, pits, flakes, veins, splatter). Substance's graphs for them are
// not public; the catalog notes say so.
#include <algorithm>
#include <cmath>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/noise_composite_blocks.h"

namespace mm {
namespace {

using lib::clamp01;
using lib::kTau;
using lib::linstep;
using lib::smoothstep01;
namespace n2 = lib::n2;

// Everything a composite needs to build its blocks: seeded streams (one per block via `salt`),
// the disorder, the finest lattice worth evaluating and the pixel size for antialiasing.
struct Kit {
  uint32_t seed;
  uint64_t base_salt;
  float disorder;
  int max_cells;
  float px;

  uint64_t s(int k) const { return lib::stream(seed, (base_salt << 6) + k); }
  n2::Fbm value(int k, int base, int octaves, float roughness) const {
    n2::Fbm f;
    f.build(s(k), base, base, octaves, roughness, disorder, max_cells);
    return f;
  }
  n2::Fbm value_xy(int k, int bx, int by, int octaves, float roughness) const {
    n2::Fbm f;
    f.build(s(k), bx, by, octaves, roughness, disorder, max_cells);
    return f;
  }
  n2::Fbm gradient(int k, int base, int octaves, float roughness, n2::Fold fold) const {
    n2::Fbm f;
    f.basis = n2::Basis::Gradient;
    f.fold = fold;
    f.build(s(k), base, base, octaves, roughness, disorder, max_cells);
    return f;
  }
  n2::Worley worley(int k, int n) const {
    n2::Worley w;
    w.build(s(k), n, 1.f, disorder);
    return w;
  }
  n2::Scatter scatter(int k, int n, const n2::SpotStyle& st) const {
    n2::Scatter sc;
    sc.build(s(k), n, st, disorder, px);
    return sc;
  }
  n2::Warp warp(int k, int base, int octaves, float amount) const {
    n2::Warp w;
    w.build(s(k), base, octaves, 0.5f, disorder, max_cells, amount);
    return w;
  }
};

Kit kit(const NodeContext& c, uint64_t salt, float disorder) {
  return Kit{c.seed, salt, disorder, std::min(c.width, c.height), lib::pixel_uv(c)};
}
// Value fractal expanded to the contrast of one octave: [0, 1] around 0.5.
float norm_value(const n2::Fbm& f, float u, float v, float gain = 0.9f) {
  return clamp01(0.5f + gain / f.spread() * (f.eval(u, v) - 0.5f));
}

// ---- Dirt (Scale and Disorder) ----------------------------------------------------------

Kit dirt_kit(const NodeContext& c, uint64_t salt, int& scale) {
  scale = lib::grid_param(c, "scale", 1, 64);
  return kit(c, salt, c.f("disorder"));
}

// Dirt 1: fine grain gathered in soft patches: a grain fractal (lattice 32·s) masked by a
// thresholded low-frequency gradient fractal.
void dirt_1(NodeContext& c) {
  int s;
  const Kit k = dirt_kit(c, 401, s);
  const n2::Fbm patches = k.gradient(0, 2 * s, 5, 0.5f, n2::Fold::None);
  const n2::Fbm grain = k.value(1, 32 * s, 3, 0.6f);
  lib::generate(c, [&](float u, float v) {
    const float m = linstep(-0.15f, 0.35f, patches.eval(u, v) / patches.spread());
    return clamp01(m * (0.25f + 0.75f * norm_value(grain, u, v, 1.2f)));
  });
}

// Dirt 2: dark-field speckles: small discs of random size and brightness (lattice 20·s, 60%
// of cells) where a cloud mask lets them through.
void dirt_2(NodeContext& c) {
  int s;
  const Kit k = dirt_kit(c, 402, s);
  n2::SpotStyle st;
  st.pattern = lib::kDisc;
  st.size = 0.5f;
  st.size_random = 0.5f;
  st.density = 0.7f;
  st.amp = n2::SpotStyle::kUniform;
  const n2::Scatter specks = k.scatter(0, 20 * s, st);
  const n2::Fbm mask = k.value(1, 3 * s, 4, 0.5f);
  lib::generate(c, [&](float u, float v) {
    return clamp01(specks.max(u, v) * linstep(0.1f, 0.5f, norm_value(mask, u, v)));
  });
}

// Dirt 3: stains: blotches brighter on their rims than inside (paraboloid stamps mapped to a
// rim profile), with warped outlines, over faint grain.
void dirt_3(NodeContext& c) {
  int s;
  const Kit k = dirt_kit(c, 403, s);
  n2::SpotStyle st;
  st.pattern = lib::kParaboloid;
  st.size = 0.9f;
  st.size_random = 0.6f;
  st.density = 0.55f;
  st.amp = n2::SpotStyle::kUniform;
  const n2::Scatter stains = k.scatter(0, 4 * s, st);
  const n2::Warp w = k.warp(1, 8 * s, 3, 0.06f / s);
  const n2::Fbm grain = k.value(2, 48 * s, 2, 0.5f);
  lib::generate(c, [&](float u, float v) {
    const float g = 0.12f * norm_value(grain, u, v);
    w.apply(u, v);
    float best = 0.f;
    // Rim profile of one stain: faint inside, bright towards the edge, 0 outside.
    const float p = stains.max(u, v);
    if (p > 0.f) best = 0.3f + 0.7f * std::pow(1.f - std::min(p, 1.f), 3.f);
    return clamp01(best * std::min(1.f, 4.f * p) + g);
  });
}

// Dirt 4: clumps: rounded blobs around Worley points (1 - 1.6·F1, smoothed) with random
// strength, warped and broken up by grain.
void dirt_4(NodeContext& c) {
  int s;
  const Kit k = dirt_kit(c, 404, s);
  const n2::Worley cells = k.worley(0, 6 * s);
  const n2::Warp w = k.warp(1, 6 * s, 3, 0.08f / s);
  const n2::Fbm grain = k.value(2, 40 * s, 3, 0.5f);
  lib::generate(c, [&](float u, float v) {
    const float g = norm_value(grain, u, v, 1.2f);
    w.apply(u, v);
    const n2::Worley::Hit h = cells.eval(u, v);
    const float blob = smoothstep01(1.f - 1.6f * h.f1) * (0.4f + 0.6f * h.id);
    return clamp01(blob * (0.5f + 0.8f * g));
  });
}

// Dirt 5: streaks running down: a vertical-streak fractal (16:1 lattice) gated by a speckled
// cloud mask.
void dirt_5(NodeContext& c) {
  int s;
  const Kit k = dirt_kit(c, 405, s);
  const n2::Fbm streaks = k.value_xy(0, 16 * s, s, 5, 0.5f);
  const n2::Fbm mask = k.gradient(1, 3 * s, 4, 0.5f, n2::Fold::None);
  lib::generate(c, [&](float u, float v) {
    const float st = norm_value(streaks, u, v, 1.1f);
    const float m = linstep(-0.3f, 0.5f, mask.eval(u, v) / mask.spread());
    return clamp01(linstep(0.3f, 0.9f, st) * m);
  });
}

// Dirt 6: splotches with ragged edges: a warped gradient fractal cut by a narrow threshold,
// grainy inside.
void dirt_6(NodeContext& c) {
  int s;
  const Kit k = dirt_kit(c, 406, s);
  const n2::Fbm f = k.gradient(0, 3 * s, 6, 0.55f, n2::Fold::None);
  const n2::Warp w = k.warp(1, 4 * s, 4, 0.12f / s);
  const n2::Fbm grain = k.value(2, 32 * s, 2, 0.5f);
  lib::generate(c, [&](float u, float v) {
    const float g = norm_value(grain, u, v);
    w.apply(u, v);
    const float m = linstep(0.05f, 0.2f, f.eval(u, v) / f.spread());
    return clamp01(m * (0.65f + 0.35f * g));
  });
}

// Dirt Gradient: grain and clumps whose density grows towards the bottom of the tile; the
// ramp is a periodic bump peaking at v = 0.85 so the tile still wraps.
void dirt_gradient(NodeContext& c) {
  int s;
  const Kit k = dirt_kit(c, 407, s);
  const n2::Fbm dirt = k.value(0, 4 * s, 7, 0.6f);
  lib::generate(c, [&](float u, float v) {
    const float b = 0.5f + 0.5f * std::cos(kTau * (v - 0.85f));
    const float ramp = b * b;
    const float d = norm_value(dirt, u, v, 1.1f);
    return clamp01(linstep(1.f - ramp, 1.3f - ramp, d + 0.15f) * (0.4f + 0.6f * d));
  });
}

// ---- Grunge maps (Balance, Contrast, Invert) --------------------------------------------

struct Grunge {
  float balance, contrast;
  bool invert;
  float post(float x) const { return n2::balance_contrast(x, balance, contrast, invert); }
};
Grunge grunge_params(const NodeContext& c) {
  return Grunge{c.f("balance"), c.f("contrast"), c.b("invert")};
}
// Grunge maps have no Disorder; the seed alone varies them.
Kit grunge_kit(const NodeContext& c, uint64_t salt) {
  return kit(c, salt, 0.f);
}

// 001: mottled grime: clouds darkened by clumps of speckles.
void grunge_map_001(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 501);
  const n2::Fbm clouds = k.gradient(0, 2, 7, 0.55f, n2::Fold::None);
  n2::SpotStyle st;
  st.pattern = lib::kDisc;
  st.size = 0.4f;
  st.size_random = 0.8f;
  st.density = 0.5f;
  st.amp = n2::SpotStyle::kUniform;
  const n2::Scatter specks = k.scatter(1, 20, st);
  lib::generate(c, [&](float u, float v) {
    const float cl = clamp01(0.5f + 0.5f * clouds.eval(u, v) / clouds.spread());
    return g.post(cl * (1.f - 0.6f * specks.max(u, v)));
  });
}

// 002: scratches: thin straight lines of random angle and brightness over a dim fractal.
void grunge_map_002(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 502);
  const n2::Fbm base = k.value(0, 4, 6, 0.5f);
  n2::SpotStyle st;
  st.pattern = lib::kBell;
  st.size = 0.04f;
  st.aspect = 35.f;
  st.angle_random = 0.5f;
  st.density = 0.5f;
  st.amp = n2::SpotStyle::kUniform;
  const n2::Scatter lines = k.scatter(1, 8, st);
  lib::generate(c, [&](float u, float v) {
    return g.post(clamp01(0.2f + 0.25f * norm_value(base, u, v) + lines.max(u, v)));
  });
}

// 003: cracks: dark thin lines on the walls of warped Worley cells over a light surface.
void grunge_map_003(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 503);
  const n2::Worley cells = k.worley(0, 7);
  const n2::Warp w = k.warp(1, 6, 4, 0.07f);
  const n2::Fbm surf = k.value(2, 8, 5, 0.55f);
  lib::generate(c, [&](float u, float v) {
    const float sf = norm_value(surf, u, v);
    w.apply(u, v);
    const n2::Worley::Hit h = cells.eval(u, v);
    const float crack = 1.f - linstep(0.f, 0.08f, h.f2 - h.f1);
    return g.post(clamp01(0.62f + 0.25f * (sf - 0.5f) - 0.6f * crack));
  });
}

// 004: splotches: dark blots with grainy, ragged edges on a light ground.
void grunge_map_004(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 504);
  const n2::Fbm blots = k.gradient(0, 3, 7, 0.6f, n2::Fold::None);
  const n2::Warp w = k.warp(1, 5, 3, 0.1f);
  const n2::Fbm grain = k.value(2, 48, 2, 0.5f);
  lib::generate(c, [&](float u, float v) {
    const float gr = norm_value(grain, u, v);
    w.apply(u, v);
    const float b = blots.eval(u, v) / blots.spread() + 0.25f * (gr - 0.5f);
    return g.post(1.f - 0.85f * linstep(0.1f, 0.25f, b));
  });
}

// 005: fibres: many short thin strands of random direction and brightness over dark.
void grunge_map_005(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 505);
  n2::SpotStyle st;
  st.pattern = lib::kBell;
  st.size = 0.07f;
  st.aspect = 10.f;
  st.angle_random = 0.5f;
  st.jitter = 0.5f;
  st.amp = n2::SpotStyle::kUniform;
  const n2::Scatter coarse = k.scatter(0, 12, st);
  st.size = 0.1f;
  const n2::Scatter fine = k.scatter(1, 28, st);
  const n2::Fbm base = k.value(2, 4, 4, 0.5f);
  lib::generate(c, [&](float u, float v) {
    const float f = std::max(coarse.max(u, v), 0.7f * fine.max(u, v));
    return g.post(clamp01(0.12f + 0.2f * norm_value(base, u, v) + 0.85f * f));
  });
}

// 006: corrosion: ridged fractal relief pitted with dark holes.
void grunge_map_006(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 506);
  const n2::Fbm ridges = k.gradient(0, 3, 6, 0.6f, n2::Fold::Ridge);
  n2::SpotStyle st;
  st.pattern = lib::kParaboloid;
  st.size = 0.45f;
  st.size_random = 0.7f;
  st.density = 0.45f;
  st.amp = n2::SpotStyle::kUniform;
  const n2::Scatter pits = k.scatter(1, 18, st);
  lib::generate(c, [&](float u, float v) {
    const float r = ridges.eval(u, v);
    return g.post(clamp01(1.6f * (r - 0.45f) + 0.3f - 0.7f * pits.max(u, v)));
  });
}

// 007: ring stains: overlapping thin rings (crescents) of random size, like dried drops.
void grunge_map_007(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 507);
  n2::SpotStyle st;
  st.pattern = lib::kCrescent;
  st.size = 1.1f;
  st.size_random = 0.6f;
  st.density = 0.6f;
  st.angle_random = 0.5f;
  st.amp = n2::SpotStyle::kUniform;
  const n2::Scatter rings = k.scatter(0, 5, st);
  const n2::Warp w = k.warp(1, 10, 3, 0.02f);
  const n2::Fbm base = k.value(2, 6, 5, 0.5f);
  lib::generate(c, [&](float u, float v) {
    const float b = norm_value(base, u, v);
    w.apply(u, v);
    return g.post(clamp01(0.15f + 0.15f * b + 0.8f * rings.sum(u, v)));
  });
}

// 008: concrete pores: small and large dark pits on light mottled clouds.
void grunge_map_008(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 508);
  const n2::Fbm clouds = k.value(0, 4, 6, 0.5f);
  n2::SpotStyle st;
  st.pattern = lib::kDisc;
  st.size = 0.3f;
  st.size_random = 0.7f;
  st.density = 0.7f;
  st.amp = n2::SpotStyle::kUniform;
  const n2::Scatter small = k.scatter(1, 40, st);
  st.size = 0.35f;
  st.density = 0.25f;
  const n2::Scatter large = k.scatter(2, 10, st);
  lib::generate(c, [&](float u, float v) {
    const float pores = std::max(small.max(u, v), large.max(u, v));
    return g.post(clamp01(0.55f + 0.3f * (norm_value(clouds, u, v) - 0.5f) - 0.55f * pores));
  });
}

// 009: runs: vertical streaks (24:2 lattice) fading in and out along their length.
void grunge_map_009(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 509);
  const n2::Fbm streaks = k.value_xy(0, 24, 2, 5, 0.55f);
  const n2::Fbm fade = k.value_xy(1, 6, 3, 3, 0.5f);
  lib::generate(c, [&](float u, float v) {
    const float s = norm_value(streaks, u, v, 1.2f);
    const float f = linstep(0.3f, 0.7f, norm_value(fade, u, v));
    return g.post(clamp01(0.3f + 0.7f * s * f));
  });
}

// 010: contrasted blotchy grime with a Cracks amount of Worley crack lines (10 x 10 cells)
// carved into it.
void grunge_map_010(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const float cracks = clamp01(c.f("cracks"));
  const Kit k = grunge_kit(c, 510);
  const n2::Fbm blotch = k.gradient(0, 2, 6, 0.55f, n2::Fold::None);
  const n2::Worley cells = k.worley(1, 10);
  const n2::Warp w = k.warp(2, 8, 3, 0.04f);
  lib::generate(c, [&](float u, float v) {
    const float b = clamp01(0.45f + 0.9f * blotch.eval(u, v) / blotch.spread());
    w.apply(u, v);
    const n2::Worley::Hit h = cells.eval(u, v);
    const float line = 1.f - linstep(0.f, 0.1f, h.f2 - h.f1);
    return g.post(clamp01(b - cracks * 0.8f * line));
  });
}

// 011: leather-like: soft domes of Worley cells with dark creases between them, grained.
void grunge_map_011(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 511);
  const n2::Worley cells = k.worley(0, 12);
  const n2::Warp w = k.warp(1, 12, 2, 0.025f);
  const n2::Fbm grain = k.value(2, 64, 2, 0.5f);
  lib::generate(c, [&](float u, float v) {
    const float gr = norm_value(grain, u, v);
    w.apply(u, v);
    const n2::Worley::Hit h = cells.eval(u, v);
    const float dome = std::sqrt(clamp01(1.4f * (h.f2 - h.f1)));
    return g.post(clamp01(dome * (0.8f + 0.3f * (gr - 0.5f)) * (0.75f + 0.25f * h.id)));
  });
}

// 012: chipped paint: flakes of whole warped Worley cells (45% of them) with ragged edges.
void grunge_map_012(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 512);
  const n2::Worley cells = k.worley(0, 9);
  const n2::Warp w = k.warp(1, 6, 5, 0.09f);
  const n2::Fbm edge = k.value(2, 32, 3, 0.5f);
  lib::generate(c, [&](float u, float v) {
    const float e = norm_value(edge, u, v);
    w.apply(u, v);
    const n2::Worley::Hit h = cells.eval(u, v);
    if (h.id >= 0.45f) return g.post(0.f);
    // Inside a flaked cell: white, with an eroded rim near the walls.
    const float rim = linstep(0.02f, 0.12f, h.f2 - h.f1 - 0.1f * (e - 0.5f));
    return g.post(rim * (0.85f + 0.15f * e));
  });
}

// 013: dust: fine grain with sparse bright specks over a faint low-frequency wash.
void grunge_map_013(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 513);
  const n2::Fbm grain = k.value(0, 64, 2, 0.5f);
  const n2::Fbm wash = k.value(1, 3, 4, 0.5f);
  n2::SpotStyle st;
  st.pattern = lib::kGaussian;
  st.size = 0.6f;
  st.size_random = 0.5f;
  st.density = 0.15f;
  st.amp = n2::SpotStyle::kUniform;
  const n2::Scatter specks = k.scatter(2, 48, st);
  lib::generate(c, [&](float u, float v) {
    const float x = 0.3f + 0.25f * (norm_value(wash, u, v) - 0.5f) +
                    0.35f * (norm_value(grain, u, v, 1.2f) - 0.5f) + specks.max(u, v);
    return g.post(clamp01(x));
  });
}

// 014: veins: thin bright ridges of a warped gradient fractal (ridge^8), marble-like.
void grunge_map_014(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 514);
  const n2::Fbm ridge = k.gradient(0, 3, 5, 0.5f, n2::Fold::Ridge);
  const n2::Warp w = k.warp(1, 3, 5, 0.2f);
  const n2::Fbm base = k.value(2, 4, 5, 0.5f);
  lib::generate(c, [&](float u, float v) {
    const float b = norm_value(base, u, v);
    w.apply(u, v);
    const float r = clamp01(ridge.eval(u, v) / 0.9f);
    const float r2 = r * r, r4 = r2 * r2;
    return g.post(clamp01(0.15f + 0.2f * b + 0.85f * r4 * r4));
  });
}

// 015: splatter: bright droplets of many sizes on black (three lattices, 30% of cells).
void grunge_map_015(NodeContext& c) {
  const Grunge g = grunge_params(c);
  const Kit k = grunge_kit(c, 515);
  n2::SpotStyle st;
  st.pattern = lib::kDisc;
  st.size = 0.45f;
  st.size_random = 0.8f;
  st.density = 0.3f;
  st.amp = n2::SpotStyle::kUniform;
  const n2::Scatter big = k.scatter(0, 6, st);
  const n2::Scatter mid = k.scatter(1, 16, st);
  const n2::Scatter small = k.scatter(2, 40, st);
  const n2::Warp w = k.warp(3, 16, 2, 0.01f);
  lib::generate(c, [&](float u, float v) {
    w.apply(u, v);
    const float d = std::max(big.max(u, v), std::max(mid.max(u, v), small.max(u, v)));
    return g.post(clamp01(0.3f + 0.7f * d) * (d > 0.f ? 1.f : 0.f));
  });
}

}  // namespace

void register_noise_grunge_nodes(NodeRegistry& r) {
  r.add("dirt_1", dirt_1);
  r.add("dirt_2", dirt_2);
  r.add("dirt_3", dirt_3);
  r.add("dirt_4", dirt_4);
  r.add("dirt_5", dirt_5);
  r.add("dirt_6", dirt_6);
  r.add("dirt_gradient", dirt_gradient);
  r.add("grunge_map_001", grunge_map_001);
  r.add("grunge_map_002", grunge_map_002);
  r.add("grunge_map_003", grunge_map_003);
  r.add("grunge_map_004", grunge_map_004);
  r.add("grunge_map_005", grunge_map_005);
  r.add("grunge_map_006", grunge_map_006);
  r.add("grunge_map_007", grunge_map_007);
  r.add("grunge_map_008", grunge_map_008);
  r.add("grunge_map_009", grunge_map_009);
  r.add("grunge_map_010", grunge_map_010);
  r.add("grunge_map_011", grunge_map_011);
  r.add("grunge_map_012", grunge_map_012);
  r.add("grunge_map_013", grunge_map_013);
  r.add("grunge_map_014", grunge_map_014);
  r.add("grunge_map_015", grunge_map_015);
}

}  // namespace mm
