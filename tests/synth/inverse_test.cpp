// Inverse generation's three steps (synth/inverse.h): retrieval finds the indexed graph a target
// was rendered from, optimization never returns a worse graph, the search is seeded by the
// retrieved graphs, options are checked.
#include "synth/inverse.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "app/index_build.h"
#include "compact/compact.h"
#include "core/diagnostic.h"
#include "core/file_util.h"
#include "optimize/param_fit.h"
#include "synth/replay_model.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

const fs::path kMaterials = fs::path(MM_TEST_DATA_DIR) / ".." / "materials";

const TextureIndex& small_index() {
  static const TextureIndex index = [] {
    app::IndexBuildOptions o;
    for (const char* m : {"brick_running", "wood_planks", "fabric_denim", "metal_brushed"})
      o.graph_dirs.push_back(kMaterials / (std::string(m) + ".yaml"));
    o.generators = false;
    o.size = 64;
    return app::build_index(o);
  }();
  return index;
}

Graph material(const std::string& name) {
  const fs::path f = kMaterials / (name + ".yaml");
  return read_compact_graph(read_file(f), Catalog::builtin(), f.string());
}

Image capture_of(const Graph& g, int size) {
  EvalOptions eo;
  int log2 = 0;
  while ((1 << log2) < size) ++log2;
  eo.size_log2 = Int2{log2, log2};
  const EvalResult r = Engine().evaluate(g, eo);
  return capture_render(g, r, size);
}

InverseOptions quick() {
  InverseOptions o;
  o.time_limit = 30;
  o.search = false;
  o.optimize = false;
  o.score_size = 64;
  o.exec_size_log2 = 6;
  o.retrieved = 4;
  return o;
}

TEST(Inverse, RetrievalFindsTheGraphATargetWasRenderedFrom) {
  test::ReplayModel model(material("wood_planks"));
  for (const char* name : {"wood_planks", "brick_running", "fabric_denim"}) {
    const Image target = capture_of(material(name), 64);
    const InverseResult r = run_inverse(model, small_index(), target, quick());
    EXPECT_EQ(r.retrieved.origin, std::string("retrieved: ") + name + ".yaml") << name;
    EXPECT_LT(r.best.distance, 1e-6) << name;
    EXPECT_EQ(r.candidates.size(), 4u);  // one per indexed graph, each scored
    for (size_t k = 1; k < r.candidates.size(); ++k)
      EXPECT_LE(r.candidates[k - 1].distance, r.candidates[k].distance);
  }
}

TEST(Inverse, OptimizationNeverReturnsAWorseGraph) {
  // A target no indexed graph makes: a retrieved graph with perturbed parameters.
  const Graph perturbed = perturbed_graph(material("brick_running"), 3, 0.3);
  const Image target = capture_of(perturbed, 64);
  test::ReplayModel model(material("wood_planks"));
  InverseOptions o = quick();
  o.optimize = true;
  o.optimized = 1;
  o.optimize_options.sizes = {64};
  o.optimize_options.max_evaluations = 60;
  const InverseResult r = run_inverse(model, small_index(), target, o);
  ASSERT_EQ(r.optimized.size(), 1u);
  EXPECT_LE(r.best.distance, r.retrieved.distance);
  EXPECT_LE(r.optimized[0].after, r.optimized[0].before);
  EXPECT_GT(r.optimize_seconds, 0);
}

TEST(Inverse, TheSearchStartsFromTheRetrievedGraphs) {
  // The replay model completes the wood material: seeded by wood without its outputs, the
  // search's graph is wood itself.
  const Graph wood = material("wood_planks");
  const Image target = capture_of(wood, 64);
  test::ReplayModel model(wood);
  SearchLog log;
  InverseOptions o = quick();
  o.search = true;
  o.seeds = 1;
  o.search_options.candidates = 1;
  o.search_options.calls_per_step = 1;
  o.search_options.log = &log;
  o.search_options.score_size = 64;
  o.search_options.beam_width = 1;  // ends at the first complete graph
  const InverseResult r = run_inverse(model, small_index(), target, o);
  ASSERT_TRUE(r.search.valid) << r.search.failure;
  EXPECT_LT(r.searched.distance, 1e-6);
  int seeds = 0;
  for (const auto& e : log.entries()) seeds += e.event == "seed";
  EXPECT_EQ(seeds, 1);
}

TEST(Inverse, SeedsAreTheGraphsWithoutTheirOutputs) {
  const Graph g = material("brick_running");
  const Graph s = seed_of(g);
  int outputs = 0;
  for (const Node& n : g.nodes) outputs += n.type == "output";
  EXPECT_EQ(s.nodes.size() + outputs, g.nodes.size());
  for (const Node& n : s.nodes) EXPECT_NE(n.type, "output");
}

TEST(Inverse, BadOptionsAreUserErrors) {
  test::ReplayModel model(material("wood_planks"));
  const Image target = capture_of(material("wood_planks"), 64);
  InverseOptions o = quick();
  o.time_limit = 0;
  EXPECT_THROW(run_inverse(model, small_index(), target, o), UserError);
  EXPECT_THROW(run_inverse(model, small_index(), Image(), quick()), UserError);
  EXPECT_THROW(run_inverse(model, TextureIndex{}, target, quick()), UserError);
  // Without retrieval an empty index is fine (nothing to find: no candidate).
  InverseOptions none = quick();
  none.retrieved = 0;
  const InverseResult r = run_inverse(model, TextureIndex{}, target, none);
  EXPECT_LT(r.best.distance, 0);
  EXPECT_TRUE(r.candidates.empty());
}

}  // namespace
}  // namespace mm
