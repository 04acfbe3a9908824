#pragma once
// The one-node graph the node tests evaluate: graph inputs bound to images the test builds, the
// node under test fed by them, evaluated with a fresh engine. The pixel, spatial and library
// test helpers (tests/nodes/*_test_util.h) are thin views of this.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>

#include "core/image.h"
#include "core/thread_pool.h"
#include "core/value.h"
#include "engine/engine.h"
#include "graph/graph.h"

namespace mm::test {

struct OneNodeGraph {
  std::string type;
  std::string node_id = "n";
  std::map<std::string, Value> params;
  std::map<std::string, Inherit> inherit;  // explicit inheritance per parameter
  std::map<std::string, Image> inputs;     // slot -> image (1 channel: gray, 4: colour)
  int format = 3;                          // float32, so nothing clamps unless a test says so
  int tiling = 3;
  // Graph size: 2^size_log2 (or width/height when set) unless `size_from_inputs` and there are
  // inputs, then the size of the first input (rounded up to a power of two).
  int size_log2 = 7;
  int width_log2 = -1, height_log2 = -1;
  bool size_from_inputs = true;
  uint32_t seed = 0;
  ThreadPool* pool = nullptr;
  ResourceLoader loader;

  Graph graph() const {
    Graph g;
    g.name = "test";
    g.base_params["format"] = Param{Value{int32_t{format}}, nullptr, std::nullopt};
    g.base_params["tiling"] = Param{Value{int32_t{tiling}}, nullptr, std::nullopt};
    Node n;
    n.id = node_id;
    n.type = type;
    for (const auto& [slot, img] : inputs) {
      Node in;
      in.id = "in_" + slot;
      in.type = img.channels() == 1 ? "input_grayscale" : "input_color";
      in.params["identifier"] = Param{Value{slot}, nullptr, std::nullopt};
      g.nodes.push_back(in);
      n.inputs[slot] = Connection{in.id, ""};
    }
    for (const auto& [name, v] : params) {
      Param p{v, nullptr, std::nullopt};
      if (auto it = inherit.find(name); it != inherit.end()) p.inherit = it->second;
      n.params[name] = p;
    }
    g.nodes.push_back(n);
    return g;
  }

  Int2 size() const {
    if (size_from_inputs && !inputs.empty()) {
      const Image& first = inputs.begin()->second;
      return Int2{ceil_log2(first.width()), ceil_log2(first.height())};
    }
    return Int2{width_log2 >= 0 ? width_log2 : size_log2,
                height_log2 >= 0 ? height_log2 : size_log2};
  }

  EvalResult evaluate() const {
    EvalOptions opts;
    for (const auto& [slot, img] : inputs) opts.inputs[slot] = std::make_shared<Image>(img);
    opts.size_log2 = size();
    opts.seed = seed;
    opts.pool = pool;
    opts.load_resource = loader;
    Engine engine;
    return engine.evaluate(graph(), opts);
  }

  // The node's first output from `r`; with `expect_ok`, fails the test when the evaluation
  // reports an error or the node produced nothing (and returns an empty image).
  Image output(const EvalResult& r, bool expect_ok) const {
    if (expect_ok) {
      EXPECT_TRUE(r.ok()) << type << ": " << to_string(r.diagnostics);
    }
    ImagePtr img = r.image(graph(), node_id);
    if (!img) {
      if (expect_ok) ADD_FAILURE() << type << " produced no image: " << to_string(r.diagnostics);
      return Image();
    }
    return *img;
  }

  static int ceil_log2(int v) {
    int l = 0;
    while ((1 << l) < v) ++l;
    return l;
  }
};

}  // namespace mm::test
