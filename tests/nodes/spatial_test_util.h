#pragma once
// Helpers for the spatial node tests: tiny graphs (graph inputs bound to images built by the
// test, one node under test) evaluated with the engine, plus image builders and comparisons.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/image.h"
#include "core/value.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "support/one_node.h"
#include "support/test_images.h"

namespace mm::spatial_test {

inline Image make_gray(int w, int h, const std::function<float(int, int)>& fn) {
  return test::gray_image(w, h, fn);
}

inline Image make_color(int w, int h, const std::function<float(int, int, int)>& fn) {
  return test::color_image(w, h, fn);
}

// Deterministic pseudo-random values in [0, 1) (a hash of the coordinates).
inline float noise(int x, int y, int k = 0) {
  uint32_t v = static_cast<uint32_t>(x) * 73856093u ^ static_cast<uint32_t>(y) * 19349663u ^
               static_cast<uint32_t>(k + 1) * 83492791u;
  v ^= v >> 13;
  v *= 0x5bd1e995u;
  v ^= v >> 15;
  return static_cast<float>(v & 0xffffff) / 16777216.f;
}

// out(x, y) = in(x - dx, y - dy), wrapping.
inline Image shifted(const Image& in, int dx, int dy) {
  return test::shift_wrap(in, dx, dy);
}

inline double total(const Image& img, int channel = 0) {
  double s = 0;
  for (size_t i = 0; i < img.pixel_count(); ++i) s += img.data()[i * img.channels() + channel];
  return s;
}

// Largest absolute difference (images must have the same shape).
inline float max_diff(const Image& a, const Image& b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  EXPECT_EQ(a.channels(), b.channels());
  if (a.size() != b.size()) return INFINITY;
  float m = 0.f;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a.data()[i] - b.data()[i]));
  return m;
}

// One node under test. Inputs are bound through graph input nodes; the graph size is the
// first input's size, or 2^size_log2 when there is none. Format float32 so nothing clamps.
struct SpatialRun {
  SpatialRun(std::string t, std::map<std::string, Value> p = {},
             std::map<std::string, Image> in = {})
      : type(std::move(t)), params(std::move(p)), inputs(std::move(in)) {}

  std::string type;
  std::map<std::string, Value> params;
  std::map<std::string, Image> inputs;  // slot -> image (1 channel: gray, 4: color)
  int size_log2 = 6;
  int tiling = 3;
  ResourceLoader loader;

  EvalResult result;

  // Evaluates; fails the test (returning an empty image) unless the node runs, or when
  // `expect_ok` is false just returns what there is (see `result.diagnostics`).
  Image run(bool expect_ok = true) {
    test::OneNodeGraph one;
    one.type = type;
    one.node_id = "node";
    one.params = params;
    one.inputs = inputs;
    one.tiling = tiling;
    one.size_log2 = size_log2;
    one.loader = loader;
    result = one.evaluate();
    return one.output(result, expect_ok);
  }

  // The first error diagnostic about the node under test (empty when there is none).
  Diagnostic error() const {
    for (const auto& d : result.diagnostics)
      if (d.severity == Severity::Error && d.node == "node") return d;
    return {};
  }
};

}  // namespace mm::spatial_test
