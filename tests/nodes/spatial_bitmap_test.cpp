// Bitmap: loading through the host's resource loader, stretching, failures.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "io/image_io.h"
#include "nodes/spatial_test_util.h"

namespace mm {
namespace {

using spatial_test::make_color;
using spatial_test::make_gray;
using spatial_test::max_diff;
using spatial_test::noise;
using spatial_test::shifted;
using spatial_test::SpatialRun;

// A loader serving one in-memory image under one path; anything else is "not found".
ResourceLoader serve(std::string path, Image img) {
  auto shared = std::make_shared<Image>(std::move(img));
  return [path, shared](const std::string& p) -> ImagePtr {
    if (p != path) throw UserError("", "", "file not found: " + p);
    return shared;
  };
}

SpatialRun bitmap_run(const std::string& path, ResourceLoader loader, int size_log2) {
  SpatialRun r{"bitmap", {{"bitmapresourcepath", Value{path}}}, {}};
  r.size_log2 = size_log2;
  r.loader = std::move(loader);
  return r;
}

const std::string kPath = "pkg:///Resources/test_image?dependency=1";

TEST(SpatialBitmap, SameSizeIsTheImage) {
  Image img = make_color(32, 32, [](int x, int y, int k) { return noise(x, y, k); });
  SpatialRun r = bitmap_run(kPath, serve(kPath, img), 5);
  EXPECT_EQ(max_diff(r.run(), img), 0.f);
}

TEST(SpatialBitmap, NearestStretchRepeatsPixels) {
  Image img = make_color(16, 16, [](int x, int y, int k) { return noise(x, y, k); });
  SpatialRun r = bitmap_run(kPath, serve(kPath, img), 6);
  r.params["resizemethod"] = int32_t{1};
  Image out = r.run();
  ASSERT_EQ(out.width(), 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int k = 0; k < 4; ++k) ASSERT_EQ(out.at(x, y)[k], img.at(x / 4, y / 4)[k]);
}

TEST(SpatialBitmap, SmoothShrinkAveragesAndEnlargeInterpolates) {
  Image big = make_gray(128, 128, [](int x, int y) { return noise(x, y); });
  SpatialRun r = bitmap_run(kPath, serve(kPath, big), 6);
  r.params["colorswitch"] = false;
  Image out = r.run();
  ASSERT_EQ(out.channels(), 1);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      float want = 0.25f * (*big.at(2 * x, 2 * y) + *big.at(2 * x + 1, 2 * y) +
                            *big.at(2 * x, 2 * y + 1) + *big.at(2 * x + 1, 2 * y + 1));
      ASSERT_NEAR(*out.at(x, y), want, 1e-6);
    }
  Image small = make_gray(32, 32, [](int x, int y) { return noise(x, y, 1); });
  SpatialRun e = bitmap_run(kPath, serve(kPath, small), 6);
  e.params["colorswitch"] = false;
  Image up = e.run();
  // Output pixel 2x + 1 lies a quarter pixel right of source pixel x: 0.75 / 0.25 weights.
  EXPECT_NEAR(*up.at(11, 8),
              0.75f * 0.75f * *small.at(5, 4) + 0.25f * 0.75f * *small.at(6, 4) +
                  0.75f * 0.25f * *small.at(5, 3) + 0.25f * 0.25f * *small.at(6, 3),
              1e-6);
}

TEST(SpatialBitmap, GrayModeFromColorFileUsesTheRgbMean) {
  Image img = make_color(16, 16, [](int, int, int k) { return 0.1f * (k + 1); });
  SpatialRun r = bitmap_run(kPath, serve(kPath, img), 4);
  r.params["colorswitch"] = false;
  Image out = r.run();
  ASSERT_EQ(out.channels(), 1);
  EXPECT_NEAR(*out.at(3, 3), 0.2f, 1e-6);
}

TEST(SpatialBitmap, ColorModeFromGrayFileIsOpaqueGray) {
  Image img = make_gray(16, 16, [](int x, int) { return x / 16.f; });
  SpatialRun r = bitmap_run(kPath, serve(kPath, img), 4);
  Image out = r.run();
  ASSERT_EQ(out.channels(), 4);
  EXPECT_NEAR(out.at(4, 1)[0], 0.25f, 1e-6);
  EXPECT_NEAR(out.at(4, 1)[2], 0.25f, 1e-6);
  EXPECT_EQ(out.at(4, 1)[3], 1.f);
}

TEST(SpatialBitmap, MissingFileFailsNamingNodeFieldAndPath) {
  SpatialRun r = bitmap_run("pkg:///Resources/nowhere", serve(kPath, Image(4, 4, 4)), 4);
  r.run(false);
  EXPECT_FALSE(r.result.ok());
  Diagnostic d = r.error();
  EXPECT_EQ(d.node, "node");
  EXPECT_EQ(d.field, "params.bitmapresourcepath");
  EXPECT_NE(d.message.find("pkg:///Resources/nowhere"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("not found"), std::string::npos) << d.message;
}

TEST(SpatialBitmap, NoLoaderOrNoPathFailsClearly) {
  SpatialRun r = bitmap_run(kPath, nullptr, 4);
  r.run(false);
  EXPECT_EQ(r.error().field, "params.bitmapresourcepath");
  EXPECT_NE(r.error().message.find("no resource loader"), std::string::npos) << r.error().message;
  SpatialRun e = bitmap_run("", serve(kPath, Image(4, 4, 4)), 4);
  e.run(false);
  EXPECT_NE(e.error().message.find("no bitmap resource"), std::string::npos) << e.error().message;
}

TEST(SpatialBitmap, LoadsAFileWrittenToDisk) {
  // A real file through a loader that reads images from disk.
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("mm_spatial_bitmap_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Image img = make_color(16, 16, [](int x, int y, int k) {
    return k == 3 ? 1.f : static_cast<float>((x * 16 + y * 3 + k * 50) % 256) / 255.f;
  });
  write_image(dir / "tex.png", img);
  ResourceLoader disk = [dir](const std::string& p) -> ImagePtr {
    return std::make_shared<Image>(read_image(dir / p));
  };
  SpatialRun r = bitmap_run("tex.png", disk, 4);
  EXPECT_LT(max_diff(r.run(), img), 0.5f / 255.f);
  SpatialRun m = bitmap_run("missing.png", disk, 4);
  m.run(false);
  EXPECT_EQ(m.error().field, "params.bitmapresourcepath");
  EXPECT_NE(m.error().message.find("missing.png"), std::string::npos) << m.error().message;
  fs::remove_all(dir);
}

TEST(SpatialBitmap, TilingSeamShiftCommutes) {
  // Smooth 2x enlargement wraps: shifting the file by k shifts the output by 2k.
  Image img = make_color(32, 32, [](int x, int y, int k) { return noise(x, y, k); });
  SpatialRun a = bitmap_run(kPath, serve(kPath, img), 6);
  SpatialRun b = bitmap_run(kPath, serve(kPath, shifted(img, 3, 7)), 6);
  EXPECT_LT(max_diff(b.run(), shifted(a.run(), 6, 14)), 1e-6);
}

}  // namespace
}  // namespace mm
