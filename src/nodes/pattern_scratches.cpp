// Library scratch generators: Scratches Generator (gray), Scratches Generator Normal and
// Scratches 2. Every scratch is a chain of antialiased segments in a periodic stroke field
// (pattern_strokes.h), so scratches across the border reappear on the other side and the
// result tiles; every random draw is keyed by the scratch index and the node's seed.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/pattern_strokes.h"

namespace mm {
namespace {

using lib::clamp01;
using lib::kTau;
constexpr float kDeg = std::numbers::pi_v<float> / 180.f;

float finite(const NodeContext& c, const char* name) {
  const float v = c.f(name);
  if (!std::isfinite(v))
    c.fail(std::string("params.") + name, std::string(name) + " must be a finite number");
  return v;
}

// The documented controls of the Scratches Generator (both variants).
struct ScratchSpec {
  int number = 64, segments = 16;
  float rotation = 0.f, rotation_random = 1.f;
  float scale = 0.3f, scale_random = 0.5f;
  float distortion = 0.1f, distortion_random = 0.5f, frequency = 0.5f;
  float width_uv = 0.004f, width_random = 0.5f;
  float position_random = 1.f;
  float amp_random = 0.5f;  // luminance (gray) or normal intensity (normal) randomness
  int fade_mode = 0;        // bit 0: fade at the start, bit 1: at the end
  float fade_length = 0.2f;
};

ScratchSpec read_spec(const NodeContext& c, const char* amp_random_param) {
  ScratchSpec p;
  p.number = lib::grid_param(c, "spline_number", 1, 512);
  p.segments = lib::grid_param(c, "max_segments_per_spline", 2, 256);
  p.rotation = finite(c, "spline_rotation");
  p.rotation_random = clamp01(finite(c, "spline_rotation_random"));
  // Bounded far beyond the documented ranges so the binning stays finite.
  p.scale = std::clamp(finite(c, "spline_scale"), 0.f, 4.f);
  p.scale_random = clamp01(finite(c, "spline_scale_random"));
  p.distortion = std::clamp(finite(c, "spline_distortion"), 0.f, 4.f);
  p.distortion_random = clamp01(finite(c, "spline_distortion_random"));
  p.frequency = std::clamp(finite(c, "spline_distortion_frequency"), 0.f, 8.f);
  const float width = finite(c, "spline_width");
  if (width < 0.f) c.fail("params.spline_width", "spline_width must not be negative");
  // Width 1 is 1/250 of the image, or one pixel of the output when set in pixels.
  p.width_uv = c.b("spline_width_in_pixel")
                   ? width / static_cast<float>(std::min(c.width, c.height))
                   : width * 0.004f;
  p.width_uv = std::min(p.width_uv, 1.f);
  p.width_random = clamp01(finite(c, "spline_width_random"));
  p.position_random = clamp01(finite(c, "spline_position_random"));
  p.amp_random = clamp01(finite(c, amp_random_param));
  p.fade_mode = c.i("fade_mode") & 3;
  p.fade_length = clamp01(finite(c, "fade_length"));
  return p;
}

// Lays out the scratches: scratch k is centred at a random point (drawn towards the canvas
// centre as the position randomness falls), turned by the rotation plus its random share of a
// full turn, `scale` of the image long (minus its random share), bent sideways by a sum of two
// sines whose amplitude is the distortion and whose number of waves grows with the frequency,
// and cut into `segments` straight pieces.
lib::StrokeField scratch_field(const NodeContext& c, const ScratchSpec& p) {
  lib::StrokeField f;
  const uint64_t s_x = lib::stream(c.seed, 501), s_y = lib::stream(c.seed, 502),
                 s_rot = lib::stream(c.seed, 503), s_len = lib::stream(c.seed, 504),
                 s_dis = lib::stream(c.seed, 505), s_ph = lib::stream(c.seed, 506),
                 s_w = lib::stream(c.seed, 507), s_amp = lib::stream(c.seed, 508);
  const int segs = p.segments;
  const float waves = 0.25f + 2.f * p.frequency;
  for (int k = 0; k < p.number; ++k) {
    const float cx = 0.5f + p.position_random * (lib::rnd(s_x, k) - 0.5f);
    const float cy = 0.5f + p.position_random * (lib::rnd(s_y, k) - 0.5f);
    const float a = kTau * (p.rotation + p.rotation_random * (lib::rnd(s_rot, k) - 0.5f));
    const float len = p.scale * (1.f - p.scale_random * lib::rnd(s_len, k));
    const float amp = 0.15f * len * p.distortion * (1.f - p.distortion_random * lib::rnd(s_dis, k));
    const float ph1 = kTau * lib::rnd(s_ph, k, 0), ph2 = kTau * lib::rnd(s_ph, k, 1);
    const float hw = 0.5f * p.width_uv * (1.f - p.width_random * lib::rnd(s_w, k));
    const float lum = 1.f - p.amp_random * lib::rnd(s_amp, k);
    const float dx = std::cos(a), dy = -std::sin(a);  // angles counter-clockwise with y up
    auto point = [&](float s, float& x, float& y) {
      const float o =
          amp *
          (std::sin(kTau * waves * s + ph1) + 0.3f * std::sin(kTau * 2.1f * waves * s + ph2)) /
          1.3f;
      x = cx + (s - 0.5f) * len * dx - o * dy;
      y = cy + (s - 0.5f) * len * dy + o * dx;
    };
    auto fade = [&](float s) {
      float v = lum;
      if (p.fade_length > 0.f) {
        if (p.fade_mode & 1) v *= std::min(1.f, s / p.fade_length);
        if (p.fade_mode & 2) v *= std::min(1.f, (1.f - s) / p.fade_length);
      }
      return v;
    };
    float x0, y0;
    point(0.f, x0, y0);
    for (int q = 1; q <= segs; ++q) {
      const float s0 = static_cast<float>(q - 1) / segs, s1 = static_cast<float>(q) / segs;
      float x1, y1;
      point(s1, x1, y1);
      f.add(x0, y0, x1, y1, hw, hw, fade(s0), fade(s1), static_cast<uint32_t>(k));
      x0 = x1;
      y0 = y1;
    }
  }
  f.build(lib::pixel_uv(c));
  return f;
}

void scratches_generator(NodeContext& c) {
  const ScratchSpec p = read_spec(c, "luminance_random");
  const lib::StrokeField f = scratch_field(c, p);
  lib::generate(c, [&](float u, float v) { return clamp01(f.max_value(u, v)); });
}

// Scratches Generator Normal: the same scratches as grooves (depth = coverage times each
// scratch's intensity), turned into a tangent-space normal map by central differences that
// wrap; normal_intensity scales the slopes, normal_format 1 (OpenGL) flips green.
void scratches_generator_normal(NodeContext& c) {
  const ScratchSpec p = read_spec(c, "normal_intensity_random");
  const float strength = std::max(finite(c, "normal_intensity"), 0.f);
  const bool gl = c.i("normal_format") == 1;
  const lib::StrokeField f = scratch_field(c, p);
  const int w = c.width, h = c.height;
  Image depth = Image::uninitialized(w, h, 1);
  lib::fill_gray(c, depth, [&](float u, float v) { return clamp01(f.max_value(u, v)); });
  Image& out = c.new_output_uninit(0);
  const int ch = out.channels();
  const float k = 4.f * strength;
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* up = depth.row(lib::wrap(y - 1, h));
      const float* dn = depth.row(lib::wrap(y + 1, h));
      const float* r = depth.row(y);
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        // Surface height is -depth: the slope of -depth is +d(depth).
        const float gx = k * 0.5f * (r[lib::wrap(x + 1, w)] - r[lib::wrap(x - 1, w)]);
        float gy = k * 0.5f * (dn[x] - up[x]);
        if (gl) gy = -gy;
        const float inv = 1.f / std::sqrt(gx * gx + gy * gy + 1.f);
        const float n[3] = {0.5f * gx * inv + 0.5f, 0.5f * gy * inv + 0.5f, 0.5f * inv + 0.5f};
        if (ch == 1) {
          o[x] = n[2];
        } else {
          float* d = o + 4 * x;
          d[0] = n[0];
          d[1] = n[1];
          d[2] = n[2];
          d[3] = 1.f;
        }
      }
    }
  });
}

// Scratches 2: the legacy splatter layout of Scratches 1 (one scratch per cell of a
// 2^Grid_Number grid, moved by up to Disorder / 1000 of the image, turned by Rotation + up to
// Rotation_Var degrees, shrunk by up to Size_Var, dimmed by up to Lum_Var) with curved scratches:
// each is an arc bent by up to one radian either way, Pattern_size_height percent of its cell
// long and a tenth of Pattern_size_width percent wide, fading towards both ends.
void scratches_2(NodeContext& c) {
  const int n = 1 << lib::grid_param(c, "Grid_Number", 0, 8);
  const float pw = std::min(finite(c, "Pattern_size_width"), 1e4f) / 100.f;
  const float ph = std::min(finite(c, "Pattern_size_height"), 1e4f) / 100.f;
  const float rot = finite(c, "Rotation"), rot_var = finite(c, "Rotation_Var");
  const float disorder = std::min(std::abs(finite(c, "Disorder")), 1e3f);
  const float size_var = clamp01(finite(c, "Size_Var"));
  const float lum_var = clamp01(finite(c, "Lum_Var"));
  if (pw < 0.f) c.fail("params.Pattern_size_width", "Pattern_size_width must not be negative");
  if (ph < 0.f) c.fail("params.Pattern_size_height", "Pattern_size_height must not be negative");
  const uint64_t s_dist = lib::stream(c.seed, 521), s_dir = lib::stream(c.seed, 522),
                 s_rot = lib::stream(c.seed, 523), s_size = lib::stream(c.seed, 524),
                 s_lum = lib::stream(c.seed, 525), s_bend = lib::stream(c.seed, 526);
  const float cell = 1.f / static_cast<float>(n);
  constexpr int kSegs = 8;
  lib::StrokeField f;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t id = static_cast<uint32_t>(j * n + i);
      const float dist = disorder * 1e-3f * lib::rnd(s_dist, i, j);
      const float dir = kTau * lib::rnd(s_dir, i, j);
      const float cx = (static_cast<float>(i) + 0.5f) * cell + dist * std::cos(dir);
      const float cy = (static_cast<float>(j) + 0.5f) * cell - dist * std::sin(dir);
      // The stroke runs along the stamp's height (like Scratches 1): Rotation 0 is vertical.
      const float a = (90.f + rot + rot_var * lib::rnd(s_rot, i, j)) * kDeg;
      const float k = 1.f - size_var * lib::rnd(s_size, i, j);
      const float len = ph * cell * k, hw = 0.05f * pw * cell * k;
      const float lum = 1.f - lum_var * lib::rnd(s_lum, i, j);
      const float bend = 2.f * lib::rnd(s_bend, i, j) - 1.f;  // total turn, radians
      if (len <= 0.f || hw <= 0.f) continue;
      // Walk the arc from its middle both ways so the chord stays centred on the stamp.
      float px[kSegs + 1], py[kSegs + 1];
      for (int q = 0; q <= kSegs; ++q) {
        const float s = static_cast<float>(q) / kSegs - 0.5f;  // -0.5 .. 0.5
        const float th = a + bend * s;
        // Position on a circular arc of total turn `bend` through the centre.
        float ox, oy;
        if (std::abs(bend) < 1e-4f) {
          ox = s * len * std::cos(a);
          oy = s * len * std::sin(a);
        } else {
          const float r = len / bend;
          ox = r * (std::sin(th) - std::sin(a));
          oy = -r * (std::cos(th) - std::cos(a));
        }
        px[q] = cx + ox;
        py[q] = cy - oy;  // y up on screen
      }
      auto along = [](int q) {
        const float s = 2.f * static_cast<float>(q) / kSegs - 1.f;
        return 1.f - s * s;
      };
      for (int q = 0; q < kSegs; ++q)
        f.add(px[q], py[q], px[q + 1], py[q + 1], hw, hw, lum * along(q), lum * along(q + 1), id);
    }
  f.build(lib::pixel_uv(c));
  lib::generate(c, [&](float u, float v) { return clamp01(f.max_value(u, v)); });
}

}  // namespace

void register_pattern_scratches_nodes(NodeRegistry& r) {
  r.add("scratches_generator", scratches_generator);
  r.add("scratches_generator_normal", scratches_generator_normal);
  r.add("scratches_2", scratches_2);
}

}  // namespace mm
