// libFuzzer target: function text -> parse -> type check -> compile -> evaluate on a tiny image.
// Any UserError is an acceptable outcome; crashes, hangs, sanitizer reports and internal
// errors are bugs.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/diagnostic.h"
#include "core/image.h"
#include "fn/fn_program.h"
#include "fn/fn_text.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mm;
  if (size > 4096) return 0;  // long inputs only slow the search down
  std::string_view text(reinterpret_cast<const char*>(data), size);
  static Image img = [] {
    Image i(4, 4, 4);
    for (size_t k = 0; k < i.size(); ++k) i.data()[k] = float(k % 7) / 7.f;
    return i;
  }();
  try {
    FunctionGraph g = parse_function(text);
    // The canonical text must read back to the same structure.
    std::string canon = format_function(g);
    if (format_function(parse_function(canon)) != canon) __builtin_trap();
    FnEnv env;
    env.lane_vars = {{"$pos", ValueType::Float2}};
    env.images = {&img, nullptr};
    env.lookup = [](std::string_view n) -> std::optional<Value> {
      if (n == "p") return 0.5f;
      if (n == "$size") return Float2{4, 4};
      return std::nullopt;
    };
    env.seed = 1;
    FnProgram p = compile_function(g, env);
    FnScratch s;
    float x[16], y[16];
    uint64_t keys[16];
    for (int i = 0; i < 16; ++i) {
      x[i] = (i % 4 + 0.5f) / 4.f;
      y[i] = (i / 4 + 0.5f) / 4.f;
      keys[i] = uint64_t(i);
    }
    const float* lanes[2] = {x, y};
    p.run({16, lanes, keys}, s);
    for (int l = 0; l < 16; ++l) (void)p.lane_value(s, l);
  } catch (const UserError&) {
  }
  return 0;
}
