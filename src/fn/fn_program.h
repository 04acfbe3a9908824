#pragma once
// Compiled function graphs: a register program over blocks of lanes (structure of arrays).
// Compilation type-checks, inlines `instance` calls, binds `set`/`get` variables statically,
// folds constants and drops dead code; evaluation runs each instruction over a whole block, so
// the per-pixel cost is a few vectorizable loops, with no tree walk and no allocation.
//
// Lanes are pixels (pixel processor), quadrants (FX-map parameters) or a single lane (dynamic
// parameters, value processor). Values the caller varies per lane ($pos, $depth, $number, ...)
// are declared as lane variables; everything else is resolved once at compile time.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/image.h"
#include "core/value.h"
#include "graph/function_graph.h"
#include "graph/graph.h"

namespace mm {

inline constexpr int kFnLanes = 256;
inline constexpr int kFnMaxInstanceDepth = 16;      // nested instance calls (recursion guard)
inline constexpr int kFnMaxInstructions = 1 << 20;  // after inlining

struct FnEnv {
  // Compile-time values for get_* (exposed parameters, $size, $tiling, ...); nullopt: unknown.
  std::function<std::optional<Value>(std::string_view name)> lookup;
  // Per-lane variables with their types; their components are supplied per block, in order.
  std::vector<std::pair<std::string, ValueType>> lane_vars;
  // Images read by samplelum/samplecol by input index (null or missing: reads zero).
  std::vector<const Image*> images;
  // Package functions callable by `instance` (null: library functions only).
  const std::vector<FunctionDef>* functions = nullptr;
  uint64_t seed = 0;  // random stream of `rand`
  // A get_* of a variable nobody defines (no set before it, no function input, lane variable or
  // lookup value) reads the zero of its type, Designer's behaviour for a function left reading
  // a deleted parameter; its name is appended here (when set) for the caller to warn. A
  // $-built-in the context does not provide stays an error.
  std::vector<std::string>* undefined_vars = nullptr;
};

struct FnBlock {
  int count = 0;                        // lanes in this block, 1..kFnLanes
  const float* const* lanes = nullptr;  // one array per lane-variable component
  const uint64_t* keys = nullptr;       // per-lane random key, e.g. pixel index (null: 0)
};

class FnProgram;

// Registers of one evaluating thread; reusable across blocks and programs.
class FnScratch {
 public:
  const float* f(int reg) const { return f_.data() + size_t(reg) * kFnLanes; }
  const int32_t* i(int reg) const { return i_.data() + size_t(reg) * kFnLanes; }

 private:
  friend class FnProgram;
  std::vector<float> f_;
  std::vector<int32_t> i_;
  uint64_t bound_ = 0;  // id of the program whose constants are loaded
};

class FnProgram {
 public:
  ValueType type() const { return type_; }
  int components() const { return int(result_.size()); }
  size_t instruction_count() const { return code_.size(); }
  // True when the result does not depend on lanes (folded to constants).
  bool is_constant() const { return code_.empty(); }

  void run(const FnBlock& block, FnScratch& s) const;
  // After run: result component c for the block's lanes as floats (ints and bools converted).
  void result_floats(const FnScratch& s, int c, float* out, int count) const;
  // After run: the typed result of one lane.
  Value lane_value(const FnScratch& s, int lane) const;
  // One lane with no lane variables (dynamic parameters, value processor).
  Value evaluate_once(uint64_t key = 0) const;

  // Internal representation (public for the compiler in fn_program.cpp).
  struct Reg {
    bool is_int = false;
    int32_t k = 0;
  };
  struct Instr {
    uint8_t op = 0;
    int32_t d = 0, a = 0, b = 0, c = 0;
    uint64_t imm = 0;
  };
  ValueType type_ = ValueType::Float;
  std::vector<Reg> result_;
  std::string string_result_;
  std::vector<float> fconst_;
  std::vector<int32_t> iconst_;
  int nf_ = 0, ni_ = 0;  // registers (constants first)
  std::vector<Instr> code_;
  std::vector<const Image*> images_;
  uint64_t seed_ = 0;
  int lane_components_ = 0;
  uint64_t id_ = 0;
};

// Type-checks and compiles; throws UserError naming the function node and slot.
FnProgram compile_function(const FunctionGraph& g, const FnEnv& env);

// The warning for a variable read as 0 because nothing defines it (FnEnv::undefined_vars).
std::string undefined_variable_warning(const std::string& name);

}  // namespace mm
