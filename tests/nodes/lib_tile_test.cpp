// Tile Generator: layout, sizes, offsets, masks, luminance and blending against hand-computed
// expectations.
#include <gtest/gtest.h>

#include <cmath>

#include "nodes/lib_test_util.h"
#include "nodes/pixel_test_util.h"
#include "support/values.h"

namespace mm::test::libgen {
namespace {

// 4 × 4 squares on 128 px: cells of 32 px.
std::map<std::string, Value> squares(std::map<std::string, Value> extra = {}) {
  std::map<std::string, Value> p = {{"x_amount", I(4)}, {"y_amount", I(4)}, {"pattern", I(2)}};
  for (auto& [k, v] : extra) p[k] = v;
  return p;
}

TEST(LibTile, FullCellSquaresCoverEverything) {
  EXPECT_NEAR(mean(gen("tile_generator", squares())), 1.0, 1e-6);
}

TEST(LibTile, IntersticeLeavesAGap) {
  // Half the cell in both axes: a quarter of the area, centred in each cell.
  Image img = gen("tile_generator", squares({{"interstice", F4(0.5f, 0.f, 0.5f, 0.f)}}));
  EXPECT_NEAR(mean(img), 0.25, 0.005);
  EXPECT_FLOAT_EQ(*img.at(16, 16), 1.f);  // cell centre
  EXPECT_FLOAT_EQ(*img.at(2, 2), 0.f);    // cell corner
  EXPECT_FLOAT_EQ(*img.at(16 + 64, 16 + 96), 1.f);
}

TEST(LibTile, SizeModes) {
  // scale: fraction of the cell; scale_square: of the smaller side; absolute: UV.
  EXPECT_NEAR(
      mean(gen("tile_generator", squares({{"size_mode", I(1)}, {"pattern_size", F2(0.5f, 1.f)}}))),
      0.5, 0.005);
  EXPECT_NEAR(
      mean(gen("tile_generator",
               squares({{"x_amount", I(2)}, {"size_mode", I(2)}, {"pattern_size", F2(1.f, 1.f)}}))),
      0.5, 0.005);  // 2 × 4 cells of 64 × 32 px hold 32 × 32 squares
  EXPECT_NEAR(mean(gen("tile_generator", squares({{"size_mode", I(3)},
                                                  {"pattern_size_absolute", F2(0.125f, 0.125f)}}))),
              16 * 0.125 * 0.125, 0.005);
  // pixel: 8 px squares at 128 px.
  EXPECT_NEAR(mean(gen("tile_generator",
                       squares({{"size_mode", I(4)}, {"pattern_size_pixel", F2(8.f, 8.f)}}))),
              16 * 64.0 / (128 * 128), 0.005);
}

TEST(LibTile, ScaleGrowsCoverage) {
  auto cover = [](float s) {
    return mean(gen("tile_generator",
                    squares({{"interstice", F4(0.5f, 0.f, 0.5f, 0.f)}, {"scale", F(s)}})));
  };
  EXPECT_NEAR(cover(0.5f), 0.25 * 0.25, 0.005);
  EXPECT_LT(cover(0.5f), cover(1.f));
  EXPECT_LT(cover(1.f), cover(1.5f));
}

TEST(LibTile, RowOffsetMovesOddRowsByHalfACell) {
  Image img = gen("tile_generator",
                  squares({{"interstice", F4(0.5f, 0.f, 0.f, 0.f)}, {"position_offset", F(0.5f)}}));
  // Row 0: squares centred at x = 16 (+32k); row 1: shifted by 16 px.
  EXPECT_FLOAT_EQ(*img.at(16, 10), 1.f);
  EXPECT_FLOAT_EQ(*img.at(0, 10), 0.f);
  EXPECT_FLOAT_EQ(*img.at(32, 40), 1.f);
  EXPECT_FLOAT_EQ(*img.at(16, 40), 0.f);
  // Vertical offset shifts columns instead.
  Image v = gen("tile_generator", squares({{"interstice", F4(0.f, 0.f, 0.5f, 0.f)},
                                           {"position_offset", F(0.5f)},
                                           {"vertical_offset", B(true)}}));
  EXPECT_FLOAT_EQ(*v.at(10, 16), 1.f);
  EXPECT_FLOAT_EQ(*v.at(40, 32), 1.f);
  EXPECT_FLOAT_EQ(*v.at(40, 16), 0.f);
}

TEST(LibTile, MasksHideTheRightTiles) {
  EXPECT_NEAR(mean(gen("tile_generator", squares({{"checker_mask", B(true)}}))), 0.5, 1e-6);
  Image h = gen("tile_generator", squares({{"horizontal_mask", B(true)}}));
  EXPECT_FLOAT_EQ(*h.at(5, 10), 1.f);  // row 0 shown
  EXPECT_FLOAT_EQ(*h.at(5, 40), 0.f);  // row 1 hidden
  Image v = gen("tile_generator", squares({{"vertical_mask", B(true)}}));
  EXPECT_FLOAT_EQ(*v.at(10, 5), 1.f);
  EXPECT_FLOAT_EQ(*v.at(40, 5), 0.f);
  Image inv =
      gen("tile_generator", squares({{"horizontal_mask", B(true)}, {"invert_mask", B(true)}}));
  EXPECT_FLOAT_EQ(*inv.at(5, 10), 0.f);
  EXPECT_FLOAT_EQ(*inv.at(5, 40), 1.f);
  // Random mask hides about that fraction of 32 × 32 tiles.
  Image r =
      gen("tile_generator",
          {{"x_amount", I(32)}, {"y_amount", I(32)}, {"pattern", I(2)}, {"random_mask", F(0.3f)}});
  EXPECT_NEAR(mean(r), 0.7, 0.05);
}

TEST(LibTile, LuminanceRandomVariesTiles) {
  auto p = std::map<std::string, Value>{{"x_amount", I(8)}, {"y_amount", I(8)}, {"pattern", I(2)}};
  const double flat = tile_mean_variance(gen("tile_generator", p), 8, 8);
  p["luminance_random"] = F(1.f);
  Image img = gen("tile_generator", p);
  EXPECT_LT(flat, 1e-12);
  EXPECT_GT(tile_mean_variance(img, 8, 8), 0.04);  // uniform values have variance 1/12
  // Luminance by number: tile k of n has (k + 1) / n.
  Image num = gen("tile_generator", squares({{"luminance_by_number", B(true)}}));
  EXPECT_NEAR(*num.at(16, 16), 1.f / 16, 1e-6);
  EXPECT_NEAR(*num.at(16 + 32, 16 + 96), 14.f / 16, 1e-6);
  EXPECT_NEAR(mean(gen("tile_generator", squares({{"pattern_color", F(0.4f)}}))), 0.4, 1e-6);
}

TEST(LibTile, QuarterTurnsAndFreeRotationAgree) {
  auto grad = squares({{"pattern", I(10)}});
  auto a = grad, b = grad;
  a["pattern_rotation"] = I(1);
  b["rotation"] = F(0.25f);
  EXPECT_LT(max_abs_diff_f(gen("tile_generator", a), gen("tile_generator", b)), 1e-4f);
}

TEST(LibTile, BlendingModes) {
  // Overlapping tiles: add sums them, max keeps the brightest.
  auto p = squares({{"pattern", I(4)}, {"scale", F(1.8f)}, {"pattern_color", F(0.5f)}});
  const double add = mean(gen("tile_generator", p));
  p["blending_mode"] = I(2);
  const double mx = mean(gen("tile_generator", p));
  EXPECT_GT(add, mx + 0.05);
  // add_sub: a dark pattern darkens a mid-gray background.
  auto s = squares({{"blending_mode", I(3)},
                    {"background_color", F(0.5f)},
                    {"pattern_color", F(0.4f)},
                    {"interstice", F4(0.5f, 0.f, 0.5f, 0.f)}});
  Image img = gen("tile_generator", s);
  EXPECT_NEAR(*img.at(16, 16), 0.5f + (2 * 0.4f - 1) * 1.f, 1e-5f);
  EXPECT_NEAR(*img.at(1, 1), 0.5f, 1e-6f);
  // Opacity scales the stamps.
  EXPECT_NEAR(mean(gen("tile_generator", squares({{"global_opacity", F(0.25f)}}))), 0.25, 1e-6);
}

TEST(LibTile, SeededDrawsAndTheirOwnSeeds) {
  auto p = std::map<std::string, Value>{{"position_random", F2(0.3f, 0.3f)},
                                        {"scale_random", F(0.5f)},
                                        {"luminance_random", F(0.5f)}};
  Image a = gen("tile_generator", p), a2 = gen("tile_generator", p);
  EXPECT_EQ(max_abs_diff_f(a, a2), 0.f);
  auto q = p;
  q["randomseed"] = I(4);
  EXPECT_GT(mean_abs_diff(a, gen("tile_generator", q)), 0.01);
  // The scale seed changes only the scale draws: with scale_random 0 it has no effect.
  auto r = std::map<std::string, Value>{{"position_random", F2(0.3f, 0.3f)}};
  auto r2 = r;
  r2["scale_random_seed"] = I(9);
  EXPECT_EQ(max_abs_diff_f(gen("tile_generator", r), gen("tile_generator", r2)), 0.f);
}

TEST(LibTile, JitteredTilesStaySeamless) {
  Image img = gen("tile_generator", {{"pattern", I(4)},
                                     {"position_random", F2(0.5f, 0.5f)},
                                     {"rotation_random", F(0.3f)},
                                     {"scale", F(1.4f)},
                                     {"position_offset", F(0.37f)},
                                     {"position_offset_random", F(0.4f)}});
  EXPECT_LE(border_gradient(img), 2.0 * interior_gradient(img) + 1e-4);
}

TEST(LibTile, ImageInputsAreStamped) {
  NodeRun r;
  r.type = "tile_generator";
  r.size_log2 = 7;
  r.inputs["pattern_input_1"] = solid(128, 128, {0.7f});
  r.params = {{"pattern", I(1)},
              {"x_amount", I(4)},
              {"y_amount", I(4)},
              {"interstice", F4(0.5f, 0.f, 0.5f, 0.f)}};
  Image img = r.run();
  EXPECT_NEAR(*img.at(16, 16), 0.7f, 1e-5f);
  EXPECT_NEAR(*img.at(1, 1), 0.f, 1e-6f);
  EXPECT_NEAR(mean(img), 0.25 * 0.7, 0.01);
  // With two inputs cycling, neighbouring tiles alternate.
  r.inputs["pattern_input_2"] = solid(128, 128, {0.2f});
  r.params["pattern_input_number"] = I(2);
  r.params["pattern_input_distribution"] = I(1);
  Image two = r.run();
  EXPECT_NEAR(*two.at(16, 16), 0.7f, 1e-5f);
  EXPECT_NEAR(*two.at(48, 16), 0.2f, 1e-5f);
}

TEST(LibTile, BackgroundInputReplacesTheColour) {
  NodeRun r;
  r.type = "tile_generator";
  r.inputs["background"] = solid(128, 128, {0.3f});
  r.params = {{"pattern", I(2)},
              {"x_amount", I(4)},
              {"y_amount", I(4)},
              {"interstice", F4(0.5f, 0.f, 0.5f, 0.f)},
              {"pattern_color", F(0.5f)}};
  Image img = r.run();
  EXPECT_NEAR(*img.at(1, 1), 0.3f, 1e-6f);
  EXPECT_NEAR(*img.at(16, 16), 0.8f, 1e-5f);
}

}  // namespace
}  // namespace mm::test::libgen
