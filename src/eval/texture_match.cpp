#include "eval/texture_match.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "core/diagnostic.h"
#include "eval/fft.h"
#include "render/preview.h"

namespace mm {

namespace {

constexpr int kScales = 5, kOrientations = 6, kRadialBins = 24;
// Centre frequencies of the log-Gabor scales, cycles per pixel of the analysis size: periods of
// 4 to 64 px at 256.
constexpr double kFinestCentre = 0.25;
constexpr double kBandwidth = 0.55;  // sigma / f0 of the log-Gaussian: about 1.6 octaves
constexpr double kAngularSigma = std::numbers::pi / kOrientations / 1.2;
// The high-pass of the fine detail: 1 - a Gaussian of 1.5 px (at 256), in frequency.
constexpr double kDetailSigma = 1.5;

using Plane = std::vector<std::complex<double>>;

}  // namespace

MatchFeatures match_features(const Image& display, int size) {
  if (display.empty()) throw UserError("", "", "cannot judge an empty image");
  if (size < 64 || size > 1024 || (size & (size - 1)) != 0)
    throw UserError(
        "", "",
        "match analysis size " + std::to_string(size) + " is not a power of two from 64 to 1024");
  const Image rgb = display.width() == size && display.height() == size
                        ? display
                        : (display.width() > size ? box_resize(display, size, size)
                                                  : resize_bilinear(display, size, size));
  const int n = size;
  const int c = rgb.channels();
  MatchFeatures f;
  f.size = n;
  Plane lum(static_cast<size_t>(n) * n);
  double mean_l = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float* p = rgb.at(x, y);
      double v[3];
      for (int k = 0; k < 3; ++k) {
        v[k] = std::clamp(static_cast<double>(c >= 3 ? p[k] : p[0]), 0.0, 1.0);
        f.mean_rgb[k] += v[k];
      }
      const double l = 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
      lum[static_cast<size_t>(y) * n + x] = l;
      mean_l += l;
    }
  const double count = static_cast<double>(n) * n;
  for (double& m : f.mean_rgb) m /= count;
  mean_l /= count;
  for (auto& v : lum) v -= mean_l;
  fft2d(lum, n);

  // Radial power spectrum and fine detail from the spectrum alone.
  std::vector<double> radial(kRadialBins, 0.0);
  const double r_min = 1.0 / n, r_max = 0.5;
  double detail = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double fx = static_cast<double>(fft_frequency(x, n)) / n;
      const double fy = static_cast<double>(fft_frequency(y, n)) / n;
      const double r = std::hypot(fx, fy);
      if (r <= 0) continue;
      const double power = std::norm(lum[static_cast<size_t>(y) * n + x]) / (count * count);
      const double t = std::log(r / r_min) / std::log(r_max / r_min);
      const int bin = std::clamp(static_cast<int>(t * kRadialBins), 0, kRadialBins - 1);
      radial[bin] += power;
      const double s = 2 * std::numbers::pi * kDetailSigma * r;
      const double hp = 1 - std::exp(-0.5 * s * s);
      detail += power * hp * hp;
    }
  double total = 0;
  for (double b : radial) total += b;
  for (double b : radial) f.radial.push_back(std::log10(b / (total > 0 ? total : 1) + 1e-7));
  f.fine_detail = detail;

  // Log-Gabor responses, one-sided in orientation (so the response is analytic and its
  // magnitude is the local amplitude), by products in frequency.
  Plane resp(lum.size());
  for (int s = 0; s < kScales; ++s) {
    const double f0 = kFinestCentre / std::pow(2.0, s);
    for (int o = 0; o < kOrientations; ++o) {
      const double theta = std::numbers::pi * o / kOrientations;
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const size_t i = static_cast<size_t>(y) * n + x;
          const double fx = static_cast<double>(fft_frequency(x, n)) / n;
          const double fy = static_cast<double>(fft_frequency(y, n)) / n;
          const double r = std::hypot(fx, fy);
          if (r <= 0) {
            resp[i] = 0;
            continue;
          }
          const double lr = std::log(r / f0) / std::log1p(kBandwidth);
          double da = std::atan2(fy, fx) - theta;
          da = std::remainder(da, 2 * std::numbers::pi);
          const double g = std::exp(-0.5 * lr * lr) *
                           std::exp(-0.5 * (da / kAngularSigma) * (da / kAngularSigma));
          resp[i] = lum[i] * g;
        }
      fft2d(resp, n, true);
      double m1 = 0, m2 = 0;
      for (const auto& v : resp) {
        const double a = std::abs(v);
        m1 += a;
        m2 += a * a;
      }
      m1 /= count;
      m2 /= count;
      const double sd = std::sqrt(std::max(0.0, m2 - m1 * m1));
      // Amplitudes below 1e-4 (of the [0, 1] range) are no structure at all.
      f.energy.push_back(std::log(m1 + 1e-4));
      f.spread.push_back(m1 > 1e-4 ? std::min(sd / m1, 3.0) : 0.0);
    }
  }
  return f;
}

double match_distance(const MatchFeatures& a, const MatchFeatures& b) {
  MM_INTERNAL_ASSERT(a.size == b.size && a.energy.size() == b.energy.size() &&
                     a.radial.size() == b.radial.size());
  auto one = [&](int turn) {
    double e = 0, s = 0;
    for (int sc = 0; sc < kScales; ++sc)
      for (int o = 0; o < kOrientations; ++o) {
        const int i = sc * kOrientations + o;
        const int j = sc * kOrientations + (o + turn) % kOrientations;
        e += (a.energy[i] - b.energy[j]) * (a.energy[i] - b.energy[j]);
        s += (a.spread[i] - b.spread[j]) * (a.spread[i] - b.spread[j]);
      }
    const double k = kScales * kOrientations;
    double r = 0;
    for (size_t i = 0; i < a.radial.size(); ++i)
      r += (a.radial[i] - b.radial[i]) * (a.radial[i] - b.radial[i]);
    return std::sqrt(e / k) + std::sqrt(s / k) +
           std::sqrt(r / static_cast<double>(a.radial.size()));
  };
  // A quarter turn moves orientation o to o + 3 of 6.
  return std::min(one(0), one(kOrientations / 2));
}

MatchVerdict judge_match(const MatchFeatures& result, const std::vector<MatchFeatures>& photos,
                         size_t own, const MatchRules& rules) {
  MM_INTERNAL_ASSERT(own < photos.size());
  MatchVerdict v;
  v.distance = match_distance(photos[own], result);
  v.rank = 1;
  for (size_t i = 0; i < photos.size(); ++i)
    if (i != own && match_distance(photos[i], result) < v.distance) ++v.rank;
  double gap = 0;
  for (int k = 0; k < 3; ++k)
    gap += (result.mean_rgb[k] - photos[own].mean_rgb[k]) *
           (result.mean_rgb[k] - photos[own].mean_rgb[k]);
  v.color_gap = std::sqrt(gap);
  v.detail = photos[own].fine_detail > 0 ? result.fine_detail / photos[own].fine_detail : 1.0;
  auto fail = [&](const std::string& why) { v.why += (v.why.empty() ? "" : "; ") + why; };
  char buf[96];
  if (v.rank > rules.top) {
    std::snprintf(buf, sizeof buf, "its photo ranks %d of %zu", v.rank, photos.size());
    fail(buf);
  }
  if (v.color_gap > rules.max_color_gap) {
    std::snprintf(buf, sizeof buf, "mean colour %.2f away", v.color_gap);
    fail(buf);
  }
  if (v.detail < rules.min_detail) {
    std::snprintf(buf, sizeof buf, "%.0f%% of the photo's fine detail", 100 * v.detail);
    fail(buf);
  }
  v.matched = v.why.empty();
  return v;
}

}  // namespace mm
