// The input_value node: a connectable exposed parameter's value (bound or default, in the
// parameter's declared type) fed to other nodes through value connections ("#name").
#include <gtest/gtest.h>

#include <filesystem>

#include "compact/compact.h"
#include "engine/engine.h"
#include "sbs/sbs_reader.h"
#include "sbs/sbs_writer.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

// k feeds a gray uniform through its value input; v3, n2 and on are read off their own nodes.
constexpr const char* kGraph = R"Y(graph: g
params:
  k: {type: float, default: 0.25}
  v3: {type: float3, default: [0.1, 0.2, 0.3]}
  n2: {type: int2, default: [3, -4]}
  on: {type: bool, default: true}
  name: {type: string, default: abc}
nodes:
- {id: iv, type: input_value, params: {identifier: k}}
- {id: iv3, type: input_value, params: {identifier: v3}}
- {id: ivn, type: input_value, params: {identifier: n2}}
- {id: ivb, type: input_value, params: {identifier: on}}
- {id: u, type: uniform, values: {"#k": float}, in: {"#k": iv}, params: {colorswitch: false, outputcolor: "=mul(get_float1('#k'), 2.0)"}}
)Y";

EvalResult run(Engine& e, const Graph& g, std::map<std::string, Value> params = {}) {
  EvalOptions o;
  o.size_log2 = Int2{3, 3};
  o.params = std::move(params);
  return e.evaluate(g, o);
}

std::string errors(const EvalResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error) s += d.to_string() + "\n";
  return s;
}

std::array<float, 4> value_of(const EvalResult& r, const Graph& g, const char* id) {
  ImagePtr img = r.image(g, id);
  EXPECT_TRUE(img) << id << "\n" << errors(r);
  if (!img) return {};
  EXPECT_EQ(img->width(), 1);
  EXPECT_EQ(img->channels(), 4);
  const float* p = img->at(0, 0);
  return {p[0], p[1], p[2], p[3]};
}

}  // namespace

TEST(InputValue, OutputsTheDefaultInItsDeclaredType) {
  Graph g = read_compact_graph(kGraph);
  Engine e;
  EvalResult r = run(e, g);
  ASSERT_TRUE(r.ok()) << errors(r);
  EXPECT_EQ(value_of(r, g, "iv"), (std::array<float, 4>{0.25f, 0.25f, 0.25f, 1.f}));
  EXPECT_EQ(value_of(r, g, "iv3"), (std::array<float, 4>{0.1f, 0.2f, 0.3f, 1.f}));
  // 3 and -4 survive the graph's 8-bit format: the catalog marks the output as a value output,
  // which the engine does not clamp (no special case by node name).
  EXPECT_TRUE(Catalog::builtin().find("input_value")->outputs.at(0).value);
  EXPECT_FALSE(Catalog::builtin().find("uniform")->outputs.at(0).value);
  EXPECT_EQ(value_of(r, g, "ivn"), (std::array<float, 4>{3.f, -4.f, 0.f, 1.f}));
  EXPECT_EQ(value_of(r, g, "ivb"), (std::array<float, 4>{1.f, 1.f, 1.f, 1.f}));
  ImagePtr u = r.image(g, "u");
  ASSERT_TRUE(u);
  EXPECT_FLOAT_EQ(u->at(5, 6)[0], 0.5f);  // 2 * 0.25
}

TEST(InputValue, BoundValueWinsAndReexecutes) {
  Graph g = read_compact_graph(kGraph);
  Engine e;
  ASSERT_TRUE(run(e, g).ok());
  // Same engine: the bound value must not be served from the cache of the default run.
  EvalResult r = run(e, g, {{"k", Value(0.375f)}, {"n2", Value(Int2{7, 8})}});
  ASSERT_TRUE(r.ok()) << errors(r);
  EXPECT_FLOAT_EQ(r.image(g, "u")->at(0, 0)[0], 0.75f);
  EXPECT_EQ(value_of(r, g, "ivn"), (std::array<float, 4>{7.f, 8.f, 0.f, 1.f}));
  // An int bound to a float parameter converts to the declared type.
  EvalResult r2 = run(e, g, {{"k", Value(int32_t{2})}});
  ASSERT_TRUE(r2.ok()) << errors(r2);
  EXPECT_EQ(value_of(r2, g, "iv"), (std::array<float, 4>{2.f, 2.f, 2.f, 1.f}));
  EvalResult r3 = run(e, g);
  EXPECT_FLOAT_EQ(r3.image(g, "u")->at(0, 0)[0], 0.5f);
}

TEST(InputValue, UnknownParameterNamesNodeAndField) {
  Graph g = read_compact_graph(kGraph);
  g.find("iv")->params["identifier"].value = std::string("nope");
  Engine e;
  EvalResult r = run(e, g);
  ASSERT_FALSE(r.ok());
  bool found = false;
  for (const auto& d : r.diagnostics)
    if (d.severity == Severity::Error && d.node == "iv") {
      found = true;
      EXPECT_EQ(d.field, "params.identifier");
      EXPECT_NE(d.message.find("'nope'"), std::string::npos) << d.message;
    }
  EXPECT_TRUE(found) << errors(r);
}

TEST(InputValue, NonNumericParameterAndBadBindingAreErrors) {
  Graph g = read_compact_graph(kGraph);
  g.find("ivb")->params["identifier"].value = std::string("name");
  Engine e;
  EvalResult r = run(e, g);
  EXPECT_NE(errors(r).find("is of type string"), std::string::npos) << errors(r);
  Graph g2 = read_compact_graph(kGraph);
  EvalResult r2 = run(e, g2, {{"k", Value(std::string("x"))}});
  EXPECT_NE(errors(r2).find("is not of its type float"), std::string::npos) << errors(r2);
}

TEST(InputValue, RoundTripsThroughCompactAndSbs) {
  Graph g = read_compact_graph(kGraph);
  std::string text = write_compact_graph(g);
  EXPECT_EQ(read_compact_graph(text), g);
  std::string xml = write_sbs(g);
  Package p = read_sbs(xml, "iv.sbs");
  ASSERT_EQ(p.graphs.size(), 1u);
  const Graph& back = p.graphs[0];
  // The reader names nodes after their type; find the value input of k.
  const Node* iv = nullptr;
  for (const auto& n : back.nodes)
    if (n.type == "input_value" && n.params.count("identifier") &&
        n.params.at("identifier").value == Value(std::string("k")))
      iv = &n;
  ASSERT_TRUE(iv);
  EXPECT_EQ(iv->type, "input_value");
  EXPECT_FALSE(iv->custom_def) << "the catalog knows input_value";
  // Second generation is exact (the first may add layout and uids).
  Package p2 = read_sbs(write_sbs(back), "iv2.sbs");
  ASSERT_EQ(p2.graphs.size(), 1u);
  EXPECT_EQ(p2.graphs[0], back);
  EXPECT_EQ(write_compact_graph(p2.graphs[0]), write_compact_graph(back));
  Engine e;
  EvalResult r = run(e, back, {{"k", Value(0.125f)}});
  ASSERT_TRUE(r.ok()) << errors(r);
  std::string uid;
  for (const auto& n : back.nodes)
    if (n.type == "uniform") uid = n.id;
  ASSERT_FALSE(uid.empty());
  EXPECT_FLOAT_EQ(r.image(back, uid)->at(0, 0)[0], 0.25f);
}

TEST(InputValue, CorpusValueGraphsExecute) {
  fs::path file = fs::path(MM_SHARED_DIR) / "corpus" / "sbs" / "gbtunney__gbt-substance2023" /
                  "packages" / "value-processor-utilities" / "src" /
                  "GBT_Value_Processor_Utilities.sbs";
  if (!fs::exists(file)) GTEST_SKIP() << "corpus not available: " << file;
  Package p = read_sbs_file(file);
  int executed = 0;
  for (const char* name : {"Float_Value_Graph", "Float_Value_Switch"}) {
    const Graph* g = nullptr;
    for (const auto& x : p.graphs)
      if (x.name == name || fs::path(x.name).filename() == name) g = &x;
    ASSERT_TRUE(g) << name;
    int value_nodes = 0;
    for (const auto& n : g->nodes) {
      if (n.type != "input_value") continue;
      ++value_nodes;
      EXPECT_FALSE(n.custom_def);
    }
    EXPECT_GT(value_nodes, 0) << name;
    Engine e;
    EvalOptions o;
    o.size_log2 = Int2{7, 7};
    EvalResult r = e.evaluate(*g, o);
    // Errors other than an output's missing usage (not an execution failure: prep renames
    // those outputs), and every node must have run.
    std::string errs;
    for (const auto& d : r.diagnostics)
      if (d.severity == Severity::Error && d.field != "params.usage") errs += d.to_string() + "\n";
    EXPECT_EQ(errs, "") << name;
    bool all_ran = true;
    for (const auto& n : g->nodes)
      if (n.type != "output" && !r.image(*g, n.id)) {
        all_ran = false;
        ADD_FAILURE() << name << ": node " << n.id << " (" << n.type << ") did not run";
      }
    EXPECT_TRUE(all_ran) << name;
    if (errs.empty() && all_ran) ++executed;
  }
  EXPECT_EQ(executed, 2);
}

}  // namespace mm
