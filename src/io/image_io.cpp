#include "io/image_io.h"

#include <png.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstring>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/file_util.h"

namespace mm {

namespace fs = std::filesystem;

namespace {

// Largest accepted side: refuse before allocating anything for a hostile header.
constexpr int kMaxImageSide = 16384;
// A compressed PNG of the largest size cannot sensibly exceed this.
constexpr uint64_t kMaxImageFileBytes = 2ull << 30;

[[noreturn]] void image_error(const std::string& file, const std::string& why) {
  Diagnostic d;
  d.file = file;
  d.message = why;
  throw UserError(d);
}

void check_dimensions(const std::string& file, long long w, long long h) {
  if (w <= 0 || h <= 0)
    image_error(file,
                "image has an empty size (" + std::to_string(w) + "x" + std::to_string(h) + ")");
  if (w > kMaxImageSide || h > kMaxImageSide)
    image_error(file, "image is " + std::to_string(w) + "x" + std::to_string(h) +
                          ", over the limit of " + std::to_string(kMaxImageSide) +
                          " pixels a side");
}

std::string lower_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

inline float clamp01(float v) {
  // NaN maps to 0 so a broken pixel never turns into an arbitrary byte.
  if (!(v > 0.f)) return 0.f;
  return v < 1.f ? v : 1.f;
}

// ---------------------------------------------------------------------------------------------
// PNG. libpng reports errors by longjmp; every object with a destructor lives in the caller's
// frame before setjmp, so the jump never skips a destructor.

struct PngReadState {
  const unsigned char* data = nullptr;
  size_t size = 0;
  size_t pos = 0;
  char error[256] = {};
};

void png_error_fn(png_structp png, png_const_charp msg) {
  auto* err = static_cast<char*>(png_get_error_ptr(png));
  std::snprintf(err, 256, "%s", msg);
  png_longjmp(png, 1);
}

void png_warning_fn(png_structp, png_const_charp) {}

void png_read_fn(png_structp png, png_bytep out, png_size_t n) {
  auto* st = static_cast<PngReadState*>(png_get_io_ptr(png));
  if (n > st->size - st->pos) png_error(png, "file is truncated");
  std::memcpy(out, st->data + st->pos, n);
  st->pos += n;
}

struct PngWriteState {
  std::string* out = nullptr;
};

void png_write_fn(png_structp png, png_bytep data, png_size_t n) {
  auto* st = static_cast<PngWriteState*>(png_get_io_ptr(png));
  st->out->append(reinterpret_cast<const char*>(data), n);
}

void png_flush_fn(png_structp) {}

struct PngDecoded {
  png_uint_32 width = 0, height = 0;
  int channels = 0;   // after transforms: 1 (gray), 2 (gray+alpha), 3 (RGB), 4 (RGBA)
  int bit_depth = 0;  // 8 or 16
  std::vector<unsigned char> pixels;
  std::vector<png_bytep> rows;
};

// Returns false with state.error set on a libpng error.
bool png_decode_raw(PngReadState& state, PngDecoded& out, std::string& size_error) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, state.error, png_error_fn, png_warning_fn);
  if (!png) {
    std::snprintf(state.error, sizeof state.error, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(state.error, sizeof state.error, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &state, png_read_fn);
  // libpng refuses oversized headers itself; we check again to give our own message.
  png_set_user_limits(png, 0x7fffffff, 0x7fffffff);
  png_read_info(png, info);
  png_uint_32 w = png_get_image_width(png, info);
  png_uint_32 h = png_get_image_height(png, info);
  if (w == 0 || h == 0 || w > static_cast<png_uint_32>(kMaxImageSide) ||
      h > static_cast<png_uint_32>(kMaxImageSide)) {
    out.width = w;
    out.height = h;
    size_error = "oversize";
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  int color_type = png_get_color_type(png, info);
  int depth = png_get_bit_depth(png, info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out.width = w;
  out.height = h;
  out.channels = png_get_channels(png, info);
  out.bit_depth = png_get_bit_depth(png, info);
  if (out.bit_depth != 8 && out.bit_depth != 16) png_error(png, "unsupported bit depth");
  size_t rowbytes = png_get_rowbytes(png, info);
  out.pixels.resize(rowbytes * h);
  out.rows.resize(h);
  for (png_uint_32 y = 0; y < h; ++y) out.rows[y] = out.pixels.data() + rowbytes * y;
  png_read_image(png, out.rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

// Writes a PNG of `height` rows that `row_at(y)` supplies (already in PNG's sample layout).
// Returns false with `error` set on a libpng error. `row_at` runs inside libpng's setjmp region:
// it must not create objects that need destruction.
bool png_write_rows(std::string& out, char* error, int width, int height, int bits, int color_type,
                    int zlib_level, bool no_filter,
                    const std::function<const png_byte*(int)>& row_at) {
  PngWriteState state{&out};
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, error, png_error_fn, png_warning_fn);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &state, png_write_fn, png_flush_fn);
  png_set_compression_level(png, zlib_level);
  if (no_filter) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, width, height, bits, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, const_cast<png_bytep>(row_at(y)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Returns false with `error` set on a libpng error.
bool png_encode_raw(const Image& img, int bits, std::string& out, char* error) {
  // Quantize first (outside the setjmp region) into big-endian samples as PNG stores them.
  const int src_c = img.channels();
  const int dst_c = src_c == 1 ? 1 : 4;
  const size_t bps = bits == 16 ? 2 : 1;
  const size_t rowbytes = static_cast<size_t>(img.width()) * dst_c * bps;
  std::vector<unsigned char> buf(rowbytes * img.height());
  for (int y = 0; y < img.height(); ++y) {
    const float* src = img.row(y);
    unsigned char* dst = buf.data() + rowbytes * y;
    for (int x = 0; x < img.width(); ++x) {
      for (int k = 0; k < dst_c; ++k) {
        float v = clamp01(src[static_cast<size_t>(x) * src_c + k]);
        if (bits == 16) {
          auto q = static_cast<unsigned>(std::lround(v * 65535.f));
          *dst++ = static_cast<unsigned char>(q >> 8);
          *dst++ = static_cast<unsigned char>(q & 0xff);
        } else {
          *dst++ = static_cast<unsigned char>(std::lround(v * 255.f));
        }
      }
    }
  }
  // Fast zlib level: outputs are written often (previews, renders) and re-compressed rarely.
  return png_write_rows(out, error, img.width(), img.height(), bits,
                        dst_c == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGBA, 3, false,
                        [&](int y) { return buf.data() + rowbytes * y; });
}

bool png_encode_xrgb32(const unsigned char* data, int width, int height, int stride,
                       std::string& out, char* error) {
  std::vector<png_byte> row(static_cast<size_t>(width) * 3);
  // Graph pictures are re-encoded at every search step: the fastest zlib level, no filter.
  return png_write_rows(out, error, width, height, 8, PNG_COLOR_TYPE_RGB, 1, true, [&](int y) {
    const unsigned char* src = data + static_cast<size_t>(y) * stride;
    for (int x = 0; x < width; ++x) {
      uint32_t v;
      std::memcpy(&v, src + 4 * static_cast<size_t>(x), 4);
      row[3 * x + 0] = static_cast<png_byte>((v >> 16) & 0xff);
      row[3 * x + 1] = static_cast<png_byte>((v >> 8) & 0xff);
      row[3 * x + 2] = static_cast<png_byte>(v & 0xff);
    }
    return static_cast<const png_byte*>(row.data());
  });
}

void check_writable(const fs::path& path, const Image& img) {
  if (img.empty() || img.width() <= 0 || img.height() <= 0)
    image_error(path.string(), "cannot write an empty image");
  if (img.channels() != 1 && img.channels() != 4)
    image_error(path.string(), "cannot write an image with " + std::to_string(img.channels()) +
                                   " channels (1 or 4 expected)");
}

// ---------------------------------------------------------------------------------------------
// OpenEXR (32-bit float, Y for gray, RGBA for color).

Image read_exr(const fs::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) image_error(file, "no such file");
  if (fs::is_directory(path, ec)) image_error(file, "is a directory, not a file");
  try {
    Imf::InputFile in(file.c_str());
    const Imath::Box2i dw = in.header().dataWindow();
    const long long w = static_cast<long long>(dw.max.x) - dw.min.x + 1;
    const long long h = static_cast<long long>(dw.max.y) - dw.min.y + 1;
    check_dimensions(file, w, h);
    const Imf::ChannelList& chans = in.header().channels();
    const bool has_rgb = chans.findChannel("R") || chans.findChannel("G") || chans.findChannel("B");
    const bool has_y = chans.findChannel("Y") != nullptr;
    if (!has_rgb && !has_y) image_error(file, "EXR has neither R, G, B nor Y channels");
    const int c = has_rgb ? 4 : 1;
    Image img(static_cast<int>(w), static_cast<int>(h), c);
    // The frame buffer is addressed by absolute data-window coordinates.
    const size_t xs = sizeof(float) * c;
    const size_t ys = xs * static_cast<size_t>(w);
    char* base = reinterpret_cast<char*>(img.data()) -
                 static_cast<ptrdiff_t>(dw.min.x) * static_cast<ptrdiff_t>(xs) -
                 static_cast<ptrdiff_t>(dw.min.y) * static_cast<ptrdiff_t>(ys);
    Imf::FrameBuffer fb;
    if (c == 4) {
      const char* names[4] = {"R", "G", "B", "A"};
      const double fill[4] = {0.0, 0.0, 0.0, 1.0};
      for (int k = 0; k < 4; ++k)
        fb.insert(names[k],
                  Imf::Slice(Imf::FLOAT, base + sizeof(float) * k, xs, ys, 1, 1, fill[k]));
    } else {
      fb.insert("Y", Imf::Slice(Imf::FLOAT, base, xs, ys, 1, 1, 0.0));
    }
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);
    return img;
  } catch (const UserError&) {
    throw;
  } catch (const std::exception& e) {
    image_error(file, std::string("cannot read EXR (corrupt or truncated file): ") + e.what());
  }
}

void write_exr(const fs::path& path, const Image& img) {
  write_atomic_with(path, [&](const fs::path& tmp) {
    try {
      Imf::Header header(img.width(), img.height());
      header.compression() = Imf::ZIP_COMPRESSION;
      const int c = img.channels();
      const size_t xs = sizeof(float) * c;
      const size_t ys = xs * static_cast<size_t>(img.width());
      char* base = reinterpret_cast<char*>(const_cast<float*>(img.data()));
      Imf::FrameBuffer fb;
      if (c == 4) {
        const char* names[4] = {"R", "G", "B", "A"};
        for (int k = 0; k < 4; ++k) {
          header.channels().insert(names[k], Imf::Channel(Imf::FLOAT));
          fb.insert(names[k], Imf::Slice(Imf::FLOAT, base + sizeof(float) * k, xs, ys));
        }
      } else {
        header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
        fb.insert("Y", Imf::Slice(Imf::FLOAT, base, xs, ys));
      }
      Imf::OutputFile out(tmp.string().c_str(), header);
      out.setFrameBuffer(fb);
      out.writePixels(img.height());
    } catch (const std::exception& e) {
      image_error(path.string(), std::string("cannot write EXR: ") + e.what());
    }
  });
}

}  // namespace

Image decode_png(const std::string& bytes, const std::string& name) {
  static const unsigned char kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSig, 8) != 0)
    image_error(name, bytes.empty() ? "empty file, not a PNG" : "not a PNG file (bad signature)");
  PngReadState state;
  state.data = reinterpret_cast<const unsigned char*>(bytes.data());
  state.size = bytes.size();
  PngDecoded dec;
  std::string size_error;
  if (!png_decode_raw(state, dec, size_error)) {
    if (!size_error.empty()) check_dimensions(name, dec.width, dec.height);
    image_error(name, std::string("cannot read PNG (corrupt or truncated file): ") + state.error);
  }
  const int w = static_cast<int>(dec.width), h = static_cast<int>(dec.height);
  const int sc = dec.channels;
  const bool color = sc >= 3;
  Image img(w, h, color ? 4 : 1);
  const float scale = dec.bit_depth == 16 ? 1.f / 65535.f : 1.f / 255.f;
  for (int y = 0; y < h; ++y) {
    const unsigned char* src = dec.rows[y];
    float* dst = img.row(y);
    for (int x = 0; x < w; ++x) {
      float v[4] = {0.f, 0.f, 0.f, 1.f};
      for (int k = 0; k < sc; ++k) {
        unsigned s = dec.bit_depth == 16 ? (unsigned(src[0]) << 8) | src[1] : src[0];
        src += dec.bit_depth == 16 ? 2 : 1;
        v[k] = static_cast<float>(s) * scale;
      }
      if (color) {
        for (int k = 0; k < 4; ++k) dst[4 * static_cast<size_t>(x) + k] = v[k];
      } else {
        dst[x] = v[0];  // gray + alpha: alpha dropped
      }
    }
  }
  return img;
}

std::string encode_png(const Image& img, PngBits bits) {
  if (img.empty() || (img.channels() != 1 && img.channels() != 4))
    throw InternalError("encode_png: image must be non-empty with 1 or 4 channels");
  std::string out;
  char error[256] = {};
  if (!png_encode_raw(img, static_cast<int>(bits), out, error))
    throw InternalError(std::string("PNG encoding failed: ") + error);
  return out;
}

std::string encode_png_xrgb32(const unsigned char* data, int width, int height, int stride) {
  if (!data || width <= 0 || height <= 0 || stride < 4 * width)
    throw InternalError("encode_png_xrgb32: bad image layout");
  std::string out;
  char error[256] = {};
  if (!png_encode_xrgb32(data, width, height, stride, out, error))
    throw InternalError(std::string("PNG encoding failed: ") + error);
  return out;
}

Image read_image(const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return decode_png(read_file(path, kMaxImageFileBytes), path.string());
  if (ext == ".exr") return read_exr(path);
  image_error(path.string(), "unsupported image format '" + ext + "' (use .png or .exr)");
}

void write_image(const fs::path& path, const Image& img, PngBits bits) {
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".exr")
    image_error(path.string(), "unsupported image format '" + ext + "' (use .png or .exr)");
  check_writable(path, img);
  if (ext == ".png")
    write_file_atomic(path, encode_png(img, bits));
  else
    write_exr(path, img);
}

}  // namespace mm
