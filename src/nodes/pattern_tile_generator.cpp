// Library Tile Generator (grayscale): X × Y instances of a built-in pattern or of input images,
// with row offsets, per-tile random position, size, rotation, mirroring, luminance and masks,
// blended add / max / add_sub over a background. The layout is the tile core shared with Tile
// Generator Color (pattern_tile_core.h); this file colours and blends the gray stamps.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/sampling.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/pattern_stamp_mip.h"
#include "nodes/pattern_tile_core.h"

namespace mm {
namespace {

using namespace tilegen;

void tile_generator(NodeContext& c) {
  TileParams p = read_layout(c, "tile_generator");
  p.color = c.f("pattern_color");
  p.lum_random = lib::clamp01(c.f("luminance_random"));
  p.blend = c.i("blending_mode");
  if (p.blend != kAdd && p.blend != kMax && p.blend != kAddSub)
    c.fail("params.blending_mode", "blending_mode must be add, max or add_sub");
  const float background_color = c.f("background_color");
  if (!std::isfinite(p.color) || !std::isfinite(background_color))
    c.fail("params", "tile_generator parameters must be finite numbers");

  const Image* inputs[6];
  for (int k = 0; k < 6; ++k) inputs[k] = c.input("pattern_input_" + std::to_string(k + 1));
  const Image* background = c.input("background");
  const float px_uv = lib::pixel_uv(c);
  const TileLayout layout(p, c.pool);
  const lib::StampMips mips(inputs, p.input_count, p.mipmap, c.pool);
  const float fw = static_cast<float>(c.width), fh = static_cast<float>(c.height);

  lib::generate(c, [&](float u, float v) {
    const float bg = background ? sample_nearest(*background, u, v)[0] : background_color;
    float acc = 0.f;
    layout.visit(u, v, [&](const Tile& t, float qx, float qy) {
      float prof;
      if (p.pattern == lib::kImage) {
        const Image* img = inputs[t.input];
        if (!img) return;
        const lib::MipPyramid* mip = mips.pyramid(t.input);
        const float lod = mip ? lib::stamp_lod(*img, t.hx, t.hy, t.ca, t.sa, fw, fh) : 0.f;
        float smp[4];
        lib::sample_stamp(*img, p.nearest, qx, qy, smp, mip, lod);
        prof = smp[0];
      } else {
        prof = layout.shape(t, qx, qy, px_uv);
      }
      if (p.blend == kMax)
        acc = std::max(acc, prof * t.lum * p.opacity);
      else if (p.blend == kAddSub)
        acc += prof * (2.f * t.lum - 1.f) * p.opacity;  // signed around the background
      else
        acc += prof * t.lum * p.opacity;
    });
    return lib::clamp01(p.blend == kMax ? std::max(bg, acc) : bg + acc);
  });
}

}  // namespace

void register_pattern_tile_generator_nodes(NodeRegistry& r) {
  r.add("tile_generator", tile_generator);
}

}  // namespace mm
