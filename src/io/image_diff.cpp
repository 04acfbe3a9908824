#include "io/image_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mm {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Per-pixel difference: max over the RGBA channels. A NaN on one side only is an infinite
// difference (a broken pixel must never pass); NaN on both sides counts as equal.
inline float pixel_diff(const Image& a, const float* pa, const Image& b, const float* pb,
                        int channels) {
  float m = 0.f;
  for (int k = 0; k < channels; ++k) {
    float x = channels == 1 ? pa[0] : rgba_channel(a, pa, k);
    float y = channels == 1 ? pb[0] : rgba_channel(b, pb, k);
    float d;
    if (std::isnan(x) || std::isnan(y))
      d = (std::isnan(x) && std::isnan(y)) ? 0.f : std::numeric_limits<float>::infinity();
    else
      d = std::fabs(x - y);
    m = std::max(m, d);
  }
  return m;
}

}  // namespace

std::string DiffResult::summary() const {
  if (!sizes_match)
    return "FAIL: sizes differ (" + std::to_string(a_width) + "x" + std::to_string(a_height) +
           " vs reference " + std::to_string(b_width) + "x" + std::to_string(b_height) + ")";
  std::string s = passed ? "PASS" : "FAIL";
  s += ": max diff " + fmt("%.6g", max_diff) + " at pixel (" + std::to_string(worst_x) + ", " +
       std::to_string(worst_y) + ")";
  s += ", mean " + fmt("%.6g", mean_diff);
  s += ", " + fmt("%.4g", fraction_over * 100.0) + "% of pixels over " +
       fmt("%.6g", thresholds.fail) + " (allowed " + fmt("%.4g", thresholds.fail_fraction * 100.0) +
       "%)";
  s += ", hard limit " + fmt("%.6g", thresholds.hard);
  return s;
}

DiffResult diff_images(const Image& a, const Image& b, const DiffThresholds& t) {
  DiffResult r;
  r.thresholds = t;
  r.a_width = a.width();
  r.a_height = a.height();
  r.b_width = b.width();
  r.b_height = b.height();
  if (a.width() != b.width() || a.height() != b.height() || a.empty() != b.empty()) {
    r.sizes_match = false;
    r.passed = false;
    return r;
  }
  const int channels = (a.channels() == 1 && b.channels() == 1) ? 1 : 4;
  size_t over = 0;
  double sum = 0.0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      float d = pixel_diff(a, a.at(x, y), b, b.at(x, y), channels);
      sum += d;
      if (d > t.fail) ++over;
      if (d > r.max_diff) {
        r.max_diff = d;
        r.worst_x = x;
        r.worst_y = y;
      }
    }
  }
  const double n = static_cast<double>(a.pixel_count());
  r.mean_diff = n > 0 ? sum / n : 0.0;
  r.fraction_over = n > 0 ? static_cast<double>(over) / n : 0.0;
  r.passed = r.max_diff <= t.hard && r.fraction_over <= t.fail_fraction;
  return r;
}

Image difference_image(const Image& a, const Image& b, float gain) {
  if (a.empty()) return Image();
  // A reference of another size is resampled so the picture still shows where things differ.
  Image bb;
  const Image* pb = &b;
  if (b.empty()) {
    bb = Image(a.width(), a.height(), a.channels());
    pb = &bb;
  } else if (b.width() != a.width() || b.height() != a.height()) {
    bb = resize_bilinear(b, a.width(), a.height());
    pb = &bb;
  }
  const int channels = (a.channels() == 1 && pb->channels() == 1) ? 1 : 4;
  Image out(a.width(), a.height(), 1);
  for (int y = 0; y < a.height(); ++y) {
    float* o = out.row(y);
    for (int x = 0; x < a.width(); ++x) {
      float d = pixel_diff(a, a.at(x, y), *pb, pb->at(x, y), channels) * gain;
      o[x] = std::min(1.f, d);
    }
  }
  return out;
}

}  // namespace mm
