// The composite noises (noise_composite.cpp): the property table, analytic checks
// (legacy identifiers are the same node, binary and flat cells, uniform per-pixel noises, blue
// noise anticorrelation, streak directions) and binding of the corpus instances.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "nodes/lib_generator_props.h"
#include "support/corpus_binding.h"

namespace mm::test::libgen::props {
namespace {

const std::vector<Spec>& noise_specs() {
  static const std::vector<Spec> s = {
      {"perlin_noise_zoom", true, {{{}, {{"Distance", I(3)}}}, {{}, {{"Disorder", F(0.3f)}}}}},
      {"perlin_noise_1", true, {{{}, {{"scale", I(8)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"perlin_noise_2", true, {{{}, {{"scale", I(8)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"bnw_spots_2", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"bnw_spots_3", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"cells_2",
       true,
       {{{}, {{"scale", I(8)}}},
        {{}, {{"disorder", F(0.3f)}}},
        {{}, {{"edge_width", F(0.3f)}}},
        {{}, {{"invert", B(true)}}}}},
      {"cells_3",
       true,
       {{{}, {{"scale", I(8)}}},
        {{}, {{"disorder", F(0.3f)}}},
        {{}, {{"hardness", F(0.9f)}}},
        {{}, {{"invert", B(true)}}}}},
      {"cells_4", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"creased", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"clouds_3", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"white_noise_fast", false, {}},
      {"fractal_sum_1", true, {{{}, {{"disorder", F(0.3f)}}}}},
      {"fractal_sum_2", true, {{{}, {{"disorder", F(0.3f)}}}}},
      {"fractal_sum_3", true, {{{}, {{"disorder", F(0.3f)}}}}},
      {"fractal_sum_4", true, {{{}, {{"disorder", F(0.3f)}}}}},
      {"crystal_2", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"gaussian_spots_1", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"gaussian_spots_2", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"plasma", true, {{{}, {{"Distance", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"vertical_noise", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"directional_noise_4",
       true,
       {{{}, {{"scale", I(4)}}},
        {{}, {{"disorder", F(0.3f)}}},
        {{}, {{"angle", F(0.25f)}}},
        {{}, {{"angle_random", F(0.2f)}}}}},
      {"directionnal_noise",
       true,
       {{{}, {{"scale", I(4)}}},
        {{}, {{"disorder", F(0.3f)}}},
        {{}, {{"angle", F(0.25f)}}},
        {{}, {{"angle_random", F(0.2f)}}}}},
      {"blue_noise_fast", false, {}},
      {"fluid", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"liquid", true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
  };
  return s;
}

GENERATOR_PROPERTY_SUITE(LibNoise2, noise_specs, 6, 0.25);

// Mean absolute difference between horizontal neighbours and between vertical neighbours.
std::pair<double, double> directional_gradients(const Image& img) {
  double gx = 0, gy = 0;
  for (int y = 0; y + 1 < img.height(); ++y)
    for (int x = 0; x + 1 < img.width(); ++x) {
      gx += std::abs(*img.at(x + 1, y) - *img.at(x, y));
      gy += std::abs(*img.at(x, y + 1) - *img.at(x, y));
    }
  return {gx, gy};
}

// Correlation of horizontally adjacent pixels (wrapping).
double neighbour_correlation(const Image& img) {
  const double m = mean(img), var = variance(img);
  double s = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      s += (*img.at(x, y) - m) * (*img.at((x + 1) % img.width(), y) - m);
  return s / static_cast<double>(img.size()) / var;
}

TEST(LibNoise2, LegacyIdentifiersRunTheSameNode) {
  const Params p = {{"scale", I(6)}, {"disorder", F(0.2f)}, {"randomseed", I(3)}};
  Image ref = gen("perlin_noise", p, 6);
  EXPECT_EQ(max_abs_diff_f(ref, gen("perlin_noise_1", p, 6)), 0.f);
  EXPECT_EQ(max_abs_diff_f(ref, gen("perlin_noise_2", p, 6)), 0.f);
  const Params d = {{"scale", I(4)}, {"angle", F(0.1f)}, {"angle_random", F(0.05f)}};
  EXPECT_EQ(max_abs_diff_f(gen("directional_noise", d, 6), gen("directionnal_noise", d, 6)), 0.f);
}

TEST(LibNoise2, Cells2IsABinaryMaskWithWallsOfTheEdgeWidth) {
  Image img = gen("cells_2", {{"scale", I(4)}}, 7);
  size_t grey = 0;
  for (size_t i = 0; i < img.size(); ++i)
    if (img.data()[i] > 0.f && img.data()[i] < 1.f) ++grey;
  // Only the antialiased wall borders are neither black nor white.
  EXPECT_LT(static_cast<double>(grey) / img.size(), 0.15);
  // Wider walls: more black; invert is the exact complement.
  const double thin = mean(img),
               thick = mean(gen("cells_2", {{"scale", I(4)}, {"edge_width", F(0.3f)}}, 7));
  EXPECT_LT(thick, thin - 0.1);
  Image inv = gen("cells_2", {{"scale", I(4)}, {"invert", B(true)}}, 7);
  for (size_t i = 0; i < img.size(); ++i) ASSERT_FLOAT_EQ(inv.data()[i], 1.f - img.data()[i]);
}

TEST(LibNoise2, Cells3InvertIsTheComplementAndHardnessThinsTheWalls) {
  Image img = gen("cells_3", {}, 6);
  Image inv = gen("cells_3", {{"invert", B(true)}}, 6);
  for (size_t i = 0; i < img.size(); ++i) ASSERT_FLOAT_EQ(inv.data()[i], 1.f - img.data()[i]);
  EXPECT_GT(mean(gen("cells_3", {{"hardness", F(1.f)}}, 6)), mean(img) + 0.05);
}

TEST(LibNoise2, Cells4IsFlatCellsOneGrayPerCell) {
  Image img = gen("cells_4", {{"scale", I(4)}}, 7);
  std::set<float> values(img.data(), img.data() + img.size());
  EXPECT_LE(values.size(), 16u);
  EXPECT_GE(values.size(), 12u);
  // At scale 1 the single point's cell covers the whole (periodic) tile.
  Image one = gen("cells_4", {{"scale", I(1)}}, 6);
  for (size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one.data()[i], one.data()[0]);
}

TEST(LibNoise2, WhiteNoiseFastIsUniformAndUncorrelated) {
  Image img = gen("white_noise_fast", {}, 7);
  EXPECT_NEAR(mean(img), 0.5, 0.01);
  EXPECT_NEAR(variance(img), 1.0 / 12.0, 0.004);
  EXPECT_NEAR(neighbour_correlation(img), 0.0, 0.03);
}

TEST(LibNoise2, BlueNoiseIsExactlyUniformAndAnticorrelated) {
  Image img = gen("blue_noise_fast", {}, 6);
  std::vector<float> v(img.data(), img.data() + img.size());
  std::sort(v.begin(), v.end());
  for (size_t r = 0; r < v.size(); ++r)
    ASSERT_FLOAT_EQ(v[r], (static_cast<float>(r) + 0.5f) / static_cast<float>(v.size()));
  EXPECT_LT(neighbour_correlation(img), -0.1);
}

TEST(LibNoise2, FeatureSizeFollowsTheScale) {
  for (const char* type : {"perlin_noise_zoom", "plasma"}) {
    Image coarse = gen(type, {{"Distance", I(2)}}, 7), fine = gen(type, {{"Distance", I(12)}}, 7);
    EXPECT_GT(interior_gradient(fine), 1.5 * interior_gradient(coarse)) << type;
  }
  for (const char* type : {"clouds_3", "creased", "fluid", "bnw_spots_2", "gaussian_spots_2"}) {
    Image coarse = gen(type, {{"scale", I(1)}}, 7), fine = gen(type, {{"scale", I(4)}}, 7);
    EXPECT_GT(interior_gradient(fine), 1.5 * interior_gradient(coarse)) << type;
  }
}

TEST(LibNoise2, StreaksFollowTheirDirection) {
  auto [vx, vy] = directional_gradients(gen("vertical_noise", {}, 7));
  EXPECT_GT(vx, 3.0 * vy) << "vertical noise varies across, not along, its streaks";
  auto [hx, hy] = directional_gradients(gen("directional_noise_4", {}, 7));
  EXPECT_GT(hy, 2.0 * hx) << "angle 0: horizontal streaks";
  auto [rx, ry] = directional_gradients(gen("directional_noise_4", {{"angle", F(0.25f)}}, 7));
  EXPECT_GT(rx, 2.0 * ry) << "angle 0.25: vertical streaks";
}

TEST(LibNoise2, BnwSpots2IsMostlyBlackOrWhite) {
  Image img = gen("bnw_spots_2", {}, 7);
  size_t mid = 0;
  for (size_t i = 0; i < img.size(); ++i)
    if (img.data()[i] > 0.1f && img.data()[i] < 0.9f) ++mid;
  EXPECT_LT(static_cast<double>(mid) / img.size(), 0.35);
  EXPECT_GT(mean(img), 0.25);
  EXPECT_LT(mean(img), 0.75);
}

TEST(LibNoise2, BadParametersAreUserErrorsNamingTheField) {
  struct Bad {
    const char* type;
    const char* param;
    Value value;
  };
  const Bad bad[] = {{"perlin_noise_zoom", "Distance", I(-1)},
                     {"cells_2", "scale", I(0)},
                     {"cells_4", "scale", I(100000)},
                     {"crystal_2", "scale", I(1000)},
                     {"plasma", "Distance", I(0)},
                     {"dirt_1", "scale", I(0)}};
  for (const Bad& b : bad) {
    GenRun r;
    r.type = b.type;
    r.size_log2 = 5;
    r.params[b.param] = b.value;
    Diagnostics diags;
    r.run(&diags);
    EXPECT_NE(to_string(diags).find(b.param), std::string::npos)
        << b.type << ": " << to_string(diags);
  }
}

// Corpus instances of the nodes bind to their catalog entries (not kept as custom nodes).
TEST(LibNoise2, CorpusInstancesBind) {
  if (!std::filesystem::exists(corpus_dir())) GTEST_SKIP() << "no corpus at " << corpus_dir();
  const std::pair<const char*, const char*> cases[] = {
      {"grondag__Hard-Science-Old/textures/procedural/stone.sbs", "perlin_noise_zoom"},
      {"grondag__Hard-Science-Old/textures/procedural/stone.sbs", "perlin_noise_1"},
      {"grondag__Hard-Science-Old/textures/procedural/stone.sbs", "creased"},
      {"grondag__Hard-Science-Old/textures/procedural/stone.sbs", "grunge_map_001"},
      {"frugbug__sd-nodes-fj/base_material_extra/pbr_base_material_extra.sbs", "bnw_spots_2"},
      {"grondag__Hard-Science-Old/textures/procedural/Animated_Spots_3.sbs", "bnw_spots_3"},
      {"Synthoid__substance-for-unity-extensions/Substances/Examples/Core/RuntimeExample.sbs",
       "cells_2"},
      {"grondag__Hard-Science-Old/textures/procedural/Basalt.sbs", "cells_3"},
      {"gbtunney__gbt-substance2023/packages/blend-colorize/examples/GBT_BlendTools_Examples.sbs",
       "cells_4"},
      {"leegoonz__MaterialX_batchInstall/sdmatxplugin/data/samples/Floor/Floor.sbs",
       "grunge_map_004"},
      {"leegoonz__MaterialX_batchInstall/sdmatxplugin/data/samples/Floor/Floor.sbs",
       "grunge_map_009"},
      {"grondag__Hard-Science-Old/textures/drawn/borders/Worn_Border_Background.sbs",
       "grunge_map_010"},
      {"gbtunney__gbt-substance2023/packages/blend-colorize/tests/BlendTools.sbs", "crystal_2"},
      {"grondag__Hard-Science-Old/textures/procedural/AdversityBigTex.sbs", "plasma"},
  };
  for (const auto& [file, type] : cases) {
    CorpusBindingQuery q;
    q.types = {type};
    q.files = {file};
    const CorpusBinding b = corpus_binding(q);
    EXPECT_TRUE(b.missing.empty() && b.unread.empty()) << file;
    EXPECT_GT(b.bound_count(type), 0u) << type << " in " << file;
    EXPECT_TRUE(b.unbound.empty())
        << type << " in " << file << ": " << b.unbound.size() << " kept as custom";
  }
}

}  // namespace
}  // namespace mm::test::libgen::props
