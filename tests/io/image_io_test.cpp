#include "io/image_io.h"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/diagnostic.h"
#include "core/file_util.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

class ImageIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mm_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// A deterministic pattern that hits 0, 1 and many values in between.
Image pattern(int w, int h, int c) {
  Image img(w, h, c);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k)
        img.at(x, y)[k] = static_cast<float>((x * 7 + y * 13 + k * 29) % 101) / 100.f;
  return img;
}

float max_abs_diff(const Image& a, const Image& b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  EXPECT_EQ(a.channels(), b.channels());
  float m = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    m = std::max(m, std::fabs(a.data()[i] - b.data()[i]));
  return m;
}

// Expects a UserError whose diagnostic names `file`.
template <class F>
void expect_user_error_naming(F&& f, const std::string& file, const std::string& words = {}) {
  try {
    f();
    ADD_FAILURE() << "expected a UserError for " << file;
  } catch (const UserError& e) {
    EXPECT_EQ(e.diagnostic().file, file);
    if (!words.empty()) {
      EXPECT_NE(e.diagnostic().message.find(words), std::string::npos) << e.diagnostic().message;
    }
  }
}

TEST_F(ImageIoTest, Png8GrayRoundTripWithinOneStep) {
  Image img = pattern(37, 19, 1);
  write_image(dir_ / "g8.png", img, PngBits::Eight);
  Image back = read_image(dir_ / "g8.png");
  ASSERT_EQ(back.channels(), 1);
  EXPECT_LE(max_abs_diff(img, back), 0.5f / 255.f + 1e-6f);
}

TEST_F(ImageIoTest, Png16GrayRoundTripWithinOneStep) {
  Image img = pattern(33, 21, 1);
  img.at(3, 3)[0] = 0.123456789f;
  write_image(dir_ / "g16.png", img, PngBits::Sixteen);
  Image back = read_image(dir_ / "g16.png");
  EXPECT_LE(max_abs_diff(img, back), 1.f / 65535.f);
}

TEST_F(ImageIoTest, Png8RgbaRoundTrip) {
  Image img = pattern(16, 9, 4);
  write_image(dir_ / "c8.png", img);
  Image back = read_image(dir_ / "c8.png");
  ASSERT_EQ(back.channels(), 4);
  EXPECT_LE(max_abs_diff(img, back), 1.f / 255.f);
}

TEST_F(ImageIoTest, Png16RgbaRoundTrip) {
  Image img = pattern(16, 9, 4);
  write_image(dir_ / "c16.png", img, PngBits::Sixteen);
  Image back = read_image(dir_ / "c16.png");
  EXPECT_LE(max_abs_diff(img, back), 1.f / 65535.f);
}

TEST_F(ImageIoTest, EightBitValuesAreExactSteps) {
  Image img(4, 1, 1);
  img.at(0, 0)[0] = 0.f;
  img.at(1, 0)[0] = 1.f;
  img.at(2, 0)[0] = 128.f / 255.f;
  img.at(3, 0)[0] = 2.f;  // clamped
  Image back = decode_png(encode_png(img));
  EXPECT_FLOAT_EQ(back.at(0, 0)[0], 0.f);
  EXPECT_FLOAT_EQ(back.at(1, 0)[0], 1.f);
  EXPECT_FLOAT_EQ(back.at(2, 0)[0], 128.f / 255.f);
  EXPECT_FLOAT_EQ(back.at(3, 0)[0], 1.f);
}

TEST_F(ImageIoTest, ExrRoundTripIsExact) {
  Image c = pattern(23, 11, 4);
  c.at(1, 1)[0] = -3.5f;  // floats outside [0, 1] survive
  c.at(2, 1)[3] = 17.25f;
  write_image(dir_ / "c.exr", c);
  EXPECT_EQ(read_image(dir_ / "c.exr"), c);
  Image g = pattern(8, 5, 1);
  g.at(0, 0)[0] = 1e-7f;
  write_image(dir_ / "g.exr", g);
  Image gb = read_image(dir_ / "g.exr");
  EXPECT_EQ(gb.channels(), 1);
  EXPECT_EQ(gb, g);
}

TEST_F(ImageIoTest, WriteLeavesNoTemporaryFiles) {
  write_image(dir_ / "a.png", pattern(4, 4, 4));
  write_image(dir_ / "a.exr", pattern(4, 4, 1));
  int n = 0;
  for (auto& e : fs::directory_iterator(dir_)) {
    ++n;
    EXPECT_TRUE(e.path().extension() == ".png" || e.path().extension() == ".exr") << e.path();
  }
  EXPECT_EQ(n, 2);
}

// Encodes a PNG with libpng directly, in formats our writer does not produce.
std::string raw_png(int w, int h, int color_type, int depth, const std::vector<uint8_t>& data,
                    const std::vector<png_color>& palette = {},
                    const std::vector<uint8_t>& trns = {}) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep d, png_size_t n) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<char*>(d), n);
      },
      nullptr);
  png_set_IHDR(png, info, w, h, depth, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  if (!trns.empty()) png_set_tRNS(png, info, trns.data(), static_cast<int>(trns.size()), nullptr);
  png_write_info(png, info);
  size_t rowbytes = data.size() / h;
  for (int y = 0; y < h; ++y) png_write_row(png, const_cast<uint8_t*>(data.data() + rowbytes * y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

TEST_F(ImageIoTest, ReadsRgbAsRgbaWithOpaqueAlpha) {
  Image img = decode_png(raw_png(2, 1, PNG_COLOR_TYPE_RGB, 8, {255, 0, 51, 0, 102, 255}));
  ASSERT_EQ(img.channels(), 4);
  EXPECT_FLOAT_EQ(img.at(0, 0)[0], 1.f);
  EXPECT_FLOAT_EQ(img.at(0, 0)[2], 51.f / 255.f);
  EXPECT_FLOAT_EQ(img.at(0, 0)[3], 1.f);
  EXPECT_FLOAT_EQ(img.at(1, 0)[1], 102.f / 255.f);
}

TEST_F(ImageIoTest, ReadsGrayAlphaDroppingAlpha) {
  Image img = decode_png(raw_png(2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, {10, 200, 20, 0}));
  ASSERT_EQ(img.channels(), 1);
  EXPECT_FLOAT_EQ(img.at(0, 0)[0], 10.f / 255.f);
  EXPECT_FLOAT_EQ(img.at(1, 0)[0], 20.f / 255.f);
}

TEST_F(ImageIoTest, ReadsPaletteWithTransparency) {
  std::vector<png_color> pal = {{255, 0, 0}, {0, 0, 255}};
  // 1-bit palette indices: pixels 0,1,1 -> 0b011xxxxx.
  Image img = decode_png(raw_png(3, 1, PNG_COLOR_TYPE_PALETTE, 1, {0x60}, pal, {255, 128}));
  ASSERT_EQ(img.channels(), 4);
  EXPECT_FLOAT_EQ(img.at(0, 0)[0], 1.f);
  EXPECT_FLOAT_EQ(img.at(0, 0)[3], 1.f);
  EXPECT_FLOAT_EQ(img.at(1, 0)[2], 1.f);
  EXPECT_FLOAT_EQ(img.at(2, 0)[3], 128.f / 255.f);
}

TEST_F(ImageIoTest, ReadsLowBitDepthGray) {
  // 2-bit gray: values 0, 1, 2, 3 -> 0, 1/3, 2/3, 1.
  Image img = decode_png(raw_png(4, 1, PNG_COLOR_TYPE_GRAY, 2, {0x1b}));
  ASSERT_EQ(img.channels(), 1);
  EXPECT_FLOAT_EQ(img.at(1, 0)[0], 85.f / 255.f);
  EXPECT_FLOAT_EQ(img.at(3, 0)[0], 1.f);
}

TEST_F(ImageIoTest, MissingFileIsUserErrorNamingIt) {
  for (const char* name : {"missing.png", "missing.exr"}) {
    fs::path p = dir_ / name;
    expect_user_error_naming([&] { read_image(p); }, p.string(), "no such file");
  }
}

TEST_F(ImageIoTest, TruncatedPngIsUserError) {
  std::string bytes = encode_png(pattern(64, 64, 4));
  fs::path p = dir_ / "trunc.png";
  write_file_atomic(p, bytes.substr(0, bytes.size() / 2));
  expect_user_error_naming([&] { read_image(p); }, p.string(), "truncated");
}

TEST_F(ImageIoTest, CorruptPngIsUserError) {
  std::string bytes = encode_png(pattern(64, 64, 4));
  for (size_t i = 40; i < bytes.size() - 20; i += 7) bytes[i] = static_cast<char>(bytes[i] ^ 0x5a);
  fs::path p = dir_ / "corrupt.png";
  write_file_atomic(p, bytes);
  expect_user_error_naming([&] { read_image(p); }, p.string());
  fs::path q = dir_ / "text.png";
  write_file_atomic(q, "this is not an image");
  expect_user_error_naming([&] { read_image(q); }, q.string(), "not a PNG");
  fs::path e = dir_ / "empty.png";
  write_file_atomic(e, "");
  expect_user_error_naming([&] { read_image(e); }, e.string());
}

TEST_F(ImageIoTest, TruncatedAndCorruptExrAreUserErrors) {
  write_image(dir_ / "ok.exr", pattern(64, 64, 4));
  std::string bytes = read_file(dir_ / "ok.exr");
  fs::path t = dir_ / "trunc.exr";
  write_file_atomic(t, bytes.substr(0, bytes.size() / 2));
  expect_user_error_naming([&] { read_image(t); }, t.string());
  fs::path c = dir_ / "garbage.exr";
  write_file_atomic(c, std::string(1000, 'x'));
  expect_user_error_naming([&] { read_image(c); }, c.string());
}

TEST_F(ImageIoTest, OversizedPngHeaderIsRefused) {
  // A valid 1x1 PNG whose IHDR claims 20000x20000 (CRC recomputed): refused from the header.
  std::string bytes = raw_png(1, 1, PNG_COLOR_TYPE_GRAY, 8, {0});
  auto put32 = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
  };
  put32(16, 20000);
  put32(20, 20000);
  uint32_t crc = static_cast<uint32_t>(
      ::crc32(0, reinterpret_cast<const unsigned char*>(bytes.data() + 12), 17));
  put32(29, crc);
  expect_user_error_naming([&] { decode_png(bytes, "big.png"); }, "big.png", "over the limit");
}

TEST_F(ImageIoTest, UnsupportedExtensionIsUserError) {
  expect_user_error_naming([&] { write_image(dir_ / "x.jpg", pattern(2, 2, 1)); },
                           (dir_ / "x.jpg").string(), "unsupported");
  EXPECT_FALSE(fs::exists(dir_ / "x.jpg"));
}

}  // namespace
}  // namespace mm
