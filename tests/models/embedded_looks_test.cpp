// Looks of the embedded model (docs/embedded_model.md, "Looks"): the code of what a preview
// lacks of a target on analytic images, the counts training adds, and the reweighting of the
// type distribution by a target.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "compact/compact.h"
#include "core/file_util.h"
#include "models/embedded.h"
#include "models/embedded_features.h"

namespace mm {
namespace {

namespace fs = std::filesystem;
using embedded::empty_preview_features;
using embedded::kLookSize;
using embedded::kLookTable;
using embedded::look_code;

// Deterministic images: flat, white noise (fine detail), horizontal stripes (oriented, coarse).
Image flat(float v, float r = -1) {
  Image img(64, 64, 4, 1.f);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      float* p = img.at(x, y);
      p[0] = r >= 0 ? r : v;
      p[1] = p[2] = v;
    }
  return img;
}

Image noise() {
  Image img(64, 64, 4, 1.f);
  uint32_t s = 12345;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      s = s * 1664525u + 1013904223u;
      const float v = 0.2f + 0.6f * static_cast<float>(s >> 8) / 16777216.f;
      for (int k = 0; k < 3; ++k) img.at(x, y)[k] = v;
    }
  return img;
}

Image stripes() {
  Image img(64, 64, 4, 1.f);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int k = 0; k < 3; ++k)
        img.at(x, y)[k] = 0.5f + 0.3f * static_cast<float>(std::sin(y * 2 * M_PI / 8));
  return img;
}

TextureFeatures tf(const Image& i) {
  return texture_features(i, kLookSize);
}

TEST(EmbeddedLooks, CodesOfAnalyticImages) {
  EXPECT_EQ(look_code(tf(flat(0.5f)), tf(flat(0.5f))), "f= c= k= d=");
  EXPECT_EQ(look_code(tf(flat(0.5f)), empty_preview_features()), "f= c= k= d=");
  // Noise has fine detail a flat preview lacks; a flat target has none of the noise's.
  EXPECT_EQ(look_code(tf(noise()), tf(flat(0.5f))).substr(0, 2), "fL");
  EXPECT_EQ(look_code(tf(flat(0.5f)), tf(noise())).substr(0, 2), "fX");
  // A saturated red target against grey: colour lacking; not the other way round.
  EXPECT_NE(look_code(tf(flat(0.3f, 0.9f)), tf(flat(0.5f))).find("kL"), std::string::npos);
  EXPECT_NE(look_code(tf(flat(0.5f)), tf(flat(0.3f, 0.9f))).find("k="), std::string::npos);
  // Stripes are oriented; noise is not.
  EXPECT_NE(look_code(tf(stripes()), tf(noise())).find("dL"), std::string::npos);
  EXPECT_NE(look_code(tf(noise()), tf(stripes())).find("d="), std::string::npos);
}

TEST(EmbeddedLooks, TrainingCountsEveryStepOfAGraph) {
  const Graph g =
      read_compact_graph(read_file(fs::path(MM_SOURCE_DIR) / "examples" / "brick_wall.yaml"));
  EmbeddedStats s;
  train_looks(s, g);
  ASSERT_TRUE(s.tables.count(kLookTable));
  int64_t total = 0, ends = 0;
  for (const auto& [code, row] : s.tables.at(kLookTable))
    for (const auto& [t, c] : row) {
      total += c;
      if (t == kEndOfGraph) ends += c;
    }
  EXPECT_EQ(total, static_cast<int64_t>(g.nodes.size()) + 1);  // every node and END
  EXPECT_EQ(ends, 1);
  // A graph that gives no base colour teaches no looks.
  EmbeddedStats none;
  train_looks(none, read_compact_graph(R"(graph: h
nodes:
- {id: n, type: perlin_noise}
- {id: o, type: output, usage: height, identifier: height, in: {inputNodeOutput: n}}
)"));
  EXPECT_FALSE(none.tables.count(kLookTable));
}

double prob(const std::vector<std::pair<std::string, double>>& d, const std::string& t) {
  for (const auto& [k, p] : d)
    if (k == t) return p;
  return 0;
}

TEST(EmbeddedLooks, ATargetReweightsTheNextType) {
  // Two graphs that start differently, and looks that say: a target with fine detail over an
  // empty graph is followed by a noise, a flat one by a uniform colour.
  EmbeddedStats s;
  train_on_graph(s, read_compact_graph(R"(graph: a
nodes:
- {id: n, type: perlin_noise}
- {id: o, type: output, usage: height, identifier: height, in: {inputNodeOutput: n}}
)"),
                 "a");
  train_on_graph(s, read_compact_graph(R"(graph: b
nodes:
- {id: u, type: uniform}
- {id: o, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: u}}
)"),
                 "b");
  const Image detailed = noise();
  const std::string detailed_code = look_code(tf(detailed), empty_preview_features());
  const std::string flat_code = look_code(tf(flat(0.5f)), empty_preview_features());
  ASSERT_NE(detailed_code, flat_code);
  s.tables[kLookTable][detailed_code]["perlin_noise"] = 40;
  s.tables[kLookTable][flat_code]["uniform"] = 40;
  EmbeddedModel m(s, "looks");
  Graph empty;
  empty.name = "x";
  GenerationContext ctx;
  ctx.graph = &empty;
  const auto plain = m.type_distribution(ctx);
  ctx.target = &detailed;
  const auto with_noise = m.type_distribution(ctx);
  const Image flat_target = flat(0.5f);
  ctx.target = &flat_target;
  const auto with_flat = m.type_distribution(ctx);
  EXPECT_GT(prob(with_noise, "perlin_noise"), 1.5 * prob(plain, "perlin_noise"));
  EXPECT_LT(prob(with_noise, "uniform"), prob(plain, "uniform"));
  EXPECT_GT(prob(with_flat, "uniform"), 1.5 * prob(plain, "uniform"));
  // After a node without a preview (a prompt that shows none) the target gives no look.
  Graph one = read_compact_graph("graph: one\nnodes:\n- {id: n, type: perlin_noise}\n");
  GenerationContext c1;
  c1.graph = &one;
  c1.nodes.resize(1);
  c1.nodes[0].id = "n";
  c1.nodes[0].type = "perlin_noise";
  c1.nodes[0].color = {false};
  const auto before = m.type_distribution(c1);
  c1.target = &detailed;
  const auto after = m.type_distribution(c1);
  ASSERT_EQ(before.size(), after.size());
  for (size_t i = 0; i < before.size(); ++i) EXPECT_DOUBLE_EQ(before[i].second, after[i].second);
}

}  // namespace
}  // namespace mm
