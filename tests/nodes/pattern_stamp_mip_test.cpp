// Mipmapped filtering of the stamping generators' pattern inputs (image_input_filtering
// bilinear_mipmap; Tile Sampler has its own tests in pattern_tile_sampler_test): a white-noise
// input stamped small reads its local means (close to the noise's mean) where bilinear aliases it
// into noise, and at one texel per pixel or magnified both filterings give the same output bit for
// bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "nodes/lib_test_util.h"
#include "support/one_node.h"
#include "support/test_images.h"
#include "support/values.h"

namespace mm::test::libgen {
namespace {

using Params = std::map<std::string, Value>;

Image run_with(const std::string& type, Params params, const std::string& port, Image input) {
  OneNodeGraph one;
  one.type = type;
  one.params = std::move(params);
  one.inputs = {{port, std::move(input)}};
  one.size_log2 = 7;
  one.size_from_inputs = false;
  return one.output(one.evaluate(), true);
}

// White noise of n x n texels, per channel (alpha 1 in colour): the highest frequencies an
// input holds.
float noise_at(int x, int y, int k, int n) {
  uint32_t h = static_cast<uint32_t>((k * n + y) * n + x) * 2654435761u;
  h ^= h >> 15;
  h *= 2246822519u;
  h ^= h >> 13;
  return static_cast<float>(h & 0xffffu) / 65535.f;
}
Image noise(int n, bool color) {
  if (!color) return gray_image(n, n, [n](int x, int y) { return noise_at(x, y, 0, n); });
  return color_image(n, n,
                     [n](int x, int y, int k) { return k == 3 ? 1.f : noise_at(x, y, k, n); });
}
Image white(int n, bool color) {
  if (!color) return gray_image(n, n, [](int, int) { return 1.f; });
  return color_image(n, n, [](int, int, int) { return 1.f; });
}

struct MipCase {
  std::string type;
  std::string port;  // the pattern input
  bool color;
  Params small;  // non-overlapping stamps of a few px: 10-16 texels per pixel
  Params one;    // one unturned stamp over the whole image: one texel per pixel
  Params magnified;
};

std::vector<MipCase> cases() {
  const Params tile_small = {{"pattern", I(1)}, {"x_amount", I(16)}, {"y_amount", I(16)}};
  const Params tile_one = {{"pattern", I(1)}, {"x_amount", I(1)}, {"y_amount", I(1)}};
  // Magnified twice: the stamp reaches over its periodic copies, which max blending keeps apart
  // (adding them would saturate).
  Params tile_mag = tile_one;
  tile_mag["scale"] = F(2.f);
  tile_mag["blending_mode"] = I(2);
  // Tile Random: no splits, so a 16 x 16 grid of 8 px stamps.
  Params random_small = tile_small, random_one = tile_one, random_mag = tile_one;
  random_mag["scale"] = F(2.f);
  for (Params* p : {&random_small, &random_one, &random_mag}) (*p)["split_mode"] = I(0);
  // Splatter: 16 x 16 stamps of a whole cell (8 px) by default; one cell for the whole image.
  const Params splat_small = {};
  const Params splat_one = {{"Grid_Number", I(0)}};
  const Params splat_mag = {
      {"Grid_Number", I(0)}, {"Pattern_size_width", F(200.f)}, {"Pattern_size_height", F(200.f)}};
  // Splatter Circular: 10 stamps of 12.8 px on the ring (10 texels per pixel), facing the
  // centre (turned); one stamp over the image, unturned.
  const Params circ_small = {{"pattern", I(1)}};
  const Params circ_one = {{"pattern", I(1)},
                           {"pattern_amount", I(1)},
                           {"radius", F(0.f)},
                           {"center_orientation", B(false)},
                           {"pattern_size", F2(1.f, 1.f)}};
  Params circ_mag = circ_one;
  circ_mag["pattern_size"] = F2(3.f, 3.f);
  return {
      {"tile_generator", "pattern_input_1", false, tile_small, tile_one, tile_mag},
      {"tile_generator_color", "pattern_input_1", true, tile_small, tile_one, tile_mag},
      {"tile_random", "pattern_input", false, random_small, random_one, random_mag},
      {"tile_random_color", "pattern_input", true, random_small, random_one, random_mag},
      {"splatter", "Source", false, splat_small, splat_one, splat_mag},
      {"splatter_color", "Source", true, splat_small, splat_one, splat_mag},
      {"splatter_circular", "pattern_input_1", false, circ_small, circ_one, circ_mag},
      {"splatter_circular_color", "pattern_input_1", true, circ_small, circ_one, circ_mag},
  };
}

Params with_filtering(Params p, int filtering) {
  p["image_input_filtering"] = I(filtering);
  return p;
}

class LibMip : public ::testing::TestWithParam<size_t> {
 protected:
  const MipCase& spec() const {
    static const std::vector<MipCase> all = cases();
    return all[GetParam()];
  }
};

TEST_P(LibMip, APatternStampedSmallReadsItsMeanMipmapped) {
  const MipCase& s = spec();
  const Image in = noise(128, s.color);
  const int nc = s.color ? 3 : 1;  // colour: RGB (alpha is 1 everywhere)
  double m[3] = {0, 0, 0};
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x)
      for (int k = 0; k < nc; ++k) m[k] += in.at(x, y)[k] / (128.0 * 128.0);
  // Where the stamps are and how much of them each pixel holds: the same layout over a white
  // input. Every node here is linear in the sample where stamps do not overlap.
  const Image cover = run_with(s.type, with_filtering(s.small, 1), s.port, white(128, s.color));
  const Image mip = run_with(s.type, with_filtering(s.small, 0), s.port, in);
  const Image bil = run_with(s.type, with_filtering(s.small, 1), s.port, in);
  ASSERT_EQ(mip.channels(), s.color ? 4 : 1);
  double e_mip = 0, e_bil = 0, worst = 0, n = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x)
      for (int k = 0; k < nc; ++k) {
        const float c = cover.at(x, y)[k];
        if (c < 0.99f) continue;  // full coverage only (edges blend with the background)
        const double dm = mip.at(x, y)[k] - m[k] * c, db = bil.at(x, y)[k] - m[k] * c;
        e_mip += dm * dm;
        e_bil += db * db;
        worst = std::max(worst, std::abs(dm));
        n += 1;
      }
  ASSERT_GT(n, 1000) << s.type;
  EXPECT_LT(std::sqrt(e_mip / n), 0.05) << s.type << ": mipmapped stamps are not their means";
  EXPECT_LT(worst, 0.15) << s.type;
  EXPECT_GT(std::sqrt(e_bil / n), 0.1) << s.type << ": bilinear should alias the noise";
}

TEST_P(LibMip, OneTexelPerPixelOrMagnifiedIsBilinear) {
  const MipCase& s = spec();
  const Image in = noise(128, s.color);
  for (const Params* p : {&s.one, &s.magnified}) {
    const Image mip = run_with(s.type, with_filtering(*p, 0), s.port, in);
    const Image bil = run_with(s.type, with_filtering(*p, 1), s.port, in);
    EXPECT_EQ(max_abs_diff_f(mip, bil), 0.f) << s.type << (p == &s.one ? " one" : " magnified");
    // Not trivially equal: the noise is there (not a blank or constant output).
    EXPECT_GT(std::sqrt(variance(bil)), 0.1) << s.type;
  }
}

INSTANTIATE_TEST_SUITE_P(Stampers, LibMip, ::testing::Range(size_t{0}, cases().size()),
                         [](const ::testing::TestParamInfo<size_t>& info) {
                           return cases()[info.param].type;
                         });

}  // namespace
}  // namespace mm::test::libgen
