#pragma once
// The image distance of inverse generation (docs/inverse.md): how far a render is from the
// target render. Two terms, both on 64x64 box-downsampled images in CIELAB:
//  - colour: RMS of the per-pixel CIELAB difference (Delta E 1976) divided by 100;
//  - statistics: relative Frobenius difference of the Gram matrices of a small feature set
//    (L, a, b, and the horizontal and vertical L gradients, all /100) at 64² and 32²,
//    averaged over the two scales; insensitive to where things are, sensitive to what
//    colours and which edge directions and strengths occur (a Gram-matrix style term).
// total = 0.5 * colour + 0.5 * statistics; 0 for identical images, symmetric.
#include "core/image.h"

namespace mm {

struct ImageDistance {
  double color = 0;
  double stats = 0;
  double total = 0;
};

// `a` and `b`: display (sRGB-encoded) images of any size, 1 or 4 channels (alpha ignored).
// Throws UserError for an empty image.
ImageDistance image_distance(const Image& a, const Image& b);

// Precomputed side of a distance (the target, compared with many renders).
struct DistanceFeatures {
  Image lab64;                              // 64x64 RGBA: L, a, b, unused
  double gram64[15] = {}, gram32[15] = {};  // upper triangles of the 5x5 Gram matrices
};
DistanceFeatures distance_features(const Image& img);
ImageDistance image_distance(const DistanceFeatures& a, const DistanceFeatures& b);

}  // namespace mm
