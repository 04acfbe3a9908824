#pragma once
// The built-in pattern kinds, as their index is stored in .sbs files: the FX-map Quadrant's
// `patterntype` and the stamping generators' `pattern` (Tile Generator and its variants). One
// list for the FX-map and the library nodes; a test checks it against the catalog's enum labels
// (catalog/library/tile_generator.yaml and shape.yaml).
namespace mm::pattern_kind {

enum Kind : int {
  kNone = 0,
  kImage = 1,
  kSquare = 2,
  kDisc = 3,
  kParaboloid = 4,
  kBell = 5,
  kGaussian = 6,
  kThorn = 7,
  kPyramid = 8,
  kBrick = 9,
  kGradation = 10,
  kWaves = 11,
  kHalfBell = 12,
  kRidgedBell = 13,
  kCrescent = 14,
  kCapsule = 15,
  kCone = 16,
  kGradationOffset = 17,
  kHemisphere = 18,  // Shape only (appended to its own enum)
};

// The kinds an FX-map quadrant draws: those below this index.
inline constexpr int kFxMapCount = kHemisphere;

// Catalog label of each kind, by index.
inline constexpr const char* kLabels[] = {
    "none",      "image",       "square",   "disc",    "paraboloid", "bell",
    "gaussian",  "thorn",       "pyramid",  "brick",   "gradation",  "waves",
    "half_bell", "ridged_bell", "crescent", "capsule", "cone",       "gradation_offset",
    "hemisphere"};

}  // namespace mm::pattern_kind
