#include "fn/fn_typecheck.h"

#include "core/diagnostic.h"
#include "fn/fn_ops.h"
#include "graph/function_graph.h"

namespace mm {

namespace {

ValueType fvec(int n) {
  return static_cast<ValueType>(int(ValueType::Float) + n - 1);
}
ValueType ivec(int n) {
  return n == 1 ? ValueType::Int : static_cast<ValueType>(int(ValueType::Int) + n - 1);
}
bool numeric(ValueType t) {
  return is_float_type(t) || is_int_type(t);
}
std::string tn(ValueType t) {
  return std::string(type_name(t));
}

// Slots in evaluation order: the canonical order of the opcode, then any others by name.
std::vector<std::pair<std::string, int>> ordered_inputs(const FnNode& n) {
  std::vector<std::pair<std::string, int>> r;
  const FnOpInfo* info = find_fn_op(n.op);
  if (info)
    for (auto s : info->slots)
      if (auto it = n.inputs.find(std::string(s)); it != n.inputs.end()) r.push_back(*it);
  for (const auto& kv : n.inputs) {
    bool listed = false;
    if (info)
      for (auto s : info->slots) listed |= (s == kv.first);
    if (!listed) r.push_back(kv);
  }
  return r;
}

class Checker {
 public:
  Checker(const FunctionGraph& g, const std::vector<FunctionDef>* fns) : g_(g), fns_(fns) {}

  FnTyping run() {
    const int n = int(g_.nodes.size());
    FnTyping t;
    t.types.resize(n);
    t.slot_types.resize(n);
    for (int i = 0; i < n; ++i) t.types[i] = g_.nodes[i].type;
    if (g_.root < 0 || g_.root >= n)
      throw UserError("", "", "function has no result node (root " + std::to_string(g_.root) + ")");
    // Iterative post-order from the root (deep graphs must not exhaust the stack).
    std::vector<uint8_t> state(n, 0);
    std::vector<std::pair<int, size_t>> stack{{g_.root, 0}};
    std::vector<std::vector<std::pair<std::string, int>>> ins(n);
    ins[g_.root] = ordered_inputs(g_.nodes[g_.root]);
    state[g_.root] = 1;
    while (!stack.empty()) {
      auto& [node, k] = stack.back();
      if (k < ins[node].size()) {
        const auto& [slot, src] = ins[node][k++];
        if (src < 0 || src >= n)
          fail(node, slot, "refers to node " + std::to_string(src) + ", which does not exist");
        if (state[src] == 1)
          fail(node, slot, "forms a cycle (node " + std::to_string(src) + " depends on itself)");
        if (state[src] == 0) {
          state[src] = 1;
          ins[src] = ordered_inputs(g_.nodes[src]);
          stack.push_back({src, 0});
        }
      } else {
        int i = node;
        stack.pop_back();
        state[i] = 2;
        t.order.push_back(i);
        check(i, t);
      }
    }
    return t;
  }

 private:
  [[noreturn]] void fail(int i, const std::string& slot, const std::string& msg) const {
    std::string where = "function node " + std::to_string(i) + " (" + g_.nodes[i].op + ")";
    if (!slot.empty()) where += ", slot '" + slot + "'";
    throw UserError("", "", where + ": " + msg);
  }

  void check(int i, FnTyping& t) { check_node(i, g_.nodes[i], t); }

  void check_node(int i, const FnNode& n, FnTyping& t) {
    auto& slots = t.slot_types[i];
    auto in = [&](const char* s) -> std::optional<ValueType> {
      auto it = n.inputs.find(s);
      if (it == n.inputs.end()) return std::nullopt;
      return t.types[it->second];
    };
    // Requires slot s to have type `want` (unconnected: zero of that type).
    auto need = [&](const char* s, ValueType want) {
      auto got = in(s);
      if (got && *got != want) fail(i, s, "expected " + tn(want) + ", got " + tn(*got));
      slots[s] = want;
    };
    // Slots that share one type satisfying `ok`; returns it.
    auto same = [&](std::initializer_list<const char*> ss, auto ok, const char* what) {
      std::optional<ValueType> ty;
      const char* first = nullptr;
      for (const char* s : ss)
        if (auto got = in(s)) {
          if (!ty) {
            ty = got;
            first = s;
            if (!ok(*ty)) fail(i, s, "expected " + std::string(what) + ", got " + tn(*ty));
          } else if (*got != *ty) {
            fail(i, s, "expected " + tn(*ty) + " like slot '" + first + "', got " + tn(*got));
          }
        }
      if (!ty) fail(i, "", "no operand connected (slots " + join(ss) + ")");
      for (const char* s : ss) slots[s] = *ty;
      return *ty;
    };
    auto result = [&](ValueType r) {
      // A raw type mask (e.g. 118772 "any" on instance nodes) defers to the computed type.
      if (n.type != r && !n.data.count(kFnRawTypeKey))
        fail(i, "", "declares result type " + tn(n.type) + " but computes " + tn(r));
      t.types[i] = r;
    };
    auto data_int = [&](int deflt) -> int {
      auto it = n.data.find(n.op);
      if (it == n.data.end()) return deflt;
      if (auto* v = std::get_if<int32_t>(&it->second)) return *v;
      fail(i, "", "data '" + n.op + "' must be an int, got " + tn(type_of(it->second)));
    };
    auto any_float = [](ValueType x) { return is_float_type(x); };
    auto any_int = [](ValueType x) { return is_int_type(x); };
    auto any_num = [](ValueType x) { return numeric(x); };
    auto any = [](ValueType) { return true; };
    auto scalar = [](ValueType x) {
      return x == ValueType::Float || x == ValueType::Int || x == ValueType::Bool;
    };
    const std::string& op = n.op;
    using VT = ValueType;

    if (op == "add" || op == "sub" || op == "mul" || op == "div" || op == "mod" || op == "min" ||
        op == "max")
      return result(same({"a", "b"}, any_num, "an int or float type"));
    if (op == "neg" || op == "abs") return result(same({"a"}, any_num, "an int or float type"));
    if (op == "floor" || op == "ceil" || op == "sqrt" || op == "exp" || op == "log" ||
        op == "log2" || op == "sin" || op == "cos" || op == "tan" || op == "pow2")
      return result(same({"a"}, any_float, "a float type"));
    if (op == "dot") {
      same({"a", "b"}, any_float, "a float type");
      return result(VT::Float);
    }
    if (op == "lerp") {
      VT ty = same({"a", "b"}, any_float, "a float type");
      auto x = in("x");
      if (x && *x != ty && *x != VT::Float)
        fail(i, "x", "expected float or " + tn(ty) + ", got " + tn(*x));
      slots["x"] = x ? *x : VT::Float;
      return result(ty);
    }
    if (op == "mulscalar") {
      VT ty = same({"a"}, any_float, "a float type");
      need("scalar", VT::Float);
      return result(ty);
    }
    if (op == "eq" || op == "noteq") {
      same({"a", "b"}, scalar, "float, int or bool");
      return result(VT::Bool);
    }
    if (op == "gt" || op == "gteq" || op == "lr" || op == "lreq") {
      same(
          {"a", "b"}, [](VT x) { return x == VT::Float || x == VT::Int; }, "float or int");
      return result(VT::Bool);
    }
    if (op == "and" || op == "or") {
      need("a", VT::Bool);
      need("b", VT::Bool);
      return result(VT::Bool);
    }
    if (op == "not") {
      need("a", VT::Bool);
      return result(VT::Bool);
    }
    if (op == "ifelse") {
      need("condition", VT::Bool);
      return result(same({"ifpath", "elsepath"}, any, "a value"));
    }
    if (op == "sequence") {
      if (auto s = in("seqin")) slots["seqin"] = *s;
      return result(same({"seqlast"}, any, "a value"));
    }
    if (op == "passthrough") return result(same({"input"}, any, "a value"));
    if (op == "set") {
      auto it = n.data.find("set");
      if (it == n.data.end() || !std::holds_alternative<std::string>(it->second))
        fail(i, "", "data 'set' must be the variable name (a string)");
      return result(same({"value"}, any, "a value"));
    }
    for (int k = 1; k <= 4; ++k) {
      std::string ks = std::to_string(k);
      bool fs = op == "swizzle" + ks, is = op == "iswizzle" + ks;
      if (fs || is) {
        VT ty = same(
            {"vector"},
            is ? +[](VT x) { return is_int_type(x); } : +[](VT x) { return is_float_type(x); },
            is ? "an int type" : "a float type");
        auto it = n.data.find(op);
        std::vector<int> idx;
        if (it == n.data.end()) {
          for (int c = 0; c < k; ++c) idx.push_back(k == 1 ? 0 : c);
        } else {
          const Value& v = it->second;
          if (component_count(type_of(v)) != k || !(is_int_type(type_of(v))))
            fail(i, "",
                 "data '" + op + "' must be " + tn(ivec(k)) + " component indices, got " +
                     tn(type_of(v)));
          for (int c = 0; c < k; ++c) idx.push_back(int(component(v, c)));
        }
        // Substance keeps every vector in a 4-lane register: an index past the input's width
        // (the corpus swizzles z/w of a float2 $pos) reads a zero lane [uncertain: the
        // engine's behaviour is not documented]. Only indices outside x..w are refused.
        for (int c : idx)
          if (c < 0 || c > 3)
            fail(i, "vector",
                 "component index " + std::to_string(c) + " is outside " + tn(ty) +
                     " (indices are 0..3)");
        return result(is ? ivec(k) : fvec(k));
      }
      if (k >= 2 && (op == "vector" + ks || op == "ivector" + ks)) {
        bool iv = op[0] == 'i';
        auto a = in("componentsin"), b = in("componentslast");
        auto ok = [&](VT x) { return iv ? is_int_type(x) : is_float_type(x); };
        if (a && !ok(*a))
          fail(i, "componentsin",
               std::string("expected ") + (iv ? "an int" : "a float") + " type, got " + tn(*a));
        if (b && !ok(*b))
          fail(i, "componentslast",
               std::string("expected ") + (iv ? "an int" : "a float") + " type, got " + tn(*b));
        int wa = a ? component_count(*a) : 0, wb = b ? component_count(*b) : 0;
        // An unconnected side fills the remaining components with zeros.
        if (!a) wa = k - wb;
        if (!b) wb = k - wa;
        if (wa < 1 || wb < 1 || wa + wb != k)
          fail(i, "",
               "operand widths " + std::to_string(wa) + " + " + std::to_string(wb) +
                   " do not make " + std::to_string(k) + " components");
        slots["componentsin"] = iv ? ivec(wa) : fvec(wa);
        slots["componentslast"] = iv ? ivec(wb) : fvec(wb);
        return result(iv ? ivec(k) : fvec(k));
      }
      if (op == (k == 1 ? std::string("tofloat") : "tofloat" + ks)) {
        need("value", ivec(k));
        return result(fvec(k));
      }
      if (op == "toint" + ks) {
        need("value", fvec(k));
        return result(ivec(k));
      }
      if (op == "const_float" + ks || op == "const_int" + ks) {
        VT ty = op[6] == 'f' ? fvec(k) : ivec(k);
        if (auto it = n.data.find(op); it != n.data.end() && type_of(it->second) != ty)
          fail(i, "", "constant must be " + tn(ty) + ", got " + tn(type_of(it->second)));
        return result(ty);
      }
      if (op == "get_float" + ks || op == "get_integer" + ks) return get(i, op, t);
    }
    if (op == "const_bool") {
      if (auto it = n.data.find(op); it != n.data.end() && type_of(it->second) != VT::Bool)
        fail(i, "", "constant must be bool, got " + tn(type_of(it->second)));
      return result(VT::Bool);
    }
    if (op == "get_bool" || op == "get_string") return get(i, op, t);
    if (op == "rand") {
      need("a", VT::Float);
      return result(VT::Float);
    }
    if (op == "atan2") {
      need("a", VT::Float2);
      return result(VT::Float);
    }
    if (op == "cartesian") {
      need("theta", VT::Float);
      need("rho", VT::Float);
      return result(VT::Float2);
    }
    if (op == "samplelum" || op == "samplecol") {
      need("pos", VT::Float2);
      auto it = n.data.find(op);
      if (it != n.data.end()) {
        const Int2* v = std::get_if<Int2>(&it->second);
        if (!v) fail(i, "", "data '" + op + "' must be int2 (input index, filtering mode)");
        if ((*v)[0] < 0 || (*v)[0] > 255)
          fail(i, "", "input index " + std::to_string((*v)[0]) + " is out of range");
        if ((*v)[1] < 0 || (*v)[1] > 3)
          fail(i, "", "sampling mode " + std::to_string((*v)[1]) + " is not 0..3");
      }
      return result(op == "samplelum" ? VT::Float : VT::Float4);
    }
    if (op == "instance") return instance(i, n, t);
    if (check_library(op, i, t, need, same, result)) return;
    (void)data_int;
    (void)any_int;
    fail(i, "", "unknown opcode '" + op + "'");
  }

  // Library functions (sbs://functions.sbs), by name; slots as in the reference.
  template <typename Need, typename Same, typename Result>
  bool check_library(const std::string& op, int i, FnTyping& t, Need& need, Same& same,
                     Result& result) {
    using VT = ValueType;
    if (op == "Pi" || op == "2Pi") return result(VT::Float), true;
    if (op == "rotate_vec2")
      return need("vec2", VT::Float2), need("angle", VT::Float), need("pivot", VT::Float2),
             result(VT::Float2), true;
    if (op == "[-1_1]_to_[0_1]") return need("Input", VT::Float), result(VT::Float), true;
    if (op == "Degrees_to_Turn") return need("input", VT::Float), result(VT::Float), true;
    if (op == "deg_to_rad") return need("deg", VT::Float), result(VT::Float), true;
    if (op == "oneminus") return need("x", VT::Float), result(VT::Float), true;
    if (op == "[0_1]_to_[1_0]") return need("Input", VT::Float), result(VT::Float), true;
    if (op == "booleanToFloat1") return need("Boolean", VT::Bool), result(VT::Float), true;
    if (op == "Equality_Boolean")
      return need("A", VT::Bool), need("B", VT::Bool), result(VT::Bool), true;
    if (op == "ParityTest") return need("Input", VT::Float), result(VT::Bool), true;
    if (op == "EvenCount" || op == "OddCount")
      return need("Input", VT::Float), result(VT::Float), true;
    if (op == "RotationMatrix") return need("RotationW", VT::Float), result(VT::Float4), true;
    if (op == "ScaleMatrix") return need("ScaleUV", VT::Float2), result(VT::Float4), true;
    if (op == "rotate_position")
      return need("position", VT::Float2), need("angle", VT::Float), result(VT::Float2), true;
    if (op == "directionToNormal")
      return need("Direction", VT::Float), need("slopeAngle", VT::Float), need("yUp", VT::Bool),
             result(VT::Float4), true;
    if (op == "GlobalRandom")
      return need("Input", VT::Float), need("Seed", VT::Float), result(VT::Float), true;
    if (op == "clamp")
      return need("input", VT::Float), need("min", VT::Float), need("max", VT::Float),
             result(VT::Float), true;
    if (op == "merge_float3")
      return need("x", VT::Float), need("y", VT::Float), need("z", VT::Float), result(VT::Float3),
             true;
    if (op == "merge_float4")
      return need("x", VT::Float), need("y", VT::Float), need("z", VT::Float), need("w", VT::Float),
             result(VT::Float4), true;
    if (op == "matrix_invert") return need("matrix22", VT::Float4), result(VT::Float4), true;
    if (op == "divide_float2")
      return need("input", VT::Float2), need("scalar", VT::Float), result(VT::Float2), true;
    if (op == "Equality_Float4")
      return need("A", VT::Float4), need("B", VT::Float4), result(VT::Bool), true;
    if (op == "TileMatrix") return need("tiles_xy", VT::Float2), result(VT::Float4), true;
    if (op == "temperature_to_rgb") return need("temperature", VT::Float), result(VT::Float3), true;
    if (op == "RGBtoHSV") return need("rgb", VT::Float3), result(VT::Float3), true;
    if (op == "HSVtoRGB") return need("hsv", VT::Float3), result(VT::Float3), true;
    if (auto sw = library_switch(op)) {
      VT ty = sw->first == 1   ? VT::Float
              : sw->first == 2 ? VT::Float2
              : sw->first == 3 ? VT::Float3
                               : VT::Float4;
      need("input_selection", VT::Int);
      for (int k = 1; k <= sw->second; ++k) {
        std::string slot = "value_" + std::to_string(k);
        need(slot.c_str(), ty);
      }
      result(ty);
      return true;
    }
    if (op == "Discrete_[A,B]") {
      VT ty = same(
          {"A", "B"}, [](VT x) { return is_float_type(x); }, "a float type");
      need("Probability", VT::Float);
      result(ty);
      return true;
    }
    (void)t;
    (void)i;
    return false;
  }

  void get(int i, const std::string& op, FnTyping& t) {
    const FnNode& n = g_.nodes[i];
    auto it = n.data.find(op);
    if (it == n.data.end() || !std::holds_alternative<std::string>(it->second))
      fail(i, "", "data '" + op + "' must be the variable name (a string)");
    auto ty = implied_result_type(op, {});
    if (n.type != *ty) fail(i, "", "declares result type " + tn(n.type) + " but reads " + tn(*ty));
    t.types[i] = *ty;
  }

  void instance(int i, const FnNode& n, FnTyping& t) {
    auto it = n.data.find("instance");
    if (it == n.data.end() || !std::holds_alternative<std::string>(it->second))
      fail(i, "", "data 'instance' must be the function path (a string)");
    std::string name = instance_callee_name(std::get<std::string>(it->second));
    const FunctionDef* fp = nullptr;
    try {
      if (fns_) fp = find_package_function(*fns_, std::get<std::string>(it->second));
    } catch (const UserError& e) {
      fail(i, "", e.diagnostic().message);
    }
    if (fp) {
      const FunctionDef& f = *fp;
      for (const auto& [slot, src] : n.inputs) {
        const GraphParam* p = nullptr;
        for (const auto& q : f.inputs)
          if (q.id == slot) p = &q;
        if (!p) fail(i, slot, "function '" + name + "' has no input '" + slot + "'");
        if (t.types[src] != p->type)
          fail(i, slot, "expected " + tn(p->type) + ", got " + tn(t.types[src]));
      }
      for (const auto& q : f.inputs) t.slot_types[i][q.id] = q.type;
      if (n.type != f.type && !n.data.count(kFnRawTypeKey))
        fail(i, "",
             "declares result type " + tn(n.type) + " but function '" + name + "' returns " +
                 tn(f.type));
      t.types[i] = f.type;
      return;
    }
    // A library function implemented natively: check it as that opcode.
    if (!is_library_function(name))
      fail(i, "",
           "unknown function '" + name +
               "' (not in the package and not a library function multimat implements)");
    FnNode as_op = n;
    as_op.op = name;
    as_op.data.clear();
    if (auto raw = n.data.find(kFnRawTypeKey); raw != n.data.end()) as_op.data.insert(*raw);
    check_node(i, as_op, t);
  }

  static std::string join(std::initializer_list<const char*> ss) {
    std::string r;
    for (const char* s : ss) r += (r.empty() ? "'" : ", '") + std::string(s) + "'";
    return r;
  }

  const FunctionGraph& g_;
  const std::vector<FunctionDef>* fns_;
};

}  // namespace

std::optional<std::pair<int, int>> library_switch(std::string_view name) {
  // switch_float<N>_<K>_inputs: N components, K values.
  constexpr std::string_view pre = "switch_float", post = "_inputs";
  if (name.size() < pre.size() + post.size() + 3 || name.substr(0, pre.size()) != pre ||
      name.substr(name.size() - post.size()) != post)
    return std::nullopt;
  std::string_view mid = name.substr(pre.size(), name.size() - pre.size() - post.size());
  if (mid.size() < 3 || mid[1] != '_' || mid[0] < '1' || mid[0] > '4') return std::nullopt;
  int k = 0;
  for (char c : mid.substr(2)) {
    if (c < '0' || c > '9') return std::nullopt;
    k = k * 10 + (c - '0');
    if (k > 64) return std::nullopt;
  }
  if (k < 1) return std::nullopt;
  return std::make_pair(mid[0] - '0', k);
}

bool is_library_function(std::string_view name) {
  if (library_switch(name)) return true;
  for (const char* l :
       {"clamp", "merge_float3", "merge_float4", "matrix_invert", "divide_float2",
        "Equality_Float4", "TileMatrix", "temperature_to_rgb", "RGBtoHSV", "HSVtoRGB"})
    if (name == l) return true;
  for (const char* l :
       {"Pi", "Degrees_to_Turn", "deg_to_rad", "oneminus", "[0_1]_to_[1_0]", "booleanToFloat1",
        "Equality_Boolean", "ParityTest", "EvenCount", "OddCount", "RotationMatrix", "ScaleMatrix",
        "rotate_position", "directionToNormal", "GlobalRandom", "Discrete_[A,B]", "2Pi",
        "[-1_1]_to_[0_1]", "rotate_vec2"})
    if (name == l) return true;
  return false;
}
const FunctionDef* find_package_function(const std::vector<FunctionDef>& fns,
                                         std::string_view path) {
  // Functions inside package folders are named by their path ("functions/f"), as instance
  // paths name them; a bare name finds the first function of that name in any folder.
  std::string_view full = path;
  if (size_t q = full.find('?'); q != std::string_view::npos) full = full.substr(0, q);
  for (std::string_view scheme : {"pkg:///", "pkg://"})
    if (full.substr(0, scheme.size()) == scheme) {
      full = full.substr(scheme.size());
      break;
    }
  for (const FunctionDef& f : fns)
    if (f.identifier == full) return &f;
  // Else by the last name. A function in a folder found that way does not hide a library
  // function of that exact name, and two such functions are an error (none is the one meant).
  const std::string name = instance_callee_name(path);
  const FunctionDef* found = nullptr;
  for (const FunctionDef& f : fns) {
    if (instance_callee_name(f.identifier) != name) continue;
    if (found)
      throw UserError("", "",
                      "function path '" + std::string(full) + "' names package functions '" +
                          found->identifier + "' and '" + f.identifier +
                          "' alike (only their last name matches); name the folder");
    found = &f;
  }
  if (found && found->identifier != name && is_library_function(name)) return nullptr;
  return found;
}

std::string instance_callee_name(std::string_view path) {
  size_t q = path.find('?');
  if (q != std::string_view::npos) path = path.substr(0, q);
  size_t s = path.rfind('/');
  if (s != std::string_view::npos) path = path.substr(s + 1);
  return std::string(path);
}

FnTyping typecheck_function(const FunctionGraph& g, const std::vector<FunctionDef>* functions) {
  return Checker(g, functions).run();
}

}  // namespace mm
