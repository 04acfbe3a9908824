#pragma once
// FX-map pattern shapes: the value of each built-in pattern at pattern coordinates (x, y) in
// [-1, 1]^2 (the pattern square; the caller only asks inside it) with variation v. The formulas
// are those of the research reimplementation DiffMat (Adobe documents none of them): see
// shared/reference/functions_fxmap.md section 5.5 and docs/fxmap.md.
#include <algorithm>
#include <cmath>

#include "nodes/pattern_kinds.h"

namespace mm::fxmap {

// Pattern type indices as stored in .sbs (patterntype): the one list in pattern_kinds.h.
using namespace pattern_kind;

inline float bell(float r2) {
  float t = 1.f - std::min(r2, 1.f);
  t *= t;
  return t * t;
}

// Smooth falloff 0.25a^3 - 0.75a + 0.5: 1 at a = -1, 0 at a = 1.
inline float cubic_falloff(float a) {
  return 0.25f * a * a * a - 0.75f * a + 0.5f;
}

template <int P>
inline float shape(float x, float y, float v) {
  const float r2 = x * x + y * y;
  if constexpr (P == kSquare) {
    return 1.f;
  } else if constexpr (P == kDisc) {
    return r2 <= 1.f ? 1.f : 0.f;
  } else if constexpr (P == kParaboloid) {
    return std::max(1.f - r2, 0.f);
  } else if constexpr (P == kBell) {
    return bell(r2);
  } else if constexpr (P == kGaussian) {
    return std::exp(-r2 * (1.f / 0.09f));
  } else if constexpr (P == kThorn) {
    float t = 1.f - std::min(std::sqrt(r2), 1.f);
    t *= t;
    return t * t;
  } else if constexpr (P == kPyramid) {
    return std::max(1.f - std::max(std::abs(x), std::abs(y)), 0.f);
  } else if constexpr (P == kBrick) {
    // Flat top with smooth edges over the outer v/2 of each axis.
    if (v <= 0.f) return 1.f;
    auto w = [v](float t) {
      t = std::min(std::abs(t), 1.f);
      if (t <= 1.f - v) return 1.f;
      return cubic_falloff((t - (1.f - v)) / (v * 0.5f) - 1.f);
    };
    return w(x) * w(y);
  } else if constexpr (P == kGradation) {
    return (x + 1.f) * 0.5f * std::max(1.f - v, 0.f);
  } else if constexpr (P == kWaves) {
    constexpr float kPi = 3.14159265358979f;
    return std::max(1.f - r2, 0.f) * (std::cos(x * (12.f * v + 3.f) * kPi) + 1.f) * 0.5f;
  } else if constexpr (P == kHalfBell) {
    const float b = bell(r2);
    if (x <= 0.f) return b;
    // Right half fades out with a cubic over 1 - v; v >= 1 is the limit (right half 0).
    if (v >= 1.f) return 0.f;
    const float a = std::min(x / (1.f - v), 1.f);
    return b * (2.f * a * a * a - 3.f * a * a + 1.f);
  } else if constexpr (P == kRidgedBell) {
    const float t = 1.f - std::min(std::abs(x), 1.f);
    return bell(r2) * t * t;
  } else if constexpr (P == kCrescent) {
    if (v >= 1.f) return 0.f;
    const float q = std::min(r2, 1.f);
    const float donut = 6.75f * q * (1.f - q) * (1.f - q);
    const float a = std::min((x + v) / (1.f - v), 1.f);
    return donut * cubic_falloff(a);
  } else if constexpr (P == kCapsule) {
    const float t = (1.f - std::sqrt(0.05f) - 0.006f) * std::max(v, 0.f);
    const float dx = std::max(std::abs(x) - t, 0.f);
    return std::max(1.f - 20.f * (dx * dx + y * y), 0.f);
  } else if constexpr (P == kCone) {
    return std::max(1.f - std::sqrt(r2), 0.f);
  } else if constexpr (P == kGradationOffset) {
    return (x + 1.f) * 0.5f + v;
  } else {
    static_assert(P >= kSquare && P < kFxMapCount, "not a shape pattern");
    return 0.f;
  }
}

}  // namespace mm::fxmap
