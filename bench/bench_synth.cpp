// Synthesis benchmarks (docs/benchmarks.md): the tree search's per-step overhead without model
// time (parse, check, repair, incremental execution, 140² previews and building the mixed-mode
// prompt) on a 64-node graph, the graph picture of that graph, and a whole material generated
// by the embedded model.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "compact/compact.h"
#include "engine/engine.h"
#include "models/embedded.h"
#include "synth/prompt.h"
#include "synth/search.h"
#include "viz/graph_picture.h"

namespace mm {
namespace {

// 64 nodes: a noise, a chain of levels / blend / blur / warp over it, colour and normal from
// the result and the five outputs.
Graph graph64() {
  std::string t = "graph: bench64\nnodes:\n";
  t += "- {id: n0, type: perlin_noise, params: {scale: 6}}\n";
  t += "- {id: n1, type: clouds_2, params: {scale: 3}}\n";
  std::string prev = "n0";
  const int chain = 64 - 2 - 3 - 5;  // sources, colour/normal/metal, outputs
  for (int i = 2; i < 2 + chain; ++i) {
    std::string id = "n" + std::to_string(i);
    switch (i % 4) {
      case 0:
        t += "- {id: " + id + ", type: levels, in: {input1: " + prev +
             "}, params: {levelinmid: [0.45, 0.45, 0.45, 0.45]}}\n";
        break;
      case 1:
        t += "- {id: " + id + ", type: blend, in: {source: n1, destination: " + prev +
             "}, params: {blendingmode: overlay, opacitymult: 0.3}}\n";
        break;
      case 2:
        t += "- {id: " + id + ", type: blur, in: {input1: " + prev + "}, params: {intensity: 1}}\n";
        break;
      default:
        t += "- {id: " + id + ", type: warp, in: {input1: " + prev +
             ", inputgradient: n1}, params: {intensity: 0.05}}\n";
    }
    prev = id;
  }
  t += "- {id: col, type: gradient, in: {input1: " + prev +
       "}, params: {gradientrgba: [[0, [0.2, 0.1, 0.05]], [1, [0.8, 0.6, 0.4]]]}}\n";
  t += "- {id: nrm, type: normal, in: {input1: " + prev + "}}\n";
  t += "- {id: metal, type: uniform, params: {colorswitch: false}}\n";
  t += "- {id: o1, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: "
       "col}}\n";
  t += "- {id: o2, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: nrm}}\n";
  t += "- {id: o3, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: " +
       prev + "}}\n";
  t += "- {id: o4, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: "
       "metal}}\n";
  t += "- {id: o5, type: output, usage: height, identifier: height, in: {inputNodeOutput: " + prev +
       "}}\n";
  return read_compact_graph(t);
}

// Replays a graph's nodes and builds the real mixed-mode prompt each step (its cost is part of
// the overhead); the node texts are precomputed, so no model time is measured.
class PromptingReplay : public Model {
 public:
  explicit PromptingReplay(const Graph& g) : g_(g) {
    for (const auto& n : g.nodes) texts_.push_back(write_compact_node(n));
  }
  std::vector<Candidate> next_nodes(const GenerationContext& ctx, const SampleOptions&) override {
    auto t0 = std::chrono::steady_clock::now();
    auto msgs = build_prompt_messages(ctx);
    benchmark::DoNotOptimize(msgs);
    prompt_seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    size_t k = ctx.graph->nodes.size();
    return {{k < texts_.size() ? texts_[k] : std::string(kEndOfGraph), 0}};
  }
  std::string name() const override { return "replay"; }
  std::vector<double> prompt_seconds;

 private:
  Graph g_;
  std::vector<std::string> texts_;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void BM_SearchStep64(benchmark::State& state) {
  Graph g = graph64();
  std::vector<double> steps;
  for (auto _ : state) {
    PromptingReplay model(g);
    SearchLog log;
    SearchOptions o;
    o.mode = PromptMode::Mixed;
    o.candidates = 1;
    o.log = &log;
    Engine engine;  // fresh: every node really executes once (incrementally)
    SearchResult r = run_search(model, o, &engine);
    if (!r.valid) state.SkipWithError(r.failure.c_str());
    size_t k = 0;
    for (const auto& e : log.entries())
      if (e.event == "attempt" && e.outcome == "accepted")
        steps.push_back(e.seconds +
                        (k < model.prompt_seconds.size() ? model.prompt_seconds[k++] : 0));
  }
  state.counters["step_median_ms"] = 1000 * median(steps);
  state.counters["step_max_ms"] = 1000 * *std::max_element(steps.begin(), steps.end());
  state.counters["nodes"] = static_cast<double>(g.nodes.size());
}
BENCHMARK(BM_SearchStep64)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_GraphPicture64(benchmark::State& state) {
  Graph g = graph64();
  Engine engine;
  EvalOptions eo;
  eo.size_log2 = Int2{8, 8};
  EvalResult er = engine.evaluate(g, eo);
  for (auto _ : state) {
    VizPicture p = graph_picture(g, Catalog::builtin(), &er);
    benchmark::DoNotOptimize(p.bytes);
  }
}
BENCHMARK(BM_GraphPicture64)->Unit(benchmark::kMillisecond);

void BM_EmbeddedMaterial(benchmark::State& state) {
  std::unique_ptr<Model> model = load_embedded_model();
  int valid = 0, runs = 0;
  double nodes = 0;
  uint64_t seed = 0;
  for (auto _ : state) {
    SearchOptions o;
    o.mode = PromptMode::Text;
    o.seed = seed++;
    SearchResult r = run_search(*model, o);
    ++runs;
    valid += r.valid;
    nodes += r.graph.nodes.size();
  }
  state.counters["nodes"] = nodes / runs;
  state.counters["valid"] = double(valid) / runs;
}
BENCHMARK(BM_EmbeddedMaterial)->Unit(benchmark::kSecond)->Iterations(5);

}  // namespace
}  // namespace mm
