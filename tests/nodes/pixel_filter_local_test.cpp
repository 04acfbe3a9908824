// Sharpen, normal and emboss: impulses, ramps, flat inputs and tiling seams.
#include <gtest/gtest.h>

#include <cmath>

#include "core/hash.h"
#include "nodes/pixel_test_util.h"

namespace mm::test {
namespace {

Image impulse(int x0, int y0, float v = 1.f) {
  return gray_image(8, 8, [=](int x, int y) { return x == x0 && y == y0 ? v : 0.f; });
}

// A periodic pseudo-random image (each pixel independent, so every seam matters).
Image noise(int w, int h, int ch, uint64_t seed) {
  Image img(w, h, ch);
  for (size_t i = 0; i < img.size(); ++i)
    img.data()[i] = static_cast<float>(hash_u64(seed, i) >> 40) / static_cast<float>(1 << 24);
  return img;
}

// Shifting the input by (dx, dy) with wrap shifts the output by exactly the same amount.
void expect_shift_equivariant(NodeRun r, const std::string& slot, int dx, int dy) {
  Image base = r.run();
  for (auto& [s, img] : r.inputs) img = shift_wrap(img, dx, dy);
  Image shifted = r.run();
  EXPECT_EQ(max_abs_diff(shifted, shift_wrap(base, dx, dy)), 0.f) << slot;
}

// ---- sharpen

TEST(PixelSharpen, ImpulseResponse) {
  NodeRun r;
  r.type = "sharpen";
  r.inputs["input1"] = impulse(3, 3);
  Image out = r.run();
  expect_px(out, 3, 3, {5.f});
  for (auto [x, y] : {std::pair{2, 3}, {4, 3}, {3, 2}, {3, 4}}) expect_px(out, x, y, {-1.f});
  expect_px(out, 2, 2, {0.f});
  expect_px(out, 0, 0, {0.f});
  r.params["intensity"] = 0.5f;
  expect_px(r.run(), 3, 3, {3.f});
  expect_px(r.run(), 3, 4, {-0.5f});
}

TEST(PixelSharpen, WrapsAcrossTheSeam) {
  NodeRun r;
  r.type = "sharpen";
  r.inputs["input1"] = impulse(0, 0);
  Image out = r.run();
  expect_px(out, 7, 0, {-1.f});
  expect_px(out, 0, 7, {-1.f});
  expect_px(out, 1, 0, {-1.f});
  // Without tiling the edge repeats: two of the four neighbours are the impulse itself.
  r.tiling = 0;
  out = r.run();
  expect_px(out, 0, 0, {3.f});
  expect_px(out, 7, 0, {0.f});
  expect_px(out, 0, 7, {0.f});
}

TEST(PixelSharpen, ColorSharpensEveryChannel) {
  NodeRun r;
  r.type = "sharpen";
  r.inputs["input1"] = color_image(
      8, 8, [](int x, int y, int k) { return x == 3 && y == 3 ? 0.1f * (k + 1) : 0.f; });
  Image out = r.run();
  expect_px(out, 3, 3, {0.5f, 1.f, 1.5f, 2.f});
  expect_px(out, 4, 3, {-0.1f, -0.2f, -0.3f, -0.4f});
}

TEST(PixelSharpen, TilingSeam) {
  NodeRun r;
  r.type = "sharpen";
  r.inputs["input1"] = noise(16, 8, 4, 1);
  expect_shift_equivariant(r, "input1", 3, 5);
  expect_shift_equivariant(r, "input1", -1, 1);
}

TEST(PixelSharpen, FlatInputUnchanged) {
  NodeRun r;
  r.type = "sharpen";
  r.inputs["input1"] = solid(8, 8, {0.3f});
  r.params["intensity"] = 7.f;
  expect_all(r.run(), {0.3f});
}

// ---- normal

TEST(PixelNormal, FlatInputPointsUp) {
  NodeRun r;
  r.type = "normal";
  r.inputs["input1"] = solid(8, 8, {0.3f});
  expect_all(r.run(), {0.5f, 0.5f, 1.f, 0.3f});
  r.params["input2alpha"] = false;
  expect_all(r.run(), {0.5f, 0.5f, 1.f, 1.f});
}

TEST(PixelNormal, SlopeOfARamp) {
  // h = 0.01 x; intensity 320 at 8 px -> per-pixel scale 10, so n ~ (-0.1, 0, 1).
  NodeRun r;
  r.type = "normal";
  r.inputs["input1"] = gray_image(8, 8, [](int x, int) { return 0.01f * x; });
  r.params["intensity"] = 320.f;
  r.params["input2alpha"] = false;
  const float len = std::sqrt(1.01f);
  const float lo = 0.5f - 0.05f / len, hi = 0.5f + 0.5f / len;
  Image out = r.run();
  for (int x = 1; x < 8; ++x) expect_px(out, x, 2, {lo, 0.5f, hi, 1.f});
  // Vertical ramp: DirectX green below 0.5, OpenGL above.
  r.inputs["input1"] = gray_image(8, 8, [](int, int y) { return 0.01f * y; });
  out = r.run();
  for (int y = 1; y < 8; ++y) expect_px(out, 3, y, {0.5f, lo, hi, 1.f});
  r.params["inversedy"] = true;
  out = r.run();
  for (int y = 1; y < 8; ++y) expect_px(out, 3, y, {0.5f, 1.f - lo, hi, 1.f});
}

TEST(PixelNormal, IntensityScalesWithResolution) {
  // The same UV slope at 16 px needs the same intensity as at 8 px.
  NodeRun a, b;
  a.type = b.type = "normal";
  a.inputs["input1"] = gray_image(8, 8, [](int x, int) { return x / 8.f; });
  b.inputs["input1"] = gray_image(16, 16, [](int x, int) { return x / 16.f; });
  a.params["intensity"] = b.params["intensity"] = 20.f;
  expect_px(b.run(), 5, 5, {a.run().at(3, 3)[0], 0.5f, a.run().at(3, 3)[2], 5 / 16.f});
}

TEST(PixelNormal, TilingSeam) {
  NodeRun r;
  r.type = "normal";
  r.inputs["input1"] = noise(8, 16, 1, 2);
  r.params["intensity"] = 5.f;
  expect_shift_equivariant(r, "input1", 5, 3);
  // The wrap-around difference at x = 0 uses the last column.
  Image in = r.inputs["input1"];
  Image out = r.run();
  float nx = 5.f * 8 / 256 * (*in.at(7, 4) - *in.at(0, 4));
  float ny = 5.f * 16 / 256 * (*in.at(0, 3) - *in.at(0, 4));
  float inv = 1.f / std::sqrt(nx * nx + ny * ny + 1.f);
  expect_px(out, 0, 4,
            {0.5f + 0.5f * nx * inv, 0.5f + 0.5f * ny * inv, 0.5f + 0.5f * inv, *in.at(0, 4)});
}

TEST(PixelNormal, UnconnectedIsFlat) {
  NodeRun r;
  r.type = "normal";
  expect_all(r.run(), {0.5f, 0.5f, 1.f, 0.f});
}

// ---- emboss

TEST(PixelEmboss, FlatHeightKeepsTheInput) {
  NodeRun r;
  r.type = "emboss";
  r.inputs["input1"] = solid(8, 8, {0.2f, 0.4f, 0.6f, 0.8f});
  r.inputs["inputgradient"] = solid(8, 8, {0.7f});
  expect_all(r.run(), {0.2f, 0.4f, 0.6f, 0.8f});
  r.inputs.erase("inputgradient");
  expect_all(r.run(), {0.2f, 0.4f, 0.6f, 0.8f});
}

TEST(PixelEmboss, LitAndShadowedSlopes) {
  // Height rising to the right (slope 0.01 per pixel). The light travels along the angle: at 0
  // it comes from the left, so the slope faces it and takes the highlight; at 0.5 it comes from
  // the right and the slope is in shadow. Analytic: w = slope x intensity x size / 256.
  NodeRun r;
  r.type = "emboss";
  r.inputs["input1"] = solid(8, 8, {0.5f});
  r.inputs["inputgradient"] = gray_image(8, 8, [](int x, int) { return 0.01f * x; });
  r.params["intensity"] = 320.f;  // per-pixel slope scale 320 x 8 / 256 = 10: |w| = 0.1
  Image out = r.run();
  for (int x = 1; x < 8; ++x) expect_px(out, x, 1, {0.6f});  // highlight 1: brightened by 0.1
  r.params["lightangle"] = 0.5f;
  out = r.run();
  for (int x = 1; x < 8; ++x) expect_px(out, x, 1, {0.4f});  // shadow 0: darkened by 0.1
  r.params["lightangle"] = 0.f;
  r.params["highlightcolor"] = Float4{0.5f, 0.5f, 0.5f, 1.f};
  expect_px(r.run(), 4, 4, {0.55f});
  // A light travelling down the image (0.25 turn) sees no slope along x ...
  r.params["lightangle"] = 0.25f;
  expect_px(r.run(), 4, 4, {0.5f}, 1e-6f);
  // ... and lights a height rising downwards: a light from above.
  r.params["highlightcolor"] = Float4{1.f, 1.f, 1.f, 1.f};
  r.inputs["inputgradient"] = gray_image(8, 8, [](int, int y) { return 0.01f * y; });
  expect_px(r.run(), 4, 4, {0.6f}, 1e-5f);
}

TEST(PixelEmboss, ColorTintsRgbAndKeepsAlpha) {
  NodeRun r;
  r.type = "emboss";
  r.inputs["input1"] = solid(8, 8, {0.5f, 0.5f, 0.5f, 0.7f});
  r.inputs["inputgradient"] = gray_image(8, 8, [](int x, int) { return 0.01f * x; });
  r.params["intensity"] = 320.f;
  r.params["shadowcolor"] = Float4{0.f, 0.5f, 1.f, 0.f};
  r.params["lightangle"] = 0.5f;  // from the right: the slope is in shadow
  // w = -0.1: out = in + 0.1 (shadow - 1)
  expect_px(r.run(), 3, 3, {0.4f, 0.45f, 0.5f, 0.7f});
}

TEST(PixelEmboss, TilingSeam) {
  NodeRun r;
  r.type = "emboss";
  r.inputs["input1"] = noise(16, 16, 4, 3);
  r.inputs["inputgradient"] = noise(16, 16, 1, 4);
  r.params["lightangle"] = 0.125f;
  expect_shift_equivariant(r, "inputgradient", 7, 2);
}

}  // namespace
}  // namespace mm::test
