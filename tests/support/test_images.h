#pragma once
// Synthetic test images shared by the node tests: images from a per-pixel function, periodic
// disc masks and shapes, and wrap-around shifts (for tiling-seam tests: shifting a periodic
// input shifts the output).
#include <functional>

#include "core/image.h"

namespace mm::test {

// Image whose pixel (x, y) is fn(x, y) (gray) or fn(x, y, k) per channel.
inline Image gray_image(int w, int h, const std::function<float(int, int)>& fn) {
  Image img(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) *img.at(x, y) = fn(x, y);
  return img;
}
inline Image color_image(int w, int h, const std::function<float(int, int, int)>& fn) {
  Image img(w, h, 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 4; ++k) img.at(x, y)[k] = fn(x, y, k);
  return img;
}

// A binary periodic mask: one disc of radius 0.3 x (n / 2) px per tile of n / 2 px (four discs).
inline Image disc_mask(int n = 64) {
  return gray_image(n, n, [n](int x, int y) {
    const int t = n / 2;
    const float dx = (x % t) - t / 2 + 0.5f, dy = (y % t) - t / 2 + 0.5f;
    return dx * dx + dy * dy < (t * 0.3f) * (t * 0.3f) ? 1.f : 0.f;
  });
}
// The disc mask as a premultiplied orange RGBA shape of alpha 0.6 (semi-transparent, so shape
// filters' premultiplication options show).
inline Image disc_shape(int n = 64) {
  const Image m = disc_mask(n);
  return color_image(n, n, [&m](int x, int y, int k) {
    const float a = *m.at(x, y);
    const float rgb[3] = {1.f, 0.5f, 0.1f};
    return k == 3 ? 0.6f * a : 0.6f * a * rgb[k];
  });
}

// Shifts an image by (dx, dy) pixels with wrap-around: out(x, y) = in(x - dx, y - dy).
inline Image shift_wrap(const Image& in, int dx, int dy) {
  Image out(in.width(), in.height(), in.channels());
  for (int y = 0; y < in.height(); ++y)
    for (int x = 0; x < in.width(); ++x) {
      const float* s = in.at_wrap(x - dx, y - dy);
      for (int k = 0; k < in.channels(); ++k) out.at(x, y)[k] = s[k];
    }
  return out;
}

}  // namespace mm::test
