// The shipped example materials: they validate, execute with all five PBR outputs, the outputs
// carry structure (not flat, not noise-free constants), the graphs tile, and they look as their
// golden basecolor says.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "compact/compact.h"
#include "core/file_util.h"
#include "engine/engine.h"
#include "graph/validate.h"
#include "support/golden.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> examples() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(MM_SOURCE_DIR) / "examples"))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

double stddev(const Image& img) {
  double s = 0, s2 = 0;
  size_t n = img.size();
  for (size_t i = 0; i < n; ++i) {
    s += img.data()[i];
    s2 += double(img.data()[i]) * img.data()[i];
  }
  double m = s / n;
  return std::sqrt(std::max(0.0, s2 / n - m * m));
}

TEST(Examples, ThereIsAtLeastOne) {
  EXPECT_FALSE(examples().empty());
}

TEST(Examples, ValidateAndExecuteWithFivePbrOutputs) {
  for (const auto& path : examples()) {
    SCOPED_TRACE(path.string());
    Graph g = read_compact_graph(read_file(path), Catalog::builtin(), path.string());
    auto diags = validate(g, Catalog::builtin());
    EXPECT_FALSE(has_errors(diags)) << to_string(diags);
    EXPECT_GE(g.nodes.size(), 15u);
    EXPECT_GE(g.params.size(), 2u);
    Engine engine;
    EvalOptions opts;
    opts.size_log2 = Int2{8, 8};
    auto r = engine.evaluate(g, opts);
    ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
    std::set<std::string> usages;
    for (const Node* o : g.outputs()) {
      usages.insert(canonical_usage(std::get<std::string>(o->params.at("usage").value)));
      ImagePtr img = r.image(g, o->id);
      ASSERT_TRUE(img) << o->id;
      EXPECT_EQ(img->width(), 256);
      if (canonical_usage(std::get<std::string>(o->params.at("usage").value)) != "metallic")
        EXPECT_GT(stddev(*img), 0.01) << o->id << " is flat";
    }
    for (const char* u : {"baseColor", "normal", "roughness", "metallic", "height"})
      EXPECT_TRUE(usages.count(u)) << "missing output " << u;
  }
}

// The whole material tiles: rendering at 256 and comparing the wrap-around neighbours of the
// border with neighbours inside shows no seam.
TEST(Examples, OutputsTile) {
  for (const auto& path : examples()) {
    SCOPED_TRACE(path.string());
    Graph g = read_compact_graph(read_file(path), Catalog::builtin(), path.string());
    Engine engine;
    EvalOptions opts;
    opts.size_log2 = Int2{8, 8};
    auto r = engine.evaluate(g, opts);
    ASSERT_TRUE(r.ok());
    for (const Node* o : g.outputs()) {
      const Image& img = *r.image(g, o->id);
      const int w = img.width(), h = img.height(), c = img.channels();
      double seam = 0, inside = 0;
      for (int y = 0; y < h; ++y)
        for (int k = 0; k < c; ++k) {
          seam += std::abs(img.at(w - 1, y)[k] - img.at(0, y)[k]);
          inside += std::abs(img.at(w / 2 - 1, y)[k] - img.at(w / 2, y)[k]);
        }
      EXPECT_LE(seam, 2.0 * inside + 1e-3 * h) << o->id << ": seam across the vertical border";
    }
  }
}

TEST(Examples, BrickWallGolden) {
  fs::path path = fs::path(MM_SOURCE_DIR) / "examples" / "brick_wall.yaml";
  Graph g = read_compact_graph(read_file(path), Catalog::builtin(), path.string());
  Engine engine;
  EvalOptions opts;
  opts.size_log2 = Int2{7, 7};
  auto r = engine.evaluate(g, opts);
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  test::expect_golden("examples/brick_wall_basecolor", *r.image(g, "basecolor"));
  test::expect_golden("examples/brick_wall_height", *r.image(g, "height"));
}

}  // namespace
}  // namespace mm
