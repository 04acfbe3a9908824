#pragma once
// The prompt fixture of the synth_client tests: the first nodes of the brick wall example with
// a 140² preview and an output type per node, and a target image, as a GenerationContext.
#include <filesystem>
#include <functional>
#include <vector>

#include "compact/compact.h"
#include "core/file_util.h"
#include "support/test_images.h"
#include "synth/model.h"

namespace mm::test {

struct PromptScene {
  Graph graph;
  Image target;
  std::vector<NodeState> states;
  GenerationContext ctx(PromptMode mode, bool with_target) const {
    GenerationContext c;
    c.mode = mode;
    c.graph = &graph;
    c.nodes = states;
    c.target = with_target ? &target : nullptr;
    return c;
  }
};

// `nodes` first nodes of examples/brick_wall.yaml; node i's preview channel k at (x, y) is
// preview(i, x, y, k) and its single output is colour when color(i); the target is a
// side x side RGBA image of target(x, y, k).
inline PromptScene brick_wall_scene(int nodes, int side,
                                    const std::function<float(int, int, int)>& target,
                                    const std::function<float(int, int, int, int)>& preview,
                                    const std::function<bool(int)>& color) {
  PromptScene s;
  s.graph = read_compact_graph(
      read_file(std::filesystem::path(MM_SOURCE_DIR) / "examples/brick_wall.yaml"),
      Catalog::builtin());
  s.graph.nodes.resize(nodes);
  s.target = color_image(side, side, target);
  for (int i = 0; i < nodes; ++i) {
    NodeState st;
    st.id = s.graph.nodes[i].id;
    st.type = s.graph.nodes[i].type;
    st.color = {color(i)};
    st.preview = std::make_shared<Image>(
        color_image(140, 140, [&](int x, int y, int k) { return preview(i, x, y, k); }));
    s.states.push_back(std::move(st));
  }
  return s;
}

}  // namespace mm::test
