#include "core/value.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace mm {

namespace {
constexpr std::string_view kTypeNames[] = {"bool",   "int",    "int2",     "int3",
                                           "int4",   "float",  "float2",   "float3",
                                           "float4", "string", "gradient", "curve"};
}

std::string_view type_name(ValueType t) {
  return kTypeNames[static_cast<int>(t)];
}

std::optional<ValueType> parse_type_name(std::string_view name) {
  for (int i = 0; i < static_cast<int>(std::size(kTypeNames)); ++i)
    if (kTypeNames[i] == name) return static_cast<ValueType>(i);
  if (name == "float1") return ValueType::Float;
  if (name == "int1") return ValueType::Int;
  return std::nullopt;
}

int component_count(ValueType t) {
  switch (t) {
    case ValueType::Bool:
    case ValueType::Int:
    case ValueType::Float:
      return 1;
    case ValueType::Int2:
    case ValueType::Float2:
      return 2;
    case ValueType::Int3:
    case ValueType::Float3:
      return 3;
    case ValueType::Int4:
    case ValueType::Float4:
      return 4;
    default:
      return 0;
  }
}

bool is_float_type(ValueType t) {
  return t == ValueType::Float || t == ValueType::Float2 || t == ValueType::Float3 ||
         t == ValueType::Float4;
}

bool is_int_type(ValueType t) {
  return t == ValueType::Int || t == ValueType::Int2 || t == ValueType::Int3 ||
         t == ValueType::Int4;
}

Value zero_value(ValueType t) {
  switch (t) {
    case ValueType::Bool:
      return false;
    case ValueType::Int:
      return int32_t{0};
    case ValueType::Int2:
      return Int2{};
    case ValueType::Int3:
      return Int3{};
    case ValueType::Int4:
      return Int4{};
    case ValueType::Float:
      return 0.f;
    case ValueType::Float2:
      return Float2{};
    case ValueType::Float3:
      return Float3{};
    case ValueType::Float4:
      return Float4{};
    case ValueType::String:
      return std::string{};
    case ValueType::Gradient:
      return Gradient{};
    case ValueType::Curve:
      return Curve{};
  }
  return false;
}

double component(const Value& v, int i) {
  return std::visit(
      [i](const auto& x) -> double {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          return x ? 1.0 : 0.0;
        else if constexpr (std::is_same_v<T, int32_t> || std::is_same_v<T, float>)
          return x;
        else if constexpr (std::is_same_v<T, Int2> || std::is_same_v<T, Int3> ||
                           std::is_same_v<T, Int4> || std::is_same_v<T, Float2> ||
                           std::is_same_v<T, Float3> || std::is_same_v<T, Float4>)
          return x[std::min<size_t>(i, x.size() - 1)];
        else
          return 0.0;
      },
      v);
}

std::optional<Value> convert_value(const Value& v, ValueType to) {
  ValueType from = type_of(v);
  if (from == to) return v;
  int nf = component_count(from), nt = component_count(to);
  if (nf == 0 || nt == 0) return std::nullopt;
  if (to == ValueType::Bool) {
    if (nf != 1) return std::nullopt;
    return component(v, 0) != 0.0;
  }
  double c[4];
  for (int i = 0; i < 4; ++i) c[i] = component(v, std::min(i, nf - 1));
  auto fi = [&](int i) { return static_cast<int32_t>(std::lround(c[i])); };
  auto ff = [&](int i) { return static_cast<float>(c[i]); };
  switch (to) {
    case ValueType::Int:
      return fi(0);
    case ValueType::Int2:
      return Int2{fi(0), fi(1)};
    case ValueType::Int3:
      return Int3{fi(0), fi(1), fi(2)};
    case ValueType::Int4:
      return Int4{fi(0), fi(1), fi(2), fi(3)};
    case ValueType::Float:
      return ff(0);
    case ValueType::Float2:
      return Float2{ff(0), ff(1)};
    case ValueType::Float3:
      return Float3{ff(0), ff(1), ff(2)};
    case ValueType::Float4:
      return Float4{ff(0), ff(1), ff(2), ff(3)};
    default:
      return std::nullopt;
  }
}

std::string format_float(float f) {
  if (std::isnan(f)) return ".nan";
  if (std::isinf(f)) return f > 0 ? ".inf" : "-.inf";
  if (f == 0.f) return std::signbit(f) ? "-0" : "0";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, f);
  return std::string(buf, r.ptr);
}

std::string describe(const Value& v) {
  std::ostringstream os;
  os << type_name(type_of(v)) << ' ';
  std::visit(
      [&os](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          os << (x ? "true" : "false");
        else if constexpr (std::is_same_v<T, int32_t>)
          os << x;
        else if constexpr (std::is_same_v<T, float>)
          os << format_float(x);
        else if constexpr (std::is_same_v<T, std::string>)
          os << '"' << x << '"';
        else if constexpr (std::is_same_v<T, Gradient>)
          os << x.size() << " keys";
        else if constexpr (std::is_same_v<T, Curve>)
          os << x.size() << " keys";
        else {
          os << '[';
          for (size_t i = 0; i < x.size(); ++i) {
            if (i) os << ", ";
            if constexpr (std::is_same_v<typename T::value_type, float>)
              os << format_float(x[i]);
            else
              os << x[i];
          }
          os << ']';
        }
      },
      v);
  return os.str();
}

}  // namespace mm
