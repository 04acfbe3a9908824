// Engine benchmarks: full evaluation of a 50-node graph against the incremental re-evaluation
// after changing one parameter of its last node (the tree search's common case).
#include <benchmark/benchmark.h>

#include "catalog/catalog.h"
#include "engine/engine.h"
#include "engine/node_registry.h"

namespace mm {
namespace {

// 50 nodes: a uniform source, then alternating levels / blend (with the source) / blur, ending
// with a blur. Every node is a real atomic node.
Graph fifty_node_graph() {
  Graph g;
  g.name = "bench50";
  Node src;
  src.id = "n0";
  src.type = "uniform";
  src.params["colorswitch"].value = false;
  src.params["outputcolor"].value = Float4{0.4f, 0.4f, 0.4f, 1.f};
  g.nodes.push_back(src);
  std::string prev = "n0";
  for (int i = 1; i < 50; ++i) {
    Node n;
    n.id = "n" + std::to_string(i);
    switch (i % 3) {
      case 2:
        n.type = "levels";
        n.params["levelinmid"].value = Float4{0.45f, 0.45f, 0.45f, 0.45f};
        n.inputs["input1"] = {prev, ""};
        break;
      case 0:
        n.type = "blend";
        n.params["blendingmode"].value = int32_t{9};  // overlay
        n.params["opacitymult"].value = 0.3f;
        n.inputs["source"] = {"n0", ""};
        n.inputs["destination"] = {prev, ""};
        break;
      default:
        n.type = "blur";
        n.params["intensity"].value = 2.f;
        n.inputs["input1"] = {prev, ""};
        break;
    }
    g.nodes.push_back(n);
    prev = n.id;
  }
  return g;
}

bool available() {
  for (const char* n : {"uniform", "levels", "blend", "blur"})
    if (!find_node_impl(n)) return false;
  return true;
}

void BM_graph50_full(benchmark::State& state) {
  if (!available()) return state.SkipWithError("atomic nodes missing");
  Graph g = fifty_node_graph();
  EvalOptions o;
  int s = static_cast<int>(state.range(0));
  o.size_log2 = Int2{s, s};
  for (auto _ : state) {
    Engine e;  // empty cache: everything executes
    auto r = e.evaluate(g, o);
    if (!r.ok() || r.executed != 50) return state.SkipWithError("evaluation failed");
  }
}

void BM_graph50_incremental(benchmark::State& state) {
  if (!available()) return state.SkipWithError("atomic nodes missing");
  Graph g = fifty_node_graph();
  EvalOptions o;
  int s = static_cast<int>(state.range(0));
  o.size_log2 = Int2{s, s};
  Engine e;
  e.evaluate(g, o);
  Node& last = g.nodes.back();  // n49, a blur
  float v = 2.f;
  int executed = 0;
  for (auto _ : state) {
    // Change one parameter of the last node to a value not seen before (so it is not a cache
    // hit): exactly that node re-runs.
    v += 1.f / 1024.f;
    last.params["intensity"].value = v;
    auto r = e.evaluate(g, o);
    executed = r.executed;
    if (!r.ok()) return state.SkipWithError("evaluation failed");
  }
  state.counters["executed"] = executed;
}

}  // namespace

void register_bench_engine() {
  benchmark::RegisterBenchmark("BM_graph50/full", BM_graph50_full)
      ->Arg(9)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BM_graph50/incremental", BM_graph50_incremental)
      ->Arg(9)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace mm
