// Library linear gradients: gradient_linear_1 (sawtooth ramp) and gradient_linear_2 (smooth
// black-white-black parabola), repeated Tiling times and turned in quarter turns.
#include <cmath>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

// Position along the gradient axis in [0, 1] for a rotation in quarter turns (clockwise): turn 0
// runs from the bottom (0) to the top (1), turn 1 from left to right, turn 2 from top to bottom,
// turn 3 from right to left.
inline float axis_pos(int quarter, float u, float v) {
  switch (quarter & 3) {
    case 0:
      return 1.f - v;
    case 1:
      return u;
    case 2:
      return v;
    default:
      return 1.f - u;
  }
}

void gradient_linear_1(NodeContext& c) {
  const int tiling = lib::grid_param(c, "Tiling", 1, 256);
  const int rot = c.i("rotation");
  if (rot < 0 || rot > 3)
    c.fail("params.rotation", "rotation must be one of the four quarter turns");
  const float t = static_cast<float>(tiling);
  lib::generate(c, [&](float u, float v) { return lib::fract(t * axis_pos(rot, u, v)); });
}

void gradient_linear_2(NodeContext& c) {
  const int tiling = lib::grid_param(c, "Tiling", 1, 256);
  const int rot = c.i("rotation");
  if (rot < 0 || rot > 1) c.fail("params.rotation", "rotation must be 0 or 90 degrees");
  const float t = static_cast<float>(tiling);
  lib::generate(c, [&](float u, float v) {
    // s in [-1, 1) within every repetition: 1 - s² is 0 at the tile edges and 1 in the middle.
    const float s = 2.f * lib::fract(t * (rot == 0 ? v : u)) - 1.f;
    return 1.f - s * s;
  });
}

}  // namespace

void register_pattern_gradient_linear_nodes(NodeRegistry& r) {
  r.add("gradient_linear_1", gradient_linear_1);
  r.add("gradient_linear_2", gradient_linear_2);
}

}  // namespace mm
