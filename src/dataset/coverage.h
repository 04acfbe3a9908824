#pragma once
// Corpus execution coverage (`multimat coverage`): preps a collection of .sbs packages in
// memory (as `multimat prep` does), executes every kept graph, and optionally every graph that
// reads as it is, and reports per graph whether it executes completely and, if not, the first
// reason. Each graph runs in a child process with a time limit and the engine's memory budget,
// so a slow, huge or crashing graph is reported, never fatal.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/engine.h"

namespace mm {

struct CoverageOptions {
  std::vector<std::filesystem::path> inputs;  // .sbs files or folders (searched recursively)
  int size_log2 = 9;                          // 512 px
  double timeout_seconds = 30;                // per graph
  uint64_t memory_budget = 2ull << 30;        // estimated image bytes per graph
  int threads = 0;                            // per graph evaluation; 0: hardware threads
  bool raw_graphs = true;                     // second table: every graph as read, unprepped
  // Package search path (see sbs/sbs_package_path.h): where X.sbs is found for a dependency on
  // X.sbsar or on a missing X.sbs. The corpus table is made with the corpus root.
  std::vector<std::filesystem::path> package_paths;
  // Called with one line per graph evaluated ("3/33 file: graph"); may be empty.
  std::function<void(const std::string&)> progress;
  // The bitmap loader of a graph read from a file, as `render` uses it (app/package_open.h);
  // null: bitmaps are not loaded and graphs that use them do not execute.
  std::function<ResourceLoader(const std::filesystem::path& file, const Package& package)>
      resource_loader;
};

// Counts of one node kind: instances, and how many of them executed.
struct KindCount {
  int total = 0;
  int executed = 0;
};

struct CoverageRow {
  std::string file;      // relative to the input folder it was found in
  std::string graph;     // empty when the file could not be read
  bool prepped = false;  // kept by prep (prepped table); for raw rows: read as is
  bool executed = false;
  std::string category;  // short class of the first reason ("missing node type", ...)
  std::string reason;    // the first reason, one line (empty when executed)
  int nodes = 0;
  KindCount pixel_processors, value_processors, fxmaps;
  // Output nodes, and those that produced an image (what `render` writes).
  KindCount outputs;
};

struct CoverageReport {
  int files = 0;
  int graphs = 0;                           // graphs read over all files
  std::vector<CoverageRow> prepped;         // one per graph kept by prep
  std::vector<CoverageRow> raw;             // one per graph read (when raw_graphs)
  std::vector<CoverageRow> dropped;         // graphs prep dropped (category and reason of prep)
  std::vector<std::string> without_graphs;  // files read that hold no graph (functions only)
  // Node types without an implementation, by instances over every graph read: type -> (
  // instances, graphs).
  std::map<std::string, std::pair<int, int>> missing_types;
};

// Throws UserError for a missing input.
CoverageReport run_coverage(const CoverageOptions& opts);

// The report as a Markdown page (deterministic: no timings, sorted rows).
std::string coverage_markdown(const CoverageReport& r, const CoverageOptions& opts);

}  // namespace mm
