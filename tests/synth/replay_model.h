#pragma once
// A deterministic test model: replays a material's nodes in order (the next one is the first
// material node whose id is not in the graph so far; END when all are there), with errors
// injected by a hook, so that resampling, repair and backtracking are tested exactly.
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "compact/compact.h"
#include "synth/model.h"

namespace mm::test {

class ReplayModel : public Model {
 public:
  explicit ReplayModel(Graph material) : material_(std::move(material)) {
    for (const auto& n : material_.nodes) texts_.push_back(trim_nl(write_compact_node(n)));
  }
  // (material node index or -1 for END, how many candidates were asked at that index so far)
  // -> the text to return instead of the true node; nullopt: the true node.
  std::function<std::optional<std::string>(int index, int count)> fault;
  int calls = 0;
  std::vector<int> asked_sizes;  // generated nodes in the context of every call

  std::vector<Candidate> next_nodes(const GenerationContext& ctx,
                                    const SampleOptions& options) override {
    ++calls;
    asked_sizes.push_back(static_cast<int>(ctx.graph->nodes.size()));
    int idx = -1;
    for (size_t i = 0; i < material_.nodes.size(); ++i)
      if (!ctx.graph->find(material_.nodes[i].id)) {
        idx = static_cast<int>(i);
        break;
      }
    std::vector<Candidate> out;
    for (int k = 0; k < options.n; ++k) {
      int count = counts_[idx]++;
      std::optional<std::string> f = fault ? fault(idx, count) : std::nullopt;
      out.push_back({f ? *f : (idx < 0 ? std::string(kEndOfGraph) : texts_[idx]), 0});
    }
    return out;
  }
  std::string name() const override { return "replay"; }
  const std::string& text(int i) const { return texts_[i]; }

 private:
  static std::string trim_nl(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
  }
  Graph material_;
  std::vector<std::string> texts_;
  std::map<int, int> counts_;
};

// A small complete material: a noise, colour, normal, roughness, metallic and the five outputs.
inline const char* kSmallMaterial = R"(graph: small
nodes:
- {id: noise, type: perlin_noise, params: {scale: 4}}
- {id: col, type: gradient, in: {input1: noise}, params: {gradientrgba: [[0, [0.2, 0.1, 0.05]], [1, [0.8, 0.6, 0.4]]]}}
- {id: nrm, type: normal, in: {input1: noise}}
- {id: rough, type: levels, in: {input1: noise}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: col}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: nrm}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: noise}}
)";

}  // namespace mm::test
