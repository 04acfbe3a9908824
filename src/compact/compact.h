#pragma once
// CompactSBS: the compact YAML form of a Substance graph that models read and write (see
// docs/compactsbs.md). Nodes in topological order, one YAML list item each; defaults elided;
// deterministic bytes. A single node definition reads and writes on its own.
#include <string>
#include <string_view>

#include "catalog/catalog.h"
#include "graph/graph.h"

namespace mm {

// Readers throw UserError naming the file (with a line number), graph, node and field.
Graph read_compact_graph(std::string_view text, const Catalog& catalog = Catalog::builtin(),
                         const std::string& file_for_errors = {});
// A file with several graphs (and the package's dependencies); a single-graph file reads as a
// package of one graph.
Package read_compact_package(std::string_view text, const Catalog& catalog = Catalog::builtin(),
                             const std::string& file_for_errors = {});
// One node definition (one list item, with or without the leading "- ").
Node read_compact_node(std::string_view text, const Catalog& catalog = Catalog::builtin());

std::string write_compact_graph(const Graph& g, const Catalog& catalog = Catalog::builtin());
std::string write_compact_package(const Package& p, const Catalog& catalog = Catalog::builtin());
// One node as one line "- {...}\n" (the unit a model emits).
std::string write_compact_node(const Node& n, const Catalog& catalog = Catalog::builtin());

}  // namespace mm
