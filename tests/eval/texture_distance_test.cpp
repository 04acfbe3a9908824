// The texture distance of inverse generation: the calibration properties of docs/inverse.md as
// assertions on generated textures (two seeds of one process nearer than two processes; a flat
// patch of the right mean colour far from a structured texture; a shifted or quarter-turned
// tiling near), analytic cases of its parts, and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/texture_distance.h"
#include "support/one_node.h"

namespace mm {
namespace {

// A library generator at 256 px, seeded, as an sRGB-encoded colour image (a gray output is
// spread to RGB; `tint` colours it, as a material's base colour would be).
Image generated(const std::string& type, uint32_t seed, std::array<float, 3> tint = {1, 1, 1},
                std::map<std::string, Value> params = {}) {
  test::OneNodeGraph g;
  g.type = type;
  g.seed = seed;
  g.size_log2 = 8;
  g.params = std::move(params);
  g.params["randomseed"] = int32_t(seed);
  Image out = g.output(g.evaluate(), true);
  Image rgb(out.width(), out.height(), 4);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      const float* s = out.at(x, y);
      float* d = rgb.at(x, y);
      for (int k = 0; k < 3; ++k)
        d[k] = std::clamp((out.channels() == 1 ? s[0] : s[k]) * tint[k], 0.f, 1.f);
      d[3] = 1.f;
    }
  return rgb;
}

Image flat_like(const Image& img) {
  double m[3] = {0, 0, 0};
  for (size_t i = 0; i < img.pixel_count(); ++i)
    for (int k = 0; k < 3; ++k) m[k] += img.data()[4 * i + k];
  Image out(img.width(), img.height(), 4, 1.f);
  for (size_t i = 0; i < out.pixel_count(); ++i)
    for (int k = 0; k < 3; ++k)
      out.data()[4 * i + k] = static_cast<float>(m[k] / static_cast<double>(img.pixel_count()));
  return out;
}

double dist(const Image& a, const Image& b, int size = 128) {
  return texture_distance(a, b, size).total;
}

TEST(TextureDistance, IdenticalImagesAreAtZero) {
  const Image a = generated("perlin_noise", 1);
  const TextureDistance d = texture_distance(a, a, 128);
  EXPECT_NEAR(d.total, 0.0, 1e-9);
  EXPECT_NEAR(d.color, 0.0, 1e-9);
  // Deterministic: the same features twice.
  const TextureFeatures f1 = texture_features(a, 64), f2 = texture_features(a, 64);
  EXPECT_EQ(f1.gram, f2.gram);
  EXPECT_EQ(f1.spectrum, f2.spectrum);
  EXPECT_EQ(f1.color, f2.color);
  EXPECT_GE(f1.scales, 4);  // at least 4 pyramid scales at 64 px
}

TEST(TextureDistance, SameProcessIsNearerThanAnotherProcess) {
  // Two seeds of each process against the other processes, all with the same mean tint so the
  // colour term cannot tell them apart on its own.
  const std::vector<std::string> processes = {"perlin_noise", "cells_1",  "brick_generator",
                                              "stripes",      "fibers_1", "bnw_spots_1"};
  std::vector<Image> a, b;
  for (const auto& p : processes) {
    a.push_back(generated(p, 1, {0.8f, 0.6f, 0.4f}));
    b.push_back(generated(p, 7, {0.8f, 0.6f, 0.4f}));
  }
  for (size_t i = 0; i < processes.size(); ++i) {
    const double same = dist(a[i], b[i]);
    for (size_t j = 0; j < processes.size(); ++j) {
      if (j == i) continue;
      EXPECT_LT(same, dist(a[i], b[j])) << processes[i] << " vs " << processes[j];
    }
  }
}

TEST(TextureDistance, FlatPatchOfTheRightColourIsFarFromStructure) {
  const Image bricks = generated("brick_generator", 3, {0.7f, 0.35f, 0.25f});
  const Image flat = flat_like(bricks);
  const TextureDistance d = texture_distance(bricks, flat, 128);
  EXPECT_LT(d.color, 0.1);  // the colour is right ...
  // ... and still it is farther than another brick wall, or a noise of that colour.
  EXPECT_GT(d.total, 3 * dist(bricks, generated("brick_generator", 9, {0.7f, 0.35f, 0.25f})));
  EXPECT_GT(d.detail, 1.0);
}

Image shift(const Image& img, int dx, int dy) {
  Image out(img.width(), img.height(), 4);
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const float* s = img.at(x, y);
      std::copy(s, s + 4, out.at((x + dx) % img.width(), (y + dy) % img.height()));
    }
  return out;
}

TEST(TextureDistance, ShiftedAndQuarterTurnedTilingsStayNear) {
  const Image bricks = generated("brick_generator", 3, {0.7f, 0.35f, 0.25f});
  Image turned(bricks.height(), bricks.width(), 4);
  for (int y = 0; y < bricks.height(); ++y)
    for (int x = 0; x < bricks.width(); ++x) {
      const float* s = bricks.at(x, y);
      std::copy(s, s + 4, turned.at(bricks.height() - 1 - y, x));
    }
  const double other = dist(bricks, generated("cells_1", 3, {0.7f, 0.35f, 0.25f}));
  // A shift by whole pixels of the analysis size (256 -> 128: even shifts) leaves the periodic
  // statistics as they are; a sub-pixel one resamples the fine scale, and stays near.
  EXPECT_LT(dist(bricks, shift(bricks, 78, 30)), 1e-6);
  EXPECT_LT(dist(bricks, shift(bricks, 77, 31)), other / 3);
  const TextureDistance t = texture_distance(bricks, turned, 128);
  EXPECT_LT(t.total, 1e-6);
  EXPECT_TRUE(t.quarter_turn);
}

TEST(TextureDistance, ColourTermIsTheCielabDistanceOfUniformImages) {
  // Two uniform colours: every projection of the distribution is one value, so the sliced
  // distance is the mean |projection| of the CIELAB difference over the fixed directions:
  // between 0 and |Delta E|, here for a pure lightness change along L.
  Image a(64, 64, 4, 1.f), b(64, 64, 4, 1.f);
  for (size_t i = 0; i < a.pixel_count(); ++i)
    for (int k = 0; k < 3; ++k) {
      a.data()[4 * i + k] = 0.2f;
      b.data()[4 * i + k] = 0.6f;
    }
  const TextureDistance d = texture_distance(a, b, 64);
  // sRGB 0.2 and 0.6 gray are L* 21.2 and 65.1 (a* = b* = 0): Delta E 43.9, i.e. 0.439/100 ...
  EXPECT_GT(d.color, 0.439 * 0.2);
  EXPECT_LT(d.color, 0.439);
  // ... and nothing else differs: no structure in either.
  EXPECT_NEAR(d.structure, 0.0, 1e-6);
  EXPECT_NEAR(d.detail, 0.0, 1e-9);
}

TEST(TextureDistance, BadSizesAreUserErrors) {
  const Image a(32, 32, 4, 0.5f);
  EXPECT_THROW(texture_features(a, 100), UserError);
  EXPECT_THROW(texture_features(a, 8), UserError);
  EXPECT_THROW(texture_features(Image(), 64), UserError);
}

}  // namespace
}  // namespace mm
