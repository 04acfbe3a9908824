#pragma once
// Dataset preprocessing (`multimat prep`): turns Substance packages into self-contained
// CompactSBS graphs for training. Per graph: keep the PBR outputs (usages canonicalized), prune
// what does not feed them, inline sub-graphs of the same package and of local dependencies,
// keep `sbs://` library instances as references, and reject (with a reason) what cannot be made
// exact or usable.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "graph/graph.h"

namespace mm {

// A package and where it lives (local dependencies resolve against `dir`).
struct PrepPackage {
  const Package* package = nullptr;
  std::filesystem::path dir;
  std::string key;  // identity for cycle detection (the file path)
};

// Loads a local dependency `path` (relative to `from.dir`); returns null with `error` set when
// it cannot be found or read.
using PrepLoader = std::function<const PrepPackage*(const PrepPackage& from,
                                                    const std::string& path, std::string& error)>;

struct PrepGraphOptions {
  const Catalog* catalog = nullptr;  // null: Catalog::builtin()
  int max_nodes = 128;               // more nodes after inlining: rejected
  int max_inline_depth = 8;          // deeper sub-graph nesting: rejected
  // Sub-graphs of other packages may call their package's functions: the caller evaluates with
  // those functions too (coverage does; a prepped file carries only its own package's).
  bool foreign_functions = false;
  // inline_sub_graphs only: an instance of the graph itself that cannot be inlined stays as it
  // is, with its reason in PrepGraphResult::left and on its definition (NodeDef::unavailable),
  // instead of rejecting the whole graph (render executes what does not depend on it); an
  // instance of a missing local copy of a library graph whose interface fits one of the
  // catalog's forms becomes that catalog node (PrepGraphResult::library_copies).
  bool keep_uninlinable = false;
};

// An instance of a missing local copy of a library graph, bound to the catalog's
// implementation instead (PrepGraphOptions::keep_uninlinable).
struct PrepLibraryCopy {
  std::string node;
  std::string dependency;  // the local package that was not found
  std::string form;        // catalog type and form it was bound to
};

// An instance inline_sub_graphs left in the graph (PrepGraphOptions::keep_uninlinable).
struct PrepLeftInstance {
  std::string node;
  std::string category;
  std::string reason;
};

struct PrepGraphResult {
  bool kept = false;
  std::string category;  // short class of the reason, for counts ("no PBR output", ...)
  std::string reason;    // why it was dropped, with details (empty when kept)
  int nodes_before = 0;
  int nodes_after = 0;
  std::vector<std::string> outputs;             // canonical usages kept, in node order
  Graph graph;                                  // the prepared graph when kept
  bool needs_functions = false;                 // uses the package's <function> graphs
  std::vector<PrepLeftInstance> left;           // instances not inlined (keep_uninlinable)
  std::vector<PrepLibraryCopy> library_copies;  // missing library copies bound to the catalog
};

// Prepares graph `g` of `pkg`. `loader` may be null when only `?himself` instances occur.
PrepGraphResult prep_graph(const PrepPackage& pkg, const Graph& g, const PrepLoader& loader,
                           const PrepGraphOptions& opts = {});

// Inlines the local sub-graph instances of graph `g` of `pkg` (same package, local files, and
// what `loader` resolves through the package path), recursively, and nothing else: no pruning,
// no checks of outputs or content. `kept` is false, with the category and reason, when an
// instance cannot be inlined exactly.
PrepGraphResult inline_sub_graphs(const PrepPackage& pkg, const Graph& g, const PrepLoader& loader,
                                  const PrepGraphOptions& opts = {});

// Lower-case file-name-safe stem: [a-z0-9_] runs, others collapsed to '_'.
std::string prep_sanitize(std::string_view s);

struct PrepOptions {
  std::vector<std::filesystem::path> inputs;  // .sbs files or folders (searched recursively)
  std::filesystem::path out_dir;
  // Package search path: a dependency on X.sbsar (or on a missing X.sbs) resolves to the one
  // X.sbs under these folders (see sbs/sbs_package_path.h).
  std::vector<std::filesystem::path> package_paths;
  PrepGraphOptions graph;
};

struct PrepEntry {
  std::string file;   // the input file
  std::string graph;  // empty when the file itself could not be read
  bool kept = false;
  std::string category;
  std::string reason;
  int nodes_before = 0, nodes_after = 0;
  std::vector<std::string> outputs;
  std::string output_file;  // name in out_dir when kept
};

struct PrepReport {
  std::vector<PrepEntry> entries;
  int files = 0;
  int kept() const;
  int dropped() const;
};

// Runs the whole preprocessing: writes the kept graphs, DIR/report.json and DIR/report.md.
// Throws UserError for a missing input or an unwritable output folder.
PrepReport run_prep(const PrepOptions& opts);

// The report as JSON text and as Markdown.
std::string prep_report_json(const PrepReport& r);
std::string prep_report_markdown(const PrepReport& r);

}  // namespace mm
