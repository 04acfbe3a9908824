#pragma once
// Parameter values of the graph IR: the value kinds a Substance parameter can hold.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace mm {

using Int2 = std::array<int32_t, 2>;
using Int3 = std::array<int32_t, 3>;
using Int4 = std::array<int32_t, 4>;
using Float2 = std::array<float, 2>;
using Float3 = std::array<float, 3>;
using Float4 = std::array<float, 4>;

// One key of a gradient map (`gradientrgba` paramsArray cell).
struct GradientKey {
  float position = 0.f;
  float midpoint = 0.f;
  Float4 color{0.f, 0.f, 0.f, 1.f};
  bool operator==(const GradientKey&) const = default;
};
using Gradient = std::vector<GradientKey>;

// One key of a Bezier curve (`curve*` paramsArray cell).
struct CurveKey {
  Float2 position{0.f, 0.f};
  Float2 left{0.f, 0.f};
  Float2 right{0.f, 0.f};
  bool left_broken = false;
  bool right_broken = false;
  bool locked = true;
  bool operator==(const CurveKey&) const = default;
};
using Curve = std::vector<CurveKey>;

// Order matches ValueType.
using Value = std::variant<bool, int32_t, Int2, Int3, Int4, float, Float2, Float3, Float4,
                           std::string, Gradient, Curve>;

enum class ValueType : uint8_t {
  Bool,
  Int,
  Int2,
  Int3,
  Int4,
  Float,
  Float2,
  Float3,
  Float4,
  String,
  Gradient,
  Curve,
};

inline ValueType type_of(const Value& v) {
  return static_cast<ValueType>(v.index());
}

// "float", "int2", ... as written in the catalog and in CompactSBS.
std::string_view type_name(ValueType t);
std::optional<ValueType> parse_type_name(std::string_view name);

// Number of scalar components (1 for bool/int/float, N for vectors, 0 for the rest).
int component_count(ValueType t);
bool is_float_type(ValueType t);
bool is_int_type(ValueType t);

// Default (zero) value of a type.
Value zero_value(ValueType t);

// Converts between numeric kinds where that is lossless in meaning: int <-> float, scalar ->
// vector broadcast, vector width change by truncation/padding with the last component (used by
// readers of old files that store Float1 where a Float4 is expected). Returns nullopt otherwise.
std::optional<Value> convert_value(const Value& v, ValueType to);

// Component i as a double (numeric kinds only; bool -> 0/1).
double component(const Value& v, int i);

// Human-readable form for diagnostics, e.g. "float 0.5" or "float4 [1, 0, 0, 1]".
std::string describe(const Value& v);

// Shortest text that reads back to exactly the same float (std::to_chars).
std::string format_float(float f);

}  // namespace mm
