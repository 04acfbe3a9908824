#include "fn/fn_ops.h"

#include <algorithm>

namespace mm {

namespace {

std::vector<FnOpInfo> make_table() {
  std::vector<FnOpInfo> t;
  auto add = [&](std::string_view n, std::vector<std::string_view> s) {
    t.push_back({n, std::move(s), false});
  };
  auto leaf = [&](std::string_view n) { t.push_back({n, {}, true}); };
  for (auto n : {"add", "sub", "mul", "div", "mod", "max", "min", "eq", "noteq", "lr", "gt", "lreq",
                 "gteq", "dot", "and", "or"})
    add(n, {"a", "b"});
  add("mulscalar", {"a", "scalar"});
  for (auto n : {"neg", "abs", "not", "floor", "ceil", "sin", "cos", "tan", "atan2", "sqrt", "log",
                 "exp", "pow2", "log2", "rand"})
    add(n, {"a"});
  add("ifelse", {"condition", "ifpath", "elsepath"});
  add("lerp", {"a", "b", "x"});
  add("cartesian", {"theta", "rho"});
  add("samplecol", {"pos"});
  add("samplelum", {"pos"});
  add("passthrough", {"input"});
  for (auto n : {"swizzle1", "swizzle2", "swizzle3", "swizzle4", "iswizzle1", "iswizzle2",
                 "iswizzle3", "iswizzle4"})
    add(n, {"vector"});
  for (auto n : {"vector2", "vector3", "vector4", "ivector2", "ivector3", "ivector4"})
    add(n, {"componentsin", "componentslast"});
  for (auto n : {"tofloat", "tofloat2", "tofloat3", "tofloat4", "toint1", "toint2", "toint3",
                 "toint4", "set"})
    add(n, {"value"});
  add("sequence", {"seqin", "seqlast"});
  for (auto n : {"const_float1", "const_float2", "const_float3", "const_float4", "const_int1",
                 "const_int2", "const_int3", "const_int4", "const_bool", "get_float1", "get_float2",
                 "get_float3", "get_float4", "get_integer1", "get_integer2", "get_integer3",
                 "get_integer4", "get_bool", "get_string"})
    leaf(n);
  // Library functions of sbs://functions.sbs, implemented natively.
  leaf("Pi");
  add("Degrees_to_Turn", {"input"});
  add("oneminus", {"x"});
  add("ParityTest", {"Input"});
  add("rotate_position", {"position", "angle"});
  add("RotationMatrix", {"RotationW"});
  add("ScaleMatrix", {"ScaleUV"});
  add("directionToNormal", {"Direction", "slopeAngle", "yUp"});
  add("Equality_Boolean", {"A", "B"});
  add("[0_1]_to_[1_0]", {"Input"});
  add("GlobalRandom", {"Input", "Seed"});
  add("EvenCount", {"Input"});
  add("OddCount", {"Input"});
  add("booleanToFloat1", {"Boolean"});
  add("deg_to_rad", {"deg"});
  add("Discrete_[A,B]", {"A", "B", "Probability"});
  leaf("2Pi");
  add("[-1_1]_to_[0_1]", {"Input"});
  add("rotate_vec2", {"vec2", "angle", "pivot"});
  return t;
}

std::optional<ValueType> same_as(const std::map<std::string, ValueType>& ops, const char* slot) {
  auto it = ops.find(slot);
  if (it == ops.end()) return std::nullopt;
  return it->second;
}

ValueType float_n(int n) {
  return static_cast<ValueType>(int(ValueType::Float) + n - 1);
}
ValueType int_n(int n) {
  return n == 1 ? ValueType::Int : static_cast<ValueType>(int(ValueType::Int) + n - 1);
}

}  // namespace

const std::vector<FnOpInfo>& fn_ops() {
  static const std::vector<FnOpInfo> table = make_table();
  return table;
}

const FnOpInfo* find_fn_op(std::string_view op) {
  const auto& t = fn_ops();
  auto it = std::find_if(t.begin(), t.end(), [&](const FnOpInfo& i) { return i.name == op; });
  return it == t.end() ? nullptr : &*it;
}

std::optional<ValueType> implied_result_type(std::string_view op,
                                             const std::map<std::string, ValueType>& o) {
  using VT = ValueType;
  static const std::map<std::string_view, VT> fixed = {
      {"dot", VT::Float},
      {"eq", VT::Bool},
      {"noteq", VT::Bool},
      {"lr", VT::Bool},
      {"gt", VT::Bool},
      {"lreq", VT::Bool},
      {"gteq", VT::Bool},
      {"and", VT::Bool},
      {"or", VT::Bool},
      {"not", VT::Bool},
      {"atan2", VT::Float},
      {"cartesian", VT::Float2},
      {"rand", VT::Float},
      {"samplelum", VT::Float},
      {"samplecol", VT::Float4},
      {"swizzle1", VT::Float},
      {"swizzle2", VT::Float2},
      {"swizzle3", VT::Float3},
      {"swizzle4", VT::Float4},
      {"iswizzle1", VT::Int},
      {"iswizzle2", VT::Int2},
      {"iswizzle3", VT::Int3},
      {"iswizzle4", VT::Int4},
      {"vector2", VT::Float2},
      {"vector3", VT::Float3},
      {"vector4", VT::Float4},
      {"ivector2", VT::Int2},
      {"ivector3", VT::Int3},
      {"ivector4", VT::Int4},
      {"tofloat", VT::Float},
      {"tofloat2", VT::Float2},
      {"tofloat3", VT::Float3},
      {"tofloat4", VT::Float4},
      {"toint1", VT::Int},
      {"toint2", VT::Int2},
      {"toint3", VT::Int3},
      {"toint4", VT::Int4},
      {"const_bool", VT::Bool},
      {"get_bool", VT::Bool},
      {"get_string", VT::String},
      {"Pi", VT::Float},
      {"Degrees_to_Turn", VT::Float},
      {"oneminus", VT::Float},
      {"ParityTest", VT::Bool},
      {"rotate_position", VT::Float2},
      {"RotationMatrix", VT::Float4},
      {"ScaleMatrix", VT::Float4},
      {"directionToNormal", VT::Float4},
      {"Equality_Boolean", VT::Bool},
      {"[0_1]_to_[1_0]", VT::Float},
      {"GlobalRandom", VT::Float},
      {"EvenCount", VT::Float},
      {"OddCount", VT::Float},
      {"booleanToFloat1", VT::Float},
      {"deg_to_rad", VT::Float},
      {"2Pi", VT::Float},
      {"[-1_1]_to_[0_1]", VT::Float},
      {"rotate_vec2", VT::Float2},
  };
  if (auto it = fixed.find(op); it != fixed.end()) return it->second;
  for (int n = 1; n <= 4; ++n) {
    std::string s = std::to_string(n);
    if (op == "const_float" + s || op == "get_float" + s) return float_n(n);
    if (op == "const_int" + s || op == "get_integer" + s) return int_n(n);
  }
  static const std::map<std::string_view, const char*> same = {
      {"add", "a"},         {"sub", "a"},
      {"mul", "a"},         {"div", "a"},
      {"mod", "a"},         {"min", "a"},
      {"max", "a"},         {"neg", "a"},
      {"abs", "a"},         {"floor", "a"},
      {"ceil", "a"},        {"sqrt", "a"},
      {"exp", "a"},         {"log", "a"},
      {"log2", "a"},        {"sin", "a"},
      {"cos", "a"},         {"tan", "a"},
      {"pow2", "a"},        {"lerp", "a"},
      {"mulscalar", "a"},   {"passthrough", "input"},
      {"set", "value"},     {"sequence", "seqlast"},
      {"ifelse", "ifpath"}, {"Discrete_[A,B]", "A"},
  };
  if (auto it = same.find(op); it != same.end()) return same_as(o, it->second);
  return std::nullopt;
}

std::string_view const_opcode(ValueType t) {
  switch (t) {
    case ValueType::Bool:
      return "const_bool";
    case ValueType::Int:
      return "const_int1";
    case ValueType::Int2:
      return "const_int2";
    case ValueType::Int3:
      return "const_int3";
    case ValueType::Int4:
      return "const_int4";
    case ValueType::Float:
      return "const_float1";
    case ValueType::Float2:
      return "const_float2";
    case ValueType::Float3:
      return "const_float3";
    case ValueType::Float4:
      return "const_float4";
    default:
      return {};
  }
}

}  // namespace mm
