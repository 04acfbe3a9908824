// Dirt and grunge generators (noise_grunge.cpp): the property table, the common grunge controls
// (Invert is the exact complement, Balance brightens, Contrast spreads), Cracks, the dirt
// gradient's direction, and that every map has its own look.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nodes/lib_generator_props.h"

namespace mm::test::libgen::props {
namespace {

std::vector<std::string> grunge_names() {
  std::vector<std::string> v;
  for (int i = 1; i <= 15; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "grunge_map_%03d", i);
    v.push_back(buf);
  }
  return v;
}

const std::vector<Spec>& grunge_specs() {
  static const std::vector<Spec> s = [] {
    std::vector<Spec> v;
    static const char* dirt[] = {"dirt_1", "dirt_2", "dirt_3",       "dirt_4",
                                 "dirt_5", "dirt_6", "dirt_gradient"};
    for (const char* d : dirt)
      v.push_back({d, true, {{{}, {{"scale", I(2)}}}, {{}, {{"disorder", F(0.3f)}}}}});
    static const std::vector<std::string> names = grunge_names();
    for (const std::string& n : names) {
      Spec sp{n.c_str(),
              true,
              {{{}, {{"balance", F(0.7f)}}},
               {{}, {{"contrast", F(0.6f)}}},
               {{}, {{"invert", B(true)}}}}};
      if (n == "grunge_map_010") sp.sweeps.push_back({{}, {{"cracks", F(1.f)}}});
      v.push_back(sp);
    }
    return v;
  }();
  return s;
}

GENERATOR_PROPERTY_SUITE(LibGrunge, grunge_specs, 6, 0.25);

TEST(LibGrunge, CommonControlsDoWhatTheySay) {
  for (const std::string& n : grunge_names()) {
    Image img = gen(n, {}, 6);
    Image inv = gen(n, {{"invert", B(true)}}, 6);
    for (size_t i = 0; i < img.size(); ++i)
      ASSERT_FLOAT_EQ(inv.data()[i], 1.f - img.data()[i]) << n;
    EXPECT_GT(mean(gen(n, {{"balance", F(0.7f)}}, 6)), mean(img) + 0.05) << n;
    EXPECT_LT(mean(gen(n, {{"balance", F(0.3f)}}, 6)), mean(img) - 0.05) << n;
    EXPECT_GT(variance(gen(n, {{"contrast", F(0.6f)}}, 6)), variance(img)) << n;
  }
}

TEST(LibGrunge, CracksDarkenGrungeMap010) {
  const double none = mean(gen("grunge_map_010", {{"cracks", F(0.f)}}, 7));
  const double full = mean(gen("grunge_map_010", {{"cracks", F(1.f)}}, 7));
  EXPECT_LT(full, none - 0.02);
}

TEST(LibGrunge, DirtGradientGrowsTowardsTheBottom) {
  Image img = gen("dirt_gradient", {}, 7);
  auto band_mean = [&](int y0, int y1) {
    double s = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < img.width(); ++x) s += *img.at(x, y);
    return s / ((y1 - y0) * img.width());
  };
  EXPECT_GT(band_mean(100, 118), band_mean(36, 54) + 0.1);
}

// Every dirt and grunge map has its own look: statistics that do not depend on the random
// realisation (mean, spread, detail, share of dark and of bright pixels) differ between any two.
TEST(LibGrunge, EveryMapLooksDifferent) {
  struct Sig {
    std::string name;
    double v[5];
  };
  std::vector<Sig> sigs;
  for (const Spec& s : grunge_specs()) {
    Image img = gen(s.type, {}, 7);
    size_t lo = 0, hi = 0;
    for (size_t i = 0; i < img.size(); ++i) {
      lo += img.data()[i] < 0.2f;
      hi += img.data()[i] > 0.8f;
    }
    const double n = static_cast<double>(img.size());
    sigs.push_back(
        {s.type, {mean(img), std::sqrt(variance(img)), interior_gradient(img), lo / n, hi / n}});
  }
  for (size_t a = 0; a < sigs.size(); ++a)
    for (size_t b = a + 1; b < sigs.size(); ++b) {
      double d = 0;
      for (int k = 0; k < 5; ++k) d = std::max(d, std::abs(sigs[a].v[k] - sigs[b].v[k]));
      EXPECT_GT(d, 0.02) << sigs[a].name << " and " << sigs[b].name << " look alike";
    }
}

}  // namespace
}  // namespace mm::test::libgen::props
