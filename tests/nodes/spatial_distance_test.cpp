// Distance: falloff at known radii, wrap-around, the three metrics against brute force, and the
// source modes.
#include <gtest/gtest.h>

#include <cmath>

#include "nodes/spatial_test_util.h"

namespace mm {
namespace {

using spatial_test::make_color;
using spatial_test::make_gray;
using spatial_test::max_diff;
using spatial_test::noise;
using spatial_test::shifted;
using spatial_test::SpatialRun;

Image seeds(int w, int h, std::vector<std::pair<int, int>> pts) {
  return make_gray(w, h, [&](int x, int y) {
    for (auto [px, py] : pts)
      if (px == x && py == y) return 1.f;
    return 0.f;
  });
}

TEST(SpatialDistance, SinglePixelGivesLinearFalloff) {
  // distance 40 at 64 px: D = 10 px.
  SpatialRun r{"distance", {{"distance", 40.f}}, {{"mask", seeds(64, 64, {{10, 20}})}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  EXPECT_FLOAT_EQ(*out.at(10, 20), 1.f);
  EXPECT_NEAR(*out.at(13, 24), 0.5f, 1e-6);  // d = 5
  EXPECT_NEAR(*out.at(10, 12), 0.2f, 1e-6);  // d = 8
  EXPECT_NEAR(*out.at(16, 28), 0.0f, 1e-6);  // d = 10
  EXPECT_EQ(*out.at(30, 30), 0.f);
  EXPECT_NEAR(*out.at(11, 21), 1.f - std::sqrt(2.f) / 10.f, 1e-6);
}

TEST(SpatialDistance, FalloffWrapsAcrossTheBorder) {
  SpatialRun r{"distance", {{"distance", 40.f}}, {{"mask", seeds(64, 64, {{1, 62}})}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  EXPECT_NEAR(*out.at(61, 62), 0.6f, 1e-6);  // 4 px to the left through x = 0
  EXPECT_NEAR(*out.at(1, 2), 0.6f, 1e-6);    // 4 px down through y = 63
  EXPECT_NEAR(*out.at(62, 2), 0.5f, 1e-6);   // (3, 4) through the corner
}

// Brute-force torus distance to the nearest seed.
double brute(const Image& mask, int x, int y, int metric) {
  const int w = mask.width(), h = mask.height();
  double best = INFINITY;
  for (int sy = 0; sy < h; ++sy)
    for (int sx = 0; sx < w; ++sx) {
      if (!(*mask.at(sx, sy) > 0.5f)) continue;
      int dx = std::abs(sx - x), dy = std::abs(sy - y);
      dx = std::min(dx, w - dx);
      dy = std::min(dy, h - dy);
      double d = metric == 0 ? std::hypot(dx, dy) : metric == 1 ? dx + dy : std::max(dx, dy);
      best = std::min(best, d);
    }
  return best;
}

TEST(SpatialDistance, ExactForEveryMetricOnRandomMasks) {
  const char* names[] = {"euclidean", "manhattan", "chebyshev"};
  for (int trial = 0; trial < 3; ++trial) {
    const int w = trial == 1 ? 64 : 32, h = trial == 2 ? 64 : 32;
    const float density = trial == 0 ? 0.02f : 0.005f;
    Image mask =
        make_gray(w, h, [&](int x, int y) { return noise(x, y, trial) < density ? 0.9f : 0.3f; });
    for (int metric = 0; metric < 3; ++metric) {
      // D = 100 px: no clamping, so d = (1 - v) D.
      const float param = 100.f * 256.f / w;
      SpatialRun r{
          "distance", {{"distance", param}, {"distancemode", int32_t{metric}}}, {{"mask", mask}}};
      Image out = r.run();
      ASSERT_FALSE(out.empty());
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          double d = (1.0 - *out.at(x, y)) * 100.0;
          ASSERT_NEAR(d, brute(mask, x, y, metric), 2e-4)
              << names[metric] << " trial " << trial << " at " << x << "," << y;
        }
    }
  }
}

TEST(SpatialDistance, EmptyMaskIsBlackAndTinyDistanceIsTheBinarisedMask) {
  SpatialRun e{"distance",
               {{"distance", 40.f}},
               {{"mask", make_gray(32, 32, [](int, int) { return 0.5f; })}}};
  Image oe = e.run();
  for (size_t i = 0; i < oe.size(); ++i) ASSERT_EQ(oe.data()[i], 0.f);
  Image mask = make_gray(32, 32, [](int x, int y) { return noise(x, y); });
  SpatialRun t{"distance", {{"distance", 4.f}}, {{"mask", mask}}};  // D = 0.5 px
  Image ot = t.run();
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) ASSERT_EQ(*ot.at(x, y), *mask.at(x, y) > 0.5f ? 1.f : 0.f);
}

TEST(SpatialDistance, CombineSpreadsTheSeedValueTimesTheFalloff) {
  Image mask = seeds(64, 64, {{10, 10}, {40, 10}});
  Image src = make_gray(64, 64, [](int x, int) { return x < 25 ? 0.8f : 0.4f; });
  SpatialRun r{"distance", {{"distance", 40.f}}, {{"mask", mask}, {"source", src}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  EXPECT_NEAR(*out.at(14, 13), 0.8f * 0.5f, 1e-6);  // d = 5 from (10, 10)
  EXPECT_NEAR(*out.at(36, 13), 0.4f * 0.5f, 1e-6);  // d = 5 from (40, 10), own source 0.4
  EXPECT_NEAR(*out.at(20, 10), 0.0f, 1e-6);         // d = 10
}

TEST(SpatialDistance, ColorCombineCopiesRgbAndFadesAlpha) {
  Image mask = seeds(64, 64, {{10, 10}, {40, 40}});
  Image src = make_color(64, 64, [](int x, int y, int k) {
    if (k == 3) return 1.f;
    return x + y < 50 ? 0.1f * (k + 1) : 0.9f - 0.1f * k;
  });
  SpatialRun r{
      "distance", {{"distance", 40.f}, {"colorswitch", true}}, {{"mask", mask}, {"source", src}}};
  Image out = r.run();
  ASSERT_EQ(out.channels(), 4);
  const float* p = out.at(13, 14);  // d = 5 from the first seed
  EXPECT_NEAR(p[0], 0.1f, 1e-6);
  EXPECT_NEAR(p[1], 0.2f, 1e-6);
  EXPECT_NEAR(p[2], 0.3f, 1e-6);
  EXPECT_NEAR(p[3], 0.5f, 1e-6);
  const float* q = out.at(45, 50);  // nearest seed (40, 40) at d = 11.2 > D
  EXPECT_NEAR(q[0], 0.9f, 1e-6);
  EXPECT_NEAR(q[2], 0.7f, 1e-6);
  EXPECT_EQ(q[3], 0.f);
}

TEST(SpatialDistance, OnlySourceKeepsTheSeedColourWithinTheDistance) {
  Image mask = seeds(64, 64, {{10, 10}});
  Image src = make_gray(
      64, 64, [](int x, int y) { return (x == 10 && y == 10) ? 0.9f : 0.2f + 0.001f * x; });
  SpatialRun r{"distance",
               {{"distance", 40.f}, {"combinedistance", false}},
               {{"mask", mask}, {"source", src}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  EXPECT_NEAR(*out.at(14, 13), 0.9f, 1e-6);          // d = 5 < 10
  EXPECT_NEAR(*out.at(30, 10), 0.2f + 0.03f, 1e-6);  // d = 20: own value
}

TEST(SpatialDistance, ColorWithoutSourceIsGrayFalloffOpaque) {
  SpatialRun r{
      "distance", {{"distance", 80.f}, {"colorswitch", true}}, {{"mask", seeds(32, 32, {{5, 5}})}}};
  Image out = r.run();
  ASSERT_EQ(out.channels(), 4);
  const float* p = out.at(5, 10);
  EXPECT_NEAR(p[0], 0.5f, 1e-6);
  EXPECT_NEAR(p[1], 0.5f, 1e-6);
  EXPECT_NEAR(p[2], 0.5f, 1e-6);
  EXPECT_EQ(p[3], 1.f);
}

TEST(SpatialDistance, ResolutionIndependentRadius) {
  // The same UV radius at 128 px: D = 20 px, the seed at twice the pixel position.
  SpatialRun r{"distance", {{"distance", 40.f}}, {{"mask", seeds(128, 128, {{20, 40}})}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  EXPECT_NEAR(*out.at(26, 48), 0.5f, 1e-6);  // d = 10 = D / 2
}

TEST(SpatialDistance, TilingSeamShiftCommutes) {
  Image mask = make_gray(64, 64, [](int x, int y) { return noise(x, y) < 0.01f ? 1.f : 0.f; });
  for (int metric = 0; metric < 3; ++metric) {
    SpatialRun a{
        "distance", {{"distance", 60.f}, {"distancemode", int32_t{metric}}}, {{"mask", mask}}};
    SpatialRun b{"distance",
                 {{"distance", 60.f}, {"distancemode", int32_t{metric}}},
                 {{"mask", shifted(mask, 17, 40)}}};
    EXPECT_LT(max_diff(b.run(), shifted(a.run(), 17, 40)), 1e-6) << metric;
  }
}

TEST(SpatialDistance, BadModeIsAUserError) {
  SpatialRun r{"distance", {{"distancemode", int32_t{7}}}, {{"mask", seeds(16, 16, {{1, 1}})}}};
  r.run(false);
  EXPECT_FALSE(r.result.ok());
  EXPECT_EQ(r.error().field, "params.distancemode") << to_string(r.result.diagnostics);
}

}  // namespace
}  // namespace mm
