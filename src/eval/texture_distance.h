#pragma once
// A texture distance that sees structure, without learned weights (docs/inverse.md): how far
// a render is from a photograph as a person judges textures, not pixel by pixel. Both images
// are reduced to statistics of an analysis size (a power of two, the same for both):
//  - structure: per scale of an undecimated Laplacian pyramid of the luminance (CIELAB L, 4
//    scales at 64 px, 6 at 256), the Gram matrix of a fixed filter bank (the band, its first
//    derivatives along 0, 45, 90 and 135 degrees, its three second derivatives), compared as a
//    relative Frobenius difference;
//  - detail: the energy (mean absolute value) of each band, compared in log: a flat patch has
//    none, a brick wall a lot at its mortar scale;
//  - marginals: skewness and kurtosis of each band;
//  - spectrum: the luminance power spectrum in 6 radial (octave) x 8 orientation bins,
//    normalized to a distribution and compared in log;
//  - colour: the CIELAB pixel distribution, a sliced Wasserstein distance over 16 fixed
//    directions (Delta E units / 100).
// The textures tile (periodic boundaries), so a shifted copy has the same statistics; a copy
// turned by a quarter turn is matched too: the distance is the smaller of the two orientations
// of the first image. Weights are documented in docs/inverse.md (calibrated on real photos).
#include <array>
#include <string>
#include <vector>

#include "core/image.h"

namespace mm {

struct TextureFeatures {
  int size = 0;                      // analysis size (pixels a side)
  int scales = 0;                    // pyramid scales
  std::vector<double> gram;          // per scale, the upper triangle of the filter Gram matrix
  std::vector<double> energy;        // per scale: mean |band|
  std::vector<double> moments;       // per scale: skewness, kurtosis of the band
  std::vector<double> spectrum;      // log of the normalized power in radial x orientation bins
  std::vector<float> color;          // per direction, the sorted quantiles of the projection
  std::array<double, 3> mean_lab{};  // mean CIELAB colour
  double fine_energy = 0;            // energy of the two finest bands (detail the image keeps)
};

struct TextureDistance {
  double structure = 0, detail = 0, marginals = 0, spectrum = 0, color = 0;
  double total = 0;
  bool quarter_turn = false;  // the turned orientation was the nearer
};

// The weights of the total (docs/inverse.md explains their calibration).
struct TextureWeights {
  double structure = 1.0, detail = 0.5, marginals = 0.15, spectrum = 0.35, color = 3.0;
  // Structure and detail of each image divided by its total band energy: the shape of the
  // texture whatever its contrast (retrieval: a fit changes contrast easily, structure not).
  bool contrast_invariant = false;
};

// `display`: an sRGB-encoded image of any size, 1 or 4 channels (alpha ignored), resampled to
// `size` x `size` (area average when shrinking). Throws UserError for an empty image or a size
// that is not a power of two between 16 and 1024.
TextureFeatures texture_features(const Image& display, int size = 256);

// A target's features in both orientations (computed once, compared with many images).
struct TextureTarget {
  TextureFeatures upright, quarter_turn;
};
TextureTarget texture_target(const Image& display, int size = 256);

// The distance of `candidate` from `target`: the smaller of the two orientations. Throws
// InternalError when the analysis sizes differ.
TextureDistance texture_distance(const TextureTarget& target, const TextureFeatures& candidate,
                                 const TextureWeights& w = {});
// Between two images (the first in both orientations); symmetric up to the orientation choice.
TextureDistance texture_distance(const Image& a, const Image& b, int size = 256,
                                 const TextureWeights& w = {});

// The components as one line ("structure 0.12 detail 0.05 ... total 0.31").
std::string describe(const TextureDistance& d);

}  // namespace mm
