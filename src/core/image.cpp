#include "core/image.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>

#include "core/diagnostic.h"

namespace mm {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kPoolEnabled = false;  // keep use-after-free detectable
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kPoolEnabled = false;
#else
constexpr bool kPoolEnabled = true;
#endif
#else
constexpr bool kPoolEnabled = true;
#endif

constexpr size_t kPoolMinFloats = (size_t(1) << 20) / sizeof(float);

struct PixelPool {
  std::mutex mu;
  std::multimap<size_t, float*> idle;  // by size in floats
  uint64_t bytes = 0;
  uint64_t limit = uint64_t(1) << 30;

  float* take(size_t n) {
    if (kPoolEnabled && n >= kPoolMinFloats) {
      std::lock_guard<std::mutex> lock(mu);
      auto it = idle.find(n);
      if (it != idle.end()) {
        float* p = it->second;
        idle.erase(it);
        bytes -= n * sizeof(float);
        return p;
      }
    }
    return new float[n];  // default-initialized: no zeroing pass
  }
  void give(float* p, size_t n) noexcept {
    if (kPoolEnabled && n >= kPoolMinFloats) {
      std::lock_guard<std::mutex> lock(mu);
      if (bytes + n * sizeof(float) <= limit) {
        try {
          idle.emplace(n, p);
          bytes += n * sizeof(float);
          return;
        } catch (...) {  // no memory for the entry: free the buffer instead
        }
      }
    }
    delete[] p;
  }
  void trim(uint64_t to) {
    std::lock_guard<std::mutex> lock(mu);
    // Largest buffers first: they cost the most to keep.
    while (bytes > to && !idle.empty()) {
      auto it = std::prev(idle.end());
      bytes -= it->first * sizeof(float);
      delete[] it->second;
      idle.erase(it);
    }
  }
};

PixelPool& pool() {
  static PixelPool* p = new PixelPool;  // never destroyed: images may die during static exit
  return *p;
}

}  // namespace

void PixelBufferRelease::operator()(float* p) const noexcept {
  if (p) pool().give(p, floats);
}

void set_pixel_pool_limit(uint64_t bytes) {
  {
    std::lock_guard<std::mutex> lock(pool().mu);
    pool().limit = bytes;
  }
  pool().trim(bytes);
}

uint64_t pixel_pool_bytes() {
  std::lock_guard<std::mutex> lock(pool().mu);
  return pool().bytes;
}

Image::Image(int width, int height, int channels) : Image(width, height, channels, 0.f) {}

Image::Image(int width, int height, int channels, float fill)
    : Image(uninitialized(width, height, channels)) {
  std::fill(px_.get(), px_.get() + n_, fill);
}

Image Image::uninitialized(int width, int height, int channels) {
  MM_INTERNAL_ASSERT(width > 0 && height > 0 && (channels == 1 || channels == 4));
  Image img;
  img.w_ = width;
  img.h_ = height;
  img.c_ = channels;
  img.n_ = static_cast<size_t>(width) * height * channels;
  img.px_ =
      std::unique_ptr<float[], PixelBufferRelease>(pool().take(img.n_), PixelBufferRelease{img.n_});
  return img;
}

Image::Image(const Image& o) : w_(o.w_), h_(o.h_), c_(o.c_), n_(o.n_) {
  if (n_) {
    px_ = std::unique_ptr<float[], PixelBufferRelease>(pool().take(n_), PixelBufferRelease{n_});
    std::memcpy(px_.get(), o.px_.get(), n_ * sizeof(float));
  }
}

Image& Image::operator=(const Image& o) {
  if (this != &o) *this = Image(o);
  return *this;
}

bool Image::operator==(const Image& o) const {
  return w_ == o.w_ && h_ == o.h_ && c_ == o.c_ &&
         (n_ == 0 || std::memcmp(px_.get(), o.px_.get(), n_ * sizeof(float)) == 0);
}

const float* Image::at_wrap(int x, int y) const {
  return at(wrap_index(x, w_), wrap_index(y, h_));
}

Image convert_channels(const Image& src, int channels) {
  if (src.channels() == channels) return src;
  Image out(src.width(), src.height(), channels);
  const size_t n = src.pixel_count();
  const float* s = src.data();
  float* d = out.data();
  if (channels == 4) {
    for (size_t i = 0; i < n; ++i) {
      d[4 * i] = d[4 * i + 1] = d[4 * i + 2] = s[i];
      d[4 * i + 3] = 1.f;
    }
  } else {
    for (size_t i = 0; i < n; ++i) d[i] = (s[4 * i] + s[4 * i + 1] + s[4 * i + 2]) * (1.f / 3.f);
  }
  return out;
}

Image resize_bilinear(const Image& src, int width, int height) {
  if (src.width() == width && src.height() == height) return src;
  Image out(width, height, src.channels());
  const int c = src.channels();
  const float sx = static_cast<float>(src.width()) / width;
  const float sy = static_cast<float>(src.height()) / height;
  for (int y = 0; y < height; ++y) {
    float fy = (y + 0.5f) * sy - 0.5f;
    int y0 = static_cast<int>(std::floor(fy));
    float ty = fy - y0;
    float* o = out.row(y);
    for (int x = 0; x < width; ++x) {
      float fx = (x + 0.5f) * sx - 0.5f;
      int x0 = static_cast<int>(std::floor(fx));
      float tx = fx - x0;
      const float* a = src.at_wrap(x0, y0);
      const float* b = src.at_wrap(x0 + 1, y0);
      const float* cc = src.at_wrap(x0, y0 + 1);
      const float* d = src.at_wrap(x0 + 1, y0 + 1);
      for (int k = 0; k < c; ++k) {
        float top = a[k] + (b[k] - a[k]) * tx;
        float bot = cc[k] + (d[k] - cc[k]) * tx;
        o[x * c + k] = top + (bot - top) * ty;
      }
    }
  }
  return out;
}

}  // namespace mm
