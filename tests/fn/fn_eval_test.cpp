// Compiler and evaluator: every opcode on known inputs, errors, folding, block evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/diagnostic.h"
#include "core/hash.h"
#include "fn/fn_ops.h"
#include "fn/fn_program.h"
#include "fn/fn_text.h"
#include "fn/fn_typecheck.h"

namespace mm {
namespace {

FnEnv params_env(std::map<std::string, Value> vars = {}) {
  FnEnv env;
  env.lookup = [vars](std::string_view n) -> std::optional<Value> {
    auto it = vars.find(std::string(n));
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
  return env;
}

Value ev(const std::string& text, const FnEnv& env = params_env()) {
  return compile_function(parse_function(text), env).evaluate_once();
}
float evf(const std::string& text, const FnEnv& env = params_env()) {
  return std::get<float>(ev(text, env));
}
int32_t evi(const std::string& text) {
  return std::get<int32_t>(ev(text));
}
bool evb(const std::string& text) {
  return std::get<bool>(ev(text));
}

std::string error_of(const std::string& text, const FnEnv& env = params_env()) {
  try {
    compile_function(parse_function(text), env).evaluate_once();
  } catch (const UserError& e) {
    return e.diagnostic().message;
  }
  return "no error";
}

// Non-constant operands (a lane variable) keep the runtime path honest: constants alone
// would only exercise constant folding.
Value ev_lane(const std::string& text, std::vector<float> lane) {
  FnEnv env;
  env.lane_vars = {{"$v", ValueType::Float4}};
  FnProgram p = compile_function(parse_function(text), env);
  EXPECT_FALSE(p.is_constant()) << text;
  FnScratch s;
  std::vector<const float*> comps;
  for (float& v : lane) comps.push_back(&v);
  FnBlock b{1, comps.data(), nullptr};
  p.run(b, s);
  return p.lane_value(s, 0);
}

TEST(FnEval, Arithmetic) {
  EXPECT_FLOAT_EQ(evf("add(1.5, 2.25)"), 3.75f);
  EXPECT_FLOAT_EQ(evf("sub(1.5, 2.25)"), -0.75f);  // subtrahend b
  EXPECT_FLOAT_EQ(evf("mul(1.5, -2.0)"), -3.f);
  EXPECT_FLOAT_EQ(evf("div(3.0, 4.0)"), 0.75f);  // divisor b
  EXPECT_FLOAT_EQ(evf("mod(5.5, 2.0)"), 1.5f);
  EXPECT_FLOAT_EQ(evf("mod(-1.0, 3.0)"), 2.f);  // floored: sign of the divisor
  EXPECT_FLOAT_EQ(evf("mod(1.0, -3.0)"), -2.f);
  EXPECT_FLOAT_EQ(evf("mod(1.0, 0.0)"), 0.f);     // defined, not NaN
  EXPECT_TRUE(std::isinf(evf("div(1.0, 0.0)")));  // IEEE
  EXPECT_FLOAT_EQ(evf("min(1.0, -2.0)"), -2.f);
  EXPECT_FLOAT_EQ(evf("max(1.0, -2.0)"), 1.f);
  EXPECT_FLOAT_EQ(evf("neg(2.5)"), -2.5f);
  EXPECT_FLOAT_EQ(evf("abs(-2.5)"), 2.5f);
  EXPECT_FLOAT_EQ(evf("floor(-1.5)"), -2.f);
  EXPECT_FLOAT_EQ(evf("ceil(-1.5)"), -1.f);
  EXPECT_FLOAT_EQ(evf("sqrt(6.25)"), 2.5f);
  EXPECT_FLOAT_EQ(evf("exp(1.0)"), std::exp(1.f));
  EXPECT_FLOAT_EQ(evf("log(1.0)"), 0.f);
  EXPECT_FLOAT_EQ(evf("log2(8.0)"), 3.f);
  EXPECT_FLOAT_EQ(evf("pow2(3.0)"), 8.f);
  EXPECT_FLOAT_EQ(evf("sin(0.5)"), std::sin(0.5f));
  EXPECT_FLOAT_EQ(evf("cos(0.5)"), std::cos(0.5f));
  EXPECT_FLOAT_EQ(evf("tan(0.5)"), std::tan(0.5f));
  EXPECT_FLOAT_EQ(evf("dot([1.0, 2.0], [3.0, 4.0])"), 11.f);
  EXPECT_FLOAT_EQ(evf("dot([1.0, 2.0, 3.0, 4.0], [1.0, 1.0, 1.0, 2.0])"), 14.f);
  EXPECT_FLOAT_EQ(evf("lerp(2.0, 4.0, 0.25)"), 2.5f);  // x is t
  EXPECT_EQ(ev("lerp([0.0, 10.0], [1.0, 20.0], 0.5)"), Value(Float2{0.5f, 15.f}));
  EXPECT_EQ(ev("lerp([0.0, 10.0], [1.0, 20.0], [0.0, 1.0])"), Value(Float2{0.f, 20.f}));
  EXPECT_EQ(ev("mulscalar([1.0, 2.0, 3.0], 2.0)"), Value(Float3{2.f, 4.f, 6.f}));
  EXPECT_EQ(ev("add([1.0, 2.0], [0.5, 0.25])"), Value(Float2{1.5f, 2.25f}));
  EXPECT_EQ(ev("mul([1.0, 2.0, 3.0, 4.0], [2.0, 2.0, 0.5, 0.0])"), Value(Float4{2, 4, 1.5f, 0}));
  EXPECT_FLOAT_EQ(evf("atan2([0.0, 1.0])"), 3.14159265f / 2);  // angle of (x=0, y=1)
  EXPECT_FLOAT_EQ(evf("atan2([-1.0, 0.0])"), 3.14159265f);
  Float2 c = std::get<Float2>(ev("cartesian(0.5, 2.0)"));
  EXPECT_FLOAT_EQ(c[0], 2 * std::cos(0.5f));
  EXPECT_FLOAT_EQ(c[1], 2 * std::sin(0.5f));
}

TEST(FnEval, IntegerArithmetic) {
  EXPECT_EQ(evi("add(7, -3)"), 4);
  EXPECT_EQ(evi("sub(7, 10)"), -3);
  EXPECT_EQ(evi("mul(7, -3)"), -21);
  EXPECT_EQ(evi("div(7, 2)"), 3);
  EXPECT_EQ(evi("div(-7, 2)"), -3);  // truncation
  EXPECT_EQ(evi("div(7, 0)"), 0);    // defined
  EXPECT_EQ(evi("div(-2147483648, -1)"), INT32_MIN);
  EXPECT_EQ(evi("mod(-7, 3)"), 2);  // floored
  EXPECT_EQ(evi("mod(7, -3)"), -2);
  EXPECT_EQ(evi("mod(7, 0)"), 0);
  EXPECT_EQ(evi("add(2147483647, 1)"), INT32_MIN);  // wraps, no UB
  EXPECT_EQ(evi("min(3, -4)"), -4);
  EXPECT_EQ(evi("max(3, -4)"), 3);
  EXPECT_EQ(evi("neg(5)"), -5);
  EXPECT_EQ(evi("abs(-5)"), 5);
  EXPECT_EQ(ev("add([1, 2], [10, 20])"), Value(Int2{11, 22}));
  EXPECT_EQ(ev("mod([5, -5, 6], [3, 3, 4])"), Value(Int3{2, 1, 2}));
}

TEST(FnEval, ComparisonsAndLogic) {
  EXPECT_TRUE(evb("lr(1.0, 2.0)"));  // lr = lower than: a < b
  EXPECT_FALSE(evb("lr(2.0, 2.0)"));
  EXPECT_TRUE(evb("lreq(2.0, 2.0)"));
  EXPECT_TRUE(evb("gt(3.0, 2.0)"));
  EXPECT_FALSE(evb("gt(2.0, 2.0)"));
  EXPECT_TRUE(evb("gteq(2.0, 2.0)"));
  EXPECT_TRUE(evb("eq(2.0, 2.0)"));
  EXPECT_TRUE(evb("noteq(2.0, 3.0)"));
  EXPECT_TRUE(evb("lr(-3, 2)"));
  EXPECT_TRUE(evb("eq(true, true)"));
  EXPECT_TRUE(evb("and(true, true)"));
  EXPECT_FALSE(evb("and(true, false)"));
  EXPECT_TRUE(evb("or(false, true)"));
  EXPECT_FALSE(evb("not(true)"));
  EXPECT_FLOAT_EQ(evf("ifelse(lr(1.0, 2.0), 10.0, 20.0)"), 10.f);
  EXPECT_FLOAT_EQ(evf("ifelse(gt(1.0, 2.0), 10.0, 20.0)"), 20.f);
  EXPECT_EQ(ev("ifelse(false, [1, 2], [3, 4])"), Value(Int2{3, 4}));
}

TEST(FnEval, RuntimePathMatchesFolding) {
  // The same operations on lane values: evaluator loops, not constant folding.
  EXPECT_EQ(ev_lane("add(get_float4('$v'), [1.0, 1.0, 1.0, 1.0])", {1, 2, 3, 4}),
            Value(Float4{2, 3, 4, 5}));
  EXPECT_EQ(ev_lane("mod(swizzle1(get_float4('$v'); 0), 3.0)", {-1, 0, 0, 0}), Value(2.f));
  EXPECT_EQ(ev_lane("lerp(2.0, 4.0, swizzle1(get_float4('$v'); 1))", {0, 0.25f, 0, 0}),
            Value(2.5f));
  EXPECT_EQ(ev_lane("lr(swizzle1(get_float4('$v'); 0), 2.0)", {1, 0, 0, 0}), Value(true));
  EXPECT_EQ(ev_lane("ifelse(gt(swizzle1(get_float4('$v'); 0), 0.0), 1.0, 2.0)", {-1, 0, 0, 0}),
            Value(2.f));
  EXPECT_EQ(ev_lane("div(toint1(swizzle1(get_float4('$v'); 0)), 0)", {5, 0, 0, 0}),
            Value(int32_t(0)));
  EXPECT_EQ(ev_lane("mod(toint1(swizzle1(get_float4('$v'); 0)), 3)", {-7, 0, 0, 0}),
            Value(int32_t(2)));
  EXPECT_EQ(ev_lane("toint1(swizzle1(get_float4('$v'); 0))", {-2.7f, 0, 0, 0}), Value(int32_t(-2)));
  EXPECT_EQ(ev_lane("toint1(swizzle1(get_float4('$v'); 0))", {NAN, 0, 0, 0}), Value(int32_t(0)));
  EXPECT_EQ(ev_lane("abs(sub(swizzle1(get_float4('$v'); 3), 9.0))", {0, 0, 0, 4}), Value(5.f));
  EXPECT_EQ(ev_lane("dot(swizzle2(get_float4('$v'); [3, 2]), [1.0, 10.0])", {0, 0, 2, 3}),
            Value(23.f));
}

TEST(FnEval, VectorsSwizzlesCasts) {
  EXPECT_EQ(ev("vector2(1.0, 2.0)"), Value(Float2{1, 2}));
  EXPECT_EQ(ev("vector4([1.0, 2.0, 3.0], 4.0)"), Value(Float4{1, 2, 3, 4}));
  EXPECT_EQ(ev("vector4(1.0, [2.0, 3.0, 4.0])"), Value(Float4{1, 2, 3, 4}));
  EXPECT_EQ(ev("vector3([1.0, 2.0], 3.0)"), Value(Float3{1, 2, 3}));
  EXPECT_EQ(ev("ivector4(0, [1, 2, 4])"), Value(Int4{0, 1, 2, 4}));
  EXPECT_EQ(ev("ivector2(5, 6)"), Value(Int2{5, 6}));
  EXPECT_EQ(ev("swizzle1([1.0, 2.0, 3.0, 4.0]; 2)"), Value(3.f));
  EXPECT_EQ(ev("swizzle1([1.0, 2.0, 3.0, 4.0])"), Value(1.f));  // absent index: x
  EXPECT_EQ(ev("swizzle2([1.0, 2.0, 3.0, 4.0]; [3, 2])"), Value(Float2{4, 3}));
  EXPECT_EQ(ev("swizzle3([1.0, 2.0]; [1, 1, 0])"), Value(Float3{2, 2, 1}));
  EXPECT_EQ(ev("swizzle4([1.0, 2.0, 3.0, 4.0]; [0, 0, 0, 3])"), Value(Float4{1, 1, 1, 4}));
  EXPECT_EQ(ev("swizzle4([1.0, 2.0, 3.0, 4.0])"), Value(Float4{1, 2, 3, 4}));
  EXPECT_EQ(ev("iswizzle1([7, 8]; 1)"), Value(int32_t(8)));
  EXPECT_EQ(ev("iswizzle2([7, 8, 9]; [2, 0])"), Value(Int2{9, 7}));
  EXPECT_EQ(ev("iswizzle3([7, 8]; [1, 1, 1])"), Value(Int3{8, 8, 8}));
  EXPECT_EQ(ev("iswizzle4([7, 8, 9, 10]; [3, 2, 1, 0])"), Value(Int4{10, 9, 8, 7}));
  EXPECT_EQ(ev("tofloat(3)"), Value(3.f));
  EXPECT_EQ(ev("tofloat2([3, -4])"), Value(Float2{3, -4}));
  EXPECT_EQ(ev("tofloat3([3, -4, 5])"), Value(Float3{3, -4, 5}));
  EXPECT_EQ(ev("tofloat4([3, -4, 5, 6])"), Value(Float4{3, -4, 5, 6}));
  EXPECT_EQ(ev("toint1(-2.7)"), Value(int32_t(-2)));  // truncation toward zero
  EXPECT_EQ(ev("toint2([2.7, -0.5])"), Value(Int2{2, 0}));
  EXPECT_EQ(ev("toint3([1.5, 2.5, 3.5])"), Value(Int3{1, 2, 3}));
  EXPECT_EQ(ev("toint4([1e20, -1e20, 0.0, 9.9])"), Value(Int4{INT32_MAX, INT32_MIN, 0, 9}));
  EXPECT_EQ(ev("passthrough([1, 2])"), Value(Int2{1, 2}));
  // Indices past the input's width (z/w of a float2, as GBT_Autotransform's Shape_to_RectData
  // reads of $pos) read zero lanes.
  EXPECT_EQ(ev("swizzle1([1.0, 2.0]; 3)"), Value(0.f));
  EXPECT_EQ(ev("swizzle4([1.0, 2.0]; [2, 0, 3, 1])"), Value(Float4{0, 1, 0, 2}));
  EXPECT_EQ(ev("iswizzle2([7, 8, 9]; [3, 2])"), Value(Int2{0, 9}));
  EXPECT_EQ(ev("add(swizzle1(5.0; 1), 1.0)"), Value(1.f));
}

TEST(FnEval, ConstantsAndVariables) {
  EXPECT_EQ(ev("const_float1()"), Value(0.f));  // absent data: zero
  EXPECT_EQ(ev("const_int3()"), Value(Int3{}));
  EXPECT_EQ(ev("const_bool()"), Value(false));
  EXPECT_EQ(ev("[1.0, 2.0, 3.0]"), Value(Float3{1, 2, 3}));
  EXPECT_EQ(ev("[1, 2, 3, 4]"), Value(Int4{1, 2, 3, 4}));
  FnEnv env = params_env({{"contrast", 0.25f},
                          {"offset", Float2{1, 2}},
                          {"count", int32_t(3)},
                          {"flag", true},
                          {"label", std::string("hi")},
                          {"c3", Float3{1, 2, 3}},
                          {"c4", Float4{1, 2, 3, 4}},
                          {"i2", Int2{1, 2}},
                          {"i3", Int3{1, 2, 3}},
                          {"i4", Int4{1, 2, 3, 4}}});
  EXPECT_EQ(ev("mul(get_float1('contrast'), 2.0)", env), Value(0.5f));
  EXPECT_EQ(ev("get_float2('offset')", env), Value(Float2{1, 2}));
  EXPECT_EQ(ev("get_float3('c3')", env), Value(Float3{1, 2, 3}));
  EXPECT_EQ(ev("get_float4('c4')", env), Value(Float4{1, 2, 3, 4}));
  EXPECT_EQ(ev("get_integer1('count')", env), Value(int32_t(3)));
  EXPECT_EQ(ev("get_integer2('i2')", env), Value(Int2{1, 2}));
  EXPECT_EQ(ev("get_integer3('i3')", env), Value(Int3{1, 2, 3}));
  EXPECT_EQ(ev("get_integer4('i4')", env), Value(Int4{1, 2, 3, 4}));
  EXPECT_EQ(ev("get_bool('flag')", env), Value(true));
  EXPECT_EQ(ev("get_string('label')", env), Value(std::string("hi")));
  EXPECT_EQ(ev("get_float1('count')", env), Value(3.f));  // int parameter read as float
  // set binds a variable for later reads; sequence orders it (seqin first, returns seqlast).
  EXPECT_EQ(ev("sequence(set(mul(2.0, 3.0); 'k'), add(get_float1('k'), 1.0))"), Value(7.f));
  // A local variable shadows an exposed parameter of the same name.
  EXPECT_EQ(ev("sequence(set(5.0; 'contrast'), get_float1('contrast'))", env), Value(5.f));
  EXPECT_EQ(ev("set(4.0; 'z')"), Value(4.f));
}

TEST(FnEval, LibraryFunctions) {
  const float pi = 3.14159265f;
  EXPECT_FLOAT_EQ(evf("Pi()"), pi);
  EXPECT_FLOAT_EQ(evf("Degrees_to_Turn(90.0)"), 0.25f);
  EXPECT_FLOAT_EQ(evf("deg_to_rad(180.0)"), pi);
  EXPECT_FLOAT_EQ(evf("oneminus(0.25)"), 0.75f);
  EXPECT_FLOAT_EQ(evf("'[0_1]_to_[1_0]'(0.25)"), 0.75f);
  EXPECT_FLOAT_EQ(evf("booleanToFloat1(true)"), 1.f);
  EXPECT_TRUE(evb("Equality_Boolean(false, false)"));
  EXPECT_TRUE(evb("ParityTest(2.6)"));          // rounds to 3: odd
  EXPECT_FALSE(evb("ParityTest(2.4)"));         // rounds to 2
  EXPECT_FLOAT_EQ(evf("EvenCount(5.7)"), 3.f);  // ceil(5 / 2)
  EXPECT_FLOAT_EQ(evf("OddCount(5.7)"), 2.f);   // floor(5 / 2)
  Float4 r = std::get<Float4>(ev("RotationMatrix(0.5)"));
  EXPECT_FLOAT_EQ(r[0], std::cos(0.5f));
  EXPECT_FLOAT_EQ(r[1], -std::sin(0.5f));
  EXPECT_FLOAT_EQ(r[2], std::sin(0.5f));
  EXPECT_FLOAT_EQ(r[3], std::cos(0.5f));
  EXPECT_EQ(ev("ScaleMatrix([50.0, 200.0])"), Value(Float4{2, 0, 0, 0.5f}));
  Float2 p = std::get<Float2>(ev("rotate_position([1.0, 0.0], 1.0)"));
  EXPECT_FLOAT_EQ(p[0], std::cos(1.f));
  EXPECT_FLOAT_EQ(p[1], std::sin(1.f));
  // Direction 0, slope a quarter turn: nx = -1/2 + 1/2 = 0, ny = 1/2.
  Float4 nrm = std::get<Float4>(ev("directionToNormal(0.0, 0.25, false)"));
  EXPECT_NEAR(nrm[0], 0.f, 1e-6);
  EXPECT_NEAR(nrm[1], 0.5f, 1e-6);
  EXPECT_EQ(nrm[2], 1.f);
  // GlobalRandom(1, seed 0): r = 1234*2^35/8642; hand-computed digits of the reference hash.
  double r0 = 1234.0 * 34359738368.0 / 8642.0;
  r0 = (std::fmod(r0, 1e6) - std::fmod(r0, 100.0)) * 0.01;
  r0 *= r0;
  r0 = (std::fmod(r0, 1e6) - std::fmod(r0, 100.0)) * 1e-6;
  EXPECT_FLOAT_EQ(evf("GlobalRandom(1.0, 0.0)"), float(r0));
  EXPECT_GE(r0, 0.0);
  EXPECT_LT(r0, 1.0);
  // Discrete: probability 0 always picks A (P <= u), probability 2 always B.
  EXPECT_EQ(evf("'Discrete_[A,B]'(1.0, 2.0, 0.0)"), 1.f);
  EXPECT_EQ(evf("'Discrete_[A,B]'(1.0, 2.0, 2.0)"), 2.f);
  // A quarter turn about (0.5, 0.5): (1, 0.5) -> (0.5, 1).
  Float2 rv = std::get<Float2>(ev("rotate_vec2([1.0, 0.5], 0.25, [0.5, 0.5])"));
  EXPECT_NEAR(rv[0], 0.5f, 1e-6);
  EXPECT_NEAR(rv[1], 1.f, 1e-6);
  EXPECT_FLOAT_EQ(evf("'2Pi'()"), 2 * pi);
  EXPECT_FLOAT_EQ(evf("'[-1_1]_to_[0_1]'(-0.5)"), 0.25f);
  // The same functions called as instances of the library package.
  EXPECT_FLOAT_EQ(evf("instance:float(x=0.25; 'pkg:///Functions/Math/oneminus?dependency=7')"),
                  0.75f);
  EXPECT_FLOAT_EQ(evf("instance:float(; 'sbs://functions.sbs/Functions/Math/Pi')"), pi);
}

TEST(FnEval, PackageFunctionsFoundByTheirLastName) {
  GraphParam x;
  x.id = "x";
  x.type = ValueType::Float;
  x.default_value = 0.f;
  std::vector<FunctionDef> fns(2);
  fns[0].identifier = "utils/oneminus";  // not the library's: 42
  fns[0].inputs = {x};
  fns[0].body = parse_function("42.0");
  fns[1].identifier = "utils/half";
  fns[1].inputs = {x};
  fns[1].body = parse_function("mul(get_float1('x'), 0.5)");
  FnEnv env = params_env();
  env.functions = &fns;
  // The exact path finds the package function; a bare name that a library function has exactly
  // is the library function, not a package function of that last name in a folder.
  EXPECT_EQ(ev("instance:float(x=0.25; 'pkg:///utils/oneminus')", env), Value(42.f));
  EXPECT_EQ(ev("instance:float(x=0.25; 'pkg:///oneminus')", env), Value(0.75f));
  // Without a library function of that name, the last name still finds it.
  EXPECT_EQ(ev("instance:float(x=3.0; 'pkg:///half')", env), Value(1.5f));
  // Two package functions of that last name: an error naming both.
  fns.push_back(fns[1]);
  fns[2].identifier = "other/half";
  const std::string err = error_of("instance:float(x=3.0; 'pkg:///half')", env);
  EXPECT_NE(err.find("names package functions 'utils/half' and 'other/half'"), std::string::npos)
      << err;
  EXPECT_EQ(ev("instance:float(x=3.0; 'pkg:///other/half')", env), Value(1.5f));
}

TEST(FnEval, InstancesInlinePackageFunctions) {
  std::vector<FunctionDef> fns(2);
  fns[0].identifier = "scale_add";
  fns[0].type = ValueType::Float;
  GraphParam a;
  a.id = "a";
  a.type = ValueType::Float;
  a.default_value = 1.f;
  GraphParam k;
  k.id = "k";
  k.type = ValueType::Float;
  k.default_value = 10.f;
  fns[0].inputs = {a, k};
  fns[0].body = parse_function("add(mul(get_float1('a'), get_float1('k')), 0.5)");
  fns[1].identifier = "twice";  // calls scale_add
  fns[1].type = ValueType::Float;
  fns[1].inputs = {a};
  fns[1].body = parse_function("instance:float(a=get_float1('a'), k=2.0; 'pkg:///f/scale_add')");
  FnEnv env = params_env();
  env.functions = &fns;
  EXPECT_EQ(ev("instance:float(a=3.0, k=4.0; 'pkg:///f/scale_add')", env), Value(12.5f));
  EXPECT_EQ(ev("instance:float(a=3.0; 'pkg:///f/scale_add')", env), Value(30.5f));  // default k
  EXPECT_EQ(ev("instance:float(a=3.0; 'pkg:///f/twice?dependency=1')", env), Value(6.5f));
  // Functions in package folders are named by their path, as the instance paths name them
  // (GBT_Autotransform's 'functions/func_pts_to_pos-size'); the exact path wins over a name.
  std::vector<FunctionDef> folders = fns;
  folders[0].identifier = "functions/scale_add";
  folders[1].identifier = "scale_add";
  folders[1].inputs = {a};
  folders[1].body = parse_function("get_float1('a')");
  FnEnv fenv = params_env();
  fenv.functions = &folders;
  EXPECT_EQ(ev("instance:float(a=3.0; 'pkg:///functions/scale_add?dependency=7')", fenv),
            Value(30.5f));
  EXPECT_EQ(ev("instance:float(a=3.0; 'pkg:///scale_add?dependency=7')", fenv), Value(3.f));
  folders.pop_back();
  EXPECT_EQ(ev("instance:float(a=3.0; 'pkg:///other/scale_add')", fenv), Value(30.5f));
  // Caller variables are not visible inside the callee: there it is undefined (reads 0).
  fns[1].body = parse_function("add(get_float1('outer'), 2.0)");
  std::vector<std::string> undefined;
  env.undefined_vars = &undefined;
  EXPECT_EQ(ev("sequence(set(1.0; 'outer'), instance:float(; 'pkg:///f/twice'))", env), Value(2.f));
  EXPECT_EQ(undefined, std::vector<std::string>{"outer"});
  env.undefined_vars = nullptr;
  // Recursion, direct or through another function, is a cycle named in full.
  fns[1].body = parse_function("instance:float(a=get_float1('a'); 'pkg:///f/twice')");
  EXPECT_NE(error_of("instance:float(a=1.0; 'pkg:///f/twice')", env)
                .find("call each other in a cycle: 'twice' -> 'twice'"),
            std::string::npos);
  fns[0].body = parse_function("instance:float(a=get_float1('a'); 'pkg:///f/twice')");
  fns[1].body = parse_function("instance:float(a=get_float1('a'); 'pkg:///f/scale_add')");
  const std::string cycle = error_of("add(instance:float(a=1.0; 'pkg:///f/twice'), 1.0)", env);
  EXPECT_NE(cycle.find("cycle: 'twice' -> 'scale_add' -> 'twice'"), std::string::npos) << cycle;
  EXPECT_NE(cycle.find("calls 'twice'"), std::string::npos) << cycle;
  // A chain deeper than the nesting limit without a cycle is refused too.
  std::vector<FunctionDef> chain(kFnMaxInstanceDepth + 2);
  for (size_t k = 0; k < chain.size(); ++k) {
    chain[k].identifier = "c" + std::to_string(k);
    chain[k].body = parse_function(k + 1 < chain.size()
                                       ? "instance:float(; 'pkg:///c" + std::to_string(k + 1) + "')"
                                       : std::string("1.0"));
  }
  env.functions = &chain;
  EXPECT_NE(error_of("instance:float(; 'pkg:///c0')", env).find("nest deeper"), std::string::npos);
  env.functions = &fns;
  fns[0].body = parse_function("add(mul(get_float1('a'), get_float1('k')), 0.5)");
  EXPECT_NE(error_of("instance:float(b=1.0; 'pkg:///f/scale_add')", env).find("no input 'b'"),
            std::string::npos);
  EXPECT_NE(
      error_of("instance:float(; 'pkg:///f/nothing')", env).find("unknown function 'nothing'"),
      std::string::npos);
}

TEST(FnEval, RandIsDeterministicPerKeyAndSeed) {
  FnEnv env;
  env.seed = 42;
  env.lane_vars = {{"$pos", ValueType::Float2}};
  FnProgram p = compile_function(parse_function("rand(2.0)"), env);
  FnScratch s;
  float x[kFnLanes] = {}, y[kFnLanes] = {};
  const float* lanes[2] = {x, y};
  uint64_t keys[kFnLanes];
  for (int i = 0; i < kFnLanes; ++i) keys[i] = uint64_t(i);
  p.run({kFnLanes, lanes, keys}, s);
  std::vector<float> a(kFnLanes), b(kFnLanes);
  p.result_floats(s, 0, a.data(), kFnLanes);
  p.run({kFnLanes, lanes, keys}, s);
  p.result_floats(s, 0, b.data(), kFnLanes);
  EXPECT_EQ(a, b);
  double sum = 0;
  for (float v : a) {
    EXPECT_GE(v, 0.f);
    EXPECT_LT(v, 2.f);
    sum += v;
  }
  EXPECT_NEAR(sum / kFnLanes, 1.0, 0.15);  // mean of U[0, 2)
  EXPECT_NE(a[0], a[1]);
  env.seed = 43;
  FnProgram q = compile_function(parse_function("rand(2.0)"), env);
  q.run({kFnLanes, lanes, keys}, s);
  std::vector<float> c(kFnLanes);
  q.result_floats(s, 0, c.data(), kFnLanes);
  EXPECT_NE(a, c);
  // Two rand nodes draw independently.
  FnEnv once;
  once.seed = 42;
  FnProgram two = compile_function(parse_function("sub(rand(1.0), rand(1.0))"), once);
  EXPECT_NE(std::get<float>(two.evaluate_once(5)), 0.f);
}

TEST(FnEval, SamplersNearestBilinearWrapClamp) {
  // 2x1 gray image [0.2, 0.8] and a color one.
  Image gray(2, 1, 1);
  gray.data()[0] = 0.2f;
  gray.data()[1] = 0.8f;
  Image col(2, 1, 4);
  float cv[8] = {1, 0, 0, 1, 0, 0, 1, 0.5f};
  std::copy_n(cv, 8, col.data());
  FnEnv env;
  env.images = {&gray, &col};
  auto lum = [&](const std::string& t) { return evf(t, env); };
  EXPECT_FLOAT_EQ(lum("samplelum([0.1, 0.5]; [0, 0])"), 0.2f);  // nearest
  EXPECT_FLOAT_EQ(lum("samplelum([0.6, 0.5]; [0, 0])"), 0.8f);
  EXPECT_FLOAT_EQ(lum("samplelum([1.1, 0.5]; [0, 0])"), 0.2f);       // repeat
  EXPECT_FLOAT_EQ(lum("samplelum([-0.4, 0.5]; [0, 0])"), 0.8f);      // repeat, negative
  EXPECT_FLOAT_EQ(lum("samplelum([1.1, 0.5]; [0, 2])"), 0.8f);       // clamp
  EXPECT_FLOAT_EQ(lum("samplelum([0.5, 0.5]; [0, 1])"), 0.5f);       // bilinear between centres
  EXPECT_FLOAT_EQ(lum("samplelum([0.25, 0.5]; [0, 1])"), 0.2f);      // on a centre
  EXPECT_FLOAT_EQ(lum("samplelum([0.0, 0.5]; [0, 1])"), 0.5f);       // wraps across the edge
  EXPECT_FLOAT_EQ(lum("samplelum([0.0, 0.5]; [0, 3])"), 0.2f);       // clamped edge
  EXPECT_FLOAT_EQ(lum("samplelum([0.1, 0.5]; [1, 0])"), 1.f / 3.f);  // color: mean of RGB
  EXPECT_EQ(ev("samplecol([0.6, 0.5]; [1, 0])", env), Value(Float4{0, 0, 1, 0.5f}));
  EXPECT_EQ(ev("samplecol([0.1, 0.5]; [0, 0])", env), Value(Float4{0.2f, 0.2f, 0.2f, 1}));
  EXPECT_EQ(ev("samplecol([0.1, 0.5]; [5, 0])", env), Value(Float4{0, 0, 0, 0}));  // no input
}

TEST(FnEval, ConstantsFoldAndDeadCodeIsDropped) {
  FnProgram p = compile_function(parse_function("add(mul(2.0, 3.0), sqrt(4.0))"), params_env());
  EXPECT_TRUE(p.is_constant());
  EXPECT_EQ(p.evaluate_once(), Value(8.f));
  FnEnv env;
  env.lane_vars = {{"$pos", ValueType::Float2}};
  // seqin's value is unused after binding: no instruction survives for it.
  FnProgram q = compile_function(
      parse_function("sequence(set(sin(swizzle1(get_float2('$pos'); 0)); 'unused'), "
                     "swizzle1(get_float2('$pos'); 1))"),
      env);
  EXPECT_EQ(q.instruction_count(), 1u);  // the lane load of $pos.y
}

TEST(FnEval, BlocksMatchScalarFormula) {
  FnEnv env;
  env.lane_vars = {{"$pos", ValueType::Float2}};
  FnProgram p =
      compile_function(parse_function("v1 = get_float2('$pos'); ifelse(lr(swizzle1(v1; 0), 0.5), "
                                      "mul(swizzle1(v1; 1), 2.0), sub(1.0, swizzle1(v1; 0)))"),
                       env);
  FnScratch s;
  float x[kFnLanes], y[kFnLanes];
  for (int i = 0; i < kFnLanes; ++i) {
    x[i] = float(i) / kFnLanes;
    y[i] = float(kFnLanes - i) / kFnLanes;
  }
  const float* lanes[2] = {x, y};
  p.run({kFnLanes, lanes, nullptr}, s);
  float out[kFnLanes];
  p.result_floats(s, 0, out, kFnLanes);
  for (int i = 0; i < kFnLanes; ++i) EXPECT_EQ(out[i], x[i] < 0.5f ? y[i] * 2.f : 1.f - x[i]) << i;
  // A partial block.
  p.run({7, lanes, nullptr}, s);
  p.result_floats(s, 0, out, 7);
  EXPECT_EQ(out[6], y[6] * 2.f);
}

TEST(FnEval, ClearErrors) {
  EXPECT_EQ(error_of("add(1.0, 2)"),
            "function node 2 (add), slot 'b': expected float like slot 'a', got int");
  EXPECT_EQ(error_of("ifelse(1.0, 2.0, 3.0)"),
            "function node 3 (ifelse), slot 'condition': expected bool, got float");
  EXPECT_NE(error_of("sin(3)").find("slot 'a': expected a float type, got int"), std::string::npos);
  EXPECT_NE(error_of("frobnicate:float(a=1.0)").find("unknown opcode 'frobnicate'"),
            std::string::npos);
  EXPECT_NE(error_of("get_float2('$pos')").find("'$pos' is not available"), std::string::npos);
  EXPECT_NE(error_of("swizzle1([1.0, 2.0]; 4)").find("component index 4"), std::string::npos);
  EXPECT_NE(error_of("iswizzle2([1, 2]; [0, -1])").find("component index -1"), std::string::npos);
  EXPECT_NE(error_of("add:float2(1.0, 2.0)").find("declares result type float2"),
            std::string::npos);
  EXPECT_NE(error_of("vector4(1.0, 2.0)").find("do not make 4"), std::string::npos);
  EXPECT_NE(
      error_of("sequence(set(1.0; 'v'), get_float2('v'))").find("'v' is float, read as float2"),
      std::string::npos);
  FnEnv env = params_env({{"p", Float2{1, 2}}});
  EXPECT_NE(error_of("get_float1('p')", env).find("'p' is float2, read as float"),
            std::string::npos);
  // A cycle in the structure.
  FunctionGraph g = parse_function("neg(neg(1.0))");
  g.nodes[1].inputs["a"] = 2;
  try {
    compile_function(g, params_env());
    FAIL() << "cycle not reported";
  } catch (const UserError& e) {
    EXPECT_NE(e.diagnostic().message.find("cycle"), std::string::npos);
  }
  g.nodes[1].inputs["a"] = 17;
  EXPECT_THROW(compile_function(g, params_env()), UserError);
  FunctionGraph empty;
  EXPECT_THROW(compile_function(empty, params_env()), UserError);
}

TEST(FnEval, UnconnectedOperandsReadAsZero) {
  FunctionGraph g = parse_function("add:float(b=2.0)");
  EXPECT_EQ(compile_function(g, params_env()).evaluate_once(), Value(2.f));
  FunctionGraph v = parse_function("vector4(componentslast=[1.0, 2.0, 3.0])");
  EXPECT_EQ(compile_function(v, params_env()).evaluate_once(), Value(Float4{0, 1, 2, 3}));
}

TEST(FnEval, OpcodeTableIsFullyImplemented) {
  // Every opcode of the table type-checks and compiles with suitable operands: no opcode is
  // listed without an implementation.
  std::map<std::string, std::string> samples = {{"instance", ""}};  // covered by the instance tests
  int checked = 0;
  for (const FnOpInfo& info : fn_ops()) {
    std::string op(info.name);
    std::string q = is_library_function(op) && !std::isalpha(static_cast<unsigned char>(op[0]))
                        ? "'" + op + "'"
                        : op;
    if (op == "Discrete_[A,B]") q = "'" + op + "'";
    std::string text;
    if (info.leaf) {
      text = op.rfind("get_", 0) == 0 ? q + "('x')" : q + "()";
    } else {
      text = q + "(";
      for (size_t k = 0; k < info.slots.size(); ++k) {
        if (k) text += ", ";
        text += std::string(info.slots[k]) + "=";
        text += "1.0";
      }
      text += ")";
    }
    FnEnv env = params_env({{"x", 1.f}});
    try {
      compile_function(parse_function(text), env).evaluate_once();
      ++checked;
    } catch (const UserError& e) {
      // Type errors are fine here (1.0 does not fit every slot); unimplemented opcodes are not.
      std::string m = e.diagnostic().message;
      EXPECT_EQ(m.find("unknown opcode"), std::string::npos) << text << ": " << m;
      EXPECT_EQ(m.find("not implemented"), std::string::npos) << text << ": " << m;
    }
  }
  EXPECT_GT(checked, 40);
  EXPECT_EQ(fn_ops().size(), 100u);  // the reference's 97 + 2Pi, [-1_1]_to_[0_1], rotate_vec2
}

}  // namespace
}  // namespace mm

namespace mm {
namespace {

// Random well-wired graphs of table opcodes: compiling and running them either works or gives a
// UserError; never an internal error, a crash or a wrong-typed result.
TEST(FnEval, RandomGraphsCompileOrFailCleanly) {
  std::mt19937 rng(99);
  Image img(3, 2, 4, 0.5f);
  const auto& ops = fn_ops();
  const ValueType types[] = {ValueType::Float, ValueType::Float2, ValueType::Float4,
                             ValueType::Int,   ValueType::Int2,   ValueType::Bool};
  int compiled = 0;
  for (int it = 0; it < 4000; ++it) {
    FunctionGraph g;
    int n = 1 + int(rng() % 12);
    for (int k = 0; k < n; ++k) {
      FnNode node;
      if (k < 2 || rng() % 4 == 0) {
        ValueType t = types[rng() % 6];
        static const std::map<ValueType, std::string> ops_of = {
            {ValueType::Float, "const_float1"},  {ValueType::Float2, "const_float2"},
            {ValueType::Float4, "const_float4"}, {ValueType::Int, "const_int1"},
            {ValueType::Int2, "const_int2"},     {ValueType::Bool, "const_bool"}};
        node.op = rng() % 3 ? ops_of.at(t) : (rng() % 2 ? "get_float2" : "get_float1");
        if (node.op == "get_float2") node.data[node.op] = std::string("$pos");
        if (node.op == "get_float1") node.data[node.op] = std::string("p");
        node.type = *implied_result_type(node.op, {});
      } else {
        const FnOpInfo& info = ops[rng() % ops.size()];
        node.op = std::string(info.name);
        std::map<std::string, ValueType> operand_types;
        for (auto s : info.slots) {
          int src = int(rng() % k);
          node.inputs[std::string(s)] = src;
          operand_types[std::string(s)] = g.nodes[src].type;
        }
        if (info.leaf && node.op.rfind("get_", 0) == 0)
          node.data[node.op] = std::string(rng() % 2 ? "p" : "$pos");
        if (node.op.find("swizzle") != std::string::npos && rng() % 2)
          node.data[node.op] = int32_t(rng() % 3);
        if (node.op == "set") node.data["set"] = std::string("p");
        if (node.op.rfind("sample", 0) == 0)
          node.data[node.op] = Int2{int32_t(rng() % 3), int32_t(rng() % 4)};
        node.type = implied_result_type(node.op, operand_types).value_or(ValueType::Float);
      }
      g.nodes.push_back(std::move(node));
    }
    g.root = n - 1;
    FnEnv env;
    env.lane_vars = {{"$pos", ValueType::Float2}};
    env.images = {&img};
    env.lookup = [](std::string_view name) -> std::optional<Value> {
      if (name == "p") return 0.25f;
      return std::nullopt;
    };
    try {
      FnProgram p = compile_function(g, env);
      FnScratch s;
      float x[4] = {0.1f, 0.5f, 0.9f, -3.f}, y[4] = {0.2f, 0.7f, 1e9f, NAN};
      const float* lanes[2] = {x, y};
      uint64_t keys[4] = {0, 1, 2, 3};
      p.run({4, lanes, keys}, s);
      for (int l = 0; l < 4; ++l) EXPECT_EQ(type_of(p.lane_value(s, l)), p.type());
      EXPECT_EQ(p.type(), g.nodes[g.root].type);
      ++compiled;
    } catch (const UserError&) {
    }
  }
  EXPECT_GT(compiled, 400);
}

}  // namespace
}  // namespace mm
