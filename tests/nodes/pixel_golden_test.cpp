// One golden image per per-pixel / neighbourhood node on structured 64x64 inputs; references in
// tests/golden_data/pixel/ (regenerate with MM_UPDATE_GOLDENS=1 and review them).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "nodes/pixel_test_util.h"
#include "support/golden.h"

namespace mm::test {
namespace {

constexpr float kTau = 2.f * std::numbers::pi_v<float>;

// Smooth periodic height: bumps plus a diagonal wave (tiles at 64 px).
Image height64() {
  return gray_image(64, 64, [](int x, int y) {
    float u = (x + 0.5f) / 64.f, v = (y + 0.5f) / 64.f;
    return 0.5f + 0.3f * std::sin(kTau * 2 * u) * std::cos(kTau * 3 * v) +
           0.15f * std::sin(kTau * (u + 2 * v));
  });
}

// Colorful periodic image with an alpha ramp.
Image color64() {
  return color_image(64, 64, [](int x, int y, int k) {
    float u = (x + 0.5f) / 64.f, v = (y + 0.5f) / 64.f;
    if (k == 3) return 0.25f + 0.75f * u;
    return 0.5f + 0.45f * std::sin(kTau * (u + k / 3.f) + kTau * v * (k + 1) * 0.5f);
  });
}

Image run(const char* type, std::map<std::string, Image> in, std::map<std::string, Value> p,
          int format = 0) {
  NodeRun r;
  r.type = type;
  r.inputs = std::move(in);
  r.params = std::move(p);
  r.format = format;  // 8-bit: what a graph produces by default
  return r.run();
}

CurveKey key(float x, float y, Float2 l, Float2 r) {
  CurveKey k;
  k.position = {x, y};
  k.left = l;
  k.right = r;
  return k;
}

GradientKey gkey(float pos, Float4 c) {
  GradientKey k;
  k.position = pos;
  k.color = c;
  return k;
}

TEST(PixelGolden, Blend) {
  expect_golden("pixel/blend_overlay", run("blend",
                                           {{"source", color64()},
                                            {"destination", shift_wrap(color64(), 20, 9)},
                                            {"opacity", height64()}},
                                           {{"blendingmode", int32_t{9}},
                                            {"maskrectangle", Float4{0.1f, 0.9f, 0.2f, 1.f}}}));
}

TEST(PixelGolden, Levels) {
  expect_golden("pixel/levels", run("levels", {{"input1", color64()}},
                                    {{"levelinlow", Float4{0.2f, 0.1f, 0.f, 0.f}},
                                     {"levelinmid", Float4{0.3f, 0.5f, 0.7f, 0.5f}},
                                     {"levelouthigh", Float4{1.f, 0.9f, 0.8f, 1.f}}}));
}

TEST(PixelGolden, Curve) {
  Curve s{key(0, 0, {0, 0}, {0.4f, 0}), key(1, 1, {0.6f, 1}, {1, 1})};
  expect_golden("pixel/curve", run("curve", {{"input1", height64()}}, {{"curveluminance", s}}));
}

TEST(PixelGolden, Hsl) {
  expect_golden("pixel/hsl", run("hsl", {{"input1", color64()}},
                                 {{"hue", 0.6f}, {"saturation", 0.7f}, {"luminosity", 0.45f}}));
}

TEST(PixelGolden, GradientMap) {
  Gradient g{gkey(0, {0.05f, 0.05f, 0.2f, 1}), gkey(0.4f, {0.8f, 0.2f, 0.1f, 1}),
             gkey(0.7f, {1, 0.8f, 0.2f, 1}), gkey(1, {1, 1, 1, 1})};
  expect_golden("pixel/gradient", run("gradient", {{"input1", height64()}},
                                      {{"gradientrgba", g}, {"interpmode", int32_t{1}}}));
}

TEST(PixelGolden, GrayscaleConversion) {
  expect_golden("pixel/grayscaleconversion",
                run("grayscaleconversion", {{"input1", color64()}},
                    {{"channelsweights", Float4{0.3f, 0.59f, 0.11f, 0}},
                     {"alphamult", true},
                     {"mattelevel", 0.2f}}));
}

TEST(PixelGolden, Uniform) {
  NodeRun r;
  r.type = "uniform";
  r.size_log2 = 6;
  r.format = 0;
  r.params["outputcolor"] = Float4{0.9f, 0.4f, 0.1f, 1.f};
  expect_golden("pixel/uniform", r.run());
}

TEST(PixelGolden, Shuffle) {
  NodeRun r;
  r.type = "shuffle";
  r.format = 0;
  r.inputs = {{"input1", color64()}, {"input2", shift_wrap(color64(), 32, 0)}};
  r.params = {{"channelred", int32_t{6}},
              {"channelgreen", int32_t{0}},
              {"channelblue", int32_t{1}},
              {"channelalpha", int32_t{7}}};
  expect_golden("pixel/shuffle", r.run());
}

TEST(PixelGolden, Passthrough) {
  expect_golden("pixel/passthrough", run("passthrough", {{"input", color64()}}, {}));
}

TEST(PixelGolden, Sharpen) {
  expect_golden("pixel/sharpen", run("sharpen", {{"input1", color64()}}, {{"intensity", 2.f}}));
}

TEST(PixelGolden, Emboss) {
  expect_golden("pixel/emboss",
                run("emboss", {{"input1", color64()}, {"inputgradient", height64()}},
                    {{"intensity", 8.f}, {"lightangle", 0.375f}}));
}

TEST(PixelGolden, Normal) {
  expect_golden("pixel/normal", run("normal", {{"input1", height64()}}, {{"intensity", 3.f}}));
}

}  // namespace
}  // namespace mm::test
