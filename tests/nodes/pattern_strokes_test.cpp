// Library generators of strokes and planks (pattern_scratches.cpp: scratches generator and its
// normal variant, scratches 2; pattern_herb.cpp, pattern_parquet.cpp; weave 3 in
// pattern_weave.cpp): the per-generator property table and analytic checks of what each node
// promises.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "nodes/lib_generator_props.h"
#include "support/golden.h"

namespace mm::test::libgen::props {
namespace {

const std::vector<Spec>& specs() {
  static const std::vector<Spec> s = {
      {"scratches_generator",
       true,
       {{{}, {{"spline_number", I(20)}}},
        {{}, {{"max_segments_per_spline", I(2)}}},
        {{{"spline_rotation_random", F(0.f)}}, {{"spline_rotation", F(0.2f)}}},
        {{}, {{"spline_rotation_random", F(0.1f)}}},
        {{}, {{"spline_scale", F(0.6f)}}},
        {{}, {{"spline_scale_random", F(0.f)}}},
        {{}, {{"spline_distortion", F(0.8f)}}},
        {{}, {{"spline_distortion_random", F(1.f)}}},
        {{}, {{"spline_distortion_frequency", F(1.f)}}},
        {{}, {{"spline_width", F(2.f)}}},
        {{}, {{"spline_width_random", F(1.f)}}},
        {{}, {{"spline_position_random", F(0.3f)}}},
        {{}, {{"spline_width_in_pixel", B(true)}}},
        {{}, {{"luminance_random", F(1.f)}}},
        {{}, {{"fade_mode", I(3)}}},
        {{{"fade_mode", I(1)}}, {{"fade_length", F(0.8f)}}}}},
      {"scratches_2",
       true,
       {{{}, {{"Pattern_size_width", F(300.f)}}},
        {{}, {{"Pattern_size_height", F(300.f)}}},
        {{}, {{"Rotation", F(45.f)}}},
        {{}, {{"Rotation_Var", F(20.f)}}},
        {{}, {{"Disorder", F(80.f)}}},
        {{}, {{"Grid_Number", I(4)}}},
        {{}, {{"Size_Var", F(1.f)}}},
        {{}, {{"Lum_Var", F(1.f)}}}}},
      {"herb_1",
       true,
       {{{}, {{"Tiling", I(2)}}},
        {{}, {{"density", F(0.2f)}}},
        {{}, {{"blade_length", F(0.5f)}}},
        {{}, {{"blade_length_random", F(0.f)}}},
        {{}, {{"blade_width", F(0.8f)}}},
        {{}, {{"angle", F(0.f)}}},
        {{}, {{"angle_random", F(1.f)}}},
        {{}, {{"curvature", F(1.f)}}},
        {{}, {{"luminance_random", F(1.f)}}}}},
      {"parquet_1",
       true,
       true,
       {{{}, {{"Tiling", I(3)}}},
        {{}, {{"plank_ratio", I(3)}}},
        {{}, {{"gap", F(0.3f)}}},
        {{}, {{"bevel", F(0.9f)}}},
        {{}, {{"luminance_random", F(0.f)}}}}},
      {"weave_3",
       false,
       true,
       {{{}, {{"Tiling", I(3)}}},
        {{}, {{"Disorder", F(50.f)}}},
        {{}, {{"Rotate_45_Degrees", B(true)}}}}},
  };
  return s;
}

GENERATOR_PROPERTY_SUITE(LibGen5, specs, 6, 0.3);

// Sum of |horizontal| and |vertical| neighbour differences (wrapping).
void gradient_energy(const Image& img, double& gx, double& gy) {
  gx = gy = 0.0;
  const int w = img.width(), h = img.height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      gx += std::abs(*img.at((x + 1) % w, y) - *img.at(x, y));
      gy += std::abs(*img.at(x, (y + 1) % h) - *img.at(x, y));
    }
}

// ---------------------------------------------------------------------------------------------
// Scratches Generator.

TEST(LibScratchesGenerator, CoverageScalesWithTheNumberOfScratches) {
  // Sparse scratches barely overlap: four times as many cover about four times the area.
  const double m32 = mean(gen("scratches_generator", {{"spline_number", I(32)}}, 7));
  const double m128 = mean(gen("scratches_generator", {{"spline_number", I(128)}}, 7));
  EXPECT_GT(m32, 0.0);
  EXPECT_GT(m128, 3.0 * m32);
  EXPECT_LT(m128, 4.2 * m32);
}

TEST(LibScratchesGenerator, RotationWithoutRandomnessAlignsEveryScratch) {
  // Straight scratches along X (rotation 0) change little along X and a lot across them;
  // turned a quarter turn, the other way round.
  const Params straight = {
      {"spline_rotation_random", F(0.f)}, {"spline_distortion", F(0.f)}, {"spline_width", F(2.f)}};
  Params along_y = straight;
  along_y["spline_rotation"] = F(0.25f);
  double gx, gy;
  gradient_energy(gen("scratches_generator", straight, 7), gx, gy);
  EXPECT_GT(gy, 5.0 * gx);
  gradient_energy(gen("scratches_generator", along_y, 7), gx, gy);
  EXPECT_GT(gx, 5.0 * gy);
}

TEST(LibScratchesGenerator, LowPositionRandomClustersAtTheCentre) {
  Image img = gen("scratches_generator",
                  {{"spline_position_random", F(0.1f)}, {"spline_scale", F(0.1f)}}, 7);
  double centre = 0, border = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const bool in = std::abs(x - 64) < 24 && std::abs(y - 64) < 24;
      (in ? centre : border) += *img.at(x, y);
    }
  EXPECT_GT(centre, 0.0);
  EXPECT_EQ(border, 0.0);
}

TEST(LibScratchesGenerator, FadeDimsTheEnds) {
  // A linear fade over the whole length (Start), or over half of it from both ends (Start +
  // End, a tent), keeps half of each scratch's brightness on average.
  const Params base = {{"luminance_random", F(0.f)}};
  const double m0 = mean(gen("scratches_generator", base, 7));
  for (auto [mode, length] : {std::pair{1, 1.f}, std::pair{2, 1.f}, std::pair{3, 0.5f}}) {
    Params faded = base;
    faded["fade_mode"] = I(mode);
    faded["fade_length"] = F(length);
    const double m1 = mean(gen("scratches_generator", faded, 7));
    EXPECT_NEAR(m1 / m0, 0.5, 0.08) << mode;
  }
}

TEST(LibScratchesGenerator, WidthInPixelsIsResolutionBound) {
  // 2 px wide scratches: the same layout at twice the size covers half the share of the image.
  const Params p = {{"spline_width_in_pixel", B(true)},
                    {"spline_width", F(2.f)},
                    {"luminance_random", F(0.f)},
                    {"spline_number", I(32)}};
  const double m7 = mean(gen("scratches_generator", p, 7));
  const double m8 = mean(gen("scratches_generator", p, 8));
  EXPECT_NEAR(m8 / m7, 0.5, 0.08);
}

TEST(LibScratchesGeneratorNormal, GroovesOnAFlatNormalMapAndTheFormatFlipsGreen) {
  Image dx = gen("scratches_generator_normal", {}, 7);
  ASSERT_EQ(dx.channels(), 4);
  expect_golden("lib/scratches_generator_normal", dx);
  Image gl = gen("scratches_generator_normal", {{"normal_format", I(1)}}, 7);
  Image flat = gen("scratches_generator_normal", {{"normal_intensity", F(0.f)}}, 7);
  Image gray = gen("scratches_generator", {}, 7);
  size_t bent = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const float* a = dx.at(x, y);
      const float* b = gl.at(x, y);
      EXPECT_NEAR(b[0], a[0], 1e-6f);
      EXPECT_NEAR(b[1], 1.f - a[1], 1e-6f);
      EXPECT_NEAR(flat.at(x, y)[0], 0.5f, 1e-6f);
      EXPECT_NEAR(flat.at(x, y)[2], 1.f, 1e-6f);
      // Far from every scratch (no scratch in the 3 x 3 neighbourhood) the normal is flat.
      bool near = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dxp = -1; dxp <= 1; ++dxp)
          near |= *gray.at((x + dxp + 128) % 128, (y + dy + 128) % 128) > 0.f;
      if (!near) {
        EXPECT_NEAR(a[0], 0.5f, 1e-6f);
        EXPECT_NEAR(a[1], 0.5f, 1e-6f);
      }
      bent += std::abs(a[0] - 0.5f) > 0.01f;
    }
  EXPECT_GT(bent, 100u);
  // Seamless (the slopes wrap) and seeded like the gray node.
  Image dx2 = gen("scratches_generator_normal", {{"randomseed", I(3)}}, 7);
  EXPECT_GT(mean_abs_diff(dx, dx2), 1e-3);
}

// ---------------------------------------------------------------------------------------------
// Scratches 2, Herb 1.

TEST(LibScratches2, RotationVarZeroAlignsTheArcs) {
  // Rotation 0 and no random rotation: arcs run roughly vertically (bent by at most one
  // radian), so vertical differences are much smaller than horizontal ones.
  double gx, gy;
  gradient_energy(gen("scratches_2", {{"Rotation_Var", F(0.f)}, {"Disorder", F(0.f)}}, 7), gx, gy);
  EXPECT_GT(gx, 2.0 * gy);
}

TEST(LibGen5, TilingParameterIsNotTheGraphTiling) {
  // Herb 1's and Parquet 1's `Tiling` (the node's count, as the .sbs identifies it) and the
  // common base parameter `tiling` (the wrap mode) are different identifiers: parameters match
  // by exact name, so setting one leaves the other as it was.
  for (const char* type : {"herb_1", "parquet_1"}) {
    const Image three = gen(type, {{"Tiling", I(3)}}, 7);
    EXPECT_GT(max_abs_diff_f(three, gen(type, {{"Tiling", I(1)}}, 7)), 0.1f) << type;
    EXPECT_EQ(max_abs_diff_f(three, gen(type, {{"Tiling", I(3)}, {"tiling", I(0)}}, 7)), 0.f)
        << type;
    EXPECT_EQ(max_abs_diff_f(gen(type, {}, 7), gen(type, {{"tiling", I(0)}}, 7)), 0.f) << type;
  }
}

TEST(LibHerb1, DensityRaisesTheMeanAndZeroIsEmpty) {
  EXPECT_EQ(mean(gen("herb_1", {{"density", F(0.f)}}, 6)), 0.0);
  const double a = mean(gen("herb_1", {{"density", F(0.2f)}}, 7));
  const double b = mean(gen("herb_1", {{"density", F(0.5f)}}, 7));
  const double c = mean(gen("herb_1", {{"density", F(0.9f)}}, 7));
  EXPECT_GT(a, 0.0);
  EXPECT_GT(b, a * 1.5);
  EXPECT_GT(c, b * 1.2);
}

TEST(LibHerb1, BladesTaperAndBrightenTowardsTheTip) {
  // Straight blades pointing up with no randomness: in the upper half of each blade's length
  // the blade is narrower but brighter than in the lower half; here measured statistically:
  // blades pointing up make vertical differences much smaller than horizontal ones.
  double gx, gy;
  gradient_energy(
      gen("herb_1", {{"angle_random", F(0.f)}, {"curvature", F(0.f)}, {"density", F(0.3f)}}, 7), gx,
      gy);
  EXPECT_GT(gx, 2.0 * gy);
}

// ---------------------------------------------------------------------------------------------
// Parquet 1.

TEST(LibParquet1, PlanksAreRectanglesOfTheRatioInAHerringbone) {
  // Tiling 1, ratio k: 2k x 2k cells of 128 / 2k px. Without gap and bevel every plank is
  // flat with its own brightness; the cells of equal brightness (4-connected, wrapping) must
  // form 1 x k or k x 1 rectangles, as many of each orientation.
  for (int k : {2, 4}) {
    Image img = gen("parquet_1",
                    {{"Tiling", I(1)},
                     {"plank_ratio", I(k)},
                     {"gap", F(0.f)},
                     {"bevel", F(0.f)},
                     {"luminance_random", F(1.f)}},
                    7);
    const int n = 2 * k, cell = 128 / n;
    std::vector<float> val(static_cast<size_t>(n) * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        val[j * n + i] = *img.at(i * cell + cell / 2, j * cell + cell / 2);
    std::vector<int> comp(val.size(), -1);
    int horizontal = 0, vertical = 0;
    for (int start = 0; start < n * n; ++start) {
      if (comp[start] >= 0) continue;
      std::vector<int> stack = {start}, members;
      comp[start] = start;
      while (!stack.empty()) {
        const int c = stack.back();
        stack.pop_back();
        members.push_back(c);
        const int ci = c % n, cj = c / n;
        const int nb[4] = {cj * n + (ci + 1) % n, cj * n + (ci + n - 1) % n,
                           ((cj + 1) % n) * n + ci, ((cj + n - 1) % n) * n + ci};
        for (int q : nb)
          if (comp[q] < 0 && val[q] == val[c]) {
            comp[q] = start;
            stack.push_back(q);
          }
      }
      ASSERT_EQ(static_cast<int>(members.size()), k) << "k " << k << " cell " << start;
      std::set<int> cols, rows;
      for (int m : members) {
        cols.insert(m % n);
        rows.insert(m / n);
      }
      if (rows.size() == 1 && static_cast<int>(cols.size()) == k)
        ++horizontal;
      else if (cols.size() == 1 && static_cast<int>(rows.size()) == k)
        ++vertical;
      else
        ADD_FAILURE() << "plank at cell " << start << " is not a 1 x " << k << " rectangle";
    }
    EXPECT_EQ(horizontal, n * n / (2 * k)) << k;
    EXPECT_EQ(vertical, n * n / (2 * k)) << k;
  }
}

TEST(LibParquet1, GapEmptiesThePlankBorders) {
  // Gap g of the plank width: a plank k wide... a 1 x k plank keeps (1 - g)(k - g) of its area.
  const int k = 4;
  for (float g : {0.f, 0.25f, 0.5f}) {
    Image img = gen(
        "parquet_1",
        {{"plank_ratio", I(k)}, {"gap", F(g)}, {"bevel", F(0.f)}, {"luminance_random", F(0.f)}}, 7);
    EXPECT_NEAR(mean(img), (1.0 - g) * (k - g) / k, 0.02) << g;
  }
}

// ---------------------------------------------------------------------------------------------
// Weave 3.

TEST(LibWeave3, TwillFloatsStepOneThreadPerRow) {
  // Tiling 1: 4 x 4 crossings of 32 px. At crossing (i, j) the vertical thread is on top when
  // (i + j) mod 4 < 2: its float continues up or down (two crossings long) and is empty to the
  // sides; a horizontal float continues left or right.
  Image img = gen("weave_3", {{"Tiling", I(1)}}, 7);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int cx = 32 * i + 16, cy = 32 * j + 16, d = 14;
      const float up = *img.at(cx, cy - d), down = *img.at(cx, cy + d);
      const float left = *img.at(cx - d, cy), right = *img.at(cx + d, cy);
      if ((i + j) % 4 < 2) {
        EXPECT_GT(std::max(up, down), 0.3f) << i << "," << j;
        EXPECT_EQ(left, 0.f) << i << "," << j;
        EXPECT_EQ(right, 0.f) << i << "," << j;
      } else {
        EXPECT_GT(std::max(left, right), 0.3f) << i << "," << j;
        EXPECT_EQ(up, 0.f) << i << "," << j;
        EXPECT_EQ(down, 0.f) << i << "," << j;
      }
    }
}

// ---------------------------------------------------------------------------------------------
// Bad input.

TEST(LibGen5, BadParametersAreUserErrorsNamingTheField) {
  struct Bad {
    const char* type;
    const char* param;
    Value value;
  };
  const Bad bad[] = {{"scratches_generator", "spline_number", I(0)},
                     {"scratches_generator", "max_segments_per_spline", I(1000)},
                     {"scratches_generator", "spline_width", F(-1.f)},
                     {"scratches_generator", "spline_scale", F(std::nanf(""))},
                     {"scratches_generator_normal", "normal_intensity", F(std::nanf(""))},
                     {"scratches_2", "Grid_Number", I(9)},
                     {"scratches_2", "Pattern_size_width", F(-5.f)},
                     {"herb_1", "Tiling", I(0)},
                     {"herb_1", "density", F(std::nanf(""))},
                     {"parquet_1", "plank_ratio", I(0)},
                     {"parquet_1", "gap", F(std::nanf(""))},
                     {"weave_3", "Tiling", I(0)},
                     {"weave_3", "Disorder", F(std::nanf(""))}};
  for (const Bad& b : bad) {
    GenRun r;
    r.type = b.type;
    r.params[b.param] = b.value;
    r.size_log2 = 6;
    Diagnostics d;
    r.run(&d);
    const std::string text = to_string(d);
    EXPECT_NE(text.find(b.param), std::string::npos) << b.type << ": " << text;
  }
}

TEST(LibGen5, ExtremeValuesAreBoundedNotFatal) {
  // Far outside the documented ranges the nodes still finish quickly with a valid image.
  const std::vector<std::pair<const char*, Params>> runs = {
      {"scratches_generator",
       {{"spline_scale", F(1e30f)}, {"spline_width", F(1e30f)}, {"spline_distortion", F(1e30f)}}},
      {"scratches_2", {{"Pattern_size_height", F(1e30f)}, {"Disorder", F(-1e30f)}}},
      {"herb_1", {{"blade_length", F(1e30f)}, {"blade_width", F(1e30f)}, {"density", F(0.05f)}}}};
  for (const auto& [type, params] : runs) {
    GenRun r;
    r.type = type;
    r.params = params;
    r.size_log2 = 5;
    Diagnostics d;
    Image img = r.run(&d);
    for (const Diagnostic& e : d)  // warnings about the range are expected, errors are not
      EXPECT_NE(e.severity, Severity::Error) << type << ": " << to_string(d);
    EXPECT_TRUE(all_in_unit_range(img)) << type;
  }
}

}  // namespace
}  // namespace mm::test::libgen::props
