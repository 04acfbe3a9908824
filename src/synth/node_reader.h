#pragma once
// The lenient reader of a model's node definition (docs/synthesis.md, "Repair"): the text a
// model emitted is read once into the IR; parameters the CompactSBS reader refuses are left out
// and reported instead of failing the whole node, so that repair (synth/repair.h) can count
// them as deletions and keep the rest of the node.
#include <optional>
#include <string_view>
#include <vector>

#include "catalog/catalog.h"
#include "core/diagnostic.h"
#include "graph/graph.h"

namespace mm {

struct ModelNode {
  std::optional<Node> node;  // the node read; empty when the text is no node definition
  // The parameters left out, one diagnostic each: field "params.NAME" and the reader's message
  // (a name the node type lacks, a value it cannot read), in the order they were found; also
  // those found before a problem that leaves no node.
  std::vector<Diagnostic> refused;
  std::optional<Diagnostic> error;  // why there is no node (the reader's diagnostic)
};

// Reads one node definition (CompactSBS, as read_compact_node: one list item, with or without
// the leading "- "). Bad input is never thrown: anything but a refused parameter (syntax, an
// unknown type, slot or key, a bad id...) leaves `node` empty and says why in `error`.
ModelNode read_model_node(std::string_view text, const Catalog& catalog = Catalog::builtin());

}  // namespace mm
