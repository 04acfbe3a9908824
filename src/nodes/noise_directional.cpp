// Library noises with direction or scattered discs: anisotropic_noise, directional_noise,
// moisture_noise. Our own constructions on integer lattices (so they tile); see the catalog
// notes for what each matches.
#include <cmath>

#include "engine/node_context.h"
#include "engine/node_registry.h"
#include "nodes/lib_common.h"

namespace mm {
namespace {

using lib::kTau;

// Anisotropic noise: Y strips (rows), each holding X random values along its length that fade
// into each other over `smoothness` of the segment, linearly or with a smooth (Gaussian-like)
// curve. Every strip is shifted along its length by a random phase plus `disorder` whole
// periods, so animating disorder slides the strips and loops.
void anisotropic_noise(NodeContext& c) {
  const int nx = lib::grid_param(c, "X_Amount", 1, 4096);
  const bool rotate = c.b("rotate");
  int ny = c.b("Y_Amount_By_Resolution") ? (rotate ? c.width : c.height)
                                         : lib::grid_param(c, "Y_Amount", 1, 8192);
  const float smooth = lib::clamp01(c.f("Smoothness"));
  const float interp = lib::clamp01(c.f("Smoothness_Interpolation"));
  const float disorder = c.f("disorder");
  const uint64_t s_val = lib::stream(c.seed, 71), s_phase = lib::stream(c.seed, 72);
  lib::generate(c, [&](float u, float v) {
    if (rotate) std::swap(u, v);
    const int row = std::min(static_cast<int>(v * static_cast<float>(ny)), ny - 1);
    const float phase = lib::fract(lib::rnd(s_phase, row) + disorder);
    const float x = (u + phase) * static_cast<float>(nx) - 0.5f;
    const float fk = std::floor(x);
    const float f = x - fk;
    const int k = static_cast<int>(fk);
    const float a = lib::rnd(s_val, lib::wrap(k, nx), row);
    const float b = lib::rnd(s_val, lib::wrap(k + 1, nx), row);
    float g;
    if (smooth <= 0.f) {
      g = f >= 0.5f ? 1.f : 0.f;
    } else {
      g = lib::clamp01((f - 0.5f) / smooth + 0.5f);
      g += (lib::smoothstep01(g) - g) * interp;
    }
    return a + (b - a) * g;
  });
}

// Directional noise: three octaves of elongated bells (8:1), all turned by `angle` plus a
// per-stamp random part, with signed random amplitudes around 0.5: streaks along the angle.
void directional_noise(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  const float disorder = c.f("disorder");
  const float angle = c.f("angle"), angle_random = c.f("angle_random");
  if (!std::isfinite(angle) || !std::isfinite(angle_random))
    c.fail("params.angle", "angle and angle_random must be finite numbers");
  constexpr int kOctaves = 3;
  constexpr float kLong = 2.f, kShort = 0.25f;  // half-sizes in cells
  struct Oct {
    int n;
    float w;
    uint64_t s_val, s_dir, s_ang;
  } oct[kOctaves];
  for (int d = 0; d < kOctaves; ++d)
    oct[d] = {scale << d, std::pow(0.6f, static_cast<float>(d)), lib::stream(c.seed, 80 + 3 * d),
              lib::stream(c.seed, 81 + 3 * d), lib::stream(c.seed, 82 + 3 * d)};
  lib::generate(c, [&](float u, float v) {
    float sum = 0.f;
    for (const Oct& o : oct) {
      if (o.n > std::min(c.width, c.height)) break;
      float s = 0.f;
      lib::for_cells(u, v, o.n, o.n, kLong + 0.25f, [&](int i, int j, float lx, float ly) {
        const float jd = kTau * (lib::rnd(o.s_dir, i, j) + disorder);
        const float dx = lx - 0.5f - 0.25f * std::cos(jd), dy = ly - 0.5f - 0.25f * std::sin(jd);
        const float a = kTau * (angle + (2.f * lib::rnd(o.s_ang, i, j) - 1.f) * angle_random);
        const float ca = std::cos(a), sa = std::sin(a);
        // Image rows grow downwards: a positive angle turns counter-clockwise on screen.
        const float along = (ca * dx - sa * dy) / kLong, across = (sa * dx + ca * dy) / kShort;
        const float r2 = along * along + across * across;
        if (r2 >= 1.f) return;
        const float t = r2 - 1.f;
        s += (2.f * lib::rnd(o.s_val, i, j) - 1.f) * t * t * t * t;
      });
      sum += o.w * s;
    }
    return lib::clamp01(0.5f + 0.35f * sum);
  });
}

// Moisture noise: discs of random size, hardness and sign scattered over four octaves, adding to
// or subtracting from a base gray; global_opacity 0 leaves the flat gray.
void moisture_noise(NodeContext& c) {
  const int scale = lib::grid_param(c, "scale", 1, 256);
  const float disorder = c.f("disorder");
  const Float2 psize = c.f2("pattern_size");
  const float pangle = c.f("pattern_angle"), pangle_random = c.f("pattern_angle_random");
  const float opacity = c.f("global_opacity");
  if (!(psize[0] > 0.f && psize[1] > 0.f) || !std::isfinite(psize[0]) || !std::isfinite(psize[1]))
    c.fail("params.pattern_size", "pattern_size must be positive");
  constexpr int kOctaves = 4;
  struct Oct {
    int n;
    float w;
    uint64_t s_val, s_dir, s_size, s_hard, s_ang;
  } oct[kOctaves];
  for (int d = 0; d < kOctaves; ++d)
    oct[d] = {scale << (d + 1),
              std::pow(0.65f, static_cast<float>(d)),
              lib::stream(c.seed, 90 + 5 * d),
              lib::stream(c.seed, 91 + 5 * d),
              lib::stream(c.seed, 92 + 5 * d),
              lib::stream(c.seed, 93 + 5 * d),
              lib::stream(c.seed, 94 + 5 * d)};
  const float max_half = 0.9f * std::max(psize[0], psize[1]);  // cells
  lib::generate(c, [&](float u, float v) {
    float sum = 0.f;
    for (const Oct& o : oct) {
      if (o.n > std::min(c.width, c.height)) break;
      lib::for_cells(u, v, o.n, o.n, max_half + 0.3f, [&](int i, int j, float lx, float ly) {
        const float jd = kTau * (lib::rnd(o.s_dir, i, j) + disorder);
        const float dx = lx - 0.5f - 0.3f * std::cos(jd), dy = ly - 0.5f - 0.3f * std::sin(jd);
        const float size = 0.3f + 0.6f * lib::rnd(o.s_size, i, j);  // radius in cells
        const float a = kTau * (pangle + (2.f * lib::rnd(o.s_ang, i, j) - 1.f) * pangle_random);
        const float ca = std::cos(a), sa = std::sin(a);
        const float px = (ca * dx + sa * dy) / (size * psize[0]);
        const float py = (-sa * dx + ca * dy) / (size * psize[1]);
        const float r = std::sqrt(px * px + py * py);
        if (r >= 1.f) return;
        const float hard = 0.9f * lib::rnd(o.s_hard, i, j);
        const float prof = lib::smoothstep01((1.f - r) / (1.f - hard));
        sum += o.w * (2.f * lib::rnd(o.s_val, i, j) - 1.f) * prof;
      });
    }
    return lib::clamp01(0.5f + 0.45f * opacity * sum);
  });
}

}  // namespace

void register_noise_directional_nodes(NodeRegistry& r) {
  r.add("anisotropic_noise", anisotropic_noise);
  r.add("directional_noise", directional_noise);
  r.add("moisture_noise", moisture_noise);
}

}  // namespace mm
