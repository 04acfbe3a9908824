#pragma once
// Images of the engine: contiguous float32, 1 channel (grayscale) or 4 channels (RGBA),
// row-major, interleaved. Sampling wraps around (materials tile).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace mm {

// Pixel buffers of large images are recycled: a buffer of 1 MiB or more goes back to a pool when
// its image dies and the next image of the same size takes it. Fresh allocations of that size
// are mmapped by the C library and page-faulted on first touch, which at 2048² (16-64 MiB per
// image) costs more than most nodes' arithmetic; a recycled buffer is already mapped.
struct PixelBufferRelease {
  size_t floats = 0;
  void operator()(float* p) const noexcept;
};
// Idle bytes the pool may keep (default 1 GiB; 0 empties it and disables recycling).
void set_pixel_pool_limit(uint64_t bytes);
uint64_t pixel_pool_bytes();  // idle bytes held now

class Image {
 public:
  Image() = default;
  Image(int width, int height, int channels);  // zero-filled
  Image(int width, int height, int channels, float fill);
  // Contents left uninitialized: for outputs that a node overwrites completely (saves a pass).
  static Image uninitialized(int width, int height, int channels);

  Image(const Image& o);
  Image& operator=(const Image& o);
  Image(Image&& o) noexcept { swap(o); }
  Image& operator=(Image&& o) noexcept {
    Image tmp(std::move(o));
    swap(tmp);
    return *this;
  }
  void swap(Image& o) noexcept {
    std::swap(w_, o.w_);
    std::swap(h_, o.h_);
    std::swap(c_, o.c_);
    std::swap(n_, o.n_);
    std::swap(px_, o.px_);
  }

  int width() const { return w_; }
  int height() const { return h_; }
  int channels() const { return c_; }
  bool is_color() const { return c_ == 4; }
  bool empty() const { return n_ == 0; }
  size_t pixel_count() const { return static_cast<size_t>(w_) * h_; }
  size_t size() const { return n_; }  // floats
  size_t bytes() const { return n_ * sizeof(float); }

  float* data() { return px_.get(); }
  const float* data() const { return px_.get(); }
  float* row(int y) { return px_.get() + static_cast<size_t>(y) * w_ * c_; }
  const float* row(int y) const { return px_.get() + static_cast<size_t>(y) * w_ * c_; }
  float* at(int x, int y) { return row(y) + static_cast<size_t>(x) * c_; }
  const float* at(int x, int y) const { return row(y) + static_cast<size_t>(x) * c_; }
  // Wrapping access (any x, y).
  const float* at_wrap(int x, int y) const;

  // Same size, channels and bit-identical pixels.
  bool operator==(const Image& o) const;

 private:
  int w_ = 0, h_ = 0, c_ = 0;
  size_t n_ = 0;
  std::unique_ptr<float[], PixelBufferRelease> px_;
};

using ImagePtr = std::shared_ptr<const Image>;

inline int wrap_index(int i, int n) {
  int r = i % n;
  return r < 0 ? r + n : r;
}

// Channel value of a pixel as RGBA: grayscale g reads as (g, g, g, 1).
inline float rgba_channel(const Image& img, const float* px, int ch) {
  if (img.channels() == 4) return px[ch];
  return ch == 3 ? 1.f : px[0];
}

// Converts to the requested channel count: gray -> RGBA (g,g,g,1); RGBA -> gray by mean of RGB.
Image convert_channels(const Image& src, int channels);

// Bilinear resample to a new size, wrapping (used where an input's size differs from the node's).
Image resize_bilinear(const Image& src, int width, int height);

}  // namespace mm
