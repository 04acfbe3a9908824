// Blend: every mode on known constants, opacity (parameter and mask), cropping, alpha modes.
#include <gtest/gtest.h>

#include "nodes/pixel_test_util.h"

namespace mm::test {
namespace {

struct ModeCase {
  const char* label;
  int mode;
  float full;  // F over B at opacity 1
  float half;  // at opacitymult 0.5
};

// F = 0.6 over B = 0.4 (background below 0.5, foreground above 0.5).
const ModeCase kLowBg[] = {
    {"copy", 0, 0.6f, 0.5f},
    {"add", 1, 1.0f, 0.7f},
    {"subtract", 2, -0.2f, 0.1f},
    {"multiply", 3, 0.24f, 0.32f},
    {"add_sub", 4, 0.6f, 0.5f},
    {"max", 5, 0.6f, 0.5f},
    {"min", 6, 0.4f, 0.4f},
    {"switch", 7, 0.6f, 0.5f},
    {"divide", 8, 0.4f / 0.6f, 0.4f + 0.5f * (0.4f / 0.6f - 0.4f)},
    {"overlay", 9, 0.48f, 0.44f},
    {"screen", 10, 0.76f, 0.58f},
    // 0.4 + 0.2 (sqrt(0.4) - 0.4)
    {"soft_light", 11, 0.4464911f, 0.4232456f},
};

// F = 0.3 over B = 0.8 (the other branches of overlay and soft light).
const ModeCase kHighBg[] = {
    {"copy", 0, 0.3f, 0.55f},
    {"add", 1, 1.1f, 0.95f},
    {"subtract", 2, 0.5f, 0.65f},
    {"multiply", 3, 0.24f, 0.52f},
    {"add_sub", 4, 0.4f, 0.6f},
    {"max", 5, 0.8f, 0.8f},
    {"min", 6, 0.3f, 0.55f},
    {"switch", 7, 0.3f, 0.55f},
    {"divide", 8, 0.8f / 0.3f, 0.8f + 0.5f * (0.8f / 0.3f - 0.8f)},
    {"overlay", 9, 0.72f, 0.76f},
    {"screen", 10, 0.86f, 0.83f},
    // 0.8 - 0.4 * 0.8 * 0.2
    {"soft_light", 11, 0.736f, 0.768f},
};

Image run_gray(float f, float b, int mode, float opacity) {
  NodeRun r;
  r.type = "blend";
  r.inputs["source"] = solid(8, 8, {f});
  r.inputs["destination"] = solid(8, 8, {b});
  r.params["blendingmode"] = int32_t{mode};
  r.params["opacitymult"] = opacity;
  return r.run();
}

TEST(PixelBlend, EveryModeOnConstants) {
  for (const auto& c : kLowBg) {
    SCOPED_TRACE(c.label);
    expect_all(run_gray(0.6f, 0.4f, c.mode, 1.f), {c.full});
    expect_all(run_gray(0.6f, 0.4f, c.mode, 0.5f), {c.half});
  }
  for (const auto& c : kHighBg) {
    SCOPED_TRACE(std::string(c.label) + " (bright background)");
    expect_all(run_gray(0.3f, 0.8f, c.mode, 1.f), {c.full});
    expect_all(run_gray(0.3f, 0.8f, c.mode, 0.5f), {c.half});
  }
}

TEST(PixelBlend, ColorModesApplyPerChannel) {
  NodeRun r;
  r.type = "blend";
  r.inputs["source"] = solid(4, 4, {0.6f, 0.3f, 0.5f, 1.f});
  r.inputs["destination"] = solid(4, 4, {0.4f, 0.8f, 0.5f, 1.f});
  r.params["blendingmode"] = int32_t{9};  // overlay
  // R: 2*0.6*0.4; G: 1 - 2*0.7*0.2; B (b = 0.5 takes the upper branch): 1 - 2*0.5*0.5.
  expect_all(r.run(), {0.48f, 0.72f, 0.5f, 1.f});
}

TEST(PixelBlend, OpacityMaskMultipliesOpacity) {
  NodeRun r;
  r.type = "blend";
  r.inputs["source"] = solid(8, 8, {1.f});
  r.inputs["destination"] = solid(8, 8, {0.f});
  r.inputs["opacity"] = gray_image(8, 8, [](int x, int) { return x < 4 ? 1.f : 0.25f; });
  r.params["opacitymult"] = 0.5f;
  Image out = r.run();
  expect_px(out, 0, 0, {0.5f});
  expect_px(out, 3, 7, {0.5f});
  expect_px(out, 4, 0, {0.125f});
  expect_px(out, 7, 7, {0.125f});
}

TEST(PixelBlend, OpacityMultIsClampedToUnitRange) {
  expect_all(run_gray(0.6f, 0.4f, 0, 3.f), {0.6f});
  expect_all(run_gray(0.6f, 0.4f, 0, -1.f), {0.4f});
}

TEST(PixelBlend, MaskRectangleShowsBackgroundOutside) {
  NodeRun r;
  r.type = "blend";
  r.inputs["source"] = solid(8, 8, {1.f});
  r.inputs["destination"] = solid(8, 8, {0.2f});
  r.params["maskrectangle"] = Float4{0.25f, 0.75f, 0.f, 0.5f};  // x in [2, 6), y in [0, 4)
  Image out = r.run();
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      bool inside = x >= 2 && x < 6 && y < 4;
      EXPECT_FLOAT_EQ(*out.at(x, y), inside ? 1.f : 0.2f) << x << "," << y;
    }
}

TEST(PixelBlend, UnconnectedInputs) {
  {  // No foreground: transparent black over the background.
    NodeRun r;
    r.type = "blend";
    r.inputs["destination"] = solid(4, 4, {0.7f});
    r.params["blendingmode"] = int32_t{1};  // add
    expect_all(r.run(), {0.7f});
  }
  {  // No background: the foreground over black.
    NodeRun r;
    r.type = "blend";
    r.inputs["source"] = solid(4, 4, {0.3f});
    r.params["blendingmode"] = int32_t{10};  // screen: 1 - 0.7 * 1
    expect_all(r.run(), {0.3f});
  }
}

Image run_alpha(int amode, int mode, std::vector<float> f, std::vector<float> b, float op = 1.f) {
  NodeRun r;
  r.type = "blend";
  r.inputs["source"] = solid(4, 4, f);
  r.inputs["destination"] = solid(4, 4, b);
  r.params["blendingmode"] = int32_t{mode};
  r.params["colorblending"] = int32_t{amode};
  r.params["opacitymult"] = op;
  return r.run();
}

TEST(PixelBlend, AlphaModes) {
  const std::vector<float> f{0.6f, 0.2f, 1.0f, 0.5f}, b{0.2f, 0.4f, 0.0f, 0.5f};
  // Use source alpha: w = 0.5, rgb = lerp(B, F, w), a = w + aB (1 - w).
  expect_all(run_alpha(0, 0, f, b), {0.4f, 0.3f, 0.5f, 0.75f});
  // Ignore alpha: w = 1, background alpha kept.
  expect_all(run_alpha(1, 0, f, b), {0.6f, 0.2f, 1.0f, 0.5f});
  // Straight "over": (0.5 F + 0.25 B) / 0.75.
  expect_all(run_alpha(2, 0, f, b), {0.35f / 0.75f, 0.2f / 0.75f, 0.5f / 0.75f, 0.75f});
  // Straight multiply: cs = 0.5 F + 0.5 F B = (0.36, 0.14, 0.5); (0.5 cs + 0.25 B) / 0.75.
  expect_all(run_alpha(2, 3, f, b), {0.23f / 0.75f, 0.17f / 0.75f, 0.25f / 0.75f, 0.75f});
  // Premultiplied "over": F + (1 - aF) B on premultiplied colors.
  expect_all(run_alpha(3, 0, {0.3f, 0.1f, 0.5f, 0.5f}, {0.1f, 0.2f, 0.0f, 0.5f}),
             {0.35f, 0.2f, 0.5f, 0.75f});
  // Switch cross-fades all four channels.
  expect_all(run_alpha(0, 7, f, b, 0.5f), {0.4f, 0.3f, 0.5f, 0.5f});
}

TEST(PixelBlend, EightBitFormatClampsResults) {
  NodeRun r;
  r.type = "blend";
  r.format = 0;  // uint8
  r.inputs["source"] = solid(4, 4, {0.6f});
  r.inputs["destination"] = solid(4, 4, {0.4f});
  r.params["blendingmode"] = int32_t{2};  // subtract: -0.2
  expect_all(r.run(), {0.f});
  r.inputs["destination"] = solid(4, 4, {0.6f});
  r.params["blendingmode"] = int32_t{1};  // add: 1.2
  expect_all(r.run(), {1.f});
  r.format = 3;  // float32 keeps it
  expect_all(r.run(), {1.2f});
}

TEST(PixelBlend, GrayAndColorInputsAreAMismatch) {
  NodeRun r;
  r.type = "blend";
  r.inputs["source"] = solid(4, 4, {0.6f});
  r.inputs["destination"] = solid(4, 4, {0.4f, 0.4f, 0.4f, 1.f});
  Diagnostics d;
  Image out = r.run(&d);
  EXPECT_TRUE(out.empty());
  EXPECT_NE(to_string(d).find("mismatch"), std::string::npos) << to_string(d);
}

}  // namespace
}  // namespace mm::test
