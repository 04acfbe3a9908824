#pragma once
// Image files: PNG (8 or 16 bit, gray or RGBA) and OpenEXR (float). Writers are atomic
// (temporary file + rename). Errors are UserErrors naming the file.
#include <filesystem>

#include "core/image.h"

namespace mm {

enum class PngBits { Eight = 8, Sixteen = 16 };

// Reads PNG or EXR by extension (.png, .exr). Gray/gray+alpha files give 1 channel (alpha
// dropped), RGB/RGBA give 4 (alpha 1 when absent). PNG values are taken as stored (no
// colour-space conversion).
Image read_image(const std::filesystem::path& path);

// Writes by extension: .png (8 or 16 bit, values clamped to [0, 1]) or .exr (32-bit float).
void write_image(const std::filesystem::path& path, const Image& img,
                 PngBits bits = PngBits::Eight);

// In-memory PNG encoding (for data URIs and tests).
std::string encode_png(const Image& img, PngBits bits = PngBits::Eight);
Image decode_png(const std::string& bytes, const std::string& name_for_errors = "<memory>");

// An 8-bit RGB PNG from rows of 32-bit words 0xXXRRGGBB (Cairo's RGB24 surfaces; the high
// byte is ignored), `stride` bytes apart. Fast settings for pictures made once per synthesis
// step: zlib level 1 and no row filtering (about 5x faster than adaptive filtering at the
// default level, files about 20% larger).
std::string encode_png_xrgb32(const unsigned char* data, int width, int height, int stride);

}  // namespace mm
