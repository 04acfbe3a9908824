// Library functions of sbs://functions.sbs used by the corpus (clamp, switches, merges, matrix
// helpers, colour conversions), against hand-computed values; and undefined variables.
#include <gtest/gtest.h>

#include <cmath>

#include "core/diagnostic.h"
#include "fn/fn_program.h"
#include "fn/fn_text.h"
#include "fn/fn_typecheck.h"

namespace mm {
namespace {

Value ev(const std::string& text, const FnEnv& env = {}) {
  return compile_function(parse_function(text), env).evaluate_once();
}

// An instance call of library function `name` with operands `args` (text) and result `type`.
std::string call(const std::string& name, const std::string& type, const std::string& args) {
  return "instance:" + type + "(" + args + "; 'pkg:///Functions/Lib/" + name + "?dependency=1')";
}

Float3 f3(const Value& v) {
  return std::get<Float3>(v);
}

void expect_near3(Float3 a, Float3 b, float tol = 1e-5f) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol) << "component " << k;
}

}  // namespace

TEST(FnLibrary, Clamp) {
  EXPECT_EQ(ev(call("clamp", "float", "input=1.5, min=0.0, max=1.0")), Value(1.f));
  EXPECT_EQ(ev(call("clamp", "float", "input=-2.0, min=-1.0, max=1.0")), Value(-1.f));
  EXPECT_EQ(ev(call("clamp", "float", "input=0.25, min=0.0, max=1.0")), Value(0.25f));
}

TEST(FnLibrary, MergeAndDivide) {
  EXPECT_EQ(ev(call("merge_float3", "float3", "x=1.0, y=2.0, z=3.0")), Value(Float3{1, 2, 3}));
  EXPECT_EQ(ev(call("merge_float4", "float4", "x=1.0, y=2.0, z=3.0, w=4.0")),
            Value(Float4{1, 2, 3, 4}));
  EXPECT_EQ(ev(call("divide_float2", "float2", "input=[3.0, -1.0], scalar=2.0")),
            Value(Float2{1.5f, -0.5f}));
}

TEST(FnLibrary, MatrixHelpers) {
  // (2 1; 4 3): det 2, inverse (1.5 -0.5; -2 1).
  EXPECT_EQ(ev(call("matrix_invert", "float4", "matrix22=[2.0, 1.0, 4.0, 3.0]")),
            Value(Float4{1.5f, -0.5f, -2.f, 1.f}));
  EXPECT_EQ(ev(call("TileMatrix", "float4", "tiles_xy=[2.0, 3.0]")), Value(Float4{2, 0, 0, 3}));
  EXPECT_EQ(ev(call("Equality_Float4", "bool", "A=[1.0, 2.0, 3.0, 4.0], B=[1.0, 2.0, 3.0, 4.0]")),
            Value(true));
  EXPECT_EQ(ev(call("Equality_Float4", "bool", "A=[1.0, 2.0, 3.0, 4.0], B=[1.0, 2.0, 3.0, 5.0]")),
            Value(false));
}

TEST(FnLibrary, SwitchIsZeroBasedAndClamps) {
  auto sw = [](int sel) {
    return std::get<float>(ev(call("switch_float1_4_inputs", "float",
                                   "input_selection=" + std::to_string(sel) +
                                       ", value_1=10.0, value_2=20.0, value_3=30.0, "
                                       "value_4=40.0")));
  };
  EXPECT_EQ(sw(0), 10.f);
  EXPECT_EQ(sw(1), 20.f);
  EXPECT_EQ(sw(3), 40.f);
  EXPECT_EQ(sw(7), 40.f);
  EXPECT_EQ(sw(-1), 10.f);
  EXPECT_EQ(ev(call("switch_float2_8_inputs", "float2",
                    "input_selection=2, value_1=[1.0, 1.0], value_3=[3.0, 4.0]")),
            Value(Float2{3, 4}));
  // Unconnected values are zero.
  EXPECT_EQ(ev(call("switch_float4_4_inputs", "float4", "input_selection=1")),
            Value(Float4{0, 0, 0, 0}));
  EXPECT_TRUE(is_library_function("switch_float3_2_inputs"));
  EXPECT_FALSE(is_library_function("switch_float5_2_inputs"));
  EXPECT_FALSE(is_library_function("switch_float1_x_inputs"));
}

TEST(FnLibrary, HsvRgbRoundTrip) {
  // Pure hues and a grey: hue in turns.
  expect_near3(f3(ev(call("RGBtoHSV", "float3", "rgb=[1.0, 0.0, 0.0]"))), {0, 1, 1});
  expect_near3(f3(ev(call("RGBtoHSV", "float3", "rgb=[0.0, 0.5, 0.0]"))), {1.f / 3, 1, 0.5f});
  expect_near3(f3(ev(call("RGBtoHSV", "float3", "rgb=[0.0, 0.0, 1.0]"))), {2.f / 3, 1, 1});
  expect_near3(f3(ev(call("RGBtoHSV", "float3", "rgb=[0.5, 0.5, 0.5]"))), {0, 0, 0.5f});
  expect_near3(f3(ev(call("RGBtoHSV", "float3", "rgb=[0.0, 0.0, 0.0]"))), {0, 0, 0});
  // Magenta-ish (1, 0.2, 0.6): max r, h = ((g - b) / d mod 6) / 6 = (-0.5 mod 6) / 6.
  expect_near3(f3(ev(call("RGBtoHSV", "float3", "rgb=[1.0, 0.2, 0.6]"))), {5.5f / 6.f, 0.8f, 1.f});
  expect_near3(f3(ev(call("HSVtoRGB", "float3", "hsv=[0.0, 1.0, 1.0]"))), {1, 0, 0});
  expect_near3(f3(ev(call("HSVtoRGB", "float3", "hsv=[0.5, 1.0, 0.5]"))), {0, 0.5f, 0.5f});
  expect_near3(f3(ev(call("HSVtoRGB", "float3", "hsv=[0.25, 0.0, 0.7]"))), {0.7f, 0.7f, 0.7f});
  for (Float3 c : {Float3{0.2f, 0.4f, 0.9f}, Float3{0.9f, 0.8f, 0.1f}, Float3{0.3f, 0.05f, 0.3f}}) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "rgb=[%.9g, %.9g, %.9g]", c[0], c[1], c[2]);
    std::string hsv = call("RGBtoHSV", "float3", buf);
    expect_near3(f3(ev(call("HSVtoRGB", "float3", "hsv=" + hsv))), c, 1e-5f);
  }
}

TEST(FnLibrary, TemperatureToRgb) {
  // 6600 K is white by construction of the fit; 1000 K is red-orange without blue; 40000 K is
  // bluish (blue saturated, red below green below blue).
  expect_near3(f3(ev(call("temperature_to_rgb", "float3", "temperature=6600.0"))), {1, 1, 1},
               0.02f);
  Float3 warm = f3(ev(call("temperature_to_rgb", "float3", "temperature=1000.0")));
  EXPECT_FLOAT_EQ(warm[0], 1.f);
  EXPECT_LT(warm[1], 0.3f);
  EXPECT_EQ(warm[2], 0.f);
  Float3 cold = f3(ev(call("temperature_to_rgb", "float3", "temperature=40000.0")));
  EXPECT_FLOAT_EQ(cold[2], 1.f);
  EXPECT_LT(cold[0], cold[1]);
  EXPECT_LT(cold[1], cold[2]);
}

TEST(FnLibrary, WrongOperandTypeIsAnError) {
  try {
    ev(call("clamp", "float", "input=[1.0, 2.0], min=0.0, max=1.0"));
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_NE(e.diagnostic().message.find("slot 'input'"), std::string::npos)
        << e.diagnostic().message;
  }
}

TEST(FnUndefinedVariable, ReadsTheZeroOfItsTypeAndIsReported) {
  // The same rule with or without a collector of names (the collector only feeds warnings).
  const std::string text = "sub(1.0, get_float1('cracks'))";
  EXPECT_EQ(ev(text), Value(1.f));
  std::vector<std::string> undefined;
  FnEnv env;
  env.undefined_vars = &undefined;
  EXPECT_EQ(ev(text, env), Value(1.f));
  ASSERT_EQ(undefined.size(), 1u);
  EXPECT_EQ(undefined[0], "cracks");
  // Every type reads its own zero.
  EXPECT_EQ(ev("get_float3('a')", env), Value(Float3{0, 0, 0}));
  EXPECT_EQ(ev("get_integer2('b')", env), Value(Int2{0, 0}));
  EXPECT_EQ(ev("get_bool('c')", env), Value(false));
  // A variable set later than the read is not defined at the read.
  EXPECT_EQ(ev("sequence(get_float1('late'), set(4.0; 'late'))", env), Value(4.f));
  EXPECT_EQ(ev("add(get_float1('late'), sequence(set(4.0; 'late'), 1.0))", env), Value(1.f));
  // Built-ins the context does not provide are mistakes, not deleted parameters: errors.
  EXPECT_THROW(ev("get_float2('$nothere')", env), UserError);
  EXPECT_THROW(ev("get_float2('$pos')", env), UserError);
  // A known variable read with the wrong type is an error too.
  env.lookup = [](std::string_view n) -> std::optional<Value> {
    if (n == "p") return Float2{1, 2};
    return std::nullopt;
  };
  EXPECT_THROW(ev("get_float1('p')", env), UserError);
}

}  // namespace mm
