#pragma once
// Writer of Substance Designer packages (.sbs XML) from the graph IR, in the current format
// syntax (`v` attributes, `connections`, `pkg:///` paths). Uids are fresh and deterministic
// (the same package gives the same bytes); dependency uids of the IR are kept. Library nodes get
// their sbs:// dependency added when the package does not list it. Nodes without a GUI position
// (or all nodes, with `relayout`) are placed by a simple left-to-right layered layout.
#include <string>

#include "catalog/catalog.h"
#include "graph/graph.h"

namespace mm {

inline constexpr const char* kSbsWriterFormatVersion = "1.1.0.202401";

struct SbsWriteOptions {
  const Catalog* catalog = nullptr;  // null: Catalog::builtin()
  bool relayout = false;             // ignore the GUI positions of the IR
  // Receives notes: nodes written in the current form of their library graph because their
  // values no longer fit the older form they were read in.
  Diagnostics* notes = nullptr;
};

// Throws UserError (naming graph, node and field) when the IR cannot be written: a connection
// to a missing node or output, a node type that is not in the catalog and has no custom_def.
std::string write_sbs(const Package& package, const SbsWriteOptions& options = {});

// A package of one graph.
std::string write_sbs(const Graph& graph, const SbsWriteOptions& options = {});

}  // namespace mm
