#include "sbs/sbs_versions.h"

#include <cmath>

#include "fn/fn_ops.h"

namespace mm {

namespace {

int push(FunctionGraph& g, FnNode n) {
  g.nodes.push_back(std::move(n));
  return static_cast<int>(g.nodes.size()) - 1;
}

int constant(FunctionGraph& g, ValueType t, const Value& v) {
  FnNode c;
  c.op = std::string(const_opcode(t));
  c.type = t;
  c.data[c.op] = v;
  return push(g, std::move(c));
}

int binary(FunctionGraph& g, const char* op, ValueType t, int a, int b) {
  FnNode n;
  n.op = op;
  n.type = t;
  n.inputs["a"] = a;
  n.inputs["b"] = b;
  return push(g, std::move(n));
}

// A constant of type `t` with every component `x`.
std::optional<Value> splat(ValueType t, double x) {
  const float f = static_cast<float>(x);
  if (is_int_type(t)) {
    if (x != std::round(x)) return std::nullopt;
    const int32_t i = static_cast<int32_t>(x);
    return convert_value(Int4{i, i, i, i}, t);
  }
  return convert_value(Float4{f, f, f, f}, t);
}

// Appends the wrapper of `root` to `g`; false when the mapping has none.
bool wrap(const ParamMapping& m, const ParamDef& cur, FunctionGraph& g, int root) {
  if (m.component >= 0 || m.splat) return false;
  const ValueType t = g.nodes[root].type;
  if (!m.enum_map.empty()) {
    // ifelse(x == f0, c0, ifelse(x == f1, c1, ... x)): values the form does not map pass.
    if (t != ValueType::Int) return false;
    int result = root;
    for (auto it = m.enum_map.rbegin(); it != m.enum_map.rend(); ++it) {
      auto stored = cur.enum_value(it->second);
      if (!stored) return false;
      const int fv = constant(g, ValueType::Int, int32_t{it->first});
      FnNode eq;
      eq.op = "eq";
      eq.type = ValueType::Bool;
      eq.inputs["a"] = root;
      eq.inputs["b"] = fv;
      const int cond = push(g, std::move(eq));
      const int cv = constant(g, ValueType::Int, int32_t{*stored});
      FnNode sel;
      sel.op = "ifelse";
      sel.type = ValueType::Int;
      sel.inputs["condition"] = cond;
      sel.inputs["ifpath"] = cv;
      sel.inputs["elsepath"] = result;
      result = push(g, std::move(sel));
    }
    g.root = result;
    return true;
  }
  if (m.scale == 1 && m.offset == 0) return false;
  if (component_count(t) == 0) return false;
  int x = root;
  if (m.scale != 1) {
    auto s = splat(t, m.scale);
    if (!s) return false;
    x = binary(g, "mul", t, x, constant(g, t, *s));
  }
  if (m.offset != 0) {
    auto o = splat(t, m.offset);
    if (!o) return false;
    x = binary(g, "add", t, x, constant(g, t, *o));
  }
  g.root = x;
  return true;
}

}  // namespace

std::shared_ptr<const FunctionGraph> function_from_file(const ParamMapping& m, const ParamDef& cur,
                                                        const FunctionGraph& f) {
  if (m.identity()) return std::make_shared<const FunctionGraph>(f);
  if (f.root < 0 || f.root >= static_cast<int>(f.nodes.size())) return nullptr;
  FunctionGraph g = f;
  if (!wrap(m, cur, g, f.root)) return nullptr;
  return std::make_shared<const FunctionGraph>(std::move(g));
}

std::shared_ptr<const FunctionGraph> function_to_file(const ParamMapping& m, const ParamDef& cur,
                                                      const FunctionGraph& f) {
  if (m.identity()) return std::make_shared<const FunctionGraph>(f);
  if (f.root < 0 || f.root >= static_cast<int>(f.nodes.size())) return nullptr;
  const int n = static_cast<int>(f.nodes.size());
  const int most = 3 * static_cast<int>(m.enum_map.size()) + 4;  // nodes a wrapper appends
  for (int inner_size = n - 1; inner_size >= 1 && inner_size >= n - most; --inner_size) {
    // The wrapper's first node reads the inner root: find it among the appended nodes.
    const FnNode& first = f.nodes[inner_size];
    int inner_root = -1;
    if (first.op.rfind("const_", 0) == 0 && inner_size + 1 < static_cast<int>(f.nodes.size())) {
      const FnNode& next = f.nodes[inner_size + 1];
      auto a = next.inputs.find("a");
      if (a != next.inputs.end()) inner_root = a->second;
    }
    if (inner_root < 0 || inner_root >= inner_size) continue;
    FunctionGraph inner;
    inner.nodes.assign(f.nodes.begin(), f.nodes.begin() + inner_size);
    inner.root = inner_root;
    FunctionGraph again = inner;
    if (wrap(m, cur, again, inner_root) && again == f)
      return std::make_shared<const FunctionGraph>(std::move(inner));
  }
  return nullptr;
}

}  // namespace mm
