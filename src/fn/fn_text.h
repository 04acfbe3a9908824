#pragma once
// The CompactSBS text form of function graphs (see docs/function_graphs.md): readable
// expressions that round-trip exactly to the FunctionGraph structure.
#include <string>
#include <string_view>

#include "graph/function_graph.h"

namespace mm {

std::string format_function(const FunctionGraph& fn);
// Throws UserError (field empty; the caller adds node/field) with the column of the problem.
FunctionGraph parse_function(std::string_view text);

}  // namespace mm
