#include "eval/image_distance.h"

#include <cmath>

#include "core/diagnostic.h"
#include "render/pbr.h"
#include "render/preview.h"

namespace mm {

namespace {

constexpr int kSide = 64;
constexpr int kFeatures = 5;

double lab_f(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}

// sRGB display values -> CIELAB (D65 white).
void to_lab(const float* rgb, float* lab) {
  double r = srgb_to_linear(rgb[0]), g = srgb_to_linear(rgb[1]), b = srgb_to_linear(rgb[2]);
  double x = 0.4124 * r + 0.3576 * g + 0.1805 * b;
  double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  double z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
  double fx = lab_f(x / 0.95047), fy = lab_f(y), fz = lab_f(z / 1.08883);
  lab[0] = static_cast<float>(116 * fy - 16);
  lab[1] = static_cast<float>(500 * (fx - fy));
  lab[2] = static_cast<float>(200 * (fy - fz));
  lab[3] = 0;
}

// Upper triangle of the Gram matrix (mean of f f^T over pixels) of the features of a LAB image.
void gram(const Image& lab, double* out) {
  const int w = lab.width(), h = lab.height();
  for (int k = 0; k < 15; ++k) out[k] = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* p = lab.at(x, y);
      const float* px = lab.at((x + 1) % w, y);
      const float* py = lab.at(x, (y + 1) % h);
      double f[kFeatures] = {p[0] / 100.0, p[1] / 100.0, p[2] / 100.0, (px[0] - p[0]) / 100.0,
                             (py[0] - p[0]) / 100.0};
      int k = 0;
      for (int i = 0; i < kFeatures; ++i)
        for (int j = i; j < kFeatures; ++j) out[k++] += f[i] * f[j];
    }
  for (int k = 0; k < 15; ++k) out[k] /= double(w) * h;
}

double gram_diff(const double* a, const double* b) {
  // Off-diagonal entries count twice in the Frobenius norm of the full matrix.
  double d = 0, na = 0, nb = 0;
  int k = 0;
  for (int i = 0; i < kFeatures; ++i)
    for (int j = i; j < kFeatures; ++j, ++k) {
      double wgt = i == j ? 1 : 2;
      d += wgt * (a[k] - b[k]) * (a[k] - b[k]);
      na += wgt * a[k] * a[k];
      nb += wgt * b[k] * b[k];
    }
  double denom = std::sqrt(na) + std::sqrt(nb);
  return denom > 1e-12 ? std::sqrt(d) / denom : 0.0;
}

}  // namespace

DistanceFeatures distance_features(const Image& img) {
  if (img.width() < 1 || img.height() < 1)
    throw UserError("", "image", "the image distance needs a non-empty image");
  Image rgba = img.channels() == 4 ? img : convert_channels(img, 4);
  Image small = box_resize(rgba, kSide, kSide);
  DistanceFeatures f;
  f.lab64 = Image(kSide, kSide, 4);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) to_lab(small.at(x, y), f.lab64.at(x, y));
  gram(f.lab64, f.gram64);
  // The coarse scale from the display image, as a viewer sees it from further away.
  Image half = box_resize(small, kSide / 2, kSide / 2);
  Image lab32(kSide / 2, kSide / 2, 4);
  for (int y = 0; y < kSide / 2; ++y)
    for (int x = 0; x < kSide / 2; ++x) to_lab(half.at(x, y), lab32.at(x, y));
  gram(lab32, f.gram32);
  return f;
}

ImageDistance image_distance(const DistanceFeatures& a, const DistanceFeatures& b) {
  ImageDistance d;
  double sum = 0;
  const float* pa = a.lab64.data();
  const float* pb = b.lab64.data();
  for (int i = 0; i < kSide * kSide; ++i)
    for (int c = 0; c < 3; ++c) {
      double e = pa[i * 4 + c] - pb[i * 4 + c];
      sum += e * e;
    }
  d.color = std::sqrt(sum / (kSide * kSide)) / 100.0;
  d.stats = 0.5 * (gram_diff(a.gram64, b.gram64) + gram_diff(a.gram32, b.gram32));
  d.total = 0.5 * d.color + 0.5 * d.stats;
  return d;
}

ImageDistance image_distance(const Image& a, const Image& b) {
  return image_distance(distance_features(a), distance_features(b));
}

}  // namespace mm
