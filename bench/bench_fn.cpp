// Function-graph benchmarks: a pixel processor of 20 arithmetic opcodes at 512² against the same
// arithmetic written as a plain C++ loop over the pixels (same thread pool, same output buffer
// kind).
#include <benchmark/benchmark.h>

#include <string>

#include "core/thread_pool.h"
#include "engine/engine.h"
#include "engine/node_registry.h"
#include "fn/fn_text.h"

namespace mm {
namespace {

// The 20 opcodes, applied in order to x (the pixel's u) with y (its v) or a constant.
struct Op {
  const char* name;
  bool with_y;
  float k;
};
constexpr Op kOps[20] = {
    {"add", true, 0},      {"mul", false, 0.75f}, {"sub", true, 0},      {"mul", true, 0},
    {"add", false, 0.25f}, {"max", true, 0},      {"min", false, 0.9f},  {"mul", false, 1.5f},
    {"sub", false, 0.1f},  {"add", true, 0},      {"mul", true, 0},      {"div", false, 1.7f},
    {"add", false, 0.05f}, {"min", true, 0},      {"max", false, 0.02f}, {"mul", false, 2.f},
    {"sub", true, 0},      {"add", false, 0.5f},  {"mul", false, 0.6f},  {"div", false, 1.1f},
};

std::string function_text() {
  std::string e = "v2";
  for (const Op& op : kOps) {
    std::string rhs = op.with_y ? "v3" : std::to_string(op.k);
    if (rhs.find('.') == std::string::npos && !op.with_y) rhs += ".0";
    e = std::string(op.name) + "(" + e + ", " + rhs + ")";
  }
  return "v1 = get_float2('$pos'); v2 = swizzle1(v1; 0); v3 = swizzle1(v1; 1); " + e;
}

void BM_pixelprocessor20(benchmark::State& state) {
  if (!find_node_impl("pixelprocessor")) return state.SkipWithError("no pixel processor");
  Graph g;
  g.name = "pp20";
  Node n;
  n.id = "pp";
  n.type = "pixelprocessor";
  n.params["colorswitch"].value = false;
  Param perpixel;
  perpixel.value = std::string();
  perpixel.function = std::make_shared<FunctionGraph>(parse_function(function_text()));
  n.params["perpixel"] = perpixel;
  n.params["format"].value = int32_t{3};  // float32: no clamping pass
  n.params["format"].inherit = Inherit::Absolute;
  g.nodes.push_back(n);
  EvalOptions o;
  o.size_log2 = Int2{9, 9};
  for (auto _ : state) {
    Engine e;  // empty cache: the node executes every iteration
    auto r = e.evaluate(g, o);
    if (!r.ok()) return state.SkipWithError(to_string(r.diagnostics).c_str());
    benchmark::DoNotOptimize(r.nodes[0].outputs[0]->data());
  }
}

void BM_plain_loop20(benchmark::State& state) {
  const int w = 512, h = 512;
  ThreadPool& pool = ThreadPool::global();
  for (auto _ : state) {
    auto out = std::make_shared<Image>(Image::uninitialized(w, h, 1));
    parallel_rows(pool, h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        float* row = out->row(y);
        const float v = (y + 0.5f) / h;
        for (int x = 0; x < w; ++x) {
          // kOps written out, as a developer would code the same formula.
          float a = (x + 0.5f) / w;
          a = a + v;
          a = a * 0.75f;
          a = a - v;
          a = a * v;
          a = a + 0.25f;
          a = a > v ? a : v;
          a = a < 0.9f ? a : 0.9f;
          a = a * 1.5f;
          a = a - 0.1f;
          a = a + v;
          a = a * v;
          a = a / 1.7f;
          a = a + 0.05f;
          a = a < v ? a : v;
          a = a > 0.02f ? a : 0.02f;
          a = a * 2.f;
          a = a - v;
          a = a + 0.5f;
          a = a * 0.6f;
          a = a / 1.1f;
          row[x] = a;
        }
      }
    });
    benchmark::DoNotOptimize(out->data());
  }
}

}  // namespace

void register_bench_fn() {
  benchmark::RegisterBenchmark("BM_fn/pixelprocessor_20ops/512", BM_pixelprocessor20)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BM_fn/plain_loop_20ops/512", BM_plain_loop20)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace mm
