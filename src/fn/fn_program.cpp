#include "fn/fn_program.h"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstring>
#include <map>

#include "core/diagnostic.h"
#include "core/hash.h"
#include "fn/fn_typecheck.h"
#include "graph/function_graph.h"

namespace mm {

namespace {

// Scalar semantics, shared by the block evaluator and constant folding.
inline float f_mod(float a, float b) {
  return b == 0.f ? 0.f : a - b * std::floor(a / b);
}
inline float f_global_random(float seed) {
  // Library GlobalRandom: a fixed hash of the seed (double precision as in the reference).
  double s = std::fmod(double(seed) + 4321.0, 65536.0);
  if (s < 0) s += 65536.0;
  double r = 1234.0 * 34359738368.0 / (s + 4321.0);
  r = (std::fmod(r, 1e6) - std::fmod(r, 100.0)) * 0.01;
  r *= r;
  r = (std::fmod(r, 1e6) - std::fmod(r, 100.0)) * 1e-6;
  return float(r);
}
inline int32_t i_wrap(int64_t v) {
  return static_cast<int32_t>(static_cast<uint32_t>(v));
}
inline int32_t i_div(int32_t a, int32_t b) {
  if (b == 0) return 0;  // defined result instead of a trap
  if (a == INT32_MIN && b == -1) return INT32_MIN;
  return a / b;  // C-style truncation
}
inline int32_t i_mod(int32_t a, int32_t b) {
  if (b == 0 || b == -1) return 0;
  int32_t r = a % b;
  return (r != 0 && ((r < 0) != (b < 0))) ? r + b : r;  // floored, sign of the divisor
}
inline int32_t f_to_i(float x) {
  if (!(x == x)) return 0;
  if (x >= 2147483520.f) return INT32_MAX;
  if (x <= -2147483648.f) return INT32_MIN;
  return static_cast<int32_t>(x);  // truncation toward zero
}

#define MM_FN_F1(X)       \
  X(Neg, -a)              \
  X(Abs, std::fabs(a))    \
  X(Floor, std::floor(a)) \
  X(Ceil, std::ceil(a))   \
  X(Sqrt, std::sqrt(a))   \
  X(Exp, std::exp(a))     \
  X(Log, std::log(a))     \
  X(Log2, std::log2(a))   \
  X(Sin, std::sin(a))     \
  X(Cos, std::cos(a))     \
  X(Tan, std::tan(a))     \
  X(Pow2, std::exp2(a))   \
  X(GRand, f_global_random(a))

#define MM_FN_F2(X)      \
  X(Add, a + b)          \
  X(Sub, a - b)          \
  X(Mul, a* b)           \
  X(Div, a / b)          \
  X(Mod, f_mod(a, b))    \
  X(Min, std::min(a, b)) \
  X(Max, std::max(a, b)) \
  X(Atan2, std::atan2(a, b))

#define MM_FN_FCMP(X) \
  X(FEq, a == b)      \
  X(FNe, a != b)      \
  X(FGt, a > b)       \
  X(FGe, a >= b)      \
  X(FLt, a < b)       \
  X(FLe, a <= b)

#define MM_FN_I1(X)                                      \
  X(INeg, i_wrap(-int64_t(a)))                           \
  X(IAbs, a == INT32_MIN ? INT32_MIN : (a < 0 ? -a : a)) \
  X(Not, a ? 0 : 1)

#define MM_FN_I2(X)               \
  X(IAdd, i_wrap(int64_t(a) + b)) \
  X(ISub, i_wrap(int64_t(a) - b)) \
  X(IMul, i_wrap(int64_t(a) * b)) \
  X(IDiv, i_div(a, b))            \
  X(IMod, i_mod(a, b))            \
  X(IMin, std::min(a, b))         \
  X(IMax, std::max(a, b))         \
  X(IEq, a == b)                  \
  X(INe, a != b)                  \
  X(IGt, a > b)                   \
  X(IGe, a >= b)                  \
  X(ILt, a < b)                   \
  X(ILe, a <= b)                  \
  X(And, (a && b) ? 1 : 0)        \
  X(Or, (a || b) ? 1 : 0)

enum Op : uint8_t {
#define X(name, expr) name,
  MM_FN_F1(X) MM_FN_F2(X) MM_FN_FCMP(X) MM_FN_I1(X) MM_FN_I2(X)
#undef X
      Lerp,
  FSel,
  ISel,
  IToF,
  FToI,
  Rand,
  Lane,
  SampleLum,
  SampleCol,
};

enum class Kind { F1, F2, FCmp, I1, I2, Other };
Kind kind_of(uint8_t op) {
  switch (op) {
#define X(name, expr) case name:
    MM_FN_F1(X) return Kind::F1;
    MM_FN_F2(X) return Kind::F2;
    MM_FN_FCMP(X) return Kind::FCmp;
    MM_FN_I1(X) return Kind::I1;
    MM_FN_I2(X) return Kind::I2;
#undef X
    default:
      return Kind::Other;
  }
}

float fold_f1(uint8_t op, float a) {
  switch (op) {
#define X(name, expr) \
  case name:          \
    return expr;
    MM_FN_F1(X)
#undef X
  }
  return 0.f;
}
float fold_f2(uint8_t op, float a, float b) {
  switch (op) {
#define X(name, expr) \
  case name:          \
    return expr;
    MM_FN_F2(X)
#undef X
  }
  return 0.f;
}
int32_t fold_fcmp(uint8_t op, float a, float b) {
  switch (op) {
#define X(name, expr) \
  case name:          \
    return (expr) ? 1 : 0;
    MM_FN_FCMP(X)
#undef X
  }
  return 0;
}
int32_t fold_i1(uint8_t op, int32_t a) {
  switch (op) {
#define X(name, expr) \
  case name:          \
    return expr;
    MM_FN_I1(X)
#undef X
  }
  return 0;
}
int32_t fold_i2(uint8_t op, int32_t a, int32_t b) {
  switch (op) {
#define X(name, expr) \
  case name:          \
    return int32_t(expr);
    MM_FN_I2(X)
#undef X
  }
  return 0;
}

std::atomic<uint64_t> g_program_ids{1};

using Reg = FnProgram::Reg;
using Instr = FnProgram::Instr;

// A compiled value: its type and one register per component (strings are compile-time only).
struct CVal {
  ValueType type = ValueType::Float;
  std::vector<Reg> c;
  std::string s;
};

class Compiler {
 public:
  Compiler(FnProgram& p, const FnEnv& env) : p_(p), env_(env) {}

  struct Frame {
    std::map<std::string, CVal> vars;  // set variables and function inputs
  };

  CVal graph(const FunctionGraph& g, Frame& frame, int depth) {
    FnTyping typing = typecheck_function(g, env_.functions);
    std::vector<CVal> memo(g.nodes.size());
    for (int i : typing.order) {
      memo[i] = node(g, i, typing, memo, frame, depth);
    }
    return memo[g.root];
  }

  // --- registers and emission -------------------------------------------------------------
  Reg fconst(float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    auto [it, added] = fconst_index_.emplace(bits, int(p_.fconst_.size()));
    if (added) p_.fconst_.push_back(v);
    return {false, it->second};
  }
  Reg iconst(int32_t v) {
    auto [it, added] = iconst_index_.emplace(v, int(p_.iconst_.size()));
    if (added) p_.iconst_.push_back(v);
    return {true, it->second};
  }
  // Temporaries are numbered from kTempBase and renumbered after constants are known.
  static constexpr int32_t kTempBase = 1 << 28;
  bool is_const(Reg r) const { return r.k < kTempBase; }
  float fval(Reg r) const { return p_.fconst_[r.k]; }
  int32_t ival(Reg r) const { return p_.iconst_[r.k]; }
  Reg ftemp() { return {false, kTempBase + nftemp_++}; }
  Reg itemp() { return {true, kTempBase + nitemp_++}; }
  void emit(uint8_t op, Reg d, Reg a = {}, Reg b = {}, Reg c = {}, uint64_t imm = 0) {
    if (int(p_.code_.size()) >= kFnMaxInstructions)
      throw UserError("", "",
                      "function is too large after inlining (over " +
                          std::to_string(kFnMaxInstructions) + " instructions)");
    p_.code_.push_back({op, d.k, a.k, b.k, c.k, imm});
  }

  Reg f1(uint8_t op, Reg a) {
    if (is_const(a)) return fconst(fold_f1(op, fval(a)));
    Reg d = ftemp();
    emit(op, d, a);
    return d;
  }
  Reg f2(uint8_t op, Reg a, Reg b) {
    if (is_const(a) && is_const(b)) return fconst(fold_f2(op, fval(a), fval(b)));
    Reg d = ftemp();
    emit(op, d, a, b);
    return d;
  }
  Reg fcmp(uint8_t op, Reg a, Reg b) {
    if (is_const(a) && is_const(b)) return iconst(fold_fcmp(op, fval(a), fval(b)));
    Reg d = itemp();
    emit(op, d, a, b);
    return d;
  }
  Reg i1(uint8_t op, Reg a) {
    if (is_const(a)) return iconst(fold_i1(op, ival(a)));
    Reg d = itemp();
    emit(op, d, a);
    return d;
  }
  Reg i2(uint8_t op, Reg a, Reg b) {
    if (is_const(a) && is_const(b)) return iconst(fold_i2(op, ival(a), ival(b)));
    Reg d = itemp();
    emit(op, d, a, b);
    return d;
  }
  Reg lerp(Reg a, Reg b, Reg x) {
    if (is_const(a) && is_const(b) && is_const(x))
      return fconst((1.f - fval(x)) * fval(a) + fval(x) * fval(b));
    Reg d = ftemp();
    emit(Lerp, d, a, b, x);
    return d;
  }
  Reg select(Reg c, Reg a, Reg b) {
    if (is_const(c)) return ival(c) ? a : b;
    if (a.k == b.k && a.is_int == b.is_int) return a;
    Reg d = a.is_int ? itemp() : ftemp();
    emit(a.is_int ? ISel : FSel, d, c, a, b);
    return d;
  }
  Reg to_f(Reg a) {
    if (is_const(a)) return fconst(float(ival(a)));
    Reg d = ftemp();
    emit(IToF, d, a);
    return d;
  }
  Reg to_i(Reg a) {
    if (is_const(a)) return iconst(f_to_i(fval(a)));
    Reg d = itemp();
    emit(FToI, d, a);
    return d;
  }
  Reg rand01() {
    Reg d = ftemp();
    emit(Rand, d, fconst(1.f), {}, {}, mix64(env_.seed ^ mix64(++rand_sites_)));
    return d;
  }

  CVal constant(const Value& v) {
    CVal r;
    r.type = type_of(v);
    if (r.type == ValueType::String) {
      r.s = std::get<std::string>(v);
      return r;
    }
    int n = component_count(r.type);
    if (n == 0)
      throw UserError(
          "", "", "a " + std::string(type_name(r.type)) + " value cannot be used in a function");
    for (int k = 0; k < n; ++k) {
      if (is_float_type(r.type))
        r.c.push_back(fconst(float(component(v, k))));
      else
        r.c.push_back(iconst(int32_t(component(v, k))));
    }
    return r;
  }

  // --- nodes -----------------------------------------------------------------------------
  [[noreturn]] void fail(const FunctionGraph& g, int i, const std::string& msg) {
    throw UserError("", "",
                    "function node " + std::to_string(i) + " (" + g.nodes[i].op + "): " + msg);
  }

  CVal node(const FunctionGraph& g, int i, const FnTyping& t, const std::vector<CVal>& memo,
            Frame& frame, int depth) {
    const FnNode& n = g.nodes[i];
    auto operand = [&](const std::string& slot) -> CVal {
      if (auto it = n.inputs.find(slot); it != n.inputs.end()) return memo[it->second];
      auto st = t.slot_types[i].find(slot);
      ValueType ty = st == t.slot_types[i].end() ? ValueType::Float : st->second;
      return constant(zero_value(ty));
    };
    if (n.op == "instance") return instance(g, i, t, memo, frame, depth);
    return op(g, i, n.op, n, t.types[i], operand, frame);
  }

  template <typename Operand>
  CVal op(const FunctionGraph& g, int i, const std::string& op, const FnNode& n, ValueType rt,
          Operand& operand, Frame& frame) {
    CVal r;
    r.type = rt;
    auto map1 = [&](const CVal& a, auto fn) {
      for (size_t k = 0; k < a.c.size(); ++k) r.c.push_back(fn(a.c[k]));
      return r;
    };
    auto map2 = [&](const CVal& a, const CVal& b, auto fn) {
      for (size_t k = 0; k < a.c.size(); ++k) r.c.push_back(fn(a.c[k], b.c[k]));
      return r;
    };
    static const std::map<std::string, std::pair<uint8_t, uint8_t>> arith = {
        {"add", {Add, IAdd}}, {"sub", {Sub, ISub}}, {"mul", {Mul, IMul}}, {"div", {Div, IDiv}},
        {"mod", {Mod, IMod}}, {"min", {Min, IMin}}, {"max", {Max, IMax}}};
    if (auto it = arith.find(op); it != arith.end()) {
      CVal a = operand("a"), b = operand("b");
      bool in = is_int_type(a.type);
      uint8_t code = in ? it->second.second : it->second.first;
      return map2(a, b, [&](Reg x, Reg y) { return in ? i2(code, x, y) : f2(code, x, y); });
    }
    static const std::map<std::string, uint8_t> unary = {
        {"floor", Floor}, {"ceil", Ceil}, {"sqrt", Sqrt}, {"exp", Exp}, {"log", Log},
        {"log2", Log2},   {"sin", Sin},   {"cos", Cos},   {"tan", Tan}, {"pow2", Pow2}};
    if (auto it = unary.find(op); it != unary.end())
      return map1(operand("a"), [&](Reg x) { return f1(it->second, x); });
    if (op == "neg" || op == "abs") {
      CVal a = operand("a");
      bool in = is_int_type(a.type);
      uint8_t code = op == "neg" ? (in ? INeg : Neg) : (in ? IAbs : Abs);
      return map1(a, [&](Reg x) { return in ? i1(code, x) : f1(code, x); });
    }
    if (op == "dot") {
      CVal a = operand("a"), b = operand("b");
      Reg acc = f2(Mul, a.c[0], b.c[0]);
      for (size_t k = 1; k < a.c.size(); ++k) acc = f2(Add, acc, f2(Mul, a.c[k], b.c[k]));
      r.c = {acc};
      return r;
    }
    if (op == "lerp") {
      CVal a = operand("a"), b = operand("b"), x = operand("x");
      for (size_t k = 0; k < a.c.size(); ++k)
        r.c.push_back(lerp(a.c[k], b.c[k], x.c[x.c.size() == 1 ? 0 : k]));
      return r;
    }
    if (op == "mulscalar") {
      CVal a = operand("a"), s = operand("scalar");
      return map1(a, [&](Reg x) { return f2(Mul, x, s.c[0]); });
    }
    static const std::map<std::string, std::pair<uint8_t, uint8_t>> cmp = {
        {"eq", {FEq, IEq}},   {"noteq", {FNe, INe}}, {"gt", {FGt, IGt}},
        {"gteq", {FGe, IGe}}, {"lr", {FLt, ILt}},    {"lreq", {FLe, ILe}}};
    if (auto it = cmp.find(op); it != cmp.end()) {
      CVal a = operand("a"), b = operand("b");
      bool fl = is_float_type(a.type);
      r.c = {fl ? fcmp(it->second.first, a.c[0], b.c[0]) : i2(it->second.second, a.c[0], b.c[0])};
      return r;
    }
    if (op == "and" || op == "or") {
      r.c = {i2(op == "and" ? And : Or, operand("a").c[0], operand("b").c[0])};
      return r;
    }
    if (op == "not") {
      r.c = {i1(Not, operand("a").c[0])};
      return r;
    }
    if (op == "ifelse") {
      // Eager: both branches are computed (they are side-effect free), then selected per lane.
      CVal c = operand("condition"), a = operand("ifpath"), b = operand("elsepath");
      if (a.type == ValueType::String) return is_const(c.c[0]) && !ival(c.c[0]) ? b : a;
      return map2(a, b, [&](Reg x, Reg y) { return select(c.c[0], x, y); });
    }
    if (op == "sequence") return operand("seqlast");
    if (op == "passthrough") return operand("input");
    if (op == "set") {
      CVal v = operand("value");
      frame.vars[std::get<std::string>(n.data.at("set"))] = v;
      return v;
    }
    if (op.rfind("swizzle", 0) == 0 || op.rfind("iswizzle", 0) == 0) {
      CVal v = operand("vector");
      int k = op.back() - '0';
      auto it = n.data.find(op);
      for (int c = 0; c < k; ++c) {
        int idx = it == n.data.end() ? (k == 1 ? 0 : c) : int(component(it->second, c));
        // Lanes past the input's width read zero (see the type checker).
        if (idx >= int(v.c.size()))
          r.c.push_back(op[0] == 'i' ? iconst(0) : fconst(0.f));
        else
          r.c.push_back(v.c[idx]);
      }
      return r;
    }
    if (op.rfind("vector", 0) == 0 || op.rfind("ivector", 0) == 0) {
      CVal a = operand("componentsin"), b = operand("componentslast");
      r.c = a.c;
      r.c.insert(r.c.end(), b.c.begin(), b.c.end());
      return r;
    }
    if (op.rfind("tofloat", 0) == 0) return map1(operand("value"), [&](Reg x) { return to_f(x); });
    if (op.rfind("toint", 0) == 0) return map1(operand("value"), [&](Reg x) { return to_i(x); });
    if (op.rfind("const_", 0) == 0) {
      auto it = n.data.find(op);
      return constant(it == n.data.end() ? zero_value(rt) : it->second);
    }
    if (op.rfind("get_", 0) == 0) return get(g, i, std::get<std::string>(n.data.at(op)), rt, frame);
    if (op == "rand") {
      Reg u = rand01();
      r.c = {f2(Mul, u, operand("a").c[0])};
      return r;
    }
    if (op == "atan2") {
      CVal a = operand("a");
      r.c = {f2(Atan2, a.c[1], a.c[0])};
      return r;
    }
    if (op == "cartesian") {
      Reg th = operand("theta").c[0], rho = operand("rho").c[0];
      r.c = {f2(Mul, rho, f1(Cos, th)), f2(Mul, rho, f1(Sin, th))};
      return r;
    }
    if (op == "samplelum" || op == "samplecol") {
      CVal pos = operand("pos");
      Int2 d{0, 0};
      if (auto it = n.data.find(op); it != n.data.end()) d = std::get<Int2>(it->second);
      bool col = op == "samplecol";
      Reg dst = ftemp();
      if (col)
        for (int k = 1; k < 4; ++k) ftemp();  // four consecutive registers
      emit(col ? SampleCol : SampleLum, dst, pos.c[0], pos.c[1], {false, d[1]}, uint64_t(d[0]));
      for (int k = 0; k < (col ? 4 : 1); ++k) r.c.push_back({false, dst.k + k});
      return r;
    }
    return library(g, i, op, rt, operand);
  }

  template <typename Operand>
  CVal library(const FunctionGraph& g, int i, const std::string& op, ValueType rt,
               Operand& operand) {
    CVal r;
    r.type = rt;
    const float pi = 3.14159265358979f;
    auto x = [&](const char* s) { return operand(s).c[0]; };
    if (op == "Pi") {
      r.c = {fconst(pi)};
    } else if (op == "rotate_vec2") {
      // Rotation about the pivot by an angle in turns (the corpus feeds angle-widget values).
      CVal v = operand("vec2"), pv = operand("pivot");
      Reg a = f2(Mul, x("angle"), fconst(2.f * pi)), c = f1(Cos, a), s = f1(Sin, a);
      Reg dx = f2(Sub, v.c[0], pv.c[0]), dy = f2(Sub, v.c[1], pv.c[1]);
      r.c = {f2(Add, pv.c[0], f2(Sub, f2(Mul, c, dx), f2(Mul, s, dy))),
             f2(Add, pv.c[1], f2(Add, f2(Mul, s, dx), f2(Mul, c, dy)))};
    } else if (op == "2Pi") {
      r.c = {fconst(2.f * pi)};
    } else if (op == "[-1_1]_to_[0_1]") {
      r.c = {f2(Add, f2(Mul, x("Input"), fconst(0.5f)), fconst(0.5f))};
    } else if (op == "Degrees_to_Turn") {
      r.c = {f2(Div, x("input"), fconst(360.f))};
    } else if (op == "deg_to_rad") {
      r.c = {f2(Mul, x("deg"), fconst(pi / 180.f))};
    } else if (op == "oneminus") {
      r.c = {f2(Sub, fconst(1.f), x("x"))};
    } else if (op == "[0_1]_to_[1_0]") {
      r.c = {f2(Sub, fconst(1.f), x("Input"))};
    } else if (op == "booleanToFloat1") {
      r.c = {to_f(x("Boolean"))};
    } else if (op == "Equality_Boolean") {
      r.c = {i2(IEq, x("A"), x("B"))};
    } else if (op == "ParityTest") {
      Reg k = to_i(f2(Add, x("Input"), fconst(0.5f)));
      r.c = {i2(IGt, i2(IMod, k, iconst(2)), iconst(0))};
    } else if (op == "EvenCount" || op == "OddCount") {
      Reg h = f2(Div, f1(Floor, x("Input")), fconst(2.f));
      r.c = {f1(op == "EvenCount" ? Ceil : Floor, h)};
    } else if (op == "RotationMatrix") {
      Reg w = x("RotationW"), c = f1(Cos, w), s = f1(Sin, w);
      r.c = {c, f1(Neg, s), s, c};
    } else if (op == "ScaleMatrix") {
      CVal s = operand("ScaleUV");
      r.c = {f2(Div, fconst(100.f), s.c[0]), fconst(0.f), fconst(0.f),
             f2(Div, fconst(100.f), s.c[1])};
    } else if (op == "rotate_position") {
      CVal p = operand("position");
      Reg a = x("angle"), c = f1(Cos, a), s = f1(Sin, a);
      r.c = {f2(Sub, f2(Mul, c, p.c[0]), f2(Mul, s, p.c[1])),
             f2(Add, f2(Mul, s, p.c[0]), f2(Mul, c, p.c[1]))};
    } else if (op == "directionToNormal") {
      Reg d = f2(Mul, x("Direction"), fconst(2.f * pi));
      Reg s = f1(Sin, f2(Mul, x("slopeAngle"), fconst(2.f * pi)));
      Reg f = select(x("yUp"), fconst(-1.f), fconst(1.f));
      Reg half = fconst(0.5f);
      Reg nx = f2(Add, f2(Mul, f1(Neg, f2(Mul, f1(Cos, d), s)), half), half);
      Reg ny = f2(Add, f2(Mul, f2(Mul, f, f2(Mul, f1(Sin, d), s)), half), half);
      r.c = {nx, ny, fconst(1.f), fconst(1.f)};
    } else if (op == "GlobalRandom") {
      r.c = {f2(Mul, x("Input"), f1(GRand, x("Seed")))};
    } else if (op == "clamp") {
      r.c = {f2(Min, f2(Max, x("input"), x("min")), x("max"))};
    } else if (op == "merge_float3") {
      r.c = {x("x"), x("y"), x("z")};
    } else if (op == "merge_float4") {
      r.c = {x("x"), x("y"), x("z"), x("w")};
    } else if (op == "matrix_invert") {
      // 2x2 matrix (a, b, c, d) row-major: inverse (d, -b, -c, a) / det.
      CVal m = operand("matrix22");
      Reg det = f2(Sub, f2(Mul, m.c[0], m.c[3]), f2(Mul, m.c[1], m.c[2]));
      r.c = {f2(Div, m.c[3], det), f2(Div, f1(Neg, m.c[1]), det), f2(Div, f1(Neg, m.c[2]), det),
             f2(Div, m.c[0], det)};
    } else if (op == "divide_float2") {
      CVal v = operand("input");
      Reg sc = x("scalar");
      r.c = {f2(Div, v.c[0], sc), f2(Div, v.c[1], sc)};
    } else if (op == "Equality_Float4") {
      CVal a = operand("A"), b = operand("B");
      Reg e = fcmp(FEq, a.c[0], b.c[0]);
      for (int k = 1; k < 4; ++k) e = i2(And, e, fcmp(FEq, a.c[k], b.c[k]));
      r.c = {e};
    } else if (op == "TileMatrix") {
      // Repeats the image tiles_xy times: the transformation matrix scales sampling positions.
      CVal t = operand("tiles_xy");
      r.c = {t.c[0], fconst(0.f), fconst(0.f), t.c[1]};
    } else if (op == "temperature_to_rgb") {
      // Black-body colour of a temperature in kelvin (Tanner Helland's fit of the CIE data),
      // each channel in [0, 1].
      Reg t = f2(Div, f2(Min, f2(Max, x("temperature"), fconst(1000.f)), fconst(40000.f)),
                 fconst(100.f));
      auto powc = [&](Reg a, float e) { return f1(Exp, f2(Mul, f1(Log, a), fconst(e))); };
      auto unit = [&](Reg v) {
        return f2(Div, f2(Min, f2(Max, v, fconst(0.f)), fconst(255.f)), fconst(255.f));
      };
      Reg warm = fcmp(FLe, t, fconst(66.f));
      Reg t60 = f2(Max, f2(Sub, t, fconst(60.f)), fconst(1e-6f));
      Reg red =
          select(warm, fconst(255.f), f2(Mul, fconst(329.698727446f), powc(t60, -0.1332047592f)));
      Reg green = select(
          warm, f2(Sub, f2(Mul, fconst(99.4708025861f), f1(Log, t)), fconst(161.1195681661f)),
          f2(Mul, fconst(288.1221695283f), powc(t60, -0.0755148492f)));
      Reg t10 = f2(Max, f2(Sub, t, fconst(10.f)), fconst(1e-6f));
      Reg blue = select(
          fcmp(FGe, t, fconst(66.f)), fconst(255.f),
          select(fcmp(FLe, t, fconst(19.f)), fconst(0.f),
                 f2(Sub, f2(Mul, fconst(138.5177312231f), f1(Log, t10)), fconst(305.0447927307f))));
      r.c = {unit(red), unit(green), unit(blue)};
    } else if (op == "RGBtoHSV") {
      // Hue in turns [0, 1), saturation and value in [0, 1].
      CVal c = operand("rgb");
      Reg rr = c.c[0], gg = c.c[1], bb = c.c[2];
      Reg mx = f2(Max, rr, f2(Max, gg, bb)), mn = f2(Min, rr, f2(Min, gg, bb));
      Reg d = f2(Sub, mx, mn);
      Reg flat = fcmp(FLe, d, fconst(0.f));
      Reg dd = select(flat, fconst(1.f), d);
      Reg hr = f2(Div, f2(Sub, gg, bb), dd);
      Reg hg = f2(Add, f2(Div, f2(Sub, bb, rr), dd), fconst(2.f));
      Reg hb = f2(Add, f2(Div, f2(Sub, rr, gg), dd), fconst(4.f));
      Reg h6 = select(fcmp(FEq, mx, rr), hr, select(fcmp(FEq, mx, gg), hg, hb));
      Reg h = select(flat, fconst(0.f), f2(Mod, f2(Div, h6, fconst(6.f)), fconst(1.f)));
      Reg sat =
          select(fcmp(FGt, mx, fconst(0.f)),
                 f2(Div, d, select(fcmp(FGt, mx, fconst(0.f)), mx, fconst(1.f))), fconst(0.f));
      r.c = {h, sat, mx};
    } else if (op == "HSVtoRGB") {
      // channel(n) = v - v s clamp(min(k, 4 - k), 0, 1) with k = (n + 6 h) mod 6, n = 5, 3, 1.
      CVal c = operand("hsv");
      Reg h6 = f2(Mul, c.c[0], fconst(6.f)), vs = f2(Mul, c.c[2], c.c[1]);
      for (float nn : {5.f, 3.f, 1.f}) {
        Reg k = f2(Mod, f2(Add, h6, fconst(nn)), fconst(6.f));
        Reg w = f2(Max, fconst(0.f), f2(Min, fconst(1.f), f2(Min, k, f2(Sub, fconst(4.f), k))));
        r.c.push_back(f2(Sub, c.c[2], f2(Mul, vs, w)));
      }
    } else if (auto sw = library_switch(op)) {
      // 0-based selection (the corpus' comboboxes list 0 = value_1); out of range clamps.
      Reg sel = x("input_selection");
      CVal acc = operand("value_1");
      for (int k = 2; k <= sw->second; ++k) {
        CVal vk = operand("value_" + std::to_string(k));
        Reg pick = i2(IGe, sel, iconst(k - 1));
        for (size_t q = 0; q < acc.c.size(); ++q) acc.c[q] = select(pick, vk.c[q], acc.c[q]);
      }
      r.c = acc.c;
    } else if (op == "Discrete_[A,B]") {
      CVal a = operand("A"), b = operand("B");
      Reg u = rand01();
      Reg pick_a = fcmp(FLe, x("Probability"), u);
      for (size_t k = 0; k < a.c.size(); ++k) r.c.push_back(select(pick_a, a.c[k], b.c[k]));
    } else {
      fail(g, i, "opcode '" + op + "' is not implemented");
    }
    return r;
  }

  CVal get(const FunctionGraph& g, int i, const std::string& name, ValueType want, Frame& frame) {
    auto typed = [&](CVal v, const char* where) {
      if (v.type != want)
        fail(g, i,
             std::string(where) + " '" + name + "' is " + std::string(type_name(v.type)) +
                 ", read as " + std::string(type_name(want)));
      return v;
    };
    if (auto it = frame.vars.find(name); it != frame.vars.end())
      return typed(it->second, "variable");
    int comp = 0;
    for (const auto& [lname, lt] : env_.lane_vars) {
      if (lname == name) {
        CVal v;
        v.type = lt;
        for (int k = 0; k < component_count(lt); ++k) {
          Reg d = ftemp();
          emit(Lane, d, {}, {}, {}, uint64_t(comp + k));
          v.c.push_back(d);
        }
        return typed(v, "built-in");
      }
      comp += component_count(lt);
    }
    if (env_.lookup)
      if (std::optional<Value> v = env_.lookup(name)) {
        if (type_of(*v) == want) return constant(*v);
        if (auto conv = convert_value(*v, want);
            conv && component_count(type_of(*v)) == component_count(want))
          return constant(*conv);
        fail(g, i,
             "'" + name + "' is " + std::string(type_name(type_of(*v))) + ", read as " +
                 std::string(type_name(want)));
      }
    if (!name.empty() && name[0] == '$')
      fail(g, i, "built-in variable '" + name + "' is not available here");
    // One rule for every kind of function: a variable nobody defines (typically a graph
    // parameter deleted after the function was written) reads as the zero of its type, as in
    // Designer, which reports it on its console and computes on; the caller warns.
    if (env_.undefined_vars) env_.undefined_vars->push_back(name);
    return constant(zero_value(want));
  }

  CVal instance(const FunctionGraph& g, int i, const FnTyping& t, const std::vector<CVal>& memo,
                Frame& frame, int depth) {
    const FnNode& n = g.nodes[i];
    std::string name = instance_callee_name(std::get<std::string>(n.data.at("instance")));
    auto operand = [&](const std::string& slot) -> CVal {
      if (auto it = n.inputs.find(slot); it != n.inputs.end()) return memo[it->second];
      auto st = t.slot_types[i].find(slot);
      return constant(zero_value(st == t.slot_types[i].end() ? ValueType::Float : st->second));
    };
    if (env_.functions)
      if (const FunctionDef* fp = find_package_function(
              *env_.functions, std::get<std::string>(n.data.at("instance")))) {
        const FunctionDef& f = *fp;
        // A call of a function that is being inlined is a cycle (a function graph cannot
        // recurse: there is no loop construct to stop it); name the whole chain.
        if (std::find(calls_.begin(), calls_.end(), name) != calls_.end()) {
          std::string chain;
          for (auto it = std::find(calls_.begin(), calls_.end(), name); it != calls_.end(); ++it)
            chain += "'" + *it + "' -> ";
          fail(g, i, "package functions call each other in a cycle: " + chain + "'" + name + "'");
        }
        if (depth + 1 > kFnMaxInstanceDepth)
          fail(g, i, "function calls nest deeper than " + std::to_string(kFnMaxInstanceDepth));
        Frame callee;
        for (const GraphParam& q : f.inputs) {
          if (n.inputs.count(q.id)) {
            callee.vars[q.id] = operand(q.id);
          } else {
            auto v = convert_value(q.default_value, q.type);
            callee.vars[q.id] = constant(v ? *v : zero_value(q.type));
          }
        }
        calls_.push_back(name);
        CVal r;
        try {
          r = graph(f.body, callee, depth + 1);
        } catch (const UserError& e) {
          // Errors inside an inlined function say which function and which call.
          Diagnostic d = e.diagnostic();
          d.message = "function node " + std::to_string(i) + " (instance) calls '" + name +
                      "': " + d.message;
          throw UserError(d);
        }
        calls_.pop_back();
        if (r.type != n.type && !n.data.count(kFnRawTypeKey))
          fail(g, i,
               "function '" + name + "' returns " + std::string(type_name(r.type)) +
                   ", the call declares " + std::string(type_name(n.type)));
        return r;
      }
    return library(g, i, name, t.types[i], operand);
  }

  FnProgram& p_;
  const FnEnv& env_;
  std::map<uint32_t, int> fconst_index_;
  std::map<int32_t, int> iconst_index_;
  int nftemp_ = 0, nitemp_ = 0;
  uint64_t rand_sites_ = 0;
  std::vector<std::string> calls_;  // package functions being inlined, outermost first

 public:
  // Removes instructions whose results are unused and renumbers temporaries after constants.
  void finish() {
    const int fbase = int(p_.fconst_.size()), ibase = int(p_.iconst_.size());
    std::vector<char> flive(nftemp_, 0), ilive(nitemp_, 0);
    auto mark = [&](Reg r) {
      if (r.k >= kTempBase) (r.is_int ? ilive : flive)[r.k - kTempBase] = 1;
    };
    for (Reg r : p_.result_) mark(r);
    struct Shape {
      bool d_int;
      int nd;
      bool a, a_int, b, b_int, c, c_int;
    };
    auto shape = [](uint8_t op) -> Shape {
      switch (kind_of(op)) {
        case Kind::F1:
          return {false, 1, true, false, false, false, false, false};
        case Kind::F2:
          return {false, 1, true, false, true, false, false, false};
        case Kind::FCmp:
          return {true, 1, true, false, true, false, false, false};
        case Kind::I1:
          return {true, 1, true, true, false, false, false, false};
        case Kind::I2:
          return {true, 1, true, true, true, true, false, false};
        default:
          break;
      }
      switch (op) {
        case Lerp:
          return {false, 1, true, false, true, false, true, false};
        case FSel:
          return {false, 1, true, true, true, false, true, false};
        case ISel:
          return {true, 1, true, true, true, true, true, true};
        case IToF:
          return {false, 1, true, true, false, false, false, false};
        case FToI:
          return {true, 1, true, false, false, false, false, false};
        case Rand:
          return {false, 1, true, false, false, false, false, false};
        case Lane:
          return {false, 1, false, false, false, false, false, false};
        case SampleLum:
          return {false, 1, true, false, true, false, false, false};
        case SampleCol:
          return {false, 4, true, false, true, false, false, false};
      }
      return {};
    };
    std::vector<char> keep(p_.code_.size(), 0);
    for (size_t j = p_.code_.size(); j-- > 0;) {
      const Instr& in = p_.code_[j];
      Shape s = shape(in.op);
      bool live = false;
      for (int k = 0; k < s.nd; ++k)
        if (in.d + k >= kTempBase && (s.d_int ? ilive : flive)[in.d + k - kTempBase]) live = true;
      if (!live) continue;
      keep[j] = 1;
      if (s.a) mark({s.a_int, in.a});
      if (s.b) mark({s.b_int, in.b});
      if (s.c) mark({s.c_int, in.c});
    }
    std::vector<int32_t> fmap(nftemp_, -1), imap(nitemp_, -1);
    int nf = fbase, ni = ibase;
    auto remap = [&](bool is_int, int32_t k) -> int32_t {
      if (k < kTempBase) return k;
      auto& m = is_int ? imap : fmap;
      if (m[k - kTempBase] < 0) m[k - kTempBase] = is_int ? ni++ : nf++;
      return m[k - kTempBase];
    };
    std::vector<Instr> code;
    for (size_t j = 0; j < p_.code_.size(); ++j) {
      if (!keep[j]) continue;
      Instr in = p_.code_[j];
      Shape s = shape(in.op);
      if (s.a) in.a = remap(s.a_int, in.a);
      if (s.b) in.b = remap(s.b_int, in.b);
      if (s.c) in.c = remap(s.c_int, in.c);
      int32_t d0 = remap(s.d_int, in.d);
      for (int k = 1; k < s.nd; ++k) remap(s.d_int, in.d + k);  // consecutive by construction
      in.d = d0;
      code.push_back(in);
    }
    p_.code_ = std::move(code);
    for (Reg& r : p_.result_) r.k = remap(r.is_int, r.k);
    p_.nf_ = nf;
    p_.ni_ = ni;
  }
};

}  // namespace

FnProgram compile_function(const FunctionGraph& g, const FnEnv& env) {
  FnProgram p;
  p.images_ = env.images;
  p.seed_ = env.seed;
  for (const auto& [name, t] : env.lane_vars) {
    if (!is_float_type(t))
      throw UserError("", "", "lane variable '" + name + "' must have a float type");
    p.lane_components_ += component_count(t);
  }
  Compiler c(p, env);
  Compiler::Frame frame;
  CVal r = c.graph(g, frame, 0);
  p.type_ = r.type;
  p.result_ = r.c;
  p.string_result_ = r.s;
  c.finish();
  p.id_ = g_program_ids.fetch_add(1);
  return p;
}

namespace {

inline float texel(const Image& img, int x, int y, int ch) {
  const float* px = img.at(x, y);
  if (img.channels() == 4) return px[ch];
  return ch == 3 ? 1.f : px[0];
}

// Reads one lane of an input: luminance (mean of RGB) or RGBA; mode bit 0 bilinear, bit 1 clamp.
void sample(const Image* img, int mode, float u, float v, bool color, float* out) {
  if (!img || img->empty()) {
    for (int k = 0; k < (color ? 4 : 1); ++k) out[k] = 0.f;
    return;
  }
  const int w = img->width(), h = img->height();
  const bool clamp = mode & 2;
  if (!(u == u)) u = 0.f;
  if (!(v == v)) v = 0.f;
  // Keep coordinates finite and bounded before converting to indices.
  u = std::clamp(u, -1e6f, 1e6f);
  v = std::clamp(v, -1e6f, 1e6f);
  if (clamp) {
    u = std::clamp(u, 0.f, 1.f);
    v = std::clamp(v, 0.f, 1.f);
  }
  auto ix = [&](int x) { return clamp ? std::clamp(x, 0, w - 1) : wrap_index(x, w); };
  auto iy = [&](int y) { return clamp ? std::clamp(y, 0, h - 1) : wrap_index(y, h); };
  float rgba[4];
  if (mode & 1) {
    float fx = u * w - 0.5f, fy = v * h - 0.5f;
    float flx = std::floor(fx), fly = std::floor(fy);
    int x0 = int(flx), y0 = int(fly);
    float tx = fx - flx, ty = fy - fly;
    int xa = ix(x0), xb = ix(x0 + 1), ya = iy(y0), yb = iy(y0 + 1);
    for (int k = 0; k < 4; ++k) {
      float top = texel(*img, xa, ya, k) + (texel(*img, xb, ya, k) - texel(*img, xa, ya, k)) * tx;
      float bot = texel(*img, xa, yb, k) + (texel(*img, xb, yb, k) - texel(*img, xa, yb, k)) * tx;
      rgba[k] = top + (bot - top) * ty;
    }
  } else {
    int x = ix(int(std::floor(u * w))), y = iy(int(std::floor(v * h)));
    for (int k = 0; k < 4; ++k) rgba[k] = texel(*img, x, y, k);
  }
  if (color) {
    for (int k = 0; k < 4; ++k) out[k] = rgba[k];
  } else {
    out[0] = img->channels() == 1 ? rgba[0] : (rgba[0] + rgba[1] + rgba[2]) * (1.f / 3.f);
  }
}

}  // namespace

void FnProgram::run(const FnBlock& block, FnScratch& s) const {
  MM_INTERNAL_ASSERT(block.count >= 1 && block.count <= kFnLanes);
  if (s.bound_ != id_) {
    s.f_.assign(size_t(std::max(nf_, 1)) * kFnLanes, 0.f);
    s.i_.assign(size_t(std::max(ni_, 1)) * kFnLanes, 0);
    for (size_t k = 0; k < fconst_.size(); ++k)
      std::fill_n(s.f_.data() + k * kFnLanes, kFnLanes, fconst_[k]);
    for (size_t k = 0; k < iconst_.size(); ++k)
      std::fill_n(s.i_.data() + k * kFnLanes, kFnLanes, iconst_[k]);
    s.bound_ = id_;
  }
  const int n = block.count;
  float* F = s.f_.data();
  int32_t* I = s.i_.data();
  auto fr = [F](int32_t k) { return F + size_t(k) * kFnLanes; };
  auto ir = [I](int32_t k) { return I + size_t(k) * kFnLanes; };
  for (const Instr& in : code_) {
    switch (in.op) {
#define X(name, expr)                      \
  case name: {                             \
    float* __restrict d = fr(in.d);        \
    const float* __restrict pa = fr(in.a); \
    for (int l = 0; l < n; ++l) {          \
      float a = pa[l];                     \
      d[l] = expr;                         \
    }                                      \
    break;                                 \
  }
      MM_FN_F1(X)
#undef X
#define X(name, expr)               \
  case name: {                      \
    float* __restrict d = fr(in.d); \
    const float* pa = fr(in.a);     \
    const float* pb = fr(in.b);     \
    for (int l = 0; l < n; ++l) {   \
      float a = pa[l], b = pb[l];   \
      d[l] = expr;                  \
    }                               \
    break;                          \
  }
      MM_FN_F2(X)
#undef X
#define X(name, expr)                 \
  case name: {                        \
    int32_t* __restrict d = ir(in.d); \
    const float* pa = fr(in.a);       \
    const float* pb = fr(in.b);       \
    for (int l = 0; l < n; ++l) {     \
      float a = pa[l], b = pb[l];     \
      d[l] = (expr) ? 1 : 0;          \
    }                                 \
    break;                            \
  }
      MM_FN_FCMP(X)
#undef X
#define X(name, expr)                 \
  case name: {                        \
    int32_t* __restrict d = ir(in.d); \
    const int32_t* pa = ir(in.a);     \
    for (int l = 0; l < n; ++l) {     \
      int32_t a = pa[l];              \
      d[l] = expr;                    \
    }                                 \
    break;                            \
  }
      MM_FN_I1(X)
#undef X
#define X(name, expr)                 \
  case name: {                        \
    int32_t* __restrict d = ir(in.d); \
    const int32_t* pa = ir(in.a);     \
    const int32_t* pb = ir(in.b);     \
    for (int l = 0; l < n; ++l) {     \
      int32_t a = pa[l], b = pb[l];   \
      d[l] = int32_t(expr);           \
    }                                 \
    break;                            \
  }
      MM_FN_I2(X)
#undef X
      case Lerp: {
        float* __restrict d = fr(in.d);
        const float *pa = fr(in.a), *pb = fr(in.b), *px = fr(in.c);
        for (int l = 0; l < n; ++l) d[l] = (1.f - px[l]) * pa[l] + px[l] * pb[l];
        break;
      }
      case FSel: {
        float* __restrict d = fr(in.d);
        const int32_t* c = ir(in.a);
        const float *pa = fr(in.b), *pb = fr(in.c);
        for (int l = 0; l < n; ++l) d[l] = c[l] ? pa[l] : pb[l];
        break;
      }
      case ISel: {
        int32_t* __restrict d = ir(in.d);
        const int32_t *c = ir(in.a), *pa = ir(in.b), *pb = ir(in.c);
        for (int l = 0; l < n; ++l) d[l] = c[l] ? pa[l] : pb[l];
        break;
      }
      case IToF: {
        float* __restrict d = fr(in.d);
        const int32_t* pa = ir(in.a);
        for (int l = 0; l < n; ++l) d[l] = float(pa[l]);
        break;
      }
      case FToI: {
        int32_t* __restrict d = ir(in.d);
        const float* pa = fr(in.a);
        for (int l = 0; l < n; ++l) d[l] = f_to_i(pa[l]);
        break;
      }
      case Rand: {
        float* __restrict d = fr(in.d);
        for (int l = 0; l < n; ++l) d[l] = hash_float(in.imm, block.keys ? block.keys[l] : 0);
        break;
      }
      case Lane: {
        MM_INTERNAL_ASSERT(block.lanes && int(in.imm) < lane_components_);
        std::copy_n(block.lanes[in.imm], n, fr(in.d));
        break;
      }
      case SampleLum:
      case SampleCol: {
        const Image* img = in.imm < images_.size() ? images_[in.imm] : nullptr;
        const bool col = in.op == SampleCol;
        const float *pu = fr(in.a), *pv = fr(in.b);
        float* d0 = fr(in.d);
        float out[4];
        for (int l = 0; l < n; ++l) {
          sample(img, in.c, pu[l], pv[l], col, out);
          d0[l] = out[0];
          if (col)
            for (int k = 1; k < 4; ++k) fr(in.d + k)[l] = out[k];
        }
        break;
      }
      default:
        MM_INTERNAL_ASSERT(false);
    }
  }
}

void FnProgram::result_floats(const FnScratch& s, int c, float* out, int count) const {
  const Reg r = result_[c];
  if (r.is_int) {
    const int32_t* p = s.i(r.k);
    for (int l = 0; l < count; ++l) out[l] = float(p[l]);
  } else {
    std::copy_n(s.f(r.k), count, out);
  }
}

Value FnProgram::lane_value(const FnScratch& s, int lane) const {
  if (type_ == ValueType::String) return string_result_;
  Value v = zero_value(type_);
  auto fc = [&](int c) { return s.f(result_[c].k)[lane]; };
  auto ic = [&](int c) { return s.i(result_[c].k)[lane]; };
  switch (type_) {
    case ValueType::Bool:
      return ic(0) != 0;
    case ValueType::Int:
      return ic(0);
    case ValueType::Int2:
      return Int2{ic(0), ic(1)};
    case ValueType::Int3:
      return Int3{ic(0), ic(1), ic(2)};
    case ValueType::Int4:
      return Int4{ic(0), ic(1), ic(2), ic(3)};
    case ValueType::Float:
      return fc(0);
    case ValueType::Float2:
      return Float2{fc(0), fc(1)};
    case ValueType::Float3:
      return Float3{fc(0), fc(1), fc(2)};
    case ValueType::Float4:
      return Float4{fc(0), fc(1), fc(2), fc(3)};
    default:
      return v;
  }
}

Value FnProgram::evaluate_once(uint64_t key) const {
  if (lane_components_ != 0)
    throw UserError("", "", "function needs per-lane inputs and cannot be evaluated once");
  FnScratch s;
  FnBlock b;
  b.count = 1;
  b.keys = &key;
  run(b, s);
  return lane_value(s, 0);
}

std::string undefined_variable_warning(const std::string& name) {
  return "variable '" + name +
         "' is defined nowhere (no exposed parameter, value input, function input or earlier "
         "set of that name); it reads as 0";
}

}  // namespace mm
