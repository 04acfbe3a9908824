#pragma once
// Inverse generation from a target image (`generate --target`, docs/inverse.md): retrieval,
// tree search, optimization, all judged by the texture distance of the capture render
// (eval/texture_distance.h).
//  1. Retrieval: the index entries nearest to the target (eval/texture_index.h), one per
//     indexed graph (its nearest scale or variant), each scored as a candidate.
//  2. Tree search (synth/search.h) with the model, from the empty graph and from the nearest
//     retrieved graphs without their output nodes (the model completes them), its beam scored
//     by the same distance.
//  3. Optimization (optimize/param_fit.h) of the best candidates' parameters.
// The best graph by the distance at the final scoring size wins; a later step never returns a
// graph worse than an earlier one. One time limit covers the three steps.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "engine/engine.h"
#include "eval/texture_index.h"
#include "graph/graph.h"
#include "optimize/param_fit.h"
#include "synth/model.h"
#include "synth/search.h"

namespace mm {

struct InverseOptions {
  double time_limit = 60;  // seconds for retrieval, search and optimization together
  int retrieved = 8;       // distinct indexed graphs scored as candidates
  int seeds = 3;           // of them, the nearest whose prefixes seed the search
  bool search = true;
  double search_share = 0.3;  // of the time left after retrieval
  bool optimize = true;
  int optimized = 2;       // candidates optimized (the time left split between them)
  int score_size = 256;    // capture render and analysis size of the final scoring
  int exec_size_log2 = 8;  // evaluation size of candidates and search
  // The search's settings (mode, beam, sampling, seed...); target, seeds and time are set here.
  SearchOptions search_options;
  // The optimization's settings (sizes, discrete steps, seed, pool); the time is set here.
  OptimizeOptions optimize_options;
  std::function<void(const std::string&)> progress;  // one line per step
};

struct InverseCandidate {
  std::string origin;  // "retrieved: <index entry>", "search", "optimized: <origin>"
  Graph graph;
  double distance = -1;  // at score_size
};

struct InverseResult {
  InverseCandidate best;                     // what inverse generation returns
  InverseCandidate retrieved;                // the best retrieved graph (distance -1: none)
  InverseCandidate searched;                 // the search's graph (distance -1: none valid)
  std::vector<InverseCandidate> candidates;  // every scored candidate, nearest first
  SearchResult search;                       // the search's own result and statistics
  std::vector<OptimizeResult> optimized;     // one per optimized candidate
  double retrieval_seconds = 0, search_seconds = 0, optimize_seconds = 0, seconds = 0;
};

// Runs the three steps. `target`: the display image (any size; the search's model gets it at
// 512², as without retrieval). `engine` (null: a private one) serves every evaluation. Throws
// UserError for bad options or an index of a size the distance cannot use; a step that finds
// nothing leaves the others' result.
InverseResult run_inverse(Model& model, const TextureIndex& index, const Image& target,
                          const InverseOptions& options, Engine* engine = nullptr,
                          const Catalog& catalog = Catalog::builtin());

// The distance of `g` from `target` as inverse generation scores it: evaluated at
// 2^exec_size_log2, capture render and analysis at `size`; nullopt when it does not execute or
// has no map.
std::optional<double> score_graph(const Graph& g, const TextureTarget& target, int size,
                                  int exec_size_log2, Engine& engine);

// A retrieved graph as a seed of the search: its nodes without the output nodes, so that the
// model adds the outputs (and may grow the graph first).
Graph seed_of(const Graph& g);

}  // namespace mm
