#pragma once
// Opening a package the way Designer does, for any program that links the library: read a
// CompactSBS file or an .sbs package (never its dependencies or bitmaps), then make one of its
// graphs ready to execute: local sub-graph instances inlined from the dependencies that graph
// uses (found beside the package, `../` included, then on the package path), the package
// functions it may call, and a loader of the bitmaps it uses. Reads are confined by a
// ReadPolicy where the input is not trusted.
#include <filesystem>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "engine/engine.h"
#include "graph/graph.h"
#include "io/safe_path.h"

namespace mm::app {

struct OpenOptions {
  // Folders searched, by file name, for dependencies not found where the package says
  // (`--package-path`), and for bitmaps whose path names another machine.
  std::vector<std::filesystem::path> package_paths;
  // Unconfined by default (the user's own files, as in Designer); `--sandbox DIR` confines.
  ReadPolicy policy;
};

struct OpenedPackage {
  std::filesystem::path file;
  Package package;
  OpenOptions options;

  bool is_sbs() const;
  // Index of graph `name`; empty: the only graph. Throws UserError naming the file and the
  // graphs it holds.
  size_t pick(const std::string& name) const;
};

// True when the path names an .sbs package (by extension, any case).
bool is_sbs_path(const std::filesystem::path& path);

// Reads `file` (.sbs by extension, otherwise CompactSBS). Throws UserError naming the file; a
// package without graphs is read (functions-only packages exist), callers decide.
OpenedPackage open_package(const std::filesystem::path& file, const OpenOptions& options = {});

// A graph ready for the engine.
struct RunnableGraph {
  Graph graph;
  // Functions its nodes may call: the package's, then those of the dependencies inlined.
  std::vector<FunctionDef> functions;
  // Warnings of the preparation: instances left as they are, and why (their nodes fail when
  // executed, with that reason; the rest of the graph still executes).
  Diagnostics diagnostics;
};

// Prepares graph `index` of `pkg`. Inlining stops past 8 x `max_nodes` nodes (nested utility
// graphs multiply). Never throws for one instance that cannot be inlined: it stays in the graph
// with its reason (NodeDef::unavailable) and a warning.
RunnableGraph runnable_graph(const OpenedPackage& pkg, size_t index, int max_nodes = 4096);

// Sets what an evaluation of `rg` reads from the outside: the bitmap loader (linked resources
// relative to the package, a foreign path looked up by file name under the package folder and
// the package path, a missing one rendered as the missing-resource image with a warning), the
// folder of Text fonts and SVG documents, the read policy, and the functions. `pkg` and `rg`
// must outlive the evaluation.
void bind_sources(EvalOptions& eo, const OpenedPackage& pkg, const RunnableGraph& rg);

// The bitmap loader of bind_sources on its own. The loader returns null for a resource that
// cannot be found (the Bitmap node then warns and draws the missing-resource image) and throws
// UserError for one that is found but refused or unreadable.
ResourceLoader resource_loader(const OpenedPackage& pkg);

}  // namespace mm::app
