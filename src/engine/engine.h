#pragma once
// The engine: executes a graph at a size and seed. Results are memoized by a hash of (node
// type, resolved parameters, input hashes, size, seed, mode), so evaluating an edited graph
// re-executes only what the edit reaches. Deterministic for any thread count. A failing node
// yields a diagnostic and no output; nodes that depend on it are skipped.
#include <cstdint>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "catalog/catalog.h"
#include "core/diagnostic.h"
#include "core/image.h"
#include "core/thread_pool.h"
#include "graph/graph.h"
#include "io/safe_path.h"

namespace mm {

inline constexpr int kMaxSizeLog2 = 13;  // 8192 pixels a side

// Loads an image resource (bitmap node) by the path stored in the graph. Returns null when the
// resource cannot be found (the node warns and draws the missing-resource image); throws
// UserError when it is found but refused or unreadable.
using ResourceLoader = std::function<ImagePtr(const std::string& path)>;

struct EvalOptions {
  std::optional<Int2> size_log2;  // parent size; unset: the graph's absolute size, else 512²
  uint32_t seed = 0;
  std::map<std::string, ImagePtr> inputs;  // graph image inputs by identifier
  std::map<std::string, Value> params;     // exposed parameter values by identifier
  ResourceLoader load_resource;
  // Folder that relative file paths of Text fonts and SVG documents resolve in (`../`
  // allowed, confined by read_policy); empty: such paths are refused.
  std::string resource_dir;
  ReadPolicy read_policy;  // where resource_dir paths may lead (unconfined by default)
  // Estimated bytes of images the evaluation may hold: every node output when intermediates
  // are kept, else the peak of the live outputs over the execution order.
  uint64_t memory_budget = 8ull << 30;
  // True: every node's outputs stay in the result and in the engine's cache (incremental
  // evaluation, previews of every node). False: an output is released once its last consumer
  // has run and is not cached; only the targets (or, without targets, the nodes nothing
  // consumes: the graph outputs) keep theirs. For callers that read the outputs only.
  bool keep_intermediates = true;
  ThreadPool* pool = nullptr;  // null: ThreadPool::global()
  // Only evaluate what these node ids need (empty: every node).
  std::vector<std::string> targets;
  // Function graphs of the package the graph comes from (<function>), callable by `instance`
  // in every function of the graph (dynamic parameters, pixel/value processors, FX-maps); a
  // package function shadows a library function of the same name. Null: library functions only.
  const std::vector<FunctionDef>* functions = nullptr;
};

struct NodeResult {
  // Empty when the node failed or was skipped, or was released (EvalOptions::keep_intermediates).
  std::vector<ImagePtr> outputs;
  uint64_t hash = 0;
  int width = 0, height = 0;
  int width_log2 = 0, height_log2 = 0;
  bool executed = false;  // ran now (false: reused from the cache, failed or skipped)
  bool ok = false;
  double seconds = 0;
};

struct EvalResult {
  std::vector<NodeResult> nodes;  // by node index
  Diagnostics diagnostics;
  int executed = 0;  // nodes run in this evaluation
  int reused = 0;    // nodes taken from the cache
  int failed = 0;

  bool ok() const { return failed == 0 && !has_errors(diagnostics); }
  // First output of node `id`, or null.
  ImagePtr image(const Graph& g, std::string_view id) const;
};

class Engine {
 public:
  explicit Engine(const Catalog& catalog = Catalog::builtin());

  EvalResult evaluate(const Graph& g, const EvalOptions& opts = {});

  void clear_cache();
  uint64_t cache_bytes() const;
  void set_cache_budget(uint64_t bytes) { cache_budget_ = bytes; }

 private:
  struct CacheEntry {
    std::vector<ImagePtr> outputs;
    uint64_t bytes = 0;
    std::list<uint64_t>::iterator lru;
  };
  const CacheEntry* cache_get(uint64_t key);
  void cache_put(uint64_t key, const std::vector<ImagePtr>& outputs);
  // One evaluation, step by step (engine.cpp).
  struct Run;

  const Catalog& catalog_;
  std::unordered_map<uint64_t, CacheEntry> cache_;
  std::list<uint64_t> lru_;  // front = most recent
  uint64_t cache_used_ = 0;
  uint64_t cache_budget_ = 4ull << 30;
};

}  // namespace mm
