#include "nodes/pattern_stamp_mip.h"

#include <algorithm>
#include <cmath>

#include "core/sampling.h"

namespace mm::lib {
namespace {

Image box_down_wrap(const Image& in, ThreadPool& pool) {
  const int iw = in.width(), ih = in.height(), nc = in.channels();
  const int w = std::max(1, iw / 2), h = std::max(1, ih / 2);
  Image out = Image::uninitialized(w, h, nc);
  parallel_rows(pool, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* a = in.row(2 * y % ih);
      const float* b = in.row((2 * y + 1) % ih);
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        const int xa = 2 * x % iw, xb = (2 * x + 1) % iw;
        for (int k = 0; k < nc; ++k)
          o[x * nc + k] =
              0.25f * ((a[xa * nc + k] + a[xb * nc + k]) + (b[xa * nc + k] + b[xb * nc + k]));
      }
    }
  });
  return out;
}

}  // namespace

MipPyramid mip_pyramid(const Image& img, ThreadPool& pool) {
  MipPyramid m;
  m.base = &img;
  while (m.level(m.levels() - 1).width() > 1 || m.level(m.levels() - 1).height() > 1)
    m.coarser.push_back(box_down_wrap(m.level(m.levels() - 1), pool));
  return m;
}

StampMips::StampMips(const Image* const* inputs, int n, bool build, ThreadPool& pool) {
  if (!build) return;
  mips_.resize(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k)
    if (inputs[k]) mips_[static_cast<size_t>(k)] = mip_pyramid(*inputs[k], pool);
}

float stamp_lod(const Image& img, float hx, float hy, float ca, float sa, float fw, float fh) {
  // d(su, sv) / d(pixel) in texels: su = (ca du + sa dv) / (2 hx), sv = (-sa du + ca dv) / (2 hy)
  // (a mirrored or oppositely turned stamp changes signs only).
  const float tw = static_cast<float>(img.width()) / (2.f * hx);
  const float th = static_cast<float>(img.height()) / (2.f * hy);
  const float ax = tw * ca / fw, bx = -th * sa / fw;  // one pixel along x
  const float ay = tw * sa / fh, by = th * ca / fh;   // one pixel along y
  const float rho2 = std::max(ax * ax + bx * bx, ay * ay + by * by);
  // (The cap keeps the int conversion in sample_mip defined.)
  return rho2 > 1.f ? std::min(0.5f * std::log2(rho2), 64.f) : 0.f;
}

void sample_mip(const MipPyramid& m, float lod, float u, float v, float* out) {
  const int last = m.levels() - 1;
  const int l0 = std::min(static_cast<int>(lod), last);
  const float f = l0 < last ? lod - static_cast<float>(l0) : 0.f;
  sample_bilinear(m.level(l0), u, v, out);
  if (f > 0.f) {
    float hi[4];
    sample_bilinear(m.level(l0 + 1), u, v, hi);
    for (int k = 0; k < m.base->channels(); ++k) out[k] += (hi[k] - out[k]) * f;
  }
}

}  // namespace mm::lib
