// Dependency resolution through the package path on real corpus packages: GBT_Repeater depends
// on the compiled GBT_Value_Processor_Utilities.sbsar, whose source .sbs (and that of the
// functions it calls, GBT_Functions) is elsewhere in the collection. With the package path the
// sub-graphs inline and the graph executes; without it the reason names the compiled package.
#include <gtest/gtest.h>

#include <filesystem>

#include "catalog/catalog.h"
#include "core/thread_pool.h"
#include "dataset/package_set.h"
#include "engine/engine.h"
#include "graph/validate.h"
#include "support/run_cli.h"

namespace mm {
namespace {
namespace fs = std::filesystem;

const fs::path kGbt = fs::path(MM_SHARED_DIR) / "corpus/sbs/gbtunney__gbt-substance2023/packages";
const char* kRepeater = "sd-utilities/src/GBT_Repeater.sbs";
const char* kUtilities = "value-processor-utilities/src/GBT_Value_Processor_Utilities.sbs";
const char* kFunctions = "functions/src/GBT_Functions.sbs";

// Where the copy keeps the utilities' source: not where GBT_Repeater's dependency
// (../../value-processor-utilities/dist/GBT_Value_Processor_Utilities.sbsar) or its source
// folder would be, so only the package path finds it.
const char* kVendored = "vendor/vpu/GBT_Value_Processor_Utilities.sbs";

// A copy of the three packages (so the test can add a clashing one).
void copy_packages(const fs::path& to) {
  for (auto [from, into] : {std::pair{kRepeater, kRepeater}, std::pair{kUtilities, kVendored},
                            std::pair{kFunctions, kFunctions}}) {
    fs::create_directories((to / into).parent_path());
    fs::copy_file(kGbt / from, to / into);
  }
}

EvalResult run(const Graph& g, const std::vector<FunctionDef>& fns) {
  ThreadPool pool(1);
  EvalOptions eo;
  eo.size_log2 = Int2{6, 6};
  eo.pool = &pool;
  eo.functions = &fns;
  return Engine(Catalog::builtin()).evaluate(g, eo);
}

TEST(PackageSet, CompiledDependencyResolvesThroughThePackagePath) {
  if (!fs::exists(kGbt / kRepeater)) GTEST_SKIP() << "corpus not found";
  test::TempDir tmp;
  copy_packages(tmp.path());
  const fs::path repeater = tmp.path() / kRepeater;

  PackageSet with({tmp.path() / "sd-utilities"}, {tmp.path()});
  std::string err;
  const PrepPackage* pp = with.load(repeater, err);
  ASSERT_NE(pp, nullptr) << err;
  const Graph* g = pp->package->find_graph("GBT_Repeater_Color");
  ASSERT_NE(g, nullptr);
  PrepGraphOptions io;
  io.foreign_functions = true;
  PrepGraphResult r = inline_sub_graphs(*pp, *g, with.loader(), io);
  ASSERT_TRUE(r.kept) << r.category << ": " << r.reason;
  EXPECT_GT(r.nodes_after, r.nodes_before);  // the value-processor utilities are inlined
  // The inlined sub-graphs call GBT_Functions' functions: found through the dependencies.
  const auto& fns = with.functions_with_dependencies(*pp);
  EXPECT_GT(fns.size(), pp->package->functions.size());
  EvalResult er = run(r.graph, fns);
  // Every node runs (the outputs have no usage, which only an output node reports).
  for (const Diagnostic& d : er.diagnostics)
    if (d.severity == Severity::Error && d.field != "params.usage") ADD_FAILURE() << d.to_string();
  for (size_t i = 0; i < r.graph.nodes.size(); ++i)
    if (r.graph.nodes[i].type != "output") EXPECT_TRUE(er.nodes[i].ok) << r.graph.nodes[i].id;

  // Without a package path the compiled package has no graph to inline; the reason says so.
  PackageSet without({tmp.path()}, {});
  const PrepPackage* pw = without.load(repeater, err);
  ASSERT_NE(pw, nullptr) << err;
  PrepGraphResult rw =
      inline_sub_graphs(*pw, *pw->package->find_graph("GBT_Repeater_Color"), without.loader(), io);
  EXPECT_FALSE(rw.kept);
  EXPECT_EQ(rw.category, "dependency not inlinable");
  EXPECT_NE(rw.reason.find("compiled dependency, no source found: "
                           "../../value-processor-utilities/dist/"
                           "GBT_Value_Processor_Utilities.sbsar"),
            std::string::npos)
      << rw.reason;
  // As render inlines: the instances that cannot be inlined stay, each with its reason, and
  // the rest of the graph is kept.
  PrepGraphOptions lenient = io;
  lenient.keep_uninlinable = true;
  PrepGraphResult rl = inline_sub_graphs(*pw, *pw->package->find_graph("GBT_Repeater_Color"),
                                         without.loader(), lenient);
  ASSERT_TRUE(rl.kept) << rl.reason;
  ASSERT_FALSE(rl.left.empty());
  for (const PrepLeftInstance& l : rl.left) {
    const Node* n = rl.graph.find(l.node);
    ASSERT_NE(n, nullptr) << l.node;
    ASSERT_TRUE(n->custom_def);
    EXPECT_NE(n->custom_def->unavailable.find("compiled dependency, no source found"),
              std::string::npos)
        << n->custom_def->unavailable;
  }

  // Two sources of that name on the package path: an error naming both.
  fs::create_directories(tmp.path() / "copy");
  fs::copy_file(tmp.path() / kVendored, tmp.path() / "copy/GBT_Value_Processor_Utilities.sbs");
  PackageSet two({tmp.path() / "sd-utilities"}, {tmp.path()});
  const PrepPackage* pt = two.load(repeater, err);
  ASSERT_NE(pt, nullptr) << err;
  PrepGraphResult rt =
      inline_sub_graphs(*pt, *pt->package->find_graph("GBT_Repeater_Color"), two.loader(), io);
  EXPECT_FALSE(rt.kept);
  EXPECT_NE(rt.reason.find("ambiguous"), std::string::npos) << rt.reason;
  EXPECT_NE(rt.reason.find("copy"), std::string::npos) << rt.reason;
}

TEST(PackageSet, GraphInstanceInputsTakeGrayAndColorEachOnItsOwn) {
  if (!fs::exists(kGbt / kUtilities)) GTEST_SKIP() << "corpus not found";
  // GBT_Get_Max_Min_Greyscale feeds a gray and a colour source to two inputs of one
  // Float_Value_Merge instance: each input of a graph instance has its own type.
  PackageSet set({kGbt / "value-processor-utilities"}, {kGbt});
  std::string err;
  const PrepPackage* pp = set.load(kGbt / kUtilities, err);
  ASSERT_NE(pp, nullptr) << err;
  const Graph* g = pp->package->find_graph("GBT_Get_Max_Min_Greyscale");
  ASSERT_NE(g, nullptr);
  const Node* merge = g->find("float_value_merge_1");
  ASSERT_NE(merge, nullptr);
  ASSERT_TRUE(merge->custom_def);
  for (const PortDef& p : merge->custom_def->inputs) EXPECT_EQ(p.type, PortType::Any) << p.name;
  for (const Diagnostic& d : validate(*g, Catalog::builtin()))
    EXPECT_EQ(d.message.find("gray/color mismatch"), std::string::npos) << d.to_string();
  PrepGraphOptions io;
  io.foreign_functions = true;
  PrepGraphResult r = inline_sub_graphs(*pp, *g, set.loader(), io);
  ASSERT_TRUE(r.kept) << r.reason;
  // The unconnected value inputs of the inlined sub-graphs became value processors.
  int vps = 0;
  for (const Node& n : r.graph.nodes) vps += n.type == "valueprocessor";
  EXPECT_GT(vps, 0);
  EvalResult er = run(r.graph, set.functions_with_dependencies(*pp));
  for (const Diagnostic& d : er.diagnostics)
    if (d.severity == Severity::Error && d.field != "params.usage") ADD_FAILURE() << d.to_string();
}

}  // namespace
}  // namespace mm
