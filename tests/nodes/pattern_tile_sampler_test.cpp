// Tile Sampler (gray and colour, pattern_tile_sampler.cpp) and the weaves: the per-generator
// property table (golden at the defaults, every parameter changes the output, range, seams, seeds,
// thread count) and analytic checks of what each node means; Edge Detect on a tile input.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "nodes/lib_test_util.h"
#include "support/golden.h"
#include "support/one_node.h"
#include "support/test_images.h"
#include "support/values.h"

namespace mm::test::libgen {
namespace {

using Params = std::map<std::string, Value>;

// Runs `type` with params and input images (slot -> image) at 2^size_log2.
Image run_node(const std::string& type, Params params = {}, std::map<std::string, Image> in = {},
               int size_log2 = 7, uint32_t seed = 0, ThreadPool* pool = nullptr) {
  OneNodeGraph one;
  one.type = type;
  one.params = std::move(params);
  one.inputs = std::move(in);
  one.size_log2 = size_log2;
  one.size_from_inputs = false;
  one.seed = seed;
  one.pool = pool;
  return one.output(one.evaluate(), true);
}

double mean_diff_any(const Image& a, const Image& b) {
  return mean_abs_diff(a, b);
}

struct Sweep {
  Params baseline;
  Params changed;
  std::map<std::string, Image> inputs = {};
};

struct Spec {
  const char* type;
  int channels;
  bool sampler;          // has global_offset (exact shift seam test) instead of a smooth field
  bool random;           // the seed matters under random_params
  Params random_params;  // parameters under which the seed matters
  std::vector<Sweep> sweeps;
};

Image noise_map(int n, float phase) {
  // A smooth periodic map (seamless), varied enough to give every tile its own value.
  return gray_image(n, n, [=](int x, int y) {
    const float u = (x + 0.5f) / n, v = (y + 0.5f) / n;
    return 0.5f + 0.25f * std::sin(6.2831853f * (2 * u + phase)) +
           0.25f * std::cos(6.2831853f * (3 * v - phase));
  });
}
Image vector_map(int n) {
  return color_image(n, n, [=](int x, int y, int k) {
    const float u = (x + 0.5f) / n, v = (y + 0.5f) / n;
    if (k == 0) return 0.5f + 0.4f * std::cos(6.2831853f * v);
    if (k == 1) return 0.5f + 0.4f * std::sin(6.2831853f * u);
    return k == 3 ? 1.f : 0.f;
  });
}
Image disc_image(int n, int channels) {
  Image img(n, n, channels);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float dx = (x + 0.5f) / n - 0.5f, dy = (y + 0.5f) / n - 0.5f;
      const float in = dx * dx + dy * dy < 0.16f ? 1.f : 0.f;
      float* p = img.at(x, y);
      if (channels == 1)
        p[0] = in;
      else
        p[0] = in, p[1] = 0.5f * in, p[2] = 0.2f, p[3] = in;
    }
  return img;
}

std::vector<Sweep> sampler_sweeps(bool color) {
  const int n = 64;
  std::vector<Sweep> s = {
      {{}, {{"x_amount", I(5)}}},
      {{}, {{"y_amount", I(7)}}},
      {{}, {{"pattern", I(3)}}},
      {{{"pattern", I(9)}}, {{"pattern_specific", F(0.6f)}}},
      {{{"pattern", I(9)}}, {{"pattern_specific_random", F(0.8f)}}},
      {{{"pattern", I(10)}}, {{"pattern_rotation", I(1)}}},
      {{{"pattern", I(10)}}, {{"pattern_rotation_random", F(0.7f)}}},
      {{{"pattern", I(10)}}, {{"pattern_symmetry_random", F(0.7f)}}},
      {{{"pattern", I(10)}, {"pattern_symmetry_random", F(0.7f)}},
       {{"pattern_symmetry_random_mode", I(2)}}},
      {{{"size", F2(0.5f, 0.7f)}}, {{"size_mode", I(0)}}},
      {{{"x_amount", I(4)}}, {{"size_mode", I(2)}}},
      {{{"size_mode", I(3)}}, {{"size_absolute", F2(0.03f, 0.05f)}}},
      {{{"size_mode", I(4)}}, {{"size_pixel", F2(4.f, 3.f)}}},
      {{}, {{"size", F2(0.5f, 1.f)}}},
      {{}, {{"size_random", F2(0.6f, 0.f)}}},
      {{}, {{"scale", F(0.5f)}}},
      {{}, {{"scale_random", F(0.6f)}}},
      {{}, {{"scale_map_multiplier", F(1.f)}}, {{"scale_map_input", noise_map(n, 0.1f)}}},
      {{{"scale_vector_map_multiplier", F(1.f)}},
       {{"scale_parametrization_affect", I(1)}},
       {{"vector_map_input", vector_map(n)}}},
      {{}, {{"scale_vector_map_multiplier", F(1.f)}}, {{"vector_map_input", vector_map(n)}}},
      {{}, {{"position_random", F(2.f)}}},
      {{}, {{"offset", F(0.5f)}}},
      {{{"offset", F(0.25f)}}, {{"offset_type", I(1)}}},
      {{}, {{"global_offset", F2(0.02f, 0.f)}}},
      {{{"displacement_map_intensity", F(0.05f)}},
       {{"displacement_angle", F(0.25f)}},
       {{"displacement_map_input", noise_map(n, 0.3f)}}},
      {{},
       {{"displacement_map_intensity", F(0.05f)}},
       {{"displacement_map_input", noise_map(n, 0.3f)}}},
      {{}, {{"vector_map_displacement", F(0.05f)}}, {{"vector_map_input", vector_map(n)}}},
      {{}, {{"rotation", F(0.1f)}}},
      {{}, {{"rotation_random", F(0.2f)}}},
      {{}, {{"rotation_map_multiplier", F(0.3f)}}, {{"rotation_map_input", noise_map(n, 0.6f)}}},
      {{}, {{"rotation_vector_map_multiplier", F(1.f)}}, {{"vector_map_input", vector_map(n)}}},
      {{}, {{"mask_map_threshold", F(0.5f)}}, {{"mask_map_input", noise_map(n, 0.2f)}}},
      {{{"mask_map_threshold", F(0.5f)}},
       {{"mask_map_invert", B(true)}},
       {{"mask_map_input", noise_map(n, 0.2f)}}},
      {{{"mask_map_threshold", F(0.5f)}},
       {{"mask_map_sampling_technique", I(1)}},
       {{"mask_map_input", noise_map(n, 0.2f)}}},
      {{}, {{"mask_random", F(0.5f)}}},
      {{{"mask_random", F(0.3f)}}, {{"mask_invert", B(true)}}},
      {{{"color", color ? F4(0.7f, 0.7f, 0.7f, 1.f) : F(0.7f)}}, {{"blending_mode", I(0)}}},
      {{}, {{"color_random", F(0.8f)}}},
      {{{"color_parametrization_multiplier", F(1.f)}}, {{"color_parametrization_mode", I(2)}}},
      {{{"color_parametrization_mode", I(3)}}, {{"color_parametrization_multiplier", F(1.f)}}},
      {{{"pattern", I(1)}}, {{"pattern_input_number", I(2)}}},
      {{{"pattern", I(1)}, {"pattern_input_number", I(2)}}, {{"pattern_input_distribution", I(1)}}},
      {{{"pattern", I(1)}, {"x_amount", I(3)}}, {{"pattern_input_filtering", I(2)}}},
  };
  // Pattern-input sweeps need the inputs connected on both sides.
  const int ch = color ? 4 : 1;
  for (Sweep& sw : s)
    if (sw.baseline.count("pattern") && sw.baseline.at("pattern") == I(1)) {
      sw.inputs["pattern_input"] = disc_image(n, ch);
      Image sq(n, n, ch);
      for (size_t i = 0; i < sq.size(); ++i) sq.data()[i] = 1.f;
      sw.inputs["pattern_input_2"] = sq;
    }
  if (color) {
    s.push_back({{}, {{"color", F4(1.f, 0.2f, 0.1f, 1.f)}}});
    s.push_back({{}, {{"background_color", F4(0.2f, 0.3f, 0.9f, 1.f)}}});
    s.push_back(
        {{{"color_parametrization_multiplier", F(1.f)}}, {{"color_parametrization_mode", I(5)}}});
    s.push_back(
        {{{"color_parametrization_multiplier", F(1.f)}, {"color_parametrization_mode", I(2)}},
         {{"color_parametrization_affect", I(2)}}});
    s.push_back(
        {{{"scale", F(2.f)}, {"color_random", F(1.f)}}, {{"reverse_rendering_order", B(true)}}});
  } else {
    s.push_back({{}, {{"color", F(0.4f)}}});
    s.push_back({{{"x_amount", I(4)}}, {{"background_color", F(0.3f)}}});
    s.push_back({{}, {{"global_opacity", F(0.5f)}}});
  }
  return s;
}

const std::vector<Spec>& specs() {
  static const std::vector<Spec> s = {
      {"tile_sampler",
       1,
       true,
       true,
       {{"scale_random", F(0.5f)}, {"rotation_random", F(0.2f)}},
       sampler_sweeps(false)},
      {"tile_sampler_color",
       4,
       true,
       true,
       {{"color_random", F(1.f)}, {"position_random", F(1.f)}},
       sampler_sweeps(true)},
      {"weave_1",
       1,
       false,
       false,
       {},
       {{{}, {{"Tiling", I(3)}}}, {{}, {{"Rotate_45_Degrees", B(true)}}}}},
      {"weave_2",
       1,
       false,
       true,
       {{"Disorder", F(50.f)}},
       {{{}, {{"Tiling", I(3)}}},
        {{}, {{"Disorder", F(50.f)}}},
        {{}, {{"Rotate_45_Degrees", B(true)}}}}},
      {"weave_generator",
       1,
       false,
       false,
       {},
       {{{}, {{"tile_x", I(3)}}},
        {{}, {{"tile_y", I(6)}}},
        {{}, {{"shape", F(1.f)}}},
        {{}, {{"weave", I(5)}}},
        {{}, {{"gap", F2(0.4f, 0.1f)}}},
        {{}, {{"gap", F2(0.1f, 0.4f)}}}}},
  };
  return s;
}

class LibGen3 : public ::testing::TestWithParam<size_t> {
 protected:
  const Spec& spec() const { return specs()[GetParam()]; }
};

TEST_P(LibGen3, GoldenAtDefaults) {
  Image img = run_node(spec().type);
  ASSERT_EQ(img.width(), 128);
  ASSERT_EQ(img.channels(), spec().channels);
  expect_golden(std::string("lib/") + spec().type, img);
}

TEST_P(LibGen3, EveryParameterChangesTheOutputAndStaysInRange) {
  for (const Sweep& s : spec().sweeps) {
    Params changed = s.baseline;
    for (const auto& [k, v] : s.changed) changed[k] = v;
    Image a = run_node(spec().type, s.baseline, s.inputs, 6);
    Image b = run_node(spec().type, changed, s.inputs, 6);
    EXPECT_GT(mean_diff_any(a, b), 1e-3)
        << spec().type << ": " << s.changed.begin()->first << " does not change the output";
    EXPECT_TRUE(all_in_unit_range(b)) << spec().type << " " << s.changed.begin()->first;
  }
}

TEST_P(LibGen3, SeamlessUnderAnyGlobalOffset) {
  if (!spec().sampler) {
    // Continuous periodic fields: the step across the border is like any step inside.
    for (const Params& p : {Params{}, spec().random_params}) {
      Image img = run_node(spec().type, p);
      const double inside = interior_gradient(img), border = border_gradient(img);
      EXPECT_GT(inside, 0.0);
      EXPECT_LE(border, 2.0 * inside + 1e-4)
          << spec().type << " inside " << inside << " border " << border;
    }
    return;
  }
  // Moving every tile by a whole number of pixels moves the image by as many pixels, with
  // wrap-around: no tile is cut at the border.
  Params p = spec().random_params;
  Image a = run_node(spec().type, p);
  p["global_offset"] = F2(-5.f / 128.f, 3.f / 128.f);
  p["position_random"] = spec().random_params.count("position_random")
                             ? spec().random_params.at("position_random")
                             : F(0.f);
  Image b = run_node(spec().type, p);
  Image shifted = shift_wrap(a, -5, 3);
  EXPECT_LT(max_abs_diff_f(shifted, b), 1e-4f);
}

TEST_P(LibGen3, Seeded) {
  const Params& p = spec().random_params;
  Image a = run_node(spec().type, p, {}, 7, 0), a2 = run_node(spec().type, p, {}, 7, 0);
  Image b = run_node(spec().type, p, {}, 7, 7);
  EXPECT_EQ(max_abs_diff_f(a, a2), 0.f);
  if (spec().random)
    EXPECT_GT(mean_abs_diff(a, b), 0.005);
  else
    EXPECT_EQ(max_abs_diff_f(a, b), 0.f);
  // Nothing is random at the defaults.
  EXPECT_EQ(
      max_abs_diff_f(run_node(spec().type, {}, {}, 6, 0), run_node(spec().type, {}, {}, 6, 9)),
      0.f);
}

TEST_P(LibGen3, SameOutputForAnyThreadCount) {
  ThreadPool one(1), three(3);
  Image a = run_node(spec().type, spec().random_params, {}, 7, 5, &one);
  Image b = run_node(spec().type, spec().random_params, {}, 7, 5, &three);
  EXPECT_TRUE(a == b);
}

std::string name_of(const ::testing::TestParamInfo<size_t>& info) {
  return specs()[info.param].type;
}

INSTANTIATE_TEST_SUITE_P(Lib, LibGen3, ::testing::Range<size_t>(0, specs().size()), name_of);

TEST(LibGen3, BadParametersAreUserErrorsNamingTheField) {
  struct Bad {
    const char* type;
    const char* param;
    Value value;
  };
  const Bad bad[] = {{"tile_sampler", "x_amount", I(0)},
                     {"tile_sampler", "pattern", I(40)},
                     {"tile_sampler", "offset_type", I(7)},
                     {"tile_sampler", "scale", F(std::nanf(""))},
                     {"tile_sampler_color", "blending_mode", I(3)},
                     {"tile_sampler_color", "y_amount", I(5000)},
                     {"weave_1", "Tiling", I(0)},
                     {"weave_2", "Disorder", F(std::nanf(""))},
                     {"weave_generator", "weave", I(0)},
                     {"weave_generator", "tile_x", I(-2)},
                     {"edge_detect", "edge_width", F(-1.f)}};
  for (const Bad& b : bad) {
    OneNodeGraph one;
    one.type = b.type;
    one.params[b.param] = b.value;
    one.size_log2 = 6;
    const EvalResult r = one.evaluate();
    EXPECT_FALSE(r.ok()) << b.type << " " << b.param;
    const std::string text = to_string(r.diagnostics);
    EXPECT_NE(text.find(b.param), std::string::npos) << b.type << ": " << text;
  }
}

// ---------------------------------------------------------------------------------------------
// Tile Sampler: analytic checks.

TEST(LibTileSampler, DefaultsAreSixteenSquaresPerSideAtEightyPercent) {
  // 128 px, 16 cells of 8 px, squares of 6.4 px centred in each cell: coverage 0.64 exactly
  // (antialiased edges keep the area), centre pixels white, cell corners 0.3 px outside.
  Image img = run_node("tile_sampler");
  EXPECT_NEAR(mean(img), 0.64, 0.01);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      EXPECT_FLOAT_EQ(*img.at(8 * i + 4, 8 * j + 4), 1.f);
      EXPECT_NEAR(*img.at(8 * i, 8 * j), 0.2f, 1e-5);  // 0.3 px outside the edge
    }
}

TEST(LibTileSampler, ScaleMapScalesEachTile) {
  // A uniform scale map of 0.5 blended in fully halves every side: coverage / 4 (at 256 px,
  // where the antialiased corners of the small squares add little area).
  Image half = gray_image(64, 64, [](int, int) { return 0.5f; });
  Image img =
      run_node("tile_sampler", {{"scale_map_multiplier", F(1.f)}}, {{"scale_map_input", half}}, 8);
  EXPECT_NEAR(mean(img), 0.16, 0.01);
  // Half-way blended: scale lerp(1, 0.5, 0.5) = 0.75, coverage (0.8 * 0.75)^2.
  Image mid =
      run_node("tile_sampler", {{"scale_map_multiplier", F(0.5f)}}, {{"scale_map_input", half}}, 8);
  EXPECT_NEAR(mean(mid), 0.36, 0.01);
}

TEST(LibTileSampler, MaskMapHidesTilesWhereItIsLow) {
  // Left half of the mask black: the 8 left columns of tiles vanish, the right ones stay.
  Image mask = gray_image(128, 128, [](int x, int) { return x < 64 ? 0.f : 1.f; });
  Image img =
      run_node("tile_sampler", {{"mask_map_threshold", F(0.5f)}}, {{"mask_map_input", mask}});
  double left = 0, right = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) (x < 64 ? left : right) += *img.at(x, y);
  EXPECT_EQ(left, 0.0);
  EXPECT_NEAR(right / (64 * 128), 0.64, 0.01);
  Image inv =
      run_node("tile_sampler", {{"mask_map_threshold", F(0.5f)}, {"mask_map_invert", B(true)}},
               {{"mask_map_input", mask}});
  EXPECT_FLOAT_EQ(*inv.at(4, 4), 1.f);
  EXPECT_FLOAT_EQ(*inv.at(68, 4), 0.f);
}

TEST(LibTileSampler, RandomMaskHidesThatFraction) {
  Image img = run_node("tile_sampler",
                       {{"mask_random", F(0.25f)}, {"x_amount", I(32)}, {"y_amount", I(32)}});
  // 32 x 32 tiles of 4 px at 80 %: coverage 0.64 x (1 - 0.25), within the sampling noise.
  EXPECT_NEAR(mean(img), 0.64 * 0.75, 0.04);
}

TEST(LibTileSampler, AltOffsetShiftsEveryOtherRowByHalfACell) {
  Image img = run_node("tile_sampler", {{"offset", F(0.5f)}});
  // Row 0 unchanged, row 1 moved by 4 px: its tiles are centred on the cell borders, so the
  // pixel at a cell centre is 0.3 px outside a tile edge (antialiased coverage 0.2).
  EXPECT_FLOAT_EQ(*img.at(4, 4), 1.f);
  EXPECT_NEAR(*img.at(4, 12), 0.2f, 1e-5);
  EXPECT_FLOAT_EQ(*img.at(8, 12), 1.f);
  Image col = run_node("tile_sampler", {{"offset", F(0.5f)}, {"offset_type", I(1)}});
  EXPECT_NEAR(*col.at(12, 4), 0.2f, 1e-5);
  EXPECT_FLOAT_EQ(*col.at(12, 8), 1.f);
}

TEST(LibTileSampler, ColorParametrizationByColumnIsARamp) {
  Image img = run_node("tile_sampler", {{"color_parametrization_mode", I(3)},
                                        {"color_parametrization_multiplier", F(1.f)}});
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(*img.at(8 * i + 4, 20), i / 15.f, 1e-5) << i;
}

TEST(LibTileSampler, AddSubAddsAroundTheBackground) {
  // color 0.25 subtracts 2 x 0.25 - 1 = -0.5 of the pattern from a 0.8 background.
  Image img =
      run_node("tile_sampler",
               {{"blending_mode", I(0)}, {"color", F(0.25f)}, {"background_color", F(0.8f)}});
  EXPECT_NEAR(*img.at(4, 4), 0.3f, 1e-5);
  EXPECT_NEAR(*img.at(0, 0), 0.8f - 0.5f * 0.2f, 1e-5);  // corner pixel: coverage 0.2
}

TEST(LibTileSampler, PatternInputsAreStampedAndCycled) {
  Image disc = disc_image(64, 1);
  Image white = gray_image(64, 64, [](int, int) { return 1.f; });
  Image img = run_node("tile_sampler",
                       {{"pattern", I(1)},
                        {"x_amount", I(2)},
                        {"y_amount", I(2)},
                        {"scale", F(1.f)},
                        {"pattern_input_number", I(2)},
                        {"pattern_input_distribution", I(1)}},
                       {{"pattern_input", disc}, {"pattern_input_2", white}});
  // Tile 0 (top left) is the disc: centre white, corner black; tile 1 (top right) is white.
  EXPECT_GT(*img.at(32, 32), 0.99f);
  EXPECT_LT(*img.at(2, 2), 0.01f);
  EXPECT_GT(*img.at(66, 2), 0.99f);
}

TEST(LibTileSamplerColor, AlphaBlendPaintsTheTileColourOverTheBackground) {
  Image img = run_node("tile_sampler_color", {{"color", F4(1.f, 0.5f, 0.f, 1.f)},
                                              {"background_color", F4(0.f, 0.f, 1.f, 1.f)}});
  const float* c = img.at(4, 4);
  EXPECT_FLOAT_EQ(c[0], 1.f);
  EXPECT_FLOAT_EQ(c[1], 0.5f);
  EXPECT_FLOAT_EQ(c[2], 0.f);
  const float* b = img.at(0, 0);  // cell corner: 0.2 of a tile over the background
  EXPECT_NEAR(b[2], 0.8f, 1e-5);
  EXPECT_NEAR(b[0], 0.2f, 1e-5);
  // Half-transparent tiles mix with the background.
  Image half = run_node("tile_sampler_color", {{"color", F4(1.f, 1.f, 1.f, 0.5f)},
                                               {"background_color", F4(0.f, 0.f, 0.f, 1.f)}});
  EXPECT_NEAR(half.at(4, 4)[0], 0.5f, 1e-5);
}

TEST(LibTileSamplerColor, ReverseOrderChangesWhichOverlappingTileIsOnTop) {
  // Two tiles of 1.5 cells overlap; in row-major order the right one covers the left one.
  Params p = {{"x_amount", I(2)},
              {"y_amount", I(1)},
              {"scale", F(1.5f)},
              {"color_parametrization_mode", I(3)},
              {"color_parametrization_multiplier", F(1.f)}};
  Image fwd = run_node("tile_sampler_color", p);
  p["reverse_rendering_order"] = B(true);
  Image rev = run_node("tile_sampler_color", p);
  // At the overlap near x = 64: forward shows tile 1 (column ramp 1), reverse tile 0 (ramp 0).
  EXPECT_NEAR(fwd.at(64, 64)[0], 1.f, 1e-5);
  EXPECT_NEAR(rev.at(64, 64)[0], 0.f, 1e-5);
}

TEST(LibTileSamplerColor, PatternInputColourAndAlpha) {
  Image disc = disc_image(64, 4);
  Image img =
      run_node("tile_sampler_color",
               {{"pattern", I(1)}, {"x_amount", I(1)}, {"y_amount", I(1)}, {"scale", F(1.f)}},
               {{"pattern_input", disc}});
  EXPECT_NEAR(img.at(64, 64)[0], 1.f, 1e-5);
  EXPECT_NEAR(img.at(64, 64)[1], 0.5f, 1e-5);
  EXPECT_NEAR(img.at(2, 2)[0], 0.f, 1e-5);  // transparent corner shows the black background
}

// A white-noise pattern of n x n texels: the highest frequencies an image holds.
Image noise_pattern(int n) {
  return gray_image(n, n, [n](int x, int y) {
    uint32_t k = static_cast<uint32_t>(y * n + x) * 2654435761u;
    k ^= k >> 15;
    k *= 2246822519u;
    k ^= k >> 13;
    return static_cast<float>(k & 0xffffu) / 65535.f;
  });
}

// Tile Sampler at 128 px with one pattern input (of the node's size, as the engine hands it
// over) filling n x n cells, scaled by `scale`.
Image sampled_grid(const Image& pattern, int filtering, int n = 16, float scale = 1.f) {
  return run_node("tile_sampler",
                  {{"pattern", I(1)},
                   {"x_amount", I(n)},
                   {"y_amount", I(n)},
                   {"scale", F(scale)},
                   {"pattern_input_filtering", I(filtering)}},
                  {{"pattern_input", pattern}});
}

TEST(LibTileSampler, MipmapsAverageAPatternStampedSmall) {
  // 128 x 128 texels of noise in 8 px tiles: 16 texels per pixel. Mipmapped, every pixel reads
  // level 4 (means of 16 x 16 texels): close to the pattern's mean everywhere. Plain bilinear
  // picks one texel neighbourhood per pixel: the noise aliases into noise.
  const Image noise = noise_pattern(128);
  const double m = mean(noise);
  const Image mip = sampled_grid(noise, 0), bil = sampled_grid(noise, 1);
  EXPECT_NEAR(mean(mip), m, 0.01);
  EXPECT_LT(std::sqrt(variance(mip)), 0.04);
  EXPECT_GT(std::sqrt(variance(bil)), 0.1);
  for (size_t i = 0; i < mip.size(); ++i) ASSERT_NEAR(mip.data()[i], m, 0.1) << i;
  // Between two levels (5.6 px tiles: 22.9 texels per pixel, lod 4.5) and turned (the
  // footprint keeps its length): still about the mean.
  const Image turned = run_node("tile_sampler",
                                {{"pattern", I(1)},
                                 {"scale", F(0.7f)},
                                 {"rotation", F(0.1f)},
                                 {"pattern_input_filtering", I(0)}},
                                {{"pattern_input", noise}});
  double sum = 0, sum2 = 0, n = 0;
  for (size_t i = 0; i < turned.size(); ++i) {
    const float v = turned.data()[i];
    if (v <= 0.f) continue;  // outside the turned tiles
    sum += v;
    sum2 += double(v) * v;
    n += 1;
  }
  ASSERT_GT(n, 1000);
  EXPECT_NEAR(sum / n, m, 0.02);
  EXPECT_LT(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 0.05);
}

TEST(LibTileSampler, MipmapsAgreeWithBilinearAtOneTexelPerPixel) {
  // One tile of the 128 px pattern over the 128 px image (one texel per pixel), and magnified
  // twice: level 0 only, which is plain bilinear. At a quarter they differ (level 2; at half
  // size bilinear taps between 2 x 2 texels, which is level 1 anyway).
  const Image noise = noise_pattern(128);
  for (float scale : {1.f, 2.f})
    EXPECT_EQ(max_abs_diff_f(sampled_grid(noise, 0, 1, scale), sampled_grid(noise, 1, 1, scale)),
              0.f)
        << scale;
  EXPECT_GT(max_abs_diff_f(sampled_grid(noise, 0, 1, 0.25f), sampled_grid(noise, 1, 1, 0.25f)),
            0.1f);
}

TEST(LibTileSamplerColor, MipmapsAverageAPatternStampedSmall) {
  const Image g = noise_pattern(128);
  const Image noise = color_image(
      128, 128, [&](int x, int y, int k) { return k == 3 ? 1.f : *g.at((x + 7 * k) % 128, y); });
  // Alpha blend of opaque tiles: the output is the sampled colour.
  const Params p{{"pattern", I(1)},
                 {"scale", F(1.f)},
                 {"blending_mode", I(1)},
                 {"color", F4(1.f, 1.f, 1.f, 1.f)}};
  Params mp = p, bp = p;
  mp["pattern_input_filtering"] = I(0);
  bp["pattern_input_filtering"] = I(1);
  const Image mip = run_node("tile_sampler_color", mp, {{"pattern_input", noise}});
  const Image bil = run_node("tile_sampler_color", bp, {{"pattern_input", noise}});
  // Spread of each colour channel around the pattern's mean.
  const double m = mean(g);
  auto spread = [&](const Image& img, int k) {
    double s2 = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) s2 += std::pow(img.at(x, y)[k] - m, 2);
    return std::sqrt(s2 / (img.width() * img.height()));
  };
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(spread(mip, k), 0.04) << k;
    EXPECT_GT(spread(bil, k), 0.1) << k;
  }
}

// ---------------------------------------------------------------------------------------------
// Weaves: analytic checks.

TEST(LibWeave, PlainWeaveAlternatesStitchDirection) {
  // Tiling 1: 2 x 2 cells of 64 px. Cell (0, 0) holds a horizontal stitch (long along X), cell
  // (1, 0) a vertical one; each peaks at its cell centre.
  Image img = run_node("weave_1", {{"Tiling", I(1)}});
  EXPECT_NEAR(*img.at(32, 32), 1.f, 0.01f);
  EXPECT_GT(*img.at(32 + 16, 32), *img.at(32, 32 + 16));
  EXPECT_LT(*img.at(96 + 16, 32), *img.at(96, 32 + 16));
  EXPECT_EQ(*img.at(0, 0), 0.f);  // the gap at the cell corners
}

TEST(LibWeave, GeneratorStacksWeaveStitchesPerBlock) {
  for (int n : {1, 3, 5}) {
    // tile_x = tile_y = 2; block (0, 0) is horizontal: count the peaks of the column through
    // its centre.
    Image img = run_node("weave_generator", {{"tile_x", I(2)}, {"tile_y", I(2)}, {"weave", I(n)}});
    int peaks = 0;
    for (int y = 1; y < 63; ++y) {
      const float a = *img.at(32, y - 1), b = *img.at(32, y), c = *img.at(32, y + 1);
      if (b > a && b >= c && b > 0.5f) ++peaks;
    }
    EXPECT_EQ(peaks, n);
  }
}

TEST(LibWeave, GapEmptiesThatFractionOfEachSlot) {
  auto zero_fraction = [](const Image& img) {
    size_t z = 0;
    for (size_t i = 0; i < img.size(); ++i) z += img.data()[i] <= 0.f;
    return static_cast<double>(z) / static_cast<double>(img.size());
  };
  // Gap (g, g): the stitch covers (1 - g)² of its slot.
  for (float g : {0.f, 0.25f, 0.5f}) {
    Image img = run_node("weave_generator", {{"gap", F2(g, g)}, {"weave", I(1)}});
    EXPECT_NEAR(zero_fraction(img), 1.0 - (1.0 - g) * (1.0 - g), 0.03) << g;
  }
}

// ---------------------------------------------------------------------------------------------
// Edge Detect on tile-generator inputs: clean lines at the shape edges, none on soft gradients.

TEST(LibEdgeDetect, TileSquaresGiveCleanOutlines) {
  // 8 x 8 squares of 9.6 px in 16 px cells.
  Image tiles = run_node("tile_generator", {{"pattern", I(2)},
                                            {"x_amount", I(8)},
                                            {"y_amount", I(8)},
                                            {"size_mode", I(1)},
                                            {"pattern_size", F2(0.6f, 0.6f)}});
  Image e = run_node("edge_detect", {{"edge_roundness", F(0.f)}}, {{"input", tiles}});
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {
      const int cx = 16 * i + 8, cy = 16 * j + 8;
      EXPECT_EQ(*e.at(cx, cy), 0.f) << "inside square " << i << "," << j;
      EXPECT_EQ(*e.at(16 * i, 16 * j), 0.f) << "middle of the gap " << i << "," << j;
      // The square's left and top edges lie 4.8 px from its centre.
      EXPECT_EQ(*e.at(cx - 5, cy), 1.f);
      EXPECT_EQ(*e.at(cx, cy - 5), 1.f);
    }
  // The lines are thin: a few pixels per edge.
  const double cover = mean(e);
  EXPECT_GT(cover, 0.2);
  EXPECT_LT(cover, 0.6);
  // With the default rounding the narrow gaps between neighbours close up, the insides stay.
  Image d = run_node("edge_detect", {}, {{"input", tiles}});
  EXPECT_EQ(*d.at(8, 8), 0.f);
  EXPECT_EQ(*d.at(3, 8), 1.f);
}

TEST(LibEdgeDetect, SoftGradientsHaveNoEdges) {
  // Paraboloid domes of a 2 x 2 tile generator and a smooth sine: no edge anywhere at the
  // defaults.
  Image domes = run_node("tile_generator", {{"pattern", I(4)},
                                            {"x_amount", I(2)},
                                            {"y_amount", I(2)},
                                            {"size_mode", I(1)},
                                            {"pattern_size", F2(0.9f, 0.9f)}});
  EXPECT_EQ(mean(run_node("edge_detect", {}, {{"input", domes}})), 0.0);
  Image wave = gray_image(128, 128, [](int x, int y) {
    return 0.5f + 0.5f * std::sin(6.2831853f * (2.f * x + y) / 128.f);
  });
  EXPECT_EQ(mean(run_node("edge_detect", {}, {{"input", wave}})), 0.0);
  // Tolerance raises the contrast a step needs: a 0.5 step is an edge at 0, not at 1.
  Image half = gray_image(128, 128, [](int x, int) { return x < 64 ? 0.25f : 0.75f; });
  EXPECT_EQ(*run_node("edge_detect", {}, {{"input", half}}).at(64, 10), 1.f);
  EXPECT_EQ(mean(run_node("edge_detect", {{"tolerance", F(1.f)}}, {{"input", half}})), 0.0);
}

}  // namespace
}  // namespace mm::test::libgen
