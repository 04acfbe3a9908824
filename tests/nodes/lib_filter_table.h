#pragma once
// Property table for library filter nodes (nodes with image inputs): one row per node type with
// its synthetic inputs and parameter sweeps; the suites in lib_xform_test.cpp and
// lib_normal_test.cpp check a golden image at the defaults, that every swept parameter changes
// the output, seamless tiling on seamless inputs, seeding and thread-count independence.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/thread_pool.h"
#include "nodes/lib_test_util.h"
#include "nodes/spatial_test_util.h"
#include "support/golden.h"
#include "support/test_images.h"
#include "support/values.h"

namespace mm::test::libfilter {

using Params = std::map<std::string, Value>;
using Inputs = std::map<std::string, Image>;

inline constexpr int kSize = 64;
inline constexpr double kTwoPi = 6.283185307179586;

// Seamless smooth gray image with features in both directions and no mirror symmetry.
inline Image seamless_gray(int n = kSize) {
  return gray_image(n, n, [n](int x, int y) {
    const double u = (x + 0.5) / n, v = (y + 0.5) / n;
    return static_cast<float>(0.5 + 0.22 * std::sin(kTwoPi * u) +
                              0.15 * std::cos(kTwoPi * 2 * v + 0.3) +
                              0.1 * std::sin(kTwoPi * (u + 2 * v) + 1.0));
  });
}
// Seamless colour image (each channel its own phase), alpha 1.
inline Image seamless_color(int n = kSize) {
  return color_image(n, n, [n](int x, int y, int k) {
    if (k == 3) return 1.f;
    const double u = (x + 0.5) / n, v = (y + 0.5) / n;
    return static_cast<float>(0.5 + 0.2 * std::sin(kTwoPi * (u + 0.3 * k)) +
                              0.15 * std::cos(kTwoPi * (2 * v + 0.2 * k)) +
                              0.1 * std::sin(kTwoPi * (u + 2 * v) + k));
  });
}
// Seamless vector field: RG smooth around 0.5, B 1.
inline Image seamless_vectors(int n = kSize) {
  return color_image(n, n, [n](int x, int y, int k) {
    const double u = (x + 0.5) / n, v = (y + 0.5) / n;
    if (k == 0) return static_cast<float>(0.5 + 0.3 * std::sin(kTwoPi * v));
    if (k == 1) return static_cast<float>(0.5 + 0.3 * std::cos(kTwoPi * u));
    return 1.f;
  });
}
// Tangent-space normal map (DirectX) of the seamless gray height, analytic slopes.
inline Image seamless_normals(int n = kSize, double strength = 0.6) {
  return color_image(n, n, [n, strength](int x, int y, int k) {
    if (k == 3) return 1.f;
    const double u = (x + 0.5) / n, v = (y + 0.5) / n;
    const double dx =
        strength * (0.22 * std::cos(kTwoPi * u) + 0.1 * std::cos(kTwoPi * (u + 2 * v) + 1.0));
    const double dy = strength * (-0.3 * std::sin(kTwoPi * 2 * v + 0.3) +
                                  0.2 * std::cos(kTwoPi * (u + 2 * v) + 1.0));
    const double l = std::sqrt(dx * dx + dy * dy + 1.0);
    const double c[3] = {-dx / l, -dy / l, 1.0 / l};
    return static_cast<float>(0.5 * c[k] + 0.5);
  });
}

struct Sweep {
  Params baseline;  // on top of the defaults
  Params changed;   // on top of the baseline
  int tiling = 3;   // some parameters only act on non-tiled axes
};

struct Spec {
  const char* type;
  std::function<Inputs()> inputs;
  std::vector<Sweep> sweeps;
  bool random = false;   // uses the seed (at `seeded`)
  Params seeded;         // parameters under which the seed matters
  bool seamless = true;  // the generic seam check applies (else tested per node or skipped)
  Params golden_params;  // the golden's parameters (empty: the defaults)
};

inline Image run_node(const std::string& type, const Params& p, const Inputs& in, int tiling = 3) {
  spatial_test::SpatialRun r(type, p, in);
  r.tiling = tiling;
  r.size_log2 = 6;
  return r.run();
}

// Same, on an explicit thread pool (SpatialRun has no pool option).
inline Image run_on_pool(const std::string& type, const Params& p, const Inputs& in,
                         ThreadPool& pool) {
  Graph g;
  g.name = "filter_test";
  g.base_params["format"] = Param{Value{int32_t{3}}, nullptr, std::nullopt};
  EvalOptions opts;
  Node n;
  n.id = "node";
  n.type = type;
  int lw = 6, lh = 6;
  bool sized = false;
  for (const auto& [slot, img] : in) {
    Node src;
    src.id = "in_" + slot;
    src.type = img.channels() == 1 ? "input_grayscale" : "input_color";
    src.params["identifier"] = Param{Value{slot}, nullptr, std::nullopt};
    g.nodes.push_back(src);
    n.inputs[slot] = Connection{src.id, ""};
    opts.inputs[slot] = std::make_shared<Image>(img);
    if (!sized) {
      lw = static_cast<int>(std::lround(std::log2(img.width())));
      lh = static_cast<int>(std::lround(std::log2(img.height())));
      sized = true;
    }
  }
  for (const auto& [name, v] : p) n.params[name] = Param{v, nullptr, std::nullopt};
  g.nodes.push_back(n);
  opts.size_log2 = Int2{lw, lh};
  opts.pool = &pool;
  Engine engine;
  EvalResult r = engine.evaluate(g, opts);
  EXPECT_TRUE(r.ok()) << to_string(r.diagnostics);
  ImagePtr img = r.image(g, "node");
  return img ? *img : Image();
}

inline Params merged(const Params& a, const Params& b) {
  Params m = a;
  for (const auto& [k, v] : b) m[k] = v;
  return m;
}

// Mean absolute difference across the wrap-around border against inside the image, over every
// channel of a gray or colour image.
inline void seam_measures(const Image& img, double& inside, double& border) {
  const int w = img.width(), h = img.height(), c = img.channels();
  double si = 0, sb = 0;
  size_t ni = 0, nb = 0;
  for (int k = 0; k < std::min(c, 3); ++k) {
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x + 1 < w; ++x, ++ni) si += std::abs(img.at(x + 1, y)[k] - img.at(x, y)[k]);
      sb += std::abs(img.at(0, y)[k] - img.at(w - 1, y)[k]), ++nb;
    }
    for (int x = 0; x < w; ++x) {
      for (int y = 0; y + 1 < h; ++y, ++ni) si += std::abs(img.at(x, y + 1)[k] - img.at(x, y)[k]);
      sb += std::abs(img.at(x, 0)[k] - img.at(x, h - 1)[k]), ++nb;
    }
  }
  inside = ni ? si / ni : 0;
  border = nb ? sb / nb : 0;
}

// Runs the generic checks of one row.
inline void check_golden(const Spec& s) {
  Image img = run_node(s.type, s.golden_params, s.inputs());
  ASSERT_EQ(img.width(), kSize);
  expect_golden(std::string("lib/") + s.type, img);
}

inline void check_sweeps(const Spec& s) {
  const Inputs in = s.inputs();
  for (const Sweep& sw : s.sweeps) {
    Image a = run_node(s.type, sw.baseline, in, sw.tiling);
    Image b = run_node(s.type, merged(sw.baseline, sw.changed), in, sw.tiling);
    EXPECT_GT(libgen::mean_abs_diff(a, b), 1e-3)
        << s.type << ": " << sw.changed.begin()->first << " does not change the output";
  }
}

inline void check_seamless(const Spec& s) {
  if (!s.seamless) GTEST_SKIP() << "not continuous across the border by design; tested per node";
  Image img = run_node(s.type, s.golden_params, s.inputs());
  double inside = 0, border = 0;
  seam_measures(img, inside, border);
  EXPECT_GT(inside, 0.0) << s.type;
  EXPECT_LE(border, 2.5 * inside + 1e-4) << s.type << " inside " << inside << " border " << border;
}

inline void check_seeded(const Spec& s) {
  const Inputs in = s.inputs();
  Image a = run_node(s.type, merged(s.seeded, {{"randomseed", I(0)}}), in);
  Image a2 = run_node(s.type, merged(s.seeded, {{"randomseed", I(0)}}), in);
  Image b = run_node(s.type, merged(s.seeded, {{"randomseed", I(7)}}), in);
  EXPECT_EQ(libgen::max_abs_diff_f(a, a2), 0.f) << "same seed, different output";
  if (s.random)
    EXPECT_GT(libgen::mean_abs_diff(a, b), 1e-3) << "different seeds give the same output";
  else
    EXPECT_EQ(libgen::max_abs_diff_f(a, b), 0.f) << "a deterministic node depends on the seed";
}

inline void check_threads(const Spec& s) {
  ThreadPool one(1), three(3);
  const Inputs in = s.inputs();
  const Params p = merged(s.seeded, s.golden_params);
  Image a = run_on_pool(s.type, p, in, one), b = run_on_pool(s.type, p, in, three);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << s.type << " differs between 1 and 3 threads";
}

}  // namespace mm::test::libfilter
