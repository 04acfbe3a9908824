// Parameter optimization: a small graph whose parameters are known (a noise's scale and a
// colour) is rendered, its parameters moved away, and optimize must bring the render back near
// the target and the parameters near their values; the dimensions follow the catalog.
#include <gtest/gtest.h>

#include "catalog/catalog.h"
#include "compact/compact.h"
#include "engine/engine.h"
#include "eval/texture_distance.h"
#include "optimize/param_fit.h"

namespace mm {
namespace {

// Perlin noise coloured by a gradient between black and a colour: the look is the noise's
// scale and the colour.
Graph noise_graph(int scale, Float4 color) {
  char text[1024];
  std::snprintf(text, sizeof text, R"(graph: fit
nodes:
- {id: noise, type: perlin_noise, params: {scale: %d}}
- {id: ramp, type: gradient, in: {input1: noise}}
- {id: tint, type: uniform, params: {outputcolor: [%g, %g, %g, 1]}}
- {id: col, type: blend, in: {source: tint, destination: ramp}, params: {blendingmode: multiply}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: col}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: noise}}
)",
                scale, color[0], color[1], color[2]);
  return read_compact_graph(text, Catalog::builtin(), "fit.yaml");
}

Image capture_of(const Graph& g, int size) {
  EvalOptions eo;
  int log2 = 0;
  while ((1 << log2) < size) ++log2;
  eo.size_log2 = Int2{log2, log2};
  Engine e(Catalog::builtin());
  const EvalResult r = e.evaluate(g, eo);
  EXPECT_TRUE(r.ok()) << to_string(r.diagnostics);
  return capture_render(g, r, size);
}

float color_of(const Graph& g, int k) {
  return static_cast<float>(component(g.find("tint")->params.at("outputcolor").value, k));
}

// Heavy: two fits of 600 evaluations (about 6 s here, several times that under the sanitizers).
TEST(HeavyOptimize, RecoversAColourAndANoiseScale) {
  const Graph truth = noise_graph(8, {0.8f, 0.4f, 0.2f, 1});
  const Image target = capture_of(truth, 128);
  const Graph start = noise_graph(4, {0.3f, 0.6f, 0.7f, 1});
  OptimizeOptions o;
  o.sizes = {64, 128};
  o.time_limit = 120;
  o.max_evaluations = 600;  // reproducible on any machine
  o.only = {"tint.outputcolor", "noise.scale"};
  const OptimizeResult r = optimize_graph(start, target, EvalOptions{}, o);
  EXPECT_LT(r.after, r.before / 3) << r.before << " -> " << r.after;
  // The colour within 0.08 per channel, the scale exactly.
  EXPECT_NEAR(color_of(r.graph, 0), 0.8f, 0.08f);
  EXPECT_NEAR(color_of(r.graph, 1), 0.4f, 0.08f);
  EXPECT_NEAR(color_of(r.graph, 2), 0.2f, 0.08f);
  EXPECT_EQ(std::get<int32_t>(r.graph.find("noise")->params.at("scale").value), 8);
  EXPECT_LE(r.evaluations, 600 + 2);
  // Never worse than the start, and the same result for the same budget.
  const OptimizeResult again = optimize_graph(start, target, EvalOptions{}, o);
  EXPECT_EQ(again.after, r.after);
  EXPECT_EQ(again.graph, r.graph);
}

TEST(Optimize, DimensionsFollowTheCatalog) {
  const Graph g = noise_graph(4, {0.3f, 0.6f, 0.7f, 1});
  const std::vector<FitDimension> dims = fit_dimensions(g, Catalog::builtin());
  bool color_r = false, color_alpha = false, scale = false, seed = false, mode = false;
  for (const auto& d : dims) {
    if (d.node == "tint" && d.name == "outputcolor") {
      color_r |= d.component == 0 && d.lo == 0 && d.hi == 1;
      color_alpha |= d.component == 3;
    }
    if (d.node == "noise" && d.name == "scale") scale = d.kind == FitDimension::Kind::Integer;
    if (d.node == "noise" && d.name == "randomseed") seed = d.kind == FitDimension::Kind::Seed;
    if (d.node == "col" && d.name == "blendingmode") mode = d.kind == FitDimension::Kind::Choice;
  }
  EXPECT_TRUE(color_r);
  EXPECT_FALSE(color_alpha);  // a colour's alpha is not fitted
  EXPECT_TRUE(scale);
  EXPECT_TRUE(seed);
  EXPECT_TRUE(mode);
}

TEST(Optimize, UnknownParametersAndGraphsWithoutMapsAreUserErrors) {
  const Graph g = noise_graph(4, {0.3f, 0.6f, 0.7f, 1});
  const Image target(64, 64, 4, 0.5f);
  OptimizeOptions o;
  o.only = {"noise.nosuch"};
  EXPECT_THROW(optimize_graph(g, target, EvalOptions{}, o), UserError);
  Graph bare = g;
  std::erase_if(bare.nodes, [](const Node& n) { return n.type == "output"; });
  OptimizeOptions all;
  all.max_evaluations = 5;
  EXPECT_THROW(optimize_graph(bare, target, EvalOptions{}, all), UserError);
}

}  // namespace
}  // namespace mm
