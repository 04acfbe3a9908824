#pragma once
// Helpers shared by the subcommands: reporting diagnostics in the one CLI format, loading a
// graph file, progress on terminals.
#include <filesystem>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "engine/engine.h"
#include "graph/graph.h"

namespace mm::cli {

// "multimat: error: FILE: graph G: node N: field F: reason" (and "multimat: warning: ...").
std::string format_diagnostic(const Diagnostic& d);
void print_diagnostic(const Diagnostic& d);
// Prints all; returns the number of errors.
int print_diagnostics(const Diagnostics& ds);

// A graph read from a CompactSBS file, with the package it came from (resources, functions).
struct LoadedGraph {
  Package package;
  size_t index = 0;
  const Graph& graph() const { return package.graphs[index]; }
};

// Reads a CompactSBS file (or a Substance .sbs package, by extension) and picks graph `name`
// (empty: the only graph). Throws UserError naming the file. `package_paths` (--package-path)
// are search paths of the .sbs reader: dependency and resource paths may lead there.
LoadedGraph load_graph(const std::filesystem::path& path, const std::string& name = {},
                       const std::vector<std::string>& package_paths = {});
// Reads the whole file (index 0; no check of how many graphs it holds).
LoadedGraph load_package(const std::filesystem::path& path,
                         const std::vector<std::string>& package_paths = {});
// Inlines the local sub-graph instances of every graph of an .sbs package `loaded` read from
// `path` (the package's own graphs, local .sbs files and, through `package_paths`, the source
// X.sbs of a dependency on X.sbsar), as prep and coverage do; the functions of the packages
// inlined join the package's. Nothing happens for a CompactSBS file. `only`: that graph only
// (empty: all). Throws UserError naming the graph when an instance cannot be inlined.
void inline_local_sub_graphs(LoadedGraph& loaded, const std::filesystem::path& path,
                             const std::vector<std::string>& package_paths,
                             const std::string& only = {});
// Selects graph `name` (empty: the only graph) in `loaded`; throws UserError naming `file`.
void pick_graph(LoadedGraph& loaded, const std::string& name, const std::string& file);

// Loader for bitmap resources of a graph: `pkg:///id?...` names a package resource (its linked
// file), anything else is a file path. Either resolves relative to the graph file's folder and
// may not escape it.
ResourceLoader make_resource_loader(const std::filesystem::path& graph_file, const Package& pkg);

// Validates `g` and prints every diagnostic (naming `file` where a diagnostic has none); true
// when there are errors, i.e. the command should stop with kExitBadInput.
bool report_validation_errors(const Graph& g, const std::string& file);

// log2 of a power-of-two size (the smallest k with 2^k >= n).
int log2_ceil(int n);

// Progress lines go to stderr only when it is a terminal (and not --quiet).
bool progress_enabled(bool quiet);
void progress(bool enabled, const std::string& line);

}  // namespace mm::cli
