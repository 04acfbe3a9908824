// Library Herb 1: a tuft field of grass / herb blades seen from above or in front. Each blade is
// a thin curved stroke rooted in a slot of a periodic lattice (two slots per cell, jittered),
// present with probability `density`, pointing along the main angle plus its random spread,
// bending progressively by up to `curvature`, tapering from its root to a point and brightening
// towards its tip; blades combine by max. The lattice wraps, so the field tiles.
#include <algorithm>
#include <cmath>
#include <string>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/pattern_strokes.h"

namespace mm {
namespace {

using lib::clamp01;
using lib::kTau;

float finite(const NodeContext& c, const char* name) {
  const float v = c.f(name);
  if (!std::isfinite(v))
    c.fail(std::string("params.") + name, std::string(name) + " must be a finite number");
  return v;
}

void herb_1(NodeContext& c) {
  const int n = lib::grid_param(c, "Tiling", 1, 16) * 12;  // lattice cells per side
  const float density = clamp01(finite(c, "density"));
  // Bounded far beyond the documented ranges so the binning stays finite.
  const float length = std::clamp(finite(c, "blade_length"), 0.f, 4.f);
  const float length_random = clamp01(finite(c, "blade_length_random"));
  const float width = std::clamp(finite(c, "blade_width"), 0.f, 12.f);
  const float angle = finite(c, "angle");
  const float angle_random = clamp01(finite(c, "angle_random"));
  const float curvature = finite(c, "curvature");
  const float lum_random = clamp01(finite(c, "luminance_random"));
  constexpr int kPerCell = 2, kSegs = 5;
  const float cell = 1.f / static_cast<float>(n);
  const uint64_t s_on = lib::stream(c.seed, 601), s_x = lib::stream(c.seed, 602),
                 s_y = lib::stream(c.seed, 603), s_a = lib::stream(c.seed, 604),
                 s_l = lib::stream(c.seed, 605), s_b = lib::stream(c.seed, 606),
                 s_lum = lib::stream(c.seed, 607);
  lib::StrokeField f;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      for (int q = 0; q < kPerCell; ++q) {
        const int key = i * kPerCell + q;  // one draw per blade slot
        if (lib::rnd(s_on, key, j) >= density) continue;
        const float x0 = (static_cast<float>(i) + lib::rnd(s_x, key, j)) * cell;
        const float y0 = (static_cast<float>(j) + lib::rnd(s_y, key, j)) * cell;
        // Length in cells of the 12-per-tiling lattice, so Tiling repeats the same tuft.
        const float len = length * 12.f * cell * (1.f - length_random * lib::rnd(s_l, key, j));
        const float hw = 0.5f * width * cell;
        if (len <= 0.f || hw <= 0.f) continue;
        const float a0 =
            kTau * (angle + 0.25f * angle_random * (2.f * lib::rnd(s_a, key, j) - 1.f));
        // Bend: the blade turns by up to `curvature` quarter turns over its length, either way.
        const float bend = curvature * 0.25f * kTau * (2.f * lib::rnd(s_b, key, j) - 1.f);
        const float lum = 1.f - lum_random * lib::rnd(s_lum, key, j);
        float x = x0, y = y0;
        const float step = len / kSegs;
        for (int k = 0; k < kSegs; ++k) {
          const float s0 = static_cast<float>(k) / kSegs, s1 = static_cast<float>(k + 1) / kSegs;
          const float th = a0 + bend * (s0 + 0.5f / kSegs);
          const float nx = x + step * std::cos(th), ny = y - step * std::sin(th);  // y up
          f.add(x, y, nx, ny, hw * (1.f - s0), hw * (1.f - s1), lum * (0.35f + 0.65f * s0),
                lum * (0.35f + 0.65f * s1), static_cast<uint32_t>(j * n * kPerCell + key));
          x = nx;
          y = ny;
        }
      }
  f.build(lib::pixel_uv(c));
  lib::generate(c, [&](float u, float v) { return clamp01(f.max_value(u, v)); });
}

}  // namespace

void register_pattern_herb_nodes(NodeRegistry& r) {
  r.add("herb_1", herb_1);
}

}  // namespace mm
