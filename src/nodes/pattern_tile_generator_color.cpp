// Library Tile Generator Color: the layout of Tile Generator (the shared tile core) with colour
// stamps: each tile's colour is pattern_color, its RGB times the by-number / by-scale factor,
// then each channel pulled toward its own random value by pattern_color_random. Stamps (built-in
// patterns, or colour pattern inputs) are added or maxed over the background colour.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/sampling.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/pattern_stamp_mip.h"
#include "nodes/pattern_tile_core.h"

namespace mm {
namespace {

using namespace tilegen;

void tile_generator_color(NodeContext& c) {
  TileParams p = read_layout(c, "tile_generator_color");
  const Float4 base = c.f4("pattern_color"), var = c.f4("pattern_color_random");
  p.blend = c.i("blending_mode");
  if (p.blend != kAdd && p.blend != kMax)
    c.fail("params.blending_mode", "blending_mode must be add or max");
  const Float4 bg_color = c.f4("background_color");
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(base[k]) || !std::isfinite(var[k]) || !std::isfinite(bg_color[k]))
      c.fail("params", "tile_generator_color parameters must be finite numbers");

  const Image* inputs[6];
  for (int k = 0; k < 6; ++k) inputs[k] = c.input("pattern_input_" + std::to_string(k + 1));
  const Image* background = c.input("background");
  const float px_uv = lib::pixel_uv(c);
  const TileLayout layout(p, c.pool);
  const lib::StampMips mips(inputs, p.input_count, p.mipmap, c.pool);
  const float fw = static_cast<float>(c.width), fh = static_cast<float>(c.height);

  // Per-tile colours, drawn once per execution: four independent streams, one per channel.
  // The by-number / by-scale factor is applied per visit (it lives in the tile).
  uint64_t s_col[4];
  for (int k = 0; k < 4; ++k) s_col[k] = lib::stream(c.seed, 71 + static_cast<uint64_t>(k));
  std::vector<float> rnd_col(static_cast<size_t>(p.nx) * p.ny * 4);
  parallel_rows(c.pool, p.ny, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < p.nx; ++i)
        for (int k = 0; k < 4; ++k)
          rnd_col[(static_cast<size_t>(j) * p.nx + i) * 4 + k] = lib::rnd(s_col[k], i, j);
  });
  auto tile_color = [&](const Tile& t, float* col) {
    const float* r = &rnd_col[(static_cast<size_t>(t.jw) * p.nx + t.iw) * 4];
    for (int k = 0; k < 4; ++k) {
      const float b = k < 3 ? base[k] * t.lum_factor : base[k];
      col[k] = b + (r[k] - b) * lib::clamp01(var[k]);
    }
  };

  lib::generate_rgba(c, [&](float u, float v, float* res) {
    float bg[4] = {bg_color[0], bg_color[1], bg_color[2], bg_color[3]};
    if (background) std::copy_n(sample_nearest(*background, u, v), 4, bg);
    float acc[4] = {0.f, 0.f, 0.f, 0.f};
    layout.visit(u, v, [&](const Tile& t, float qx, float qy) {
      float smp[4];
      if (p.pattern == lib::kImage) {
        const Image* img = inputs[t.input];
        if (!img) return;
        const lib::MipPyramid* mip = mips.pyramid(t.input);
        const float lod = mip ? lib::stamp_lod(*img, t.hx, t.hy, t.ca, t.sa, fw, fh) : 0.f;
        lib::sample_stamp(*img, p.nearest, qx, qy, smp, mip, lod);
      } else {
        smp[0] = smp[1] = smp[2] = smp[3] = layout.shape(t, qx, qy, px_uv);
      }
      float col[4];
      tile_color(t, col);
      for (int k = 0; k < 4; ++k) {
        const float s = smp[k] * col[k] * p.opacity;
        acc[k] = p.blend == kMax ? std::max(acc[k], s) : acc[k] + s;
      }
    });
    for (int k = 0; k < 4; ++k)
      res[k] = lib::clamp01(p.blend == kMax ? std::max(bg[k], acc[k]) : bg[k] + acc[k]);
  });
}

}  // namespace

void register_pattern_tile_generator_color_nodes(NodeRegistry& r) {
  r.add("tile_generator_color", tile_generator_color);
}

}  // namespace mm
