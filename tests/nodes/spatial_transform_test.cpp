// Transformation 2D and Gradient Map (Dynamic).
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

Image checker(int n, int cell) {
  return make_gray(n, n, [cell](int x, int y) { return ((x / cell + y / cell) % 2) ? 1.f : 0.f; });
}

SpatialRun transform(Image in, Float4 m, Float2 off = {0, 0}) {
  return SpatialRun{
      "transformation", {{"matrix22", m}, {"offset", off}}, {{"input1", std::move(in)}}};
}

TEST(SpatialTransform, IdentityIsExact) {
  Image in = make_color(64, 64, [](int x, int y, int k) { return noise(x, y, k); });
  EXPECT_EQ(max_diff(transform(in, {1, 0, 0, 1}).run(), in), 0.f);
}

TEST(SpatialTransform, ScaleTwoTilesTheCheckerTwice) {
  // 2 0 0 2 maps output UV to twice the source UV: 8 px cells become 4 px cells.
  Image out = transform(checker(64, 8), {2, 0, 0, 2}).run();
  EXPECT_LT(max_diff(out, checker(64, 4)), 1e-6);
}

TEST(SpatialTransform, OffsetByHalfATile) {
  Image in = make_gray(64, 64, [](int x, int y) { return noise(x, y); });
  // Offset is in source UV: out(p) = in(p + 0.5).
  EXPECT_EQ(max_diff(transform(in, {1, 0, 0, 1}, {0.5f, 0.5f}).run(), shifted(in, 32, 32)), 0.f);
  // With 2x tiling, offset 0.25 moves the content by half a (half-size) tile: 16 px.
  Image tiled = transform(in, {2, 0, 0, 2}).run();
  Image moved = transform(in, {2, 0, 0, 2}, {0.25f, 0.f}).run();
  EXPECT_LT(max_diff(moved, shifted(tiled, -8, 0)), 1e-6);
}

TEST(SpatialTransform, QuarterTurnRotation) {
  Image in = make_gray(64, 64, [](int x, int y) { return noise(x, y); });
  // Stored 0 -1 1 0: source = (py, -px) around the centre, so out(x, y) = in(y, 63 - x).
  Image out = transform(in, {0, -1, 1, 0}).run();
  ASSERT_FALSE(out.empty());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) ASSERT_NEAR(*out.at(x, y), *in.at(y, 63 - x), 1e-6);
}

TEST(SpatialTransform, NearestVersusBilinear) {
  Image in = make_gray(64, 64, [](int x, int y) { return noise(x, y); });
  const Float2 half_px{0.5f / 64, 0.f};
  SpatialRun bil = transform(in, {1, 0, 0, 1}, half_px);
  SpatialRun nea = transform(in, {1, 0, 0, 1}, half_px);
  nea.params["filtering"] = int32_t{1};
  Image ob = bil.run(), on = nea.run();
  ASSERT_FALSE(ob.empty());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      ASSERT_NEAR(*ob.at(x, y), 0.5f * (*in.at(x, y) + *in.at_wrap(x + 1, y)), 1e-6);
      ASSERT_EQ(*on.at(x, y), *in.at_wrap(x + 1, y));
    }
}

TEST(SpatialTransform, TilingOffShowsTheMatteColor) {
  Image in = make_color(64, 64, [](int x, int y, int k) { return k == 3 ? 1.f : noise(x, y, k); });
  SpatialRun r = transform(in, {2, 0, 0, 2});
  r.params["mattecolor"] = Float4{0.2f, 0.4f, 0.6f, 1.f};
  r.tiling = 0;
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  // Half size, centred: [16, 48) shows the picture, the rest is matte.
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float* p = out.at(x, y);
      bool inside = x >= 16 && x < 48 && y >= 16 && y < 48;
      if (!inside) {
        ASSERT_NEAR(p[0], 0.2f, 1e-6) << x << "," << y;
        ASSERT_NEAR(p[2], 0.6f, 1e-6);
      } else {
        // Source pixel pair (2x - 32, 2x - 31): their mean.
        float want = 0.25f * (in.at(2 * x - 32, 2 * y - 32)[1] + in.at(2 * x - 31, 2 * y - 32)[1] +
                              in.at(2 * x - 32, 2 * y - 31)[1] + in.at(2 * x - 31, 2 * y - 31)[1]);
        ASSERT_NEAR(p[1], want, 1e-6) << x << "," << y;
      }
    }
  // Horizontal tiling only: the matte appears above and below, the picture repeats sideways.
  r.tiling = 1;
  Image h = r.run();
  EXPECT_NEAR(h.at(3, 30)[1], out.at(35, 30)[1], 1e-6);
  EXPECT_NEAR(h.at(30, 3)[1], 0.4f, 1e-6);
}

TEST(SpatialTransform, AutomaticMipLevelRule) {
  Image in = make_gray(64, 64, [](int x, int y) { return noise(x, y); });
  auto with_level = [&](Float4 m, Float2 off, int level) {
    SpatialRun r = transform(in, m, off);
    r.params["mipmapmode"] = int32_t{1};
    r.params["manualmiplevel"] = int32_t{level};
    return r.run();
  };
  // Scale 3: k = 3 >= 2^1.5, so level 2.
  EXPECT_EQ(max_diff(transform(in, {3, 0, 0, 3}).run(), with_level({3, 0, 0, 3}, {0, 0}, 2)), 0.f);
  EXPECT_GT(max_diff(with_level({3, 0, 0, 3}, {0, 0}, 2), with_level({3, 0, 0, 3}, {0, 0}, 0)),
            0.01f);
  // Scale 2 with a whole-pixel offset: level 1 reduced to 0; with offset 0.1 it stays 1.
  EXPECT_EQ(max_diff(transform(in, {2, 0, 0, 2}).run(), with_level({2, 0, 0, 2}, {0, 0}, 0)), 0.f);
  EXPECT_EQ(max_diff(transform(in, {2, 0, 0, 2}, {0.1f, 0}).run(),
                     with_level({2, 0, 0, 2}, {0.1f, 0}, 1)),
            0.f);
  // Manual level 1 at identity on a one-pixel checker: the 2x2 means, all 0.5.
  SpatialRun m = transform(checker(64, 1), {1, 0, 0, 1});
  m.params["mipmapmode"] = int32_t{1};
  m.params["manualmiplevel"] = int32_t{1};
  Image om = m.run();
  for (size_t i = 0; i < om.size(); ++i) ASSERT_NEAR(om.data()[i], 0.5f, 1e-6);
}

TEST(SpatialTransform, TilingSeamShiftCommutes) {
  Image in = make_color(64, 64, [](int x, int y, int k) { return noise(x, y, k); });
  SpatialRun a = transform(in, {1, 0, 0, 1}, {0.3f, 0.1f});
  SpatialRun b = transform(shifted(in, 13, 50), {1, 0, 0, 1}, {0.3f, 0.1f});
  EXPECT_LT(max_diff(b.run(), shifted(a.run(), 13, 50)), 1e-5);
}

TEST(SpatialTransform, NonFiniteMatrixIsAUserError) {
  SpatialRun r = transform(checker(16, 2), {NAN, 0, 0, 1});
  r.run(false);
  EXPECT_FALSE(r.result.ok());
  EXPECT_EQ(r.error().field, "params.matrix22") << to_string(r.result.diagnostics);
}

// ---------------------------------------------------------------------------------------------

// G(x, y) = (x + 100 y) / 10000 on 64 x 64.
Image gradient_image() {
  return make_gray(64, 64, [](int x, int y) { return (x + 100.f * y) / 10000.f; });
}

TEST(SpatialDynGradient, HorizontalReadsTheRowAtCoordinate) {
  // Value k / 63 reads column k (corner aligned); coordinate 5 / 63 picks row 5.
  Image v = make_gray(64, 64, [](int x, int y) { return ((x * 7 + y * 3) % 64) / 63.f; });
  SpatialRun r{
      "dyngradient", {{"coordinate", 5.f / 63.f}}, {{"input1", v}, {"input2", gradient_image()}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      int k = (x * 7 + y * 3) % 64;
      ASSERT_NEAR(*out.at(x, y), (k + 500.f) / 10000.f, 1e-6) << x << "," << y;
    }
}

TEST(SpatialDynGradient, VerticalReadsTheColumnAndInterpolates) {
  Image v = make_gray(64, 64, [](int x, int) { return x / 63.f; });
  SpatialRun r{"dyngradient",
               {{"uvselector", int32_t{1}}, {"coordinate", 10.5f / 63.f}},
               {{"input1", v}, {"input2", gradient_image()}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  for (int x = 0; x < 64; ++x) ASSERT_NEAR(*out.at(x, 3), (10.5f + 100.f * x) / 10000.f, 1e-5) << x;
}

TEST(SpatialDynGradient, ClampOrRepeatOutOfRangeValues) {
  Image v = make_gray(64, 64, [](int, int) { return 1.f + 16.f / 63.f; });
  SpatialRun c{"dyngradient", {}, {{"input1", v}, {"input2", gradient_image()}}};
  SpatialRun p{
      "dyngradient", {{"addressingrepeat", true}}, {{"input1", v}, {"input2", gradient_image()}}};
  EXPECT_NEAR(*c.run().at(3, 3), 63.f / 10000.f, 1e-6);
  EXPECT_NEAR(*p.run().at(3, 3), 16.f / 10000.f, 1e-5);
}

TEST(SpatialDynGradient, ColorGradientGivesColorOutput) {
  Image g = make_color(64, 64, [](int x, int, int k) { return k == 3 ? 1.f : (x + k) / 100.f; });
  Image v = make_gray(64, 64, [](int, int) { return 20.f / 63.f; });
  SpatialRun r{"dyngradient", {}, {{"input1", v}, {"input2", g}}};
  Image out = r.run();
  ASSERT_EQ(out.channels(), 4);
  EXPECT_NEAR(out.at(0, 0)[0], 0.20f, 1e-6);
  EXPECT_NEAR(out.at(0, 0)[2], 0.22f, 1e-6);
  EXPECT_NEAR(out.at(0, 0)[3], 1.f, 1e-6);
}

TEST(SpatialDynGradient, TilingSeamShiftCommutes) {
  Image v = make_gray(64, 64, [](int x, int y) { return noise(x, y); });
  SpatialRun a{
      "dyngradient", {{"coordinate", 0.3f}}, {{"input1", v}, {"input2", gradient_image()}}};
  SpatialRun b{"dyngradient",
               {{"coordinate", 0.3f}},
               {{"input1", shifted(v, 21, 9)}, {"input2", gradient_image()}}};
  EXPECT_LT(max_diff(b.run(), shifted(a.run(), 21, 9)), 1e-7);
}

}  // namespace
}  // namespace mm
