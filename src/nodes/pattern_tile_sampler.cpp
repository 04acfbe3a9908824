// Library Tile Sampler (grayscale and colour): the Tile Generator's X × Y grid of built-in
// patterns or pattern inputs, plus per-tile parameters read from maps (scale, displacement,
// rotation, vector, colour, mask, pattern distribution), each blended in by its own
// multiplier. Tiles are scattered in rendering order: each tile's rotated bounding box is
// rasterised (with copies one period away where it crosses the border, so the result tiles),
// which keeps the order-dependent alpha blend of the colour variant exact and lets maps move
// tiles arbitrarily far.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/sampling.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/pattern_stamp_mip.h"

namespace mm {
namespace {

using lib::kTau;

enum SizeMode { kSizeNone = 0, kSizeScale = 1, kSizeSquare = 2, kSizeAbsolute = 3, kSizePixel = 4 };
enum OffsetType { kXAlt = 0, kYAlt = 1, kXGlobal = 2, kYGlobal = 3 };
enum ColorParam {
  kParamInput = 0,
  kParamScale = 1,
  kParamRow = 2,
  kParamColumn = 3,
  kParamNumber = 4,
  kParamCenter = 5,        // colour only: (u, v, 0)
  kParamCenterRadius = 6,  // colour only: (u, v, bounding-sphere radius)
};

struct SamplerParams {
  bool color = false;  // colour variant
  int nx = 16, ny = 16;
  int pattern = lib::kSquare;
  int input_count = 1;
  int distribution = 0;  // random, cycle, map
  bool nearest = false;
  float var = 0.f, var_random = 0.f;
  int rot_quarter = 0;
  float rot90_random = 0.f;
  float sym_random = 0.f;
  int sym_mode = 0;
  int size_mode = kSizeScale;
  Float2 size{1, 1}, size_abs{0.1f, 0.1f}, size_px{1, 1}, size_random{0, 0};
  float scale = 0.8f, scale_random = 0.f, scale_map = 0.f, scale_vector = 0.f;
  int scale_affect = 0;  // both, x, y
  float pos_random = 0.f, offset = 0.f;
  int offset_type = kXAlt;
  Float2 global_offset{0, 0};
  float disp_intensity = 0.f, disp_angle = 0.f, vector_disp = 0.f;
  float rotation = 0.f, rotation_random = 0.f, rotation_map = 0.f, rotation_vector = 0.f;
  float mask_threshold = 0.f;
  bool mask_map_invert = false, mask_bbox = false;
  float mask_random = 0.f;
  bool mask_invert = false;
  bool mipmap = false;            // bilinear_mipmap filtering of the pattern inputs
  int blend = 1;                  // gray: add_sub, max; colour: add_sub, alpha_blend
  Float4 tile_color{1, 1, 1, 1};  // gray uses [0]
  Float4 background{0, 0, 0, 1};  // background colour; gray uses [0]
  float color_random = 0.f;
  int color_param = kParamInput;
  float color_param_mult = 0.f;
  int color_affect = 0;  // colour: rgb+alpha, rgb, alpha
  float opacity = 1.f;
  bool reverse = false;
  int res = 128;
  uint64_t s_pos_a, s_pos_r, s_rot, s_rot90, s_rot90k, s_sym, s_symk, s_col, s_size_x, s_size_y,
      s_scale, s_mask, s_input, s_var;
};

struct Maps {
  const Image *scale = nullptr, *disp = nullptr, *rot = nullptr, *vec = nullptr, *col = nullptr,
              *mask = nullptr, *dist = nullptr;
};

// One tile, ready to draw: everything that does not depend on the pixel.
struct Stamp {
  float cu, cv;  // centre in UV (not wrapped)
  float hx, hy;  // half-size in UV
  float ca, sa;  // rotation
  float ex, ey;  // half extents of the rotated bounding box
  bool flip_x, flip_y;
  float col[4];  // tile colour (gray: col[0]); alpha is the coverage factor
  float var;     // pattern-specific value
  int input;     // pattern input index
};

float map_at(const Image* m, float u, float v, float fallback) {
  return m ? sample_nearest(*m, u, v)[0] : fallback;
}

// Lerp of 1 toward `t` by `mult`: a map's effect blended in.
float blend_in(float t, float mult) {
  return 1.f + (t - 1.f) * mult;
}

// ---- Reading the node ----

// The placement parameters (grid, pattern choice, size, scale, position, displacement, rotation,
// masks), each unknown enum value a user error naming its field.
void read_placement_params(NodeContext& c, SamplerParams& p) {
  p.nx = lib::grid_param(c, "x_amount", 1, 1024);
  p.ny = lib::grid_param(c, "y_amount", 1, 1024);
  p.pattern = c.i("pattern");
  if (p.pattern < 0 || p.pattern > 17)
    c.fail("params.pattern", "unknown pattern index " + std::to_string(p.pattern));
  p.input_count = lib::grid_param(c, "pattern_input_number", 1, 6);
  p.distribution = c.i("pattern_input_distribution");
  if (p.distribution < 0 || p.distribution > 2)
    c.fail("params.pattern_input_distribution", "must be random, cycle or map");
  const int filtering = c.i("pattern_input_filtering");
  p.nearest = filtering == lib::kFilterNearest;
  p.mipmap = filtering == lib::kFilterMipmap;
  p.var = lib::clamp01(c.f("pattern_specific"));
  p.var_random = lib::clamp01(c.f("pattern_specific_random"));
  p.rot_quarter = c.i("pattern_rotation") & 3;
  p.rot90_random = lib::clamp01(c.f("pattern_rotation_random"));
  p.sym_random = lib::clamp01(c.f("pattern_symmetry_random"));
  p.sym_mode = std::clamp(c.i("pattern_symmetry_random_mode"), 0, 2);
  p.size_mode = c.i("size_mode");
  if (p.size_mode < 0 || p.size_mode > 4) c.fail("params.size_mode", "unknown size mode");
  p.size = c.f2("size");
  p.size_abs = c.f2("size_absolute");
  p.size_px = c.f2("size_pixel");
  p.size_random = c.f2("size_random");
  for (int k = 0; k < 2; ++k) p.size_random[k] = lib::clamp01(p.size_random[k]);
  p.scale = c.f("scale");
  p.scale_random = lib::clamp01(c.f("scale_random"));
  p.scale_map = c.f("scale_map_multiplier");
  p.scale_vector = c.f("scale_vector_map_multiplier");
  p.scale_affect = std::clamp(c.i("scale_parametrization_affect"), 0, 2);
  p.pos_random = c.f("position_random");
  p.offset = c.f("offset");
  p.offset_type = c.i("offset_type");
  if (p.offset_type < 0 || p.offset_type > 3)
    c.fail("params.offset_type", "offset_type must be x_alt, y_alt, x_global or y_global");
  p.global_offset = c.f2("global_offset");
  p.disp_intensity = c.f("displacement_map_intensity");
  p.disp_angle = c.f("displacement_angle");
  p.vector_disp = c.f("vector_map_displacement");
  p.rotation = c.f("rotation");
  p.rotation_random = c.f("rotation_random");
  p.rotation_map = c.f("rotation_map_multiplier");
  p.rotation_vector = c.f("rotation_vector_map_multiplier");
  p.mask_threshold = c.f("mask_map_threshold");
  p.mask_map_invert = c.b("mask_map_invert");
  p.mask_bbox = c.i("mask_map_sampling_technique") == 1;
  p.mask_random = lib::clamp01(c.f("mask_random"));
  p.mask_invert = c.b("mask_invert");
}

// The blending and colour parameters, which differ between the gray and the colour variant
// (the colour variant has RGBA colours, more parametrisation modes and no global opacity).
void read_color_params(NodeContext& c, SamplerParams& p) {
  p.blend = c.i("blending_mode");
  if (p.blend < 0 || p.blend > 1)
    c.fail("params.blending_mode", p.color ? "blending_mode must be add_sub or alpha_blend"
                                           : "blending_mode must be add_sub or max");
  if (p.color) {
    p.tile_color = c.f4("color");
    p.background = c.f4("background_color");
    p.color_affect = std::clamp(c.i("color_parametrization_affect"), 0, 2);
  } else {
    p.tile_color = Float4{c.f("color"), 0.f, 0.f, 1.f};
    p.background[0] = c.f("background_color");
    p.opacity = c.f("global_opacity");
  }
  p.color_random = lib::clamp01(c.f("color_random"));
  p.color_param = c.i("color_parametrization_mode");
  if (p.color_param < 0 || p.color_param > (p.color ? 6 : 4))
    c.fail("params.color_parametrization_mode", "unknown colour parametrisation mode");
  p.color_param_mult = c.f("color_parametrization_multiplier");
  p.reverse = c.b("reverse_rendering_order");
}

// Non-finite numbers would spread NaN through every tile they touch, and a tile larger than 64
// images would only repeat itself while the draws multiply: both are refused.
void check_numbers(NodeContext& c, const SamplerParams& p) {
  for (float v : {p.scale,
                  p.pos_random,
                  p.offset,
                  p.global_offset[0],
                  p.global_offset[1],
                  p.disp_intensity,
                  p.disp_angle,
                  p.vector_disp,
                  p.rotation,
                  p.rotation_random,
                  p.rotation_map,
                  p.rotation_vector,
                  p.scale_map,
                  p.scale_vector,
                  p.size[0],
                  p.size[1],
                  p.size_abs[0],
                  p.size_abs[1],
                  p.size_px[0],
                  p.size_px[1],
                  p.mask_threshold,
                  p.color_param_mult,
                  p.opacity,
                  p.tile_color[0],
                  p.tile_color[1],
                  p.tile_color[2],
                  p.tile_color[3],
                  p.background[0],
                  p.background[1],
                  p.background[2],
                  p.background[3]})
    if (!std::isfinite(v))
      c.fail("params", std::string(p.color ? "tile_sampler_color" : "tile_sampler") +
                           " parameters must be finite numbers");
  if (std::abs(p.scale) > 64.f) c.fail("params.scale", "scale must be between -64 and 64");
}

// One independent random stream per per-tile draw, from the node's seed.
void seed_streams(SamplerParams& p, uint32_t seed) {
  auto st = [&](uint64_t salt) { return lib::stream(seed, salt); };
  p.s_pos_a = st(201);
  p.s_pos_r = st(202);
  p.s_rot = st(203);
  p.s_rot90 = st(204);
  p.s_rot90k = st(205);
  p.s_sym = st(206);
  p.s_symk = st(207);
  p.s_col = st(208);
  p.s_size_x = st(209);
  p.s_size_y = st(210);
  p.s_scale = st(211);
  p.s_mask = st(212);
  p.s_input = st(213);
  p.s_var = st(214);
}

// Everything the tiles share, read and checked once.
SamplerParams read_params(NodeContext& c, bool color) {
  SamplerParams p;
  p.color = color;
  read_placement_params(c, p);
  read_color_params(c, p);
  p.res = std::min(c.width, c.height);
  check_numbers(c, p);
  seed_streams(p, c.seed);
  return p;
}

// The node's images: the parameter maps, the pattern inputs and the background (null when not
// connected).
struct SamplerInputs {
  Maps maps;
  const Image* patterns[6];
  const Image* background = nullptr;
};

SamplerInputs read_inputs(NodeContext& c) {
  SamplerInputs in;
  in.maps.scale = c.input("scale_map_input");
  in.maps.disp = c.input("displacement_map_input");
  in.maps.rot = c.input("rotation_map_input");
  in.maps.vec = c.input("vector_map_input");
  in.maps.col = c.input("color_map_input");
  in.maps.mask = c.input("mask_map_input");
  in.maps.dist = c.input("pattern_distribution_map_input");
  in.patterns[0] = c.input("pattern_input");
  for (int k = 1; k < 6; ++k) in.patterns[k] = c.input("pattern_input_" + std::to_string(k + 1));
  in.background = c.input("background_input");
  return in;
}

// ---- Placing one tile ----

// The vector map at a tile's grid position: its red and green (0.5 without a map) and the
// vector they encode in [-1, 1].
struct VectorTap {
  float vx = 0.f, vy = 0.f, vr = 0.5f, vg = 0.5f;
};

VectorTap read_vector(const Maps& maps, float mu, float mv) {
  VectorTap t;
  if (maps.vec) {
    const float* s = sample_nearest(*maps.vec, mu, mv);
    t.vr = s[0];
    t.vg = s[1];
    t.vx = 2.f * t.vr - 1.f;
    t.vy = 2.f * t.vg - 1.f;
  }
  return t;
}

// A tile's place on the grid: the cell centre, the row / column offset, a random shift (a
// random direction, a random radius up to position_random / max(X, Y)), the global offset.
Float2 grid_position(const SamplerParams& p, int i, int j) {
  const float cw = 1.f / static_cast<float>(p.nx), ch = 1.f / static_cast<float>(p.ny);
  float cu = (static_cast<float>(i) + 0.5f) * cw, cv = (static_cast<float>(j) + 0.5f) * ch;
  switch (p.offset_type) {
    case kXAlt:
      if (j & 1) cu += p.offset * cw;
      break;
    case kYAlt:
      if (i & 1) cv += p.offset * ch;
      break;
    case kXGlobal:
      cu += static_cast<float>(j) * p.offset * cw;
      break;
    default:
      cv += static_cast<float>(i) * p.offset * ch;
      break;
  }
  if (p.pos_random != 0.f) {
    const float a = kTau * lib::rnd(p.s_pos_a, i, j);
    const float r =
        p.pos_random * lib::rnd(p.s_pos_r, i, j) / static_cast<float>(std::max(p.nx, p.ny));
    cu += r * std::cos(a);
    cv += r * std::sin(a);
  }
  return {cu + p.global_offset[0], cv + p.global_offset[1]};
}

// The centre moved from the grid position (mu, mv) by the displacement map (along
// displacement_angle) and by the vector map.
Float2 displaced(const SamplerParams& p, const Maps& maps, const VectorTap& vec, float mu,
                 float mv) {
  float cu = mu, cv = mv;
  if (maps.disp && p.disp_intensity != 0.f) {
    const float d = p.disp_intensity * map_at(maps.disp, mu, mv, 0.f);
    cu += d * std::cos(kTau * p.disp_angle);
    cv += d * std::sin(kTau * p.disp_angle);
  }
  if (maps.vec && p.vector_disp != 0.f) {
    cu += p.vector_disp * vec.vx;
    cv += p.vector_disp * vec.vy;
  }
  return {cu, cv};
}

// The random mask (inverted if asked) hides the tile.
bool random_mask_hides(const SamplerParams& p, int i, int j) {
  if (!(p.mask_random > 0.f)) return false;
  const bool hide = lib::rnd(p.s_mask, i, j) < p.mask_random;
  return p.mask_invert ? !hide : hide;
}

// A tile's half-size in UV, with its random scale factor (which the colour parametrisation may
// show).
struct TileSize {
  float hx, hy;
  float scale_factor;
};

// The size mode's pattern size (the cell with mode "none"), times the scale and its random
// parts, then the scale and vector maps on the axes scale_parametrization_affect names.
TileSize tile_size(const SamplerParams& p, const Maps& maps, const VectorTap& vec, int i, int j,
                   float mu, float mv) {
  const float cw = 1.f / static_cast<float>(p.nx), ch = 1.f / static_cast<float>(p.ny);
  float sx = cw, sy = ch;
  if (p.size_mode != kSizeNone) {
    const Float2 s =
        lib::cell_pattern_size(p.size_mode, cw, ch, p.size, p.size_abs, p.size_px, p.res);
    sx = s[0];
    sy = s[1];
  }
  const float scale_factor = 1.f - p.scale_random * lib::rnd(p.s_scale, i, j);
  sx *= p.scale * scale_factor * (1.f - p.size_random[0] * lib::rnd(p.s_size_x, i, j));
  sy *= p.scale * scale_factor * (1.f - p.size_random[1] * lib::rnd(p.s_size_y, i, j));
  float map_scale_x = 1.f, map_scale_y = 1.f;
  if (maps.scale && p.scale_map != 0.f) {
    const float k = blend_in(map_at(maps.scale, mu, mv, 1.f), p.scale_map);
    map_scale_x *= k;
    map_scale_y *= k;
  }
  if (maps.vec && p.scale_vector != 0.f) {
    map_scale_x *= blend_in(vec.vr, p.scale_vector);
    map_scale_y *= blend_in(vec.vg, p.scale_vector);
  }
  if (p.scale_affect != 2) sx *= map_scale_x;
  if (p.scale_affect != 1) sy *= map_scale_y;
  return {0.5f * std::abs(sx), 0.5f * std::abs(sy), scale_factor};
}

// Rotation in turns: free, random (±), from the rotation map and the vector map's direction;
// quarter turns global and random.
float tile_turns(const SamplerParams& p, const Maps& maps, const VectorTap& vec, int i, int j,
                 float mu, float mv) {
  float turns = p.rotation + (2.f * lib::rnd(p.s_rot, i, j) - 1.f) * p.rotation_random;
  if (maps.rot) turns += p.rotation_map * map_at(maps.rot, mu, mv, 0.f);
  if (maps.vec && p.rotation_vector != 0.f && (vec.vx != 0.f || vec.vy != 0.f))
    turns += p.rotation_vector * std::atan2(vec.vy, vec.vx) / kTau;
  turns += 0.25f * static_cast<float>(p.rot_quarter);
  if (p.rot90_random > 0.f && lib::rnd(p.s_rot90, i, j) < p.rot90_random)
    turns += 0.25f * static_cast<float>(1 + static_cast<int>(lib::rnd(p.s_rot90k, i, j) * 3.f));
  return turns;
}

// The mask map shows the tile where it (inverted if asked) exceeds the threshold: at the grid
// position, or there and at every corner of the bounding box (the whole tile must be inside).
bool mask_map_shows(const SamplerParams& p, const Maps& maps, const Stamp& s, float mu, float mv) {
  if (!maps.mask) return true;
  auto pass = [&](float u, float v) {
    float m = map_at(maps.mask, u, v, 1.f);
    if (p.mask_map_invert) m = 1.f - m;
    return m > p.mask_threshold;
  };
  bool ok = pass(mu, mv);
  if (ok && p.mask_bbox)
    for (int k = 0; k < 4 && ok; ++k)
      ok = pass(s.cu + ((k & 1) ? s.ex : -s.ex), s.cv + ((k & 2) ? s.ey : -s.ey));
  return ok;
}

// Random mirroring: horizontal, vertical, or (mode "both") either or both, equally likely.
void random_symmetry(const SamplerParams& p, int i, int j, Stamp& s) {
  s.flip_x = s.flip_y = false;
  if (p.sym_random > 0.f && lib::rnd(p.s_sym, i, j) < p.sym_random) {
    const float k = lib::rnd(p.s_symk, i, j);
    if (p.sym_mode == 1)
      s.flip_x = true;
    else if (p.sym_mode == 2)
      s.flip_y = true;
    else {
      s.flip_x = k < 2.f / 3.f;
      s.flip_y = k >= 1.f / 3.f;
    }
  }
}

// What the colour parametrisation multiplies a tile's colour by (before its multiplier blends
// it in), per RGBA channel: the colour map, the random scale, the row, the column, the tile
// number, the centre (and the bounding-sphere radius).
void color_param_target(const SamplerParams& p, const Maps& maps, int i, int j, float mu, float mv,
                        float scale_factor, const Stamp& s, float t[4]) {
  const float nxm = static_cast<float>(std::max(p.nx - 1, 1));
  const float nym = static_cast<float>(std::max(p.ny - 1, 1));
  switch (p.color_param) {
    case kParamInput:
      if (maps.col) {
        const float* c = sample_nearest(*maps.col, mu, mv);
        for (int k = 0; k < maps.col->channels(); ++k) t[k] = c[k];
        if (maps.col->channels() == 1) t[1] = t[2] = t[0];
      }
      break;
    case kParamScale:
      t[0] = t[1] = t[2] = scale_factor;
      break;
    case kParamRow:
      t[0] = t[1] = t[2] = static_cast<float>(j) / nym;
      break;
    case kParamColumn:
      t[0] = t[1] = t[2] = static_cast<float>(i) / nxm;
      break;
    case kParamNumber:
      t[0] = t[1] = t[2] =
          static_cast<float>(j * p.nx + i) / static_cast<float>(std::max(p.nx * p.ny - 1, 1));
      break;
    case kParamCenter:
      t[0] = lib::fract(s.cu);
      t[1] = lib::fract(s.cv);
      t[2] = 0.f;
      break;
    default:
      t[0] = lib::fract(s.cu);
      t[1] = lib::fract(s.cv);
      t[2] = lib::clamp01(std::sqrt(s.hx * s.hx + s.hy * s.hy));
      break;
  }
}

// A tile's colour: the base colour pulled toward a random one, times the parametrisation
// (blended in by its multiplier, on the channels color_parametrization_affect names). Gray
// tiles keep alpha 1.
void tile_color(const SamplerParams& p, const Maps& maps, int i, int j, float mu, float mv,
                float scale_factor, Stamp& s) {
  for (int k = 0; k < 4; ++k) s.col[k] = p.tile_color[k];
  if (p.color_random > 0.f) {
    const int nk = p.color ? 3 : 1;
    for (int k = 0; k < nk; ++k) {
      const float r = lib::rnd(p.s_col ^ static_cast<uint64_t>(k * 0x9e37u), i, j);
      s.col[k] += (r - s.col[k]) * p.color_random;
    }
  }
  if (p.color_param_mult != 0.f) {
    float t[4] = {1.f, 1.f, 1.f, 1.f};
    color_param_target(p, maps, i, j, mu, mv, scale_factor, s, t);
    const bool rgb = !p.color || p.color_affect != 2;
    const bool alpha = p.color && p.color_affect != 1;
    if (rgb)
      for (int k = 0; k < 3; ++k) s.col[k] *= blend_in(t[k], p.color_param_mult);
    if (alpha) s.col[3] *= blend_in(t[3], p.color_param_mult);
  }
  if (!p.color) s.col[3] = 1.f;
}

// The pattern input a tile draws: by tile number (cycle), from the distribution map, or random.
int tile_input(const SamplerParams& p, const Maps& maps, int i, int j, float mu, float mv) {
  if (p.distribution == 1) return (j * p.nx + i) % p.input_count;
  if (p.distribution == 2 && maps.dist)
    return std::clamp(static_cast<int>(map_at(maps.dist, mu, mv, 0.f) * p.input_count), 0,
                      p.input_count - 1);
  return std::min(static_cast<int>(lib::rnd(p.s_input, i, j) * p.input_count), p.input_count - 1);
}

// Tile (i, j) placed: false when it is masked out or too small to draw. The maps are read
// (nearest) at the tile's grid position, before the maps displace it.
bool make_stamp(const SamplerParams& p, const Maps& maps, int i, int j, Stamp& s) {
  const Float2 grid = grid_position(p, i, j);
  const float mu = grid[0], mv = grid[1];
  const VectorTap vec = read_vector(maps, mu, mv);
  const Float2 centre = displaced(p, maps, vec, mu, mv);
  const bool hidden = random_mask_hides(p, i, j);
  const TileSize size = tile_size(p, maps, vec, i, j, mu, mv);
  s.hx = size.hx;
  s.hy = size.hy;
  if (!(s.hx > 1e-7f && s.hy > 1e-7f)) return false;
  const float turns = tile_turns(p, maps, vec, i, j, mu, mv);
  s.ca = std::cos(kTau * turns);
  s.sa = std::sin(kTau * turns);
  s.ex = std::abs(s.ca) * s.hx + std::abs(s.sa) * s.hy;
  s.ey = std::abs(s.sa) * s.hx + std::abs(s.ca) * s.hy;
  s.cu = centre[0];
  s.cv = centre[1];
  if (hidden || !mask_map_shows(p, maps, s, mu, mv)) return false;
  random_symmetry(p, i, j, s);
  s.var = lib::clamp01(p.var + p.var_random * lib::rnd(p.s_var, i, j));
  tile_color(p, maps, i, j, mu, mv, size.scale_factor, s);
  s.input = tile_input(p, maps, i, j, mu, mv);
  return true;
}

// ---- Placing all tiles ----

// Every tile placed (in parallel), then the ones drawn in rendering order: row-major, or
// reversed (the order matters to the alpha blend of the colour variant).
std::vector<Stamp> place_tiles(ThreadPool& pool, const SamplerParams& p, const Maps& maps) {
  const size_t n_tiles = static_cast<size_t>(p.nx) * p.ny;
  std::vector<Stamp> all(n_tiles);
  std::vector<char> ok(n_tiles, 0);
  parallel_rows(pool, p.ny, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < p.nx; ++i) {
        const size_t k = static_cast<size_t>(j) * p.nx + i;
        ok[k] = make_stamp(p, maps, i, j, all[k]) ? 1 : 0;
      }
  });
  std::vector<Stamp> stamps;
  stamps.reserve(n_tiles);
  for (size_t k = 0; k < n_tiles; ++k) {
    const size_t src = p.reverse ? n_tiles - 1 - k : k;
    if (ok[src] && p.pattern != lib::kNone) stamps.push_back(all[src]);
  }
  return stamps;
}

// One rasterisation of a stamp: the stamp shifted by whole periods, clipped to the image.
struct Draw {
  int stamp;
  float cu, cv;
  int x0, x1, y0, y1;  // pixel range, end exclusive
};

// Every copy of every stamp, shifted by whole periods, whose rotated box (with one pixel of
// margin) overlaps the w x h image: the copies across the border make the result tile.
std::vector<Draw> periodic_draws(const std::vector<Stamp>& stamps, int w, int h) {
  const float fw = static_cast<float>(w), fh = static_cast<float>(h);
  std::vector<Draw> draws;
  draws.reserve(stamps.size());
  for (size_t k = 0; k < stamps.size(); ++k) {
    const Stamp& s = stamps[k];
    const float ex = s.ex + 1.f / fw, ey = s.ey + 1.f / fh;
    const int ku0 = static_cast<int>(std::floor(s.cu - ex)),
              ku1 = static_cast<int>(std::floor(s.cu + ex));
    const int kv0 = static_cast<int>(std::floor(s.cv - ey)),
              kv1 = static_cast<int>(std::floor(s.cv + ey));
    for (int kv = kv0; kv <= kv1; ++kv)
      for (int ku = ku0; ku <= ku1; ++ku) {
        Draw d;
        d.stamp = static_cast<int>(k);
        d.cu = s.cu - static_cast<float>(ku);
        d.cv = s.cv - static_cast<float>(kv);
        d.x0 = std::max(0, static_cast<int>(std::floor((d.cu - ex) * fw)));
        d.x1 = std::min(w, static_cast<int>(std::ceil((d.cu + ex) * fw)) + 1);
        d.y0 = std::max(0, static_cast<int>(std::floor((d.cv - ey) * fh)));
        d.y1 = std::min(h, static_cast<int>(std::ceil((d.cv + ey) * fh)) + 1);
        if (d.x0 < d.x1 && d.y0 < d.y1) draws.push_back(d);
      }
  }
  return draws;
}

constexpr int kBand = 16;

// The draws reaching each band of kBand rows, in rendering order, so that a row only visits
// the draws that reach it.
std::vector<std::vector<int>> draws_by_band(const std::vector<Draw>& draws, int h) {
  const int n_bands = (h + kBand - 1) / kBand;
  std::vector<std::vector<int>> bands(static_cast<size_t>(n_bands));
  for (size_t k = 0; k < draws.size(); ++k)
    for (int b = draws[k].y0 / kBand; b <= (draws[k].y1 - 1) / kBand; ++b)
      bands[static_cast<size_t>(b)].push_back(static_cast<int>(k));
  return bands;
}

// ---- Compositing ----

// Draws the stamps over the background, one block of rows at a time. The sums of add_sub and
// the maximum of max are gathered apart from the background and merged at the end of the
// block; the colour variant's alpha blend depends on what lies below, so it goes straight onto
// the output, in rendering order.
class Compositor {
 public:
  Compositor(const SamplerParams& p, const SamplerInputs& in, const lib::StampMips& mips,
             const std::vector<Stamp>& stamps, const std::vector<Draw>& draws,
             const std::vector<std::vector<int>>& bands, float px_uv, Image& out)
      : p_(p),
        in_(in),
        mips_(mips),
        stamps_(stamps),
        draws_(draws),
        bands_(bands),
        px_uv_(px_uv),
        out_(out),
        w_(out.width()),
        h_(out.height()),
        nc_(out.channels()),
        fw_(static_cast<float>(w_)),
        fh_(static_cast<float>(h_)),
        max_blend_(!p.color && p.blend == 1),
        alpha_blend_(p.color && p.blend == 1) {}

  // Rows [y0, y1): background, then every draw that reaches them, then the merge.
  void rows(int y0, int y1) const {
    fill_background(y0, y1);
    std::vector<float> acc(static_cast<size_t>(y1 - y0) * w_ * nc_, 0.f);
    for (int band = y0 / kBand; band <= (y1 - 1) / kBand; ++band)
      for (int di : bands_[static_cast<size_t>(band)]) {
        const Draw& d = draws_[static_cast<size_t>(di)];
        const int ya = std::max({d.y0, y0, band * kBand}),
                  yb = std::min({d.y1, y1, (band + 1) * kBand});
        if (ya < yb) draw(d, ya, yb, y0, acc.data());
      }
    merge(y0, y1, acc.data());
  }

 private:
  const SamplerParams& p_;
  const SamplerInputs& in_;
  const lib::StampMips& mips_;
  const std::vector<Stamp>& stamps_;
  const std::vector<Draw>& draws_;
  const std::vector<std::vector<int>>& bands_;
  const float px_uv_;
  Image& out_;
  const int w_, h_, nc_;
  const float fw_, fh_;
  const bool max_blend_, alpha_blend_;

  // The background input (nearest), or the background colour.
  void fill_background(int y0, int y1) const {
    for (int y = y0; y < y1; ++y) {
      float* row = out_.row(y);
      for (int x = 0; x < w_; ++x) {
        const float u = (static_cast<float>(x) + 0.5f) / fw_,
                    v = (static_cast<float>(y) + 0.5f) / fh_;
        if (in_.background) {
          const float* b = sample_nearest(*in_.background, u, v);
          for (int k = 0; k < nc_; ++k) row[x * nc_ + k] = b[k];
        } else {
          for (int k = 0; k < nc_; ++k) row[x * nc_ + k] = p_.background[k];
        }
      }
    }
  }

  // Rows [ya, yb) of one draw; `acc` holds the block of rows from y0.
  void draw(const Draw& d, int ya, int yb, int y0, float* acc) const {
    const Stamp& s = stamps_[static_cast<size_t>(d.stamp)];
    const float aa = px_uv_ / std::max(s.hx, s.hy);
    const float ihx = 1.f / s.hx, ihy = 1.f / s.hy;
    const bool image = p_.pattern == lib::kImage;
    // Built-in patterns are evaluated half a pixel beyond their box so that their antialiased
    // edges fade out symmetrically; images stop at the box.
    const float lim = image ? 1.f : 1.f + 0.5f * aa;
    const Image* img = image ? in_.patterns[s.input] : nullptr;
    if (image && !img) return;
    const lib::MipPyramid* mip = img ? mips_.pyramid(s.input) : nullptr;
    const float lod = mip ? lib::stamp_lod(*img, s.hx, s.hy, s.ca, s.sa, fw_, fh_) : 0.f;
    for (int y = ya; y < yb; ++y) {
      const float dv = (static_cast<float>(y) + 0.5f) / fh_ - d.cv;
      float* orow = out_.row(y);
      float* arow = acc + static_cast<size_t>(y - y0) * w_ * nc_;
      for (int x = d.x0; x < d.x1; ++x) {
        const float du = (static_cast<float>(x) + 0.5f) / fw_ - d.cu;
        float qx = (s.ca * du + s.sa * dv) * ihx;
        float qy = (-s.sa * du + s.ca * dv) * ihy;
        if (std::abs(qx) >= lim || std::abs(qy) >= lim) continue;
        if (s.flip_x) qx = -qx;
        if (s.flip_y) qy = -qy;
        float val[4] = {1.f, 1.f, 1.f, 1.f};  // the pattern's colour: white for built-ins
        const float cover = img ? image_cover(*img, mip, lod, qx, qy, val)
                                : lib::pattern_profile(p_.pattern, qx, qy, s.var, aa);
        if (cover > 0.f) blend(s, val, cover, orow + x * nc_, arow + x * nc_);
      }
    }
  }

  // An image pattern at stamp coordinates (qx, qy): its colour into val (colour variant) and
  // its coverage, the alpha in colour and the value in gray.
  float image_cover(const Image& img, const lib::MipPyramid* mip, float lod, float qx, float qy,
                    float val[4]) const {
    float smp[4];
    lib::sample_stamp(img, p_.nearest, qx, qy, smp, mip, lod);
    if (!p_.color) return smp[0];
    for (int k = 0; k < 3; ++k) val[k] = smp[k];
    return smp[3];
  }

  // One pixel of a tile, of coverage `cover`, into the accumulator a (add_sub, max) or onto
  // the output o (alpha blend).
  void blend(const Stamp& s, const float val[4], float cover, float* o, float* a) const {
    if (!p_.color) {
      const float t = cover * s.col[0] * p_.opacity;
      if (max_blend_)
        a[0] = std::max(a[0], t);
      else
        a[0] += cover * (2.f * s.col[0] - 1.f) * p_.opacity;
    } else if (alpha_blend_) {
      const float al = lib::clamp01(cover * s.col[3]);
      for (int k = 0; k < 3; ++k) o[k] += (val[k] * s.col[k] - o[k]) * al;
      o[3] += (1.f - o[3]) * al;
    } else {
      const float al = cover * s.col[3];
      for (int k = 0; k < 3; ++k) a[k] += al * (2.f * val[k] * s.col[k] - 1.f);
      a[3] += al;
    }
  }

  // The accumulated tiles merged with the background (sum or maximum), clamped to [0, 1].
  // (The alpha blend has nothing to merge: it is only clamped.)
  void merge(int y0, int y1, const float* acc) const {
    if (alpha_blend_) {
      for (int y = y0; y < y1; ++y) {
        float* row = out_.row(y);
        for (int x = 0; x < w_ * nc_; ++x) row[x] = lib::clamp01(row[x]);
      }
      return;
    }
    for (int y = y0; y < y1; ++y) {
      float* row = out_.row(y);
      const float* arow = acc + static_cast<size_t>(y - y0) * w_ * nc_;
      for (int x = 0; x < w_ * nc_; ++x)
        row[x] = lib::clamp01(max_blend_ ? std::max(row[x], arow[x]) : row[x] + arow[x]);
    }
  }
};

// The node: parameters and inputs, the tiles placed in rendering order, their periodic copies
// sorted into bands of rows, then the rows composited in parallel.
void tile_sampler_impl(NodeContext& c, bool color) {
  const SamplerParams p = read_params(c, color);
  const SamplerInputs in = read_inputs(c);
  // Pyramids of the pattern inputs the tiles may pick, for the mipmapped filtering.
  const lib::StampMips mips(in.patterns, p.input_count, p.mipmap && p.pattern == lib::kImage,
                            c.pool);
  const std::vector<Stamp> stamps = place_tiles(c.pool, p, in.maps);
  const std::vector<Draw> draws = periodic_draws(stamps, c.width, c.height);
  const std::vector<std::vector<int>> bands = draws_by_band(draws, c.height);
  Image& out = c.new_output_uninit(0);
  MM_INTERNAL_ASSERT(out.channels() == (color ? 4 : 1));
  const Compositor compositor(p, in, mips, stamps, draws, bands, lib::pixel_uv(c), out);
  parallel_rows(c.pool, c.height, [&](int y0, int y1) { compositor.rows(y0, y1); });
}

void tile_sampler(NodeContext& c) {
  tile_sampler_impl(c, false);
}
void tile_sampler_color(NodeContext& c) {
  tile_sampler_impl(c, true);
}

}  // namespace

void register_pattern_tile_sampler_nodes(NodeRegistry& r) {
  r.add("tile_sampler", tile_sampler);
  r.add("tile_sampler_color", tile_sampler_color);
}

}  // namespace mm
