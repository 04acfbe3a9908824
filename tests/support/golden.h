#pragma once
// Golden-image checks for tests. References live in tests/golden_data/<name>.exr (float,
// lossless). MM_UPDATE_GOLDENS=1 (scripts/update_goldens.sh) rewrites them instead of comparing.
// On failure the candidate and a difference image are written under
// ${MM_BINARY_DIR}/golden_failures/<name>_{actual,diff}.png. A missing reference fails (it is
// never created silently); in update mode the test is reported as skipped, not passed.
// MM_GOLDEN_DIR and MM_GOLDEN_FAILURE_DIR override both folders (used to test this helper).
#include <gtest/gtest.h>

#include <string>

#include "core/image.h"
#include "io/image_diff.h"

namespace mm::test {

// Adds a gtest failure (with the diff summary) when `img` does not match golden `name`.
void expect_golden(const std::string& name, const Image& img, const DiffThresholds& t = {});

}  // namespace mm::test
