// Library Splatter Circular (grayscale and colour): pattern_amount stamps on each of ring_amount
// concentric rings around the centre (spiral, spread, random radius / angle / count, rotation
// facing the centre, pivots, scale and luminance by pattern or ring number, random masks),
// blended add / max / add_sub over a background. Stamps are placed on the torus (each stamp is
// seen at its nearest periodic copy), so the result tiles; a coarse bin grid limits the stamps
// visited per pixel.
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

using lib::clamp01;
using lib::kTau;

enum Blend { kAdd = 0, kMax = 2, kAddSub = 3 };

struct Stamp {
  float cx, cy;  // centre (UV, in [0, 1))
  float ca, sa;  // rotation
  float hx, hy;  // half size (UV): x along the ring's tangent, y toward the centre
  bool fx, fy;   // mirrors
  float lum;     // luminance factor (by scale, pattern and ring number)
  float rl;      // random luminance draw (gray variant)
  float col[3];  // per-channel random draws (colour variant)
  int input;     // pattern input index (image pattern)
};

struct Circular {
  int pattern = lib::kParaboloid;
  float var = 0.f;
  bool nearest = false;
  bool mipmap = false;  // image_input_filtering bilinear_mipmap (with an image pattern)
  int input_count = 1;
  int blend = kMax;
  float opacity = 1.f;
  float lum_random = 0.f;
  std::vector<Stamp> stamps;
  // Bins: kBins x kBins cells of the unit square, each listing (in stamp order) the stamps whose
  // bounding disc reaches it.
  static constexpr int kBins = 16;
  std::vector<std::vector<int>> bins;

  template <class Fn>
  void visit(float u, float v, Fn&& fn) const {
    const int bx = std::min(static_cast<int>(u * kBins), kBins - 1),
              by = std::min(static_cast<int>(v * kBins), kBins - 1);
    for (int id : bins[static_cast<size_t>(by) * kBins + bx]) {
      const Stamp& s = stamps[static_cast<size_t>(id)];
      // Nearest periodic copy of the stamp centre.
      float dx = u - s.cx, dy = v - s.cy;
      dx -= std::round(dx);
      dy -= std::round(dy);
      float qx = (s.ca * dx + s.sa * dy) / s.hx;
      float qy = (-s.sa * dx + s.ca * dy) / s.hy;
      if (std::abs(qx) >= 1.f || std::abs(qy) >= 1.f) continue;
      if (s.fx) qx = -qx;
      if (s.fy) qy = -qy;
      fn(s, qx, qy);
    }
  }
};

// Number-dependent factor: 1 - amount x (1 - t), t the position in (0, 1] along the sequence
// (inverted: from the other end).
float by_number(float amount, int index, int count, bool invert) {
  const float t = invert ? 1.f - static_cast<float>(index) / static_cast<float>(count)
                         : static_cast<float>(index + 1) / static_cast<float>(count);
  return 1.f - clamp01(amount) * (1.f - t);
}

Circular setup(NodeContext& c, const char* node) {
  Circular g;
  const int amount = lib::grid_param(c, "pattern_amount", 1, 256);
  const float amount_random = clamp01(c.f("pattern_amount_random"));
  const int amount_min = lib::grid_param(c, "pattern_amount_random_min", 1, 256);
  const int rings = lib::grid_param(c, "ring_amount", 1, 64);
  // Every pixel may visit every stamp: bound their number.
  if (amount * rings > 4096)
    c.fail("params.pattern_amount", "pattern_amount x ring_amount must not exceed 4096");
  g.pattern = c.i("pattern");
  if (g.pattern < 0 || g.pattern > 17)
    c.fail("params.pattern", "unknown pattern index " + std::to_string(g.pattern));
  const int input_count = lib::grid_param(c, "pattern_input_number", 1, 6);
  g.input_count = input_count;
  const int distribution = c.i("pattern_input_distribution");
  const int filtering = c.i("image_input_filtering");
  g.nearest = filtering == lib::kFilterNearest;
  g.mipmap = filtering == lib::kFilterMipmap && g.pattern == lib::kImage;
  g.var = clamp01(c.f("pattern_specific"));
  const float sym_random = clamp01(c.f("pattern_symmetry_random"));
  const int sym_mode = c.i("pattern_symmetry_random_mode");
  const float radius = c.f("radius"), radius_random = clamp01(c.f("radius_random"));
  const float ring_mult = c.f("ring_radius_mutliplier");
  const float angle_random = c.f("angle_random"), spiral = clamp01(c.f("spiral_factor"));
  const float spread = c.f("spread"), dir_offset = c.f("position_offset_direction");
  const Float2 offset = c.f2("global_offset");
  const bool connect = c.b("connect_patterns");
  const Float2 size_connected = c.f2("pattern_size_connected"), size = c.f2("pattern_size");
  const Float2 size_random = c.f2("pattern_size_random");
  const float scale = c.f("pattern_scale"), scale_random = clamp01(c.f("pattern_scale_random"));
  const float scale_by_pattern = c.f("pattern_scale_by_pattern_number");
  const bool scale_by_pattern_inv = c.b("pattern_scale_by_pattern_number_invert");
  const float scale_by_ring = c.f("pattern_scale_by_ring_number");
  const bool scale_by_ring_inv = c.b("pattern_scale_by_ring_number_invert");
  const float rotation = c.f("pattern_rotation"), rotation_random = c.f("pattern_rotation_random");
  const int pivot = c.i("pattern_rotation_pivot");
  if (pivot < 0 || pivot > 4) c.fail("params.pattern_rotation_pivot", "unknown rotation pivot");
  const bool face_centre = c.b("center_orientation");
  const float ring_rot = c.f("ring_rotation"), ring_rot_random = c.f("ring_rotation_random");
  const float ring_rot_offset = c.f("ring_rotation_offset");
  g.lum_random = clamp01(c.f("luminance_random"));
  const float lum_by_scale = clamp01(c.f("luminance_by_scale"));
  const float lum_by_pattern = c.f("luminance_by_pattern_number");
  const bool lum_by_pattern_inv = c.b("luminance_by_pattern_number_invert");
  const float lum_by_ring = c.f("luminance_by_ring_number");
  const bool lum_by_ring_inv = c.b("luminance_by_ring_number_invert");
  const float random_mask = clamp01(c.f("random_mask"));
  g.blend = c.i("blending_mode");
  g.opacity = c.f("global_opacity");
  for (float v : {radius,
                  ring_mult,
                  angle_random,
                  spread,
                  dir_offset,
                  offset[0],
                  offset[1],
                  size_connected[0],
                  size_connected[1],
                  size[0],
                  size[1],
                  size_random[0],
                  size_random[1],
                  scale,
                  rotation,
                  rotation_random,
                  ring_rot,
                  ring_rot_random,
                  ring_rot_offset,
                  g.opacity})
    if (!std::isfinite(v))
      c.fail("params", std::string(node) + " parameters must be finite numbers");

  const uint32_t seed = c.seed;
  auto st = [&](uint64_t salt) { return lib::stream(seed, salt); };
  const uint64_t s_count = st(401), s_ring_rot = st(402), s_angle = st(403), s_radius = st(404),
                 s_size_x = st(405), s_size_y = st(406), s_scale = st(407), s_rot = st(408),
                 s_sym = st(409), s_symk = st(410), s_lum = st(411), s_mask = st(412),
                 s_input = st(413), s_r = st(414), s_g = st(415), s_b = st(416);

  // Sized as 1 stamp per (ring, pattern); masked and empty stamps are dropped.
  for (int r = 0; r < rings; ++r) {
    int n = amount;
    if (amount_random > 0.f) {
      const int lo = std::min(amount_min, amount);
      n = amount - static_cast<int>(std::floor(amount_random * lib::rnd(s_count, r) *
                                               static_cast<float>(amount - lo + 1)));
      n = std::clamp(n, lo, amount);
    }
    // Rings sit inside the outer one, evenly spaced (ring_radius_mutliplier scales the step).
    const float ring_radius =
        radius * (1.f - ring_mult * static_cast<float>(r) / static_cast<float>(rings));
    const float ring_turns = ring_rot + ring_rot_offset * static_cast<float>(r) +
                             ring_rot_random * (2.f * lib::rnd(s_ring_rot, r) - 1.f);
    for (int k = 0; k < n; ++k) {
      if (random_mask > 0.f && lib::rnd(s_mask, r, k) < random_mask) continue;
      const float t = static_cast<float>(k) / static_cast<float>(n);
      // Position: angle along the ring (spread turns in all), spiral and random radius.
      const float turns =
          ring_turns + spread * t + 0.5f * angle_random * (2.f * lib::rnd(s_angle, r, k) - 1.f);
      float rad = ring_radius * ((1.f - spiral) + spiral * t);
      rad *= 1.f - radius_random * lib::rnd(s_radius, r, k);
      const float ang = kTau * turns;
      const float ux = std::cos(ang), uy = std::sin(ang);
      float px = 0.5f + offset[0] + rad * ux, py = 0.5f + offset[1] + rad * uy;

      // Size: free (UV) or connected (tangent length from the ring's circumference).
      float sx, sy;
      if (connect) {
        sx = size_connected[0] * kTau * std::abs(rad) * std::abs(spread) / static_cast<float>(n);
        sy = size_connected[1] * std::abs(radius);
      } else {
        sx = size[0];
        sy = size[1];
      }
      sx *= 1.f - clamp01(size_random[0]) * lib::rnd(s_size_x, r, k);
      sy *= 1.f - clamp01(size_random[1]) * lib::rnd(s_size_y, r, k);
      const float random_scale = 1.f - scale_random * lib::rnd(s_scale, r, k);
      const float scale_factor = random_scale *
                                 by_number(scale_by_pattern, k, n, scale_by_pattern_inv) *
                                 by_number(scale_by_ring, r, rings, scale_by_ring_inv);
      sx *= scale * scale_factor;
      sy *= scale * scale_factor;

      Stamp s{};
      s.hx = 0.5f * std::abs(sx);
      s.hy = 0.5f * std::abs(sy);
      if (!(s.hx > 1e-6f && s.hy > 1e-6f)) continue;
      // Orientation (turns): its y axis points to the centre when facing it.
      float rot = rotation + rotation_random * (2.f * lib::rnd(s_rot, r, k) - 1.f);
      if (face_centre) rot += turns + 0.25f;
      s.ca = std::cos(kTau * rot);
      s.sa = std::sin(kTau * rot);
      // Offset along the pattern's own direction: against its y axis, i.e. outward when
      // facing the centre.
      px += dir_offset * s.sa;
      py -= dir_offset * s.ca;
      // Pivot: the placement point is the chosen edge of the pattern, so the pattern turns
      // around it; the centre moves by minus the rotated pivot.
      float lx = 0.f, ly = 0.f;
      if (pivot == 1) lx = -s.hx;
      if (pivot == 2) lx = s.hx;
      if (pivot == 3) ly = -s.hy;
      if (pivot == 4) ly = s.hy;
      px -= s.ca * lx - s.sa * ly;
      py -= s.sa * lx + s.ca * ly;
      s.cx = lib::fract(px);
      s.cy = lib::fract(py);

      if (sym_random > 0.f && lib::rnd(s_sym, r, k) < sym_random) {
        const float q = lib::rnd(s_symk, r, k);
        s.fx = sym_mode == 1 || (sym_mode == 0 && q < 2.f / 3.f);
        s.fy = sym_mode == 2 || (sym_mode == 0 && q >= 1.f / 3.f);
      }
      // Luminance factors: by scale (relative to the largest), by pattern and ring number.
      s.lum = (1.f - lum_by_scale * (1.f - scale_factor)) *
              by_number(lum_by_pattern, k, n, lum_by_pattern_inv) *
              by_number(lum_by_ring, r, rings, lum_by_ring_inv);
      s.rl = lib::rnd(s_lum, r, k);
      s.col[0] = lib::rnd(s_r, r, k);
      s.col[1] = lib::rnd(s_g, r, k);
      s.col[2] = lib::rnd(s_b, r, k);
      s.input = distribution == 1   ? k % input_count
                : distribution == 2 ? r % input_count
                                    : std::min(static_cast<int>(lib::rnd(s_input, r, k) *
                                                                static_cast<float>(input_count)),
                                               input_count - 1);
      g.stamps.push_back(s);
    }
  }

  g.bins.assign(static_cast<size_t>(Circular::kBins) * Circular::kBins, {});
  const float bin = 1.f / Circular::kBins;
  for (size_t id = 0; id < g.stamps.size(); ++id) {
    const Stamp& s = g.stamps[id];
    const float rb = std::sqrt(s.hx * s.hx + s.hy * s.hy);
    if (rb >= 0.5f) {
      for (auto& b : g.bins) b.push_back(static_cast<int>(id));
      continue;
    }
    const int x0 = static_cast<int>(std::floor((s.cx - rb) / bin)),
              x1 = static_cast<int>(std::floor((s.cx + rb) / bin));
    const int y0 = static_cast<int>(std::floor((s.cy - rb) / bin)),
              y1 = static_cast<int>(std::floor((s.cy + rb) / bin));
    for (int y = y0; y <= std::min(y1, y0 + Circular::kBins - 1); ++y)
      for (int x = x0; x <= std::min(x1, x0 + Circular::kBins - 1); ++x)
        g.bins[static_cast<size_t>(lib::wrap(y, Circular::kBins)) * Circular::kBins +
               lib::wrap(x, Circular::kBins)]
            .push_back(static_cast<int>(id));
  }
  return g;
}

// Blends one stamp value into acc (add, max or signed add around the background).
inline float blend(int mode, float acc, float value, float lum) {
  if (mode == kMax) return std::max(acc, value * lum);
  if (mode == kAddSub) return acc + value * (2.f * lum - 1.f);
  return acc + value * lum;
}

void splatter_circular(NodeContext& c) {
  const Circular g = setup(c, "splatter_circular");
  if (g.blend != kAdd && g.blend != kMax && g.blend != kAddSub)
    c.fail("params.blending_mode", "blending_mode must be add, max or add_sub");
  const float color = c.f("pattern_color"), bg_color = c.f("background_color");
  if (!std::isfinite(color) || !std::isfinite(bg_color))
    c.fail("params", "splatter_circular parameters must be finite numbers");
  const Image* inputs[6];
  for (int k = 0; k < 6; ++k) inputs[k] = c.input("pattern_input_" + std::to_string(k + 1));
  const Image* background = c.input("background");
  const float px_uv = lib::pixel_uv(c);
  const lib::StampMips mips(inputs, g.input_count, g.mipmap, c.pool);
  const float fw = static_cast<float>(c.width), fh = static_cast<float>(c.height);
  lib::generate(c, [&](float u, float v) {
    const float bg = background ? sample_nearest(*background, u, v)[0] : bg_color;
    float acc = 0.f;
    g.visit(u, v, [&](const Stamp& s, float qx, float qy) {
      float prof;
      if (g.pattern == lib::kImage) {
        const Image* img = inputs[s.input];
        if (!img) return;
        const lib::MipPyramid* mip = mips.pyramid(s.input);
        const float lod = mip ? lib::stamp_lod(*img, s.hx, s.hy, s.ca, s.sa, fw, fh) : 0.f;
        float smp[4];
        lib::sample_stamp(*img, g.nearest, qx, qy, smp, mip, lod);
        prof = smp[0];
      } else {
        prof = lib::pattern_profile(g.pattern, qx, qy, g.var, px_uv / std::max(s.hx, s.hy));
      }
      float lum = color * s.lum;
      lum += (s.rl - lum) * g.lum_random;
      acc = blend(g.blend, acc, prof * g.opacity, lum);
    });
    return clamp01(g.blend == kMax ? std::max(bg, acc) : bg + acc);
  });
}

void splatter_circular_color(NodeContext& c) {
  const Circular g = setup(c, "splatter_circular_color");
  if (g.blend != kAdd && g.blend != kMax && g.blend != kAddSub)
    c.fail("params.blending_mode", "blending_mode must be add, max or add_sub");
  const Float4 color = c.f4("pattern_color"), bg_color = c.f4("background_color");
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(color[k]) || !std::isfinite(bg_color[k]))
      c.fail("params", "splatter_circular_color parameters must be finite numbers");
  const Image* inputs[6];
  for (int k = 0; k < 6; ++k) inputs[k] = c.input("pattern_input_" + std::to_string(k + 1));
  const Image* background = c.input("background");
  const float px_uv = lib::pixel_uv(c);
  const lib::StampMips mips(inputs, g.input_count, g.mipmap, c.pool);
  const float fw = static_cast<float>(c.width), fh = static_cast<float>(c.height);
  lib::generate_rgba(c, [&](float u, float v, float* res) {
    float bg[4] = {bg_color[0], bg_color[1], bg_color[2], bg_color[3]};
    if (background) std::copy_n(sample_nearest(*background, u, v), 4, bg);
    float acc[4] = {0.f, 0.f, 0.f, 0.f};
    g.visit(u, v, [&](const Stamp& s, float qx, float qy) {
      float smp[4];
      if (g.pattern == lib::kImage) {
        const Image* img = inputs[s.input];
        if (!img) return;
        const lib::MipPyramid* mip = mips.pyramid(s.input);
        const float lod = mip ? lib::stamp_lod(*img, s.hx, s.hy, s.ca, s.sa, fw, fh) : 0.f;
        lib::sample_stamp(*img, g.nearest, qx, qy, smp, mip, lod);
      } else {
        smp[0] = smp[1] = smp[2] = smp[3] =
            lib::pattern_profile(g.pattern, qx, qy, g.var, px_uv / std::max(s.hx, s.hy));
      }
      for (int k = 0; k < 4; ++k) {
        // RGB: colour x luminance factors, each channel pulled toward its own random
        // value by luminance_random; alpha: the colour's alpha.
        float l = color[k];
        if (k < 3) {
          l *= s.lum;
          l += (s.col[k] - l) * g.lum_random;
        }
        acc[k] = blend(g.blend, acc[k], smp[k] * g.opacity, l);
      }
    });
    for (int k = 0; k < 4; ++k)
      res[k] = clamp01(g.blend == kMax ? std::max(bg[k], acc[k]) : bg[k] + acc[k]);
  });
}

}  // namespace

void register_pattern_splatter_circular_nodes(NodeRegistry& r) {
  r.add("splatter_circular", splatter_circular);
  r.add("splatter_circular_color", splatter_circular_color);
}

}  // namespace mm
