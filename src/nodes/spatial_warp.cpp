// Warp (along the slope of a gradient input) and Directional Warp (along a fixed direction).
#include <cmath>

#include "engine/engine.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/spatial_common.h"

namespace mm {
namespace {

using spatial::Edge;

void warp(NodeContext& c) {
  Image zero;
  const Image& in = spatial::input_or_zero(c, 0, zero, c.output_channels[0]);
  const Image* grad = c.inputs[1];
  if (!grad) {  // flat gradient: nothing moves
    spatial::pass_through(c, 0, in);
    return;
  }
  const float intensity = c.f("intensity");
  if (!std::isfinite(intensity)) c.fail("params.intensity", "intensity must be a finite number");
  const int w = c.width, h = c.height, ch = in.channels();
  const bool wx = c.tiling & 1, wy = c.tiling & 2;
  const Edge ex = spatial::edge_x(c.tiling, Edge::Clamp),
             ey = spatial::edge_y(c.tiling, Edge::Clamp);
  // d_uv = intensity / 256 * N * delta; in pixels that is intensity / 256 * N^2 * delta.
  const double kx = intensity / 256.0 * w * w, ky = intensity / 256.0 * h * h;
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* g = grad->row(y);
      // Backward differences; at a non-tiled border the missing neighbour is the pixel itself.
      const float* gu = grad->row(wy ? wrap_index(y - 1, h) : std::max(y - 1, 0));
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        const int xl = wx ? wrap_index(x - 1, w) : std::max(x - 1, 0);
        const double dx = (g[x] - g[xl]) * kx, dy = (g[x] - gu[x]) * ky;
        spatial::bilinear_tap(in, x + dx, y + dy, ex, ey, nullptr, o + x * ch);
      }
    }
  });
}

void directionalwarp(NodeContext& c) {
  Image zero;
  const Image& in = spatial::input_or_zero(c, 0, zero, c.output_channels[0]);
  const Image* map = c.inputs[1];
  const float intensity = c.f("intensity");
  const float angle = c.f("warpangle");
  if (!std::isfinite(intensity)) c.fail("params.intensity", "intensity must be a finite number");
  if (!std::isfinite(angle)) c.fail("params.warpangle", "angle must be a finite number");
  if (!map || intensity == 0.f) {  // an unconnected intensity map reads as 0: no shift
    spatial::pass_through(c, 0, in);
    return;
  }
  const int w = c.width, h = c.height, ch = in.channels();
  const double a = 2.0 * spatial::kPi * angle;
  const double len = intensity * spatial::pixel_scale(c);
  const double ux = len * std::cos(a), uy = len * std::sin(a);
  const Edge ex = spatial::edge_x(c.tiling, Edge::Clamp),
             ey = spatial::edge_y(c.tiling, Edge::Clamp);
  Image& out = c.new_output_uninit(0);
  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* m = map->row(y);
      float* o = out.row(y);
      for (int x = 0; x < w; ++x)
        spatial::bilinear_tap(in, x + m[x] * ux, y + m[x] * uy, ex, ey, nullptr, o + x * ch);
    }
  });
}

}  // namespace

void register_spatial_warp_nodes(NodeRegistry& r) {
  r.add("warp", warp);
  r.add("directionalwarp", directionalwarp);
}

}  // namespace mm
