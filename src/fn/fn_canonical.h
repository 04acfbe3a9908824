#pragma once
// The canonical node order of function graphs. Node order carries no meaning in Substance; the
// IR keeps the one the CompactSBS text form produces when parsed (bindings in order, each
// expression's operands before it, operands in text order), so that format_function /
// parse_function is the identity on every graph a reader produces.
#include <string>
#include <utility>
#include <vector>

#include "graph/function_graph.h"

namespace mm {

// Operands of `n` in the order the text form writes them: the longest present prefix of the
// opcode's positional slots, then the other slots by name.
std::vector<std::pair<std::string, int>> fn_inputs_in_text_order(const FnNode& n);
// How many of those operands are written positionally.
size_t fn_positional_count(const FnNode& n);

// The text form's layout of a graph: `order` is a depth-first finishing order over all nodes
// (operands in text order, started from each node in index order); `bound[i]` tells whether node
// i gets a binding (used more than once, unused, or too deep to inline). Throws UserError (no
// node/field; callers add them) on a cycle, a bad operand index or a bad root.
struct FnTextLayout {
  std::vector<int> order;
  std::vector<bool> bound;
};
FnTextLayout fn_text_layout(const FunctionGraph& g);

// Renumbers the nodes of `g` into the canonical order (same structure, same root node).
// Idempotent; throws like fn_text_layout.
void canonicalize_function(FunctionGraph& g);
bool is_canonical_function(const FunctionGraph& g);

}  // namespace mm
