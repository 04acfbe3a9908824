#pragma once
// Type checking of function graphs: every opcode's operand and result types, with errors that
// name the node (index and opcode) and the slot.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "graph/function_graph.h"
#include "graph/graph.h"

namespace mm {

struct FnTyping {
  // Nodes reachable from the root in evaluation order (operands before users, operands visited
  // in canonical slot order; each node once).
  std::vector<int> order;
  // Result type per node (reachable nodes; others keep their declared type).
  std::vector<ValueType> types;
  // Expected type of every operand slot an opcode reads, connected or not, per node. An
  // unconnected slot evaluates to the zero of this type (or the callee's default for instance).
  std::vector<std::map<std::string, ValueType>> slot_types;
};

// Checks the graph; throws UserError ("function node 3 (add), slot 'b': ...") on the first
// problem: cycles, dangling references, unknown opcodes, operand types, malformed data.
// `functions`: package functions that `instance` nodes may call (null: library functions only).
FnTyping typecheck_function(const FunctionGraph& g,
                            const std::vector<FunctionDef>* functions = nullptr);

// The callee name of an instance path: "pkg:///Functions/Math/oneminus?dependency=1" ->
// "oneminus".
std::string instance_callee_name(std::string_view path);
// The package function an instance path calls: the function of that identifier (folders
// included, "functions/f"), else the one whose last path component is the callee name, unless
// it is in a folder and a library function has that name (null: the library function). Throws
// UserError when several functions match by the last name only.
const FunctionDef* find_package_function(const std::vector<FunctionDef>& fns,
                                         std::string_view path);
// Library functions of sbs://functions.sbs that multimat implements natively (Pi, oneminus...).
bool is_library_function(std::string_view name);
// switch_float<N>_<K>_inputs of the function library: (N components, K values), else nullopt.
std::optional<std::pair<int, int>> library_switch(std::string_view name);

}  // namespace mm
