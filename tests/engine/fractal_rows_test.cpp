// The noise generators evaluated row by row (noise_base.cpp, Octave::eval_row) give exactly the
// per-pixel pictures of their goldens, at every thread count.
#include <gtest/gtest.h>

#include "../nodes/lib_test_util.h"
#include "io/image_diff.h"
#include "support/golden.h"

namespace mm {
namespace {

TEST(FractalRows, NoiseGeneratorsMatchTheirGoldensBitForBit) {
  for (const char* name : {"fractal_sum_base", "clouds_1", "clouds_2", "bnw_spots_1"}) {
    const Image img = test::libgen::gen(name);
    test::expect_golden(std::string("lib/") + name, img, DiffThresholds{0.f, 0.f, 0.f});
    ThreadPool one(1);
    test::libgen::GenRun r;
    r.type = name;
    r.pool = &one;
    EXPECT_EQ(r.run(), img) << name;
  }
}

}  // namespace
}  // namespace mm
