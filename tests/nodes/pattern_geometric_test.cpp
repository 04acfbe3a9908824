// Geometric patterns (pattern_geometric.cpp: star, cube 3D, meshes, bricks 1-3, gradients
// linear 3 / axial / radial / circular; splatters): the per-generator property table (golden
// at the defaults, every parameter changes the output, range, seams, seeds, thread count,
// resolution) and analytic checks of what each node means.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "nodes/lib_generator_props.h"
#include "nodes/pixel_test_util.h"
#include "support/corpus_binding.h"
#include "support/golden.h"

namespace mm::test::libgen::props {
namespace {

const std::vector<Spec>& specs() {
  static const std::vector<Spec> s = {
      {"star", false, false, {{{}, {{"branches", I(7)}}}, {{}, {{"scale", F(0.6f)}}}}},
      {"cube_3d",
       false,
       false,
       {{{}, {{"size", F3(0.5f, 1.f, 1.f)}}},
        {{}, {{"size", F3(1.f, 0.5f, 1.f)}}},
        {{}, {{"size", F3(1.f, 1.f, 0.5f)}}}}},
      {"mesh_1", false, true, {{{}, {{"Tiling", I(6)}}}, {{}, {{"Rotate_45_Degrees", B(true)}}}}},
      {"mesh_2", false, true, {{{}, {{"Tiling", I(6)}}}, {{}, {{"Rotate_45_Degrees", B(true)}}}}},
      {"brick_1",
       false,
       true,
       {{{}, {{"Tiling", I(2)}}}, {{}, {{"Bevel", F(0.5f)}}}, {{}, {{"Gap", F(0.2f)}}}}},
      {"brick_2",
       true,
       true,
       {{{}, {{"Tiling", I(2)}}},
        {{}, {{"Bevel", F(0.5f)}}},
        {{}, {{"Gap", F(0.2f)}}},
        {{}, {{"Lum_Var", F(0.f)}}},
        {{}, {{"Lum_seed", I(5)}}}}},
      {"brick_3",
       true,
       true,
       {{{}, {{"Tiling", I(2)}}},
        {{}, {{"Roundness", F(0.f)}}},
        {{}, {{"Lum_Var", F(0.9f)}}},
        {{}, {{"Lum_seed", I(5)}}}}},
      {"gradient_linear_3",
       false,
       true,
       {{{}, {{"Tiling", I(3)}}}, {{}, {{"position", F(0.2f)}}}, {{}, {{"rotation", I(1)}}}}},
      {"gradient_axial",
       false,
       false,
       {{{}, {{"point_1", F2(0.2f, 0.2f)}}}, {{}, {{"point_2", F2(0.5f, 1.f)}}}}},
      {"gradient_radial",
       false,
       true,
       {{{}, {{"point_1", F2(0.3f, 0.4f)}}}, {{}, {{"point_2", F2(0.5f, 0.9f)}}}}},
      {"gradient_circular", false, false, {{{}, {{"angle", F(0.3f)}}}}},
      {"polygon_2",
       false,
       false,
       {{{}, {{"Sides", I(5)}}},
        {{}, {{"Scale", F(0.6f)}}},
        {{}, {{"Tiling", I(2)}}},
        {{}, {{"Curve", F(-0.5f)}}},
        {{}, {{"Curve", F(0.5f)}}},
        {{}, {{"Gradient", F(0.5f)}}}}},
      {"alveolus", false, true, {{{}, {{"Tiling", I(4)}}}, {{}, {{"Interstice_Width", F(1.f)}}}}},
      {"splatter",
       false,  // nothing is random at the defaults; seeded draws are checked below
       true,
       {{{}, {{"Pattern_size_width", F(50.f)}}},
        {{}, {{"Pattern_size_height", F(50.f)}}},
        {{{"Pattern_size_width", F(50.f)}}, {{"Rotation", F(45.f)}}},
        {{{"Pattern_size_width", F(50.f)}}, {{"Rotation_Var", F(90.f)}}},
        {{}, {{"Gain", F(0.5f)}}},
        {{}, {{"Pan_X", F(3.f)}}},
        {{}, {{"Pan_Y", F(3.f)}}},
        {{}, {{"Disorder", F(30.f)}}},
        {{}, {{"Grid_Number", I(3)}}},
        {{{"Disorder", F(30.f)}}, {{"Disorder_Angle", F(90.f)}}},
        {{{"Disorder", F(30.f)}}, {{"Disorder_Random", B(true)}}},
        {{}, {{"Size_Var", F(0.5f)}}},
        {{}, {{"Output_Min", F(0.2f)}}},
        {{}, {{"Output_Max", F(0.5f)}}},
        {{}, {{"Background_color", F(0.3f)}}},
        {{}, {{"Lum_Var", F(0.5f)}}}}},
      {"scratches_1",
       true,
       false,
       {{{}, {{"Pattern_size_width", F(200.f)}}},
        {{}, {{"Pattern_size_height", F(300.f)}}},
        {{}, {{"Rotation", F(30.f)}}},
        {{}, {{"Rotation_Var", F(20.f)}}},
        {{}, {{"Disorder", F(60.f)}}},
        {{}, {{"Grid_Number", I(4)}}},
        {{}, {{"Size_Var", F(0.f)}}},
        {{}, {{"Lum_Var", F(0.f)}}}}},
  };
  return s;
}

GENERATOR_PROPERTY_SUITE(LibPattern2, specs, 7, 0.2);

TEST(LibPattern2, BadParametersAreUserErrorsNamingTheField) {
  struct Bad {
    const char* type;
    const char* param;
    Value value;
  };
  const Bad bad[] = {{"star", "branches", I(1)},
                     {"mesh_1", "Tiling", I(0)},
                     {"mesh_2", "Tiling", I(100000)},
                     {"brick_1", "Tiling", I(0)},
                     {"gradient_linear_3", "rotation", I(5)},
                     {"gradient_linear_3", "Tiling", I(-1)},
                     {"gradient_circular", "angle", F(std::nanf(""))}};
  for (const Bad& b : bad) {
    GenRun r;
    r.type = b.type;
    r.params[b.param] = b.value;
    Diagnostics diags;
    r.run(&diags);
    const std::string text = to_string(diags);
    EXPECT_NE(text.find(b.param), std::string::npos) << b.type << ": " << text;
  }
}

// ---------------------------------------------------------------------------------------------
// Analytic checks.

double star_area(int n, float scale) {
  const double r = 0.5 * scale, ri = 0.4 * r;
  return n * r * ri * std::sin(std::numbers::pi / n);  // 2n triangles (centre, tip, inner vertex)
}

TEST(LibStar, CoversTheStarPolygonArea) {
  for (int n : {3, 5, 8})
    for (float scale : {1.f, 0.6f}) {
      Image img = gen("star", {{"branches", I(n)}, {"scale", F(scale)}});
      EXPECT_NEAR(mean(img), star_area(n, scale), 0.003) << n << " branches, scale " << scale;
    }
}

TEST(LibStar, TipUpInnerVertexDown) {
  Image img = gen("star");
  EXPECT_FLOAT_EQ(*img.at(64, 64), 1.f);
  EXPECT_FLOAT_EQ(*img.at(64, 10), 1.f);   // on the upper tip, radius 0.42 < 0.5
  EXPECT_FLOAT_EQ(*img.at(64, 100), 0.f);  // below: between two tips, radius 0.28 > 0.2
  EXPECT_FLOAT_EQ(*img.at(0, 0), 0.f);
  // Mirror symmetric about the vertical axis.
  for (int y = 0; y < 128; y += 5)
    for (int x = 0; x < 64; x += 3) EXPECT_NEAR(*img.at(x, y), *img.at(127 - x, y), 1e-4f);
  // Scale 0 draws nothing.
  EXPECT_EQ(mean(gen("star", {{"scale", F(0.f)}})), 0.0);
}

TEST(LibCube3D, ThreeFacesInThreeGrays) {
  Image img = gen("cube_3d");
  // Screen point (sx, sy) in world units (image span 2, y up) to a pixel.
  auto px = [&](float sx, float sy) { return *img.at(int(64 + sx * 64), int(64 - sy * 64)); };
  EXPECT_FLOAT_EQ(px(0.f, 0.4f), 1.f);      // top face
  EXPECT_FLOAT_EQ(px(-0.3f, -0.3f), 0.6f);  // left face (+y)
  EXPECT_FLOAT_EQ(px(0.3f, -0.3f), 0.3f);   // right face (+x)
  EXPECT_FLOAT_EQ(*img.at(2, 2), 0.f);
  // The unit cube's silhouette is a hexagon of width sqrt2 and height 2 x 0.816 (world units):
  // its area 3 sqrt3 / 2 x (edge sqrt(2/3))^2 = sqrt3 covers sqrt3 / 4 of the image (span 2).
  double covered = 0;
  for (size_t i = 0; i < img.size(); ++i) covered += img.data()[i] > 0.f ? 1.0 : 0.0;
  EXPECT_NEAR(covered / img.size(), std::sqrt(3.0) / 4.0, 0.01);
  // A flat box shows only its top face.
  Image flat = gen("cube_3d", {{"size", F3(1.f, 1.f, 0.f)}});
  for (size_t i = 0; i < flat.size(); ++i) {
    if (flat.data()[i] > 0.f) {
      ASSERT_GT(flat.data()[i], 0.24f);  // at least a quarter-covered pixel of a white face
    }
  }
  EXPECT_FLOAT_EQ(*flat.at(64, 64), 1.f);
}

TEST(LibMesh, PlainWeaveHeights) {
  Image img = gen("mesh_1");                  // Tiling 4: 8 wires of 16 px per side
  EXPECT_NEAR(*img.at(8, 8), 1.f, 0.01f);     // crossing (0, 0): the upper wire's crest
  EXPECT_NEAR(*img.at(24, 8), 1.f, 0.01f);    // crossing (1, 0), the other wire on top
  EXPECT_FLOAT_EQ(*img.at(0, 0), 0.f);        // the hole between wires
  EXPECT_NEAR(*img.at(16, 8), 0.75f, 0.03f);  // horizontal wire half way between crossings
  // Over and under: 3 px to the right of crossing (0, 0) the horizontal wire (on top) is still
  // near its crest; right of crossing (1, 0) the vertical wire on top falls off across.
  EXPECT_GT(*img.at(11, 8), *img.at(27, 8) + 0.03f);
  // Tiling 2 repeats every 64 px; the 45-degree version still tiles.
  Image two = gen("mesh_1", {{"Tiling", I(2)}});
  for (int y = 0; y < 128; y += 7)
    for (int x = 0; x < 64; x += 5) EXPECT_NEAR(*two.at(x, y), *two.at(x + 64, y), 1e-5f);
  Image diag = gen("mesh_1", {{"Rotate_45_Degrees", B(true)}});
  EXPECT_LE(border_gradient(diag), 2.0 * interior_gradient(diag) + 1e-4);
}

TEST(LibMesh, PerforatedPlate) {
  Image img = gen("mesh_2");
  EXPECT_FLOAT_EQ(*img.at(16, 16), 0.f);  // hole centre
  EXPECT_FLOAT_EQ(*img.at(0, 0), 1.f);    // plate between holes
  // One hole per cell: the mean is the same for any tiling (up to rim antialiasing).
  EXPECT_NEAR(mean(gen("mesh_2", {{"Tiling", I(2)}})), mean(img), 0.02);
}

TEST(LibBrick, RunningBondWithMortar) {
  Image img = gen("brick_1");             // 4 x 8 bricks: 32 x 16 px
  EXPECT_FLOAT_EQ(*img.at(16, 8), 1.f);   // row 0, brick centre
  EXPECT_LT(*img.at(31, 8), 0.1f);        // row 0, joint between two bricks
  EXPECT_FLOAT_EQ(*img.at(31, 24), 1.f);  // row 1 is offset by half a brick: a brick centre
  EXPECT_LT(*img.at(16, 0), 0.1f);        // mortar between rows
  // Lum_Var 0 gives brick 1 exactly; random brightness makes bricks differ.
  Image plain = gen("brick_2", {{"Lum_Var", F(0.f)}});
  EXPECT_EQ(max_abs_diff_f(plain, img), 0.f);
  EXPECT_GT(tile_mean_variance(gen("brick_2"), 4, 8), 1e-3);
  EXPECT_LT(tile_mean_variance(img, 4, 8), 1e-8);
}

TEST(LibBrick, Brick3RoundnessRoundsCorners) {
  Image sharp = gen("brick_3", {{"Roundness", F(0.f)}, {"Lum_Var", F(0.f)}});
  Image round = gen("brick_3", {{"Roundness", F(1.f)}, {"Lum_Var", F(0.f)}});
  // Near a brick corner the round version is lower; at mid edge both agree.
  EXPECT_LT(*round.at(2, 2), *sharp.at(2, 2) - 0.2f);
  EXPECT_NEAR(*round.at(16, 2), *sharp.at(16, 2), 1e-5f);
  EXPECT_FLOAT_EQ(*sharp.at(16, 8), 1.f);
}

TEST(LibGradient2, Linear3IsATrianglePerRepetition) {
  const int n = 128;
  for (int tiling : {1, 3})
    for (float pos : {0.5f, 0.2f, 0.f, 1.f})
      for (int rot : {0, 1}) {
        Image img = gen("gradient_linear_3",
                        {{"Tiling", I(tiling)}, {"position", F(pos)}, {"rotation", I(rot)}});
        for (int y = 0; y < n; y += 7)
          for (int x = 0; x < n; x += 5) {
            const float s = rot == 0 ? 1.f - (y + 0.5f) / n : (x + 0.5f) / n;
            const float t = tiling * s - std::floor(tiling * s);
            const float want = pos <= 0.f   ? 1.f - t
                               : pos >= 1.f ? t
                                            : std::min(t / pos, (1.f - t) / (1.f - pos));
            EXPECT_NEAR(*img.at(x, y), want, 1e-5f);
          }
      }
}

TEST(LibGradient2, AxialRadialCircular) {
  const int n = 128;
  Image ax = gen("gradient_axial", {{"point_1", F2(0.25f, 0.25f)}, {"point_2", F2(0.75f, 0.75f)}});
  Image rad = gen("gradient_radial", {{"point_1", F2(0.4f, 0.5f)}, {"point_2", F2(0.4f, 0.9f)}});
  Image circ = gen("gradient_circular", {{"angle", F(0.25f)}});
  for (int y = 0; y < n; y += 3)
    for (int x = 0; x < n; x += 7) {
      const float u = (x + 0.5f) / n, v = (y + 0.5f) / n;
      EXPECT_NEAR(*ax.at(x, y), std::clamp(((u - 0.25f) + (v - 0.25f)) / 1.f, 0.f, 1.f), 1e-5f);
      EXPECT_NEAR(*rad.at(x, y), std::max(0.f, 1.f - std::hypot(u - 0.4f, v - 0.5f) / 0.4f), 1e-5f);
      const float a = std::atan2(0.5f - v, u - 0.5f) / (2 * std::numbers::pi_v<float>)-0.25f;
      EXPECT_NEAR(*circ.at(x, y), a - std::floor(a), 1e-4f);
    }
  // Default axial: a left-to-right ramp.
  Image def = gen("gradient_axial");
  EXPECT_NEAR(*def.at(0, 40), 0.5f / n, 1e-5f);
  EXPECT_NEAR(*def.at(127, 90), 127.5f / n, 1e-5f);
  // Coincident points: black, not a division by zero.
  EXPECT_EQ(mean(gen("gradient_axial", {{"point_2", F2(0.f, 0.5f)}})), 0.0);
  EXPECT_EQ(mean(gen("gradient_radial", {{"point_2", F2(0.5f, 0.5f)}})), 0.0);
}

TEST(LibPolygon2, AreaFollowsSidesCurveAndGradient) {
  const double pi = std::numbers::pi;
  // Circumradius 0.5: a regular n-gon covers n / 2 x 0.25 x sin(2 pi / n).
  for (int n : {3, 6, 8})
    EXPECT_NEAR(mean(gen("polygon_2", {{"Sides", I(n)}})), n / 2.0 * 0.25 * std::sin(2 * pi / n),
                0.004)
        << n;
  // Curve 1 is the circumscribed disc; a hollow curve covers less than the polygon.
  EXPECT_NEAR(mean(gen("polygon_2", {{"Curve", F(1.f)}})), pi / 4, 0.004);
  const double hex = mean(gen("polygon_2"));
  EXPECT_LT(mean(gen("polygon_2", {{"Curve", F(-1.f)}})), hex - 0.1);
  // The gradient ramps from the rim: the centre stays white, the mean drops.
  Image g = gen("polygon_2", {{"Gradient", F(0.5f)}});
  EXPECT_FLOAT_EQ(*g.at(64, 64), 1.f);
  EXPECT_LT(mean(g), hex - 0.05);
  // Tiling 2 repeats every 64 px.
  Image two = gen("polygon_2", {{"Tiling", I(2)}});
  for (int y = 0; y < 64; y += 3)
    for (int x = 0; x < 128; x += 5) EXPECT_FLOAT_EQ(*two.at(x, y), *two.at(x, y + 64));
}

TEST(LibAlveolus, DomedCellsBetweenWalls) {
  Image img = gen("alveolus");
  float mn = 1.f, mx = 0.f;
  size_t walls = 0;
  for (size_t i = 0; i < img.size(); ++i) {
    mn = std::min(mn, img.data()[i]);
    mx = std::max(mx, img.data()[i]);
    walls += img.data()[i] == 0.f;
  }
  EXPECT_EQ(mn, 0.f);
  EXPECT_GT(mx, 0.95f);
  // Thinner walls: fewer black pixels; no walls at all at 0 width (only the exact bisectors).
  Image thin = gen("alveolus", {{"Interstice_Width", F(0.2f)}});
  size_t thin_walls = 0;
  for (size_t i = 0; i < thin.size(); ++i) thin_walls += thin.data()[i] == 0.f;
  EXPECT_LT(thin_walls, walls);
  EXPECT_GT(walls, img.size() / 20);
}

TEST(LibSplatter, StampsOnAGridOfTwoToTheGridNumber) {
  // Defaults: 16 x 16 bell spots filling their 8 px cells; one bell per cell, peak at the centre.
  Image img = gen("splatter");
  const float peak = *img.at(4, 4);
  // The bell (1 - r^2)^4 seen half a pixel off its centre (r = sqrt2 x 0.5 / 4).
  EXPECT_NEAR(peak, std::pow(1.f - 2.f * 0.125f * 0.125f, 4.f), 1e-4f);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) EXPECT_FLOAT_EQ(*img.at(8 * i + 4, 8 * j + 4), peak);
  EXPECT_NEAR(*img.at(0, 0), 0.f, 1e-6f);
  // Output levels map [0, 1] to [Output_Min, Output_Max].
  Image lv = gen("splatter", {{"Output_Min", F(0.2f)}, {"Output_Max", F(0.6f)}});
  EXPECT_NEAR(*lv.at(0, 0), 0.2f, 1e-6f);
  EXPECT_NEAR(*lv.at(4, 4), 0.2f + 0.4f * peak, 1e-5f);
  // Pan moves everything by a whole number of pixels: 12.5% of 128 px is 16 px.
  Image pan = gen("splatter", {{"Pan_X", F(12.5f)}, {"Grid_Number", I(2)}});
  Image ref = gen("splatter", {{"Grid_Number", I(2)}});
  for (int y = 0; y < 128; y += 5)
    for (int x = 0; x < 128; x += 3) EXPECT_NEAR(*pan.at((x + 16) % 128, y), *ref.at(x, y), 1e-5f);
}

TEST(LibSplatter, SourceIsStampedAndDisorderIsSeeded) {
  // A 128 px horizontal ramp stamped at Grid_Number 3 (16 px cells) with nearest sampling:
  // output pixel x samples the source at (x mod 16 + 0.5) / 16, i.e. source pixel
  // 8 (x mod 16) + 4, in every cell.
  Image src = gray_image(128, 128, [](int x, int) { return (x + 0.5f) / 128.f; });
  NodeRun r;
  r.type = "splatter";
  r.inputs["Source"] = src;
  r.params = {{"Grid_Number", I(3)}, {"image_input_filtering", I(2)}};
  Image out = r.run();
  ASSERT_EQ(out.width(), 128);
  for (int y = 0; y < 128; y += 7)
    for (int x = 0; x < 128; x += 3)
      EXPECT_NEAR(*out.at(x, y), (8 * (x % 16) + 4.5f) / 128.f, 1e-5f) << x << "," << y;
  // Bilinear sampling of the same ramp gives the continuous ramp value.
  r.params["image_input_filtering"] = I(1);
  Image bil = r.run();
  for (int x = 0; x < 128; x += 3) EXPECT_NEAR(*bil.at(x, 40), (x % 16 + 0.5f) / 16.f, 1e-5f);
  // Disorder draws: same seed identical, different seeds differ.
  Params p = {{"Disorder", F(40.f)}, {"Disorder_Random", B(true)}, {"Rotation_Var", F(90.f)}};
  Params p7 = p;
  p7["randomseed"] = I(7);
  EXPECT_EQ(max_abs_diff_f(gen("splatter", p), gen("splatter", p)), 0.f);
  EXPECT_GT(mean_abs_diff(gen("splatter", p), gen("splatter", p7)), 0.01);
}

TEST(LibScratches, ThinStrokesThatTile) {
  Image img = gen("scratches_1");
  // Mostly black with a minority of lit pixels.
  size_t lit = 0;
  for (size_t i = 0; i < img.size(); ++i) lit += img.data()[i] > 0.05f;
  EXPECT_GT(lit, img.size() / 50);
  EXPECT_LT(lit, img.size() / 2);
  // Periodic: the same strokes at two sizes line up, and the border is no seam.
  EXPECT_LE(border_gradient(img), 2.0 * interior_gradient(img) + 1e-4);
  // Lum_Var 0 and no shortening: every stroke centre reaches full brightness.
  Image full = gen("scratches_1", {{"Lum_Var", F(0.f)}, {"Size_Var", F(0.f)}});
  float mx = 0.f;
  for (size_t i = 0; i < full.size(); ++i) mx = std::max(mx, full.data()[i]);
  EXPECT_GT(mx, 0.9f);
}

TEST(LibSplatterColor, ColoredStampsOverTheBackground) {
  NodeRun r;
  r.type = "splatter_color";
  r.size_log2 = 7;
  r.params = {{"Background_Color", Value{Float4{0.2f, 0.3f, 0.4f, 1.f}}}};
  Image img = r.run();
  ASSERT_EQ(img.channels(), 4);
  ASSERT_EQ(img.width(), 128);
  expect_golden("lib/splatter_color", img);
  // A disc per cell: white at the centres, the background colour at the corners.
  EXPECT_NEAR(img.at(4, 4)[0], 1.f, 1e-5f);
  EXPECT_NEAR(img.at(0, 0)[0], 0.2f, 1e-5f);
  EXPECT_NEAR(img.at(0, 0)[2], 0.4f, 1e-5f);
  // A red source keeps its colour; Color_Var varies it per stamp, seeded.
  NodeRun red = r;
  red.inputs["Source"] =
      color_image(16, 16, [](int, int, int c) { return c == 0 || c == 3 ? 1.f : 0.f; });
  red.params["outputsize"] = Value{Int2{7, 7}};
  red.inherit["outputsize"] = Inherit::Absolute;
  Image rimg = red.run();
  EXPECT_NEAR(rimg.at(4, 4)[0], 1.f, 1e-5f);
  EXPECT_NEAR(rimg.at(4, 4)[1], 0.f, 1e-5f);
  NodeRun var = red;
  var.params["Color_Var"] = Value{0.8f};
  Image v0 = var.run();
  var.params["randomseed"] = Value{int32_t{3}};
  Image v3 = var.run();
  EXPECT_GT(mean_abs_diff(rimg, v0), 1e-3);
  EXPECT_GT(mean_abs_diff(v0, v3), 1e-3);
  EXPECT_TRUE(all_in_unit_range(v0));
}

// Seeds and seams, which the generic property table does not cover for this colour node: the
// same seed gives the same picture, another seed another one, and the picture tiles.
TEST(LibSplatterColor, SeededAndSeamless) {
  NodeRun r;
  r.type = "splatter_color";
  r.size_log2 = 7;
  r.inputs["Source"] = color_image(16, 16, [](int x, int y, int c) {
    return c == 3 ? 1.f : 0.2f + 0.6f * float((x + 2 * y + 5 * c) % 16) / 15.f;
  });
  r.params = {{"Color_Var", Value{0.8f}}, {"randomseed", Value{int32_t{1}}}};
  const Image a = r.run(), again = r.run();
  EXPECT_EQ(max_abs_diff_f(a, again), 0.f);
  r.params["randomseed"] = Value{int32_t{7}};
  EXPECT_GT(mean_abs_diff(a, r.run()), 1e-3);
  EXPECT_GT(interior_gradient(a), 0.0);
  EXPECT_LE(border_gradient(a), 2.0 * interior_gradient(a) + 1e-4);
}

// The corpus instances of these nodes bind to their catalog entries (not kept as custom nodes).
TEST(LibPattern2Corpus, InstancesBindToTheCatalog) {
  if (!std::filesystem::exists(corpus_dir())) GTEST_SKIP() << "no corpus";
  const char* files[] = {
      "Synthoid__substance-for-unity-extensions/Substances/Examples/Core/EngineInitialization.sbs",
      "Synthoid__substance-for-unity-extensions/Substances/Unit Tests/UnitTests.sbs",
      "leegoonz__MaterialX_batchInstall/sdmatxplugin/data/samples/Floor/Floor.sbs",
      "grondag__Hard-Science-Old/textures/procedural/Bricks.sbs",
      "grondag__Hard-Science-Old/textures/procedural/stone.sbs",
      "grondag__Hard-Science-Old/textures/procedural/Basalt_multi.sbs",
      "frugbug__sd-nodes-fj/icon_base/icon_base.sbs",
      "frugbug__sd-nodes-fj/highpass_hq/highpass_hq.sbs",
      "frugbug__sd-nodes-fj/pyramid_custom/pyramid_custom.sbs",
      "frugbug__sd-nodes-fj/rock_generator/rock_generator.sbs",
      "gbtunney__gbt-substance2023/packages/sd-utilities/src/GBT_Angle_Mask.sbs",
      "gbtunney__gbt-substance2023/packages/sd-utilities/src/GBT_Rickrack.sbs",
      "gbtunney__gbt-substance2023/packages/sd-utilities/tests/GBT_Repeater_Tests.sbs",
      "i-yam-jeremy__sd-l-system/L-System.sbs"};
  const std::map<std::string, size_t> want = {{"star", 4},
                                              {"cube_3d", 1},
                                              {"mesh_1", 1},
                                              {"brick_3", 1},
                                              {"scratches_1", 1},
                                              {"fur_2", 1},
                                              {"alveolus", 1},
                                              {"gradient_axial", 2},
                                              {"gradient_radial", 3},
                                              {"gradient_circular", 2},
                                              {"gradient_linear_3", 3},
                                              {"polygon_2", 2}};
  CorpusBindingQuery q;
  for (const auto& [name, count] : want) q.types.push_back(name);
  q.files.assign(std::begin(files), std::end(files));
  const CorpusBinding b = corpus_binding(q);
  expect_bound(b, want);
}

}  // namespace
}  // namespace mm::test::libgen::props
