#include "eval/fft.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "core/diagnostic.h"

namespace mm {

void fft(std::vector<std::complex<double>>& a, bool inverse) {
  const size_t n = a.size();
  MM_INTERNAL_ASSERT(n > 0 && (n & (n - 1)) == 0);
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  const double sign = inverse ? 2.0 : -2.0;
  for (size_t len = 2; len <= n; len <<= 1) {
    const double ang = sign * std::numbers::pi / static_cast<double>(len);
    const std::complex<double> wl(std::cos(ang), std::sin(ang));
    for (size_t i = 0; i < n; i += len) {
      std::complex<double> w(1);
      for (size_t k = 0; k < len / 2; ++k) {
        const auto u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
        w *= wl;
      }
    }
  }
  if (inverse)
    for (auto& v : a) v /= static_cast<double>(n);
}

void fft2d(std::vector<std::complex<double>>& plane, int n, bool inverse) {
  MM_INTERNAL_ASSERT(plane.size() == static_cast<size_t>(n) * n);
  std::vector<std::complex<double>> line(n);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) line[x] = plane[static_cast<size_t>(y) * n + x];
    fft(line, inverse);
    for (int x = 0; x < n; ++x) plane[static_cast<size_t>(y) * n + x] = line[x];
  }
  for (int x = 0; x < n; ++x) {
    for (int y = 0; y < n; ++y) line[y] = plane[static_cast<size_t>(y) * n + x];
    fft(line, inverse);
    for (int y = 0; y < n; ++y) plane[static_cast<size_t>(y) * n + x] = line[y];
  }
}

}  // namespace mm
