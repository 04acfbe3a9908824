// Library RT AO (ray-traced ambient occlusion, rt_ao_v2.sbs): for every pixel of a height map,
// `samples` rays leave the surface inside a cone around its normal (spread_angle 1: the whole
// hemisphere; cosine or uniform distribution) and march over the height field, which wraps, up
// to max_distance; the output is the fraction of rays that escape. A height-field ray march
// stands in for Substance's GPU ray tracer.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/hash.h"
#include "core/sampling.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

void rt_ao(NodeContext& c) {
  const Image* in = c.input("input");
  Image& out = c.new_output_uninit(0);
  const int w = out.width(), h = out.height();
  if (!in) {  // nothing occludes a missing height map
    std::fill(out.data(), out.data() + out.size(), 1.f);
    return;
  }
  const int samples = lib::grid_param(c, "samples", 1, 1024);
  const int distribution = c.i("distribution");
  const float max_distance = c.f("max_distance");
  const float spread = c.f("spread_angle");
  // Height scale: heights in image widths (the image spans one unit along x).
  float z_scale;
  if (c.b("use_physical_size")) {
    const Float3 size = c.f3("physical_size");
    if (!(size[0] > 0.f) || !std::isfinite(size[2]))
      c.fail("params.physical_size", "physical_size needs a positive width and a finite depth");
    z_scale = size[2] / size[0];
  } else {
    z_scale = c.f("height_scale");
  }
  if (!std::isfinite(z_scale) || !std::isfinite(max_distance) || !std::isfinite(spread))
    c.fail("params", "rt_ao parameters must be finite numbers");
  if (max_distance < 0.f) c.fail("params.max_distance", "max_distance must not be negative");
  const float cone = kPi * 0.5f * std::clamp(spread, 1e-3f, 1.f);  // half-angle

  // Heights (times the scale) of the input, which the engine conformed to this size.
  std::vector<float> z(static_cast<size_t>(w) * h);
  float z_max = 0.f;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      z[static_cast<size_t>(y) * w + x] = in->at(x, y)[0] * z_scale;
      z_max = std::max(z_max, z[static_cast<size_t>(y) * w + x]);
    }
  auto height = [&](float px, float py) {  // bilinear, wrapped, in pixels
    const float fx = std::floor(px), fy = std::floor(py);
    const float tx = px - fx, ty = py - fy;
    const int x0 = lib::wrap(static_cast<int>(fx), w), y0 = lib::wrap(static_cast<int>(fy), h);
    const int x1 = x0 + 1 == w ? 0 : x0 + 1, y1 = y0 + 1 == h ? 0 : y0 + 1;
    const float a = z[static_cast<size_t>(y0) * w + x0], b = z[static_cast<size_t>(y0) * w + x1];
    const float cc = z[static_cast<size_t>(y1) * w + x0], d = z[static_cast<size_t>(y1) * w + x1];
    return (a + (b - a) * tx) + ((cc + (d - cc) * tx) - (a + (b - a) * tx)) * ty;
  };
  const float px_size = 1.f / static_cast<float>(w);  // one pixel in image widths
  const float reach_px = max_distance * static_cast<float>(w);
  // About one step per pixel, at most 256 steps per ray.
  const int steps = std::clamp(static_cast<int>(std::ceil(reach_px)), 1, 256);
  const float sin2_cone = std::sin(cone) * std::sin(cone), cos_cone = std::cos(cone);
  const uint64_t s_rot = hash_u64(0x72745f616fULL, static_cast<uint64_t>(w) << 32 | h);

  parallel_rows(c.pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* row = out.row(y);
      for (int x = 0; x < w; ++x) {
        const float z0 = z[static_cast<size_t>(y) * w + x];
        // Surface normal from central differences (heights and distances in image widths).
        const float gx = (z[static_cast<size_t>(y) * w + (x + 1) % w] -
                          z[static_cast<size_t>(y) * w + (x + w - 1) % w]) /
                         (2.f * px_size);
        const float gy = (z[static_cast<size_t>((y + 1) % h) * w + x] -
                          z[static_cast<size_t>((y + h - 1) % h) * w + x]) /
                         (2.f * px_size);
        float n[3] = {-gx, -gy, 1.f};
        const float nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + 1.f);
        for (float& k : n) k /= nl;
        // Tangent frame around n.
        float t[3] = {1.f - n[0] * n[0], -n[0] * n[1], -n[0] * n[2]};
        const float tl = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        for (float& k : t) k /= tl;
        const float b[3] = {n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
                            n[0] * t[1] - n[1] * t[0]};
        // A stratified set of directions turned by a per-pixel angle (less structured noise).
        const float turn = hash_float(s_rot, static_cast<uint64_t>(y) * w + x);
        int open = 0;
        for (int k = 0; k < samples; ++k) {
          const float e1 = (static_cast<float>(k) + 0.5f) / static_cast<float>(samples);
          const float e2 = lib::fract(static_cast<float>(k) * 0.6180339887f + turn);
          float sin_t, cos_t;
          if (distribution == 1) {  // uniform over the cone's solid angle
            cos_t = 1.f - e1 * (1.f - cos_cone);
            sin_t = std::sqrt(std::max(1.f - cos_t * cos_t, 0.f));
          } else {  // cosine-weighted, restricted to the cone
            sin_t = std::sqrt(e1 * sin2_cone);
            cos_t = std::sqrt(std::max(1.f - sin_t * sin_t, 0.f));
          }
          const float phi = 2.f * kPi * e2;
          const float ct = sin_t * std::cos(phi), cb = sin_t * std::sin(phi);
          float d[3];
          for (int q = 0; q < 3; ++q) d[q] = ct * t[q] + cb * b[q] + cos_t * n[q];
          if (d[2] <= 0.f) continue;  // into the surface plane: counts as occluded
          // March: horizontal length up to max_distance, in pixels; z in image widths.
          const float horiz = std::sqrt(d[0] * d[0] + d[1] * d[1]);
          bool hit = false;
          if (horiz > 1e-6f) {
            const float step_px = reach_px / static_cast<float>(steps);
            const float dz = d[2] / horiz * step_px * px_size;  // rise per step
            const float sx = d[0] / horiz * step_px, sy = d[1] / horiz * step_px;
            float rx = static_cast<float>(x), ry = static_cast<float>(y);
            float rz = z0 + 1e-4f;
            for (int s = 0; s < steps; ++s) {
              rx += sx;
              ry += sy;
              rz += dz;
              if (rz > z_max) break;  // above everything: escaped
              if (height(rx, ry) > rz) {
                hit = true;
                break;
              }
            }
          }
          if (!hit) ++open;
        }
        row[x] = static_cast<float>(open) / static_cast<float>(samples);
      }
    }
  });
}

}  // namespace

void register_filter_rt_ao_nodes(NodeRegistry& r) {
  r.add("rt_ao", rt_ao);
}

}  // namespace mm
