#pragma once
// The calibration of the texture distance on a set of real photographs (scripts/photos.sh):
// for each photo, the distance between two disjoint crops of it against the distances to the
// other photos, a flat patch of its mean colour, and shifted and quarter-turned copies of its
// tiling; and the match judge of inverse generation on the same crops. The table of docs/inverse.md
// (`multimat compare --calibrate DIR`).
#include <filesystem>
#include <string>
#include <vector>

#include "eval/texture_distance.h"
#include "eval/texture_match.h"

namespace mm {

struct CalibrationRow {
  std::string name, family;
  double same = 0;           // crop a to crop b of the photo
  double nearest_other = 0;  // crop a to the nearest crop b of another photo
  std::string nearest_name;
  int rank = 0;            // of its own crop b among all crops b (1: nearest)
  double flat = 0;         // the tiled photo to a flat patch of its mean colour
  double shifted = 0;      // the tiled photo to itself shifted (periodic)
  double turned = 0;       // the tiled photo to itself turned by a quarter turn
  double other_tiled = 0;  // the tiled photo to the nearest other tiled photo
  // The match judge (eval/texture_match.h), which is not this distance: crop b judged as a
  // result for the photo of crop a, against the other photos' crops a; and a flat patch.
  int judge_rank = 0;
  bool judge_matched = false, flat_matched = false;
};

struct CalibrationReport {
  int size = 0;  // analysis size
  std::vector<CalibrationRow> rows;
  // Medians, over pairs of different photos, of each component (what the weights balance).
  TextureDistance median_different;
};

// Reads DIR/index.tsv and the images scripts/photos.sh writes. Throws UserError naming a
// missing or unreadable file.
CalibrationReport calibrate_texture_distance(const std::filesystem::path& dir, int size);

// The report as Markdown (deterministic).
std::string calibration_markdown(const CalibrationReport& r);

}  // namespace mm
