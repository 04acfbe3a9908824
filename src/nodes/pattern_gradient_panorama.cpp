// Library panorama gradients for lat-long (equirectangular) environment maps: u is the
// longitude (one turn across the image, so the result wraps horizontally), v the latitude from
// the zenith (v = 0, +90°) to the nadir (v = 1, -90°).
//  - Panorama Gradient Linear: top_color above the latitude of point_position.x, bottom_color
//    below point_position.y, a linear ramp in v between them.
//  - Panorama Gradient 2 Points: a gradient between two directions on the sphere: the colour
//    at a direction d is mix(top_color, bottom_color, a1 / (a1 + a2)) with a1, a2 the great-
//    circle angles from d to point_1_position and point_2_position (given as lat-long UV).
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <string>

#include "core/thread_pool.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Writes mix(a, b, t(u, v)) into output 0 (RGB, alpha 1; luminance if gray was asked for).
template <class Fn>
void fill_mix(NodeContext& c, const Float3& a, const Float3& b, Fn&& t_of) {
  lib::generate_rgba(c, [&](float u, float v, float* res) {
    const float t = lib::clamp01(t_of(u, v));
    for (int k = 0; k < 3; ++k) res[k] = lib::clamp01(a[k] + (b[k] - a[k]) * t);
    res[3] = 1.f;
  });
}

void check_finite(NodeContext& c, const char* node, std::initializer_list<float> vs) {
  for (float v : vs)
    if (!std::isfinite(v))
      c.fail("params", std::string(node) + " parameters must be finite numbers");
}

void panorama_gradient_linear(NodeContext& c) {
  const Float3 top = c.f3("top_color"), bottom = c.f3("bottom_color");
  const Float2 pos = c.f2("point_position");
  check_finite(c, "panorama_gradient_linear",
               {top[0], top[1], top[2], bottom[0], bottom[1], bottom[2], pos[0], pos[1]});
  const float lo = std::min(pos[0], pos[1]), hi = std::max(pos[0], pos[1]);
  fill_mix(c, top, bottom, [&](float, float v) {
    if (hi - lo < 1e-6f) return v < lo ? 0.f : 1.f;  // a hard horizon
    return (v - lo) / (hi - lo);
  });
}

// Unit direction of lat-long UV (u: longitude, v: 0 at the zenith).
inline void direction(float u, float v, float* d) {
  const float lon = 2.f * kPi * u, polar = kPi * v;
  d[0] = std::sin(polar) * std::cos(lon);
  d[1] = std::sin(polar) * std::sin(lon);
  d[2] = std::cos(polar);
}

inline float angle_between(const float* a, const float* b) {
  const float dot = std::clamp(a[0] * b[0] + a[1] * b[1] + a[2] * b[2], -1.f, 1.f);
  return std::acos(dot);
}

void panorama_gradient_2_points(NodeContext& c) {
  const Float3 top = c.f3("top_color"), bottom = c.f3("bottom_color");
  const Float2 p1 = c.f2("point_1_position"), p2 = c.f2("point_2_position");
  check_finite(
      c, "panorama_gradient_2_points",
      {top[0], top[1], top[2], bottom[0], bottom[1], bottom[2], p1[0], p1[1], p2[0], p2[1]});
  float d1[3], d2[3];
  direction(p1[0], lib::clamp01(p1[1]), d1);
  direction(p2[0], lib::clamp01(p2[1]), d2);
  fill_mix(c, top, bottom, [&](float u, float v) {
    float d[3];
    direction(u, v, d);
    const float a1 = angle_between(d, d1), a2 = angle_between(d, d2);
    return a1 + a2 > 1e-6f ? a1 / (a1 + a2) : 0.f;
  });
}

}  // namespace

void register_pattern_gradient_panorama_nodes(NodeRegistry& r) {
  r.add("panorama_gradient_linear", panorama_gradient_linear);
  r.add("panorama_gradient_2_points", panorama_gradient_2_points);
}

}  // namespace mm
