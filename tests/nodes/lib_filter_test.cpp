// Library spatial filters (blurs, occlusion, curvature, edges, glow, shadows, flood fill): one
// property table (golden at the defaults, every parameter changes the output, tiling seams,
// thread-count independence, seeding), analytic checks per node, bad parameters and the
// binding of the corpus instances.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "core/thread_pool.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "nodes/lib_test_util.h"
#include "sbs/sbs_reader.h"
#include "support/golden.h"
#include "support/one_node.h"
#include "support/test_images.h"
#include "support/values.h"

namespace mm::test::libfilt {
namespace {

using libgen::max_abs_diff_f;
using libgen::mean;
using libgen::mean_abs_diff;
using Params = std::map<std::string, Value>;
using Inputs = std::map<std::string, Image>;

constexpr float kTau = 6.28318530717958647692f;

// ---- synthetic, seamless inputs (64 px unless said) ------------------------------------------

constexpr int kN = 64;

// Smooth periodic bumps in [0.1, 0.9].
Image height_map(int n = kN) {
  return gray_image(n, n, [n](int x, int y) {
    const float u = (x + 0.5f) / n, v = (y + 0.5f) / n;
    return 0.5f + 0.25f * std::sin(kTau * 2 * u) * std::cos(kTau * 3 * v) +
           0.15f * std::cos(kTau * (u + 2 * v));
  });
}
// Hard-edged periodic squares (16 px cells, 10 px squares) plus a soft ramp: edges to blur.
Image pattern_gray(int n = kN) {
  return gray_image(n, n, [n](int x, int y) {
    const int c = n / 4, s = c * 5 / 8;
    const bool in = (x % c) < s && (y % c) < s;
    return (in ? 0.8f : 0.1f) + 0.1f * std::sin(kTau * x / n);
  });
}
Image pattern_color(int n = kN) {
  return color_image(n, n, [n](int x, int y, int k) {
    const int c = n / 4, s = c * 5 / 8;
    const bool in = (x % c) < s && (y % c) < s;
    if (k == 3) return 1.f;
    const float base = in ? 0.75f : 0.15f;
    return base + 0.2f * std::sin(kTau * (x + k * 13) / n) * std::cos(kTau * (y - k * 7) / n);
  });
}
// A periodic slope map in [0, 1].
Image effect_map(int n = kN) {
  return gray_image(n, n, [n](int x, int y) {
    return 0.5f + 0.5f * std::sin(kTau * x / n) * std::sin(kTau * 2 * y / n);
  });
}
// DirectX normal map of height_map (analytic slopes, strength 2).
Image normal_map(int n = kN) {
  return color_image(n, n, [n](int x, int y, int k) {
    const float u = (x + 0.5f) / n, v = (y + 0.5f) / n;
    const float hx = 0.25f * kTau * 2 * std::cos(kTau * 2 * u) * std::cos(kTau * 3 * v) -
                     0.15f * kTau * std::sin(kTau * (u + 2 * v));
    const float hy = -0.25f * kTau * 3 * std::sin(kTau * 2 * u) * std::sin(kTau * 3 * v) -
                     0.3f * kTau * std::sin(kTau * (u + 2 * v));
    const float gx = -0.1f * hx, gy = -0.1f * hy;  // DirectX: +y down, normal = (-dh/dx, -dh/dy)
    const float inv = 1.f / std::sqrt(gx * gx + gy * gy + 1.f);
    const float c[4] = {0.5f * gx * inv + 0.5f, 0.5f * gy * inv + 0.5f, 0.5f * inv + 0.5f, 1.f};
    return c[k];
  });
}
// Tiles with black gaps: a 4 x 4 brick-like layout (rows offset by half a brick), the gaps 2 px.
Image tiles(int n = kN) {
  return gray_image(n, n, [n](int x, int y) {
    const int th = n / 4, tw = n / 2;
    const int row = y / th;
    const int xs = (x + (row % 2) * (tw / 2)) % n;
    const bool gap = (y % th) < 2 || (xs % tw) < 2;
    return gap ? 0.f : 1.f;
  });
}

// ---- running one node -------------------------------------------------------------------------

struct FRun {
  std::string type;
  Params params;
  Inputs inputs;
  int size_log2 = 6;
  uint32_t seed = 0;
  ThreadPool* pool = nullptr;
  EvalResult result;

  // Output `output` of the node under test; fails the test unless it runs (expect_ok).
  Image run(int output = 0, bool expect_ok = true) {
    OneNodeGraph one;  // sized by the first input when there is one, else by size_log2
    one.type = type;
    one.params = params;
    one.inputs = inputs;
    one.size_log2 = size_log2;
    one.seed = seed;
    one.pool = pool;
    result = one.evaluate();
    if (expect_ok) {
      EXPECT_TRUE(result.ok()) << type << ": " << to_string(result.diagnostics);
    }
    const NodeResult& nr = result.nodes.back();
    if (static_cast<int>(nr.outputs.size()) <= output || !nr.outputs[output]) {
      if (expect_ok) ADD_FAILURE() << type << " produced no image";
      return Image();
    }
    return *nr.outputs[output];
  }
};

// ---- the property table -----------------------------------------------------------------------

struct Sweep {
  Params baseline;
  Params changed;
};

struct Spec {
  const char* type;
  std::function<Inputs()> inputs;
  int outputs = 1;                // golden per output
  bool random = false;            // uses the seed
  bool shift_equivariant = true;  // shifting the input shifts the output
  std::vector<Sweep> sweeps;
};

Inputs flood_input();
Inputs src_gray() {
  return {{"Source", pattern_gray()}};
}
Inputs src_color() {
  return {{"Source", pattern_color()}};
}

const std::vector<Spec>& specs() {
  static const std::vector<Spec> s = {
      {"blur_hq_grayscale",
       src_gray,
       1,
       false,
       true,
       {{{}, {{"Intensity", F(4.f)}}}, {{}, {{"Quality", B(true)}}}}},
      {"blur_hq",
       src_color,
       1,
       false,
       true,
       {{{}, {{"Intensity", F(4.f)}}}, {{}, {{"Quality", B(true)}}}}},
      {"anisotropic_blur_grayscale",
       src_gray,
       1,
       false,
       true,
       {{{}, {{"Intensity", F(4.f)}}},
        {{}, {{"Anisotropy", F(0.9f)}}},
        {{}, {{"Angle", F(0.25f)}}},
        {{}, {{"Quality", B(true)}}}}},
      {"anisotropic_blur",
       src_color,
       1,
       false,
       true,
       {{{}, {{"Intensity", F(4.f)}}},
        {{}, {{"Anisotropy", F(0.9f)}}},
        {{}, {{"Angle", F(0.25f)}}},
        {{}, {{"Quality", B(true)}}}}},
      {"highpass_grayscale", src_gray, 1, false, true, {{{}, {{"Radius", F(20.f)}}}}},
      {"highpass", src_color, 1, false, true, {{{}, {{"Radius", F(20.f)}}}}},
      {"luminance_highpass", src_color, 1, false, true, {{{}, {{"Radius", F(20.f)}}}}},
      {"slope_blur_grayscale",
       [] {
         return Inputs{{"Source", pattern_gray()}, {"Effect", effect_map()}};
       },
       1,
       false,
       true,
       {{{}, {{"Samples", I(3)}}},
        {{}, {{"mode", I(5)}}},
        {{}, {{"mode", I(6)}}},
        {{}, {{"Intensity", F(4.f)}}}}},
      {"slope_blur",
       [] {
         return Inputs{{"Source", pattern_color()}, {"Effect", effect_map()}};
       },
       1,
       false,
       true,
       {{{}, {{"Samples", I(3)}}},
        {{}, {{"mode", I(5)}}},
        {{}, {{"mode", I(6)}}},
        {{}, {{"Intensity", F(4.f)}}}}},
      {"slope_blur_grayscale_2",
       [] {
         return Inputs{{"Source", pattern_gray()}, {"Effect", effect_map()}};
       },
       1,
       false,
       true,
       {{{}, {{"Samples", I(3)}}},
        {{}, {{"mode", I(5)}}},
        {{}, {{"mode", I(6)}}},
        {{}, {{"Intensity", F(4.f)}}}}},
      {"non_uniform_blur_grayscale",
       [] {
         return Inputs{{"Source", pattern_gray()}, {"Effect", effect_map()}};
       },
       1,
       false,
       true,
       {{{}, {{"Intensity", F(4.f)}}},
        {{}, {{"Anisotropy", F(0.8f)}}},
        {{}, {{"Asymmetry", F(0.8f)}}},
        {{{"Anisotropy", F(0.8f)}}, {{"Angle", F(0.25f)}}},
        {{}, {{"Samples", I(1)}}},
        {{}, {{"Blades", I(2)}}}}},
      {"non_uniform_blur",
       [] {
         return Inputs{{"Source", pattern_color()}, {"Effect", effect_map()}};
       },
       1,
       false,
       true,
       {{{}, {{"Intensity", F(4.f)}}},
        {{}, {{"Anisotropy", F(0.8f)}}},
        {{}, {{"Asymmetry", F(0.8f)}}},
        {{{"Anisotropy", F(0.8f)}}, {{"Angle", F(0.25f)}}},
        {{}, {{"Samples", I(1)}}},
        {{}, {{"Blades", I(2)}}}}},
      {"height_to_normal_world_units_2",
       [] {
         return Inputs{{"input", height_map()}};
       },
       1,
       false,
       true,
       {{{}, {{"normal_format", I(0)}}},
        {{}, {{"sampling", I(1)}}},
        {{}, {{"surface_size", F(100.f)}}},
        {{}, {{"height_depth", F(40.f)}}}}},
      {"hbao",
       [] {
         return Inputs{{"input", height_map()}};
       },
       1,
       false,
       false,  // 2x2 mip levels: shifts by multiples of the coarsest level only
       {{{}, {{"height_depth", F(0.3f)}}},
        {{}, {{"radius", F(0.3f)}}},
        {{}, {{"samples", I(4)}}},
        {{{"height_depth", F(0.3f)}}, {{"use_world_units", B(true)}}},
        {{{"use_world_units", B(true)}}, {{"surface_size", F(100.f)}}},
        {{{"use_world_units", B(true)}}, {{"height_depth_cm", F(60.f)}}}}},
      {"ambient_occlusion_2",
       [] {
         return Inputs{{"Source", height_map()}};
       },
       1,
       false,
       true,
       {{{}, {{"spreading", F(0.05f)}}},
        {{}, {{"equalizer", F3(1.f, 0.f, 0.f)}}},
        {{}, {{"equalizer", F3(0.f, 1.f, 0.f)}}},
        {{}, {{"equalizer", F3(0.f, 0.f, 1.f)}}},
        {{}, {{"levels", F3(0.2f, 0.5f, 1.f)}}},
        {{}, {{"levels", F3(0.f, 0.3f, 1.f)}}},
        {{}, {{"levels", F3(0.f, 0.5f, 0.8f)}}}}},
      {"curvature",
       [] {
         return Inputs{{"Input", normal_map()}};
       },
       1,
       false,
       true,
       {{{}, {{"normal_format", I(1)}}}, {{}, {{"intensity", F(3.f)}}}}},
      {"curvature_sobel",
       [] {
         return Inputs{{"normal", normal_map()}};
       },
       1,
       false,
       true,
       {{{}, {{"input_normal_type", I(1)}}}, {{}, {{"intensity", F(1.f)}}}}},
      {"curvature_smooth",
       [] {
         return Inputs{{"input", normal_map()}};
       },
       1,
       false,
       false,  // mip pyramid, like hbao
       {{{}, {{"normal_format", I(1)}}}}},
      {"facing_normal",
       [] {
         return Inputs{{"Normal", normal_map()}};
       },
       1,
       false,
       true,
       {}},
      {"edge_detect",
       [] {
         return Inputs{{"input", pattern_gray()}};
       },
       1,
       false,
       true,
       {{{}, {{"invert", B(true)}}},
        {{}, {{"edge_width", F(12.f)}}},
        {{}, {{"edge_roundness", F(0.f)}}},
        {{}, {{"tolerance", F(1.f)}}}}},
      {"glow_grayscale",
       [] {
         return Inputs{{"Source", disc_mask()}};
       },
       1,
       false,
       true,
       {{{}, {{"Glow_Amount", F(1.f)}}},
        {{}, {{"Clear_Amount", F(0.f)}}},
        {{}, {{"Glow_Size", F(20.f)}}},
        {{}, {{"Glow_Color", F4(0.5f, 0.5f, 0.5f, 1.f)}}}}},
      {"glow",
       [] {
         return Inputs{{"Source", disc_shape()}};
       },
       1,
       false,
       true,
       {{{}, {{"Glow_Amount", F(1.f)}}},
        {{}, {{"Clear_Amount", F(0.f)}}},
        {{}, {{"Glow_Size", F(20.f)}}},
        {{}, {{"Glow_Color", F4(1.f, 0.f, 0.f, 1.f)}}}}},
      {"shadows",
       [] {
         return Inputs{{"Input", disc_mask()}};
       },
       1,
       false,
       true,
       {{{}, {{"shadow_distance", F(0.1f)}}},
        {{}, {{"light_angle", F(0.5f)}}},
        {{}, {{"edge_softness", F(0.f)}}},
        {{}, {{"Samples", I(2)}}}}},
      {"bevel",
       [] {
         return Inputs{{"input", disc_mask()}};
       },
       2,
       false,
       true,
       {{{}, {{"distance", F(-0.3f)}}},
        {{}, {{"distance", F(0.2f)}}},
        {{}, {{"smoothing", F(3.f)}}},
        {{{"smoothing", F(3.f)}}, {{"non_uniform_blur", B(false)}}},
        {{}, {{"normal_intensity", F(30.f)}}}}},
      {"emboss_with_gloss",
       [] {
         return Inputs{{"Source", pattern_color()}, {"Height", height_map()}};
       },
       1,
       false,
       true,
       {{{}, {{"HighlightColor", F4(1.f, 0.5f, 0.f, 1.f)}}},
        {{}, {{"ShadowColor", F4(0.f, 0.f, 1.f, 1.f)}}},
        {{}, {{"Gloss", F(1.f)}}},
        {{}, {{"Intensity", F(15.f)}}},
        {{}, {{"LightAngle", F(0.3f)}}}}},
      {"shape_glow_color",
       [] {
         return Inputs{{"input", disc_shape()}};
       },
       2,
       false,
       true,
       {{{}, {{"input_is_premult", B(false)}}},
        {{}, {{"pre_multiply_output", B(true)}}},
        {{}, {{"mode", I(1)}}},
        {{}, {{"width", F(0.1f)}}},
        {{}, {{"width", F(-0.2f)}}},
        {{}, {{"spread", F(0.6f)}}},
        {{}, {{"opacity", F(0.5f)}}},
        {{}, {{"glow_color", F3(1.f, 0.f, 0.f)}}}}},
      {"shape_glow_grayscale",
       [] { return Inputs{{"input", disc_mask()}}; },
       2,
       false,
       true,
       {{{}, {{"pre_multiply_output", B(true)}}},
        {{}, {{"mode", I(1)}}},
        {{}, {{"width", F(0.1f)}}},
        {{{"mode", I(1)}}, {{"width", F(-0.2f)}}},
        {{}, {{"spread", F(0.6f)}}},
        {{}, {{"opacity", F(0.5f)}}},
        {{}, {{"glow_color", F3(1.f, 0.f, 0.f)}}},
        {{}, {{"mask_color", F3(0.f, 1.f, 0.f)}}}}},
      {"shape_drop_shadow_color",
       [] { return Inputs{{"input", disc_shape()}}; },
       2,
       false,
       true,
       {{{}, {{"input_is_premult", B(false)}}},
        {{{"glow_color", F3(0.f, 0.f, 1.f)}}, {{"pre_multiply_output", B(true)}}},
        {{}, {{"angle", F(0.f)}}},
        {{}, {{"size", F(0.4f)}}},
        {{}, {{"distance", F(0.06f)}}},
        {{}, {{"spread", F(0.6f)}}},
        {{}, {{"opacity", F(1.f)}}},
        {{}, {{"glow_color", F3(0.f, 0.f, 1.f)}}}}},
      {"flood_fill", [] { return Inputs{{"mask", tiles()}}; }, 2, false, false, {}},
      {"flood_fill_to_random_grayscale", flood_input, 1, true, false, {}},
      {"flood_fill_to_random_color", flood_input, 1, true, false, {}},
      {"flood_fill_to_position", flood_input, 1, false, false, {}},
      {"flood_fill_to_bbox_size", flood_input, 1, false, true, {{{}, {{"output_mode", I(2)}}}}},
      {"flood_fill_to_gradient_2",
       flood_input,
       1,
       false,  // angle_variation 0 at the defaults: no randomness
       true,
       {{{}, {{"angle", F(0.25f)}}}, {{}, {{"angle_variation", F(1.f)}}}}},
      {"shape_drop_shadow_grayscale",
       [] { return Inputs{{"input", disc_mask()}}; },
       2,
       false,
       true,
       {{{{"shadow_color", F3(0.f, 0.f, 1.f)}}, {{"pre_multiply_output", B(true)}}},
        {{}, {{"angle", F(0.f)}}},
        {{}, {{"size", F(0.4f)}}},
        {{}, {{"distance", F(0.06f)}}},
        {{}, {{"spread", F(0.6f)}}},
        {{}, {{"opacity", F(1.f)}}},
        {{}, {{"shadow_color", F3(0.f, 0.f, 1.f)}}},
        {{}, {{"mask_color", F3(0.f, 1.f, 0.f)}}}}},
  };
  return s;
}

// First channel of a colour image, as gray.
Image libgen_gray(const Image& img) {
  Image g(img.width(), img.height(), 1);
  for (size_t i = 0; i < g.pixel_count(); ++i) g.data()[i] = img.data()[i * img.channels()];
  return g;
}

class LibFilter : public ::testing::TestWithParam<size_t> {
 protected:
  const Spec& spec() const { return specs()[GetParam()]; }
  Image run(Params p = {}, int output = 0) const {
    FRun r{spec().type, std::move(p), spec().inputs()};
    return r.run(output);
  }
};

TEST_P(LibFilter, GoldenAtDefaults) {
  for (int o = 0; o < spec().outputs; ++o) {
    Image img = run({}, o);
    ASSERT_EQ(img.width(), kN);
    const std::string suffix = o == 0 ? "" : "_" + std::to_string(o);
    expect_golden(std::string("lib/") + spec().type + suffix, img);
  }
}

TEST_P(LibFilter, EveryParameterChangesTheOutput) {
  for (const Sweep& s : spec().sweeps) {
    Params changed = s.baseline;
    for (const auto& [k, v] : s.changed) changed[k] = v;
    double d = 0;
    for (int o = 0; o < spec().outputs; ++o)
      d = std::max(d, mean_abs_diff(run(s.baseline, o), run(changed, o)));
    EXPECT_GT(d, 1e-4) << spec().type << ": " << s.changed.begin()->first
                       << " does not change the output";
  }
}

// Filters wrap: shifting the (periodic) input by whole pixels shifts the output the same way,
// so the tile has no seam.
TEST_P(LibFilter, SeamlessShiftEquivariant) {
  if (!spec().shift_equivariant) {
    // Flood-fill values depend on where each cell is: periodicity is checked by the cell that
    // crosses the border in LibFilterFloodFill.
    if (std::string(spec().type).rfind("flood_fill", 0) == 0) GTEST_SKIP();
    // Mip-based: no seam means the wrap-around border differs no more than the inside.
    for (int o = 0; o < spec().outputs; ++o) {
      Image img = run({}, o);
      if (img.channels() != 1) img = libgen_gray(img);
      const double inside = libgen::interior_gradient(img), border = libgen::border_gradient(img);
      EXPECT_LE(border, 2.0 * inside + 1e-4)
          << spec().type << " inside " << inside << " border " << border;
    }
    return;
  }
  Inputs in = spec().inputs();
  Inputs moved;
  for (const auto& [slot, img] : in) moved[slot] = shift_wrap(img, 19, 7);
  for (int o = 0; o < spec().outputs; ++o) {
    FRun a{spec().type, {}, in}, b{spec().type, {}, moved};
    const Image ra = a.run(o), rb = b.run(o);
    EXPECT_LT(max_abs_diff_f(shift_wrap(ra, 19, 7), rb), 2e-4f) << spec().type << " output " << o;
  }
}

TEST_P(LibFilter, SameOutputForAnyThreadCount) {
  ThreadPool one(1), three(3);
  FRun a{spec().type, {}, spec().inputs()};
  a.seed = 77;
  a.pool = &one;
  FRun b = a;
  b.pool = &three;
  for (int o = 0; o < spec().outputs; ++o) EXPECT_TRUE(a.run(o) == b.run(o)) << spec().type;
}

TEST_P(LibFilter, Seeded) {
  FRun a{spec().type, {}, spec().inputs()}, b{spec().type, {}, spec().inputs()};
  b.seed = 9;
  const Image ia = a.run(), ib = b.run();
  FRun a2 = a;
  EXPECT_EQ(max_abs_diff_f(ia, a2.run()), 0.f);
  if (spec().random)
    EXPECT_GT(mean_abs_diff(ia, ib), 1e-3) << "different seeds give the same output";
  else
    EXPECT_EQ(max_abs_diff_f(ia, ib), 0.f) << "a deterministic filter depends on the seed";
}

std::string name_of(const ::testing::TestParamInfo<size_t>& info) {
  return specs()[info.param].type;
}

INSTANTIATE_TEST_SUITE_P(Lib, LibFilter, ::testing::Range<size_t>(0, specs().size()), name_of);

// ---- analytic checks --------------------------------------------------------------------------

double total(const Image& img, int k = 0) {
  double s = 0;
  for (size_t i = 0; i < img.pixel_count(); ++i) s += img.data()[i * img.channels() + k];
  return s;
}

Image impulse(int n = kN) {
  return gray_image(n, n, [n](int x, int y) { return x == n / 2 && y == n / 2 ? 1.f : 0.f; });
}
Image constant(float v, int n = kN) {
  return gray_image(n, n, [v](int, int) { return v; });
}

TEST(LibFilterBlurHQ, ImpulseKeepsItsMassAndSpreadsSymmetrically) {
  for (bool quality : {false, true}) {
    FRun r{"blur_hq_grayscale", {{"Quality", B(quality)}}, {{"Source", impulse()}}};
    const Image out = r.run();
    EXPECT_NEAR(total(out), 1.0, 1e-4);
    // Every tap is a symmetric box, so the kernel is point-symmetric about the impulse.
    for (int dy = -8; dy <= 8; ++dy)
      for (int dx = -8; dx <= 8; ++dx)
        EXPECT_NEAR(*out.at(32 + dx, 32 + dy), *out.at(32 - dx, 32 - dy), 1e-6);
    // The chain spreads along the diagonals too, and falls off away from the centre.
    EXPECT_GT(*out.at(32 + 1, 32 + 1), 0.f);
    EXPECT_LT(*out.at(32 + 2, 32), *out.at(32 + 1, 32));
    EXPECT_LT(*out.at(32 + 1, 32), *out.at(32, 32));
  }
}

TEST(LibFilterBlurHQ, ConstantStaysConstantAndZeroPassesThrough) {
  FRun r{"blur_hq",
         {},
         {{"Source", color_image(kN, kN, [](int, int, int k) { return 0.2f * k + 0.1f; })}}};
  const Image out = r.run();
  for (size_t i = 0; i < out.pixel_count(); ++i)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(out.data()[4 * i + k], 0.2f * k + 0.1f, 1e-5);
  FRun z{"blur_hq_grayscale", {{"Intensity", F(0.f)}}, {{"Source", pattern_gray()}}};
  EXPECT_EQ(max_abs_diff_f(z.run(), pattern_gray()), 0.f);
}

TEST(LibFilterAnisotropic, FullAnisotropyBlursOnlyAlongTheAngle) {
  FRun r{"anisotropic_blur_grayscale", {{"Anisotropy", F(1.f)}}, {{"Source", impulse()}}};
  const Image out = r.run();
  EXPECT_NEAR(total(out), 1.0, 1e-4);
  // Angle 0 is horizontal: the impulse's column stays dark away from its row.
  for (int y = 0; y < kN; ++y)
    if (y != 32) EXPECT_LT(*out.at(32, y), 1e-5) << y;
  EXPECT_GT(*out.at(34, 32), 0.f);
  FRun v{"anisotropic_blur_grayscale",
         {{"Anisotropy", F(1.f)}, {"Angle", F(0.25f)}},
         {{"Source", impulse()}}};
  const Image vo = v.run();
  EXPECT_GT(*vo.at(32, 34), 0.f);
  EXPECT_LT(*vo.at(34, 32), 1e-5);
}

TEST(LibFilterHighpass, ConstantGivesHalfAndDetailIsKeptAroundHalf) {
  FRun r{"highpass_grayscale", {}, {{"Source", constant(0.8f)}}};
  const Image out = r.run();
  for (size_t i = 0; i < out.size(); ++i) EXPECT_NEAR(out.data()[i], 0.5f, 1e-5);
  // out - 0.5 is x minus its box average, so it averages to 0 over the image.
  FRun p{"highpass_grayscale", {}, {{"Source", pattern_gray()}}};
  EXPECT_NEAR(mean(p.run()), 0.5, 1e-3);
}

TEST(LibFilterHighpass, LuminanceHighpassKeepsColourDifferences) {
  // A constant colour becomes gray-centred: each channel shifted by 0.5 - luma.
  const Image in =
      color_image(kN, kN, [](int, int, int k) { return k == 3 ? 1.f : 0.3f + 0.2f * k; });
  FRun r{"luminance_highpass", {}, {{"Source", in}}};
  const Image out = r.run();
  const float luma = 0.2126f * 0.3f + 0.7152f * 0.5f + 0.0722f * 0.7f;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(out.at(5, 9)[k], 0.3f + 0.2f * k + 0.5f - luma, 1e-5);
  EXPECT_EQ(out.at(5, 9)[3], 1.f);
}

TEST(LibFilterSlopeBlur, FlatEffectOrZeroIntensityPassesThrough) {
  FRun flat{"slope_blur_grayscale", {}, {{"Source", pattern_gray()}, {"Effect", constant(0.4f)}}};
  EXPECT_LT(max_abs_diff_f(flat.run(), pattern_gray()), 1e-6f);
  FRun zero{"slope_blur_grayscale_2",
            {{"Intensity", F(0.f)}},
            {{"Source", pattern_gray()}, {"Effect", effect_map()}}};
  EXPECT_EQ(max_abs_diff_f(zero.run(), pattern_gray()), 0.f);
}

TEST(LibFilterSlopeBlur, MaxIsAboveBlurIsAboveMin) {
  const Inputs in{{"Source", pattern_gray()}, {"Effect", effect_map()}};
  FRun mx{"slope_blur_grayscale", {{"mode", I(5)}}, in},
      mn{"slope_blur_grayscale", {{"mode", I(6)}}, in},
      bl{"slope_blur_grayscale", {{"mode", I(7)}}, in};
  const Image a = mx.run(), b = bl.run(), c = mn.run();
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_GE(a.data()[i] + 1e-6f, b.data()[i]);
    EXPECT_GE(b.data()[i] + 1e-6f, c.data()[i]);
  }
  // The _2 graph stores blur as 0: the same result as the first graph's 7.
  FRun v2{"slope_blur_grayscale_2", {{"mode", I(0)}}, in};
  EXPECT_EQ(max_abs_diff_f(v2.run(), b), 0.f);
}

TEST(LibFilterSlopeBlur, OneSampleIsOneAtomicWarpStep) {
  // With a linear ramp in x as Effect (slope 1/64 per pixel) one step moves by Intensity / 256 x
  // 64^2 x 1/64 = 2.5 px at Intensity 10: a ramp source shifts by exactly that (away from the
  // wrap seam of the ramps).
  const Image ramp = gray_image(kN, kN, [](int x, int) { return x / 64.f; });
  FRun r{"slope_blur_grayscale", {{"Samples", I(1)}}, {{"Source", ramp}, {"Effect", ramp}}};
  const Image out = r.run();
  for (int x = 8; x < 56; ++x) EXPECT_NEAR(*out.at(x, 10), (x + 2.5f) / 64.f, 1e-5) << x;
}

// Slope Blur written out step by step: each step warps the previous one by the same bilinear
// taps (the Effect's backward differences times Intensity / Samples / 256 x N^2, wrapping), and
// the steps combine by their mean, max or min. The same float operations as the node, so the
// node must match it exactly however it orders its work (stored or recomputed taps, rows in
// any order, steps fused over bands of rows).
Image slope_blur_reference(const Image& src, const Image& effect, float intensity, int samples,
                           int mode) {
  const int w = src.width(), h = src.height(), nc = src.channels();
  const float kx = static_cast<float>(intensity / samples / 256.0 * w * w);
  const float ky = static_cast<float>(intensity / samples / 256.0 * h * h);
  const float inv = 1.f / static_cast<float>(samples);
  Image cur = src, acc = src, next = src;
  for (int s = 0; s < samples; ++s) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float g = *effect.at(x, y);
        const float fx = x + (g - *effect.at((x + w - 1) % w, y)) * kx;
        const float fy = y + (g - *effect.at(x, (y + h - 1) % h)) * ky;
        const float flx = std::floor(fx), fly = std::floor(fy);
        const float tx = fx - flx, ty = fy - fly;
        const int x0 = static_cast<int>(flx), y0 = static_cast<int>(fly);
        const int xa = ((x0 % w) + w) % w, ya = ((y0 % h) + h) % h;
        const int xb = (xa + 1) % w, yb = (ya + 1) % h;
        for (int k = 0; k < nc; ++k) {
          const float p00 = cur.at(xa, ya)[k], p10 = cur.at(xb, ya)[k];
          const float p01 = cur.at(xa, yb)[k], p11 = cur.at(xb, yb)[k];
          const float top = p00 + (p10 - p00) * tx;
          const float bot = p01 + (p11 - p01) * tx;
          const float v = top + (bot - top) * ty;
          next.at(x, y)[k] = v;
          float& a = acc.at(x, y)[k];
          const float t = s == 0      ? v
                          : mode == 5 ? std::max(a, v)
                          : mode == 6 ? std::min(a, v)
                                      : a + v;
          a = s + 1 == samples && mode == 7 ? t * inv : t;
        }
      }
    std::swap(cur, next);
  }
  return acc;
}

TEST(LibFilterSlopeBlur, EqualsTheStepByStepWarps) {
  // Smooth and noisy Effects (taps near the pixel or anywhere), square and not, gray and colour,
  // steps that reach across the wrap seam, every mode.
  const Image smooth = gray_image(128, 64, [](int x, int y) {
    return 0.5f + 0.3f * std::sin(kTau * (x / 128.f + 2 * y / 64.f)) +
           0.15f * std::sin(kTau * (5 * x / 128.f - 3 * y / 64.f));
  });
  const Image noisy = gray_image(128, 64, [](int x, int y) {
    return static_cast<float>((x * 7919 + y * 104729) % 1000) / 1000.f;
  });
  const Image gray = gray_image(128, 64, [](int x, int y) {
    return 0.5f + 0.4f * std::sin(kTau * x / 32.f) * std::cos(kTau * y / 16.f);
  });
  const Image color = color_image(128, 64, [](int x, int y, int k) {
    return k == 3 ? 0.5f + 0.5f * std::sin(kTau * y / 64.f)
                  : 0.5f + 0.4f * std::sin(kTau * (x + 9 * k) / 32.f) * std::cos(kTau * y / 16.f);
  });
  struct Case {
    const Image* effect;
    float intensity;
    int samples, mode;
  };
  const Case cases[] = {{&smooth, 10.f, 8, 7},  {&smooth, 3.f, 5, 5}, {&smooth, -6.f, 3, 6},
                        {&noisy, 10.f, 8, 7},   {&noisy, 0.5f, 4, 5}, {&smooth, 2.f, 1, 7},
                        {&smooth, 16.f, 32, 7}, {&noisy, 16.f, 2, 6}};
  for (const Case& t : cases)
    for (const Image* src : {&gray, &color}) {
      const char* type = src == &gray ? "slope_blur_grayscale" : "slope_blur";
      FRun r{type,
             {{"Intensity", F(t.intensity)}, {"Samples", I(t.samples)}, {"mode", I(t.mode)}},
             {{"Source", *src}, {"Effect", *t.effect}}};
      const Image out = r.run();
      const Image ref = slope_blur_reference(*src, *t.effect, t.intensity, t.samples, t.mode);
      EXPECT_EQ(max_abs_diff_f(out, ref), 0.f)
          << type << " intensity " << t.intensity << " samples " << t.samples << " mode " << t.mode
          << (t.effect == &noisy ? " noisy" : " smooth");
    }
  // Tall images with gentle slopes: every tap within a row or two of its pixel, except across
  // the wrap seam (what a schedule over bands of rows must get right).
  const Image gentle = gray_image(64, 512, [](int x, int y) {
    return 0.5f + 0.3f * std::sin(kTau * (x / 64.f + y / 512.f)) +
           0.1f * std::cos(kTau * (2 * x / 64.f - y / 256.f));
  });
  const Image tall = gray_image(64, 512, [](int x, int y) {
    return 0.5f + 0.4f * std::sin(kTau * x / 16.f) * std::cos(kTau * y / 8.f);
  });
  const Image tall_color = color_image(64, 512, [](int x, int y, int k) {
    return k == 3 ? 1.f
                  : 0.5f + 0.4f * std::sin(kTau * (x + 5 * k) / 16.f) * std::cos(kTau * y / 8.f);
  });
  const Case gentle_cases[] = {{&gentle, 0.5f, 8, 7}, {&gentle, -1.f, 5, 5}, {&gentle, 2.f, 7, 6},
                               {&gentle, 0.2f, 2, 7}, {&gentle, 1.f, 3, 7},  {&gentle, 4.f, 9, 7},
                               {&gentle, 0.5f, 64, 7}};
  for (const Case& t : gentle_cases)
    for (const Image* src : {&tall, &tall_color}) {
      const char* type = src == &tall ? "slope_blur_grayscale" : "slope_blur";
      FRun r{type,
             {{"Intensity", F(t.intensity)}, {"Samples", I(t.samples)}, {"mode", I(t.mode)}},
             {{"Source", *src}, {"Effect", *t.effect}}};
      const Image ref = slope_blur_reference(*src, *t.effect, t.intensity, t.samples, t.mode);
      EXPECT_EQ(max_abs_diff_f(r.run(), ref), 0.f)
          << type << " intensity " << t.intensity << " samples " << t.samples << " mode " << t.mode;
    }
}

TEST(LibFilterNonUniform, BlackEffectIsSharpWhiteEffectBlurs) {
  FRun black{
      "non_uniform_blur_grayscale", {}, {{"Source", pattern_gray()}, {"Effect", constant(0.f)}}};
  EXPECT_LT(max_abs_diff_f(black.run(), pattern_gray()), 1e-6f);
  FRun white{"non_uniform_blur_grayscale", {}, {{"Source", impulse()}, {"Effect", constant(1.f)}}};
  const Image out = white.run();
  EXPECT_NEAR(total(out), 1.0, 1e-4);  // a mean of taps keeps the mass
  EXPECT_LT(*out.at(32, 32), 0.2f);
}

TEST(LibFilterHeightToNormal, RampGivesThePhysicalSlope) {
  // Height ramp of 1/64 per pixel in x (inside the tile): slope = 1/64 x depth / (size / 64).
  const Image ramp = gray_image(kN, kN, [](int x, int) { return x / 64.f; });
  FRun r{"height_to_normal_world_units_2",
         {{"surface_size", F(100.f)}, {"height_depth", F(50.f)}, {"normal_format", I(0)}},
         {{"input", ramp}}};
  const Image out = r.run();
  const float g = -0.5f;  // (h(x-1) - h(x)) x depth / size x N = -1/64 x 0.5 x 64
  const float inv = 1.f / std::sqrt(g * g + 1.f);
  EXPECT_NEAR(out.at(20, 5)[0], 0.5f * g * inv + 0.5f, 1e-5);
  EXPECT_NEAR(out.at(20, 5)[1], 0.5f, 1e-6);
  EXPECT_NEAR(out.at(20, 5)[2], 0.5f * inv + 0.5f, 1e-5);
  // Sobel sampling of a ramp gives the same slope (centred difference of a linear function).
  r.params["sampling"] = I(1);
  EXPECT_NEAR(r.run().at(20, 5)[0], 0.5f * g * inv + 0.5f, 1e-5);
  // OpenGL flips green: a ramp in y.
  const Image ry = gray_image(kN, kN, [](int, int y) { return y / 64.f; });
  FRun dx{"height_to_normal_world_units_2", {{"normal_format", I(0)}}, {{"input", ry}}};
  FRun gl{"height_to_normal_world_units_2", {{"normal_format", I(1)}}, {{"input", ry}}};
  EXPECT_NEAR(dx.run().at(7, 20)[1] - 0.5f, -(gl.run().at(7, 20)[1] - 0.5f), 1e-6);
}

TEST(LibFilterHbao, FlatIsWhiteAndAPitIsDark) {
  FRun flat{"hbao", {}, {{"input", constant(0.3f)}}};
  const Image f = flat.run();
  for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(f.data()[i], 1.f, 1e-6);
  FRun pit{"hbao", {}, {{"input", gray_image(kN, kN, [](int x, int y) {
                           const float dx = x - 32.f, dy = y - 32.f;
                           return dx * dx + dy * dy < 36.f ? 0.f : 1.f;
                         })}}};
  const Image p = pit.run();
  EXPECT_LT(*p.at(32, 32), 0.5f);             // the bottom of the pit is occluded
  EXPECT_NEAR(*p.at(5, 5), 1.f, 1e-6);        // the plateau sees the open sky
  EXPECT_NEAR(*p.at(32 + 8, 32), 1.f, 1e-6);  // nothing rises above the rim
}

TEST(LibFilterAo2, FlatIsWhite) {
  FRun flat{"ambient_occlusion_2", {}, {{"Source", constant(0.6f)}}};
  const Image f = flat.run();
  for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(f.data()[i], 1.f, 1e-5);
}

Image flat_normal() {
  return color_image(kN, kN, [](int, int, int k) { return k < 2 ? 0.5f : 1.f; });
}

TEST(LibFilterCurvature, FlatIsHalfAndADomeIsConvex) {
  for (const char* type : {"curvature", "curvature_sobel", "curvature_smooth"}) {
    const std::string slot = std::string(type) == "curvature"         ? "Input"
                             : std::string(type) == "curvature_sobel" ? "normal"
                                                                      : "input";
    FRun f{type, {}, {{slot, flat_normal()}}};
    const Image out = f.run();
    for (size_t i = 0; i < out.size(); ++i) ASSERT_NEAR(out.data()[i], 0.5f, 1e-6) << type;
    // A dome: normals pointing away from the centre (DirectX, +y down).
    const Image dome = color_image(kN, kN, [](int x, int y, int k) {
      const float dx = (x - 31.5f) / 20.f, dy = (y - 31.5f) / 20.f;
      const float r2 = std::min(dx * dx + dy * dy, 0.99f);
      const float z = std::sqrt(1.f - r2);
      const float c[4] = {0.5f * dx + 0.5f, 0.5f * dy + 0.5f, 0.5f * z + 0.5f, 1.f};
      return c[k];
    });
    FRun d{type, {}, {{slot, dome}}};
    const Image od = d.run();
    EXPECT_GT(*od.at(31, 31), 0.5f) << type;
    // In OpenGL the same picture reads as a saddle in y: less convex.
    d.params[std::string(type) == "curvature_sobel" ? "input_normal_type" : "normal_format"] = I(1);
    EXPECT_LT(*d.run().at(31, 31), *od.at(31, 31)) << type;
  }
}

TEST(LibFilterFacingNormal, FlatIsOneAndTiltedIsCosine) {
  FRun f{"facing_normal", {}, {{"Normal", flat_normal()}}};
  EXPECT_NEAR(*f.run().at(3, 3), 1.f, 1e-6);
  // A normal tilted by 60 degrees in x: z = cos 60 = 0.5.
  const Image t = color_image(kN, kN, [](int, int, int k) {
    const float c[4] = {0.5f * std::sin(kTau / 6) + 0.5f, 0.5f, 0.5f * std::cos(kTau / 6) + 0.5f,
                        1.f};
    return c[k];
  });
  FRun r{"facing_normal", {}, {{"Normal", t}}};
  EXPECT_NEAR(*r.run().at(3, 3), 0.5f, 1e-5);
}

TEST(LibFilterEdgeDetect, FlatHasNoEdgesAndAStepHasOne) {
  FRun flat{"edge_detect", {}, {{"input", constant(0.5f)}}};
  EXPECT_EQ(mean(flat.run()), 0.0);
  FRun inv{"edge_detect", {{"invert", B(true)}}, {{"input", constant(0.5f)}}};
  EXPECT_EQ(mean(inv.run()), 1.0);
  // Vertical stripes: edges at the steps, none in the middle of a stripe.
  const Image stripes = gray_image(kN, kN, [](int x, int) { return (x / 16) % 2 ? 1.f : 0.f; });
  FRun r{"edge_detect", {}, {{"input", stripes}}};
  const Image out = r.run();
  EXPECT_EQ(*out.at(16, 5), 1.f);
  EXPECT_EQ(*out.at(8, 5), 0.f);
}

TEST(LibFilterShadows, ShadowFallsAwayFromTheLightAndNotOnTheShape) {
  // Light from angle 0 (the right): the shadow falls to the left of the disc.
  FRun r{"shadows",
         {{"light_angle", F(0.f)}, {"edge_softness", F(0.f)}, {"shadow_distance", F(0.1f)}},
         {{"Input", disc_mask()}}};
  const Image out = r.run();
  const Image m = disc_mask();
  for (size_t i = 0; i < out.size(); ++i)
    if (m.data()[i] >= 1.f) EXPECT_EQ(out.data()[i], 0.f);
  // Disc of radius 9.6 centred at (16, 16): just left of it is in shadow, just right is not.
  EXPECT_GT(*out.at(16 - 11, 16), 0.5f);
  EXPECT_EQ(*out.at(16 + 11, 16), 0.f);
}

TEST(LibFilterBevel, InwardBevelRisesFromTheEdgeToAPlateau) {
  FRun r{"bevel", {{"distance", F(1.f)}}, {{"input", disc_mask()}}};  // 6.4 px wide
  const Image hgt = r.run(0);
  EXPECT_EQ(*hgt.at(0, 0), 0.f);    // outside
  EXPECT_EQ(*hgt.at(16, 16), 1.f);  // the disc centre is 9.6 px from the edge
  const float mid = *hgt.at(16 + 6, 16);
  EXPECT_GT(mid, 0.f);
  EXPECT_LT(mid, 1.f);
  // The normal tilts away from the centre on the slope (DirectX: red > 0.5 on the right).
  FRun n{"bevel", {{"distance", F(1.f)}}, {{"input", disc_mask()}}};
  EXPECT_GT(n.run(1).at(16 + 6, 16)[0], 0.5f);
}

TEST(LibFilterShapeEffects, OpacityZeroLeavesTheShapeAndAnEmptyMask) {
  for (const char* type : {"shape_glow_color", "shape_drop_shadow_color"}) {
    FRun r{
        type, {{"opacity", F(0.f)}, {"pre_multiply_output", B(true)}}, {{"input", disc_shape()}}};
    const Image out = r.run(0), mask = r.run(1);
    EXPECT_LT(max_abs_diff_f(out, disc_shape()), 1e-5f) << type;
    EXPECT_EQ(mean(mask), 0.0) << type;
  }
}

TEST(LibFilterEmbossGloss, FlatHeightLeavesTheSource) {
  FRun r{"emboss_with_gloss", {}, {{"Source", pattern_color()}, {"Height", constant(0.5f)}}};
  EXPECT_LT(max_abs_diff_f(r.run(), pattern_color()), 1e-6f);
}

// The Flood Fill map of the test tiles, computed by the node itself.
Inputs flood_input() {
  static const Image map = [] {
    FRun r{"flood_fill", {}, {{"mask", tiles()}}};
    return r.run();
  }();
  return {{"input", map}};
}

TEST(LibFilterFloodFill, EncodesEachCellsBoundingBox) {
  FRun r{"flood_fill", {}, {{"mask", tiles()}}};
  const Image out = r.run();
  // Bricks are 32 x 16 px with 2 px gaps: the white part is 30 x 14 px. Row 0 bricks start at
  // x = 2, y = 2; pixel (2, 2) is the box's first pixel.
  const float* p = out.at(2, 2);
  EXPECT_NEAR(p[0], 0.5f / 30.f, 1e-6);
  EXPECT_NEAR(p[1], 0.5f / 14.f, 1e-6);
  EXPECT_NEAR(p[2], 30.f / 64.f, 1e-6);
  EXPECT_NEAR(p[3], 14.f / 64.f, 1e-6);
  EXPECT_EQ(out.at(0, 0)[2], 0.f);  // gaps are background
  // Row 1 is offset by 16 px: its brick crosses the right border and is one cell.
  const float* a = out.at(60, 20);
  const float* b = out.at(3, 20);
  EXPECT_NEAR(a[2], 30.f / 64.f, 1e-6);
  EXPECT_NEAR(b[0] - a[0], 7.f / 30.f, 1e-6);
}

TEST(LibFilterFloodFill, RandomValuesAreConstantPerCellAndDifferBetweenCells) {
  FRun r{"flood_fill_to_random_grayscale", {}, flood_input()};
  const Image out = r.run();
  EXPECT_EQ(*out.at(3, 3), *out.at(30, 14));   // same brick
  EXPECT_EQ(*out.at(60, 20), *out.at(3, 20));  // same brick across the border
  EXPECT_NE(*out.at(3, 3), *out.at(40, 3));    // next brick
  EXPECT_EQ(*out.at(0, 0), 0.f);
  FRun pos{"flood_fill_to_position", {}, flood_input()};
  const Image po = pos.run();
  EXPECT_NEAR(po.at(5, 5)[0], 17.f / 64.f, 1e-5);  // box x 2..31: centre 17
  EXPECT_NEAR(po.at(5, 5)[1], 9.f / 64.f, 1e-5);   // box y 2..15: centre 9
  FRun size{"flood_fill_to_bbox_size", {{"output_mode", I(2)}}, flood_input()};
  EXPECT_NEAR(*size.run().at(5, 5), 14.f / 64.f, 1e-6);
}

// ---- bad parameters ---------------------------------------------------------------------------

TEST(LibFilterErrors, BadParametersAreUserErrorsNamingTheField) {
  struct Bad {
    const char* type;
    const char* param;
    Value value;
    Inputs inputs;
  };
  const Inputs ge{{"Source", pattern_gray()}, {"Effect", effect_map()}};
  const std::vector<Bad> bad = {
      {"blur_hq_grayscale", "Intensity", F(-1.f), src_gray()},
      {"blur_hq_grayscale", "Intensity", F(NAN), src_gray()},
      {"highpass", "Radius", F(-2.f), src_color()},
      {"slope_blur_grayscale", "Samples", I(0), ge},
      {"slope_blur_grayscale", "mode", I(3), ge},
      {"slope_blur_grayscale_2", "mode", I(7), ge},
      {"non_uniform_blur_grayscale", "Blades", I(0), ge},
      {"non_uniform_blur_grayscale", "Samples", I(1000), ge},
      {"height_to_normal_world_units_2", "surface_size", F(0.f), {{"input", height_map()}}},
      {"hbao", "samples", I(0), {{"input", height_map()}}},
      {"ambient_occlusion_2", "levels", F3(0.8f, 0.5f, 0.2f), {{"Source", height_map()}}},
  };
  for (const Bad& b : bad) {
    FRun r{b.type, {{b.param, b.value}}, b.inputs};
    r.run(0, false);
    const std::string text = to_string(r.result.diagnostics);
    EXPECT_FALSE(r.result.ok()) << b.type << " " << b.param;
    EXPECT_NE(text.find(b.param), std::string::npos) << b.type << ": " << text;
  }
}

// ---- corpus binding ---------------------------------------------------------------------------

TEST(LibFilterCorpus, InstancesBindToTheCatalog) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(MM_SHARED_DIR) / "corpus" / "sbs";
  if (!fs::exists(dir)) GTEST_SKIP() << "no corpus";
  std::vector<std::string> mine;
  for (const Spec& s : specs()) mine.push_back(s.type);
  std::map<std::string, int> bound;
  std::vector<std::string> custom, unread;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".sbs") continue;
    Package p;
    try {
      p = read_sbs_file(e.path());
    } catch (const UserError& err) {
      unread.push_back(e.path().filename().string() + ": " + err.what());
      continue;
    }
    for (const Graph& g : p.graphs)
      for (const Node& n : g.nodes)
        for (const std::string& m : mine) {
          if (n.type == m && !n.custom_def) ++bound[m];
          const std::string suffix = "/" + m;
          if (n.custom_def && n.type.size() > suffix.size() &&
              n.type.compare(n.type.size() - suffix.size(), suffix.size(), suffix) == 0)
            custom.push_back(e.path().filename().string() + ": " + n.type);
        }
  }
  // Counted from the corpus (library graph identifiers of these nodes).
  EXPECT_GE(bound["blur_hq_grayscale"], 12);
  EXPECT_GE(bound["blur_hq"], 3);
  EXPECT_GE(bound["hbao"], 4);
  EXPECT_GE(bound["height_to_normal_world_units_2"], 3);
  EXPECT_GE(bound["slope_blur_grayscale_2"], 2);
  EXPECT_GE(bound["non_uniform_blur_grayscale"], 2);
  EXPECT_TRUE(unread.empty()) << unread.size() << " unread, first " << unread[0];
  EXPECT_TRUE(custom.empty()) << custom.size() << " unbound, first "
                              << (custom.empty() ? "" : custom[0]);
}

}  // namespace
}  // namespace mm::test::libfilt
