// Behaviour of the library noises: the direction of parameter changes and the statistics each
// noise promises (hand-derived expectations, not recorded values).
#include <gtest/gtest.h>

#include <cmath>

#include "nodes/lib_test_util.h"
#include "support/values.h"

namespace mm::test::libgen {
namespace {

TEST(LibNoise, HigherScaleGivesFinerNoise) {
  for (const char* type : {"perlin_noise", "clouds_1", "clouds_2", "bnw_spots_1", "gaussian_noise",
                           "cells_1", "crystal_1"}) {
    const double coarse = interior_gradient(gen(type, {{"scale", I(2)}}));
    const double fine = interior_gradient(gen(type, {{"scale", I(8)}}));
    EXPECT_GT(fine, 1.5 * coarse) << type << ": coarse " << coarse << " fine " << fine;
  }
}

TEST(LibNoise, PerlinScaleZeroIsFlatGray) {
  Image img = gen("perlin_noise", {{"scale", I(0)}});
  EXPECT_NEAR(mean(img), 0.5, 1e-6);
  EXPECT_LT(variance(img), 1e-12);
}

TEST(LibNoise, PerlinIsCentredOnHalfGray) {
  // A dipole sum has zero mean, so the noise is centred on 0.5 (averaged over seeds).
  double m = 0;
  for (int s = 0; s < 4; ++s) m += mean(gen("perlin_noise", {{"randomseed", I(s)}})) / 4;
  EXPECT_NEAR(m, 0.5, 0.03);
  EXPECT_GT(variance(gen("perlin_noise")), 0.005);
}

TEST(LibNoise, DisorderLoopsWithPeriodOne) {
  // Disorder turns every ingredient by that many turns: 1 turn is the identity.
  for (const char* type : {"perlin_noise", "clouds_2", "cells_1", "crystal_1", "gaussian_noise"}) {
    Image a = gen(type, {{"disorder", F(0.2f)}}), b = gen(type, {{"disorder", F(1.2f)}});
    EXPECT_LT(max_abs_diff_f(a, b), 1e-3f) << type;
    Image c = gen(type, {{"disorder", F(0.5f)}});
    EXPECT_GT(mean_abs_diff(a, c), 0.005) << type;
  }
}

TEST(LibNoise, FractalSumRoughnessShowsFinerOctaves) {
  const double smooth = interior_gradient(gen("fractal_sum_base", {{"roughness", F(0.2f)}}));
  const double rough = interior_gradient(gen("fractal_sum_base", {{"roughness", F(0.9f)}}));
  EXPECT_GT(rough, 1.5 * smooth) << smooth << " vs " << rough;
}

TEST(LibNoise, FractalSumLevelsSetTheFrequencyRange) {
  // Only low octaves: smooth; only high octaves: fine grain.
  const double low =
      interior_gradient(gen("fractal_sum_base", {{"min_level", I(1)}, {"max_level", I(3)}}));
  const double high =
      interior_gradient(gen("fractal_sum_base", {{"min_level", I(5)}, {"max_level", I(7)}}));
  EXPECT_GT(high, 3.0 * low) << low << " vs " << high;
}

TEST(LibNoise, FractalSumOpacityBurnsToWhite) {
  Image a = gen("fractal_sum_base", {{"global_opacity", F(1.f)}});
  Image b = gen("fractal_sum_base", {{"global_opacity", F(2.f)}});
  EXPECT_GT(mean(b), mean(a) + 0.1);
  size_t white = 0;
  for (size_t i = 0; i < b.size(); ++i) white += b.data()[i] >= 1.f;
  EXPECT_GT(white, b.size() / 10) << "opacity 2 should saturate part of the image";
  Image zero = gen("fractal_sum_base", {{"global_opacity", F(0.f)}});
  EXPECT_LT(mean(zero), 1e-6);
}

TEST(LibNoise, FractalSumContrastWidensTheHistogram) {
  // Octaves 3..8 hold many ingredients, so the image is centred on 0.5 and a narrower Levels
  // window spreads it (the lowest octaves alone would let one seed sit off-centre).
  auto p = [](float contrast) {
    return std::map<std::string, Value>{{"min_level", I(3)}, {"contrast", F(contrast)}};
  };
  EXPECT_GT(variance(gen("fractal_sum_base", p(0.6f))),
            1.5 * variance(gen("fractal_sum_base", p(0.f))));
}

TEST(LibNoise, BnwSpotsAreMostlyBlackOrWhite) {
  double extreme = 0, m = 0;
  for (int seed = 0; seed < 8; ++seed) {
    Image img = gen("bnw_spots_1", {{"randomseed", I(seed)}});
    size_t n = 0;
    for (size_t i = 0; i < img.size(); ++i) n += img.data()[i] < 0.1f || img.data()[i] > 0.9f;
    extreme += static_cast<double>(n) / img.size() / 8;
    m += mean(img) / 8;
  }
  EXPECT_GT(extreme, 0.5);
  // Signed ingredients: black and white equally likely over seeds.
  EXPECT_NEAR(m, 0.5, 0.12);
}

TEST(LibNoise, GaussianNoiseIsSymmetricAroundHalfGray) {
  double m = 0;
  for (int s = 0; s < 4; ++s) m += mean(gen("gaussian_noise", {{"randomseed", I(s)}})) / 4;
  EXPECT_NEAR(m, 0.5, 0.04);
}

TEST(LibNoise, WhiteNoiseIsUniformAndUncorrelated) {
  Image img = gen("white_noise", {}, 8);
  EXPECT_NEAR(mean(img), 0.5, 0.01);
  EXPECT_NEAR(variance(img), 1.0 / 12.0, 0.004);
  // Correlation of horizontal neighbours ~ 0 (it would be ~1 for a smooth noise).
  const double m = mean(img), v = variance(img);
  double cov = 0;
  size_t n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x + 1 < img.width(); ++x, ++n)
      cov += (*img.at(x, y) - m) * (*img.at(x + 1, y) - m);
  EXPECT_NEAR(cov / n / v, 0.0, 0.03);
  // Mean neighbour difference of independent uniforms is 1/3, also across the border.
  EXPECT_NEAR(interior_gradient(img), 1.0 / 3.0, 0.01);
  EXPECT_NEAR(border_gradient(img), 1.0 / 3.0, 0.03);
}

TEST(LibNoise, CellsHaveDarkWallsAndBrightInteriors) {
  // F2 - F1 is 0 on every wall: a good share of pixels is dark, and the cells are bright.
  Image img = gen("cells_1", {{"scale", I(4)}}, 8);
  size_t dark = 0, bright = 0;
  for (size_t i = 0; i < img.size(); ++i) {
    dark += img.data()[i] < 0.2f;
    bright += img.data()[i] > 0.6f;
  }
  EXPECT_GT(dark, img.size() / 50);
  EXPECT_GT(bright, img.size() / 5);
}

TEST(LibNoise, CrystalIsBrightAtItsPointsAndDarkOnBorders) {
  // 1 - F1/F2: 1 exactly at a feature point, 0 where two points are equally near.
  Image img = gen("crystal_1", {{"scale", I(4)}}, 8);
  float lo = 1.f, hi = 0.f;
  for (size_t i = 0; i < img.size(); ++i) {
    lo = std::min(lo, img.data()[i]);
    hi = std::max(hi, img.data()[i]);
  }
  EXPECT_LT(lo, 0.05f);
  EXPECT_GT(hi, 0.9f);
}

TEST(LibNoise, RandomDrawsDoNotRepeatInsideTheImage) {
  // The lattice wraps at the image border only: cells half an image apart draw different values,
  // so the image differs from itself shifted by half a period.
  for (const char* type : {"perlin_noise", "gaussian_noise", "cells_1", "crystal_1"}) {
    Image img = gen(type, {{"scale", I(2)}});
    const int w = img.width();
    double d = 0;
    for (int y = 0; y < w; ++y)
      for (int x = 0; x < w; ++x) d += std::abs(*img.at(x, y) - *img.at((x + w / 2) % w, y));
    EXPECT_GT(d / (w * w), 0.01) << type << " repeats inside the image";
  }
}

}  // namespace
}  // namespace mm::test::libgen
