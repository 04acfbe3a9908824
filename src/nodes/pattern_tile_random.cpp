// Library Tile Random (grayscale and colour): an X x Y grid whose rows slide (offset, random
// offset) and whose cells are split at random into smaller rectangles (split mode, threshold,
// multiplier); every rectangle holds one pattern, fitted to it minus an interstice, with random
// size, scale, rotation, position, mirror and luminance or colour, parametrised by the
// rectangle's area or size. Each pixel belongs to exactly one rectangle, so stamps never
// overlap (they are clipped to their rectangle unless the constraints shrink them to fit).
#include <algorithm>
#include <cmath>
#include <string>

#include "core/sampling.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/pattern_stamp_mip.h"

namespace mm {
namespace {

using lib::clamp01;
using lib::kTau;

enum SplitMode { kNone = 0, kAuto = 1, kAutoHorizontal = 2, kAutoVertical = 3, kRandomHV = 4 };
enum Rotation90 { kRandomHorizontal = 4, kRandomVertical = 5 };
enum ColorParam { kParamNone = 0, kParamArea = 1, kParamSizeX = 2, kParamSizeY = 3 };

struct TileRandom {
  int nx = 10, ny = 10;
  int pattern = lib::kBrick;
  float var = 0.2f, var_random = 0.f;
  bool nearest = false;
  bool mipmap = false;  // image_input_filtering bilinear_mipmap (with an image pattern)
  int rot90 = 0;
  float sym_random = 0.f;
  int sym_mode = 0;
  int split_mode = kAuto;
  float split_threshold = 0.5f;
  int split_depth = 1;
  Float2 size_random{0, 0};
  int interstice_mode = 0;
  float interstice = 0.f;
  float scale = 1.f, scale_random = 0.f, rotation = 0.f, rotation_random = 0.f;
  bool rotation_constraint = false;
  float offset = 0.f, offset_random = 0.f, position_random = 0.f;
  bool position_constraint = false;
  float color_random = 0.f;
  int color_param = kParamNone;
  float color_param_intensity = 1.f;
  float mask_random = 0.f;
  bool mask_invert = false;
  uint64_t s_row, s_split, s_dir, s_size_x, s_size_y, s_scale, s_rot, s_rot90, s_pos_x, s_pos_y,
      s_sym, s_symk, s_var, s_mask, s_lum, s_r, s_g, s_b;

  // Draw for the rectangle `leaf` (a path code: 1, then one bit per split) of cell (i, j).
  float rnd(uint64_t s, int i, int j, uint32_t leaf) const {
    return lib::rnd(s ^ (0x9e3779b97f4a7c15ULL * leaf), i, j);
  }
};

// What the pixel sees: its rectangle's stamp profile, the luminance factor and the rectangle's
// random draws for colour.
struct Hit {
  float prof = 0.f;  // pattern value (0 outside the stamp or in a masked rectangle)
  float qx = 0.f, qy = 0.f;
  float hx = 1.f, hy = 1.f, ca = 1.f, sa = 0.f;  // the stamp: half-size (UV) and rotation
  bool inside = false;
  float factor = 1.f;  // colour parametrisation factor
  float r[4] = {0, 0, 0, 0};
};

TileRandom read(NodeContext& c, const char* node) {
  TileRandom p;
  p.nx = lib::grid_param(c, "x_amount", 1, 1024);
  p.ny = lib::grid_param(c, "y_amount", 1, 1024);
  p.pattern = c.i("pattern");
  if (p.pattern < 0 || p.pattern > 17)
    c.fail("params.pattern", "unknown pattern index " + std::to_string(p.pattern));
  p.var = clamp01(c.f("pattern_specific"));
  p.var_random = clamp01(c.f("pattern_specific_random"));
  const int filtering = c.i("image_input_filtering");
  p.nearest = filtering == lib::kFilterNearest;
  p.mipmap = filtering == lib::kFilterMipmap && p.pattern == lib::kImage;
  p.rot90 = c.i("pattern_rotation");
  if (p.rot90 < 0 || p.rot90 > 5) c.fail("params.pattern_rotation", "unknown pattern rotation");
  p.sym_random = clamp01(c.f("pattern_symmetry_random"));
  p.sym_mode = c.i("pattern_symmetry_random_mode");
  p.split_mode = c.i("split_mode");
  if (p.split_mode < 0 || p.split_mode > 4) c.fail("params.split_mode", "unknown split mode");
  p.split_threshold = clamp01(c.f("split_threshold"));
  p.split_depth = lib::grid_param(c, "split_multiplier", 0, 10);
  p.size_random = c.f2("size_random");
  p.interstice_mode = c.i("interstice_mode");
  p.interstice = clamp01(c.f("interstice"));
  p.scale = c.f("scale");
  p.scale_random = clamp01(c.f("scale_random"));
  p.rotation = c.f("rotation");
  p.rotation_random = c.f("rotation_random");
  p.rotation_constraint = c.b("rotation_constraint");
  p.offset = c.f("offset");
  p.offset_random = c.f("offset_random");
  p.position_random = clamp01(c.f("position_random"));
  p.position_constraint = c.b("position_random_constraint");
  p.color_param = c.i("color_parametrization");
  if (p.color_param < 0 || p.color_param > 3)
    c.fail("params.color_parametrization", "unknown colour parametrisation");
  p.color_param_intensity = clamp01(c.f("color_parametrization_intensity"));
  p.mask_random = clamp01(c.f("mask_random"));
  p.mask_invert = c.b("mask_invert");
  for (float v : {p.scale, p.rotation, p.rotation_random, p.offset, p.offset_random,
                  p.size_random[0], p.size_random[1]})
    if (!std::isfinite(v))
      c.fail("params", std::string(node) + " parameters must be finite numbers");
  auto st = [&](uint64_t salt) { return lib::stream(c.seed, salt); };
  p.s_row = st(501);
  p.s_split = st(502);
  p.s_dir = st(503);
  p.s_size_x = st(504);
  p.s_size_y = st(505);
  p.s_scale = st(506);
  p.s_rot = st(507);
  p.s_rot90 = st(508);
  p.s_pos_x = st(509);
  p.s_pos_y = st(510);
  p.s_sym = st(511);
  p.s_symk = st(512);
  p.s_var = st(513);
  p.s_mask = st(514);
  p.s_lum = st(515);
  p.s_r = st(516);
  p.s_g = st(517);
  p.s_b = st(518);
  return p;
}

// The rectangle of (u, v) and its stamp. px_uv is one pixel in UV (antialiasing).
Hit locate(const TileRandom& p, float u, float v, float px_uv) {
  Hit hit;
  // Row, then the cell along the row once the row's slide is undone.
  const float cy = v * p.ny;
  const int j = static_cast<int>(std::floor(cy));
  const int jw = lib::wrap(j, p.ny);
  const float slide =
      static_cast<float>(jw) * p.offset + p.offset_random * (2.f * lib::rnd(p.s_row, jw) - 1.f);
  const float cx = u * p.nx - slide;
  const int i = static_cast<int>(std::floor(cx));
  const int iw = lib::wrap(i, p.nx);
  float lx = cx - static_cast<float>(i), ly = cy - static_cast<float>(j);

  // Split the cell: each round, the current rectangle splits with probability split_threshold,
  // across its longer side (auto), always vertically or horizontally, or at random (h+v).
  float x0 = 0.f, y0 = 0.f, w = 1.f, h = 1.f;
  uint32_t leaf = 1;
  int depth = 0;
  if (p.split_mode != kNone)
    for (; depth < p.split_depth; ++depth) {
      if (p.rnd(p.s_split, iw, jw, leaf) >= p.split_threshold) break;
      bool cut_x;                                // cut across x: left and right halves
      const float ww = w / p.nx, hh = h / p.ny;  // sides in UV
      switch (p.split_mode) {
        case kAutoHorizontal:
          cut_x = true;
          break;
        case kAutoVertical:
          cut_x = false;
          break;
        case kRandomHV:
          cut_x = p.rnd(p.s_dir, iw, jw, leaf) < 0.5f;
          break;
        default:
          cut_x = std::abs(ww - hh) < 1e-6f ? p.rnd(p.s_dir, iw, jw, leaf) < 0.5f : ww > hh;
          break;
      }
      if (cut_x) {
        w *= 0.5f;
        const bool right = lx >= x0 + w;
        if (right) x0 += w;
        leaf = leaf * 2 + (right ? 1 : 0);
      } else {
        h *= 0.5f;
        const bool low = ly >= y0 + h;
        if (low) y0 += h;
        leaf = leaf * 2 + (low ? 1 : 0);
      }
    }

  const bool masked = p.mask_random > 0.f && p.rnd(p.s_mask, iw, jw, leaf) < p.mask_random;
  if (masked != (p.mask_invert && p.mask_random > 0.f)) return hit;

  // Colour draws and parametrisation (area / width / height of the rectangle in cells).
  hit.r[0] = p.rnd(p.s_lum, iw, jw, leaf);
  hit.r[1] = p.rnd(p.s_r, iw, jw, leaf);
  hit.r[2] = p.rnd(p.s_g, iw, jw, leaf);
  hit.r[3] = p.rnd(p.s_b, iw, jw, leaf);
  const float param = p.color_param == kParamArea    ? w * h
                      : p.color_param == kParamSizeX ? w
                      : p.color_param == kParamSizeY ? h
                                                     : 1.f;
  hit.factor = 1.f - p.color_param_intensity * (1.f - param);

  // The stamp, in UV: the rectangle minus the interstice (relative to the smallest possible
  // rectangle or to the cell), random size and scale, jitter, rotation.
  const float cw = 1.f / p.nx, ch = 1.f / p.ny;
  const float ref = p.interstice_mode == 0 ? std::ldexp(1.f, -p.split_depth) : 1.f;
  const float gap_x = p.interstice * ref * cw, gap_y = p.interstice * ref * ch;
  float hx = std::max(0.5f * (w * cw - gap_x), 0.f), hy = std::max(0.5f * (h * ch - gap_y), 0.f);
  const float k = p.scale * (1.f - p.scale_random * p.rnd(p.s_scale, iw, jw, leaf));
  hx *= k * (1.f - clamp01(p.size_random[0]) * p.rnd(p.s_size_x, iw, jw, leaf));
  hy *= k * (1.f - clamp01(p.size_random[1]) * p.rnd(p.s_size_y, iw, jw, leaf));
  float jx = p.position_random * (2.f * p.rnd(p.s_pos_x, iw, jw, leaf) - 1.f);
  float jy = p.position_random * (2.f * p.rnd(p.s_pos_y, iw, jw, leaf) - 1.f);
  if (p.position_constraint) {
    // Shrink so the moved stamp stays inside its rectangle; the move then uses the room left.
    const float s = 1.f / (1.f + p.position_random);
    hx *= s;
    hy *= s;
  }
  const float room_x = 0.5f * w * cw - hx, room_y = 0.5f * h * ch - hy;
  const float ccx = (x0 + 0.5f * w) * cw + jx * (p.position_constraint ? room_x : 0.5f * w * cw);
  const float ccy = (y0 + 0.5f * h) * ch + jy * (p.position_constraint ? room_y : 0.5f * h * ch);
  float turns = p.rotation + p.rotation_random * (2.f * p.rnd(p.s_rot, iw, jw, leaf) - 1.f);
  const float q = p.rnd(p.s_rot90, iw, jw, leaf);
  if (p.rot90 <= 3)
    turns += 0.25f * static_cast<float>(p.rot90);
  else if (p.rot90 == kRandomHorizontal)
    turns += q < 0.5f ? 0.f : 0.5f;
  else
    turns += q < 0.5f ? 0.25f : 0.75f;
  const float ca = std::cos(kTau * turns), sa = std::sin(kTau * turns);
  if (p.rotation_constraint) {
    // Shrink so the turned stamp's bounding box fits the unturned one.
    const float bx = std::abs(ca) * hx + std::abs(sa) * hy,
                by = std::abs(sa) * hx + std::abs(ca) * hy;
    const float s = std::min(bx > 0.f ? hx / bx : 1.f, by > 0.f ? hy / by : 1.f);
    hx *= s;
    hy *= s;
  }
  if (!(hx > 1e-7f && hy > 1e-7f)) return hit;
  const float du = (lx - 0.f) * cw - ccx, dv = (ly - 0.f) * ch - ccy;
  float qx = (ca * du + sa * dv) / hx, qy = (-sa * du + ca * dv) / hy;
  if (std::abs(qx) >= 1.f || std::abs(qy) >= 1.f) return hit;
  if (p.sym_random > 0.f && p.rnd(p.s_sym, iw, jw, leaf) < p.sym_random) {
    const float m = p.rnd(p.s_symk, iw, jw, leaf);
    if (p.sym_mode == 1 || (p.sym_mode == 0 && m < 2.f / 3.f)) qx = -qx;
    if (p.sym_mode == 2 || (p.sym_mode == 0 && m >= 1.f / 3.f)) qy = -qy;
  }
  hit.inside = true;
  hit.qx = qx;
  hit.qy = qy;
  hit.hx = hx;
  hit.hy = hy;
  hit.ca = ca;
  hit.sa = sa;
  if (p.pattern != lib::kImage) {
    const float var = p.var * (1.f - p.var_random * p.rnd(p.s_var, iw, jw, leaf));
    hit.prof = lib::pattern_profile(p.pattern, qx, qy, var, px_uv / std::max(hx, hy));
  }
  return hit;
}

// The pattern input at the hit, with the node's filtering (the mip level from the stamp's size
// and rotation).
void sample_hit(const NodeContext& c, const TileRandom& p, const Image& img,
                const lib::StampMips& mips, const Hit& hit, float* smp) {
  const lib::MipPyramid* mip = mips.pyramid(0);
  const float lod = mip ? lib::stamp_lod(img, hit.hx, hit.hy, hit.ca, hit.sa,
                                         static_cast<float>(c.width), static_cast<float>(c.height))
                        : 0.f;
  lib::sample_stamp(img, p.nearest, hit.qx, hit.qy, smp, mip, lod);
}

void tile_random(NodeContext& c) {
  const TileRandom p = read(c, "tile_random");
  const float color = c.f("pattern_color"), color_random = clamp01(c.f("pattern_color_random"));
  const float bg_color = c.f("background_color");
  const int blend = c.i("blending_mode");
  if (blend < 0 || blend > 1) c.fail("params.blending_mode", "blending_mode must be add or max");
  if (!std::isfinite(color) || !std::isfinite(bg_color))
    c.fail("params", "tile_random parameters must be finite numbers");
  const Image* pattern_input = c.input("pattern_input");
  const Image* background = c.input("background_input");
  const float px_uv = lib::pixel_uv(c);
  const lib::StampMips mips(&pattern_input, 1, p.mipmap, c.pool);
  lib::generate(c, [&](float u, float v) {
    const float bg = background ? sample_nearest(*background, u, v)[0] : bg_color;
    const Hit hit = locate(p, u, v, px_uv);
    if (!hit.inside) return clamp01(bg);
    float prof = hit.prof;
    if (p.pattern == lib::kImage) {
      if (!pattern_input) return clamp01(bg);
      float smp[4];
      sample_hit(c, p, *pattern_input, mips, hit, smp);
      prof = smp[0];
    }
    float lum = color * hit.factor;
    lum += (hit.r[0] - lum) * color_random;
    const float s = prof * lum;
    return clamp01(blend == 1 ? std::max(bg, s) : bg + s);
  });
}

void tile_random_color(NodeContext& c) {
  const TileRandom p = read(c, "tile_random_color");
  const Float4 color = c.f4("pattern_color"), bg_color = c.f4("background_color");
  const float color_random = clamp01(c.f("pattern_color_random"));
  const int blend = c.i("blending_mode");
  if (blend < 0 || blend > 1) c.fail("params.blending_mode", "blending_mode must be add or max");
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(color[k]) || !std::isfinite(bg_color[k]))
      c.fail("params", "tile_random_color parameters must be finite numbers");
  const Image* pattern_input = c.input("pattern_input");
  const Image* background = c.input("background_input");
  const float px_uv = lib::pixel_uv(c);
  const lib::StampMips mips(&pattern_input, 1, p.mipmap, c.pool);
  lib::generate_rgba(c, [&](float u, float v, float* res) {
    std::copy_n(&bg_color[0], 4, res);
    if (background) std::copy_n(sample_nearest(*background, u, v), 4, res);
    const Hit hit = locate(p, u, v, px_uv);
    float smp[4] = {hit.prof, hit.prof, hit.prof, hit.prof};
    bool draw = hit.inside;
    if (draw && p.pattern == lib::kImage) {
      if (pattern_input)
        sample_hit(c, p, *pattern_input, mips, hit, smp);
      else
        draw = false;
    }
    if (draw)
      for (int k = 0; k < 4; ++k) {
        // RGB: colour x parametrisation, each channel pulled toward its own random value.
        float l = color[k];
        if (k < 3) {
          l *= hit.factor;
          l += (hit.r[k + 1] - l) * color_random;
        }
        const float s = smp[k] * l;
        res[k] = blend == 1 ? std::max(res[k], s) : res[k] + s;
      }
    for (int k = 0; k < 4; ++k) res[k] = clamp01(res[k]);
  });
}

}  // namespace

void register_pattern_tile_random_nodes(NodeRegistry& r) {
  r.add("tile_random", tile_random);
  r.add("tile_random_color", tile_random_color);
}

}  // namespace mm
