#include "fn/fn_ops.h"

#include <algorithm>

namespace mm {

namespace {

using VT = ValueType;
constexpr std::optional<VT> kNone = std::nullopt;

// The one list of opcodes: name, operand slots in canonical order, leaf (data only, no
// operands), and the result type each implies: a fixed type, else the type of the operand named
// last ("" and kNone: the opcode does not determine it).
std::vector<FnOpInfo> make_table() {
  return {
      {"add", {"a", "b"}, false, kNone, "a"},
      {"sub", {"a", "b"}, false, kNone, "a"},
      {"mul", {"a", "b"}, false, kNone, "a"},
      {"div", {"a", "b"}, false, kNone, "a"},
      {"mod", {"a", "b"}, false, kNone, "a"},
      {"max", {"a", "b"}, false, kNone, "a"},
      {"min", {"a", "b"}, false, kNone, "a"},
      {"eq", {"a", "b"}, false, VT::Bool, ""},
      {"noteq", {"a", "b"}, false, VT::Bool, ""},
      {"lr", {"a", "b"}, false, VT::Bool, ""},
      {"gt", {"a", "b"}, false, VT::Bool, ""},
      {"lreq", {"a", "b"}, false, VT::Bool, ""},
      {"gteq", {"a", "b"}, false, VT::Bool, ""},
      {"dot", {"a", "b"}, false, VT::Float, ""},
      {"and", {"a", "b"}, false, VT::Bool, ""},
      {"or", {"a", "b"}, false, VT::Bool, ""},
      {"mulscalar", {"a", "scalar"}, false, kNone, "a"},
      {"neg", {"a"}, false, kNone, "a"},
      {"abs", {"a"}, false, kNone, "a"},
      {"not", {"a"}, false, VT::Bool, ""},
      {"floor", {"a"}, false, kNone, "a"},
      {"ceil", {"a"}, false, kNone, "a"},
      {"sin", {"a"}, false, kNone, "a"},
      {"cos", {"a"}, false, kNone, "a"},
      {"tan", {"a"}, false, kNone, "a"},
      {"atan2", {"a"}, false, VT::Float, ""},
      {"sqrt", {"a"}, false, kNone, "a"},
      {"log", {"a"}, false, kNone, "a"},
      {"exp", {"a"}, false, kNone, "a"},
      {"pow2", {"a"}, false, kNone, "a"},
      {"log2", {"a"}, false, kNone, "a"},
      {"rand", {"a"}, false, VT::Float, ""},
      {"ifelse", {"condition", "ifpath", "elsepath"}, false, kNone, "ifpath"},
      {"lerp", {"a", "b", "x"}, false, kNone, "a"},
      {"cartesian", {"theta", "rho"}, false, VT::Float2, ""},
      {"samplecol", {"pos"}, false, VT::Float4, ""},
      {"samplelum", {"pos"}, false, VT::Float, ""},
      {"passthrough", {"input"}, false, kNone, "input"},
      {"swizzle1", {"vector"}, false, VT::Float, ""},
      {"swizzle2", {"vector"}, false, VT::Float2, ""},
      {"swizzle3", {"vector"}, false, VT::Float3, ""},
      {"swizzle4", {"vector"}, false, VT::Float4, ""},
      {"iswizzle1", {"vector"}, false, VT::Int, ""},
      {"iswizzle2", {"vector"}, false, VT::Int2, ""},
      {"iswizzle3", {"vector"}, false, VT::Int3, ""},
      {"iswizzle4", {"vector"}, false, VT::Int4, ""},
      {"vector2", {"componentsin", "componentslast"}, false, VT::Float2, ""},
      {"vector3", {"componentsin", "componentslast"}, false, VT::Float3, ""},
      {"vector4", {"componentsin", "componentslast"}, false, VT::Float4, ""},
      {"ivector2", {"componentsin", "componentslast"}, false, VT::Int2, ""},
      {"ivector3", {"componentsin", "componentslast"}, false, VT::Int3, ""},
      {"ivector4", {"componentsin", "componentslast"}, false, VT::Int4, ""},
      {"tofloat", {"value"}, false, VT::Float, ""},
      {"tofloat2", {"value"}, false, VT::Float2, ""},
      {"tofloat3", {"value"}, false, VT::Float3, ""},
      {"tofloat4", {"value"}, false, VT::Float4, ""},
      {"toint1", {"value"}, false, VT::Int, ""},
      {"toint2", {"value"}, false, VT::Int2, ""},
      {"toint3", {"value"}, false, VT::Int3, ""},
      {"toint4", {"value"}, false, VT::Int4, ""},
      {"set", {"value"}, false, kNone, "value"},
      {"sequence", {"seqin", "seqlast"}, false, kNone, "seqlast"},
      {"const_float1", {}, true, VT::Float, ""},
      {"const_float2", {}, true, VT::Float2, ""},
      {"const_float3", {}, true, VT::Float3, ""},
      {"const_float4", {}, true, VT::Float4, ""},
      {"const_int1", {}, true, VT::Int, ""},
      {"const_int2", {}, true, VT::Int2, ""},
      {"const_int3", {}, true, VT::Int3, ""},
      {"const_int4", {}, true, VT::Int4, ""},
      {"const_bool", {}, true, VT::Bool, ""},
      {"get_float1", {}, true, VT::Float, ""},
      {"get_float2", {}, true, VT::Float2, ""},
      {"get_float3", {}, true, VT::Float3, ""},
      {"get_float4", {}, true, VT::Float4, ""},
      {"get_integer1", {}, true, VT::Int, ""},
      {"get_integer2", {}, true, VT::Int2, ""},
      {"get_integer3", {}, true, VT::Int3, ""},
      {"get_integer4", {}, true, VT::Int4, ""},
      {"get_bool", {}, true, VT::Bool, ""},
      {"get_string", {}, true, VT::String, ""},
      {"Pi", {}, true, VT::Float, ""},
      {"Degrees_to_Turn", {"input"}, false, VT::Float, ""},
      {"oneminus", {"x"}, false, VT::Float, ""},
      {"ParityTest", {"Input"}, false, VT::Bool, ""},
      {"rotate_position", {"position", "angle"}, false, VT::Float2, ""},
      {"RotationMatrix", {"RotationW"}, false, VT::Float4, ""},
      {"ScaleMatrix", {"ScaleUV"}, false, VT::Float4, ""},
      {"directionToNormal", {"Direction", "slopeAngle", "yUp"}, false, VT::Float4, ""},
      {"Equality_Boolean", {"A", "B"}, false, VT::Bool, ""},
      {"[0_1]_to_[1_0]", {"Input"}, false, VT::Float, ""},
      {"GlobalRandom", {"Input", "Seed"}, false, VT::Float, ""},
      {"EvenCount", {"Input"}, false, VT::Float, ""},
      {"OddCount", {"Input"}, false, VT::Float, ""},
      {"booleanToFloat1", {"Boolean"}, false, VT::Float, ""},
      {"deg_to_rad", {"deg"}, false, VT::Float, ""},
      {"Discrete_[A,B]", {"A", "B", "Probability"}, false, kNone, "A"},
      {"2Pi", {}, true, VT::Float, ""},
      {"[-1_1]_to_[0_1]", {"Input"}, false, VT::Float, ""},
      {"rotate_vec2", {"vec2", "angle", "pivot"}, false, VT::Float2, ""},
  };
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
  const FnOpInfo* info = find_fn_op(op);
  if (!info) return std::nullopt;
  if (info->result) return info->result;
  if (!info->result_as.empty()) {
    auto it = o.find(std::string(info->result_as));
    if (it != o.end()) return it->second;
  }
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
