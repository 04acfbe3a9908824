// `multimat generate` and `multimat trace` end to end, with a small embedded model trained
// here on the example material (so the test does not depend on the build's default model).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_cli.h"

namespace mm {
namespace {

namespace fs = std::filesystem;
using test::run_multimat;
using test::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(HeavyGenerateCli, WritesEverySampleFileAndTraces) {
  TempDir dir("mm_generate");
  const fs::path model = dir / "model.json";
  auto train = run_multimat(
      {"train", std::string(MM_SOURCE_DIR) + "/examples/brick_wall.yaml", "-o", model.string()});
  ASSERT_EQ(train.exit_code, 0) << train.err;
  const fs::path out = dir / "out";
  auto gen = run_multimat({"generate", "--model", model.string(), "--num", "2", "--seed", "3",
                           "--mode", "text", "--size", "64", "-o", out.string()});
  ASSERT_EQ(gen.exit_code, 0) << gen.out << gen.err;
  EXPECT_TRUE(gen.err.empty()) << gen.err;  // no progress output in a pipe
  for (const char* s : {"sample_000", "sample_001"})
    for (const char* f : {"graph.yaml", "graph.sbs", "basecolor.png", "normal.png", "roughness.png",
                          "metallic.png", "height.png", "render.png", "graph.png", "search.jsonl"})
      EXPECT_TRUE(fs::is_regular_file(out / s / f) && fs::file_size(out / s / f) > 0)
          << s << "/" << f;
  EXPECT_NE(slurp(out / "summary.json").find("\"ner\""), std::string::npos);
  // The generated graph renders with the ordinary command.
  auto render = run_multimat({"render", (out / "sample_000" / "graph.yaml").string(), "--size",
                              "32", "-o", (dir / "r").string()});
  EXPECT_EQ(render.exit_code, 0) << render.err;

  auto trace = run_multimat(
      {"trace", (out / "sample_000" / "search.jsonl").string(), "-o", (dir / "tree.svg").string()});
  ASSERT_EQ(trace.exit_code, 0) << trace.err;
  EXPECT_NE(slurp(dir / "tree.svg").find("<svg"), std::string::npos);

  // Bad input: a clear error and a non-zero exit.
  auto bad = run_multimat(
      {"trace", (out / "sample_000" / "graph.yaml").string(), "-o", (dir / "t2.svg").string()});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("graph.yaml"), std::string::npos) << bad.err;
  auto usage = run_multimat({"generate", "--server", "http://127.0.0.1:1", "-o", out.string()});
  EXPECT_EQ(usage.exit_code, 2);
  EXPECT_NE(usage.err.find("--model-name"), std::string::npos) << usage.err;
}

TEST(HeavyGenerateCli, TargetRetrievesSearchesOptimizesAndCompares) {
  TempDir dir("mm_generate_target");
  const fs::path model = dir / "model.json";
  auto train = run_multimat(
      {"train", std::string(MM_SOURCE_DIR) + "/examples/brick_wall.yaml", "-o", model.string()});
  ASSERT_EQ(train.exit_code, 0) << train.err;
  // A small index of two materials, and a target rendered from one of them.
  const std::string materials = std::string(MM_SOURCE_DIR) + "/materials/";
  const fs::path index = dir / "index.bin";
  auto build = run_multimat({"index", "build", materials + "wood_planks.yaml",
                             materials + "brick_running.yaml", "--index", index.string(), "--size",
                             "64", "-q"});
  ASSERT_EQ(build.exit_code, 0) << build.err;
  auto render = run_multimat({"render", materials + "wood_planks.yaml", "--render", "capture",
                              "--size", "256", "-o", (dir / "t").string(), "-q"});
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const fs::path out = dir / "out";
  auto gen =
      run_multimat({"generate", "--model", model.string(), "--target",
                    (dir / "t" / "render.png").string(), "--index", index.string(), "--time-limit",
                    "8", "--mode", "text", "--size", "64", "-o", out.string()});
  ASSERT_EQ(gen.exit_code, 0) << gen.out << gen.err;
  for (const char* f :
       {"graph.yaml", "graph.sbs", "basecolor.png", "render.png", "compare.png", "search.jsonl"})
    EXPECT_TRUE(fs::is_regular_file(out / "sample_000" / f)) << f;
  const std::string summary = slurp(out / "summary.json");
  for (const char* key : {"\"retrieved\"", "\"searched\"", "\"optimized\"", "\"retrieval_seconds\"",
                          "\"optimize_seconds\"", "wood_planks"})
    EXPECT_NE(summary.find(key), std::string::npos) << key << " in " << summary;
  // A named index that is not there is a user error naming it.
  auto missing = run_multimat({"generate", "--model", model.string(), "--target",
                               (dir / "t" / "render.png").string(), "--index",
                               (dir / "none.bin").string(), "-o", out.string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("none.bin"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace mm
