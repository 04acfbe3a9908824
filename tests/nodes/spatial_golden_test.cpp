// One golden image per spatial node at 64 x 64 on structured inputs (references in
// tests/golden_data/spatial/; refresh with MM_UPDATE_GOLDENS=1 and review them).
#include <gtest/gtest.h>

#include <cmath>

#include "nodes/spatial_test_util.h"
#include "support/golden.h"

namespace mm {
namespace {

using spatial_test::make_color;
using spatial_test::make_gray;
using spatial_test::SpatialRun;

// A disc, a diagonal band and an 8 px checker in the corner, in color.
Image shapes() {
  return make_color(64, 64, [](int x, int y, int k) {
    if (k == 3) return 1.f;
    const float dx = x - 40.f, dy = y - 24.f;
    const bool disc = dx * dx + dy * dy < 144.f;
    const bool band = std::abs(x - y) < 4;
    const bool check = x < 24 && y >= 40 && ((x / 8 + y / 8) % 2);
    const float base[3] = {0.1f, 0.15f, 0.3f};
    if (disc) return k == 0 ? 0.9f : (k == 1 ? 0.6f : 0.1f);
    if (band) return k == 1 ? 0.8f : 0.3f;
    if (check) return 1.f;
    return base[k];
  });
}

// Smooth gray height: two bumps.
Image bumps() {
  return make_gray(64, 64, [](int x, int y) {
    auto bump = [](float dx, float dy, float r) {
      return std::exp(-(dx * dx + dy * dy) / (r * r));
    };
    return 0.8f * bump(x - 20.f, y - 20.f, 10.f) + 0.6f * bump(x - 44.f, y - 40.f, 14.f);
  });
}

Image dots() {
  return make_gray(64, 64, [](int x, int y) {
    return ((x == 12 && y == 12) || (x == 50 && y == 20) || (x == 30 && y == 52) ||
            (x == 63 && y == 0))
               ? 1.f
               : 0.f;
  });
}

TEST(SpatialGolden, Blur) {
  SpatialRun r{"blur", {{"intensity", 12.f}}, {{"input1", shapes()}}};
  mm::test::expect_golden("spatial/blur", r.run());
}

TEST(SpatialGolden, DirectionalBlur) {
  SpatialRun r{
      "dirmotionblur", {{"intensity", 24.f}, {"mblurangle", 0.08f}}, {{"input1", shapes()}}};
  mm::test::expect_golden("spatial/dirmotionblur", r.run());
}

TEST(SpatialGolden, MotionBlur) {
  SpatialRun r{
      "motionblur", {{"intensity", 6.f}}, {{"input1", shapes()}, {"inputgradient", bumps()}}};
  mm::test::expect_golden("spatial/motionblur", r.run());
}

TEST(SpatialGolden, DirectionalWarp) {
  SpatialRun r{"directionalwarp",
               {{"intensity", 20.f}, {"warpangle", 0.3f}},
               {{"input1", shapes()}, {"inputintensity", bumps()}}};
  mm::test::expect_golden("spatial/directionalwarp", r.run());
}

TEST(SpatialGolden, Warp) {
  SpatialRun r{"warp", {{"intensity", 4.f}}, {{"input1", shapes()}, {"inputgradient", bumps()}}};
  mm::test::expect_golden("spatial/warp", r.run());
}

TEST(SpatialGolden, Distance) {
  SpatialRun r{"distance", {{"distance", 80.f}}, {{"mask", dots()}}};
  mm::test::expect_golden("spatial/distance", r.run());
}

TEST(SpatialGolden, DistanceColorSource) {
  SpatialRun r{"distance",
               {{"distance", 80.f}, {"colorswitch", true}},
               {{"mask", dots()}, {"source", shapes()}}};
  mm::test::expect_golden("spatial/distance_color", r.run());
}

TEST(SpatialGolden, DynGradient) {
  SpatialRun r{
      "dyngradient", {{"coordinate", 0.375f}}, {{"input1", bumps()}, {"input2", shapes()}}};
  mm::test::expect_golden("spatial/dyngradient", r.run());
}

TEST(SpatialGolden, Transformation) {
  // Rotated by 30 degrees and shrunk by 1.5 with tiling off over an orange matte.
  const float c = std::cos(0.5235988f) * 1.5f, s = std::sin(0.5235988f) * 1.5f;
  SpatialRun r{"transformation",
               {{"matrix22", Float4{c, -s, s, c}},
                {"offset", Float2{0.1f, -0.05f}},
                {"mattecolor", Float4{1.f, 0.5f, 0.f, 1.f}}},
               {{"input1", shapes()}}};
  r.tiling = 0;
  mm::test::expect_golden("spatial/transformation", r.run());
}

TEST(SpatialGolden, Bitmap) {
  auto img = std::make_shared<Image>(shapes());
  SpatialRun r{"bitmap", {{"bitmapresourcepath", Value{std::string("shapes")}}}, {}};
  r.size_log2 = 7;  // smooth 2x enlargement
  r.loader = [img](const std::string&) -> ImagePtr { return img; };
  mm::test::expect_golden("spatial/bitmap", r.run());
}

}  // namespace
}  // namespace mm
