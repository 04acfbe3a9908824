// `multimat convert` and `multimat info`, run as the real executable.
#include <gtest/gtest.h>

#include <filesystem>

#include "compact/compact.h"
#include "core/file_util.h"
#include "sbs/sbs_reader.h"
#include "support/run_cli.h"

using namespace mm;
using mm::test::run_multimat;
using mm::test::TempDir;
namespace fs = std::filesystem;

namespace {
fs::path corpus(const std::string& rel) {
  return fs::path(MM_SHARED_DIR) / "corpus/sbs" / rel;
}
const char* kTwoGraphs = "frugbug__sd-nodes-fj/8bitifier/8bitifier.sbs";
}  // namespace

TEST(CliSbs, ConvertSbsToCompactAndBackKeepsTheGraphs) {
  TempDir t("mm_cli_sbs");
  auto r = run_multimat({"convert", corpus(kTwoGraphs).string(), (t / "p.yaml").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Package src = read_sbs_file(corpus(kTwoGraphs));
  Package yaml = read_compact_package(read_file(t / "p.yaml"));
  ASSERT_EQ(yaml.graphs.size(), 2u);
  r = run_multimat({"convert", (t / "p.yaml").string(), (t / "p.sbs").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Package back = read_sbs_file(t / "p.sbs");
  ASSERT_EQ(back.graphs.size(), src.graphs.size());
  // CompactSBS elides defaults and orders nodes topologically: compare structure by node id.
  for (size_t i = 0; i < src.graphs.size(); ++i) {
    const Graph &a = src.graphs[i], &b = back.graphs[i];
    EXPECT_EQ(b.name, a.name);
    ASSERT_EQ(b.nodes.size(), a.nodes.size());
    for (const auto& n : a.nodes) {
      const Node* m = b.find(n.id);
      ASSERT_TRUE(m) << n.id;
      EXPECT_EQ(m->type, n.type);
      EXPECT_EQ(m->inputs, n.inputs);
      EXPECT_EQ(m->params.at("identifier"), n.params.at("identifier"));
    }
  }
}

TEST(CliSbs, ConvertOneGraph) {
  TempDir t("mm_cli_sbs");
  auto r = run_multimat({"convert", corpus(kTwoGraphs).string(), (t / "one.sbs").string(),
                         "--graph", "8bitifier_color"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Package one = read_sbs_file(t / "one.sbs");
  ASSERT_EQ(one.graphs.size(), 1u);
  EXPECT_EQ(one.graphs[0].name, "8bitifier_color");
  r = run_multimat(
      {"convert", corpus(kTwoGraphs).string(), (t / "x.sbs").string(), "--graph", "nope"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nope"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(t / "x.sbs"));
}

TEST(CliSbs, ConvertRefusesBadInputWithoutWriting) {
  TempDir t("mm_cli_sbs");
  auto bad = t.write("bad.sbs", "<package><content><graph>");
  auto r = run_multimat({"convert", bad.string(), (t / "out.yaml").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.sbs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("malformed XML"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(t / "out.yaml"));
  r = run_multimat({"convert", bad.string(), (t / "out.txt").string()});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CliSbs, InfoSummarizesAFile) {
  auto r = run_multimat({"info", corpus(kTwoGraphs).string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("graph 8bitifier_grayscale: 2 nodes (1 input, 1 output)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("round trip ok"), std::string::npos);
  // A package whose dependencies leave its folder: read (they are references), and each local
  // dependency is shown with the file it resolves to, without reading it.
  const fs::path hp = corpus("frugbug__sd-nodes-fj/highpass_hq/highpass_hq.sbs");
  r = run_multimat({"info", hp.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("../icon_base/icon_base.sbs -> " +
                       fs::absolute(hp.parent_path() / "../icon_base/icon_base.sbs")
                           .lexically_normal()
                           .string()),
            std::string::npos)
      << r.out;
}

TEST(CliSbs, InfoOnAFolderWritesTheCoverageTable) {
  TempDir t("mm_cli_sbs");
  fs::copy_file(corpus(kTwoGraphs), t / "a.sbs");
  auto r = run_multimat({"info", t.path().string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("# .sbs corpus coverage"), std::string::npos);
  EXPECT_NE(r.out.find("- graphs identical after IR -> .sbs -> IR: 2 / 2"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| `a.sbs` | 1.1.0.202401 | ok |"), std::string::npos) << r.out;
}
