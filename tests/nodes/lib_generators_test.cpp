// Properties every library generator must have, checked over one table: a golden image at the
// defaults, every parameter changing the output, seamless tiling, seeding, [0, 1] range,
// independence from the thread count and (for the continuous ones) from the resolution.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "nodes/lib_generator_props.h"
#include "support/golden.h"

namespace mm::test::libgen::props {
namespace {

const std::vector<Spec>& specs() {
  static const std::vector<Spec> s = {
      {"perlin_noise", true, true, {{{}, {{"scale", I(8)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"clouds_1", true, true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"clouds_2", true, true, {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"fractal_sum_base",
       true,
       true,
       {{{}, {{"roughness", F(0.8f)}}},
        {{}, {{"min_level", I(2)}}},
        {{}, {{"max_level", I(5)}}},
        {{}, {{"disorder", F(0.3f)}}},
        {{}, {{"contrast", F(0.5f)}}},
        {{}, {{"global_opacity", F(1.5f)}}}}},
      {"bnw_spots_1",
       true,
       true,
       {{{}, {{"scale", I(3)}}}, {{}, {{"disorder", F(0.3f)}}}, {{}, {{"roughness", F(0.9f)}}}}},
      {"gaussian_noise", true, true, {{{}, {{"scale", I(4)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"white_noise", true, false, {}},
      {"cells_1", true, true, {{{}, {{"scale", I(8)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"crystal_1", true, true, {{{}, {{"scale", I(4)}}}, {{}, {{"disorder", F(0.3f)}}}}},
      {"gradient_linear_1", false, false, {{{}, {{"Tiling", I(3)}}}, {{}, {{"rotation", I(1)}}}}},
      {"gradient_linear_2", false, true, {{{}, {{"Tiling", I(3)}}}, {{}, {{"rotation", I(1)}}}}},
      {"shape",
       false,
       false,
       {{{{"Pattern", I(2)}}, {{"Tiling", I(2)}}},
        {{}, {{"Pattern", I(2)}}},
        {{{"Pattern", I(8)}}, {{"Pattern_Specific", F(0.5f)}}},
        {{}, {{"Size", F(0.5f)}}},
        {{}, {{"Size_xy", Value{Float2{0.5f, 1.f}}}}},
        {{{"Size", F(0.6f)}}, {{"Angle", F(0.1f)}}},
        {{{"Size", F(0.6f)}}, {{"Rotation", B(true)}}}}},
      {"checker", false, false, {{{}, {{"Tiling", I(2)}}}}},
      {"stripes",
       false,
       false,
       {{{}, {{"Stripes", I(4)}}},
        {{}, {{"Width", F(0.3f)}}},
        {{}, {{"Softness", F(0.5f)}}},
        {{}, {{"Shift", I(0)}}},
        {{}, {{"Align", I(1)}}},
        {{}, {{"Filtering", B(false)}}}}},
      {"anisotropic_noise",
       true,
       true,
       {{{}, {{"X_Amount", I(4)}}},
        {{}, {{"Y_Amount", I(32)}}},
        {{{"Y_Amount", I(32)}}, {{"Y_Amount_By_Resolution", B(true)}}},
        {{}, {{"rotate", B(true)}}},
        {{}, {{"Smoothness", F(0.3f)}}},
        {{}, {{"Smoothness_Interpolation", F(1.f)}}},
        {{}, {{"disorder", F(0.3f)}}}}},
      {"directional_noise",
       true,
       true,
       {{{}, {{"scale", I(4)}}},
        {{}, {{"disorder", F(0.3f)}}},
        {{}, {{"angle", F(0.25f)}}},
        {{}, {{"angle_random", F(0.2f)}}}}},
      {"moisture_noise",
       true,
       true,
       {{{}, {{"scale", I(2)}}},
        {{}, {{"disorder", F(0.3f)}}},
        {{}, {{"pattern_size", Value{Float2{2.f, 1.f}}}}},
        {{{"pattern_size", Value{Float2{2.f, 1.f}}}}, {{"pattern_angle", F(0.2f)}}},
        {{{"pattern_size", Value{Float2{2.f, 1.f}}}}, {{"pattern_angle_random", F(0.3f)}}},
        {{}, {{"global_opacity", F(0.5f)}}}}},
      {"brick_generator",
       false,  // nothing is random at the defaults; seeded draws are tested in lib_pattern_test
       true,
       {{{}, {{"Bricks", Value{Int2{8, 16}}}}},
        {{}, {{"Bevel", Value{Float4{0.2f, 0.2f, 0.f, 0.f}}}}},
        {{}, {{"Bevel", Value{Float4{0.5f, 0.5f, 1.f, 0.f}}}}},
        {{}, {{"Bevel", Value{Float4{0.5f, 0.5f, 0.f, 1.f}}}}},
        {{}, {{"Keep_Ratio", B(false)}}},
        {{}, {{"Gap", Value{Float2{0.1f, 0.1f}}}}},
        {{}, {{"Middle_Size", Value{Float2{0.3f, 0.5f}}}}},
        {{}, {{"Height", Value{Float4{0.2f, 1.f, 0.f, 1.f}}}}},
        {{{"Height", Value{Float4{0.2f, 1.f, 0.f, 1.f}}}},
         {{"Height", Value{Float4{0.2f, 1.f, 0.8f, 1.f}}}}},
        {{}, {{"Slope", Value{Float4{0.5f, 0.5f, 0.f, 1.f}}}}},
        {{{"Slope", Value{Float4{0.5f, 0.5f, 0.f, 1.f}}}},
         {{"Slope", Value{Float4{0.5f, 0.5f, 0.8f, 1.f}}}}},
        {{}, {{"offset", Value{Float2{0.25f, 0.f}}}}},
        {{}, {{"offset", Value{Float2{0.5f, 0.5f}}}}}}},
      {"polygon_1",
       false,
       false,
       {{{}, {{"Sides", I(4)}}},
        {{}, {{"Explode", F(0.1f)}}},
        {{}, {{"TriangleSize", Value{Float2{1.f, 0.5f}}}}},
        {{}, {{"Scale", F(0.5f)}}}}},
      {"tile_generator",
       false,  // at the defaults nothing is random; seeded draws are tested in lib_tile_test
       true,
       {{{}, {{"x_amount", I(5)}}},
        {{}, {{"y_amount", I(5)}}},
        {{}, {{"pattern", I(3)}}},
        {{}, {{"pattern_specific", Value{Float2{0.6f, 0.f}}}}},
        {{{"pattern", I(10)}}, {{"pattern_rotation", I(1)}}},
        {{{"pattern", I(10)}}, {{"pattern_rotation_random", F(0.5f)}}},
        {{{"pattern", I(10)}}, {{"pattern_quincunx_flip", B(true)}}},
        {{{"pattern", I(10)}}, {{"pattern_symmetry_random", F(0.5f)}}},
        {{{"pattern", I(10)}, {"pattern_symmetry_random", F(0.5f)}},
         {{"pattern_symmetry_random_mode", I(2)}}},
        {{{"interstice", Value{Float4{0.3f, 0.f, 0.3f, 0.f}}}}, {{"size_mode", I(1)}}},
        {{}, {{"middle_size", Value{Float2{0.3f, 0.5f}}}}},
        {{}, {{"interstice", Value{Float4{0.3f, 0.f, 0.3f, 0.f}}}}},
        {{{"interstice", Value{Float4{0.3f, 0.f, 0.3f, 0.f}}}},
         {{"interstice", Value{Float4{0.3f, 1.f, 0.3f, 1.f}}}}},
        {{{"size_mode", I(1)}}, {{"pattern_size", Value{Float2{0.5f, 0.5f}}}}},
        {{{"size_mode", I(3)}}, {{"pattern_size_absolute", Value{Float2{0.05f, 0.05f}}}}},
        {{{"size_mode", I(4)}}, {{"pattern_size_pixel", Value{Float2{8.f, 8.f}}}}},
        {{}, {{"pattern_size_random", Value{Float2{0.5f, 0.5f}}}}},
        {{}, {{"scale", F(0.5f)}}},
        {{}, {{"scale_random", F(0.5f)}}},
        {{{"scale_random", F(0.5f)}}, {{"scale_random_seed", I(3)}}},
        {{}, {{"position_offset", F(0.5f)}}},
        {{}, {{"position_offset_random", F(0.5f)}}},
        {{{"position_offset_random", F(0.5f)}}, {{"offset_random_seed", I(3)}}},
        {{{"position_offset", F(0.5f)}}, {{"vertical_offset", B(true)}}},
        {{}, {{"position_random", Value{Float2{0.3f, 0.3f}}}}},
        {{}, {{"global_offset", Value{Float2{0.05f, 0.f}}}}},
        {{}, {{"rotation", F(0.1f)}}},
        {{}, {{"rotation_random", F(0.2f)}}},
        {{}, {{"pattern_color", F(0.5f)}}},
        {{}, {{"luminance_random", F(0.8f)}}},
        {{}, {{"luminance_by_number", B(true)}}},
        {{{"scale_random", F(0.5f)}}, {{"luminance_by_scale", B(true)}}},
        {{}, {{"checker_mask", B(true)}}},
        {{}, {{"horizontal_mask", B(true)}}},
        {{}, {{"vertical_mask", B(true)}}},
        {{}, {{"random_mask", F(0.5f)}}},
        {{{"checker_mask", B(true)}}, {{"invert_mask", B(true)}}},
        {{{"pattern", I(4)}, {"scale", F(1.5f)}, {"pattern_color", F(0.5f)}},
         {{"blending_mode", I(2)}}},
        {{{"interstice", Value{Float4{0.3f, 0.f, 0.3f, 0.f}}}}, {{"background_color", F(0.3f)}}},
        {{}, {{"global_opacity", F(0.5f)}}}}},
  };
  return s;
}

GENERATOR_PROPERTY_SUITE(LibGenerator, specs, 7, 0.2);

TEST(LibGenerator, BadParametersAreUserErrorsNamingTheField) {
  struct Bad {
    const char* type;
    const char* param;
    Value value;
  };
  const Bad bad[] = {{"perlin_noise", "scale", I(-3)},        {"clouds_2", "scale", I(0)},
                     {"cells_1", "scale", I(100000)},         {"gradient_linear_1", "Tiling", I(0)},
                     {"gradient_linear_1", "rotation", I(9)}, {"shape", "Pattern", I(40)},
                     {"fractal_sum_base", "max_level", I(40)}};
  for (const Bad& b : bad) {
    GenRun r;
    r.type = b.type;
    r.params[b.param] = b.value;
    Diagnostics diags;
    Image img = r.run(&diags);
    const std::string text = to_string(diags);
    EXPECT_NE(text.find(b.param), std::string::npos) << b.type << ": " << text;
  }
  // max_level below min_level names max_level.
  GenRun r;
  r.type = "fractal_sum_base";
  r.params = {{"min_level", I(6)}, {"max_level", I(3)}};
  Diagnostics diags;
  r.run(&diags);
  EXPECT_NE(to_string(diags).find("max_level"), std::string::npos) << to_string(diags);
}

}  // namespace
}  // namespace mm::test::libgen::props
