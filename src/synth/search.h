#pragma once
// The incremental tree search of node-by-node synthesis (docs/synthesis.md). Each candidate
// node from the model is parsed, checked against the graph so far, repaired, executed (only the
// new node runs: one Engine per run, memoized by hash) and accepted or rejected with a reason.
// A step whose candidates all fail is resampled; when failures persist, the i-th backtracking
// step drops the 2^(i-1) most recent generated nodes. END is accepted only when the five PBR
// outputs exist. With a target image the search keeps a beam of the best partial graphs, scored
// by the texture distance (eval/texture_distance.h) of their current capture render. `tree_search =
// false` is the baseline: whole graphs sampled node by node without checks, validated at the end.
#include <cstdint>
#include <functional>
#include <string>

#include "catalog/catalog.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "synth/model.h"
#include "synth/prompt.h"
#include "synth/search_log.h"

namespace mm {

struct SearchProgress {
  int nodes = 0;      // generated nodes in the current (best) graph
  int max_nodes = 0;  // the node limit
  int backtracks = 0;
  int samples = 0;     // candidates received
  int graphs = 0;      // no-tree-search: whole graphs sampled so far
  double seconds = 0;  // elapsed
  double max_seconds = 0;
};

struct SearchOptions {
  PromptMode mode = PromptMode::Text;
  const Image* target = nullptr;  // inverse generation (the target's 512² render) when set
  // Graphs the tree search starts from besides the empty graph (inverse generation: prefixes of
  // the retrieved graphs). Each is executed; with a target the nearest `beam_width` join the
  // first beam, without one the first. A seed that does not execute is logged and left out.
  std::vector<Graph> seeds;
  bool tree_search = true;   // false: the --no-tree-search baseline
  int max_nodes = 128;       // nodes in the graph (generated and inserted)
  int max_samples = 5000;    // candidates in total
  double max_seconds = 600;  // wall time
  int candidates = 4;        // per model call (tree search; the baseline asks for 1)
  int calls_per_step = 2;    // model calls of one step that yield nothing, then backtrack
  int max_model_errors = 3;  // consecutive model failures (exceptions) that end the run
  int beam_width = 3;        // inverse: partial graphs kept per step
  int exec_size_log2 = 8;    // execution size of the search (256²)
  int score_size = 128;      // inverse: capture render and analysis size of the scoring
                             // (a power of two, 16 to 1024)
  uint32_t engine_seed = 0;  // the graph's random seed when executed
  uint64_t seed = 0;         // sampling seed (model calls get derived seeds)
  double temperature = 0.8;
  double top_p = 0.95;
  std::string graph_name = "generated";
  SearchLog* log = nullptr;                             // every attempt, backtrack and the summary
  std::function<void(const SearchProgress&)> progress;  // after every model call
  // How the prompt parts a model asks for are built (Model::prompt_parts: the search builds
  // them once per step, the step's node grammar among them, synth/prompt.h build_model_prompt).
  PromptOptions prompt;
};

struct SearchStats {
  int generated = 0;            // node candidates the model produced (END markers excluded)
  int rejected = 0;             // node candidates rejected (parse, check, execution)
  int dropped = 0;              // accepted generated nodes dropped by backtracking
  int discarded = 0;            // rejected + dropped (+ baseline: nodes of invalid whole graphs)
  int repaired_deletion = 0;    // node candidates repaired by dropping parameters
  int repaired_conversion = 0;  // node candidates repaired by inserting a conversion
  int end_rejected = 0;         // END before the five PBR outputs, or an invalid final graph
  int samples = 0;              // candidates received (END included)
  int model_calls = 0;
  int model_errors = 0;
  int backtracks = 0;
  int graphs_sampled = 0;  // baseline: whole graphs sampled (the valid one included)
  int executed_nodes = 0;  // nodes the engine ran during the search
  double seconds = 0;
  double model_seconds = 0;

  double ner() const { return generated ? double(discarded) / generated : 0; }
  double repaired_deletion_pct() const {
    return generated ? 100.0 * repaired_deletion / generated : 0;
  }
  double repaired_conversion_pct() const {
    return generated ? 100.0 * repaired_conversion / generated : 0;
  }
};

struct SearchResult {
  Graph graph;          // the generated graph (valid or the best attempt)
  bool valid = false;   // executes and has the five PBR outputs
  std::string failure;  // why not, when !valid
  SearchStats stats;
  double distance = -1;  // inverse: texture distance of the final capture render to the target
};

// Runs the search. `engine` (null: a private one) is reused so that repeated runs share its
// cache. Throws UserError only for bad options; a model that fails (a UserError from the
// model) is a failed result, and bad model output and graphs that do not check or execute are
// rejections. Anything else thrown inside a step (an InternalError: a bug, not the model's)
// propagates.
SearchResult run_search(Model& model, const SearchOptions& options, Engine* engine = nullptr,
                        const Catalog& catalog = Catalog::builtin());

// The five usages a finished material needs, in this order.
const std::vector<std::string>& required_pbr_usages();
// Usages of `required_pbr_usages()` that `g` lacks an output node for.
std::vector<std::string> missing_pbr_usages(const Graph& g,
                                            const Catalog& catalog = Catalog::builtin());

}  // namespace mm
