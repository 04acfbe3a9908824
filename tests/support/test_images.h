#pragma once
// Synthetic test images shared by the node tests: images from a per-pixel function, and
// wrap-around shifts (for tiling-seam tests: shifting a periodic input shifts the output).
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
