#pragma once
// The core shared by Tile Generator (grayscale) and Tile Generator Color: the X x Y layout (row
// offsets, per-tile random position, size, rotation, mirroring, masks) read from the parameters
// both variants have, the per-tile draws, and a per-pixel visit of the tiles whose stamps can
// reach a pixel. Tile positions wrap, so the result tiles. The variants differ only in how a
// tile's pattern is coloured and blended.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/node_context.h"
#include "nodes/lib_common.h"

namespace mm::tilegen {

enum SizeMode { kInterstice = 0, kScale = 1, kScaleSquare = 2, kAbsolute = 3, kPixel = 4 };
enum Blend { kAdd = 0, kMax = 2, kAddSub = 3 };

struct TileParams {
  int nx = 10, ny = 10;
  int pattern = lib::kBrick;
  float var = 0.2f;
  int input_count = 1;
  bool input_cycle = false;
  bool nearest = false;
  bool mipmap = false;  // image_input_filtering bilinear_mipmap (with an image pattern)
  int rot_quarter = 0;
  float rot90_random = 0.f;
  bool quincunx = false;
  float sym_random = 0.f;
  int sym_mode = 0;  // both, horizontal, vertical
  int size_mode = kInterstice;
  Float2 middle{0.5f, 0.5f};
  Float4 interstice{0, 0, 0, 0};
  Float2 size_scale{1, 1}, size_abs{0.1f, 0.1f}, size_px{1, 1}, size_random{0, 0};
  float scale = 1.f, scale_random = 0.f;
  float offset = 0.f, offset_random = 0.f;
  bool vertical_offset = false;
  Float2 pos_random{0, 0}, global_offset{0, 0};
  float rotation = 0.f, rotation_random = 0.f;
  // Gray luminance (the colour variant leaves color = 1, lum_random = 0 and colours the tiles
  // itself from lum_factor).
  float color = 1.f, lum_random = 0.f;
  bool lum_by_number = false, lum_by_scale = false;
  bool checker_mask = false, h_mask = false, v_mask = false, invert_mask = false;
  float random_mask = 0.f;
  int blend = kAdd;
  float opacity = 1.f;
  // Random streams.
  uint64_t s_pos_x, s_pos_y, s_rot, s_rot90, s_rot90k, s_sym, s_symk, s_lum, s_size_x, s_size_y,
      s_int_x, s_int_y, s_mask, s_input, s_scale, s_row;
  int res = 128;
};

// Everything about one tile that does not depend on the pixel.
struct Tile {
  bool visible;
  int iw, jw;    // wrapped cell indices (for per-tile draws of the variants)
  float cu, cv;  // centre in UV relative to the tile's cell corner
  float hx, hy;  // half-size in UV
  float ca, sa;  // rotation
  bool flip_x, flip_y;
  float lum_factor;  // by-number and by-scale luminance factor (1 when neither is on)
  float lum;         // gray luminance: color x lum_factor pulled toward random by lum_random
  int input;         // pattern input index (image pattern)
};

inline Tile make_tile(const TileParams& p, int iw, int jw) {
  Tile t{};
  t.iw = iw;
  t.jw = jw;
  // Masks.
  bool hidden = false;
  const bool any_mask = p.checker_mask || p.h_mask || p.v_mask || p.random_mask > 0.f;
  if (p.checker_mask && ((iw + jw) & 1)) hidden = true;
  if (p.h_mask && (jw & 1)) hidden = true;
  if (p.v_mask && (iw & 1)) hidden = true;
  if (p.random_mask > 0.f && lib::rnd(p.s_mask, iw, jw) < p.random_mask) hidden = true;
  if (p.invert_mask && any_mask) hidden = !hidden;
  t.visible = !hidden;

  const float cw = 1.f / static_cast<float>(p.nx), ch = 1.f / static_cast<float>(p.ny);
  // Size of the whole pattern in UV, per axis.
  float sx, sy;
  if (p.size_mode == kInterstice) {
    const float ix =
        p.interstice[0] * (1.f + (lib::rnd(p.s_int_x, iw, jw) - 1.f) * p.interstice[1]);
    const float iy =
        p.interstice[2] * (1.f + (lib::rnd(p.s_int_y, iw, jw) - 1.f) * p.interstice[3]);
    sx = cw * (1.f - ix);
    sy = ch * (1.f - iy);
  } else {
    const Float2 s =
        lib::cell_pattern_size(p.size_mode, cw, ch, p.size_scale, p.size_abs, p.size_px, p.res);
    sx = s[0];
    sy = s[1];
  }
  // Middle size alternates columns and rows around 0.5 (neutral).
  sx *= 2.f * ((iw & 1) ? 1.f - p.middle[0] : p.middle[0]);
  sy *= 2.f * ((jw & 1) ? 1.f - p.middle[1] : p.middle[1]);
  const float scale_factor = 1.f - p.scale_random * lib::rnd(p.s_scale, iw, jw);
  sx *= p.scale * scale_factor * (1.f - p.size_random[0] * lib::rnd(p.s_size_x, iw, jw));
  sy *= p.scale * scale_factor * (1.f - p.size_random[1] * lib::rnd(p.s_size_y, iw, jw));
  t.hx = 0.5f * sx;
  t.hy = 0.5f * sy;
  if (!(t.hx > 1e-7f && t.hy > 1e-7f)) t.visible = false;

  // Position inside the cell (in UV from the cell corner): centre, row (or column) offset,
  // random jitter, global offset.
  const int line = p.vertical_offset ? iw : jw;
  const float line_shift =
      static_cast<float>(line) * p.offset +
      (2.f * lib::rnd(p.s_row, line) - 1.f) * p.offset_random;  // in cells along the line
  float du = (2.f * lib::rnd(p.s_pos_x, iw, jw) - 1.f) * p.pos_random[0];
  float dv = (2.f * lib::rnd(p.s_pos_y, iw, jw) - 1.f) * p.pos_random[1];
  if (p.vertical_offset)
    dv += line_shift;
  else
    du += line_shift;
  t.cu = (0.5f + du) * cw + p.global_offset[0];
  t.cv = (0.5f + dv) * ch + p.global_offset[1];

  // Rotation in turns: free rotation with its random part, quarter turns (global, random,
  // quincunx on odd rows).
  float turns = p.rotation + (2.f * lib::rnd(p.s_rot, iw, jw) - 1.f) * p.rotation_random;
  turns += 0.25f * static_cast<float>(p.rot_quarter);
  if (p.rot90_random > 0.f && lib::rnd(p.s_rot90, iw, jw) < p.rot90_random)
    turns += 0.25f * static_cast<float>(1 + static_cast<int>(lib::rnd(p.s_rot90k, iw, jw) * 3.f));
  if (p.quincunx && (jw & 1)) turns += 0.5f;
  t.ca = std::cos(lib::kTau * turns);
  t.sa = std::sin(lib::kTau * turns);

  t.flip_x = t.flip_y = false;
  if (p.sym_random > 0.f && lib::rnd(p.s_sym, iw, jw) < p.sym_random) {
    const float k = lib::rnd(p.s_symk, iw, jw);
    if (p.sym_mode == 1)
      t.flip_x = true;
    else if (p.sym_mode == 2)
      t.flip_y = true;
    else {  // both: horizontal, vertical or both, equally likely
      t.flip_x = k < 2.f / 3.f;
      t.flip_y = k >= 1.f / 3.f;
    }
  }

  // Luminance: base colour, optionally by tile number or by random scale, then pulled toward
  // a random value by luminance_random.
  float factor = 1.f, lum = p.color;
  if (p.lum_by_number) {
    const float k = static_cast<float>(jw * p.nx + iw + 1) / static_cast<float>(p.nx * p.ny);
    factor *= k;
    lum *= k;
  }
  if (p.lum_by_scale) {
    factor *= scale_factor;
    lum *= scale_factor;
  }
  t.lum_factor = factor;
  t.lum = lum + (lib::rnd(p.s_lum, iw, jw) - lum) * p.lum_random;

  t.input = p.input_cycle ? (jw * p.nx + iw) % p.input_count
                          : std::min(static_cast<int>(lib::rnd(p.s_input, iw, jw) * p.input_count),
                                     p.input_count - 1);
  return t;
}

// Reads the layout parameters both variants share (everything but colour, blending mode and
// background) and seeds the random streams.
inline TileParams read_layout(NodeContext& c, const char* node) {
  TileParams p;
  p.nx = lib::grid_param(c, "x_amount", 1, 1024);
  p.ny = lib::grid_param(c, "y_amount", 1, 1024);
  p.pattern = c.i("pattern");
  if (p.pattern < 0 || p.pattern > 17)
    c.fail("params.pattern", "unknown pattern index " + std::to_string(p.pattern));
  p.var = lib::clamp01(c.f2("pattern_specific")[0]);
  p.input_count = lib::grid_param(c, "pattern_input_number", 1, 6);
  p.input_cycle = c.i("pattern_input_distribution") == 1;
  const int filtering = c.i("image_input_filtering");
  p.nearest = filtering == lib::kFilterNearest;
  p.mipmap = filtering == lib::kFilterMipmap && p.pattern == lib::kImage;
  p.rot_quarter = c.i("pattern_rotation") & 3;
  p.rot90_random = lib::clamp01(c.f("pattern_rotation_random"));
  p.quincunx = c.b("pattern_quincunx_flip");
  p.sym_random = lib::clamp01(c.f("pattern_symmetry_random"));
  p.sym_mode = c.i("pattern_symmetry_random_mode");
  p.size_mode = c.i("size_mode");
  if (p.size_mode < 0 || p.size_mode > 4) c.fail("params.size_mode", "unknown size mode");
  p.middle = c.f2("middle_size");
  p.interstice = c.f4("interstice");
  p.size_scale = c.f2("pattern_size");
  p.size_abs = c.f2("pattern_size_absolute");
  p.size_px = c.f2("pattern_size_pixel");
  p.size_random = c.f2("pattern_size_random");
  p.scale = c.f("scale");
  p.scale_random = lib::clamp01(c.f("scale_random"));
  p.offset = c.f("position_offset");
  p.offset_random = c.f("position_offset_random");
  p.vertical_offset = c.b("vertical_offset");
  p.pos_random = c.f2("position_random");
  p.global_offset = c.f2("global_offset");
  p.rotation = c.f("rotation");
  p.rotation_random = c.f("rotation_random");
  p.lum_by_number = c.b("luminance_by_number");
  p.lum_by_scale = c.b("luminance_by_scale");
  p.checker_mask = c.b("checker_mask");
  p.h_mask = c.b("horizontal_mask");
  p.v_mask = c.b("vertical_mask");
  p.random_mask = lib::clamp01(c.f("random_mask"));
  p.invert_mask = c.b("invert_mask");
  p.opacity = c.f("global_opacity");
  p.res = std::min(c.width, c.height);
  for (float v :
       {p.scale, p.offset, p.offset_random, p.rotation, p.rotation_random, p.pos_random[0],
        p.pos_random[1], p.global_offset[0], p.global_offset[1], p.size_scale[0], p.size_scale[1],
        p.size_abs[0], p.size_abs[1], p.size_px[0], p.size_px[1], p.opacity})
    if (!std::isfinite(v))
      c.fail("params", std::string(node) + " parameters must be finite numbers");

  const uint32_t seed = c.seed;
  auto st = [&](uint64_t salt) { return lib::stream(seed, salt); };
  p.s_pos_x = st(51);
  p.s_pos_y = st(52);
  p.s_rot = st(53);
  p.s_rot90 = st(54);
  p.s_rot90k = st(55);
  p.s_sym = st(56);
  p.s_symk = st(57);
  p.s_lum = st(58);
  p.s_size_x = st(59);
  p.s_size_y = st(60);
  p.s_int_x = st(61);
  p.s_int_y = st(62);
  p.s_mask = st(63);
  p.s_input = st(64);
  // Scale and row offsets have seeds of their own (so they can be varied independently).
  p.s_scale = lib::stream(seed ^ static_cast<uint32_t>(c.i("scale_random_seed")) * 2654435761u, 65);
  p.s_row = lib::stream(seed ^ static_cast<uint32_t>(c.i("offset_random_seed")) * 2246822519u, 66);
  return p;
}

// The per-tile draws of one execution and how far (in cells) a stamp can reach from its cell.
class TileLayout {
 public:
  TileLayout(const TileParams& p, ThreadPool& pool) : p_(p) {
    // Reach: half the largest extent (times sqrt 2 for rotation) plus jitter and offsets.
    // Offsets along the line are handled exactly in visit().
    const float cw = 1.f / p.nx, ch = 1.f / p.ny;
    float max_sx, max_sy;
    switch (p.size_mode) {
      case kInterstice:
        max_sx = cw;
        max_sy = ch;
        break;
      case kScale:
        max_sx = cw * std::abs(p.size_scale[0]);
        max_sy = ch * std::abs(p.size_scale[1]);
        break;
      case kScaleSquare:
        max_sx = std::min(cw, ch) * std::abs(p.size_scale[0]);
        max_sy = std::min(cw, ch) * std::abs(p.size_scale[1]);
        break;
      case kAbsolute:
        max_sx = std::abs(p.size_abs[0]);
        max_sy = std::abs(p.size_abs[1]);
        break;
      default:
        max_sx = std::abs(p.size_px[0]) / p.res;
        max_sy = std::abs(p.size_px[1]) / p.res;
        break;
    }
    const float mid =
        2.f * std::max({p.middle[0], 1.f - p.middle[0], p.middle[1], 1.f - p.middle[1]});
    const float ext = 0.5f * std::max(max_sx, max_sy) * std::abs(p.scale) * mid * 1.4143f;
    reach_x_ = std::min(ext / cw + std::abs(p.pos_random[0]) + 1.f, static_cast<float>(p.nx) + 1.f);
    reach_y_ = std::min(ext / ch + std::abs(p.pos_random[1]) + 1.f, static_cast<float>(p.ny) + 1.f);
    line_reach_ = std::abs(p.offset_random) + 1.f;
    tiles_.resize(static_cast<size_t>(p.nx) * p.ny);
    parallel_rows(pool, p.ny, [&](int j0, int j1) {
      for (int j = j0; j < j1; ++j)
        for (int i = 0; i < p.nx; ++i)
          tiles_[static_cast<size_t>(j) * p.nx + i] = make_tile(p, i, j);
    });
  }

  // Calls fn(tile, qx, qy) for every visible tile whose stamp covers UV (u, v), with (qx, qy)
  // the pixel in the tile's pattern space [-1, 1]² (mirrors applied), in row-major tile order.
  template <class Fn>
  void visit(float u, float v, Fn&& fn) const {
    const TileParams& p = p_;
    const float cw = 1.f / p.nx, ch = 1.f / p.ny;
    // Visit lines (rows, or columns with vertical offset) around the pixel, then the cells
    // along each line around the pixel once that line's offset is undone.
    const float cx = (u - p.global_offset[0]) * p.nx, cy = (v - p.global_offset[1]) * p.ny;
    const bool vert = p.vertical_offset;
    const float cross = vert ? cx : cy, along = vert ? cy : cx;
    const int n_cross = vert ? p.nx : p.ny, n_along = vert ? p.ny : p.nx;
    const float r_cross = vert ? reach_x_ : reach_y_,
                r_along = (vert ? reach_y_ : reach_x_) + line_reach_;
    const int l0 = static_cast<int>(std::floor(cross - r_cross));
    const int l1 = static_cast<int>(std::floor(cross + r_cross));
    for (int l = l0; l <= l1; ++l) {
      const int lw = lib::wrap(l, n_cross);
      const float a = along - static_cast<float>(lw) * p.offset;
      const int a0 = static_cast<int>(std::floor(a - r_along));
      const int a1 = static_cast<int>(std::floor(a + r_along));
      for (int k = a0; k <= a1; ++k) {
        const int kw = lib::wrap(k, n_along);
        const int iw = vert ? lw : kw, jw = vert ? kw : lw;
        const Tile& t = tiles_[static_cast<size_t>(jw) * p.nx + iw];
        if (!t.visible) continue;
        // This visit is the tile's copy shifted by whole image periods: its cell corner is
        // (i, j) unwrapped, and the centre offset inside the cell was drawn for (iw, jw).
        const float i_un = static_cast<float>(vert ? l : k),
                    j_un = static_cast<float>(vert ? k : l);
        const float du = u - (i_un * cw + t.cu), dv = v - (j_un * ch + t.cv);
        // Into pattern space: undo the rotation, then the size.
        float qx = (t.ca * du + t.sa * dv) / t.hx;
        float qy = (-t.sa * du + t.ca * dv) / t.hy;
        if (std::abs(qx) >= 1.f || std::abs(qy) >= 1.f) continue;
        if (t.flip_x) qx = -qx;
        if (t.flip_y) qy = -qy;
        fn(t, qx, qy);
      }
    }
  }

  // Profile of a built-in pattern for tile t at pattern-space (qx, qy), antialiased over one
  // pixel of width px_uv.
  float shape(const Tile& t, float qx, float qy, float px_uv) const {
    return lib::pattern_profile(p_.pattern, qx, qy, p_.var, px_uv / std::max(t.hx, t.hy));
  }

 private:
  TileParams p_;
  std::vector<Tile> tiles_;
  float reach_x_ = 1.f, reach_y_ = 1.f, line_reach_ = 1.f;
};

}  // namespace mm::tilegen
