// Library patterns and gradients against their analytic definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "nodes/lib_test_util.h"
#include "support/values.h"

namespace mm::test::libgen {
namespace {

float fract(float v) {
  return v - std::floor(v);
}

TEST(LibGradient, Linear1IsARepeatedRamp) {
  const int n = 128;
  struct Case {
    int tiling, rotation;
  };
  for (Case cs : {Case{1, 0}, Case{1, 1}, Case{2, 2}, Case{3, 3}}) {
    Image img = gen("gradient_linear_1", {{"Tiling", I(cs.tiling)}, {"rotation", I(cs.rotation)}});
    for (int y = 0; y < n; y += 7)
      for (int x = 0; x < n; x += 5) {
        const float u = (x + 0.5f) / n, v = (y + 0.5f) / n;
        const float t = cs.rotation == 0   ? 1.f - v
                        : cs.rotation == 1 ? u
                        : cs.rotation == 2 ? v
                                           : 1.f - u;
        EXPECT_NEAR(*img.at(x, y), fract(cs.tiling * t), 1e-5f)
            << "tiling " << cs.tiling << " rotation " << cs.rotation << " at " << x << "," << y;
      }
  }
  // Rotation 0: white at the top, black at the bottom.
  Image img = gen("gradient_linear_1");
  EXPECT_GT(*img.at(10, 0), 0.99f);
  EXPECT_LT(*img.at(10, n - 1), 0.01f);
}

TEST(LibGradient, Linear1TilesAsASawtooth) {
  // Two repetitions: the image equals itself shifted by half, so the jump across the border is
  // the same as the jump between the two repetitions inside.
  Image img = gen("gradient_linear_1", {{"Tiling", I(2)}});
  for (int y = 0; y < 64; ++y) EXPECT_FLOAT_EQ(*img.at(3, y), *img.at(3, y + 64));
}

TEST(LibGradient, Linear2IsAParabolaPerRepetition) {
  const int n = 128;
  for (int tiling : {1, 2, 5})
    for (int rotation : {0, 1}) {
      Image img = gen("gradient_linear_2", {{"Tiling", I(tiling)}, {"rotation", I(rotation)}});
      for (int y = 0; y < n; y += 3)
        for (int x = 0; x < n; x += 11) {
          const float p = ((rotation == 0 ? y : x) + 0.5f) / n;
          const float s = 2.f * fract(tiling * p) - 1.f;
          EXPECT_NEAR(*img.at(x, y), 1.f - s * s, 1e-5f);
        }
    }
  Image img = gen("gradient_linear_2");
  EXPECT_GT(*img.at(0, 63), 0.99f);  // white in the middle
  EXPECT_LT(*img.at(0, 0), 0.05f);   // black at the edges
  EXPECT_LT(*img.at(0, 127), 0.05f);
}

TEST(LibChecker, SquaresOfTwoTilingPerSide) {
  for (int tiling : {1, 2, 4}) {
    Image img = gen("checker", {{"Tiling", I(tiling)}});
    const int cell = 128 / (2 * tiling);
    for (int y = 0; y < 128; y += 3)
      for (int x = 0; x < 128; x += 5)
        EXPECT_FLOAT_EQ(*img.at(x, y), static_cast<float>((x / cell + y / cell) % 2))
            << "tiling " << tiling << " at " << x << "," << y;
  }
}

TEST(LibChecker, NonAlignedEdgesAreAntialiased) {
  // Tiling 3 at 128 px: squares of 21.33 px; edge pixels take the covered fraction.
  Image img = gen("checker", {{"Tiling", I(3)}});
  EXPECT_NEAR(mean(img), 0.5, 0.01);
  bool partial = false;
  for (size_t i = 0; i < img.size(); ++i) partial |= img.data()[i] > 0.05f && img.data()[i] < 0.95f;
  EXPECT_TRUE(partial);
}

TEST(LibShape, DiscCoversPiOverFourOfItsTile) {
  const double pi = std::numbers::pi;
  Image disc = gen("shape", {{"Pattern", I(2)}});
  EXPECT_NEAR(mean(disc), pi / 4, 0.005);
  EXPECT_FLOAT_EQ(*disc.at(64, 64), 1.f);
  EXPECT_FLOAT_EQ(*disc.at(0, 0), 0.f);
  Image small = gen("shape", {{"Pattern", I(2)}, {"Size", F(0.5f)}});
  EXPECT_NEAR(mean(small), pi / 16, 0.005);
  // Four tiles of discs cover the same fraction, and each tile repeats.
  Image four = gen("shape", {{"Pattern", I(2)}, {"Tiling", I(2)}});
  EXPECT_NEAR(mean(four), pi / 4, 0.01);
  for (int y = 0; y < 128; y += 9)
    for (int x = 0; x < 64; x += 7) EXPECT_FLOAT_EQ(*four.at(x, y), *four.at(x + 64, y));
  // Even tiling puts a shape at the image centre.
  EXPECT_FLOAT_EQ(*four.at(64, 64), 1.f);
}

TEST(LibShape, SquareSizeAndRatio) {
  EXPECT_NEAR(mean(gen("shape")), 1.0, 1e-6);  // square of size 1 fills its tile
  EXPECT_NEAR(mean(gen("shape", {{"Size_xy", Value{Float2{0.5f, 1.f}}}})), 0.5, 0.01);
  EXPECT_NEAR(mean(gen("shape", {{"Size", F(0.5f)}})), 0.25, 0.01);
}

TEST(LibShape, RotationSwitchIsAnEighthTurn) {
  Image a = gen("shape", {{"Size", F(0.5f)}, {"Rotation", B(true)}});
  Image b = gen("shape", {{"Size", F(0.5f)}, {"Angle", F(0.125f)}});
  EXPECT_LT(max_abs_diff_f(a, b), 1e-4f);
  // A rotated square keeps its area.
  EXPECT_NEAR(mean(a), 0.25, 0.01);
  // A quarter turn maps the square onto itself.
  Image c = gen("shape", {{"Size", F(0.5f)}, {"Angle", F(0.25f)}});
  Image d = gen("shape", {{"Size", F(0.5f)}});
  EXPECT_LT(max_abs_diff_f(c, d), 1e-3f);
}

TEST(LibShape, SmoothProfilesPeakAtTheCentre) {
  // paraboloid, bell, gaussian, thorn, pyramid, cone, hemisphere: 1 at the centre, 0 at corners.
  for (int p : {3, 4, 5, 6, 7, 15, 16}) {
    Image img = gen("shape", {{"Pattern", I(p)}}, 8);
    // The centre pixel sits 0.004 from the peak; thorn, (1 - r)^4, falls fastest.
    EXPECT_NEAR(*img.at(128, 128), 1.f, 0.03f) << "pattern " << p;
    EXPECT_NEAR(*img.at(0, 0), 0.f, 0.02f) << "pattern " << p;
  }
  // Paraboloid 1 - r² at pattern position (0.504, 0.004).
  Image para = gen("shape", {{"Pattern", I(3)}}, 8);
  const float px = 2.f * (192.5f / 256.f) - 1.f, py = 2.f * (128.5f / 256.f) - 1.f;
  EXPECT_NEAR(*para.at(192, 128), 1.f - px * px - py * py, 1e-4f);
}

TEST(LibShape, SmoothPatternTilesSeamlessly) {
  // Tiling 3 puts tile borders between pixels; a bell of size 1 reaches zero at its tile edge.
  Image img = gen("shape", {{"Pattern", I(4)}, {"Tiling", I(3)}});
  EXPECT_LE(border_gradient(img), 2.0 * interior_gradient(img) + 1e-4);
}

TEST(LibStripes, WidthIsTheWhiteFraction) {
  for (float w : {0.25f, 0.5f, 0.75f}) {
    Image img = gen("stripes", {{"Stripes", I(4)}, {"Shift", I(0)}, {"Width", F(w)}});
    EXPECT_NEAR(mean(img), w, 0.01) << "width " << w;
    // Shift 0: vertical stripes, every column constant.
    for (int x = 0; x < 128; x += 3) EXPECT_FLOAT_EQ(*img.at(x, 0), *img.at(x, 77));
  }
}

TEST(LibStripes, CountAndAlignment) {
  Image img = gen("stripes", {{"Stripes", I(4)}, {"Shift", I(0)}});
  int rises = 0;
  for (int x = 0; x < 128; ++x) rises += *img.at(x, 0) < 0.5f && *img.at((x + 1) % 128, 0) >= 0.5f;
  EXPECT_EQ(rises, 4);
  // Edges: the stripe starts at the period start; center: it is centred in the period.
  EXPECT_GT(*img.at(1, 0), 0.5f);
  Image centred = gen("stripes", {{"Stripes", I(4)}, {"Shift", I(0)}, {"Align", I(1)}});
  EXPECT_LT(*centred.at(1, 0), 0.5f);
  EXPECT_GT(*centred.at(16, 0), 0.5f);
}

TEST(LibStripes, ShiftSlantsAndStillTiles) {
  // Shift = Stripes: 45-degree diagonals; moving one pixel right and one up gives the same value.
  Image img = gen("stripes", {{"Stripes", I(4)}, {"Shift", I(4)}});
  for (int y = 1; y < 128; y += 5)
    for (int x = 0; x < 127; x += 7) EXPECT_NEAR(*img.at(x + 1, y - 1), *img.at(x, y), 1e-5f);
  // A soft triangle wave with counts that do not divide the image still tiles.
  Image tri =
      gen("stripes", {{"Stripes", I(3)}, {"Shift", I(2)}, {"Width", F(1.f)}, {"Softness", F(1.f)}});
  EXPECT_NEAR(mean(tri), 0.5, 0.02);
  EXPECT_LE(border_gradient(tri), 2.0 * interior_gradient(tri) + 1e-4);
}

TEST(LibStripes, FilteringAntialiasesEdges) {
  auto partial = [](const Image& img) {
    size_t n = 0;
    for (size_t i = 0; i < img.size(); ++i) n += img.data()[i] > 0.02f && img.data()[i] < 0.98f;
    return n;
  };
  Image smooth = gen("stripes", {{"Stripes", I(3)}, {"Shift", I(0)}});
  Image hard = gen("stripes", {{"Stripes", I(3)}, {"Shift", I(0)}, {"Filtering", B(false)}});
  EXPECT_GT(partial(smooth), 0u);
  EXPECT_EQ(partial(hard), 0u);
}

}  // namespace
}  // namespace mm::test::libgen
