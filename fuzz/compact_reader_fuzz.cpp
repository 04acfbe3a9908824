// Fuzzes the CompactSBS reader: any bytes either read (and then write and read back to the same
// package) or fail with a UserError. Any other exception, a crash or a sanitizer report is a
// finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "compact/compact.h"
#include "core/diagnostic.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  mm::Package p;
  try {
    p = mm::read_compact_package(text);
  } catch (const mm::UserError&) {
    return 0;
  }
  // What reads must write, and read back the same (the writer may refuse an IR the reader
  // accepted only with a UserError, e.g. a cycle in an FX-map is fine but a deep one is not).
  std::string out;
  try {
    out = mm::write_compact_package(p);
  } catch (const mm::UserError&) {
    return 0;
  }
  mm::Package back = mm::read_compact_package(out);
  if (!(mm::write_compact_package(back) == out)) __builtin_trap();
  try {
    mm::read_compact_node(text);
  } catch (const mm::UserError&) {
  }
  return 0;
}
