#pragma once
// Mipmapped sampling of pattern inputs for the stamping generators (Tile Sampler, Tile
// Generator, Tile Random, the Splatters): their bilinear_mipmap filtering reads a wrapping 2x2
// box pyramid of each input trilinearly, at the level of the texels one output pixel spans in
// the stamp, so inputs stamped small read their local means instead of aliasing. At one texel
// per pixel or magnified it is level 0, which is plain bilinear (the same float operations).
#include <vector>

#include "core/image.h"
#include "core/thread_pool.h"

namespace mm::lib {

// The catalog's image / pattern input filtering enum, shared by every stamping generator.
enum StampFilter : int { kFilterMipmap = 0, kFilterBilinear = 1, kFilterNearest = 2 };

// Level 0 is the input, each further level the 2x2 box mean of the one before (texel pairs wrap
// at odd sizes, as the stamps wrap), down to 1 x 1.
struct MipPyramid {
  const Image* base = nullptr;
  std::vector<Image> coarser;  // levels 1, 2, ...

  int levels() const { return 1 + static_cast<int>(coarser.size()); }
  const Image& level(int l) const { return l == 0 ? *base : coarser[static_cast<size_t>(l - 1)]; }
};

MipPyramid mip_pyramid(const Image& img, ThreadPool& pool);

// Fractional mip level of an affine stamp: log2 of the texels of `img` one output pixel spans,
// the longer of the footprints of a pixel step along x and along y. The stamp maps its square of
// half-size (hx, hy) in UV, turned by (ca, sa), onto the whole input; the output is fw x fh
// pixels. Below 0 (magnified) it is level 0; capped so a vanishing stamp reads the 1 x 1 level.
float stamp_lod(const Image& img, float hx, float hy, float ca, float sa, float fw, float fh);

// Trilinear sample at UV (wrapping): bilinear in the two levels around `lod`, blended by its
// fraction; writes img.channels() values.
void sample_mip(const MipPyramid& m, float lod, float u, float v, float* out);

// Pyramids of the pattern inputs a stamping generator may pick (inputs[0, n), null when not
// connected), built only when `build` (mipmapped filtering of an image pattern); the others stay
// empty and pyramid() gives null for them.
class StampMips {
 public:
  StampMips(const Image* const* inputs, int n, bool build, ThreadPool& pool);
  const MipPyramid* pyramid(int k) const {
    return k < static_cast<int>(mips_.size()) && mips_[static_cast<size_t>(k)].base
               ? &mips_[static_cast<size_t>(k)]
               : nullptr;
  }

 private:
  std::vector<MipPyramid> mips_;
};

}  // namespace mm::lib
