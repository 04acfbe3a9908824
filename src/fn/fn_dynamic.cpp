#include "fn/fn_dynamic.h"

#include <cmath>
#include <set>

#include "core/diagnostic.h"
#include "fn/fn_ops.h"
#include "fn/fn_program.h"
#include "fn/fn_text.h"

namespace mm {

FnLookup exposed_param_lookup(const Graph* graph, const std::map<std::string, Value>* values) {
  return [graph, values](std::string_view name) -> std::optional<Value> {
    std::string key(name);
    if (values)
      if (auto it = values->find(key); it != values->end()) return it->second;
    if (graph)
      if (const GraphParam* p = graph->find_param(name)) return p->default_value;
    return std::nullopt;
  };
}

FnLookup builtin_lookup(Int2 size_log2, int tiling, uint32_t seed, FnLookup fallback) {
  return [=](std::string_view name) -> std::optional<Value> {
    if (name == "$size")
      return Float2{std::ldexp(1.f, size_log2[0]), std::ldexp(1.f, size_log2[1])};
    if (name == "$sizelog2") return Float2{float(size_log2[0]), float(size_log2[1])};
    if (name == "$tiling") return int32_t(tiling);
    if (name == "$normalformat") return int32_t(0);  // no host normal format: DirectX
    if (name == "$time") return 0.f;                 // Designer's value; players animate it
    if (name == "$randomseed") return int32_t(seed);
    if (name == "$pixelratio") return int32_t(1);
    return fallback ? fallback(name) : std::nullopt;
  };
}

FunctionGraph specialize_function(const FunctionGraph& g, const FnLookup& lookup) {
  FunctionGraph r = g;
  std::set<std::string> set_names;
  for (const FnNode& n : g.nodes)
    if (n.op == "set")
      if (auto it = n.data.find("set"); it != n.data.end())
        if (auto* s = std::get_if<std::string>(&it->second)) set_names.insert(*s);
  static const std::map<std::string, std::string> const_of = {
      {"get_float1", "const_float1"}, {"get_float2", "const_float2"},
      {"get_float3", "const_float3"}, {"get_float4", "const_float4"},
      {"get_integer1", "const_int1"}, {"get_integer2", "const_int2"},
      {"get_integer3", "const_int3"}, {"get_integer4", "const_int4"},
      {"get_bool", "const_bool"}};
  for (FnNode& n : r.nodes) {
    auto c = const_of.find(n.op);
    if (c == const_of.end() || !n.inputs.empty() || implied_result_type(n.op, {}) != n.type)
      continue;
    auto it = n.data.find(n.op);
    if (it == n.data.end()) continue;
    const std::string* name = std::get_if<std::string>(&it->second);
    if (!name || name->empty() || (*name)[0] == '$' || set_names.count(*name)) continue;
    std::optional<Value> v = lookup(*name);
    if (!v) continue;
    ValueType want = n.type;  // the get's type (the type checker insists they agree)
    std::optional<Value> cv = type_of(*v) == want ? v : convert_value(*v, want);
    if (!cv || type_of(*cv) != want || component_count(type_of(*v)) != component_count(want))
      continue;  // left for the compiler to report
    n.op = c->second;
    n.data.clear();
    n.data[n.op] = *cv;
  }
  return r;
}

Value resolve_dynamic_param(const FunctionGraph& fn, ValueType type, const DynamicContext& ctx) {
  FnLookup exposed = exposed_param_lookup(&ctx.graph, ctx.params);
  // The node's connected value inputs ("#name") first, then the graph's exposed parameters.
  FnLookup params = [&](std::string_view name) -> std::optional<Value> {
    if (ctx.node_values)
      if (auto it = ctx.node_values->find(std::string(name)); it != ctx.node_values->end())
        return it->second;
    return exposed(name);
  };
  if (type == ValueType::String) {
    bool returns_string = fn.root >= 0 && fn.root < int(fn.nodes.size()) &&
                          fn.nodes[fn.root].type == ValueType::String;
    if (!returns_string) return format_function(specialize_function(fn, params));
  }
  FnEnv env;
  env.lookup = builtin_lookup(ctx.size_log2, 3, ctx.seed, params);
  env.seed = ctx.seed;
  env.functions = ctx.functions;
  env.undefined_vars = ctx.warnings;
  FnProgram p = compile_function(fn, env);
  Value v = p.evaluate_once();
  if (type_of(v) == type) return v;
  if (component_count(type_of(v)) == component_count(type))
    if (auto c = convert_value(v, type)) return *c;
  throw UserError("", "",
                  "function returns " + std::string(type_name(type_of(v))) +
                      " but the parameter is " + std::string(type_name(type)));
}

}  // namespace mm
