// Warp and Directional Warp: shifts predicted from the formulas.
#include <gtest/gtest.h>

#include "nodes/spatial_test_util.h"

namespace mm {
namespace {

using spatial_test::make_color;
using spatial_test::make_gray;
using spatial_test::max_diff;
using spatial_test::noise;
using spatial_test::shifted;
using spatial_test::SpatialRun;

Image pattern(int w, int h) {
  return make_gray(w, h, [](int x, int y) { return noise(x, y); });
}

TEST(SpatialWarp, HorizontalRampShiftsByThePredictedPixels) {
  // h = 0.25 + 0.5 x / 64: slope 0.5 / 64 per pixel; d = 16 / 256 * 64 * (0.5 / 64) UV = 2 px.
  Image in = pattern(64, 64);
  Image ramp = make_gray(64, 64, [](int x, int) { return 0.25f + 0.5f * x / 64.f; });
  SpatialRun r{"warp", {{"intensity", 16.f}}, {{"input1", in}, {"inputgradient", ramp}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  for (int y = 0; y < 64; ++y)
    for (int x = 1; x < 64; ++x)  // column 0 sees the ramp's wrap-around jump
      ASSERT_NEAR(*out.at(x, y), *in.at_wrap(x + 2, y), 1e-6) << x << "," << y;
}

TEST(SpatialWarp, VerticalRampAndHalfPixelShift) {
  // Slope 0.25 / 64 with intensity 16: a shift of one pixel down the rows (sampling y + 1);
  // intensity 8 gives half a pixel: the mean of the two rows.
  Image in = pattern(64, 64);
  Image ramp = make_gray(64, 64, [](int, int y) { return 0.25f * y / 64.f; });
  SpatialRun a{"warp", {{"intensity", 16.f}}, {{"input1", in}, {"inputgradient", ramp}}};
  SpatialRun b{"warp", {{"intensity", 8.f}}, {{"input1", in}, {"inputgradient", ramp}}};
  Image oa = a.run(), ob = b.run();
  ASSERT_FALSE(oa.empty());
  for (int y = 1; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      ASSERT_NEAR(*oa.at(x, y), *in.at_wrap(x, y + 1), 1e-6);
      ASSERT_NEAR(*ob.at(x, y), 0.5f * (*in.at(x, y) + *in.at_wrap(x, y + 1)), 1e-6);
    }
}

TEST(SpatialWarp, ResolutionIndependentDisplacement) {
  // The same ramp in UV at 128 px: the shift doubles in pixels (same UV displacement).
  Image in = pattern(128, 128);
  Image ramp = make_gray(128, 128, [](int x, int) { return 0.25f + 0.5f * x / 128.f; });
  SpatialRun r{"warp", {{"intensity", 16.f}}, {{"input1", in}, {"inputgradient", ramp}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  for (int x = 1; x < 128; ++x) ASSERT_NEAR(*out.at(x, 7), *in.at_wrap(x + 4, 7), 1e-6) << x;
}

TEST(SpatialWarp, FlatOrMissingGradientIsIdentity) {
  Image in = pattern(32, 32);
  SpatialRun a{"warp", {{"intensity", 5.f}}, {{"input1", in}}};
  EXPECT_EQ(max_diff(a.run(), in), 0.f);
  SpatialRun b{
      "warp",
      {{"intensity", 5.f}},
      {{"input1", in}, {"inputgradient", make_gray(32, 32, [](int, int) { return 0.7f; })}}};
  EXPECT_LT(max_diff(b.run(), in), 1e-7);
}

TEST(SpatialWarp, TilingSeamShiftCommutes) {
  Image in = make_color(64, 64, [](int x, int y, int k) { return noise(x, y, k); });
  Image grad = make_gray(64, 64, [](int x, int y) { return noise(x, y, 9); });
  SpatialRun a{"warp", {{"intensity", 0.5f}}, {{"input1", in}, {"inputgradient", grad}}};
  SpatialRun b{"warp",
               {{"intensity", 0.5f}},
               {{"input1", shifted(in, 11, 6)}, {"inputgradient", shifted(grad, 11, 6)}}};
  EXPECT_LT(max_diff(b.run(), shifted(a.run(), 11, 6)), 1e-6);
}

// ---------------------------------------------------------------------------------------------

Image ones(int w, int h, float v = 1.f) {
  return make_gray(w, h, [v](int, int) { return v; });
}

TEST(SpatialDirWarp, AngleAndIntensityGiveThePredictedShift) {
  Image in = pattern(64, 64);
  struct Case {
    float angle, map;
    int dx, dy;
  };
  // intensity 8 at 64 px = 2 px where the map is 1.
  for (Case c : {Case{0.f, 1.f, 2, 0}, Case{0.25f, 1.f, 0, 2}, Case{0.5f, 1.f, -2, 0},
                 Case{0.75f, 0.5f, 0, -1}, Case{1.f, 1.5f, 3, 0}}) {
    SpatialRun r{"directionalwarp",
                 {{"intensity", 8.f}, {"warpangle", c.angle}},
                 {{"input1", in}, {"inputintensity", ones(64, 64, c.map)}}};
    Image out = r.run();
    ASSERT_FALSE(out.empty());
    // out(p) = in(p + d): the content moves by -d.
    EXPECT_LT(max_diff(out, shifted(in, -c.dx, -c.dy)), 1e-5)
        << "angle " << c.angle << " map " << c.map;
  }
}

TEST(SpatialDirWarp, DiagonalAndPerPixelIntensity) {
  Image in = pattern(64, 64);
  // Angle 1/8 turn, |d| = 2 sqrt(2) px: a (2, 2) pixel shift where the map is 1, none where 0.
  Image map = make_gray(64, 64, [](int x, int) { return x < 32 ? 1.f : 0.f; });
  SpatialRun r{"directionalwarp",
               {{"intensity", 8.f * std::sqrt(2.f)}, {"warpangle", 0.125f}},
               {{"input1", in}, {"inputintensity", map}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      float want = x < 32 ? *in.at_wrap(x + 2, y + 2) : *in.at(x, y);
      ASSERT_NEAR(*out.at(x, y), want, 1e-5) << x << "," << y;
    }
}

TEST(SpatialDirWarp, UnconnectedIntensityMapMeansNoWarp) {
  Image in = pattern(32, 32);
  SpatialRun r{"directionalwarp", {{"intensity", 20.f}, {"warpangle", 0.1f}}, {{"input1", in}}};
  EXPECT_EQ(max_diff(r.run(), in), 0.f);
}

TEST(SpatialDirWarp, NonTiledAxisClampsToTheEdge) {
  Image in = pattern(64, 64);
  SpatialRun r{"directionalwarp",
               {{"intensity", 8.f}, {"warpangle", 0.f}},
               {{"input1", in}, {"inputintensity", ones(64, 64)}}};
  r.tiling = 2;  // vertical only
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  EXPECT_NEAR(*out.at(61, 5), *in.at(63, 5), 1e-6);
  EXPECT_NEAR(*out.at(62, 5), *in.at(63, 5), 1e-6);
  EXPECT_NEAR(*out.at(63, 5), *in.at(63, 5), 1e-6);
  EXPECT_NEAR(*out.at(10, 5), *in.at(12, 5), 1e-6);
}

TEST(SpatialDirWarp, TilingSeamShiftCommutes) {
  Image in = make_color(64, 64, [](int x, int y, int k) { return noise(x, y, k); });
  Image map = make_gray(64, 64, [](int x, int y) { return noise(x, y, 3); });
  SpatialRun a{"directionalwarp",
               {{"intensity", 12.f}, {"warpangle", 0.37f}},
               {{"input1", in}, {"inputintensity", map}}};
  SpatialRun b{"directionalwarp",
               {{"intensity", 12.f}, {"warpangle", 0.37f}},
               {{"input1", shifted(in, 60, 3)}, {"inputintensity", shifted(map, 60, 3)}}};
  EXPECT_LT(max_diff(b.run(), shifted(a.run(), 60, 3)), 1e-5);
}

}  // namespace
}  // namespace mm
