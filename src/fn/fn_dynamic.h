#pragma once
// Dynamic parameters: function graphs as parameter values. Installs the engine's dynamic
// resolver (from a static initializer, so every binary linking the library has it).
//
// A parameter of a value type gets the function's value, evaluated once (no $pos) with the
// graph's exposed parameter values. A string-typed parameter whose function does not return a
// string (the pixel processor's `perpixel`, the value processor's `function`) gets the function
// itself as text, with the exposed parameters it reads replaced by their values: the node
// compiles it, and the text in the node's cache key changes exactly when a value it reads does.
#include <functional>
#include <optional>
#include <string_view>

#include "engine/engine.h"
#include "graph/function_graph.h"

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

// The resolver installed into the engine.
Value resolve_dynamic_param(const FunctionGraph& fn, ValueType type, const DynamicContext& ctx);

}  // namespace mm
