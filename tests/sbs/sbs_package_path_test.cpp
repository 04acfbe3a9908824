// Where dependencies are found: as written (relative to the package, `../` included); for a
// compiled X.sbsar, the source X.sbs beside it or in a folder beside its own; X.sbs beside the
// package; then the one X.sbs under the search folders. Ambiguity, absence and the sandbox are
// errors that say so.
#include <gtest/gtest.h>

#include "core/diagnostic.h"
#include "core/file_util.h"
#include "sbs/sbs_package_path.h"
#include "support/run_cli.h"

namespace mm {
namespace {
namespace fs = std::filesystem;

TEST(SbsPackagePath, ResolvesCompiledAndMissingDependenciesToTheSource) {
  test::TempDir tmp;
  const fs::path root = tmp.path();
  fs::create_directories(root / "a/src");
  fs::create_directories(root / "b/src");
  fs::create_directories(root / "b/dist");
  fs::create_directories(root / "lib/deep");
  write_file_atomic(root / "a/src/A.sbs", "<package/>");
  write_file_atomic(root / "b/src/B.sbs", "<package/>");
  write_file_atomic(root / "b/dist/Here.sbs", "<package/>");
  write_file_atomic(root / "lib/deep/L.sbs", "<package/>");
  const fs::path from = root / "a/src";
  std::string err;

  // Without a search path: the file as written; a compiled archive's source beside it or in a
  // folder beside its own (dist/ -> src/), backslashes and file:// allowed.
  PackageSearchPath none;
  EXPECT_EQ(none.resolve(from, "../../b/dist/Here.sbs", err), (root / "b/dist/Here.sbs"));
  EXPECT_EQ(none.resolve(from, "../../b/dist/B.sbsar", err), (root / "b/src/B.sbs"));
  EXPECT_EQ(none.resolve(from, "file://..\\..\\b\\dist\\B.sbsar", err), (root / "b/src/B.sbs"));
  EXPECT_EQ(none.resolve(from, "../../b/dist/B.sbs", err), (root / "b/src/B.sbs"));
  // Moved, or from another machine: the same file name beside the package.
  EXPECT_EQ(none.resolve(from, "../../gone/A.sbs", err), (root / "a/src/A.sbs"));
  EXPECT_EQ(none.resolve(from, "C:\\Users\\x\\A.sbsar", err), (root / "a/src/A.sbs"));
  err.clear();
  EXPECT_TRUE(none.resolve(from, "../../nowhere/L.sbsar", err).empty());
  EXPECT_NE(err.find("compiled dependency, no source found: ../../nowhere/L.sbsar"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("a --package-path folder may hold it"), std::string::npos) << err;

  // The search path, by exact file name.
  PackageSearchPath sp({root});
  EXPECT_EQ(sp.resolve(from, "../../nowhere/L.sbsar", err), (root / "lib/deep/L.sbs"));
  EXPECT_EQ(sp.resolve(from, "../../nowhere/L.sbs", err), (root / "lib/deep/L.sbs"));
  err.clear();
  EXPECT_TRUE(sp.resolve(from, "../../nowhere/l.sbsar", err).empty());
  EXPECT_NE(err.find("no 'l.sbs' under the package path"), std::string::npos) << err;
  EXPECT_TRUE(sp.resolve(from, "../../nowhere/C.sbs", err).empty());
  EXPECT_NE(err.find("cannot be found"), std::string::npos) << err;

  // Two files of that name: an error naming both.
  fs::create_directories(root / "c");
  write_file_atomic(root / "c/L.sbs", "<package/>");
  PackageSearchPath two({root, root / "c"});  // overlapping folders list c/L.sbs once
  EXPECT_TRUE(two.resolve(from, "../../nowhere/dist/L.sbsar", err).empty());
  EXPECT_NE(err.find("ambiguous"), std::string::npos) << err;
  EXPECT_NE(err.find((root / "lib/deep/L.sbs").string()), std::string::npos) << err;
  EXPECT_NE(err.find((root / "c/L.sbs").string()), std::string::npos) << err;

  // A sandbox refuses what it does not contain, naming the path and the flag.
  ReadPolicy policy;
  policy.add_root(root / "a");
  PackageSearchPath boxed({}, policy);
  EXPECT_EQ(boxed.resolve(from, "A.sbs", err), (root / "a/src/A.sbs"));
  try {
    boxed.resolve(from, "../../b/dist/Here.sbs", err);
    ADD_FAILURE() << "not refused";
  } catch (const UserError& e) {
    const std::string m = e.diagnostic().message;
    EXPECT_NE(m.find("dependency '" + (root / "b/dist/Here.sbs").string() + "'"), std::string::npos)
        << m;
    EXPECT_NE(m.find("outside the sandbox folder"), std::string::npos) << m;
    EXPECT_NE(m.find("add --sandbox DIR"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace mm
