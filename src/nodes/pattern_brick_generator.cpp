// Library Brick Generator: an analytic running-bond brick layout with gaps, bevels, per-brick
// random height and slope. Rows are offset by whole fractions of a brick and positions wrap, so
// the pattern tiles.
#include <cmath>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

// A random draw shaped by (balance, variation): `variation` is the share of bricks that vary at
// all; among those, balance in [-1, 1] skews the draw towards `hi` (positive) or `lo`.
inline float shaped(float r_pick, float r_val, float lo, float hi, float balance, float variation) {
  if (r_pick >= variation) return hi;
  const float e = std::exp2(-2.f * balance);
  return lo + (hi - lo) * std::pow(r_val, e);
}

void brick_generator(NodeContext& c) {
  const Int2 bricks = c.i2("Bricks");
  if (bricks[0] < 1 || bricks[1] < 1 || bricks[0] > 1024 || bricks[1] > 1024)
    c.fail("params.Bricks", "Bricks must be between 1 and 1024 per axis");
  const int nx = bricks[0], ny = bricks[1];
  const Float4 bevel = c.f4("Bevel");
  const bool keep_ratio = c.b("Keep_Ratio");
  const Float2 gap = c.f2("Gap");
  const Float2 middle = c.f2("Middle_Size");
  const Float4 height = c.f4("Height");
  const Float4 slope = c.f4("Slope");
  const Float2 offset = c.f2("offset");
  for (float v : {bevel[0], bevel[1], bevel[2], bevel[3], gap[0], gap[1], middle[0], middle[1],
                  height[0], height[1], height[2], height[3], slope[0], slope[1], slope[2],
                  slope[3], offset[0], offset[1]})
    if (!std::isfinite(v)) c.fail("params", "brick_generator parameters must be finite numbers");
  const uint64_t s_row = lib::stream(c.seed, 101), s_hpick = lib::stream(c.seed, 102),
                 s_hval = lib::stream(c.seed, 103), s_spick = lib::stream(c.seed, 104),
                 s_sval = lib::stream(c.seed, 105), s_sdir = lib::stream(c.seed, 106);
  const float cw = 1.f / static_cast<float>(nx), ch = 1.f / static_cast<float>(ny);
  const float px_uv = lib::pixel_uv(c);
  lib::generate(c, [&](float u, float v) {
    const float y = v * ny;
    const int row = std::min(static_cast<int>(y), ny - 1);
    // Row offset: row r moves by r x offset bricks, plus a random part.
    const float shift = static_cast<float>(row) * offset[0] + lib::rnd(s_row, row) * offset[1];
    const float x = u * nx - shift;
    const int col_un = static_cast<int>(std::floor(x));
    const int col = lib::wrap(col_un, nx);
    // Local position in the brick cell, in [-1, 1] per axis.
    float lx = 2.f * (x - std::floor(x)) - 1.f, ly = 2.f * (y - row) - 1.f;
    // Middle size: even and odd bricks of a row and even and odd rows share the cell unevenly
    // (0.5 is even), modelled as shrinking the brick inside its cell.
    const float mx = 2.f * ((col & 1) ? 1.f - middle[0] : middle[0]);
    const float my = 2.f * ((row & 1) ? 1.f - middle[1] : middle[1]);
    const float hx = std::min(mx, 1.f) * (1.f - lib::clamp01(gap[0]));  // half-extent in [-1, 1]
    const float hy = std::min(my, 1.f) * (1.f - lib::clamp01(gap[1]));
    if (hx <= 0.f || hy <= 0.f) return 0.f;
    // Distance to the brick edge as a fraction of the half-extent, per axis (1 at the centre).
    const float dx = 1.f - std::abs(lx) / hx, dy = 1.f - std::abs(ly) / hy;
    if (dx <= 0.f || dy <= 0.f) return 0.f;  // mortar
    // Bevel widths as fractions of the half-extent; Keep_Ratio measures both in the same UV
    // length (the x bevel), so bevels look even on long bricks.
    float bwx = lib::clamp01(bevel[0]), bwy = lib::clamp01(bevel[1]);
    const float ux = hx * 0.5f * cw, uy = hy * 0.5f * ch;  // half-extents in UV
    if (keep_ratio) bwy = std::min(bwx * ux / std::max(uy, 1e-9f), 1.f);
    // Bevel profile per axis, combined by roundness: 0 sharp corners (min), 1 round (euclidean).
    const float tx = bwx > 0.f ? lib::clamp01(dx / bwx) : 1.f;
    const float ty = bwy > 0.f ? lib::clamp01(dy / bwy) : 1.f;
    const float round = lib::clamp01(bevel[3]);
    const float sharp = std::min(tx, ty);
    const float ox = 1.f - tx, oy = 1.f - ty;
    const float rounded = lib::clamp01(1.f - std::sqrt(ox * ox + oy * oy));
    float b = sharp + (rounded - sharp) * round;
    b += (lib::smoothstep01(b) - b) * lib::clamp01(bevel[2]);
    // Antialias the outer edge where there is no bevel.
    const float edge_uv = std::min(dx * ux, dy * uy);
    b *= lib::clamp01(edge_uv / px_uv + 0.5f);
    // Per-brick height and slope.
    const float h = shaped(lib::rnd(s_hpick, col, row), lib::rnd(s_hval, col, row), height[0],
                           height[1], height[2], lib::clamp01(height[3]));
    const float smag = shaped(lib::rnd(s_spick, col, row), lib::rnd(s_sval, col, row), 0.f, 1.f,
                              slope[2], lib::clamp01(slope[3]));
    const float sdir = lib::rnd(s_sdir, col, row);
    // A tilt along x or y (chosen at random, either way): the brick top falls linearly by up to
    // Slope.x (or Slope.y) x the random magnitude from one side to the other.
    float fall;
    if (sdir < 0.5f)
      fall = slope[0] * smag * 0.5f * (1.f + (sdir < 0.25f ? lx : -lx));
    else
      fall = slope[1] * smag * 0.5f * (1.f + (sdir < 0.75f ? ly : -ly));
    return lib::clamp01(b * h * (1.f - fall));
  });
}

}  // namespace

void register_pattern_brick_generator_nodes(NodeRegistry& r) {
  r.add("brick_generator", brick_generator);
}

}  // namespace mm
