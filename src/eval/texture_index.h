#pragma once
// A retrieval index of known materials by their look: for every entry (a material, a prepped
// corpus graph, a library generator in a small material template, with parameter variants) its
// CompactSBS text and the texture features of its capture render. Inverse generation starts from
// the entries nearest to the target (docs/inverse.md). The file is binary, versioned, and keyed
// by a hash of what it was built from, so a stale index is rebuilt instead of used.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "eval/texture_distance.h"

namespace mm {

struct IndexEntry {
  std::string name;    // "materials/brick_running.yaml", "generator:cells_1#2", ...
  std::string source;  // material, corpus, generator
  std::string graph;   // CompactSBS text of the graph
  TextureFeatures features;
};

struct TextureIndex {
  int size = 128;            // analysis size of the features
  uint64_t inputs_hash = 0;  // of the catalog and the graph files it was built from
  std::vector<IndexEntry> entries;

  // The `k` entries nearest to `target` (of the index's size), nearest first, with distances
  // under `weights` (retrieval_weights(): structure over colour, which a fit changes easily).
  std::vector<std::pair<const IndexEntry*, TextureDistance>> nearest(
      const TextureTarget& target, int k, const TextureWeights& weights) const;
};

// The weights of retrieval: the texture distance's, contrast invariant, the colour's a sixth of
// it (a graph whose structure fits is worth fetching whatever its colours and contrast; the fit
// then finds them).
inline TextureWeights retrieval_weights() {
  TextureWeights w;
  w.color = 0.5;
  w.contrast_invariant = true;
  return w;
}

// Writes the index atomically; reads it back (throws UserError naming the file for a missing,
// truncated or foreign file, or another format version).
void save_index(const TextureIndex& index, const std::filesystem::path& file);
TextureIndex load_index(const std::filesystem::path& file);

}  // namespace mm
