#pragma once
// Golden-image checks for tests. References live in tests/golden_data/<name>.exr (float,
// lossless). MM_UPDATE_GOLDENS=1 (scripts/update_goldens.sh) rewrites them instead of comparing.
// On failure the candidate and a difference image are written under build/golden_failures/.
#include <gtest/gtest.h>

#include <string>

#include "core/image.h"
#include "io/image_diff.h"

namespace mm::test {

// Adds a gtest failure (with the diff summary) when `img` does not match golden `name`.
void expect_golden(const std::string& name, const Image& img, const DiffThresholds& t = {});

}  // namespace mm::test
