// The retrieval index of inverse generation: deterministic builds (same inputs, same bytes),
// held-out materials left out, scale variants, a saved index read back as it was, stale indexes
// rebuilt, damaged files refused naming the file, and an entry found first for its own render.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "app/index_build.h"
#include "catalog/catalog.h"
#include "compact/compact.h"
#include "core/diagnostic.h"
#include "core/file_util.h"
#include "engine/engine.h"
#include "optimize/param_fit.h"
#include "support/run_cli.h"

namespace mm::test {
namespace {

namespace fs = std::filesystem;

const fs::path kMaterials = fs::path(MM_TEST_DATA_DIR) / ".." / "materials";

// A folder with three materials of materials/ and a split that holds one of them out.
struct IndexInputs {
  TempDir dir{"mm_index"};
  app::IndexBuildOptions options;
  IndexInputs() {
    fs::create_directories(dir.path() / "graphs");
    for (const char* m : {"brick_running", "wood_planks", "stone_marble"})
      fs::copy_file(kMaterials / (std::string(m) + ".yaml"),
                    dir.path() / "graphs" / (std::string(m) + ".yaml"),
                    fs::copy_options::overwrite_existing);
    options.graph_dirs = {dir.path() / "graphs"};
    options.exclude_split = dir.write("split.yaml", "held_out:\n- stone_marble\n");
    options.generators = false;
    options.size = 64;
  }
};

std::string bytes_of(const TextureIndex& index, const fs::path& file) {
  save_index(index, file);
  return read_file(file);
}

TEST(TextureIndex, BuildIsDeterministicAndLeavesHeldOutOut) {
  IndexInputs in;
  const TextureIndex a = app::build_index(in.options);
  const TextureIndex b = app::build_index(in.options);
  EXPECT_EQ(bytes_of(a, in.dir.path() / "a.bin"), bytes_of(b, in.dir.path() / "b.bin"));
  // Two materials (the third is held out), each at 1, 2, 4 and 8 repeats.
  ASSERT_EQ(a.entries.size(), 8u);
  std::set<std::string> names;
  for (const auto& e : a.entries) {
    names.insert(e.name);
    EXPECT_EQ(e.name.find("stone_marble"), std::string::npos) << e.name;
    EXPECT_EQ(e.source, "material");
    EXPECT_EQ(e.features.size, 64);
  }
  EXPECT_EQ(names.size(), 8u);
  EXPECT_EQ(std::count_if(names.begin(), names.end(),
                          [](const std::string& n) { return n.ends_with("@x8"); }),
            2);
}

TEST(TextureIndex, SavedIndexReadsBackAsItWas) {
  IndexInputs in;
  const TextureIndex a = app::build_index(in.options);
  const fs::path file = in.dir.path() / "index.bin";
  save_index(a, file);
  const TextureIndex b = load_index(file);
  EXPECT_EQ(b.size, a.size);
  EXPECT_EQ(b.inputs_hash, a.inputs_hash);
  ASSERT_EQ(b.entries.size(), a.entries.size());
  for (size_t i = 0; i < a.entries.size(); ++i) {
    EXPECT_EQ(b.entries[i].name, a.entries[i].name);
    EXPECT_EQ(b.entries[i].graph, a.entries[i].graph);
    EXPECT_EQ(b.entries[i].features.gram, a.entries[i].features.gram);
    EXPECT_EQ(b.entries[i].features.color, a.entries[i].features.color);
  }
  // Every entry's graph is CompactSBS that reads back.
  for (const auto& e : b.entries)
    EXPECT_NO_THROW(read_compact_graph(e.graph, Catalog::builtin(), e.name));
}

TEST(TextureIndex, AnEntrysOwnRenderFindsItFirst) {
  IndexInputs in;
  const TextureIndex index = app::build_index(in.options);
  const auto& e = index.entries[1];
  const Graph g = read_compact_graph(e.graph, Catalog::builtin(), e.name);
  EvalOptions eo;
  eo.size_log2 = Int2{6, 6};
  const EvalResult r = Engine(Catalog::builtin()).evaluate(g, eo);
  ASSERT_TRUE(r.ok());
  const TextureTarget t = texture_target(capture_render(g, r, 64, nullptr), 64);
  const auto near = index.nearest(t, 3, retrieval_weights());
  ASSERT_EQ(near.size(), 3u);
  EXPECT_EQ(near[0].first->name, e.name);
  EXPECT_NEAR(near[0].second.total, 0.0, 1e-9);
  EXPECT_LE(near[0].second.total, near[1].second.total);
  EXPECT_LE(near[1].second.total, near[2].second.total);
}

TEST(TextureIndex, StaleIndexIsRebuilt) {
  IndexInputs in;
  const fs::path file = in.dir.path() / "cache" / "index.bin";
  bool rebuilt = false;
  app::load_or_build_index(in.options, file, &rebuilt);
  EXPECT_TRUE(rebuilt);
  app::load_or_build_index(in.options, file, &rebuilt);
  EXPECT_FALSE(rebuilt);
  // A graph file changes: the index is built again.
  {
    std::ofstream f(in.dir.path() / "graphs" / "wood_planks.yaml", std::ios::app);
    f << "# changed\n";
  }
  app::load_or_build_index(in.options, file, &rebuilt);
  EXPECT_TRUE(rebuilt);
  // Another analysis size: built again.
  in.options.size = 32;
  const TextureIndex small = app::load_or_build_index(in.options, file, &rebuilt);
  EXPECT_TRUE(rebuilt);
  EXPECT_EQ(small.size, 32);
}

TEST(TextureIndex, DamagedFilesAreRefusedNamingTheFile) {
  TempDir dir("mm_index_bad");
  IndexInputs in;
  const fs::path good = dir.path() / "good.bin";
  save_index(app::build_index(in.options), good);
  const std::string bytes = read_file(good);
  auto refused = [&](const std::string& content, const std::string& why) {
    const fs::path f = dir.write("bad.bin", content);
    try {
      load_index(f);
      ADD_FAILURE() << "accepted: " << why;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.bin"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("index build"), std::string::npos) << e.what();
    }
  };
  refused("", "empty");
  refused("not an index at all", "foreign");
  refused(bytes.substr(0, bytes.size() / 2), "truncated");
  refused(bytes + "x", "trailing bytes");
  std::string huge = bytes;
  // The entry count (after magic, size, hash) claims more entries than the file holds.
  const uint64_t n = ~uint64_t{0} >> 1;
  std::memcpy(huge.data() + 8 + 4 + 8, &n, sizeof n);
  refused(huge, "a count past the end");
  EXPECT_THROW(load_index(dir.path() / "missing.bin"), UserError);
}

TEST(TextureIndex, GeneratorTemplatesRender) {
  // Every noise and pattern generator the index uses makes a material of five maps.
  const Catalog& cat = Catalog::builtin();
  int generators = 0;
  for (const auto& n : cat.nodes()) {
    if (n->kind != NodeKind::Library || (n->category != "noise" && n->category != "pattern"))
      continue;
    if (n->outputs.empty() || n->outputs[0].value) continue;
    if (std::any_of(n->inputs.begin(), n->inputs.end(),
                    [](const PortDef& p) { return p.required; }))
      continue;
    ++generators;
    if (generators % 6 != 1) continue;  // a spread sample: each takes a render
    const Graph g = app::generator_material(*n, {});
    EvalOptions eo;
    eo.size_log2 = Int2{5, 5};
    const EvalResult r = Engine(cat).evaluate(g, eo);
    EXPECT_TRUE(r.ok()) << n->name;
    for (const char* id : {"basecolor", "normal", "roughness", "metallic", "height"})
      EXPECT_NE(r.image(g, id), nullptr) << n->name << " " << id;
  }
  EXPECT_GT(generators, 40);
}

TEST(TextureIndex, TiledMaterialRepeatsEveryOutput) {
  const Graph g = read_compact_graph(read_file(kMaterials / "brick_running.yaml"),
                                     Catalog::builtin(), "brick_running.yaml");
  const Graph t = app::tiled_material(g, 4);
  int outputs = 0, transforms = 0;
  for (const Node& n : t.nodes) {
    if (n.type == "output") {
      ++outputs;
      const std::string& from = n.inputs.at("inputNodeOutput").node;
      EXPECT_TRUE(from.starts_with("tile_")) << from;
    }
    if (n.type == "transformation" && n.id.starts_with("tile_")) ++transforms;
  }
  EXPECT_EQ(transforms, outputs);
  EXPECT_GT(outputs, 2);
  // Four repeats of a tiling material: the 4x render equals the 1x render at a quarter size,
  // repeated (checked at one pixel of each quadrant).
  EvalOptions eo;
  eo.size_log2 = Int2{6, 6};
  const EvalResult r = Engine(Catalog::builtin()).evaluate(t, eo);
  ASSERT_TRUE(r.ok());
  const ImagePtr base = r.image(t, "basecolor");
  ASSERT_NE(base, nullptr);
  for (int q = 1; q < 4; ++q)
    for (int c = 0; c < base->channels(); ++c) {
      EXPECT_NEAR(base->at(3 + 16 * q, 5)[c], base->at(3, 5)[c], 1e-3);
      EXPECT_NEAR(base->at(3, 5 + 16 * q)[c], base->at(3, 5)[c], 1e-3);
    }
}

}  // namespace
}  // namespace mm::test
