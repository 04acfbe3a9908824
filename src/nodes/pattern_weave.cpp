// Library weaves: Weave 1, Weave 2, Weave 3 and the Weave Generator. Weave 1, Weave 2 and the
// generator are basket weaves seen from above: a checker of blocks whose stitches run
// horizontally in one parity and vertically in the other, each block holding `weave` parallel
// stitches; Weave 3 is a 2/2 twill (floats over two threads, stepping one thread per row). A
// stitch is a pillow (rounded across, falling off toward its ends) inside its slot minus the
// gap. Every lattice has an integer period, so every weave tiles.
#include <algorithm>
#include <cmath>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

using lib::clamp01;

struct WeaveShape {
  int weave = 1;          // stitches per block
  float gap_x = 0.1f;     // fraction of a slot left empty along X
  float gap_y = 0.1f;     // and along Y
  float exponent = 0.5f;  // pillow profile exponent (small: flat top, 1: rounded)
  float disorder = 0.f;   // 0..1: random height loss and shift of each stitch
  uint64_t s_height = 0, s_shift = 0;
};

// Height of a pillow at (sx, sy) in [-1, 1]² (sx along the stitch): rounded across and toward
// the ends, zero on its border.
inline float pillow(float sx, float sy, float exponent) {
  const float a = 1.f - sy * sy;
  const float b = 1.f - sx * sx * sx * sx;
  if (a <= 0.f || b <= 0.f) return 0.f;
  return std::pow(a * b, exponent);
}

// Height of one stitch seen at `along` (along its threads) and `across` (the stacking
// direction), both in [0, 1) of its slot; the slot loses gap_along / gap_across of its extent.
// With disorder, the stitch keyed (key_i, key_j) loses up to `disorder` of its height and moves
// along its length by up to half that. Both stitch directions of every weave come through here.
float stitch(float along, float across, float gap_along, float gap_across, int key_i, int key_j,
             const WeaveShape& w) {
  float sx = (2.f * along - 1.f) / std::max(1.f - gap_along, 1e-3f);
  const float sy = (2.f * across - 1.f) / std::max(1.f - gap_across, 1e-3f);
  float amp = 1.f;
  if (w.disorder > 0.f) {
    amp = 1.f - w.disorder * lib::rnd(w.s_height, key_i, key_j);
    sx += w.disorder * 0.5f * (2.f * lib::rnd(w.s_shift, key_i, key_j) - 1.f);
  }
  if (std::abs(sx) >= 1.f || std::abs(sy) >= 1.f) return 0.f;
  return amp * pillow(sx, sy, w.exponent);
}

// Height of the basket weave at block coordinates (bx, by) of an nx × ny block lattice.
float basket(float bx, float by, int nx, int ny, const WeaveShape& w) {
  const int bi = static_cast<int>(std::floor(bx)), bj = static_cast<int>(std::floor(by));
  const float fx = bx - static_cast<float>(bi), fy = by - static_cast<float>(bj);
  const bool horizontal = ((bi + bj) & 1) == 0;
  const float stack = (horizontal ? fy : fx) * static_cast<float>(w.weave);
  const int k = static_cast<int>(std::floor(stack));
  // Draws per stitch: wrapped block indices and the stitch index inside the block.
  const int key_i = lib::wrap(bi, nx) * 16 + k, key_j = lib::wrap(bj, ny);
  return stitch(horizontal ? fx : fy, stack - static_cast<float>(k), horizontal ? w.gap_x : w.gap_y,
                horizontal ? w.gap_y : w.gap_x, key_i, key_j, w);
}

// Height of a 2/2 twill at thread coordinates (x, y) of an n × n lattice (n a multiple of 4):
// at crossing (i, j) the vertical thread is on top when (i + j) mod 4 < 2, so every thread
// floats over two crossings and under two, and the floats step one thread per row (the
// diagonal rib of a twill). A float is one stitch two crossings long.
float twill(float x, float y, int n, const WeaveShape& w) {
  const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
  const float fx = x - static_cast<float>(i), fy = y - static_cast<float>(j);
  const int phase = lib::wrap(i + j, 4);
  const int iw = lib::wrap(i, n), jw = lib::wrap(j, n);
  if (phase < 2)  // vertical float starting `phase` crossings above
    return stitch((fy + static_cast<float>(phase)) * 0.5f, fx, w.gap_y * 0.5f, w.gap_x, iw * 2,
                  lib::wrap(j - phase, n), w);
  return stitch((fx + static_cast<float>(phase - 2)) * 0.5f, fy, w.gap_x * 0.5f, w.gap_y,
                lib::wrap(i - (phase - 2), n) * 2 + 1, jw, w);
}

// Lattice coordinates of UV with t blocks per side, or along the diagonals (still periodic).
inline void weave_coords(float u, float v, float tx, float ty, bool diag, float& x, float& y) {
  if (diag) {
    x = (u + v) * tx;
    y = (v - u) * ty;
  } else {
    x = u * tx;
    y = v * ty;
  }
}

// The Tiling-driven weaves: reads Tiling / Rotate_45_Degrees and fills the output with
// height(x, y) on an (units × Tiling)² lattice.
template <class Height>
void tiled_weave(NodeContext& c, int units, Height&& height) {
  const int t = lib::grid_param(c, "Tiling", 1, 256);
  const bool diag = c.b("Rotate_45_Degrees");
  const int n = units * t;
  const float nf = static_cast<float>(n);
  lib::generate(c, [&](float u, float v) {
    float x, y;
    weave_coords(u, v, nf, nf, diag, x, y);
    return clamp01(height(x, y, n));
  });
}

// Disorder (0-100) of Weave 2 and Weave 3, with its per-stitch streams.
void read_disorder(NodeContext& c, WeaveShape& w) {
  const float disorder = c.f("Disorder");
  if (!std::isfinite(disorder)) c.fail("params.Disorder", "Disorder must be a finite number");
  w.disorder = clamp01(disorder / 100.f);
  w.s_height = lib::stream(c.seed, 301);
  w.s_shift = lib::stream(c.seed, 302);
}

// Weave 1: plain weave (one stitch per block, two blocks per Tiling unit: the over-under order
// repeats every two threads).
void weave_1(NodeContext& c) {
  WeaveShape w;
  w.weave = 1;
  w.gap_x = w.gap_y = 0.12f;
  w.exponent = 0.5f;
  tiled_weave(c, 2, [&](float x, float y, int n) { return basket(x, y, n, n, w); });
}

// Weave 2: a hopsack (two parallel stitches per block) with Disorder (0-100) shifting and
// flattening stitches at random.
void weave_2(NodeContext& c) {
  WeaveShape w;
  w.weave = 2;
  w.gap_x = 0.06f;
  w.gap_y = 0.18f;
  w.exponent = 0.35f;
  read_disorder(c, w);
  tiled_weave(c, 2, [&](float x, float y, int n) { return basket(x, y, n, n, w); });
}

// Weave 3: a 2/2 twill (four threads per Tiling unit), with Weave 2's Disorder.
void weave_3(NodeContext& c) {
  WeaveShape w;
  w.gap_x = w.gap_y = 0.16f;
  w.exponent = 0.45f;
  read_disorder(c, w);
  tiled_weave(c, 4, [&](float x, float y, int n) { return twill(x, y, n, w); });
}

// Weave Generator: Tile X × Tile Y blocks of `weave` stitches, Shape the stitch profile
// (0 rounded, 1 flat-topped), Gap the empty part of each stitch slot along X and Y.
void weave_generator(NodeContext& c) {
  const int tx = lib::grid_param(c, "tile_x", 1, 256);
  const int ty = lib::grid_param(c, "tile_y", 1, 256);
  WeaveShape w;
  w.weave = lib::grid_param(c, "weave", 1, 64);
  const float shape = c.f("shape");
  const Float2 gap = c.f2("gap");
  if (!std::isfinite(shape)) c.fail("params.shape", "shape must be a finite number");
  if (!std::isfinite(gap[0]) || !std::isfinite(gap[1]))
    c.fail("params.gap", "gap must be finite numbers");
  w.exponent = 1.f - 0.85f * clamp01(shape);
  w.gap_x = std::clamp(gap[0], 0.f, 0.99f);
  w.gap_y = std::clamp(gap[1], 0.f, 0.99f);
  lib::generate(c, [&](float u, float v) {
    return clamp01(basket(u * static_cast<float>(tx), v * static_cast<float>(ty), tx, ty, w));
  });
}

}  // namespace

void register_pattern_weave_nodes(NodeRegistry& r) {
  r.add("weave_1", weave_1);
  r.add("weave_2", weave_2);
  r.add("weave_3", weave_3);
  r.add("weave_generator", weave_generator);
}

}  // namespace mm
