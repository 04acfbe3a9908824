// Levels, curve, HSL, gradient map, grayscale conversion, channel shuffle, uniform, passthrough.
#include <gtest/gtest.h>

#include <cmath>

#include "nodes/pixel_test_util.h"

namespace mm::test {
namespace {

Image ramp8() {  // gray values 0, 1/8, ..., 7/8 along x
  return gray_image(8, 8, [](int x, int) { return x / 8.f; });
}

Image run1(const char* type, const Image& in, std::map<std::string, Value> params,
           const char* slot = "input1") {
  NodeRun r;
  r.type = type;
  r.inputs[slot] = in;
  r.params = std::move(params);
  return r.run();
}

Float4 f4(float v) {
  return {v, v, v, v};
}

// ---- levels

TEST(PixelLevels, DefaultIsIdentity) {
  Image out = run1("levels", ramp8(), {});
  EXPECT_EQ(max_abs_diff(out, ramp8()), 0.f);
}

TEST(PixelLevels, InputRangeMapsToFullRange) {
  Image out =
      run1("levels", solid(2, 2, {0.4f}), {{"levelinlow", f4(0.2f)}, {"levelinhigh", f4(0.6f)}});
  expect_all(out, {0.5f});
  expect_all(
      run1("levels", solid(2, 2, {0.1f}), {{"levelinlow", f4(0.2f)}, {"levelinhigh", f4(0.6f)}}),
      {0.f});
  expect_all(
      run1("levels", solid(2, 2, {0.9f}), {{"levelinlow", f4(0.2f)}, {"levelinhigh", f4(0.6f)}}),
      {1.f});
}

TEST(PixelLevels, OutputRange) {
  expect_all(
      run1("levels", solid(2, 2, {0.25f}), {{"leveloutlow", f4(0.2f)}, {"levelouthigh", f4(0.8f)}}),
      {0.35f});
  // An inverted output range flips.
  expect_all(
      run1("levels", solid(2, 2, {0.25f}), {{"leveloutlow", f4(1.f)}, {"levelouthigh", f4(0.f)}}),
      {0.75f});
}

TEST(PixelLevels, MidToneGamma) {
  // mid 0.25: g = 1 + 8 * 0.5 = 5, exponent 1/5; mid 0.75: exponent 5.
  expect_all(run1("levels", solid(2, 2, {0.5f}), {{"levelinmid", f4(0.25f)}}),
             {std::pow(0.5f, 0.2f)}, 2e-6f);
  expect_all(run1("levels", solid(2, 2, {0.5f}), {{"levelinmid", f4(0.75f)}}), {0.03125f}, 2e-6f);
  // Extremes saturate at exponent 9.
  expect_all(run1("levels", solid(2, 2, {0.5f}), {{"levelinmid", f4(1.f)}}), {std::pow(0.5f, 9.f)},
             2e-6f);
}

TEST(PixelLevels, InvertedInputRange) {
  expect_all(
      run1("levels", solid(2, 2, {0.3f}), {{"levelinlow", f4(1.f)}, {"levelinhigh", f4(0.f)}}),
      {0.7f});
}

TEST(PixelLevels, IntermediaryClampOff) {
  std::map<std::string, Value> p{{"levelinhigh", f4(0.5f)}};
  expect_all(run1("levels", solid(2, 2, {0.75f}), p), {1.f});
  p["clampinterm"] = false;
  expect_all(run1("levels", solid(2, 2, {0.75f}), p), {1.5f});
}

TEST(PixelLevels, ColorUsesOneComponentPerChannel) {
  Image out = run1(
      "levels", solid(2, 2, {0.25f, 0.25f, 0.25f, 0.5f}),
      {{"levelinhigh", Float4{0.5f, 1.f, 1.f, 1.f}}, {"leveloutlow", Float4{0.f, 0.5f, 0.f, 0.f}}});
  expect_all(out, {0.5f, 0.625f, 0.25f, 0.5f});
}

// ---- curve

CurveKey key(float x, float y) {
  CurveKey k;
  k.position = k.left = k.right = {x, y};
  return k;
}

TEST(PixelCurve, StraightSegmentsThroughKeys) {
  Curve c{key(0, 0), key(0.5f, 0.8f), key(1, 1)};
  Image out = run1("curve", ramp8(), {{"curveluminance", c}});
  expect_px(out, 0, 0, {0.f}, 1e-5f);
  expect_px(out, 2, 0, {0.4f}, 1e-5f);  // x = 0.25
  expect_px(out, 4, 0, {0.8f}, 1e-5f);  // the middle key
  expect_px(out, 6, 0, {0.9f}, 1e-5f);  // x = 0.75
}

TEST(PixelCurve, BezierHandles) {
  // Key (0, 0) with right handle (0.5, 0), key (1, 1) with left handle (0.5, 1):
  // at t = 0.25, x = 0.296875 and y = 0.15625; at t = 0.5, (0.5, 0.5).
  CurveKey a = key(0, 0), b = key(1, 1);
  a.right = {0.5f, 0.f};
  b.left = {0.5f, 1.f};
  Curve c{a, b};
  Image in = gray_image(2, 1, [](int x, int) { return x == 0 ? 0.296875f : 0.5f; });
  Image out = run1("curve", in, {{"curveluminance", c}});
  expect_px(out, 0, 0, {0.15625f}, 1e-4f);
  expect_px(out, 1, 0, {0.5f}, 1e-4f);
  // Broken handles collapse onto their keys: a straight line.
  a.right_broken = true;
  b.left_broken = true;
  out = run1("curve", in, {{"curveluminance", Curve{a, b}}});
  expect_px(out, 0, 0, {0.296875f}, 1e-5f);
}

TEST(PixelCurve, ConstantOutsideTheKeys) {
  Curve c{key(0.2f, 0.3f), key(0.8f, 0.6f)};
  // Sizes are powers of two: 4 pixels, the last two both right of the last key.
  Image in = gray_image(4, 1, [](int x, int) { return x == 0 ? 0.1f : (x == 1 ? 0.5f : 0.9f); });
  Image out = run1("curve", in, {{"curveluminance", c}});
  expect_px(out, 0, 0, {0.3f});
  expect_px(out, 1, 0, {0.45f});
  expect_px(out, 2, 0, {0.6f});
}

TEST(PixelCurve, ColorChannelsThenLuminance) {
  Curve invert{key(0, 1), key(1, 0)}, half{key(0, 0), key(1, 0.5f)}, zero{key(0, 0), key(1, 0)};
  Image in = solid(2, 2, {0.25f, 0.25f, 0.25f, 0.5f});
  expect_all(run1("curve", in, {{"curvered", invert}}), {0.75f, 0.25f, 0.25f, 0.5f});
  expect_all(run1("curve", in, {{"curvered", invert}, {"curveluminance", half}}),
             {0.375f, 0.125f, 0.125f, 0.5f});
  expect_all(run1("curve", in, {{"curvealpha", zero}, {"curveluminance", half}}),
             {0.125f, 0.125f, 0.125f, 0.f});
}

TEST(PixelCurve, Addressing) {
  Curve half{key(0, 0), key(1, 0.5f)};
  Image in = solid(2, 2, {1.25f});
  expect_all(run1("curve", in, {{"curveluminance", half}}), {0.5f});
  expect_all(run1("curve", in, {{"curveluminance", half}, {"addressingrepeat", true}}), {0.125f});
}

// ---- hsl

Image hsl(std::vector<float> px, float h, float s, float l) {
  return run1("hsl", solid(2, 2, px), {{"hue", h}, {"saturation", s}, {"luminosity", l}});
}

TEST(PixelHsl, HueRotationOfPureRed) {
  const std::vector<float> red{1, 0, 0, 0.5f};
  expect_all(hsl(red, 0.5f, 0.5f, 0.5f), {1, 0, 0, 0.5f});
  expect_all(hsl(red, 0.75f, 0.5f, 0.5f), {0, 1, 1, 0.5f});  // half a turn: cyan
  expect_all(hsl(red, 0.25f, 0.5f, 0.5f), {0, 1, 1, 0.5f});
  expect_all(hsl(red, 0.5f + 1.f / 6, 0.5f, 0.5f), {0, 1, 0, 0.5f});  // +1/3 turn: green
  expect_all(hsl(red, 0.5f - 1.f / 6, 0.5f, 0.5f), {0, 0, 1, 0.5f});  // -1/3 turn: blue
  expect_all(hsl(red, 1.f, 0.5f, 0.5f), {1, 0, 0, 0.5f});             // a full turn
}

TEST(PixelHsl, SaturationAndLightness) {
  const std::vector<float> red{1, 0, 0, 1};
  expect_all(hsl(red, 0.5f, 0.f, 0.5f), {0.5f, 0.5f, 0.5f, 1});
  expect_all(hsl(red, 0.5f, 0.5f, 1.f), {1, 1, 1, 1});
  expect_all(hsl(red, 0.5f, 0.5f, 0.f), {0, 0, 0, 1});
  expect_all(hsl(red, 0.5f, 0.5f, 0.6f), {1, 0.4f, 0.4f, 1});  // l = 0.7
}

TEST(PixelHsl, NeutralSettingsKeepColors) {
  Image in =
      color_image(8, 8, [](int x, int y, int k) { return (x * 3 + y * 5 + k * 7) % 11 / 10.f; });
  Image out = run1("hsl", in, {});
  EXPECT_LT(max_abs_diff(out, in), 1e-5f);
}

// ---- gradient map

GradientKey gkey(float pos, Float4 c) {
  GradientKey k;
  k.position = pos;
  k.color = c;
  return k;
}

const Gradient kRgb{gkey(0, {1, 0, 0, 1}), gkey(0.5f, {0, 1, 0, 1}), gkey(1, {0, 0, 1, 0.5f})};

Image gmap(float v, std::map<std::string, Value> p) {
  p.emplace("gradientrgba", kRgb);
  return run1("gradient", solid(2, 2, {v}), p);
}

TEST(PixelGradient, KeyColorsAndMidpoints) {
  expect_all(gmap(0.f, {}), {1, 0, 0, 1});
  expect_all(gmap(0.5f, {}), {0, 1, 0, 1});
  expect_all(gmap(1.f, {}), {0, 0, 1, 0.5f});
  expect_all(gmap(0.25f, {}), {0.5f, 0.5f, 0, 1});
  expect_all(gmap(0.75f, {}), {0, 0.5f, 0.5f, 0.75f});
}

TEST(PixelGradient, Interpolation) {
  // smooth: t = 0.25 -> 3t^2 - 2t^3 = 0.15625
  expect_all(gmap(0.125f, {{"interpmode", int32_t{1}}}), {0.84375f, 0.15625f, 0, 1}, 1e-5f);
  expect_all(gmap(0.25f, {{"interpmode", int32_t{1}}}), {0.5f, 0.5f, 0, 1}, 1e-5f);
  // none: the left key's color until the next key
  expect_all(gmap(0.25f, {{"interpmode", int32_t{2}}}), {1, 0, 0, 1});
  expect_all(gmap(0.75f, {{"interpmode", int32_t{2}}}), {0, 1, 0, 1});
}

TEST(PixelGradient, OutsideTheKeysAndAddressing) {
  Gradient g{gkey(0.2f, {0.2f, 0.2f, 0.2f, 1}), gkey(0.6f, {0.6f, 0.6f, 0.6f, 1})};
  expect_all(run1("gradient", solid(2, 2, {0.1f}), {{"gradientrgba", g}}), {0.2f, 0.2f, 0.2f, 1});
  expect_all(run1("gradient", solid(2, 2, {0.9f}), {{"gradientrgba", g}}), {0.6f, 0.6f, 0.6f, 1});
  // 1.3 clamps to 1 (last color) or wraps to 0.3 (a quarter of the way).
  expect_all(run1("gradient", solid(2, 2, {1.3f}), {{"gradientrgba", g}}), {0.6f, 0.6f, 0.6f, 1});
  expect_all(
      run1("gradient", solid(2, 2, {1.3f}), {{"gradientrgba", g}, {"addressingrepeat", true}}),
      {0.3f, 0.3f, 0.3f, 1}, 1e-5f);
}

TEST(PixelGradient, GrayscaleOutput) {
  Gradient g{gkey(0, {0.2f, 0.2f, 0.2f, 1}), gkey(1, {0.9f, 0.6f, 0.3f, 1})};  // gray 0.2 .. 0.6
  Image out = run1("gradient", solid(2, 2, {0.5f}), {{"gradientrgba", g}, {"colorswitch", false}});
  expect_all(out, {0.4f});
}

TEST(PixelGradient, NoKeysCopiesGrayToColor) {
  expect_all(run1("gradient", solid(2, 2, {0.3f}), {}), {0.3f, 0.3f, 0.3f, 1});
}

TEST(PixelGradient, KeysInAnyOrder) {
  Gradient g{kRgb[2], kRgb[0], kRgb[1]};
  expect_all(run1("gradient", solid(2, 2, {0.25f}), {{"gradientrgba", g}}), {0.5f, 0.5f, 0, 1});
}

// ---- grayscale conversion

TEST(PixelGrayscale, Weights) {
  Image in = solid(2, 2, {0.2f, 0.4f, 0.6f, 0.5f});
  expect_all(run1("grayscaleconversion", in, {}), {0.33f * 1.2f});
  expect_all(
      run1("grayscaleconversion", in, {{"channelsweights", Float4{0.299f, 0.587f, 0.114f, 0}}}),
      {0.299f * 0.2f + 0.587f * 0.4f + 0.114f * 0.6f});
  expect_all(run1("grayscaleconversion", in, {{"channelsweights", Float4{0, 0, 0, 1}}}), {0.5f});
}

TEST(PixelGrayscale, FlattenAlphaOverMatte) {
  Image in = solid(2, 2, {0.2f, 0.4f, 0.6f, 0.5f});
  expect_all(run1("grayscaleconversion", in, {{"alphamult", true}}), {0.5f * 0.33f * 1.2f + 0.5f});
  expect_all(run1("grayscaleconversion", in, {{"alphamult", true}, {"mattelevel", 0.f}}),
             {0.5f * 0.33f * 1.2f});
}

// ---- channel shuffle

TEST(PixelShuffle, EveryIndex) {
  const float v[8] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f};
  for (int i = 0; i < 8; ++i) {
    SCOPED_TRACE(i);
    NodeRun r;
    r.type = "shuffle";
    r.inputs["input1"] = solid(2, 2, {v[0], v[1], v[2], v[3]});
    r.inputs["input2"] = solid(2, 2, {v[4], v[5], v[6], v[7]});
    for (const char* p : {"channelred", "channelgreen", "channelblue", "channelalpha"})
      r.params[p] = int32_t{i};
    expect_all(r.run(), {v[i], v[i], v[i], v[i]});
  }
}

TEST(PixelShuffle, MixedAndDefault) {
  NodeRun r;
  r.type = "shuffle";
  r.inputs["input1"] = solid(2, 2, {0.1f, 0.2f, 0.3f, 0.4f});
  r.inputs["input2"] = solid(2, 2, {0.5f, 0.6f, 0.7f, 0.8f});
  expect_all(r.run(), {0.1f, 0.2f, 0.3f, 0.4f});
  r.params = {{"channelred", int32_t{7}},
              {"channelgreen", int32_t{0}},
              {"channelblue", int32_t{5}},
              {"channelalpha", int32_t{2}}};
  expect_all(r.run(), {0.8f, 0.1f, 0.6f, 0.3f});
}

TEST(PixelShuffle, GrayInputsAndUnconnected) {
  NodeRun r;
  r.type = "shuffle";
  r.inputs["input1"] = solid(2, 2, {0.25f});
  r.inputs["input2"] = solid(2, 2, {0.75f});
  r.params = {{"channelred", int32_t{3}},
              {"channelgreen", int32_t{6}},
              {"channelblue", int32_t{0}},
              {"channelalpha", int32_t{4}}};
  expect_all(r.run(), {0.25f, 0.75f, 0.25f, 0.75f});
  r.inputs.erase("input2");
  expect_all(r.run(), {0.25f, 0.f, 0.25f, 0.f});
}

TEST(PixelShuffle, BadIndexIsAUserError) {
  NodeRun r;
  r.type = "shuffle";
  r.inputs["input1"] = solid(2, 2, {0.25f});
  r.params["channelgreen"] = int32_t{9};
  Diagnostics d;
  EXPECT_TRUE(r.run(&d).empty());
  std::string msg = to_string(d);
  EXPECT_NE(msg.find("channelgreen"), std::string::npos) << msg;
  bool names_node = false;
  for (const auto& e : d) names_node |= e.node == "n" && e.severity == Severity::Error;
  EXPECT_TRUE(names_node) << msg;
}

// ---- uniform and passthrough

TEST(PixelUniform, ColorAndGray) {
  NodeRun r;
  r.type = "uniform";
  r.size_log2 = 5;
  r.params["outputcolor"] = Float4{0.1f, 0.2f, 0.3f, 0.4f};
  Image c = r.run();
  EXPECT_EQ(c.width(), 32);
  expect_all(c, {0.1f, 0.2f, 0.3f, 0.4f});
  r.params["colorswitch"] = false;
  expect_all(r.run(), {0.1f});
  r.params.clear();
  expect_all(r.run(), {0, 0, 0, 1});  // default: opaque black
}

TEST(PixelUniform, AbsoluteSize) {
  NodeRun r;
  r.type = "uniform";
  r.size_log2 = 5;
  r.params["outputsize"] = Int2{4, 2};
  r.inherit["outputsize"] = Inherit::Absolute;
  Image c = r.run();
  EXPECT_EQ(c.width(), 16);
  EXPECT_EQ(c.height(), 4);
}

TEST(PixelPassthrough, ReturnsTheInput) {
  Image in =
      color_image(8, 4, [](int x, int y, int k) { return x * 0.1f + y * 0.01f + k * 0.001f; });
  Image out = run1("passthrough", in, {}, "input");
  EXPECT_EQ(out, in);
  Image g = ramp8();
  EXPECT_EQ(run1("passthrough", g, {}, "input"), g);
}

}  // namespace
}  // namespace mm::test
