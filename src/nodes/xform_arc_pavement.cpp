// Arc Pavement: a pattern generator that lays copies of an input stone along the arcs of a
// fish-scale (segmental arc) pavement. Built like Shape Mapper: each arc is a half disc whose
// concentric rings are filled with copies of the stone mapped along the ring.
#include <algorithm>
#include <cmath>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"
#include "nodes/xform_common.h"

namespace mm {
namespace {

constexpr int kRings = 3;         // concentric rings per arc
constexpr double kRadius = 0.75;  // arc radius in cells (covers the plane with half-cell rows)

// The stone used when no pattern is connected: a bevelled square.
float default_stone(double u, double v) {
  const double d = std::min(std::min(u, 1.0 - u), std::min(v, 1.0 - v));
  return lib::smoothstep01(static_cast<float>(d / 0.12));
}

void arc_pavement(NodeContext& c) {
  const int scale = c.i("scale");
  if (scale < 1 || scale > 64) c.fail("params.scale", "scale must be between 1 and 64");
  const int amount = c.i("pattern_amount");
  if (amount < 1 || amount > 256)
    c.fail("params.pattern_amount", "pattern_amount must be between 1 and 256");
  const Image* stone = c.inputs[0];
  const xform::Sampler s;  // wraps: the stone is read in [0, 1]^2
  const double pi = std::numbers::pi;
  lib::generate(c, [&](float u, float v) -> float {
    // Cell units: arc centres at (i + (j odd) / 2, j / 2); an arc covers the half disc above
    // its centre, and the lowest row in front wins.
    const double px = u * scale, py = v * scale;
    const int j0 = static_cast<int>(std::ceil(2.0 * py));
    for (int j = j0 + 1; j >= j0; --j) {
      const double cy = 0.5 * j;
      if (cy < py) continue;
      const double shift = (lib::wrap(j, 2 * scale) % 2) * 0.5;
      const double i0 = std::floor(px - shift);
      for (int di = 0; di <= 1; ++di) {
        const double cx = i0 + di + shift;
        const double dx = px - cx, dy = py - cy;  // dy <= 0: above the centre
        const double r = std::hypot(dx, dy) / kRadius;
        if (r > 1.0) continue;
        const double t = std::atan2(-dy, dx) / pi;  // 0 at the right, 1 at the left
        const int ring = std::min(static_cast<int>((1.0 - r) * kRings), kRings - 1);
        const int n =
            std::max(1, static_cast<int>(std::lround(amount * (1.0 - (ring + 0.5) / kRings))));
        const double along = std::clamp(t, 0.0, 1.0) * n;
        const double su = along - std::floor(along);
        const double sv = (1.0 - r) * kRings - ring;  // 0 at the ring's outer edge
        if (!stone) return default_stone(su, sv);
        float px_val[4];
        s(*stone, su, sv, px_val);
        return px_val[0];
      }
    }
    return 0.f;
  });
}

}  // namespace

void register_xform_arc_pavement_nodes(NodeRegistry& r) {
  r.add("arc_pavement", arc_pavement);
}

}  // namespace mm
