// The real corpus through CompactSBS: every .sbs package the SBS reader reads must write as
// CompactSBS, read back, and write again to the same bytes; and the text must be far shorter
// than the XML (the format's purpose).
#include <gtest/gtest.h>

#include <filesystem>

#include "compact/compact.h"
#include "core/file_util.h"
#include "sbs/sbs_reader.h"

namespace mm {
namespace {

TEST(CompactCorpus, EveryPackageRoundTripsAndShrinks) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(MM_SHARED_DIR) / "corpus" / "sbs";
  if (!fs::exists(dir)) GTEST_SKIP() << "no corpus at " << dir;
  size_t files = 0, read = 0, exact = 0;
  std::string first_refusal;
  uint64_t sbs_bytes = 0, compact_bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".sbs") continue;
    ++files;
    Package p;
    try {
      p = read_sbs_file(e.path());
    } catch (const UserError& err) {
      // The SBS reader's own tests cover what it refuses.
      if (first_refusal.empty()) first_refusal = err.what();
      continue;
    }
    ++read;
    std::string text;
    try {
      text = write_compact_package(p);
      Package back = read_compact_package(text, Catalog::builtin(), e.path().string());
      EXPECT_EQ(write_compact_package(back), text) << e.path();
      if (back == p) ++exact;
    } catch (const UserError& err) {
      ADD_FAILURE() << e.path() << ": " << err.what();
      continue;
    }
    sbs_bytes += fs::file_size(e.path());
    compact_bytes += text.size();
  }
  ASSERT_GT(read, 0u) << first_refusal;
  double saved = 1.0 - double(compact_bytes) / double(sbs_bytes);
  std::cout << read << "/" << files << " packages read, " << exact
            << " identical after the round trip, CompactSBS is " << 100.0 * saved
            << "% shorter than the .sbs\n";
  EXPECT_GT(saved, 0.9);
}

}  // namespace
}  // namespace mm
