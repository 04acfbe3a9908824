// `multimat coverage` on two corpus packages: the page's shape, one graph that executes and one
// that needs a library node the catalog lacks; the library call agrees with the page and is
// deterministic.
#include <gtest/gtest.h>

#include <filesystem>

#include "dataset/coverage.h"
#include "support/run_cli.h"

using namespace mm;
using mm::test::CliRun;
using mm::test::run_multimat;
namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(MM_SHARED_DIR) / "corpus" / "sbs";
const fs::path kOutputSize =
    kCorpus /
    "Synthoid__substance-for-unity-extensions/Substances/Examples/Core/OutputSizeExample.sbs";
const fs::path kSandstone = kCorpus / "grondag__Hard-Science-Old/textures/procedural/Sandstone.sbs";

}  // namespace

TEST(Coverage, PageShapeAndKnownRows) {
  if (!fs::exists(kOutputSize) || !fs::exists(kSandstone)) GTEST_SKIP() << "corpus not found";
  // 128 px keeps the run quick (and far from the time limit under sanitizers).
  CoverageOptions o;
  o.inputs = {kOutputSize, kSandstone};
  o.size_log2 = 7;
  const std::string md = coverage_markdown(run_coverage(o), o);
  for (const char* heading :
       {"# Corpus execution", "## Summary", "## Function-graph nodes", "## Missing node types",
        "## Graphs kept by prep", "## All graphs, as read", "## Dropped by prep"})
    EXPECT_NE(md.find(heading), std::string::npos) << heading;
  EXPECT_NE(md.find("2 files, 2 graphs"), std::string::npos);
  // OutputSizeExample is kept and executes; Sandstone needs Substance's bundled material
  // concrete_070 (sbs://materials/...), which prep cannot inline: dropped, counted by reason.
  EXPECT_NE(md.find("| kept by prep | 1 | 1 | 100.0% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| OutputSizeExample.sbs | OutputSizeExample | 30 | yes |  |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| dependency not inlinable | 1 |"), std::string::npos) << md;
  // As read, it does not execute, and the material counts as a missing type.
  size_t row = md.find("| Sandstone.sbs | Sandstone | 6 | no | ");
  ASSERT_NE(row, std::string::npos) << md;
  EXPECT_NE(md.find("| sbs://materials/pbr/concrete_070.sbs/concrete_070 | 1 | 1 |"),
            std::string::npos)
      << md;
  // Every table row of the graph tables has five cells.
  size_t at = md.find("## Graphs kept by prep");
  size_t end = md.find("## Dropped by prep");
  int rows = 0;
  for (size_t p = md.find("\n| ", at); p != std::string::npos && p < end;
       p = md.find("\n| ", p + 1)) {
    std::string line = md.substr(p + 1, md.find('\n', p + 1) - p - 1);
    int bars = 0;
    for (size_t k = 0; k < line.size(); ++k)
      if (line[k] == '|' && (k == 0 || line[k - 1] != '\\')) ++bars;
    EXPECT_EQ(bars, 6) << line;
    ++rows;
  }
  EXPECT_EQ(rows, (1 + 1) + (1 + 2));  // header and one kept graph, header and two as read
}

TEST(Coverage, LibraryReportIsDeterministic) {
  if (!fs::exists(kOutputSize)) GTEST_SKIP() << "corpus not found";
  CoverageOptions o;
  o.inputs = {kOutputSize};
  o.size_log2 = 7;
  o.raw_graphs = false;
  CoverageReport a = run_coverage(o);
  ASSERT_EQ(a.prepped.size(), 1u);
  EXPECT_TRUE(a.prepped[0].executed) << a.prepped[0].reason;
  EXPECT_TRUE(a.raw.empty());
  CoverageReport b = run_coverage(o);
  EXPECT_EQ(coverage_markdown(a, o), coverage_markdown(b, o));
}

TEST(Coverage, TimeoutIsAReason) {
  if (!fs::exists(kOutputSize)) GTEST_SKIP() << "corpus not found";
  CoverageOptions o;
  o.inputs = {kOutputSize};
  o.raw_graphs = false;
  o.size_log2 = 11;
  o.timeout_seconds = 0.001;
  CoverageReport a = run_coverage(o);
  ASSERT_EQ(a.prepped.size(), 1u);
  EXPECT_FALSE(a.prepped[0].executed);
  EXPECT_EQ(a.prepped[0].category, "timeout");
  EXPECT_NE(a.prepped[0].reason.find("timed out after 0.001 s"), std::string::npos);
}

TEST(Coverage, CommandWritesThePage) {
  if (!fs::exists(kSandstone)) GTEST_SKIP() << "corpus not found";
  // Sandstone is dropped by prep; as read, its open outputs render black and one of them needs
  // a bundled material the catalog lacks.
  CliRun r = run_multimat({"coverage", "--quiet", kSandstone.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("# Corpus execution\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("512 x 512 px"), std::string::npos);
  EXPECT_NE(r.out.find("| kept by prep | 0 | 0 | - |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| all graphs, as read | 1 | 0 | 0.0% |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| Sandstone.sbs | Sandstone | 6 | no | missing node type: node "
                       "concrete_070_1: "),
            std::string::npos)
      << r.out;
  // The file table: what `render` writes.
  EXPECT_NE(r.out.find("| file | graphs | render every output | outputs written | missing node "
                       "type | why not |"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| Sandstone.sbs | 1 | 0 | 4 / 5 | 1 | Sandstone: missing node type: "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| dependency not inlinable | 1 |"), std::string::npos) << r.out;
}

TEST(Coverage, UsageErrors) {
  CliRun r = run_multimat({"coverage"});
  EXPECT_NE(r.exit_code, 0);
  CliRun m = run_multimat({"coverage", "/nonexistent/dir"});
  EXPECT_NE(m.exit_code, 0);
  EXPECT_NE(m.err.find("neither a file nor a folder"), std::string::npos) << m.err;
}

TEST(Coverage, PackagePathResolvesCompiledDependencies) {
  // GBT_Repeater instances graphs of the compiled GBT_Value_Processor_Utilities.sbsar; the
  // collection holds that package's source (and GBT_Functions, whose functions it calls).
  const fs::path gbt = kCorpus / "gbtunney__gbt-substance2023/packages";
  const char* files[] = {"sd-utilities/src/GBT_Repeater.sbs",
                         "value-processor-utilities/src/GBT_Value_Processor_Utilities.sbs",
                         "functions/src/GBT_Functions.sbs"};
  if (!fs::exists(gbt / files[0])) GTEST_SKIP() << "corpus not found";
  mm::test::TempDir tmp;
  for (const char* f : files) {
    fs::create_directories((tmp.path() / f).parent_path());
    fs::copy_file(gbt / f, tmp.path() / f);
  }
  CoverageOptions o;
  o.inputs = {tmp.path() / "sd-utilities"};
  o.package_paths = {tmp.path()};
  o.size_log2 = 6;
  std::string md = coverage_markdown(run_coverage(o), o);
  EXPECT_NE(md.find("Package path: '"), std::string::npos) << md;
  EXPECT_NE(md.find("| src/GBT_Repeater.sbs | GBT_Repeater_Color | 14 | yes |  |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("compiled dependency, no source found"), std::string::npos) << md;
  // Without the source of the compiled package the reason says what is missing.
  fs::remove_all(tmp.path() / "value-processor-utilities");
  md = coverage_markdown(run_coverage(o), o);
  EXPECT_NE(md.find("| src/GBT_Repeater.sbs | GBT_Repeater_Color | 14 | no | needs a package: "
                    "compiled dependency, no source found: ../../value-processor-utilities/dist/"
                    "GBT_Value_Processor_Utilities.sbsar, not in the corpus |"),
            std::string::npos)
      << md;
}
