#pragma once
// Building the retrieval index of inverse generation (eval/texture_index.h, `multimat index
// build`): every graph of the given folders (the materials, the prepped corpus; held-out
// materials left out), each repeated 1, 2, 4 and 8 times (photographs show materials at any
// scale), and every library generator of the noise and pattern families in a small
// material template (two colours mixed by the generator, its height and normal), at its defaults
// and in parameter variants drawn within the catalog's ranges. Each is evaluated and its capture
// render analysed at the index's size. Deterministic: the same inputs give the same bytes.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/thread_pool.h"
#include "eval/texture_index.h"
#include "graph/graph.h"

namespace mm::app {

struct IndexBuildOptions {
  std::vector<std::filesystem::path> graph_dirs;  // CompactSBS files, searched recursively
  std::filesystem::path exclude_split;            // materials/split.yaml: held-out names left out
  bool generators = true;
  int variants = 2;  // parameter variants per generator, besides its defaults
  int size = 128;    // analysis (and render) size
  uint64_t seed = 0;
  ThreadPool* pool = nullptr;
  std::function<void(const std::string&)> progress;
};

// The hash of what an index is built from: the catalog, the options, every graph file.
uint64_t index_inputs_hash(const IndexBuildOptions& o);

TextureIndex build_index(const IndexBuildOptions& o);

// The index at `file` when it was built from the same inputs, else a new one built and saved
// there (`rebuilt` says which).
TextureIndex load_or_build_index(const IndexBuildOptions& o, const std::filesystem::path& file,
                                 bool* rebuilt = nullptr);

// The inputs of the default index: the source tree's materials/ and data/corpus_prepped/, the
// held-out materials of materials/split.yaml left out.
IndexBuildOptions default_index_options();

// Where `generate --target` keeps the default index: $MM_INDEX, else
// ~/.cache/multimat/texture_index.bin.
std::filesystem::path default_index_path();

// `g` repeated `tiles` x `tiles` times: a Transformation 2D (tiling, matrix tiles 0 0 tiles)
// before every output. Scale variants of the index's materials.
Graph tiled_material(const Graph& g, int tiles);

// The material template of one library generator (docs/inverse.md): the generator, two colours
// it mixes into the base colour, its height and normal, a uniform roughness and metallic.
Graph generator_material(const NodeDef& generator, const std::map<std::string, Value>& params);

}  // namespace mm::app
