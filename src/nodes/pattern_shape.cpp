// Library pattern generators: shape, checker, stripes. Analytic, antialiased over one pixel,
// tiled on integer repetitions.
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

using lib::kTau;

// Shape's enum (none, square, disc, ..., cone, hemisphere) to FX-map pattern ids: the FX-map
// list has `image` at 1 and no hemisphere.
inline int shape_pattern(int k) {
  if (k <= 0) return lib::kNone;
  if (k <= 15) return k + 1;
  return lib::kHemisphere;
}

void shape(NodeContext& c) {
  const int tiling = lib::grid_param(c, "Tiling", 1, 256);
  const int k = c.i("Pattern");
  if (k < 0 || k > 16) c.fail("params.Pattern", "unknown pattern index " + std::to_string(k));
  const int pattern = shape_pattern(k);
  const float var = lib::clamp01(c.f("Pattern_Specific"));
  const float size = c.f("Size");
  const Float2 sxy = c.f2("Size_xy");
  const float sx = size * sxy[0], sy = size * sxy[1];
  if (!std::isfinite(sx) || !std::isfinite(sy))
    c.fail("params.Size", "Size and Size_xy must be finite numbers");
  const float angle = kTau * (c.f("Angle") + (c.b("Rotation") ? 0.125f : 0.f));
  const float ca = std::cos(angle), sa = std::sin(angle);
  const float t = static_cast<float>(tiling);
  // An even count puts a tile corner at the image centre; shift by half a tile so a shape sits
  // there, as Designer does.
  const float shift = (tiling % 2 == 0) ? 0.5f : 0.f;
  // One pixel in pattern space along the longer axis: exact on pixel-aligned edges of both
  // axes (the shorter axis is then filtered a little less than one pixel).
  const float max_s = std::max(std::max(std::abs(sx), std::abs(sy)), 1e-6f);
  const float aa = 2.f * t * lib::pixel_uv(c) / max_s;
  lib::generate(c, [&](float u, float v) {
    if (pattern == lib::kNone || std::abs(sx) < 1e-6f || std::abs(sy) < 1e-6f) return 0.f;
    const float px = 2.f * lib::fract(u * t + shift) - 1.f;
    const float py = 2.f * lib::fract(v * t + shift) - 1.f;
    // Inverse rotation, then inverse scale: the pattern turns by Angle and grows with Size.
    const float qx = (ca * px + sa * py) / sx, qy = (-sa * px + ca * py) / sy;
    return lib::clamp01(lib::pattern_profile(pattern, qx, qy, var, aa));
  });
}

// Integral of the unit square wave (0 on [0, 1), 1 on [1, 2), period 2): box filtering it over
// one pixel gives an exactly antialiased checker.
inline float square_wave_integral(float x) {
  const float h = std::floor(x * 0.5f);
  return h + std::max(x - 2.f * h - 1.f, 0.f);
}

void checker(NodeContext& c) {
  const int tiling = lib::grid_param(c, "Tiling", 1, 256);
  const float cells = 2.f * static_cast<float>(tiling);
  const float wx = cells / static_cast<float>(c.width), wy = cells / static_cast<float>(c.height);
  lib::generate(c, [&](float u, float v) {
    const float x = u * cells, y = v * cells;
    const float fx =
        (square_wave_integral(x + 0.5f * wx) - square_wave_integral(x - 0.5f * wx)) / wx;
    const float fy =
        (square_wave_integral(y + 0.5f * wy) - square_wave_integral(y - 0.5f * wy)) / wy;
    return lib::clamp01(fx + fy - 2.f * fx * fy);  // filtered XOR: top-left square black
  });
}

void stripes(NodeContext& c) {
  const int count = lib::grid_param(c, "Stripes", 0, 4096);
  const int shift = c.i("Shift");
  const float width = lib::clamp01(c.f("Width"));
  const float softness = lib::clamp01(c.f("Softness"));
  const bool center = c.i("Align") == 1;
  const bool filtering = c.b("Filtering");
  const float n = static_cast<float>(count), sh = static_cast<float>(shift);
  // Phase change over one pixel: the antialiasing width in phase units.
  const float aa = std::sqrt(n * n + sh * sh) * lib::pixel_uv(c);
  const float half = 0.5f * width, soft = softness * half;
  const float centre = center ? 0.5f : half;
  lib::generate(c, [&](float u, float v) {
    if (count == 0 && shift == 0) return width >= 1.f ? 1.f : 0.f;
    const float t = lib::fract(n * u + sh * v);
    float d = std::abs(t - centre);
    d = std::min(d, 1.f - d);  // circular distance to the stripe centre
    if (filtering && soft < aa) {
      if (width >= 1.f) return 1.f;  // no edges left to filter
      // Pixel coverage of a hard stripe; a stripe thinner than a pixel covers width/aa of it.
      return std::min(lib::clamp01((half - d) / aa + 0.5f), width / aa);
    }
    if (soft > 0.f) return lib::clamp01((half - d) / soft);
    return d < half ? 1.f : 0.f;
  });
}

// Polygon 1: a regular polygon assembled from `Sides` triangular slices (apex at the centre,
// base on an edge). TriangleSize scales every slice's base width and height (1, 1 joins them
// exactly), Explode pushes the slices outward along their bisectors, Scale sets the
// circumradius (1: the polygon touches the image border).
void polygon_1(NodeContext& c) {
  const int sides = lib::grid_param(c, "Sides", 3, 256);
  const float explode = c.f("Explode"), scale = c.f("Scale");
  const Float2 ts = c.f2("TriangleSize");
  if (!std::isfinite(explode) || !std::isfinite(scale) || !std::isfinite(ts[0]) ||
      !std::isfinite(ts[1]))
    c.fail("params.Scale", "Scale, Explode and TriangleSize must be finite numbers");
  const float pi = std::numbers::pi_v<float>;
  const float step = kTau / static_cast<float>(sides);
  const float radius = 0.5f * scale;
  const float height = radius * std::cos(pi / sides) * ts[1];  // slice height (apothem)
  const float half_w = radius * std::sin(pi / sides) * ts[0];  // half of the slice base
  const float px = 1.f / static_cast<float>(c.width), py = 1.f / static_cast<float>(c.height);
  const float phi0 = -0.25f * kTau;  // first slice points up: a flat top edge
  // Is offset (dx, dy) from the centre inside a slice? Checks the point's own sector and its
  // neighbours (slices wider than their sector can cross into them).
  std::vector<float> cos_k(sides), sin_k(sides);  // once per execution
  for (int k = 0; k < sides; ++k) {
    cos_k[k] = std::cos(phi0 + static_cast<float>(k) * step);
    sin_k[k] = std::sin(phi0 + static_cast<float>(k) * step);
  }
  auto inside = [&](float dx, float dy) {
    const float theta = std::atan2(dy, dx);
    const int k0 = static_cast<int>(std::floor((theta - phi0) / step + 0.5f));
    for (int k = k0 - 1; k <= k0 + 1; ++k) {
      const int kw = lib::wrap(k, sides);
      const float ca = cos_k[kw], sa = sin_k[kw];
      const float x = dx * ca + dy * sa - explode * radius, y = -dx * sa + dy * ca;
      if (x >= 0.f && x <= height && std::abs(y) * height <= x * half_w) return true;
    }
    return false;
  };
  lib::generate(c, [&](float u, float v) {
    if (height <= 0.f || half_w <= 0.f) return 0.f;
    // Offset from the centre, wrapped so a polygon larger than the image wraps around.
    const float dx = lib::fract(u) - 0.5f, dy = lib::fract(v) - 0.5f;
    // 4 x 4 supersampling: exact enough coverage for straight edges and slice apexes alike.
    int hits = 0;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        float sx = dx + (static_cast<float>(i) - 1.5f) * 0.25f * px;
        float sy = dy + (static_cast<float>(j) - 1.5f) * 0.25f * py;
        sx -= std::round(sx);  // keep the wrap
        sy -= std::round(sy);
        hits += inside(sx, sy);
      }
    return static_cast<float>(hits) * (1.f / 16.f);
  });
}

}  // namespace

void register_pattern_shape_nodes(NodeRegistry& r) {
  r.add("polygon_1", polygon_1);
  r.add("shape", shape);
  r.add("checker", checker);
  r.add("stripes", stripes);
}

}  // namespace mm
