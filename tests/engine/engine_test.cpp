// Engine semantics on a small test catalog: memoization, incremental re-execution, sizes,
// seeds, determinism across thread counts, failure isolation and limits.
#include "engine/engine.h"

#include <gtest/gtest.h>

#include <atomic>

#include "core/hash.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"

namespace mm {
namespace {

std::atomic<int> g_runs{0};

// t_const: gray constant `value` (+ seed-dependent noise when `noisy`).
void t_const(NodeContext& c) {
  ++g_runs;
  Image& out = c.new_output(0);
  float v = c.f("value");
  bool noisy = c.b("noisy");
  parallel_rows(c.pool, c.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* r = out.row(y);
      for (int x = 0; x < c.width; ++x)
        r[x] = noisy ? hash_float(c.seed, uint64_t(y) * c.width + x) : v;
    }
  });
}

// t_add: a + b + offset, gray; fails when offset is negative (to test failure isolation).
void t_add(NodeContext& c) {
  ++g_runs;
  float off = c.f("offset");
  if (off < 0) c.fail("params.offset", "negative offset");
  Image& out = c.new_output(0);
  const Image* a = c.input("a");
  const Image* b = c.input("b");
  for (size_t i = 0; i < out.size(); ++i)
    out.data()[i] = (a ? a->data()[i] : 0.f) + (b ? b->data()[i] : 0.f) + off;
}

// t_value: a value node, its output a 1x1 image of (value, value, value, 1).
void t_value(NodeContext& c) {
  ++g_runs;
  auto img = std::make_shared<Image>(1, 1, 4);
  for (int k = 0; k < 4; ++k) img->data()[k] = k == 3 ? 1.f : c.f("value");
  c.outputs[0] = img;
}

MM_REGISTER_NODE("t_const", t_const);
MM_REGISTER_NODE("t_value", t_value);
MM_REGISTER_NODE("t_add", t_add);

const Catalog& test_catalog() {
  static const Catalog cat = [] {
    std::string common = R"(
common_params:
  - {name: outputsize, type: int2, default: [0, 0], inherit: relative_to_input, doc: size}
  - {name: format, type: enum, enum: [uint8, uint16, float16, float32], default: float32, inherit: relative_to_parent, doc: format}
  - {name: randomseed, type: int, default: 0, inherit: relative_to_parent, doc: seed}
)";
    std::string nodes = R"(
- name: t_const
  kind: atomic
  filter: t_const
  label: Const
  doc: constant
  outputs: [{name: output, type: gray}]
  params:
    - {name: value, type: float, default: 0.5, doc: v}
    - {name: noisy, type: bool, default: false, doc: n}
- name: t_value
  kind: atomic
  filter: t_value
  label: Value
  doc: value
  outputs: [{name: output, type: color, value: true}]
  params:
    - {name: value, type: float, default: 0.5, doc: v}
- name: t_add
  kind: atomic
  filter: t_add
  label: Add
  doc: add
  inputs: [{name: a, type: gray, primary: true}, {name: b, type: gray}]
  outputs: [{name: output, type: gray}]
  params:
    - {name: offset, type: float, default: 0, doc: o}
)";
    return Catalog::from_yaml({{"common.yaml", common}, {"nodes.yaml", nodes}});
  }();
  return cat;
}

Node make(std::string id, std::string type) {
  Node n;
  n.id = std::move(id);
  n.type = std::move(type);
  return n;
}

Node konst(std::string id, float v) {
  Node n = make(std::move(id), "t_const");
  n.params["value"].value = v;
  return n;
}

Node add(std::string id, std::string a, std::string b, float off = 0) {
  Node n = make(std::move(id), "t_add");
  n.inputs["a"] = {a, ""};
  if (!b.empty()) n.inputs["b"] = {b, ""};
  if (off != 0) n.params["offset"].value = off;
  return n;
}

// A chain of `len` adds over one constant: c -> a1 -> a2 -> ... -> a_len.
Graph chain(int len) {
  Graph g;
  g.name = "chain";
  g.nodes.push_back(konst("c", 0.f));
  std::string prev = "c";
  for (int i = 1; i <= len; ++i) {
    std::string id = "a" + std::to_string(i);
    g.nodes.push_back(add(id, prev, "", 0.01f));
    prev = id;
  }
  return g;
}

EvalOptions small() {
  EvalOptions o;
  o.size_log2 = Int2{4, 4};
  return o;
}

TEST(Engine, EvaluatesChain) {
  Engine e(test_catalog());
  Graph g = chain(10);
  auto r = e.evaluate(g, small());
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  EXPECT_EQ(r.executed, 11);
  auto img = r.image(g, "a10");
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width(), 16);
  EXPECT_NEAR(img->data()[0], 0.1f, 1e-5);
}

TEST(Engine, SecondEvaluationReusesEverything) {
  Engine e(test_catalog());
  Graph g = chain(10);
  e.evaluate(g, small());
  g_runs = 0;
  auto r = e.evaluate(g, small());
  EXPECT_EQ(r.executed, 0);
  EXPECT_EQ(r.reused, 11);
  EXPECT_EQ(g_runs.load(), 0);
}

TEST(Engine, ChangingLastNodeReexecutesOnlyIt) {
  Engine e(test_catalog());
  Graph g = chain(50);
  e.evaluate(g, small());
  g.nodes.back().params["offset"].value = 0.5f;
  auto r = e.evaluate(g, small());
  EXPECT_EQ(r.executed, 1);
  EXPECT_EQ(r.reused, 50);
}

TEST(Engine, ChangingMiddleNodeReexecutesDownstreamOnly) {
  Engine e(test_catalog());
  Graph g = chain(20);
  e.evaluate(g, small());
  g.find("a10")->params["offset"].value = 0.2f;
  auto r = e.evaluate(g, small());
  EXPECT_EQ(r.executed, 11);  // a10..a20
}

TEST(Engine, AddingANodeExecutesOnlyTheNewNode) {
  Engine e(test_catalog());
  Graph g = chain(5);
  e.evaluate(g, small());
  g.nodes.push_back(add("extra", "a5", "a2"));
  auto r = e.evaluate(g, small());
  EXPECT_EQ(r.executed, 1);
}

TEST(Engine, SizeAndSeedArePartOfTheKey) {
  Engine e(test_catalog());
  Graph g = chain(2);
  e.evaluate(g, small());
  EvalOptions o = small();
  o.size_log2 = Int2{5, 5};
  EXPECT_EQ(e.evaluate(g, o).executed, 3);
  o.seed = 7;
  EXPECT_EQ(e.evaluate(g, o).executed, 3);
}

TEST(Engine, RelativeAndAbsoluteSizes) {
  Engine e(test_catalog());
  Graph g;
  g.name = "sizes";
  Node c = konst("c", 1.f);
  c.params["outputsize"].value = Int2{1, -1};  // relative to parent 2^4: 32 x 8
  g.nodes.push_back(c);
  Node a = add("a", "c", "");
  g.nodes.push_back(a);  // relative to input: same as c
  Node b = add("b", "c", "");
  b.params["outputsize"].value = Int2{3, 2};
  b.params["outputsize"].inherit = Inherit::Absolute;  // 8 x 4
  g.nodes.push_back(b);
  auto r = e.evaluate(g, small());
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  EXPECT_EQ(r.nodes[0].width, 32);
  EXPECT_EQ(r.nodes[0].height, 8);
  EXPECT_EQ(r.nodes[1].width, 32);
  EXPECT_EQ(r.nodes[1].height, 8);
  EXPECT_EQ(r.nodes[2].width, 8);
  EXPECT_EQ(r.nodes[2].height, 4);
  EXPECT_NEAR(r.nodes[2].outputs[0]->data()[0], 1.f, 1e-6);  // resampled constant
}

TEST(Engine, RefusesSizesOverTheLimit) {
  Engine e(test_catalog());
  Graph g = chain(1);
  g.nodes[0].params["outputsize"].value = Int2{14, 14};
  g.nodes[0].params["outputsize"].inherit = Inherit::Absolute;
  auto r = e.evaluate(g, small());
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].node, "c");
  EXPECT_NE(r.diagnostics[0].message.find("8192"), std::string::npos);
}

TEST(Engine, RefusesGraphsOverTheMemoryBudget) {
  Engine e(test_catalog());
  Graph g = chain(3);
  EvalOptions o;
  o.size_log2 = Int2{12, 12};  // 4 nodes x 4096² x 4 bytes = 256 MiB
  o.memory_budget = 64ull << 20;
  g_runs = 0;
  auto r = e.evaluate(g, o);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(g_runs.load(), 0);  // refused before running anything
  EXPECT_NE(to_string(r.diagnostics).find("memory budget"), std::string::npos);
}

TEST(Engine, WithoutIntermediatesTheBudgetBoundsThePeak) {
  // chain(7) at 4096² gray: 8 images of 64 MiB = 512 MiB in all, but a node needs only its
  // input and its own output alive: 128 MiB.
  Graph g = chain(7);
  EvalOptions o;
  o.size_log2 = Int2{12, 12};
  o.memory_budget = 200ull << 20;
  o.keep_intermediates = false;
  Engine e(test_catalog());
  auto r = e.evaluate(g, o);
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  ASSERT_TRUE(r.image(g, "a7"));
  EXPECT_NEAR(r.image(g, "a7")->data()[0], 0.07f, 1e-5);
  // Intermediates were released (every node ran) and not cached: only the last image stays.
  for (const char* id : {"c", "a1", "a6"}) {
    EXPECT_TRUE(r.nodes[g.index_of(id)].ok) << id;
    EXPECT_TRUE(r.nodes[g.index_of(id)].outputs.empty()) << id;
  }
  EXPECT_EQ(e.cache_bytes(), 64ull << 20);
  // The same graph keeping its intermediates needs the sum, over the budget.
  o.keep_intermediates = true;
  auto k = Engine(test_catalog()).evaluate(g, o);
  EXPECT_FALSE(k.ok());
  EXPECT_NE(to_string(k.diagnostics).find("512 MiB of images, over the memory budget of 200"),
            std::string::npos)
      << to_string(k.diagnostics);
}

TEST(Engine, WithoutIntermediatesAPeakOverTheBudgetIsRefused) {
  // s1 = c + k1, s2 = s1 + k2, run in node order: when s1 runs, c, k1, k2 and s1 are alive,
  // 4 x 64 MiB (at 4096² gray); c and k1 are released after it.
  Graph g;
  g.name = "fan";
  g.nodes = {konst("c", 0.f), konst("k1", 0.25f), konst("k2", 0.5f), add("s1", "c", "k1"),
             add("s2", "s1", "k2")};
  EvalOptions o;
  o.size_log2 = Int2{12, 12};
  o.keep_intermediates = false;
  o.memory_budget = 200ull << 20;
  g_runs = 0;
  auto r = Engine(test_catalog()).evaluate(g, o);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(g_runs.load(), 0);
  EXPECT_NE(to_string(r.diagnostics).find("256 MiB of images at once, over the memory budget"),
            std::string::npos)
      << to_string(r.diagnostics);
  o.memory_budget = 256ull << 20;
  auto ok = Engine(test_catalog()).evaluate(g, o);
  ASSERT_TRUE(ok.ok()) << to_string(ok.diagnostics);
  EXPECT_NEAR(ok.image(g, "s2")->data()[0], 0.75f, 1e-5);
}

TEST(Engine, ValueNodesAreNotCountedAsImages) {
  // 100 value nodes at 4096²: 16 bytes each, not 100 colour images of 256 MiB.
  Graph g = chain(1);
  for (int k = 0; k < 100; ++k) {
    Node v = make("v" + std::to_string(k), "t_value");
    g.nodes.push_back(v);
  }
  EvalOptions o;
  o.size_log2 = Int2{12, 12};
  o.memory_budget = 130ull << 20;  // c and a1: 128 MiB
  auto r = Engine(test_catalog()).evaluate(g, o);
  ASSERT_TRUE(r.ok()) << to_string(r.diagnostics);
  EXPECT_EQ(r.image(g, "v7")->width(), 1);
}

TEST(Engine, IntermediatesAreKeptByDefault) {
  // The incremental path: every output stays in the result and in the cache.
  Engine e(test_catalog());
  Graph g = chain(3);
  auto r = e.evaluate(g, small());
  ASSERT_TRUE(r.ok());
  for (const auto& n : r.nodes) EXPECT_EQ(n.outputs.size(), 1u);
  EXPECT_EQ(e.cache_bytes(), 4u * 16 * 16 * sizeof(float));
  g.find("a3")->params["offset"].value = 0.5f;
  g_runs = 0;
  r = e.evaluate(g, small());
  EXPECT_EQ(g_runs.load(), 1);
  EXPECT_EQ(r.reused, 3);
}

TEST(Engine, FailedNodeIsIsolated) {
  Engine e(test_catalog());
  Graph g = chain(3);
  g.find("a2")->params["offset"].value = -1.f;
  g.nodes.push_back(add("side", "c", ""));
  auto r = e.evaluate(g, small());
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.nodes[g.index_of("a1")].ok);
  EXPECT_FALSE(r.nodes[g.index_of("a2")].ok);
  EXPECT_FALSE(r.nodes[g.index_of("a3")].ok);
  EXPECT_TRUE(r.nodes[g.index_of("side")].ok);
  bool named = false;
  for (const auto& d : r.diagnostics)
    if (d.node == "a2" && d.field == "params.offset" && d.message == "negative offset")
      named = true;
  EXPECT_TRUE(named) << to_string(r.diagnostics);
}

TEST(Engine, InvalidGraphDoesNotCrash) {
  Engine e(test_catalog());
  Graph g = chain(2);
  g.nodes.push_back(make("u", "no_such_type"));
  g.nodes.push_back(add("d", "missing", ""));
  auto r = e.evaluate(g, small());
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.nodes[g.index_of("a2")].ok);
  EXPECT_FALSE(r.nodes[g.index_of("u")].ok);
  EXPECT_FALSE(r.nodes[g.index_of("d")].ok);
}

TEST(Engine, CycleIsADiagnostic) {
  Engine e(test_catalog());
  Graph g;
  g.name = "cyc";
  g.nodes.push_back(add("x", "y", ""));
  g.nodes.push_back(add("y", "x", ""));
  auto r = e.evaluate(g, small());
  EXPECT_FALSE(r.ok());
  EXPECT_NE(to_string(r.diagnostics).find("cycle"), std::string::npos);
}

TEST(Engine, DeterministicAcrossThreadCounts) {
  Graph g;
  g.name = "noise";
  Node n = konst("c", 0.f);
  n.params["noisy"].value = true;
  g.nodes.push_back(n);
  g.nodes.push_back(add("a", "c", "c"));
  ThreadPool one(1), four(4);
  EvalOptions o;
  o.size_log2 = Int2{7, 7};
  o.seed = 3;
  o.pool = &one;
  Engine e1(test_catalog()), e4(test_catalog());
  auto r1 = e1.evaluate(g, o);
  o.pool = &four;
  auto r4 = e4.evaluate(g, o);
  ASSERT_TRUE(r1.ok() && r4.ok());
  EXPECT_EQ(*r1.image(g, "a"), *r4.image(g, "a"));
  o.seed = 4;
  auto r5 = e4.evaluate(g, o);
  EXPECT_FALSE(*r5.image(g, "a") == *r4.image(g, "a"));
}

TEST(Engine, RelativeSeedAddsToGraphSeed) {
  Graph g;
  g.name = "seeds";
  Node a = konst("a", 0.f);
  a.params["noisy"].value = true;
  a.params["randomseed"].value = int32_t{2};
  Node b = konst("b", 0.f);
  b.params["noisy"].value = true;
  b.params["randomseed"].value = int32_t{5};
  b.params["randomseed"].inherit = Inherit::Absolute;
  g.nodes = {a, b};
  Engine e(test_catalog());
  EvalOptions o = small();
  o.seed = 3;
  auto r = e.evaluate(g, o);
  ASSERT_TRUE(r.ok());
  // a: 3 + 2 = 5 relative; b: absolute 5. Same seed, same noise.
  EXPECT_EQ(*r.image(g, "a"), *r.image(g, "b"));
}

TEST(Engine, IntegerFormatsClamp) {
  Graph g;
  g.name = "clamp";
  g.base_params["format"].value = int32_t{3};  // float32 graph: nodes inherit it
  g.nodes.push_back(konst("c", 0.8f));
  Node a = add("a", "c", "c");
  g.nodes.push_back(a);
  Node b = add("b", "c", "c");
  b.params["format"].value = int32_t{0};
  b.params["format"].inherit = Inherit::Absolute;
  g.nodes.push_back(b);
  Engine e(test_catalog());
  auto r = e.evaluate(g, small());
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.image(g, "a")->data()[0], 1.6f, 1e-6);  // inherits float32: HDR kept
  EXPECT_EQ(r.image(g, "b")->data()[0], 1.f);
}

TEST(Engine, TargetsLimitWork) {
  Engine e(test_catalog());
  Graph g = chain(4);
  g.nodes.push_back(add("other", "c", ""));
  EvalOptions o = small();
  o.targets = {"a2"};
  auto r = e.evaluate(g, o);
  EXPECT_EQ(r.executed, 3);
  EXPECT_FALSE(r.nodes[g.index_of("other")].ok);
}

TEST(Engine, CacheBudgetEvicts) {
  Engine e(test_catalog());
  e.set_cache_budget(3 * 16 * 16 * sizeof(float));
  Graph g = chain(10);
  e.evaluate(g, small());
  EXPECT_LE(e.cache_bytes(), 3u * 16 * 16 * sizeof(float));
  auto r = e.evaluate(g, small());
  EXPECT_TRUE(r.ok());
  EXPECT_GT(r.executed, 0);
}

}  // namespace
}  // namespace mm
