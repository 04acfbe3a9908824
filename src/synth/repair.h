#pragma once
// Automatic repair of a generated node before it is rejected (docs/synthesis.md, "Repair"), on
// the IR: parameters the node type does not have (or whose value has the wrong shape) are
// deleted, a colour output feeding a grayscale input gets a Grayscale Conversion node in
// between, a grayscale output feeding a colour input a Gradient Map node (no keys: a
// gray-to-colour copy). The writer prints the result.
#include <string>
#include <vector>

#include "catalog/catalog.h"
#include "graph/graph.h"
#include "graph/validate.h"

namespace mm {

enum class RepairKind { DropParam, GrayConversion, GradientMap };
const char* repair_kind_name(RepairKind k);  // "drop_param", "gray_conversion", "gradient_map"

struct RepairRecord {
  RepairKind kind = RepairKind::DropParam;
  std::string field;          // "params.foo" or "inputs.input1"
  std::string detail;         // why, in words
  std::string inserted_node;  // id of the conversion node (conversions only)
};

struct RepairResult {
  // Conversion nodes to append before `node`, in order (their inputs reference `graph` only).
  std::vector<Node> inserted;
  Node node;  // the repaired node
  std::vector<RepairRecord> records;

  bool repaired_by_deletion() const;
  bool repaired_by_conversion() const;
};

// The DropParam records of the parameters a lenient read left out (ModelNode::refused of
// synth/node_reader.h): deletions made while reading, before repair_node sees the node.
std::vector<RepairRecord> refused_param_records(const std::vector<Diagnostic>& refused);

// Repairs `node`, about to be appended to `graph` (whose resolved types are `types`, from
// infer_types(graph)). Inserted ids are `<node>_<slot>_gray` / `<node>_<slot>_color` (with a
// numeric suffix when taken): deterministic. A node of an unknown type is returned unchanged;
// what cannot be repaired is left for the checks to reject.
RepairResult repair_node(const Graph& graph, const GraphTypes& types, Node node,
                         const Catalog& catalog = Catalog::builtin());

}  // namespace mm
