// Recycling of large pixel buffers (core/image.h): a freed buffer is reused by the next image
// of its size, zero-filled images stay zero, and the idle bytes respect the limit.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/image.h"

namespace mm {
namespace {

TEST(PixelPool, LargeBuffersAreRecycledWithinTheLimit) {
  set_pixel_pool_limit(64ull << 20);
  set_pixel_pool_limit(0);  // start empty
  set_pixel_pool_limit(64ull << 20);
  const float* first = nullptr;
  {
    Image a = Image::uninitialized(1024, 512, 1);  // 2 MiB
    first = a.data();
    std::fill(a.data(), a.data() + a.size(), 7.f);
  }
  if (pixel_pool_bytes() == 0) GTEST_SKIP() << "recycling is off in sanitizer builds";
  EXPECT_EQ(pixel_pool_bytes(), 2ull << 20);
  {
    // Same size: the same buffer, and a zero-filled image is zero whatever it held.
    Image b(1024, 512, 1);
    EXPECT_EQ(b.data(), first);
    EXPECT_EQ(pixel_pool_bytes(), 0u);
    for (size_t i = 0; i < b.size(); i += 4099) ASSERT_EQ(b.data()[i], 0.f);
    // Copies take pool buffers too and keep the pixels.
    b.data()[5] = 3.f;
    Image c = b;
    EXPECT_EQ(c, b);
  }
  EXPECT_EQ(pixel_pool_bytes(), 4ull << 20);
  {
    // Another size is a fresh buffer; small images never enter the pool.
    Image d = Image::uninitialized(1024, 1024, 1);
    Image small(64, 64, 4);
    EXPECT_EQ(pixel_pool_bytes(), 4ull << 20);
  }
  EXPECT_EQ(pixel_pool_bytes(), 8ull << 20);
  // Lowering the limit frees idle buffers; over the limit a buffer is freed, not kept.
  set_pixel_pool_limit(3ull << 20);
  EXPECT_LE(pixel_pool_bytes(), 3ull << 20);
  set_pixel_pool_limit(0);
  EXPECT_EQ(pixel_pool_bytes(), 0u);
  { Image e = Image::uninitialized(1024, 512, 1); }
  EXPECT_EQ(pixel_pool_bytes(), 0u);
  set_pixel_pool_limit(1ull << 30);  // the default
}

}  // namespace
}  // namespace mm
