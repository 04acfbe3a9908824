#pragma once
// Dynamic parameters: function graphs as parameter values (the engine resolves a node's
// dynamic parameters with resolve_dynamic_param).
//
// A parameter of a value type gets the function's value, evaluated once (no $pos) with the
// graph's exposed parameter values. A string-typed parameter whose function does not return a
// string (the pixel processor's `perpixel`, the value processor's `function`) gets the function
// itself as text, with the exposed parameters it reads replaced by their values: the node
// compiles it, and the text in the node's cache key changes exactly when a value it reads does.
#include <functional>
#include <optional>
#include <string_view>

#include <map>
#include <string>
#include <vector>

#include "graph/function_graph.h"
#include "graph/graph.h"

namespace mm {

using FnLookup = std::function<std::optional<Value>(std::string_view name)>;

// Exposed parameters: the evaluation's value, else the graph's default; nullopt otherwise.
FnLookup exposed_param_lookup(const Graph* graph, const std::map<std::string, Value>* values);

// Node built-ins ($size, $sizelog2, $tiling, $normalformat, $time, $randomseed, $pixelratio)
// for a node of size 2^size_log2, then `fallback`.
FnLookup builtin_lookup(Int2 size_log2, int tiling, uint32_t seed, FnLookup fallback);

// Replaces get_* reads of names that `lookup` knows (and that no `set` node writes) by
// constants of the read type. $-built-ins are kept.
FunctionGraph specialize_function(const FunctionGraph& g, const FnLookup& lookup);

// What a dynamic parameter of one node may read.
struct DynamicContext {
  const Graph& graph;
  const std::map<std::string, Value>* params = nullptr;  // exposed parameter values bound
  // Function graphs of the package the graph comes from, callable by `instance`.
  const std::vector<FunctionDef>* functions = nullptr;
  Int2 size_log2{9, 9};
  uint32_t seed = 0;
  // Values of the node's connected value inputs ("#name"), read by its functions as variables.
  const std::map<std::string, Value>* node_values = nullptr;
  // Receives warnings of the resolution (e.g. a variable the graph does not define, read as 0).
  std::vector<std::string>* warnings = nullptr;
};

// The value of dynamic parameter `fn` of type `type`. Throws UserError for a function that does
// not type-check or evaluate.
Value resolve_dynamic_param(const FunctionGraph& fn, ValueType type, const DynamicContext& ctx);

}  // namespace mm
