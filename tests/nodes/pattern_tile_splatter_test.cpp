// Tile and splatter generators (tile generator colour, tile random and its colour variant,
// splatter circular and its colour variant, panorama gradients): the per-generator property
// table for the grayscale ones (GENERATOR_PROPERTY_SUITE), the same checks for the colour ones,
// and analytic checks of what each node means.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "nodes/lib_generator_props.h"
#include "support/corpus_binding.h"
#include "support/golden.h"
#include "support/one_node.h"
#include "support/values.h"

namespace mm::test::libgen::props {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

std::vector<Sweep> splatter_sweeps() {
  return {
      {{}, {{"pattern_amount", I(6)}}},
      {{{"ring_amount", I(3)}}, {{"pattern_amount_random", F(0.8f)}}},
      {{{"ring_amount", I(3)}, {"pattern_amount_random", F(1.f)}},
       {{"pattern_amount_random_min", I(5)}}},
      {{}, {{"ring_amount", I(3)}}},
      {{}, {{"pattern", I(3)}}},
      {{{"pattern", I(11)}}, {{"pattern_specific", F(0.7f)}}},
      {{{"pattern", I(10)}}, {{"pattern_symmetry_random", F(1.f)}}},
      {{{"pattern", I(10)}, {"pattern_symmetry_random", F(1.f)}},
       {{"pattern_symmetry_random_mode", I(2)}}},
      {{}, {{"radius", F(0.35f)}}},
      {{}, {{"radius_random", F(0.5f)}}},
      {{{"ring_amount", I(3)}}, {{"ring_radius_mutliplier", F(0.5f)}}},
      {{}, {{"angle_random", F(0.3f)}}},
      {{}, {{"spiral_factor", F(0.6f)}}},
      {{}, {{"spread", F(0.5f)}}},
      {{}, {{"position_offset_direction", F(0.1f)}}},
      {{}, {{"global_offset", F2(0.1f, 0.05f)}}},
      {{}, {{"connect_patterns", B(true)}}},
      {{{"connect_patterns", B(true)}}, {{"pattern_size_connected", F2(0.6f, 0.2f)}}},
      {{}, {{"pattern_size", F2(0.2f, 0.05f)}}},
      {{}, {{"pattern_size_random", F2(0.6f, 0.3f)}}},
      {{}, {{"pattern_scale", F(0.6f)}}},
      {{}, {{"pattern_scale_random", F(0.7f)}}},
      {{}, {{"pattern_scale_by_pattern_number", F(1.f)}}},
      {{{"pattern_scale_by_pattern_number", F(1.f)}},
       {{"pattern_scale_by_pattern_number_invert", B(true)}}},
      {{{"ring_amount", I(3)}}, {{"pattern_scale_by_ring_number", F(1.f)}}},
      {{{"ring_amount", I(3)}, {"pattern_scale_by_ring_number", F(1.f)}},
       {{"pattern_scale_by_ring_number_invert", B(true)}}},
      {{{"pattern", I(10)}}, {{"pattern_rotation", F(0.1f)}}},
      {{{"pattern", I(10)}}, {{"pattern_rotation_random", F(0.3f)}}},
      {{{"pattern", I(10)}, {"pattern_rotation", F(0.1f)}}, {{"pattern_rotation_pivot", I(1)}}},
      {{{"pattern", I(10)}}, {{"center_orientation", B(false)}}},
      {{}, {{"ring_rotation", F(0.05f)}}},
      {{{"ring_amount", I(3)}}, {{"ring_rotation_random", F(0.3f)}}},
      {{{"ring_amount", I(3)}}, {{"ring_rotation_offset", F(0.05f)}}},
      {{}, {{"luminance_random", F(1.f)}}},
      {{{"pattern_scale_random", F(0.8f)}}, {{"luminance_by_scale", F(1.f)}}},
      {{}, {{"luminance_by_pattern_number", F(1.f)}}},
      {{{"luminance_by_pattern_number", F(1.f)}},
       {{"luminance_by_pattern_number_invert", B(true)}}},
      {{{"ring_amount", I(3)}}, {{"luminance_by_ring_number", F(1.f)}}},
      {{{"ring_amount", I(3)}, {"luminance_by_ring_number", F(1.f)}},
       {{"luminance_by_ring_number_invert", B(true)}}},
      {{}, {{"random_mask", F(0.5f)}}},
      {{}, {{"background_color", F(0.2f)}}},
      {{{"pattern_size", F2(0.3f, 0.3f)}}, {{"blending_mode", I(0)}}},
      {{}, {{"global_opacity", F(0.5f)}}},
  };
}

std::vector<Sweep> tile_random_sweeps() {
  return {
      {{}, {{"x_amount", I(5)}}},
      {{}, {{"y_amount", I(6)}}},
      {{}, {{"pattern", I(3)}}},
      {{}, {{"pattern_specific", F(0.6f)}}},
      {{}, {{"pattern_specific_random", F(1.f)}}},
      {{{"pattern", I(10)}}, {{"pattern_rotation", I(1)}}},
      {{{"pattern", I(10)}}, {{"pattern_rotation", I(4)}}},
      {{{"pattern", I(10)}}, {{"pattern_symmetry_random", F(1.f)}}},
      {{{"pattern", I(10)}, {"pattern_symmetry_random", F(1.f)}},
       {{"pattern_symmetry_random_mode", I(2)}}},
      {{}, {{"split_mode", I(0)}}},
      {{}, {{"split_mode", I(4)}}},
      {{}, {{"split_threshold", F(0.9f)}}},
      {{}, {{"split_multiplier", I(4)}}},
      {{}, {{"size_random", F2(0.5f, 0.f)}}},
      {{{"interstice", F(0.2f)}}, {{"interstice_mode", I(1)}}},
      {{}, {{"interstice", F(0.2f)}}},
      {{}, {{"scale", F(0.7f)}}},
      {{}, {{"scale_random", F(0.5f)}}},
      {{{"scale", F(0.6f)}}, {{"rotation", F(0.1f)}}},
      {{{"scale", F(0.6f)}}, {{"rotation_random", F(0.1f)}}},
      {{{"rotation", F(0.1f)}}, {{"rotation_constraint", B(true)}}},
      {{}, {{"offset", F(0.5f)}}},
      {{}, {{"offset_random", F(0.5f)}}},
      {{{"scale", F(0.6f)}}, {{"position_random", F(0.5f)}}},
      {{{"position_random", F(0.5f)}}, {{"position_random_constraint", B(true)}}},
      {{}, {{"pattern_color", F(0.5f)}}},
      {{}, {{"pattern_color_random", F(1.f)}}},
      {{}, {{"color_parametrization", I(1)}}},
      {{{"color_parametrization", I(2)}}, {{"color_parametrization_intensity", F(0.5f)}}},
      {{{"interstice", F(0.3f)}}, {{"background_color", F(0.3f)}}},
      {{{"interstice", F(0.3f)}, {"background_color", F(0.3f)}}, {{"blending_mode", I(1)}}},
      {{}, {{"mask_random", F(0.4f)}}},
      {{{"mask_random", F(0.4f)}}, {{"mask_invert", B(true)}}},
  };
}

const std::vector<Spec>& specs() {
  static const std::vector<Spec> s = {
      {"splatter_circular", false, true, splatter_sweeps()},
      {"tile_random", true, false, tile_random_sweeps()},
  };
  return s;
}

GENERATOR_PROPERTY_SUITE(LibGen4, specs, 6, 0.2);

// ---- Colour generators: the same table on 4-channel outputs. ----

struct ColorSpec {
  const char* type;
  bool random;  // the seed matters at the defaults
  std::vector<Sweep> sweeps;
};

const std::vector<ColorSpec>& color_specs() {
  static const std::vector<ColorSpec> s = [] {
    std::vector<Sweep> tile = {
        {{}, {{"x_amount", I(5)}}},
        {{}, {{"pattern_color", F4(0.9f, 0.4f, 0.2f, 1.f)}}},
        {{}, {{"pattern_color_random", F4(0.5f, 0.5f, 0.5f, 0.f)}}},
        {{{"interstice", F4(0.3f, 0.f, 0.3f, 0.f)}},
         {{"background_color", F4(0.2f, 0.3f, 0.4f, 1.f)}}},
        {{{"interstice", F4(0.3f, 0.f, 0.3f, 0.f)},
          {"background_color", F4(0.2f, 0.3f, 0.4f, 1.f)}},
         {{"blending_mode", I(2)}}},
        {{}, {{"luminance_by_number", B(true)}}},
        {{}, {{"scale", F(0.7f)}}},
        {{}, {{"random_mask", F(0.4f)}}},
    };
    std::vector<Sweep> splatter = {
        {{}, {{"pattern_amount", I(6)}}},
        {{}, {{"pattern_color", F4(0.9f, 0.4f, 0.2f, 1.f)}}},
        {{}, {{"luminance_random", F(1.f)}}},
        {{}, {{"background_color", F4(0.2f, 0.3f, 0.4f, 1.f)}}},
        {{}, {{"ring_amount", I(2)}}},
        {{}, {{"spiral_factor", F(0.5f)}}},
    };
    std::vector<Sweep> tile_random = {
        {{}, {{"x_amount", I(5)}}},
        {{}, {{"pattern_color", F4(0.9f, 0.4f, 0.2f, 1.f)}}},
        {{}, {{"pattern_color_random", F(1.f)}}},
        {{{"interstice", F(0.3f)}}, {{"background_color", F4(0.2f, 0.3f, 0.4f, 1.f)}}},
        {{}, {{"split_multiplier", I(4)}}},
        {{}, {{"color_parametrization", I(1)}}},
    };
    std::vector<Sweep> pano_linear = {
        {{}, {{"top_color", F3(0.2f, 0.5f, 0.9f)}}},
        {{}, {{"bottom_color", F3(0.4f, 0.3f, 0.1f)}}},
        {{}, {{"point_position", F2(0.2f, 0.8f)}}},
    };
    std::vector<Sweep> pano_2 = {
        {{}, {{"top_color", F3(0.2f, 0.5f, 0.9f)}}},
        {{}, {{"bottom_color", F3(0.4f, 0.3f, 0.1f)}}},
        {{}, {{"point_1_position", F2(0.25f, 0.4f)}}},
        {{}, {{"point_2_position", F2(0.75f, 0.6f)}}},
    };
    return std::vector<ColorSpec>{
        {"tile_generator_color", false, tile},
        {"splatter_circular_color", false, splatter},
        {"tile_random_color", true, tile_random},
        {"panorama_gradient_linear", false, pano_linear},
        {"panorama_gradient_2_points", false, pano_2},
    };
  }();
  return s;
}

Image run(const std::string& type, Params params = {}, int size_log2 = 6, uint32_t seed = 0,
          ThreadPool* pool = nullptr) {
  GenRun r;
  r.type = type;
  r.params = std::move(params);
  r.size_log2 = size_log2;
  r.graph_seed = seed;
  r.pool = pool;
  return r.run();
}

class LibGen4Color : public ::testing::TestWithParam<size_t> {
 protected:
  const ColorSpec& spec() const { return color_specs()[GetParam()]; }
};

TEST_P(LibGen4Color, GoldenAtDefaults) {
  Image img = run(spec().type, {}, 7, 7);
  ASSERT_EQ(img.channels(), 4);
  expect_golden(std::string("lib/") + spec().type, img);
}
TEST_P(LibGen4Color, EveryParameterChangesTheOutput) {
  for (const Sweep& w : spec().sweeps) {
    Image a = run(spec().type, w.baseline), b = run(spec().type, merged(w));
    EXPECT_GT(mean_abs_diff(a, b), 1e-3)
        << spec().type << ": " << w.changed.begin()->first << " does not change the output";
    EXPECT_TRUE(all_in_unit_range(b)) << spec().type << " " << w.changed.begin()->first;
  }
}
TEST_P(LibGen4Color, Seeded) {
  Image a = run(spec().type, {{"randomseed", I(0)}}), a2 = run(spec().type, {{"randomseed", I(0)}});
  Image b = run(spec().type, {{"randomseed", I(7)}});
  EXPECT_EQ(max_abs_diff_f(a, a2), 0.f);
  if (spec().random)
    EXPECT_GT(mean_abs_diff(a, b), 0.01) << spec().type;
  else
    EXPECT_EQ(max_abs_diff_f(a, b), 0.f) << spec().type << ": depends on the seed";
}
TEST_P(LibGen4Color, SameOutputForAnyThreadCount) {
  ThreadPool one(1), three(3);
  Image a = run(spec().type, {}, 6, 12345, &one), b = run(spec().type, {}, 6, 12345, &three);
  EXPECT_TRUE(a == b) << spec().type;
}
INSTANTIATE_TEST_SUITE_P(Lib, LibGen4Color, ::testing::Range<size_t>(0, color_specs().size()),
                         [](const ::testing::TestParamInfo<size_t>& info) {
                           return std::string(color_specs()[info.param].type);
                         });

// ---- Analytic checks. ----

// With no colour variation the colour variant is the grayscale tile generator times the colour
// (where the gray sum stays below 1, so nothing clamps), alpha the gray coverage.
TEST(LibGen4, TileGeneratorColorIsGrayTimesColour) {
  const Params common = {{"x_amount", I(4)},
                         {"y_amount", I(3)},
                         {"pattern", I(5)},
                         {"rotation", F(0.1f)},
                         {"scale", F(0.8f)}};
  Image gray = run("tile_generator", common);
  Params colour = common;
  colour["pattern_color"] = F4(0.8f, 0.5f, 0.2f, 1.f);
  Image col = run("tile_generator_color", colour);
  ASSERT_EQ(col.channels(), 4);
  const float k[3] = {0.8f, 0.5f, 0.2f};
  float worst = 0.f;
  for (int y = 0; y < gray.height(); ++y)
    for (int x = 0; x < gray.width(); ++x)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(col.at(x, y)[c] - k[c] * *gray.at(x, y)));
  EXPECT_LT(worst, 1e-5f);
  EXPECT_GT(mean(gray), 0.1);
}

// Legacy identifiers bind to the current parameters.
TEST(LibGen4, TileGeneratorColorLegacyAliases) {
  const NodeDef* def = Catalog::builtin().find("tile_generator_color");
  ASSERT_NE(def, nullptr);
  EXPECT_EQ(def->find_param_or_alias("Nb_X")->name, "x_amount");
  EXPECT_EQ(def->find_output_or_alias("TileGenerator_Color")->name, "output");
}

// Pattern centres of a single ring lie on the circle of the documented radius, at the angles
// k / pattern_amount turns; the centre and the space between the patterns stay empty.
TEST(LibGen4, SplatterCircularCentresOnTheRadius) {
  const int n = 8;
  const float radius = 0.3f;
  Image img = run("splatter_circular",
                  {{"pattern_amount", I(n)},
                   {"radius", F(radius)},
                   {"pattern", I(3)},
                   {"pattern_size", F2(0.06f, 0.06f)}},
                  7);
  auto at = [&](float u, float v) {
    return *img.at(static_cast<int>(u * 128), static_cast<int>(v * 128));
  };
  for (int k = 0; k < n; ++k) {
    const float a = 2.f * kPi * k / n, b = a + kPi / n;
    EXPECT_GT(at(0.5f + radius * std::cos(a), 0.5f + radius * std::sin(a)), 0.9f) << k;
    EXPECT_LT(at(0.5f + radius * std::cos(b), 0.5f + radius * std::sin(b)), 0.01f) << k;
  }
  EXPECT_LT(at(0.5f, 0.5f), 0.01f);
  // Intensity-weighted mean distance from the centre: the radius (to a pixel).
  double s = 0, sr = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const double w = *img.at(x, y), dx = (x + 0.5) / 128 - 0.5, dy = (y + 0.5) / 128 - 0.5;
      s += w;
      sr += w * std::sqrt(dx * dx + dy * dy);
    }
  ASSERT_GT(s, 0);
  EXPECT_NEAR(sr / s, radius, 1.0 / 128);
}

// Spiral factor 1: pattern k sits at radius x k / n.
TEST(LibGen4, SplatterCircularSpiralGrowsTheRadius) {
  const int n = 6;
  Image img = run("splatter_circular",
                  {{"pattern_amount", I(n)},
                   {"radius", F(0.4f)},
                   {"spiral_factor", F(1.f)},
                   {"pattern", I(3)},
                   {"pattern_size", F2(0.05f, 0.05f)}},
                  7);
  for (int k = 1; k < n; ++k) {
    const float a = 2.f * kPi * k / n, r = 0.4f * k / n;
    const int x = static_cast<int>((0.5f + r * std::cos(a)) * 128),
              y = static_cast<int>((0.5f + r * std::sin(a)) * 128);
    EXPECT_GT(*img.at(x, y), 0.9f) << k;
  }
}

// Panorama Linear: top colour above the first latitude, bottom below the second, linear between.
TEST(LibGen4, PanoramaLinearAtKnownLatitudes) {
  Image img = run("panorama_gradient_linear",
                  {{"top_color", F3(1.f, 0.5f, 0.f)},
                   {"bottom_color", F3(0.f, 0.5f, 1.f)},
                   {"point_position", F2(0.25f, 0.75f)}},
                  6);
  for (int y = 0; y < 64; ++y) {
    const float v = (y + 0.5f) / 64, t = std::clamp((v - 0.25f) / 0.5f, 0.f, 1.f);
    for (int x : {0, 31, 63}) {
      EXPECT_NEAR(img.at(x, y)[0], 1.f - t, 1e-5f) << y;
      EXPECT_NEAR(img.at(x, y)[1], 0.5f, 1e-5f) << y;
      EXPECT_NEAR(img.at(x, y)[2], t, 1e-5f) << y;
      EXPECT_EQ(img.at(x, y)[3], 1.f);
    }
  }
}

// Panorama 2 Points with the points at the zenith and nadir: linear in the polar angle, so the
// colour at row v is mix(top, bottom, v), whatever the longitude; the equator is half-way.
// Points on the equator opposite each other: the colour depends on the longitude only there.
TEST(LibGen4, Panorama2PointsAtKnownDirections) {
  Image img = run("panorama_gradient_2_points", {}, 6);
  for (int y = 0; y < 64; ++y) {
    const float v = (y + 0.5f) / 64;
    for (int x : {0, 20, 63}) EXPECT_NEAR(img.at(x, y)[0], 1.f - v, 1e-4f) << y;
  }
  Image eq = run("panorama_gradient_2_points",
                 {{"point_1_position", F2(0.f, 0.5f)}, {"point_2_position", F2(0.5f, 0.5f)}}, 6);
  // On the equator the angle to point 1 is the longitude: t = u / 0.5 up to u = 0.5.
  const int y_eq = 31;  // v = 0.4921875, 1.4 degrees off the equator
  for (int x = 0; x < 32; ++x) EXPECT_NEAR(eq.at(x, y_eq)[0], 1.f - (x + 0.5f) / 32, 0.02f) << x;
  // It wraps: the first and last columns are neighbours.
  for (int y = 0; y < 64; ++y) EXPECT_NEAR(eq.at(0, y)[0], eq.at(63, y)[0], 0.04f) << y;
}

// Tile Random: full squares cover everything; when every cell splits once into left and right
// halves, the width parametrisation gives every rectangle luminance 0.5.
TEST(LibGen4, TileRandomSplitHalvesTheWidth) {
  const Params base = {{"pattern", I(2)},          {"x_amount", I(4)},
                       {"y_amount", I(4)},         {"split_mode", I(2)},
                       {"split_multiplier", I(1)}, {"color_parametrization", I(2)}};
  Params none = base, all = base;
  none["split_threshold"] = F(0.f);
  all["split_threshold"] = F(1.f);
  Image a = run("tile_random", none), b = run("tile_random", all);
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_NEAR(a.data()[i], 1.f, 1e-5f) << i;
    ASSERT_NEAR(b.data()[i], 0.5f, 1e-5f) << i;
  }
}

// Tile Random tiles: the wrap-around border is no sharper than the inside.
TEST(LibGen4, TileRandomIsSeamless) {
  Image img = run("tile_random", {{"pattern", I(5)}}, 7);
  EXPECT_LE(border_gradient(img), 2.0 * interior_gradient(img) + 1e-4);
}

// ---- RT AO (a filter on a height map). ----

Image hills(int n) {
  Image img(n, n, 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float u = (x + 0.5f) / n, v = (y + 0.5f) / n;
      *img.at(x, y) = 0.5f + 0.25f * std::sin(2.f * kPi * 3.f * u) * std::cos(2.f * kPi * 2.f * v) +
                      0.2f * std::cos(2.f * kPi * 5.f * (u + v));
    }
  return img;
}

Image ao(Params params, const Image& height, ThreadPool* pool = nullptr) {
  OneNodeGraph one;
  one.type = "rt_ao";
  one.params = std::move(params);
  one.inputs = {{"input", height}};
  one.pool = pool;
  return one.output(one.evaluate(), true);
}

TEST(LibGen4, RtAoFlatGroundIsUnoccluded) {
  Image flat(32, 32, 1);
  for (size_t i = 0; i < flat.size(); ++i) flat.data()[i] = 0.4f;
  Image img = ao({}, flat);
  for (size_t i = 0; i < img.size(); ++i) ASSERT_EQ(img.data()[i], 1.f) << i;
}

// The floor of a square pit is occluded, most at its centre-to-edge corners, not at all on the
// plateau far from the pit; a deeper pit occludes more.
TEST(LibGen4, RtAoPitFloorIsDarker) {
  const int n = 64;
  auto pit = [&](float depth) {
    Image img(n, n, 1);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        *img.at(x, y) = (x >= 24 && x < 40 && y >= 24 && y < 40) ? 1.f - depth : 1.f;
    return img;
  };
  const Params p = {{"max_distance", F(0.2f)}, {"samples", I(64)}, {"height_scale", F(0.3f)}};
  Image a = ao(p, pit(0.5f)), b = ao(p, pit(1.f));
  EXPECT_LT(*a.at(32, 32), 0.9f);
  EXPECT_LT(*b.at(32, 32), *a.at(32, 32));
  EXPECT_EQ(*a.at(4, 4), 1.f);
  // Next to the wall the floor sees less sky than at the centre.
  EXPECT_LT(*a.at(25, 32), *a.at(32, 32));
}

TEST(LibGen4, RtAoGoldenAndParameters) {
  const Image hm = hills(128);
  // Steeper than the default so the occlusion reads in the reference picture.
  Image base = ao({{"height_scale", F(0.25f)}, {"samples", I(32)}}, hm);
  expect_golden("lib/rt_ao", base);
  const Image small = hills(64);
  const Image ref = ao({}, small);
  const std::vector<Params> changes = {
      {{"use_physical_size", B(true)}},
      {{"use_physical_size", B(true)}, {"physical_size", F3(100.f, 100.f, 10.f)}},
      {{"height_scale", F(0.2f)}},
      {{"samples", I(5)}},
      {{"distribution", I(1)}},
      {{"max_distance", F(0.3f)}},
      {{"spread_angle", F(0.4f)}},
  };
  for (const Params& c : changes) {
    Image img = ao(c, small);
    EXPECT_GT(mean_abs_diff(ref, img), 1e-3) << c.rbegin()->first;
    EXPECT_TRUE(all_in_unit_range(img));
  }
  ThreadPool one(1), three(3);
  EXPECT_TRUE(ao({}, small, &one) == ao({}, small, &three));
}

// The corpus instances bind to their catalog entries (not kept as custom nodes), the legacy
// Tile Generator Color (Nb_X, Source, TileGenerator_Color) included.
TEST(LibGen4Corpus, InstancesBindToTheCatalog) {
  if (!std::filesystem::exists(corpus_dir())) GTEST_SKIP() << "no corpus";
  const char* files[] = {"frugbug__sd-nodes-fj/quick_height/quick_height.sbs",
                         "gbtunney__gbt-substance2023/packages/blend-colorize/tests/BlendTools.sbs",
                         "i-yam-jeremy__sd-l-system/L-System.sbs",
                         "RedpathN__SDTemplate/Templates/CustomDefault.sbs",
                         "grondag__Hard-Science-Old/textures/procedural/stone.sbs"};
  const std::map<std::string, size_t> want = {{"rt_ao", 1},
                                              {"panorama_gradient_2_points", 2},
                                              {"panorama_gradient_linear", 1},
                                              {"tile_random", 1},
                                              {"splatter_circular", 1},
                                              {"splatter_circular_color", 1},
                                              {"tile_generator_color", 4}};
  CorpusBindingQuery q;
  for (const auto& [name, count] : want) q.types.push_back(name);
  q.files.assign(std::begin(files), std::end(files));
  bool legacy_source = false;
  q.on_bound = [&](const std::string&, const Node& n) {
    if (n.type == "tile_generator_color" && n.inputs.count("pattern_input_1")) legacy_source = true;
  };
  const CorpusBinding b = corpus_binding(q);
  expect_bound(b, want);
  EXPECT_TRUE(legacy_source) << "the legacy Source slot did not map to pattern_input_1";
}

// Bad input names the field.
TEST(LibGen4, BadParametersAreUserErrors) {
  Diagnostics diags;
  GenRun r;
  r.type = "splatter_circular";
  r.params = {{"pattern_amount", I(0)}};
  r.size_log2 = 5;
  r.run(&diags);
  ASSERT_FALSE(diags.empty());
  EXPECT_NE(to_string(diags).find("pattern_amount"), std::string::npos) << to_string(diags);
  // A bad enum index inside the node.
  r.params = {{"pattern_rotation_pivot", I(9)}};
  diags.clear();
  r.run(&diags);
  EXPECT_NE(to_string(diags).find("pattern_rotation_pivot"), std::string::npos) << to_string(diags);
}

}  // namespace
}  // namespace mm::test::libgen::props
