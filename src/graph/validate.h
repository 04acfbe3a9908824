#pragma once
// Static checks of a graph against the catalog. Every problem is collected and returned at once
// (never thrown one at a time), each naming the graph, node and field.
#include <vector>

#include "catalog/catalog.h"
#include "core/diagnostic.h"
#include "graph/graph.h"

namespace mm {

// Resolved gray/color type of every output of every node (index = node index); an entry is
// empty for nodes whose type is unknown.
struct GraphTypes {
  std::vector<std::vector<PortType>> outputs;
  std::vector<PortType> mode;  // the node's variant mode (Gray or Color)
};

struct ValidateOptions {
  bool require_outputs = true;  // a graph with no output node is an error
};

// All diagnostics (errors and warnings) of `g`; fills `types` when given.
Diagnostics validate(const Graph& g, const Catalog& catalog, GraphTypes* types = nullptr,
                     const ValidateOptions& opts = {});

// Checks one parameter value against its definition; appends diagnostics (without graph/node).
void check_param_value(const ParamDef& def, const Value& v, Diagnostics& out);

// Resolved output types only (no diagnostics); used by engine, repair and prompts.
GraphTypes infer_types(const Graph& g, const Catalog& catalog);

}  // namespace mm
