// The acceptance run of docs/synthesis_report.md as a test (not run by CI: suite Slow*):
// 100 unconditional generations with the build's default embedded model are all valid.
#include <gtest/gtest.h>

#include "core/hash.h"
#include "engine/engine.h"
#include "models/embedded.h"
#include "synth/search.h"

namespace mm {
namespace {

TEST(SlowSynthesis, HundredUnconditionalGenerationsAreValid) {
  std::unique_ptr<Model> model = load_embedded_model();
  Engine engine;
  engine.set_cache_budget(1ull << 30);
  int valid = 0;
  for (int i = 0; i < 100; ++i) {
    SearchOptions o;
    o.mode = PromptMode::Text;
    o.seed = hash_u64(1, static_cast<uint64_t>(i));
    SearchResult r = run_search(*model, o, &engine);
    EXPECT_TRUE(r.valid) << "sample " << i << ": " << r.failure;
    EXPECT_TRUE(missing_pbr_usages(r.graph).empty() || !r.valid);
    valid += r.valid;
  }
  EXPECT_EQ(valid, 100);
}

}  // namespace
}  // namespace mm
