// Runs prep over the Substance corpus: every kept graph re-reads and validates, the report
// counts add up and the report files exist.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "compact/compact.h"
#include "core/file_util.h"
#include "dataset/package_set.h"
#include "dataset/prep.h"
#include "engine/engine.h"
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

TEST(PrepCorpus, InstanceFormatIsInheritedByTheInlinedNodes) {
  // PBR_Graph instances GameMaskPacker, whose graph format is absolute uint16 (the default of
  // its instances): the inlined nodes that inherit their format get it, absolute.
  const std::filesystem::path root = MM_SHARED_DIR "/corpus/sbs/RedpathN__SDTemplate";
  const std::filesystem::path file = root / "Templates/CustomDefault.sbs";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no corpus file " << file;
  PackageSet set({root}, {});
  std::string err;
  const PrepPackage* pp = set.load(file, err);
  ASSERT_NE(pp, nullptr) << err;
  const Graph* g = pp->package->find_graph("PBR_Graph");
  ASSERT_NE(g, nullptr);
  PrepGraphResult r = prep_graph(*pp, *g, set.loader());
  ASSERT_TRUE(r.kept) << r.reason;
  int inlined = 0;
  for (const Node& n : r.graph.nodes) {
    if (n.id.rfind("gamemaskpacker_1__", 0) != 0) continue;
    ++inlined;
    const Param& f = n.params.at("format");
    EXPECT_EQ(f.value, Value(int32_t(1))) << n.id;
    EXPECT_EQ(f.inherit, Inherit::Absolute) << n.id;
  }
  EXPECT_GT(inlined, 0);
  Engine e;
  EvalOptions o;
  o.size_log2 = Int2{6, 6};
  EvalResult er = e.evaluate(r.graph, o);
  EXPECT_TRUE(er.ok()) << to_string(er.diagnostics);
}

TEST(PrepCorpus, DynamicValuesThroughLibraryFunctionInstancesBind) {
  // GBT's Float_Value_Switch reads its bool 'toggle_switch' with get_bool; its instance in
  // GBT_Autotransform_Input_Driver gives it Equality_Float4 (function library) of a value input
  // ("#if equals zero"): an instance node of the "any" type mask whose callee returns a bool.
  const std::filesystem::path corpus = MM_SHARED_DIR "/corpus/sbs";
  const std::filesystem::path file =
      corpus / "gbtunney__gbt-substance2023/packages/autotransform/src/GBT_Autotransform_v3.sbs";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no corpus file " << file;
  PackageSet set({corpus}, {corpus});
  std::string err;
  const PrepPackage* pp = set.load(file, err);
  ASSERT_NE(pp, nullptr) << err;
  const Graph* g = pp->package->find_graph("GBT_Autotransform_Input_Driver");
  ASSERT_NE(g, nullptr);
  PrepGraphOptions io;
  io.foreign_functions = true;
  io.max_nodes = 512;
  PrepGraphResult r = inline_sub_graphs(*pp, *g, set.loader(), io);
  ASSERT_TRUE(r.kept) << r.reason;
  bool moved = false;  // the value input moved to the inlined value processor
  for (const Node& n : r.graph.nodes)
    if (n.id.find("float_value_switch") != std::string::npos && n.inputs.count("#if equals zero"))
      moved = true;
  EXPECT_TRUE(moved);
  Engine e;
  EvalOptions o;
  o.size_log2 = Int2{6, 6};
  o.functions = &set.functions_with_dependencies(*pp);
  EvalResult er = e.evaluate(r.graph, o);
  for (size_t i = 0; i < r.graph.nodes.size(); ++i)
    if (r.graph.nodes[i].type == "valueprocessor")
      EXPECT_TRUE(er.nodes[i].ok) << r.graph.nodes[i].id << ": " << to_string(er.diagnostics);
}

}  // namespace
}  // namespace mm
