// libFuzzer entry point over the .sbs reader: any input either reads or throws UserError; what
// reads must also write and read back.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sbs/sbs_reader.h"
#include "sbs/sbs_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string xml(reinterpret_cast<const char*>(data), size);
  mm::SbsReadOptions o;
  o.max_bytes = 1 << 20;
  try {
    mm::Package p = mm::read_sbs(xml, "fuzz.sbs", o);
    std::string out = mm::write_sbs(p);
    mm::read_sbs(out, "fuzz-rewritten.sbs");
  } catch (const mm::UserError&) {
  }
  return 0;
}
