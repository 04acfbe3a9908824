#include "eval/texture_distance.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "core/diagnostic.h"
#include "core/hash.h"
#include "eval/fft.h"
#include "render/pbr.h"
#include "render/preview.h"

namespace mm {

namespace {

constexpr int kFilters = 8;  // band, d0, d45, d90, d135, dxx, dyy, dxy
constexpr int kGramSize = kFilters * (kFilters + 1) / 2;
constexpr int kRadial = 6, kAngular = 8;
constexpr int kDirections = 16, kQuantiles = 32;

// A square plane of doubles with periodic access (the textures tile).
struct Plane {
  int n = 0;
  std::vector<double> v;
  explicit Plane(int size = 0) : n(size), v(static_cast<size_t>(size) * size, 0.0) {}
  double& at(int x, int y) { return v[static_cast<size_t>(y) * n + x]; }
  double operator()(int x, int y) const {
    x = ((x % n) + n) % n;
    y = ((y % n) + n) % n;
    return v[static_cast<size_t>(y) * n + x];
  }
};

double lab_f(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}

std::array<double, 3> to_lab(const float* rgb) {
  const double r = srgb_to_linear(rgb[0]), g = srgb_to_linear(rgb[1]), b = srgb_to_linear(rgb[2]);
  const double x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
  const double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
  const double fx = lab_f(x / 0.95047), fy = lab_f(y), fz = lab_f(z / 1.08883);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

// Binomial [1 4 6 4 1] / 16 blur along both axes with taps `step` pixels apart, periodic: one
// level of an undecimated (a trous) pyramid, so that shifting the image by whole pixels shifts
// every band and leaves its statistics exactly as they are.
Plane blur(const Plane& p, int step) {
  static constexpr double k[5] = {1 / 16.0, 4 / 16.0, 6 / 16.0, 4 / 16.0, 1 / 16.0};
  Plane t(p.n), out(p.n);
  for (int y = 0; y < p.n; ++y)
    for (int x = 0; x < p.n; ++x) {
      double s = 0;
      for (int i = 0; i < 5; ++i) s += k[i] * p(x + (i - 2) * step, y);
      t.at(x, y) = s;
    }
  for (int y = 0; y < p.n; ++y)
    for (int x = 0; x < p.n; ++x) {
      double s = 0;
      for (int i = 0; i < 5; ++i) s += k[i] * t(x, y + (i - 2) * step);
      out.at(x, y) = s;
    }
  return out;
}

// Statistics of one band: the Gram matrix of the filter bank (derivatives over `d` pixels, the
// band's scale), the energy, skewness, kurtosis.
void band_statistics(const Plane& b, int d, TextureFeatures& f) {
  const int n = b.n;
  double g[kFilters][kFilters] = {};
  double sum_abs = 0, m2 = 0, m3 = 0, m4 = 0, mean = 0;
  for (double v : b.v) mean += v;
  mean /= static_cast<double>(b.v.size());
  constexpr double s2 = 0.7071067811865476;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double c = b(x, y);
      const double r[kFilters] = {
          c,
          (b(x + d, y) - b(x - d, y)) * 0.5,
          (b(x + d, y + d) - b(x - d, y - d)) * 0.5 * s2,
          (b(x, y + d) - b(x, y - d)) * 0.5,
          (b(x - d, y + d) - b(x + d, y - d)) * 0.5 * s2,
          b(x + d, y) - 2 * c + b(x - d, y),
          b(x, y + d) - 2 * c + b(x, y - d),
          (b(x + d, y + d) - b(x - d, y + d) - b(x + d, y - d) + b(x - d, y - d)) * 0.25,
      };
      for (int i = 0; i < kFilters; ++i)
        for (int j = i; j < kFilters; ++j) g[i][j] += r[i] * r[j];
      const double e = c - mean;
      sum_abs += std::abs(c);
      m2 += e * e;
      m3 += e * e * e;
      m4 += e * e * e * e;
    }
  const double count = static_cast<double>(n) * n;
  for (int i = 0; i < kFilters; ++i)
    for (int j = i; j < kFilters; ++j) f.gram.push_back(g[i][j] / count);
  f.energy.push_back(sum_abs / count);
  m2 /= count;
  m3 /= count;
  m4 /= count;
  const double sd = std::sqrt(m2);
  // A flat band has neither: zero skewness, the kurtosis of a Gaussian.
  f.moments.push_back(sd > 1e-6 ? m3 / (sd * sd * sd) : 0.0);
  f.moments.push_back(sd > 1e-6 ? m4 / (m2 * m2) : 3.0);
}

// The power of the luminance in octave radial bins x orientation bins, as a distribution.
void spectrum(const Plane& lum, TextureFeatures& f) {
  const int n = lum.n;
  double mean = 0;
  for (double v : lum.v) mean += v;
  mean /= static_cast<double>(lum.v.size());
  std::vector<std::complex<double>> plane(static_cast<size_t>(n) * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) plane[static_cast<size_t>(y) * n + x] = lum(x, y) - mean;
  fft2d(plane, n);
  std::vector<double> bins(kRadial * kAngular, 0.0);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int fx = fft_frequency(x, n), fy = fft_frequency(y, n);
      const double r = std::hypot(fx, fy) / n;  // cycles per pixel
      if (r <= 0 || r > 0.5) continue;
      // Octaves below Nyquist: [0.25, 0.5], [0.125, 0.25], ... the last takes the rest.
      int rb = static_cast<int>(std::floor(-std::log2(r / 0.5)));
      rb = std::clamp(rb, 0, kRadial - 1);
      double ang = std::atan2(static_cast<double>(fy), static_cast<double>(fx));
      if (ang < 0) ang += std::numbers::pi;
      int ab = static_cast<int>(std::floor(ang / std::numbers::pi * kAngular + 0.5)) % kAngular;
      bins[rb * kAngular + ab] += std::norm(plane[static_cast<size_t>(y) * n + x]);
    }
  double total = 0;
  for (double b : bins) total += b;
  for (double b : bins) f.spectrum.push_back(std::log(b / (total > 0 ? total : 1) + 1e-6));
}

// Fixed unit directions in CIELAB (a deterministic hash, the same for every image).
const std::vector<std::array<double, 3>>& color_directions() {
  static const std::vector<std::array<double, 3>> dirs = [] {
    std::vector<std::array<double, 3>> out;
    for (int k = 0; k < kDirections; ++k) {
      std::array<double, 3> d{};
      double len = 0;
      for (int c = 0; c < 3; ++c) {
        const uint64_t h = Hasher(0x7e47u).add_u64(k).add_u64(c).value();
        d[c] = (static_cast<double>(h >> 11) / 9007199254740992.0) * 2 - 1;
        len += d[c] * d[c];
      }
      len = std::sqrt(len);
      for (double& c : d) c /= len;
      out.push_back(d);
    }
    return out;
  }();
  return dirs;
}

void color_distribution(const std::vector<std::array<double, 3>>& lab, TextureFeatures& f) {
  // Every pixel (a sample of them would depend on where the texture sits); the quantiles are
  // picked with nth_element, linear in the pixel count.
  std::vector<float> proj(lab.size());
  for (const auto& d : color_directions()) {
    for (size_t i = 0; i < lab.size(); ++i)
      proj[i] = static_cast<float>(d[0] * lab[i][0] + d[1] * lab[i][1] + d[2] * lab[i][2]);
    auto from = proj.begin();
    for (int q = 0; q < kQuantiles; ++q) {
      const size_t i =
          std::min(static_cast<size_t>((q + 0.5) / kQuantiles * proj.size()), proj.size() - 1);
      std::nth_element(from, proj.begin() + i, proj.end());
      f.color.push_back(proj[i]);
      from = proj.begin() + i;
    }
  }
}

Image square_rgb(const Image& display, int size) {
  if (display.empty()) throw UserError("", "", "texture distance of an empty image");
  Image rgb = display.channels() == 4 ? display : convert_channels(display, 4);
  if (rgb.width() != rgb.height()) {
    // The centred square: a texture's statistics do not depend on its aspect.
    const int s = std::min(rgb.width(), rgb.height());
    Image sq(s, s, 4);
    const int x0 = (rgb.width() - s) / 2, y0 = (rgb.height() - s) / 2;
    for (int y = 0; y < s; ++y)
      std::copy(rgb.row(y0 + y) + 4 * x0, rgb.row(y0 + y) + 4 * (x0 + s), sq.row(y));
    rgb = std::move(sq);
  }
  if (rgb.width() == size) return rgb;
  return rgb.width() > size ? box_resize(rgb, size, size) : resize_bilinear(rgb, size, size);
}

Image quarter_turn(const Image& img) {
  const int w = img.width(), h = img.height(), c = img.channels();
  Image out(h, w, c);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) std::copy(img.at(x, y), img.at(x, y) + c, out.at(h - 1 - y, x));
  return out;
}

TextureFeatures features_of_square(const Image& rgb) {
  TextureFeatures f;
  const int n = rgb.width();
  f.size = n;
  Plane lum(n);
  std::vector<std::array<double, 3>> lab(static_cast<size_t>(n) * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const auto c = to_lab(rgb.at(x, y));
      lab[static_cast<size_t>(y) * n + x] = c;
      lum.at(x, y) = c[0] / 100.0;
      for (int k = 0; k < 3; ++k) f.mean_lab[k] += c[k];
    }
  for (double& m : f.mean_lab) m /= static_cast<double>(lab.size());
  // Undecimated Laplacian pyramid: bands of doubling scale while the kernel (4 steps wide)
  // fits the image, log2(size) - 2 of them (4 at 64 px, 6 at 256).
  Plane g = lum;
  for (int step = 1; 4 * step < n; step *= 2) {
    Plane low = blur(g, step);
    Plane band = g;
    for (size_t i = 0; i < band.v.size(); ++i) band.v[i] -= low.v[i];
    band_statistics(band, step, f);
    ++f.scales;
    g = std::move(low);
  }
  f.fine_energy = f.energy[0] + (f.energy.size() > 1 ? f.energy[1] : 0.0);
  spectrum(lum, f);
  color_distribution(lab, f);
  return f;
}

void check_size(int size) {
  if (size < 16 || size > 1024 || (size & (size - 1)) != 0)
    throw UserError(
        "", "",
        "texture analysis size " + std::to_string(size) + " is not a power of two from 16 to 1024");
}

TextureDistance compare(const TextureFeatures& a, const TextureFeatures& b,
                        const TextureWeights& w) {
  MM_INTERNAL_ASSERT(a.size == b.size && a.scales == b.scales);
  TextureDistance d;
  // Contrast invariance: bands divided by the image's total band energy (Gram entries by its
  // square), so that a fainter copy of a structure is that structure. A floor keeps a flat
  // image flat.
  double ca = 1, cb = 1;
  if (w.contrast_invariant) {
    ca = cb = 0;
    for (int s = 0; s < a.scales; ++s) {
      ca += a.energy[s];
      cb += b.energy[s];
    }
    ca = std::max(ca, 0.02);
    cb = std::max(cb, 0.02);
  }
  for (int s = 0; s < a.scales; ++s) {
    double num = 0, na = 0, nb = 0;
    for (int k = 0; k < kGramSize; ++k) {
      const double x = a.gram[s * kGramSize + k] / (ca * ca),
                   y = b.gram[s * kGramSize + k] / (cb * cb);
      num += (x - y) * (x - y);
      na += x * x;
      nb += y * y;
    }
    d.structure += std::sqrt(num) / (std::sqrt(na) + std::sqrt(nb) + 1e-9);
    // Energies of bands below the visible threshold (1e-3 of the L range) count as none.
    d.detail +=
        std::abs(std::log(a.energy[s] / ca + 1e-3) - std::log(b.energy[s] / cb + 1e-3));
    d.marginals +=
        std::min(std::abs(a.moments[2 * s] - b.moments[2 * s]), 4.0) / 4 +
        std::min(std::abs(std::log(a.moments[2 * s + 1] / b.moments[2 * s + 1])), 2.0) / 2;
  }
  d.structure /= a.scales;
  d.detail /= a.scales;
  d.marginals /= 2 * a.scales;
  for (size_t k = 0; k < a.spectrum.size(); ++k)
    d.spectrum += std::abs(a.spectrum[k] - b.spectrum[k]);
  d.spectrum /= static_cast<double>(a.spectrum.size()) * 4;
  for (size_t k = 0; k < a.color.size(); ++k) d.color += std::abs(a.color[k] - b.color[k]);
  d.color /= static_cast<double>(a.color.size()) * 100;
  d.total = w.structure * d.structure + w.detail * d.detail + w.marginals * d.marginals +
            w.spectrum * d.spectrum + w.color * d.color;
  return d;
}

}  // namespace

TextureFeatures texture_features(const Image& display, int size) {
  check_size(size);
  return features_of_square(square_rgb(display, size));
}

TextureTarget texture_target(const Image& display, int size) {
  check_size(size);
  const Image rgb = square_rgb(display, size);
  return {features_of_square(rgb), features_of_square(quarter_turn(rgb))};
}

TextureDistance texture_distance(const TextureTarget& target, const TextureFeatures& candidate,
                                 const TextureWeights& w) {
  TextureDistance up = compare(target.upright, candidate, w);
  TextureDistance turned = compare(target.quarter_turn, candidate, w);
  if (turned.total < up.total) {
    turned.quarter_turn = true;
    return turned;
  }
  return up;
}

TextureDistance texture_distance(const Image& a, const Image& b, int size,
                                 const TextureWeights& w) {
  return texture_distance(texture_target(a, size), texture_features(b, size), w);
}

std::string describe(const TextureDistance& d) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "structure %.4f detail %.4f marginals %.4f spectrum %.4f color %.4f total %.4f%s",
                d.structure, d.detail, d.marginals, d.spectrum, d.color, d.total,
                d.quarter_turn ? " (quarter turn)" : "");
  return buf;
}

}  // namespace mm
