// Library transforms and warps: the property table (golden at the defaults, every parameter
// changes the output, seamless on seamless inputs, seeding, thread-count independence) and exact
// checks where a node has an exact meaning (a 2x tile is a box reduction, a safe quarter turn
// permutes pixels, mirror at 0.5 is a flip, a uniform vector warp is a shift...).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "nodes/lib_filter_table.h"

// Table rows leave trailing Spec fields at their defaults.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include "sbs/sbs_reader.h"

namespace mm::test::libfilter {
namespace {

Inputs gray_in(const char* slot = "input") {
  return {{slot, seamless_gray()}};
}
Inputs color_in(const char* slot = "input") {
  return {{slot, seamless_color()}};
}
// Seamless with fine detail (periods of 8 to 16 pixels), for warps of a few pixels.
Image detail_gray() {
  return gray_image(kSize, kSize, [](int x, int y) {
    const double u = (x + 0.5) / kSize, v = (y + 0.5) / kSize;
    return static_cast<float>(0.5 + 0.25 * std::sin(kTwoPi * 5 * u) * std::cos(kTwoPi * 4 * v) +
                              0.15 * std::sin(kTwoPi * (8 * u + 3 * v)));
  });
}
Image detail_color() {
  const Image g = detail_gray();
  return color_image(kSize, kSize, [&](int x, int y, int k) {
    return k == 3 ? 1.f : *g.at((x + 5 * k) % kSize, y);
  });
}
// A "photo": a ramp with detail, not periodic.
Image photo_gray() {
  return gray_image(kSize, kSize, [](int x, int y) {
    return static_cast<float>(0.2 + 0.6 * x / kSize * (0.5 + 0.5 * y / kSize) +
                              0.1 * std::sin(0.7 * x + 0.3 * y));
  });
}
Image photo_color() {
  const Image g = photo_gray();
  return color_image(kSize, kSize, [&](int x, int y, int k) {
    return k == 3 ? 1.f : *g.at(x, y) * (0.6f + 0.2f * k);
  });
}

std::vector<Sweep> safe_sweeps() {
  return {{{}, {{"tile", I(2)}}},
          {{{"rotation", F(0.1f)}}, {{"tile_safe_rotation", B(false)}}},
          {{}, {{"symmetry", I(1)}}},
          {{{"tile", I(4)}}, {{"mipmapmode", I(1)}}},
          {{{"mipmapmode", I(1)}}, {{"manualmiplevel", I(2)}}},
          {{}, {{"offset_mode", I(1)}}},
          {{}, {{"offset", F2(0.25f, 0.f)}}},
          {{}, {{"rotation", F(0.25f)}}}};
}
std::vector<Sweep> nst_sweeps() {
  return {{{{"tile", Value{Int2{2, 3}}}}, {{"tile_mode", I(1)}}},
          {{}, {{"tile", Value{Int2{2, 2}}}}},
          {{{"rotation", F(0.1f)}}, {{"tile_safe_rotation", B(false)}}},
          {{}, {{"offset", F2(0.25f, 0.f)}}},
          {{}, {{"rotation", F(0.25f)}}},
          {{{"rotation", F(0.1f)}, {"tile_safe_rotation", B(false)}},
           {{"background_color", F4(1, 0.5f, 0, 1)}},
           0}};
}
std::vector<Sweep> mirror_sweeps() {
  return {{{}, {{"mirror_type", I(1)}}}, {{{"mirror_type", I(2)}}, {{"corner_type", I(3)}}},
          {{}, {{"axis_x", F(0.3f)}}},   {{{"mirror_type", I(1)}}, {{"axis_y", F(0.3f)}}},
          {{}, {{"invert_x", B(true)}}}, {{{"mirror_type", I(1)}}, {{"invert_y", B(true)}}}};
}
std::vector<Sweep> skew_sweeps() {
  return {{{{"Amount", F(0.3f)}}, {{"Axis", I(1)}}},
          {{{"Amount", F(0.3f)}}, {{"Align", I(0)}}},
          {{}, {{"Amount", F(0.3f)}}}};
}
std::vector<Sweep> swirl_sweeps() {
  return {{{}, {{"amount", F(2.f)}}},
          {{}, {{"offset", F2(0.1f, 0.f)}}},
          {{}, {{"matrix22", F4(1, 0, 0, 1)}}}};
}
const Params kShrunk = {{"p10", F2(0.5f, 0.f)}, {"p01", F2(0.f, 0.5f)}, {"p11", F2(0.5f, 0.5f)}};
const Params kMirrored = {
    {"p00", F2(1.f, 0.f)}, {"p10", F2(0.f, 0.f)}, {"p01", F2(1.f, 1.f)}, {"p11", F2(0.f, 1.f)}};
std::vector<Sweep> quad_sweeps(bool color) {
  return {{kMirrored, {{"culling", I(0)}}},
          {kShrunk, {{"enable_tiling", B(true)}}},
          {{{"p11", F2(0.7f, 0.9f)}}, {{"sampling", I(1)}}},
          {{}, {{"p00", F2(0.1f, 0.1f)}}},
          {{}, {{"p01", F2(0.1f, 0.8f)}}},
          {{}, {{"p10", F2(0.8f, 0.1f)}}},
          {{}, {{"p11", F2(0.7f, 0.9f)}}},
          {kShrunk, {{"background_color", color ? F4(1, 0.5f, 0, 1) : F4(1, 1, 1, 1)}}}};
}
std::vector<Sweep> trap_sweeps(bool color) {
  return {
      {{{"top_stretch", F(-0.3f)}}, {{"sampling", I(1)}}},
      {{}, {{"top_stretch", F(-0.3f)}}},
      {{}, {{"bottom_stretch", F(-0.3f)}}},
      {{{"top_stretch", F(-0.3f)}}, {{"background_color", color ? F4(1, 0.5f, 0, 1) : F(1.f)}}}};
}
std::vector<Sweep> mdw_sweeps() {
  return {{{}, {{"mode", I(5)}}},
          {{}, {{"directions", I(1)}}},
          {{}, {{"intensity", F(5.f)}}},
          {{{"directions", I(1)}}, {{"warp_angle", F(0.25f)}}}};
}
std::vector<Sweep> nu_sweeps() {
  return {{{}, {{"Offset1X", F(0.3f)}}},
          {{}, {{"Offset1Y", F(0.3f)}}},
          {{}, {{"Offset2X", F(0.3f)}}},
          {{}, {{"Offset2Y", F(0.3f)}}}};
}
std::vector<Sweep> photo_sweeps() {
  return {{{}, {{"Mask_Warping_H", F(1.f)}}},     {{}, {{"Mask_Warping_V", F(1.f)}}},
          {{}, {{"Mask_Size_H", F(0.3f)}}},       {{}, {{"Mask_Size_V", F(0.3f)}}},
          {{}, {{"Mask_Precision_H", F(0.95f)}}}, {{}, {{"Mask_Precision_V", F(0.95f)}}}};
}
std::vector<Sweep> patch_sweeps(bool color) {
  return {{{}, {{"Octave", I(2)}}},
          {{}, {{"Mask_Size", F(0.5f)}}},
          {{}, {{"Mask_Precision", F(0.95f)}}},
          {{}, {{"Mask_Warping", F(1.f)}}},
          {{}, {{"Pattern_size_width", F(100.f)}}},
          {{}, {{"Pattern_size_height", F(100.f)}}},
          {{}, {{"Disorder", F(0.5f)}}},
          {{}, {{"Size_Variation", F(0.5f)}}},
          {{}, {{"Rotation", F(45.f)}}},
          {{}, {{"Rotation_Variation", F(30.f)}}},
          {{{"Pattern_size_width", F(50.f)}, {"Pattern_size_height", F(50.f)}},
           {{"Background_color", color ? F4(1, 0.5f, 0, 1) : F(1.f)}}},
          {{}, {{color ? "Color_Variation" : "Luminosity_Variation", F(0.5f)}}}};
}

const std::vector<Spec>& specs() {
  auto gi = [] { return gray_in(); };
  auto ci = [] { return color_in(); };
  auto warp_c = [](const char* slot) {
    return [slot] { return Inputs{{"input", seamless_color()}, {slot, seamless_vectors()}}; };
  };
  auto warp_g = [](const char* slot) {
    return [slot] { return Inputs{{"input", seamless_gray()}, {slot, seamless_vectors()}}; };
  };
  static const std::vector<Spec> s = {
      {"safe_transform", ci, safe_sweeps(), true, {{"offset_mode", I(1)}}},
      {"safe_transform_grayscale", gi, safe_sweeps(), true, {{"offset_mode", I(1)}}},
      {"non_square_transform", ci, nst_sweeps()},
      {"non_square_transform_grayscale", gi, nst_sweeps()},
      {"non_square_transform_greyscale", gi, nst_sweeps()},
      {"mirror", ci, mirror_sweeps()},
      {"mirror_grayscale", gi, mirror_sweeps()},
      // A shear by a fraction of the image cannot tile across the shear (exact test below).
      {"skew",
       [] { return color_in("Source"); },
       skew_sweeps(),
       false,
       {},
       false,
       {{"Amount", F(0.25f)}}},
      {"skew_grayscale",
       [] { return gray_in("Source"); },
       skew_sweeps(),
       false,
       {},
       false,
       {{"Amount", F(0.25f)}}},
      {"swirl", ci, swirl_sweeps()},
      {"swirl_grayscale", gi, swirl_sweeps()},
      // The angle axis closes the circle; the radius axis ends at the border: not periodic.
      {"cartesian_to_polar", ci, {}, false, {}, false},
      {"cartesian_to_polar_grayscale", gi, {}, false, {}, false},
      {"polar_to_cartesian", ci, {}, false, {}, false},
      {"polar_to_cartesian_grayscale", gi, {}, false, {}, false},
      // A distorted quad shows the background around it: hard edges by design.
      {"quad_transform",
       ci,
       quad_sweeps(true),
       false,
       {},
       false,
       {{"p11", F2(0.7f, 0.9f)}, {"p01", F2(0.1f, 0.8f)}}},
      {"quad_transform_grayscale",
       gi,
       quad_sweeps(false),
       false,
       {},
       false,
       {{"p11", F2(0.7f, 0.9f)}, {"p01", F2(0.1f, 0.8f)}}},
      {"trapezoid_transform",
       ci,
       trap_sweeps(true),
       false,
       {},
       false,
       {{"top_stretch", F(-0.4f)}, {"bottom_stretch", F(0.2f)}}},
      {"trapezoid_transform_grayscale",
       gi,
       trap_sweeps(false),
       false,
       {},
       false,
       {{"top_stretch", F(-0.4f)}, {"bottom_stretch", F(0.2f)}}},
      {"shape_mapper",
       gi,
       {{{}, {{"shape", I(1)}}},
        {{}, {{"pattern_amount", I(5)}}},
        {{{"shape", I(1)}}, {{"segments", I(4)}}},
        {{}, {{"radius", F(0.5f)}}},
        {{}, {{"width", F(0.5f)}}},
        {{}, {{"rotation", F(0.1f)}}},
        {{}, {{"flip_one_in_two", B(true)}}}}},
      {"vector_warp",
       warp_c("vector_map"),
       {{{}, {{"vector_format", I(1)}}}, {{}, {{"intensity", F(0.5f)}}}}},
      {"vector_warp_grayscale",
       warp_g("vector_map"),
       {{{}, {{"vector_format", I(1)}}}, {{}, {{"intensity", F(0.5f)}}}}},
      {"vector_morph", warp_c("vector_field"), {{{}, {{"amount", F(0.5f)}}}}},
      {"vector_morph_grayscale", warp_g("vector_field"), {{{}, {{"amount", F(0.5f)}}}}},
      {"multi_directional_warp_color",
       [] {
         return Inputs{{"input", detail_color()}, {"intensity_input", seamless_gray()}};
       },
       mdw_sweeps()},
      {"multi_directional_warp_grayscale",
       [] {
         return Inputs{{"input", detail_gray()}, {"intensity_input", seamless_gray()}};
       },
       mdw_sweeps()},
      {"mosaic",
       [] {
         return Inputs{{"Source", seamless_color()}, {"Effect", seamless_gray()}};
       },
       {{{}, {{"Samples", I(2)}}}, {{}, {{"Intensity", F(1.f)}}}}},
      {"mosaic_grayscale",
       [] {
         return Inputs{{"Source", seamless_gray()}, {"Effect", seamless_gray()}};
       },
       {{{}, {{"Samples", I(2)}}}, {{}, {{"Intensity", F(1.f)}}}}},
      {"noise_upscale_1", [] { return gray_in("Source"); }, nu_sweeps()},
      {"noise_upscale_2", [] { return gray_in("Source"); }, nu_sweeps()},
      // Photos in, tileable out: the seam check runs on a non-periodic input.
      {"make_it_tile_photo",
       [] {
         return Inputs{{"Source", photo_color()}};
       },
       photo_sweeps()},
      {"make_it_tile_photo_grayscale",
       [] {
         return Inputs{{"Source", photo_gray()}};
       },
       photo_sweeps()},
      {"make_it_tile_patch", [] { return color_in("Source"); }, patch_sweeps(true), true},
      {"make_it_tile_patch_grayscale", [] { return gray_in("Source"); }, patch_sweeps(false), true},
      {"arc_pavement",
       [] { return Inputs{}; },
       {{{}, {{"scale", I(2)}}}, {{}, {{"pattern_amount", I(6)}}}}},
  };
  return s;
}

class LibXform : public ::testing::TestWithParam<size_t> {
 protected:
  const Spec& spec() const { return specs()[GetParam()]; }
};

TEST_P(LibXform, GoldenAtDefaults) {
  check_golden(spec());
}
TEST_P(LibXform, EveryParameterChangesTheOutput) {
  check_sweeps(spec());
}
TEST_P(LibXform, Seamless) {
  check_seamless(spec());
}
TEST_P(LibXform, Seeded) {
  check_seeded(spec());
}
TEST_P(LibXform, SameOutputForAnyThreadCount) {
  check_threads(spec());
}

std::string name_of(const ::testing::TestParamInfo<size_t>& info) {
  return specs()[info.param].type;
}
INSTANTIATE_TEST_SUITE_P(Lib, LibXform, ::testing::Range<size_t>(0, specs().size()), name_of);

// --- exact meanings ---------------------------------------------------------------------------

TEST(LibXformExact, SafeTransformTile2IsTheBoxReductionRepeated) {
  const Image in = seamless_gray();
  const Image out = run_node("safe_transform_grayscale", {{"tile", I(2)}}, {{"input", in}});
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const int sx = 2 * (x % 32), sy = 2 * (y % 32);
      const float box = 0.25f * (*in.at(sx, sy) + *in.at(sx + 1, sy) + *in.at(sx, sy + 1) +
                                 *in.at(sx + 1, sy + 1));
      ASSERT_NEAR(*out.at(x, y), box, 1e-5) << x << "," << y;
    }
}

TEST(LibXformExact, SafeQuarterTurnPermutesPixels) {
  const Image in = seamless_gray();
  const Image out = run_node("safe_transform_grayscale", {{"rotation", F(0.26f)}}, {{"input", in}});
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      ASSERT_NEAR(*out.at(x, y), *in.at(kSize - 1 - y, x), 1e-5) << x << "," << y;
}

TEST(LibXformExact, SafeEighthTurnStillTiles) {
  const Image out = run_node("safe_transform", {{"rotation", F(0.125f)}, {"tile", I(3)}},
                             {{"input", seamless_color()}});
  double inside = 0, border = 0;
  seam_measures(out, inside, border);
  EXPECT_LE(border, 2.5 * inside) << inside << " " << border;
}

TEST(LibXformExact, SafeTransformOffsetSnapsToWholePixels) {
  const Image in = seamless_gray();
  // 0.26 of 64 px = 16.6 px: snapped to 17, a pure wrap-around shift.
  const Image out =
      run_node("safe_transform_grayscale", {{"offset", F2(0.26f, 0.f)}}, {{"input", in}});
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) ASSERT_NEAR(*out.at(x, y), *in.at((x + 17) % kSize, y), 1e-5);
}

TEST(LibXformExact, MirrorAtTheMiddleIsAnExactFlip) {
  const Image in = seamless_color();
  const Image out = run_node("mirror", {}, {{"input", in}});
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const int sx = x < kSize / 2 ? x : kSize - 1 - x;
      for (int k = 0; k < 4; ++k) ASSERT_NEAR(out.at(x, y)[k], in.at(sx, y)[k], 1e-6);
    }
  // Corner br: every quadrant is a flip of the bottom-right one.
  const Image c =
      run_node("mirror", {{"mirror_type", I(2)}, {"corner_type", I(3)}}, {{"input", in}});
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const int sx = x >= kSize / 2 ? x : kSize - 1 - x, sy = y >= kSize / 2 ? y : kSize - 1 - y;
      ASSERT_NEAR(c.at(x, y)[1], in.at(sx, sy)[1], 1e-6);
    }
}

TEST(LibXformExact, SkewShiftsEachRowByAmountTimesItsHeight) {
  const Image in = seamless_gray();
  const Image out = run_node("skew_grayscale", {{"Amount", F(1.f)}}, {{"Source", in}});
  // Top-left alignment: source x = x + y + 0.5 pixels (the top edge stays), half-way between two.
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      ASSERT_NEAR(*out.at(x, y),
                  0.5f * (*in.at((x + y) % kSize, y) + *in.at((x + y + 1) % kSize, y)), 1e-5);
}

TEST(LibXformExact, UniformVectorWarpIsAShift) {
  const Image in = seamless_color();
  const Image vec = color_image(
      kSize, kSize, [](int, int, int k) { return k == 0 ? 0.75f : (k == 1 ? 0.5f : 1.f); });
  // v = (0.5, 0): shift by v |v| = 0.25 UV = 16 px.
  const Image out = run_node("vector_warp", {}, {{"input", in}, {"vector_map", vec}});
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      ASSERT_NEAR(out.at(x, y)[0], in.at((x + 16) % kSize, y)[0], 1e-5);
}

TEST(LibXformExact, ZeroFieldsLeaveTheImageAlone) {
  const Image in = seamless_gray();
  const Image flat = color_image(kSize, kSize, [](int, int, int k) { return k < 2 ? 0.5f : 1.f; });
  const Image black = gray_image(kSize, kSize, [](int, int) { return 0.f; });
  EXPECT_LT(
      libgen::max_abs_diff_f(
          run_node("vector_morph_grayscale", {}, {{"input", in}, {"vector_field", flat}}), in),
      1e-6);
  EXPECT_LT(libgen::max_abs_diff_f(
                run_node("vector_warp_grayscale", {}, {{"input", in}, {"vector_map", flat}}), in),
            1e-6);
  EXPECT_LT(libgen::max_abs_diff_f(run_node("multi_directional_warp_grayscale", {},
                                            {{"input", in}, {"intensity_input", black}}),
                                   in),
            1e-6);
}

TEST(LibXformExact, NoiseUpscaleRepeatsTheReducedInputInsideTheTopPart) {
  const Image in = seamless_gray();
  const Image out = run_node("noise_upscale_1", {}, {{"Source", in}});
  for (int x = 28; x < 36; ++x)
    for (int y = 0; y < 4; ++y) {
      const int sx = 2 * (x % 32), sy = 2 * (y % 32);
      const float box = 0.25f * (*in.at(sx, sy) + *in.at(sx + 1, sy) + *in.at(sx, sy + 1) +
                                 *in.at(sx + 1, sy + 1));
      ASSERT_NEAR(*out.at(x, y), box, 1e-5);
    }
}

TEST(LibXformExact, PolarToCartesianOfRowsMakesRings) {
  // Rows constant along x: the output depends only on the distance from the centre.
  const Image rows =
      gray_image(kSize, kSize, [](int, int y) { return static_cast<float>(y) / kSize; });
  const Image out = run_node("polar_to_cartesian_grayscale", {}, {{"input", rows}});
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      ASSERT_NEAR(*out.at(x, y), *out.at(kSize - 1 - x, y), 1e-4);
      ASSERT_NEAR(*out.at(x, y), *out.at(y, x), 1e-4);
    }
  // Cartesian to polar of a centred disc is a horizontal band (radius < 0.25 -> rows above 32).
  const Image disc = gray_image(kSize, kSize, [](int x, int y) {
    return std::hypot(x + 0.5 - 32, y + 0.5 - 32) < 16 ? 1.f : 0.f;
  });
  const Image band = run_node("cartesian_to_polar_grayscale", {}, {{"input", disc}});
  for (int x = 0; x < kSize; ++x) {
    EXPECT_NEAR(*band.at(x, 10), 1.f, 1e-5);
    EXPECT_NEAR(*band.at(x, 50), 0.f, 1e-5);
  }
}

TEST(LibXformExact, ShapeMapperPlacesTheBandAtTheRadius) {
  const Image white = gray_image(kSize, kSize, [](int, int) { return 1.f; });
  const Image out =
      run_node("shape_mapper", {{"radius", F(0.5f)}, {"width", F(0.2f)}}, {{"input", white}});
  // Band of radius 0.25 UV (16 px) and width 0.1 UV (6.4 px) around the centre.
  EXPECT_NEAR(*out.at(32 + 16, 32), 1.f, 1e-5);
  EXPECT_NEAR(*out.at(32, 32 - 16), 1.f, 1e-5);
  EXPECT_NEAR(*out.at(32, 32), 0.f, 1e-5);
  EXPECT_NEAR(*out.at(32 + 26, 32), 0.f, 1e-5);
}

TEST(LibXformExact, BadParametersAreUserErrorsNamingTheField) {
  struct Bad {
    const char* type;
    const char* param;
    Value value;
  };
  const Bad bad[] = {{"safe_transform_grayscale", "tile", I(0)},
                     {"safe_transform_grayscale", "symmetry", I(9)},
                     {"multi_directional_warp_grayscale", "mode", I(3)},
                     {"multi_directional_warp_grayscale", "directions", I(3)},
                     {"mosaic_grayscale", "Samples", I(-1)},
                     {"shape_mapper", "segments", I(2)},
                     {"swirl_grayscale", "matrix22", F4(0, 0, 0, 0)},
                     {"make_it_tile_patch_grayscale", "Octave", I(9)}};
  for (const Bad& b : bad) {
    spatial_test::SpatialRun r(
        b.type, {{b.param, b.value}},
        {{std::string(b.type).rfind("mosaic", 0) == 0 || std::string(b.type).rfind("make", 0) == 0
              ? "Source"
              : "input",
          seamless_gray()}});
    r.run(false);
    const std::string text = to_string(r.result.diagnostics);
    EXPECT_NE(text.find(b.param), std::string::npos) << b.type << ": " << text;
  }
}

// The corpus instances of these nodes bind to the catalog entries (not kept as custom nodes)
// and execute inside their real graphs.
TEST(LibXformCorpus, InstancesBindToTheCatalog) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(MM_SHARED_DIR) / "corpus" / "sbs";
  if (!fs::exists(dir)) GTEST_SKIP() << "no corpus";
  const std::vector<std::string> mine = {"safe_transform",
                                         "safe_transform_grayscale",
                                         "shape_mapper",
                                         "mirror",
                                         "mirror_grayscale",
                                         "make_it_tile_photo",
                                         "make_it_tile_photo_grayscale",
                                         "vector_warp_grayscale",
                                         "vector_morph_grayscale",
                                         "multi_directional_warp_grayscale",
                                         "normal_blend",
                                         "normal_sobel_2"};
  size_t bound = 0, executed = 0;
  std::vector<std::string> custom, failures;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".sbs") continue;
    Package p;
    try {
      p = read_sbs_file(e.path());
    } catch (const UserError&) {
      continue;
    }
    for (const Graph& g : p.graphs) {
      std::vector<std::string> ids;  // bound instances of ours in this graph
      for (const Node& n : g.nodes)
        for (const std::string& m : mine) {
          if (n.type == m && !n.custom_def) ++bound, ids.push_back(n.id);
          const std::string suffix = "/" + m;
          if (n.custom_def && n.type.size() > suffix.size() &&
              n.type.compare(n.type.size() - suffix.size(), suffix.size(), suffix) == 0 &&
              n.type.rfind("sbs://", 0) == 0)
            custom.push_back(e.path().filename().string() + ": " + n.type);
        }
      if (ids.empty()) continue;
      // The real graph executes: none of our instances fails (inputs that fail upstream only
      // skip them).
      EvalOptions opts;
      opts.size_log2 = Int2{6, 6};
      Engine engine;
      const EvalResult r = engine.evaluate(g, opts);
      for (const Diagnostic& d : r.diagnostics)
        if (d.severity == Severity::Error && std::find(ids.begin(), ids.end(), d.node) != ids.end())
          failures.push_back(e.path().filename().string() + ": " + d.to_string());
      for (const std::string& id : ids) executed += r.image(g, id) != nullptr;
    }
  }
  EXPECT_TRUE(failures.empty()) << failures.size() << " failures, first "
                                << (failures.empty() ? "" : failures[0]);
  EXPECT_GE(executed, 40u);
  EXPECT_GE(bound, 80u);
  EXPECT_TRUE(custom.empty()) << custom.size() << " unbound, first "
                              << (custom.empty() ? "" : custom[0]);
}

}  // namespace
}  // namespace mm::test::libfilter
