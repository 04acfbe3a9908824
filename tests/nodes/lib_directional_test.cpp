// Anisotropic, directional and moisture noises, brick generator and polygon: orientation,
// hand-computed values and areas.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "nodes/lib_test_util.h"
#include "support/values.h"

namespace mm::test::libgen {
namespace {

// Mean absolute difference between horizontal (dx) and vertical (dy) neighbours.
void axis_gradients(const Image& img, double& gx, double& gy) {
  gx = gy = 0;
  const int w = img.width(), h = img.height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      gx += std::abs(*img.at((x + 1) % w, y) - *img.at(x, y));
      gy += std::abs(*img.at(x, (y + 1) % h) - *img.at(x, y));
    }
  gx /= w * h;
  gy /= w * h;
}

TEST(LibAnisotropic, StripsRunAlongXAndRotateSwapsAxes) {
  Image img = gen("anisotropic_noise");
  double gx, gy;
  axis_gradients(img, gx, gy);
  EXPECT_GT(gy, 3 * gx) << gx << " " << gy;
  Image rot = gen("anisotropic_noise", {{"rotate", B(true)}});
  for (int y = 0; y < 128; y += 5)
    for (int x = 0; x < 128; x += 3) EXPECT_FLOAT_EQ(*rot.at(x, y), *img.at(y, x));
}

TEST(LibAnisotropic, SmoothnessZeroGivesFlatSegments) {
  // X_Amount 4 at 128 px: every strip is 4 constant segments of 32 px.
  Image img = gen("anisotropic_noise", {{"X_Amount", I(4)}, {"Smoothness", F(0.f)}});
  for (int y = 0; y < 128; y += 9) {
    int changes = 0;
    for (int x = 0; x < 128; ++x) changes += *img.at(x, y) != *img.at((x + 1) % 128, y);
    EXPECT_LE(changes, 4) << "row " << y;
  }
  // Full smoothness: neighbouring pixels differ by at most one value step over 32 px.
  Image smooth = gen("anisotropic_noise", {{"X_Amount", I(4)}, {"Smoothness", F(1.f)}});
  for (int y = 0; y < 128; y += 9)
    for (int x = 0; x < 128; ++x)
      EXPECT_LE(std::abs(*smooth.at(x, y) - *smooth.at((x + 1) % 128, y)), 1.f / 32 + 1e-5f);
}

TEST(LibAnisotropic, YAmountCountsStrips) {
  // 16 strips: rows come in groups of 8 identical rows.
  Image img = gen("anisotropic_noise", {{"Y_Amount", I(16)}});
  for (int y = 0; y < 128; ++y)
    EXPECT_FLOAT_EQ(*img.at(17, y), *img.at(17, (y / 8) * 8)) << "row " << y;
  EXPECT_NE(*img.at(17, 0), *img.at(17, 8));
}

TEST(LibDirectional, StreaksFollowTheAngle) {
  double gx, gy;
  axis_gradients(gen("directional_noise", {{"angle", F(0.f)}}), gx, gy);
  EXPECT_GT(gy, 1.5 * gx) << "angle 0 should streak horizontally: " << gx << " " << gy;
  axis_gradients(gen("directional_noise", {{"angle", F(0.25f)}}), gx, gy);
  EXPECT_GT(gx, 1.5 * gy) << "angle 0.25 should streak vertically: " << gx << " " << gy;
}

TEST(LibMoisture, OpacityZeroIsFlatGray) {
  Image img = gen("moisture_noise", {{"global_opacity", F(0.f)}});
  EXPECT_NEAR(mean(img), 0.5, 1e-6);
  EXPECT_LT(variance(img), 1e-12);
  // Opacity scales the deviation from gray.
  const double half = variance(gen("moisture_noise", {{"global_opacity", F(0.5f)}}));
  const double full = variance(gen("moisture_noise"));
  EXPECT_GT(full, 2.5 * half);
}

TEST(LibBrick, RunningBondLayout) {
  // 4 × 8 bricks of 32 × 16 px; row 1 shifted by half a brick.
  Image img = gen("brick_generator");
  EXPECT_GT(*img.at(16, 8), 0.9f);   // brick centre, row 0
  EXPECT_LT(*img.at(0, 8), 0.1f);    // joint in row 0
  EXPECT_GT(*img.at(0, 24), 0.9f);   // the joint position is a brick centre in row 1
  EXPECT_LT(*img.at(16, 24), 0.1f);  // and vice versa
  EXPECT_LT(*img.at(16, 0), 0.1f);   // row joint
}

TEST(LibBrick, GapAndHeightVariation) {
  const Value flat{Float4{0.f, 0.f, 0.f, 0.f}};
  // Flat bricks fill everything; a gap of 0.5 halves each axis: a quarter of the area.
  EXPECT_NEAR(mean(gen("brick_generator", {{"Bevel", flat}})), 1.0, 1e-6);
  EXPECT_NEAR(mean(gen("brick_generator", {{"Bevel", flat}, {"Gap", Value{Float2{0.5f, 0.5f}}}})),
              0.25, 0.01);
  // Height variation 1 draws every brick's height in [min, max].
  Image var = gen("brick_generator", {{"Bevel", flat},
                                      {"Bricks", Value{Int2{8, 8}}},
                                      {"offset", Value{Float2{0.f, 0.f}}},
                                      {"Height", Value{Float4{0.f, 1.f, 0.f, 1.f}}}});
  EXPECT_GT(tile_mean_variance(var, 8, 8), 0.04);
  EXPECT_NEAR(mean(var), 0.5, 0.15);
  // Balance toward max raises the mean height.
  Image hi = gen("brick_generator", {{"Bevel", flat},
                                     {"Bricks", Value{Int2{8, 8}}},
                                     {"offset", Value{Float2{0.f, 0.f}}},
                                     {"Height", Value{Float4{0.f, 1.f, 0.9f, 1.f}}}});
  EXPECT_GT(mean(hi), mean(var) + 0.1);
  // Seeded: another seed draws other heights.
  Image other = gen("brick_generator", {{"Bevel", flat},
                                        {"Bricks", Value{Int2{8, 8}}},
                                        {"offset", Value{Float2{0.f, 0.f}}},
                                        {"Height", Value{Float4{0.f, 1.f, 0.f, 1.f}}},
                                        {"randomseed", I(5)}});
  EXPECT_GT(mean_abs_diff(var, other), 0.05);
}

TEST(LibPolygon, AreaOfTheRegularPolygon) {
  const double pi = std::numbers::pi;
  for (int n : {3, 4, 6, 9}) {
    const double r = 0.5, area = 0.5 * n * r * r * std::sin(2 * pi / n);
    EXPECT_NEAR(mean(gen("polygon_1", {{"Sides", I(n)}}, 8)), area, 0.004) << n << " sides";
  }
  // Scale is the circumradius: half the scale, a quarter of the area.
  const double hex = 0.5 * 6 * 0.25 * std::sin(pi / 3);
  EXPECT_NEAR(mean(gen("polygon_1", {{"Scale", F(0.5f)}}, 8)), hex / 4, 0.003);
  // Slices of half width keep half their area (thinner slices do not overlap).
  EXPECT_NEAR(mean(gen("polygon_1", {{"TriangleSize", Value{Float2{0.5f, 1.f}}}}, 8)), hex * 0.5,
              0.004);
  // Slices of half height but full width are wider than their sector and overlap: the union
  // covers less than half the hexagon's area, more than the hexagon of half the apothem.
  const double half_h = mean(gen("polygon_1", {{"TriangleSize", Value{Float2{1.f, 0.5f}}}}, 8));
  EXPECT_LT(half_h, hex * 0.5);
  EXPECT_GT(half_h, hex * 0.25);
  // Exploding moves the slices apart without changing their area; the centre opens up.
  Image ex = gen("polygon_1", {{"Explode", F(0.15f)}, {"Scale", F(0.7f)}}, 8);
  EXPECT_NEAR(mean(ex), hex * 0.49, 0.004);
  EXPECT_FLOAT_EQ(*ex.at(128, 128), 0.f);
  EXPECT_FLOAT_EQ(*gen("polygon_1", {}, 8).at(128, 128), 1.f);
}

}  // namespace
}  // namespace mm::test::libgen
