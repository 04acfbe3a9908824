// Library Parquet 1: a herringbone parquet of planks `plank_ratio` times longer than wide, each
// with its own brightness, separated by a gap and rounded by a bevel. On the lattice of unit
// cells (one plank width) the herringbone is the partition by r = (i - j) mod 2k: cells with
// r < k belong to horizontal planks (k cells along the row), the others to vertical planks (k
// cells down the column); the pattern repeats with period 2k along both axes, so 2k x tiling
// cells per side tile exactly and each plank is named by its (wrapped) first cell.
#include <algorithm>
#include <cmath>
#include <string>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

using lib::clamp01;

float finite(const NodeContext& c, const char* name) {
  const float v = c.f(name);
  if (!std::isfinite(v))
    c.fail(std::string("params.") + name, std::string(name) + " must be a finite number");
  return v;
}

void parquet_1(NodeContext& c) {
  const int tiling = lib::grid_param(c, "Tiling", 1, 64);
  const int k = lib::grid_param(c, "plank_ratio", 1, 16);
  const float gap = std::clamp(finite(c, "gap"), 0.f, 0.9f);
  const float bevel = clamp01(finite(c, "bevel"));
  const float lum_random = clamp01(finite(c, "luminance_random"));
  const int n = 2 * k * tiling;  // cells (plank widths) per side
  const float nf = static_cast<float>(n);
  const float aa = lib::pixel_uv(c) * nf;  // one pixel in cells
  const uint64_t s_lum = lib::stream(c.seed, 701);
  lib::generate(c, [&](float u, float v) {
    const float x = u * nf, y = v * nf;
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
    const float fx = x - static_cast<float>(i), fy = y - static_cast<float>(j);
    const int r = lib::wrap(i - j, 2 * k);
    float along, across;  // cell units inside the plank: [0, k) and [0, 1)
    int pi, pj, orient;
    if (r < k) {  // horizontal plank starting r cells to the left
      along = static_cast<float>(r) + fx;
      across = fy;
      pi = i - r;
      pj = j;
      orient = 0;
    } else {  // vertical plank starting (2k - 1 - r) cells above
      const int up = 2 * k - 1 - r;
      along = static_cast<float>(up) + fy;
      across = fx;
      pi = i;
      pj = j - up;
      orient = 1;
    }
    // Distance to the plank's border minus half the gap on each side, in cells.
    const float half_gap = 0.5f * gap;
    const float e =
        std::min(std::min(along, static_cast<float>(k) - along), std::min(across, 1.f - across)) -
        half_gap;
    const float bw = 0.5f * bevel * (1.f - gap);  // bevel width, cells
    const float profile =
        bw > 0.f ? lib::smoothstep01(e / bw) * clamp01(e / aa + 0.5f) : clamp01(e / aa + 0.5f);
    const float lum =
        1.f - lum_random * lib::rnd(s_lum, lib::wrap(pi, n) * 2 + orient, lib::wrap(pj, n));
    return clamp01(profile * lum);
  });
}

}  // namespace

void register_pattern_parquet_nodes(NodeRegistry& r) {
  r.add("parquet_1", parquet_1);
}

}  // namespace mm
