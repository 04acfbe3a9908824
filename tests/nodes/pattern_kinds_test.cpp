// The one list of pattern kinds (src/nodes/pattern_kinds.h) agrees with the catalog: the
// stamping generators' `pattern` enum and Shape's, label for label.
#include <gtest/gtest.h>

#include "catalog/catalog.h"
#include "nodes/pattern_kinds.h"

namespace mm {
namespace {

TEST(PatternKinds, MatchTheCatalogEnums) {
  const Catalog& cat = Catalog::builtin();
  // Tile Generator's pattern: every kind an FX-map draws, in index order.
  const ParamDef* tg = cat.find("tile_generator")->find_param("pattern");
  ASSERT_NE(tg, nullptr);
  ASSERT_EQ(tg->enum_labels.size(), static_cast<size_t>(pattern_kind::kFxMapCount));
  for (int k = 0; k < pattern_kind::kFxMapCount; ++k)
    EXPECT_EQ(*tg->enum_label(k), pattern_kind::kLabels[k]) << k;
  // Shape: the same kinds without `image` and `gradation_offset`, plus `hemisphere`.
  const ParamDef* sh = cat.find("shape")->find_param("Pattern");
  ASSERT_NE(sh, nullptr);
  std::vector<std::string> expected;
  for (int k = 0; k <= pattern_kind::kHemisphere; ++k)
    if (k != pattern_kind::kImage && k != pattern_kind::kGradationOffset)
      expected.push_back(pattern_kind::kLabels[k]);
  EXPECT_EQ(sh->enum_labels, expected);
}

}  // namespace
}  // namespace mm
