// Per-node benchmarks: every implemented atomic node at 512² and 2048² on random inputs, against
// a plain memory copy of the bytes the node moves (the larger of its inputs and its outputs),
// with the same thread pool; the heavy library nodes at both sizes.
// Radius benchmarks show that blurs cost O(1) per pixel in their radius.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>

#include "catalog/catalog.h"
#include "core/hash.h"
#include "core/thread_pool.h"
#include "engine/engine.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"

namespace mm {
namespace {

std::shared_ptr<Image> random_image(int size, int channels, uint64_t seed) {
  auto img = std::make_shared<Image>(size, size, channels);
  float* p = img->data();
  for (size_t i = 0; i < img->size(); ++i) p[i] = hash_float(seed, i);
  return img;
}

// The same tiling picture at any size: a few periodic waves in UV (integer frequencies), so that
// a node's work at 512² and at 2048² is the same picture at two samplings. (White noise is a
// different picture at each size: its slopes in UV grow with the size, and so do the steps of a
// slope blur driven by it.)
std::shared_ptr<Image> smooth_image(int size, int channels, uint64_t seed) {
  auto img = std::make_shared<Image>(size, size, channels);
  constexpr float kTau = 6.2831853f;
  for (int y = 0; y < size; ++y) {
    float* row = img->row(y);
    const float v = (y + 0.5f) / size;
    for (int x = 0; x < size; ++x) {
      const float u = (x + 0.5f) / size;
      for (int c = 0; c < channels; ++c) {
        const float a = 1 + float((seed + c) % 3), b = 2 + float((seed + 2 * c) % 4);
        row[x * channels + c] = 0.5f + 0.3f * std::sin(kTau * (a * u + b * v) + float(seed)) +
                                0.15f * std::sin(kTau * (5 * u - 3 * v) + float(c));
      }
    }
  }
  return img;
}

// Runs one node implementation directly (no engine overhead) with default parameters, except
// those given in `overrides`; inputs are white noise, or `smooth_image` with `smooth_inputs`.
void run_node(benchmark::State& state, const std::string& name,
              const std::map<std::string, Value>& overrides = {}, bool smooth_inputs = false) {
  const Catalog& cat = Catalog::builtin();
  const NodeDef* def = cat.find(name);
  NodeFn fn = find_node_impl(name);
  if (!def || !fn) {
    state.SkipWithError("node not available");
    return;
  }
  const int size = static_cast<int>(state.range(0));
  bool color = def->variant_default == PortType::Color;
  std::vector<Value> params;
  for (const auto& p : def->params) {
    auto it = overrides.find(p.name);
    params.push_back(it != overrides.end() ? it->second : p.default_value);
    if (p.name == def->mode_param && std::holds_alternative<bool>(params.back()))
      color = std::get<bool>(params.back());
  }
  std::vector<std::shared_ptr<Image>> held;
  std::vector<const Image*> inputs;
  for (size_t k = 0; k < def->inputs.size(); ++k) {
    PortType t = def->inputs[k].type == PortType::Variant
                     ? (color ? PortType::Color : PortType::Gray)
                     : def->inputs[k].type;
    const int ch = t == PortType::Gray ? 1 : 4;
    held.push_back(smooth_inputs ? smooth_image(size, ch, 17 + k) : random_image(size, ch, 17 + k));
    inputs.push_back(held.back().get());
  }
  std::vector<int> channels;
  for (const auto& o : def->outputs) {
    PortType t = o.type == PortType::Variant ? (color ? PortType::Color : PortType::Gray) : o.type;
    channels.push_back(t == PortType::Gray ? 1 : 4);
  }
  Node node;
  node.id = "bench";
  node.type = name;
  EvalOptions opts;
  ImagePtr bitmap = random_image(size, 4, 99);
  opts.load_resource = [bitmap](const std::string&) { return bitmap; };
  ThreadPool& pool = ThreadPool::global();
  int log2 = 0;
  while ((1 << log2) < size) ++log2;
  uint64_t bytes = 0;
  for (auto _ : state) {
    NodeContext ctx{node, *def, opts, params, inputs, channels, size, size,
                    log2, log2, 0,    3,      color,  pool,     {},   nullptr};
    ctx.outputs.resize(def->outputs.size());
    try {
      fn(ctx);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    bytes = 0;
    for (const auto& o : ctx.outputs) bytes += o->bytes();
    benchmark::DoNotOptimize(ctx.outputs.front()->data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(bytes) * state.iterations());
  // The baseline copies as many bytes as the node moves on its larger side: the sum of its
  // input images or of its output images, whichever is larger (in float channels per pixel).
  int in_ch = 0, out_ch = 0;
  for (int c : channels) out_ch += c;
  for (const Image* in : inputs) in_ch += in->channels();
  state.counters["channels"] = std::max(in_ch, out_ch);
}

// The baseline: copying the bytes of a `channels`-channel image of the benchmark size.
void BM_memcpy(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const int channels = static_cast<int>(state.range(1));
  size_t n = static_cast<size_t>(size) * size * channels;
  std::vector<float> src(n, 0.5f);
  ThreadPool& pool = ThreadPool::global();
  for (auto _ : state) {
    // A fresh destination per iteration, as a node allocates its output.
    std::unique_ptr<float[]> dst(new float[n]);  // uninitialized, like a node output
    pool.parallel_for(
        size,
        [&](int64_t a, int64_t b) {
          size_t row = static_cast<size_t>(size) * channels;
          std::memcpy(dst.get() + a * row, src.data() + a * row, (b - a) * row * sizeof(float));
        },
        1);
    benchmark::DoNotOptimize(dst.get());
  }
  state.SetBytesProcessed(static_cast<int64_t>(n * sizeof(float)) * state.iterations());
}
BENCHMARK(BM_memcpy)
    ->ArgsProduct({{512, 2048}, {1, 2, 4, 5, 8, 9, 12}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

void register_node_benchmarks() {
  for (const auto& def : Catalog::builtin().nodes()) {
    if (def->kind != NodeKind::Atomic || !find_node_impl(def->name)) continue;
    std::string name = def->name;
    std::map<std::string, Value> overrides;
    if (name == "bitmap") overrides["bitmapresourcepath"] = std::string("bench.png");
    benchmark::RegisterBenchmark(
        ("BM_node/" + name).c_str(),
        [name, overrides](benchmark::State& s) { run_node(s, name, overrides); })
        ->Arg(512)
        ->Arg(2048)
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime();
  }
  // The heavy library nodes: their cost growth from 512² to 2048² (16x the pixels) is reported.
  for (const char* name :
       {"blur_hq_grayscale", "blur_hq", "slope_blur_grayscale", "slope_blur",
        "non_uniform_blur_grayscale", "non_uniform_blur", "hbao", "ambient_occlusion_2",
        "curvature", "curvature_sobel", "curvature_smooth", "blue_noise_fast",
        "shape_stroke_grayscale", "tile_generator", "tile_sampler", "cells_1", "perlin_noise",
        "fractal_sum_base", "clouds_2"}) {
    if (!Catalog::builtin().find(name) || !find_node_impl(name)) continue;
    std::string n = name;
    benchmark::RegisterBenchmark(("BM_lib/" + n).c_str(),
                                 [n](benchmark::State& s) { run_node(s, n, {}, true); })
        ->Arg(512)
        ->Arg(2048)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        // At 2048² one call outlasts the minimum time: a single sample would carry the
        // machine's noise into the growth figure; the report takes the median of five.
        ->Repetitions(5)
        ->ReportAggregatesOnly(true);
  }
  // Radius independence of the blurs.
  for (const char* name : {"blur", "dirmotionblur"}) {
    if (!find_node_impl(name)) continue;
    for (float r : {1.f, 8.f, 64.f}) {
      std::string n = name;
      benchmark::RegisterBenchmark(
          ("BM_radius/" + n + "/intensity:" + std::to_string(int(r))).c_str(),
          [n, r](benchmark::State& s) {
            std::map<std::string, Value> o{{"intensity", r}};
            if (n == "dirmotionblur") o["mblurangle"] = 0.1f;
            run_node(s, n, o);
          })
          ->Arg(512)
          ->Unit(benchmark::kMicrosecond)
          ->UseRealTime();
    }
  }
}

}  // namespace

// Called from main (after static initialization registered the node implementations).
void register_bench_nodes() {
  register_node_benchmarks();
}

}  // namespace mm
