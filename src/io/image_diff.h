#pragma once
// Image comparison with three thresholds, as used by golden tests and `multimat diff`:
// a per-pixel fail threshold, the fraction of pixels allowed over it, and a hard limit that no
// pixel may exceed.
#include <string>

#include "core/image.h"

namespace mm {

struct DiffThresholds {
  float fail = 1.0f / 255.0f;  // per-pixel (max over channels) absolute difference
  float fail_fraction = 0.0f;  // fraction of pixels allowed over `fail`
  float hard = 4.0f / 255.0f;  // no pixel may differ by more than this
};

struct DiffResult {
  bool sizes_match = true;
  bool passed = true;
  float max_diff = 0.f;
  double mean_diff = 0.0;
  double fraction_over = 0.0;  // fraction of pixels over `fail`
  int worst_x = 0, worst_y = 0;
  // What was compared, for the summary.
  int a_width = 0, a_height = 0, b_width = 0, b_height = 0;
  DiffThresholds thresholds;
  std::string summary() const;
};

// Compares a (candidate) to b (reference). Gray vs color compares as RGBA.
DiffResult diff_images(const Image& a, const Image& b, const DiffThresholds& t);

// Absolute difference image, scaled by `gain` (gray: max over channels), for inspection.
Image difference_image(const Image& a, const Image& b, float gain = 10.f);

}  // namespace mm
