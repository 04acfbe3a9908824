#pragma once
// Short constructors of parameter values for the node tests' tables.
#include <cstdint>

#include "core/value.h"

namespace mm::test {

inline Value I(int v) {
  return Value{int32_t{v}};
}
inline Value F(float v) {
  return Value{v};
}
inline Value B(bool v) {
  return Value{v};
}
inline Value F2(float a, float b) {
  return Value{Float2{a, b}};
}
inline Value F3(float a, float b, float c) {
  return Value{Float3{a, b, c}};
}
inline Value F4(float a, float b, float c, float d) {
  return Value{Float4{a, b, c, d}};
}

}  // namespace mm::test
