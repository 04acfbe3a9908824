// The cache-friendly paths of the heavy library filters against the straightforward code they
// replace: Blur HQ's row / column / diagonal box passes against the generic directional blur,
// bit for bit, on square and non-square images, and the generic blur's wrapped chains on images
// wider than tall.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "core/hash.h"
#include "core/thread_pool.h"
#include "nodes/filter_common.h"
#include "support/test_images.h"

namespace mm::test::libfast {
namespace {

Image noise(int w, int h, int channels, uint64_t seed) {
  Image img(w, h, channels);
  for (size_t i = 0; i < img.size(); ++i) img.data()[i] = hash_float(seed, i);
  return img;
}

TEST(LibFilterFast, DirectionalBoxMatchesGenericBlur) {
  ThreadPool& pool = ThreadPool::global();
  const std::tuple<int, int> sizes[] = {{64, 64}, {96, 96}, {128, 64}, {64, 128}, {60, 20}};
  // Blur HQ's directions (rows, columns, both diagonals) plus one of the generic code's own.
  const double angles[] = {0.0, 0.125, 0.25, 0.875, 0.375, 0.0625};
  for (auto [w, h] : sizes)
    for (int ch : {1, 4}) {
      const Image in = noise(w, h, ch, 7 + w + ch);
      for (double a : angles)
        for (double r : {0.8, 3.3, 40.0, 300.0}) {
          SCOPED_TRACE(testing::Message()
                       << w << "x" << h << " ch " << ch << " angle " << a << " r " << r);
          const Image fast = libf::directional_box(in, r, a, pool);
          const Image ref = spatial::directional_blur(in, r, a, pool);
          ASSERT_TRUE(fast == ref);
        }
    }
}

// A box blur of a constant stays that constant along any direction; before the chain cursor
// reduced row shifts larger than the height, diagonal lines on a 2:1 image read past the rows.
TEST(LibFilterFast, GenericDirectionalBlurOnWideImagesStaysInside) {
  ThreadPool& pool = ThreadPool::global();
  for (auto [w, h] : {std::tuple{128, 64}, std::tuple{200, 40}})
    for (double a : {0.125, 0.875, 0.1}) {
      const Image in(w, h, 1, 0.25f);
      const Image out = spatial::directional_blur(in, 5.0, a, pool);
      for (size_t i = 0; i < out.size(); ++i)
        ASSERT_NEAR(out.data()[i], 0.25f, 1e-5f) << w << "x" << h << " angle " << a << " at " << i;
    }
}

TEST(LibFilterFast, BlurHqIsDeterministicOnNonSquareImages) {
  ThreadPool& pool = ThreadPool::global();
  const Image in = noise(128, 64, 4, 3);
  const Image a = libf::blur_hq(in, 6.6, true, pool);
  const Image b = libf::blur_hq(in, 6.6, true, pool);
  EXPECT_TRUE(a == b);
  float lo = 1.f, hi = 0.f;
  for (size_t i = 0; i < a.size(); ++i) {
    lo = std::min(lo, a.data()[i]);
    hi = std::max(hi, a.data()[i]);
  }
  // A mean of values in [0, 1).
  EXPECT_GE(lo, 0.f);
  EXPECT_LE(hi, 1.f);
}

}  // namespace
}  // namespace mm::test::libfast
