#pragma once
// The judge of inverse generation from photographs (docs/inverse.md, "Matched"): whether a
// result counts as a match for its photograph. It is deliberately not the texture distance that
// retrieval, search and optimization minimise (eval/texture_distance.h): another filter bank
// (log-Gabor filters, 5 scales x 6 orientations, the mean and the spread of their response
// magnitudes), a finer radial power spectrum (24 log-spaced bins), and plain rules for colour and
// detail. A result matches its photo when
//  - the photo is among the `top` (3) photos of the set nearest to the result by the judge's
//    distance (so the result looks like its photo more than like most of the others),
//  - the result's mean colour is within 0.2 of the photo's (Euclidean, sRGB in [0, 1]), and
//  - the result keeps at least a quarter of the photo's fine detail (high-pass energy of the
//    luminance): a flat or blurred result never counts.
#include <array>
#include <string>
#include <vector>

#include "core/image.h"

namespace mm {

struct MatchFeatures {
  int size = 0;
  std::vector<double> energy;  // per scale x orientation: log mean |response|
  std::vector<double> spread;  // per scale x orientation: std / mean of |response|
  std::vector<double> radial;  // log of the normalized power in log-spaced radial bins
  std::array<double, 3> mean_rgb{};
  double fine_detail = 0;  // high-pass energy of the luminance
};

// `display`: sRGB-encoded, any size, 1 or 4 channels (alpha ignored), resampled to `size` (a
// power of two, 64 to 1024). Throws UserError for an empty image or a bad size.
MatchFeatures match_features(const Image& display, int size = 256);

// The judge's distance: Gabor energies and spreads and the radial spectrum, the nearer of the
// two orientations of `b` (a quarter turn swaps the orientations). Colour plays no part.
double match_distance(const MatchFeatures& a, const MatchFeatures& b);

struct MatchRules {
  int top = 3;
  double max_color_gap = 0.2;
  double min_detail = 0.25;
};

struct MatchVerdict {
  bool matched = false;
  int rank = 0;          // 1: the result's own photo is the nearest of the set
  double distance = 0;   // judge distance from result to its photo
  double color_gap = 0;  // mean colour distance
  double detail = 0;     // result's fine detail / photo's
  std::string why;       // what failed, empty when matched
};

// Judges `result` against photo `own` of `photos` (the whole set, the photo included).
MatchVerdict judge_match(const MatchFeatures& result, const std::vector<MatchFeatures>& photos,
                         size_t own, const MatchRules& rules = {});

}  // namespace mm
