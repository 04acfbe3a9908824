#include "io/image_diff.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mm {
namespace {

TEST(ImageDiff, IdenticalImagesPass) {
  Image a(8, 8, 4, 0.5f);
  DiffResult r = diff_images(a, a, {});
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.max_diff, 0.f);
  EXPECT_EQ(r.fraction_over, 0.0);
}

TEST(ImageDiff, SinglePixelOverHardLimitFails) {
  Image a(10, 10, 1, 0.25f), b = a;
  b.at(7, 3)[0] = 0.25f + 0.1f;
  DiffThresholds t;
  t.fail = 0.01f;
  t.fail_fraction = 0.5f;  // the fraction rule alone would allow it
  t.hard = 0.05f;
  DiffResult r = diff_images(a, b, t);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.max_diff, 0.1f, 1e-6f);
  EXPECT_EQ(r.worst_x, 7);
  EXPECT_EQ(r.worst_y, 3);
  EXPECT_DOUBLE_EQ(r.fraction_over, 0.01);
  EXPECT_NE(r.summary().find("(7, 3)"), std::string::npos) << r.summary();
  EXPECT_EQ(r.summary().rfind("FAIL", 0), 0u);
}

TEST(ImageDiff, FractionRule) {
  // 3 of 100 pixels differ by 0.02: over `fail` (0.01) but under `hard` (0.05).
  Image a(10, 10, 4, 0.5f), b = a;
  for (int i = 0; i < 3; ++i) b.at(i, 0)[1] += 0.02f;
  DiffThresholds t;
  t.fail = 0.01f;
  t.hard = 0.05f;
  t.fail_fraction = 0.035f;
  DiffResult ok = diff_images(a, b, t);
  EXPECT_TRUE(ok.passed) << ok.summary();
  EXPECT_NEAR(ok.fraction_over, 0.03, 1e-12);
  t.fail_fraction = 0.025f;
  EXPECT_FALSE(diff_images(a, b, t).passed);
  // A larger `fail` leaves no pixel over it.
  t.fail = 0.03f;
  t.fail_fraction = 0.f;
  EXPECT_TRUE(diff_images(a, b, t).passed);
}

TEST(ImageDiff, MeanIsOverAllPixels) {
  Image a(2, 2, 1, 0.f), b = a;
  b.at(0, 0)[0] = 0.4f;
  DiffThresholds t;
  t.hard = 1.f;
  t.fail_fraction = 1.f;
  EXPECT_NEAR(diff_images(a, b, t).mean_diff, 0.1, 1e-7);
}

TEST(ImageDiff, SizeMismatchFails) {
  DiffResult r = diff_images(Image(4, 4, 1), Image(4, 5, 1), {});
  EXPECT_FALSE(r.sizes_match);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.summary().find("4x4 vs reference 4x5"), std::string::npos) << r.summary();
}

TEST(ImageDiff, GrayComparesAsRgba) {
  Image g(2, 1, 1, 0.5f);
  Image c(2, 1, 4);
  for (int x = 0; x < 2; ++x) {
    float* p = c.at(x, 0);
    p[0] = p[1] = p[2] = 0.5f;
    p[3] = 1.f;
  }
  EXPECT_TRUE(diff_images(g, c, {}).passed);
  c.at(1, 0)[3] = 0.5f;  // alpha differs from the gray's implicit 1
  DiffResult r = diff_images(g, c, {});
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.max_diff, 0.5f, 1e-6f);
  EXPECT_EQ(r.worst_x, 1);
}

TEST(ImageDiff, NanOnOneSideFails) {
  Image a(2, 2, 1, 0.f), b = a;
  b.at(1, 1)[0] = std::nanf("");
  EXPECT_FALSE(diff_images(a, b, {}).passed);
  a.at(1, 1)[0] = std::nanf("");
  EXPECT_TRUE(diff_images(a, b, {}).passed);
}

TEST(ImageDiff, DifferenceImageIsScaledAndClamped) {
  Image a(3, 1, 4, 0.5f), b = a;
  b.at(1, 0)[2] = 0.52f;
  b.at(2, 0)[0] = 0.9f;
  Image d = difference_image(a, b, 10.f);
  ASSERT_EQ(d.channels(), 1);
  EXPECT_FLOAT_EQ(d.at(0, 0)[0], 0.f);
  EXPECT_NEAR(d.at(1, 0)[0], 0.2f, 1e-5f);
  EXPECT_FLOAT_EQ(d.at(2, 0)[0], 1.f);
}

}  // namespace
}  // namespace mm
