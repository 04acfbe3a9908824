#pragma once
// The discrete Fourier transform of the image statistics (texture distance, match judge):
// radix-2, in place, for the power-of-two analysis sizes those use.
#include <complex>
#include <vector>

namespace mm {

// In-place FFT of a.size() points (a power of two); `inverse` conjugates the twiddles and
// divides by the size.
void fft(std::vector<std::complex<double>>& a, bool inverse = false);

// In-place 2D FFT of an n x n plane stored row by row (n a power of two).
void fft2d(std::vector<std::complex<double>>& plane, int n, bool inverse = false);

// Signed frequency index of bin k of an n-point transform: 0, 1, ..., n/2, -(n/2 - 1), ..., -1.
inline int fft_frequency(int k, int n) {
  return k <= n / 2 ? k : k - n;
}

}  // namespace mm
