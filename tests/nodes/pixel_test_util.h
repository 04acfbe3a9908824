#pragma once
// Helpers for node tests: build a tiny graph (graph inputs bound to images the test builds, one
// node under test) and evaluate it with the engine.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/value.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "support/one_node.h"
#include "support/test_images.h"

namespace mm::test {

inline Image solid(int w, int h, std::vector<float> px) {
  const int ch = static_cast<int>(px.size());
  Image img(w, h, ch);
  for (size_t i = 0; i < img.pixel_count(); ++i)
    for (int k = 0; k < ch; ++k) img.data()[i * ch + k] = px[k];
  return img;
}

// One node under test with its inputs bound to images, evaluated at the size of the images
// (or 2^size_log2 when no image is given).
struct NodeRun {
  std::string type;
  std::map<std::string, Value> params;
  std::map<std::string, Image> inputs;     // slot -> image (gray: 1 channel, color: 4)
  std::map<std::string, Inherit> inherit;  // explicit inheritance per parameter
  int format = 3;                          // graph format: float32 unless a test says so
  int size_log2 = 3;
  int tiling = 3;

  // Evaluates; fails the test (and returns an empty image) when the node does not run, unless
  // `diags` is given: then it receives the diagnostics and nothing is expected.
  Image run(Diagnostics* diags = nullptr) const {
    OneNodeGraph one;
    one.type = type;
    one.params = params;
    one.inherit = inherit;
    one.inputs = inputs;
    one.format = format;
    one.tiling = tiling;
    one.size_log2 = size_log2;
    const EvalResult r = one.evaluate();
    if (diags) *diags = r.diagnostics;
    return one.output(r, diags == nullptr);
  }
};

// Expects every pixel of `img` to equal `px` (channel by channel) within `tol`.
inline void expect_all(const Image& img, std::vector<float> px, float tol = 1e-5f) {
  ASSERT_FALSE(img.empty());
  ASSERT_EQ(img.channels(), static_cast<int>(px.size()));
  int bad = 0;
  for (size_t i = 0; i < img.pixel_count() && bad < 3; ++i)
    for (int k = 0; k < img.channels(); ++k)
      if (!(std::abs(img.data()[i * px.size() + k] - px[k]) <= tol)) {
        ADD_FAILURE() << "pixel " << i << " channel " << k << ": " << img.data()[i * px.size() + k]
                      << " != " << px[k];
        ++bad;
        break;
      }
}

inline void expect_px(const Image& img, int x, int y, std::vector<float> px, float tol = 1e-5f) {
  ASSERT_FALSE(img.empty());
  ASSERT_EQ(img.channels(), static_cast<int>(px.size()));
  for (int k = 0; k < img.channels(); ++k)
    EXPECT_NEAR(img.at(x, y)[k], px[k], tol) << "at (" << x << ", " << y << ") channel " << k;
}

inline float max_abs_diff(const Image& a, const Image& b) {
  EXPECT_EQ(a.size(), b.size());
  float m = 0.f;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    m = std::max(m, std::abs(a.data()[i] - b.data()[i]));
  return m;
}

}  // namespace mm::test
