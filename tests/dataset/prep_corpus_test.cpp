// Runs prep over the Substance corpus: every kept graph re-reads and validates, the report
// counts add up and the report files exist.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "compact/compact.h"
#include "core/file_util.h"
#include "dataset/prep.h"
#include "graph/validate.h"
#include "support/run_cli.h"

namespace mm {
namespace {

TEST(PrepCorpus, KeptGraphsReadBackAndValidate) {
  std::filesystem::path corpus = MM_SHARED_DIR "/corpus/sbs";
  if (!std::filesystem::is_directory(corpus)) GTEST_SKIP() << "no corpus at " << corpus;
  test::TempDir dir("mm_prep_corpus");
  PrepOptions o;
  o.inputs = {corpus};
  o.out_dir = dir.path();
  PrepReport r = run_prep(o);
  EXPECT_EQ(r.files, 89);
  EXPECT_GT(r.kept(), 0);
  EXPECT_EQ(r.kept() + r.dropped(), int(r.entries.size()));

  int yaml_files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    if (e.path().extension() == ".yaml") ++yaml_files;
  EXPECT_EQ(yaml_files, r.kept());

  for (const PrepEntry& e : r.entries) {
    if (!e.kept) {
      EXPECT_FALSE(e.reason.empty()) << e.file << " " << e.graph;
      EXPECT_FALSE(e.category.empty()) << e.file << " " << e.graph;
      continue;
    }
    SCOPED_TRACE(e.output_file);
    EXPECT_LE(e.nodes_after, 128);
    EXPECT_FALSE(e.outputs.empty());
    for (const auto& u : e.outputs) EXPECT_TRUE(is_pbr_usage(u)) << u;
    std::string text = read_file(dir.path() / e.output_file);
    Package back = read_compact_package(text, Catalog::builtin(), e.output_file);
    ASSERT_EQ(back.graphs.size(), 1u);
    const Graph& g = back.graphs[0];
    EXPECT_EQ(int(g.nodes.size()), e.nodes_after);
    Diagnostics d = validate(g, Catalog::builtin());
    EXPECT_FALSE(has_errors(d)) << to_string(d);
    for (const Node& n : g.nodes) {
      EXPECT_NE(n.type, "bitmap");
      if (n.custom_def && n.custom_def->kind == NodeKind::Library) {
        EXPECT_NE(n.custom_def->sbs_package.find("://"), std::string::npos)
            << "local instance left: " << n.id;
      }
    }
  }

  // report.json agrees with the returned report; report.md has the totals.
  auto j = nlohmann::json::parse(read_file(dir.path() / "report.json"));
  EXPECT_EQ(j["files"].get<int>(), r.files);
  EXPECT_EQ(j["kept"].get<int>(), r.kept());
  EXPECT_EQ(j["dropped"].get<int>(), r.dropped());
  ASSERT_EQ(j["entries"].size(), r.entries.size());
  int kept = 0;
  for (const auto& e : j["entries"]) kept += e["kept"].get<bool>();
  EXPECT_EQ(kept, r.kept());
  std::string md = read_file(dir.path() / "report.md");
  EXPECT_NE(md.find("kept: " + std::to_string(r.kept())), std::string::npos);
  std::map<std::string, int> by_reason;
  for (const auto& e : r.entries)
    if (!e.kept) ++by_reason[e.category];
  int sum = 0;
  for (const auto& [k, v] : by_reason) {
    sum += v;
    EXPECT_NE(md.find("| " + k + " | " + std::to_string(v) + " |"), std::string::npos) << k;
  }
  EXPECT_EQ(sum, r.dropped());
}

}  // namespace
}  // namespace mm
