#pragma once
// Helpers for the library-generator tests: run one generator node (no inputs) at a size, seed
// and thread pool, and image statistics used to check the direction of parameter changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/thread_pool.h"
#include "core/value.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "support/one_node.h"

namespace mm::test::libgen {

struct GenRun {
  std::string type;
  std::map<std::string, Value> params;
  int size_log2 = 7;                      // 128 px
  int width_log2 = -1, height_log2 = -1;  // non-square sizes when set
  uint32_t graph_seed = 0;
  ThreadPool* pool = nullptr;

  Image run(Diagnostics* diags = nullptr) const {
    OneNodeGraph one;
    one.type = type;
    one.params = params;
    one.size_log2 = size_log2;
    one.width_log2 = width_log2;
    one.height_log2 = height_log2;
    one.seed = graph_seed;
    one.pool = pool;
    const EvalResult r = one.evaluate();
    if (diags) *diags = r.diagnostics;
    return one.output(r, diags == nullptr);
  }
};

inline Image gen(const std::string& type, std::map<std::string, Value> params = {},
                 int size_log2 = 7) {
  GenRun r;
  r.type = type;
  r.params = std::move(params);
  r.size_log2 = size_log2;
  return r.run();
}

inline double mean(const Image& img) {
  double s = 0;
  for (size_t i = 0; i < img.size(); ++i) s += img.data()[i];
  return img.size() ? s / static_cast<double>(img.size()) : 0.0;
}

inline double variance(const Image& img) {
  const double m = mean(img);
  double s = 0;
  for (size_t i = 0; i < img.size(); ++i) s += (img.data()[i] - m) * (img.data()[i] - m);
  return img.size() ? s / static_cast<double>(img.size()) : 0.0;
}

inline double mean_abs_diff(const Image& a, const Image& b) {
  EXPECT_EQ(a.size(), b.size());
  double s = 0;
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) s += std::abs(a.data()[i] - b.data()[i]);
  return n ? s / static_cast<double>(n) : 0.0;
}

// Mean absolute difference between horizontally and vertically adjacent pixels inside the image
// (not across its border) of a gray image: a resolution-aware measure of detail / frequency.
inline double interior_gradient(const Image& img) {
  const int w = img.width(), h = img.height();
  double s = 0;
  size_t n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x + 1 < w; ++x, ++n) s += std::abs(*img.at(x + 1, y) - *img.at(x, y));
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x < w; ++x, ++n) s += std::abs(*img.at(x, y + 1) - *img.at(x, y));
  return n ? s / static_cast<double>(n) : 0.0;
}

// Mean absolute difference across the wrap-around border: last column against first column and
// last row against first row.
inline double border_gradient(const Image& img) {
  const int w = img.width(), h = img.height();
  double s = 0;
  for (int y = 0; y < h; ++y) s += std::abs(*img.at(0, y) - *img.at(w - 1, y));
  for (int x = 0; x < w; ++x) s += std::abs(*img.at(x, 0) - *img.at(x, h - 1));
  return s / static_cast<double>(w + h);
}

// Variance of the per-tile means of an nx × ny grid of equal tiles.
inline double tile_mean_variance(const Image& img, int nx, int ny) {
  const int tw = img.width() / nx, th = img.height() / ny;
  std::vector<double> means;
  for (int ty = 0; ty < ny; ++ty)
    for (int tx = 0; tx < nx; ++tx) {
      double s = 0;
      for (int y = ty * th; y < (ty + 1) * th; ++y)
        for (int x = tx * tw; x < (tx + 1) * tw; ++x) s += *img.at(x, y);
      means.push_back(s / (tw * th));
    }
  double m = 0;
  for (double v : means) m += v;
  m /= static_cast<double>(means.size());
  double var = 0;
  for (double v : means) var += (v - m) * (v - m);
  return var / static_cast<double>(means.size());
}

// 2 × 2 box downsampling of a gray image.
inline Image half_size(const Image& img) {
  Image out(img.width() / 2, img.height() / 2, 1);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x)
      *out.at(x, y) = 0.25f * (*img.at(2 * x, 2 * y) + *img.at(2 * x + 1, 2 * y) +
                               *img.at(2 * x, 2 * y + 1) + *img.at(2 * x + 1, 2 * y + 1));
  return out;
}

inline float max_abs_diff_f(const Image& a, const Image& b) {
  EXPECT_EQ(a.size(), b.size());
  float m = 0.f;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    m = std::max(m, std::abs(a.data()[i] - b.data()[i]));
  return m;
}

inline bool all_in_unit_range(const Image& img) {
  for (size_t i = 0; i < img.size(); ++i)
    if (!(img.data()[i] >= 0.f && img.data()[i] <= 1.f)) return false;
  return true;
}

}  // namespace mm::test::libgen
