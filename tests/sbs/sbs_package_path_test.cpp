// Package search path: a dependency on X.sbsar or on a missing X.sbs resolves to the one X.sbs
// under the search folders; ambiguity and absence are errors that say so.
#include <gtest/gtest.h>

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
  write_file_atomic(root / "a/src/A.sbs", "<package/>");
  write_file_atomic(root / "b/src/B.sbs", "<package/>");
  write_file_atomic(root / "b/dist/Here.sbs", "<package/>");
  const fs::path from = root / "a/src";
  std::string err;

  // Without a search path: only the file itself.
  PackageSearchPath none;
  EXPECT_TRUE(none.resolve(from, "../../b/dist/B.sbsar", err).empty());
  EXPECT_NE(err.find("compiled .sbsar"), std::string::npos) << err;
  EXPECT_EQ(none.resolve(from, "../../b/dist/Here.sbs", err), (root / "b/dist/Here.sbs"));

  PackageSearchPath sp({root});
  // X.sbsar -> X.sbs of the search path; a present .sbs is taken as is, backslashes allowed.
  EXPECT_EQ(sp.resolve(from, "../../b/dist/B.sbsar", err),
            (root / "b/src/B.sbs").lexically_normal());
  EXPECT_EQ(sp.resolve(from, "file://..\\..\\b\\dist\\B.sbsar", err),
            (root / "b/src/B.sbs").lexically_normal());
  EXPECT_EQ(sp.resolve(from, "../../b/build/B.sbs", err),
            (root / "b/src/B.sbs").lexically_normal());
  EXPECT_EQ(sp.resolve(from, "../../b/dist/Here.sbs", err), (root / "b/dist/Here.sbs"));
  // Exact file names only.
  err.clear();
  EXPECT_TRUE(sp.resolve(from, "../../b/dist/b.sbsar", err).empty());
  EXPECT_NE(err.find("needs compiled package b.sbsar"), std::string::npos) << err;
  EXPECT_NE(err.find("no 'b.sbs' under the package path"), std::string::npos) << err;
  EXPECT_TRUE(sp.resolve(from, "../../nowhere/C.sbs", err).empty());
  EXPECT_NE(err.find("cannot be found"), std::string::npos) << err;

  // Two files of that name: an error naming both.
  fs::create_directories(root / "c");
  write_file_atomic(root / "c/B.sbs", "<package/>");
  PackageSearchPath two({root, root / "c"});  // overlapping folders list c/B.sbs once
  EXPECT_TRUE(two.resolve(from, "../../b/dist/B.sbsar", err).empty());
  EXPECT_NE(err.find("ambiguous"), std::string::npos) << err;
  EXPECT_NE(err.find((root / "b/src/B.sbs").lexically_normal().string()), std::string::npos) << err;
  EXPECT_NE(err.find((root / "c/B.sbs").lexically_normal().string()), std::string::npos) << err;
}

}  // namespace
}  // namespace mm
