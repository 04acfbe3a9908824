// Blur, Directional Blur and Motion Blur against hand-computed kernels.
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
using spatial_test::total;

// The anti-aliased box weight of offset k for half-width r (normalised).
double box_weight(double r, int k) {
  return std::clamp(r + 0.5 - std::abs(k), 0.0, 1.0) / (2 * r);
}

Image impulse(int w, int h, int x0, int y0) {
  return make_gray(w, h, [&](int x, int y) { return x == x0 && y == y0 ? 1.f : 0.f; });
}

TEST(SpatialBlur, ImpulseGivesTheSeparableBoxAndSumsToOne) {
  SpatialRun r{"blur", {{"intensity", 9.f}}, {{"input1", impulse(64, 64, 20, 30)}}};
  Image out = r.run();  // r = 9 * 64 / 256 = 2.25 px
  ASSERT_FALSE(out.empty());
  EXPECT_NEAR(total(out), 1.0, 1e-5);
  double worst = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      double want = box_weight(2.25, x - 20) * box_weight(2.25, y - 30);
      worst = std::max(worst, std::abs(*out.at(x, y) - want));
    }
  EXPECT_LT(worst, 1e-6);
  // Width: taps at +-2 carry 0.75 of a full tap, +-3 nothing.
  EXPECT_NEAR(*out.at(22, 30) / *out.at(20, 30), 0.75, 1e-5);
  EXPECT_EQ(*out.at(23, 30), 0.f);
}

TEST(SpatialBlur, ImpulseWrapsAcrossTheBorder) {
  SpatialRun r{"blur", {{"intensity", 8.f}}, {{"input1", impulse(64, 64, 0, 63)}}};
  Image out = r.run();  // r = 2 px
  ASSERT_FALSE(out.empty());
  EXPECT_NEAR(*out.at(62, 0), box_weight(2, 2) * box_weight(2, 1), 1e-6);
  EXPECT_NEAR(*out.at(1, 61), box_weight(2, 1) * box_weight(2, 2), 1e-6);
  EXPECT_NEAR(total(out), 1.0, 1e-5);
}

TEST(SpatialBlur, ConstantStaysConstantInColorIncludingAlpha) {
  Image in = make_color(32, 32, [](int, int, int k) { return 0.2f + 0.2f * k; });
  SpatialRun r{"blur", {{"intensity", 37.f}}, {{"input1", in}}};
  Image out = r.run();
  ASSERT_EQ(out.channels(), 4);
  EXPECT_LT(max_diff(out, in), 1e-5);
}

TEST(SpatialBlur, AlphaIsBlurredToo) {
  Image in = make_color(
      64, 64, [](int x, int y, int k) { return k == 3 ? (x == 10 && y == 10 ? 1.f : 0.f) : 0.5f; });
  SpatialRun r{"blur", {{"intensity", 8.f}}, {{"input1", in}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  EXPECT_NEAR(out.at(10, 10)[3], box_weight(2, 0) * box_weight(2, 0), 1e-6);
  EXPECT_NEAR(total(out, 3), 1.0, 1e-5);
}

TEST(SpatialBlur, SameUvFootprintAtTwoResolutions) {
  // The same 4 x 4 checker at 64 and 128 px; blurring with the same intensity must give the
  // same continuous result: each 64 px sample is the mean of the two 128 px samples around it.
  auto checker = [](int n) {
    return make_gray(n, n, [n](int x, int y) { return ((x * 4 / n + y * 4 / n) % 2) ? 1.f : 0.f; });
  };
  SpatialRun a{"blur", {{"intensity", 20.f}}, {{"input1", checker(64)}}};
  SpatialRun b{"blur", {{"intensity", 20.f}}, {{"input1", checker(128)}}};
  Image lo = a.run(), hi = b.run();
  ASSERT_FALSE(lo.empty());
  ASSERT_FALSE(hi.empty());
  double worst = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      double m = 0.25 * (*hi.at(2 * x, 2 * y) + *hi.at(2 * x + 1, 2 * y) +
                         *hi.at(2 * x, 2 * y + 1) + *hi.at(2 * x + 1, 2 * y + 1));
      worst = std::max(worst, std::abs(m - *lo.at(x, y)));
    }
  EXPECT_LT(worst, 1e-5);
  // And the blur really did something.
  EXPECT_GT(std::abs(*lo.at(8, 8) - 0.5f), 0.1f);
  // Half a pixel right of a cell edge: 5.5 of the 10 px box on the bright side.
  EXPECT_NEAR(*lo.at(16, 8), 0.55f, 1e-5);
}

TEST(SpatialBlur, HugeIntensityAveragesTheWholeImage) {
  Image in = make_gray(64, 64, [](int x, int y) { return noise(x, y); });
  const double mean = total(in) / in.pixel_count();
  SpatialRun r{"blur", {{"intensity", 512.f}}, {{"input1", in}}};  // box width 2r = 4 image widths
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  for (size_t i = 0; i < out.pixel_count(); ++i) ASSERT_NEAR(out.data()[i], mean, 1e-5);
}

TEST(SpatialBlur, SmallIntensityPassesThrough) {
  Image in = make_gray(64, 64, [](int x, int y) { return noise(x, y); });
  SpatialRun r{"blur", {{"intensity", 2.f}}, {{"input1", in}}};  // r = 0.5 px: one tap
  EXPECT_EQ(max_diff(r.run(), in), 0.f);
}

TEST(SpatialBlur, NegativeIntensityIsRejected) {
  SpatialRun r{"blur", {{"intensity", -1.f}}, {{"input1", impulse(16, 16, 1, 1)}}};
  r.run(false);
  EXPECT_FALSE(r.result.ok());
  EXPECT_EQ(r.error().field, "params.intensity") << to_string(r.result.diagnostics);
}

TEST(SpatialBlur, TilingSeamShiftCommutes) {
  Image in = make_gray(64, 32, [](int x, int y) { return noise(x, y); });
  SpatialRun a{"blur", {{"intensity", 23.f}}, {{"input1", in}}};
  SpatialRun b{"blur", {{"intensity", 23.f}}, {{"input1", shifted(in, 7, 5)}}};
  Image oa = a.run(), ob = b.run();
  EXPECT_LT(max_diff(ob, shifted(oa, 7, 5)), 1e-5);
}

TEST(SpatialBlur, UnconnectedInputIsBlack) {
  SpatialRun r{"blur", {{"intensity", 5.f}}, {}};
  r.size_log2 = 4;
  Image out = r.run();
  ASSERT_EQ(out.width(), 16);
  for (size_t i = 0; i < out.size(); ++i) ASSERT_EQ(out.data()[i], 0.f);
}

// ---------------------------------------------------------------------------------------------
// Directional blur

TEST(SpatialDirBlur, AngleZeroSpreadsOnlyAlongX) {
  SpatialRun r{"dirmotionblur",
               {{"intensity", 9.f}, {"mblurangle", 0.f}},
               {{"input1", impulse(64, 64, 30, 20)}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  EXPECT_NEAR(total(out), 1.0, 1e-5);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      double want = y == 20 ? box_weight(2.25, x - 30) : 0.0;
      ASSERT_NEAR(*out.at(x, y), want, 1e-6) << x << "," << y;
    }
}

TEST(SpatialDirBlur, QuarterTurnSpreadsOnlyAlongY) {
  for (float a : {0.25f, 0.75f, -0.25f}) {
    SpatialRun r{"dirmotionblur",
                 {{"intensity", 9.f}, {"mblurangle", a}},
                 {{"input1", impulse(64, 64, 30, 20)}}};
    Image out = r.run();
    ASSERT_FALSE(out.empty());
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        double want = x == 30 ? box_weight(2.25, y - 20) : 0.0;
        ASSERT_NEAR(*out.at(x, y), want, 1e-6) << "angle " << a << " at " << x << "," << y;
      }
  }
}

TEST(SpatialDirBlur, HalfTurnEqualsNoTurn) {
  Image in = make_gray(64, 64, [](int x, int y) { return noise(x, y); });
  SpatialRun a{"dirmotionblur", {{"intensity", 13.f}, {"mblurangle", 0.1f}}, {{"input1", in}}};
  SpatialRun b{"dirmotionblur", {{"intensity", 13.f}, {"mblurangle", 0.6f}}, {{"input1", in}}};
  EXPECT_LT(max_diff(a.run(), b.run()), 1e-6);
}

TEST(SpatialDirBlur, DiagonalIsAnExactLineOfPixels) {
  // At 1/8 turn the line runs through pixel centres: a 1-D box of half-length r / sqrt(2) in x.
  SpatialRun r{"dirmotionblur",
               {{"intensity", 16.f}, {"mblurangle", 0.125f}},
               {{"input1", impulse(64, 64, 30, 20)}}};
  Image out = r.run();  // r = 4 px along the line
  ASSERT_FALSE(out.empty());
  const double rx = 4.0 / std::sqrt(2.0);
  EXPECT_NEAR(total(out), 1.0, 1e-5);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      double want = (x - 30 == y - 20) ? box_weight(rx, x - 30) : 0.0;
      ASSERT_NEAR(*out.at(x, y), want, 1e-6) << x << "," << y;
    }
}

TEST(SpatialDirBlur, ObliqueKernelFollowsTheAngle) {
  for (float a : {0.07f, 0.19f, 0.31f, 0.43f}) {
    SpatialRun r{"dirmotionblur",
                 {{"intensity", 40.f}, {"mblurangle", a}},
                 {{"input1", impulse(64, 64, 32, 32)}}};
    Image out = r.run();  // r = 10 px
    ASSERT_FALSE(out.empty());
    double s = 0, mx = 0, my = 0, sxx = 0, syy = 0, sxy = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        double v = *out.at(x, y), dx = x - 32, dy = y - 32;
        s += v;
        mx += v * dx;
        my += v * dy;
        sxx += v * dx * dx;
        syy += v * dy * dy;
        sxy += v * dx * dy;
      }
    EXPECT_NEAR(s, 1.0, 1e-5) << a;
    EXPECT_NEAR(mx, 0.0, 1e-3) << a;
    EXPECT_NEAR(my, 0.0, 1e-3) << a;
    // Principal axis of the kernel vs the requested direction (y down, clockwise turns).
    double axis = 0.5 * std::atan2(2 * sxy, sxx - syy);
    double want = std::remainder(2 * M_PI * a, M_PI);
    EXPECT_NEAR(std::remainder(axis - want, M_PI), 0.0, 0.02) << a;
    // Length: a box of half-length r has variance r^2 / 3 along the line; across it the
    // interpolation adds at most half a pixel squared.
    double along = (sxx + syy) / 2 + std::sqrt((sxx - syy) * (sxx - syy) / 4 + sxy * sxy);
    double across = (sxx + syy) - along;
    EXPECT_NEAR(along, 100.0 / 3.0, 1.0) << a;
    EXPECT_LT(across, 0.5) << a;
  }
}

TEST(SpatialDirBlur, TilingSeamShiftCommutes) {
  Image in = make_color(64, 64, [](int x, int y, int k) { return noise(x, y, k); });
  for (float a : {0.0f, 0.25f, 0.125f}) {
    SpatialRun ra{"dirmotionblur", {{"intensity", 30.f}, {"mblurangle", a}}, {{"input1", in}}};
    SpatialRun rb{"dirmotionblur",
                  {{"intensity", 30.f}, {"mblurangle", a}},
                  {{"input1", shifted(in, 9, 13)}}};
    EXPECT_LT(max_diff(rb.run(), shifted(ra.run(), 9, 13)), 1e-5) << a;
  }
  // Oblique: rows shift exactly; along x the shear fractions repeat every W / gcd(s, W)
  // columns (here s = round(64 tan(0.07 turn)) = 30, so every 32).
  SpatialRun ra{"dirmotionblur", {{"intensity", 30.f}, {"mblurangle", 0.07f}}, {{"input1", in}}};
  SpatialRun rb{"dirmotionblur",
                {{"intensity", 30.f}, {"mblurangle", 0.07f}},
                {{"input1", shifted(in, 32, 11)}}};
  EXPECT_LT(max_diff(rb.run(), shifted(ra.run(), 32, 11)), 1e-5);
}

TEST(SpatialDirBlur, ConstantStaysConstantAtAnyAngle) {
  Image in = make_gray(32, 64, [](int, int) { return 0.375f; });
  for (float a : {0.0f, 0.05f, 0.3f, 0.125f}) {
    SpatialRun r{"dirmotionblur", {{"intensity", 50.f}, {"mblurangle", a}}, {{"input1", in}}};
    EXPECT_LT(max_diff(r.run(), in), 1e-5) << a;
  }
}

// ---------------------------------------------------------------------------------------------
// Motion blur (obsolete)

TEST(SpatialMotionBlur, FlatGradientLeavesTheImage) {
  Image in = make_gray(32, 32, [](int x, int y) { return noise(x, y); });
  Image flat = make_gray(32, 32, [](int, int) { return 0.5f; });
  SpatialRun r{"motionblur", {{"intensity", 5.f}}, {{"input1", in}, {"inputgradient", flat}}};
  EXPECT_LT(max_diff(r.run(), in), 1e-6);
  SpatialRun u{"motionblur", {{"intensity", 5.f}}, {{"input1", in}}};
  EXPECT_EQ(max_diff(u.run(), in), 0.f);
}

TEST(SpatialMotionBlur, RampGivesSixTapsOfOnePixel) {
  // Slope 0.5 / 64 per pixel, intensity 24: v = 0.5 / 64 * 24 * 64 / 768 UV = 1 px along x.
  Image ramp = make_gray(64, 64, [](int x, int) { return 0.5f * x / 64.f; });
  SpatialRun r{"motionblur",
               {{"intensity", 24.f}},
               {{"input1", impulse(64, 64, 32, 10)}, {"inputgradient", ramp}}};
  Image out = r.run();
  ASSERT_FALSE(out.empty());
  const double want[] = {0.5 / 6, 1.0 / 6, 1.0 / 6, 1.0 / 6, 1.0 / 6, 1.0 / 6, 0.5 / 6};
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(*out.at(32 - 3 + k, 10), want[k], 1e-6) << k;
  EXPECT_NEAR(*out.at(32, 11), 0.0, 1e-7);
  EXPECT_NEAR(*out.at(25, 10), 0.0, 1e-7);
  // A quarter turn of shiftangle turns the motion vertical.
  SpatialRun q{"motionblur",
               {{"intensity", 24.f}, {"shiftangle", 0.25f}},
               {{"input1", impulse(64, 64, 32, 10)}, {"inputgradient", ramp}}};
  Image oq = q.run();
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(*oq.at(32, 10 - 3 + k), want[k], 1e-6) << k;
}

TEST(SpatialMotionBlur, TilingSeamShiftCommutes) {
  Image in = make_gray(32, 32, [](int x, int y) { return noise(x, y); });
  Image grad = make_gray(32, 32, [](int x, int y) { return noise(x, y, 5); });
  SpatialRun a{"motionblur", {{"intensity", 3.f}}, {{"input1", in}, {"inputgradient", grad}}};
  SpatialRun b{"motionblur",
               {{"intensity", 3.f}},
               {{"input1", shifted(in, 5, 3)}, {"inputgradient", shifted(grad, 5, 3)}}};
  EXPECT_LT(max_diff(b.run(), shifted(a.run(), 5, 3)), 1e-5);
}

}  // namespace
}  // namespace mm
