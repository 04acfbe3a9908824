#pragma once
// Sampling helpers shared by filters: wrap-around bilinear and nearest lookups in UV space
// (origin top-left, y down, pixel centres at (i + 0.5) / N).
#include <cmath>

#include "core/image.h"

namespace mm {

// Bilinear sample at UV (u, v) with wrap-around on both axes; writes img.channels() floats.
inline void sample_bilinear(const Image& img, float u, float v, float* out) {
  const int w = img.width(), h = img.height(), c = img.channels();
  float fx = u * w - 0.5f, fy = v * h - 0.5f;
  float flx = std::floor(fx), fly = std::floor(fy);
  int x0 = static_cast<int>(flx), y0 = static_cast<int>(fly);
  float tx = fx - flx, ty = fy - fly;
  int xa = wrap_index(x0, w), xb = wrap_index(x0 + 1, w);
  int ya = wrap_index(y0, h), yb = wrap_index(y0 + 1, h);
  const float* a = img.at(xa, ya);
  const float* b = img.at(xb, ya);
  const float* cc = img.at(xa, yb);
  const float* d = img.at(xb, yb);
  for (int k = 0; k < c; ++k) {
    float top = a[k] + (b[k] - a[k]) * tx;
    float bot = cc[k] + (d[k] - cc[k]) * tx;
    out[k] = top + (bot - top) * ty;
  }
}

// Nearest-pixel sample at UV with wrap-around.
inline const float* sample_nearest(const Image& img, float u, float v) {
  int x = static_cast<int>(std::floor(u * img.width()));
  int y = static_cast<int>(std::floor(v * img.height()));
  return img.at_wrap(x, y);
}

}  // namespace mm
