// Library fibre fields (fur 1-4, fibers 1-2, wood fibers 1-2): golden at the defaults, range,
// seams, seeds, thread count, and the direction each one promises (measured by the image's
// mean absolute gradient along x versus along y).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "nodes/lib_test_util.h"
#include "support/golden.h"
#include "support/values.h"

namespace mm::test::libgen {
namespace {

// Mean absolute difference between neighbours along x and along y (with wrap-around).
void directional_gradients(const Image& img, double& gx, double& gy) {
  const int w = img.width(), h = img.height();
  gx = gy = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      gx += std::abs(*img.at((x + 1) % w, y) - *img.at(x, y));
      gy += std::abs(*img.at(x, (y + 1) % h) - *img.at(x, y));
    }
  gx /= w * h;
  gy /= w * h;
}

enum Dir { kAny, kVertical, kHorizontal };

struct Spec {
  const char* type;
  Dir dir;  // the strands' main direction
};

const std::vector<Spec>& specs() {
  static const std::vector<Spec> s = {
      {"fur_1", kAny},
      {"fur_2", kVertical},
      {"fur_3", kAny},
      {"fur_4", kAny},
      {"fibers_1", kAny},
      {"fibers_2", kHorizontal},
      {"wood_fibers_1", kVertical},
      {"wood_fibers_2", kVertical},
  };
  return s;
}

class LibFibers : public ::testing::TestWithParam<size_t> {
 protected:
  const Spec& spec() const { return specs()[GetParam()]; }
  Image run(std::map<std::string, Value> p = {}) const { return gen(spec().type, std::move(p)); }
};

TEST_P(LibFibers, GoldenAtDefaults) {
  Image img = run();
  ASSERT_EQ(img.width(), 128);
  ASSERT_EQ(img.channels(), 1);
  expect_golden(std::string("lib/") + spec().type, img);
}

TEST_P(LibFibers, StrandsCoverPartOfTheImageInUnitRange) {
  Image img = run();
  EXPECT_TRUE(all_in_unit_range(img));
  size_t lit = 0;
  float mx = 0.f;
  for (size_t i = 0; i < img.size(); ++i) {
    lit += img.data()[i] > 0.02f;
    mx = std::max(mx, img.data()[i]);
  }
  EXPECT_GT(lit, img.size() / 20) << spec().type;
  EXPECT_GT(mx, 0.7f) << spec().type;
}

TEST_P(LibFibers, Seamless) {
  Image img = run();
  EXPECT_LE(border_gradient(img), 2.0 * interior_gradient(img) + 1e-4) << spec().type;
}

TEST_P(LibFibers, Seeded) {
  Image a = run({{"randomseed", I(0)}}), a2 = run({{"randomseed", I(0)}});
  Image b = run({{"randomseed", I(7)}});
  EXPECT_EQ(max_abs_diff_f(a, a2), 0.f);
  EXPECT_GT(mean_abs_diff(a, b), 0.01) << spec().type;
}

TEST_P(LibFibers, SameOutputForAnyThreadCount) {
  ThreadPool one(1), three(3);
  GenRun r;
  r.type = spec().type;
  r.graph_seed = 12345;
  r.pool = &one;
  Image a = r.run();
  r.pool = &three;
  Image b = r.run();
  EXPECT_TRUE(a == b) << spec().type;
}

TEST_P(LibFibers, StrandsFollowTheirDirection) {
  double gx, gy;
  directional_gradients(run(), gx, gy);
  // Vertical strands vary across x much more than along y, and the other way round.
  if (spec().dir == kVertical) EXPECT_GT(gx, 1.5 * gy) << spec().type;
  if (spec().dir == kHorizontal) EXPECT_GT(gy, 1.5 * gx) << spec().type;
  if (spec().dir == kAny) EXPECT_NEAR(gx / gy, 1.0, 0.3) << spec().type;
}

std::string name_of(const ::testing::TestParamInfo<size_t>& info) {
  return specs()[info.param].type;
}

INSTANTIATE_TEST_SUITE_P(Lib, LibFibers, ::testing::Range<size_t>(0, specs().size()), name_of);

}  // namespace
}  // namespace mm::test::libgen
