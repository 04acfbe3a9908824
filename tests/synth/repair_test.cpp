#include "synth/repair.h"

#include <gtest/gtest.h>

#include "compact/compact.h"
#include "graph/validate.h"
#include "synth/node_reader.h"

namespace mm {
namespace {

Graph base_graph() {
  return read_compact_graph(R"(graph: g
nodes:
- {id: gray, type: uniform, params: {colorswitch: false}}
- {id: color, type: uniform, params: {outputcolor: [1, 0, 0, 1]}}
)");
}

RepairResult repair_text(const Graph& g, const std::string& text) {
  return repair_node(g, infer_types(g, Catalog::builtin()), read_compact_node(text));
}

// After appending the repair, the graph has no errors (no outputs required).
void expect_valid_after(Graph g, const RepairResult& r) {
  for (const auto& n : r.inserted) g.nodes.push_back(n);
  g.nodes.push_back(r.node);
  ValidateOptions vo;
  vo.require_outputs = false;
  for (const auto& d : validate(g, Catalog::builtin(), nullptr, vo))
    EXPECT_NE(d.severity, Severity::Error) << d.to_string();
}

// A lenient read of a model's node, its refused parameters as repair records.
std::optional<Node> read_repairing(const std::string& text, std::vector<RepairRecord>& recs) {
  ModelNode m = read_model_node(text);
  recs = refused_param_records(m.refused);
  EXPECT_EQ(bool(m.node), !m.error) << text;
  return m.node;
}

TEST(Repair, DropsParametersTheTypeLacks) {
  Graph g = base_graph();
  std::vector<RepairRecord> recs;
  Node n = *read_repairing(
      "- {id: b, type: blur, in: {input1: gray}, params: {intensity: 3, sharpness: 2, "
      "glow: [1, 2]}}",
      recs);
  ASSERT_EQ(recs.size(), 2u);
  EXPECT_EQ(recs[0].kind, RepairKind::DropParam);
  EXPECT_EQ(recs[0].field, "params.sharpness");
  EXPECT_EQ(recs[1].field, "params.glow");
  EXPECT_EQ(n.params.count("sharpness"), 0u);
  ASSERT_EQ(n.params.count("intensity"), 1u);  // the valid one stays
  EXPECT_EQ(std::get<float>(n.params.at("intensity").value), 3.f);
  EXPECT_EQ(n.inputs.at("input1").node, "gray");
  auto r = repair_node(g, infer_types(g, Catalog::builtin()), n);
  EXPECT_TRUE(r.records.empty());
  expect_valid_after(g, r);
  // Only parameters are repaired: a syntax error or an unknown type is still an error.
  recs.clear();
  EXPECT_FALSE(read_repairing("- {id: b, type: blur, params: {", recs));
  EXPECT_FALSE(read_repairing("- {id: b, type: nope, params: {a: 1}}", recs));
  // A parameter that is the only one goes with its map.
  recs.clear();
  Node m = *read_repairing("- {id: b, type: blur, params: {foo: 1}}", recs);
  EXPECT_EQ(recs.size(), 1u);
  EXPECT_TRUE(m.params.empty());
}

TEST(Repair, DropsParametersOfTheWrongShape) {
  Graph g = base_graph();
  Node n = read_compact_node("- {id: b, type: blur, in: {input1: gray}}");
  n.params["intensity"].value = std::string("strong");  // a float parameter given a string
  auto r = repair_node(g, infer_types(g, Catalog::builtin()), n);
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.records[0].field, "params.intensity");
  EXPECT_TRUE(r.node.params.empty());
}

TEST(Repair, ColorIntoGrayInputInsertsGrayscaleConversion) {
  Graph g = base_graph();
  auto r = repair_text(g, "- {id: n, type: normal, in: {input1: color}}");
  ASSERT_EQ(r.inserted.size(), 1u);
  EXPECT_EQ(r.inserted[0].id, "n_input1_gray");
  EXPECT_EQ(r.inserted[0].type, "grayscaleconversion");
  EXPECT_EQ(r.inserted[0].inputs.at("input1").node, "color");
  EXPECT_EQ(r.node.inputs.at("input1").node, "n_input1_gray");
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.records[0].kind, RepairKind::GrayConversion);
  EXPECT_EQ(r.records[0].inserted_node, "n_input1_gray");
  EXPECT_TRUE(r.repaired_by_conversion());
  expect_valid_after(g, r);
}

TEST(Repair, GrayIntoColorInputInsertsGradientMap) {
  Graph g = base_graph();
  auto r = repair_text(g, "- {id: h, type: hsl, in: {input1: gray}}");
  ASSERT_EQ(r.inserted.size(), 1u);
  EXPECT_EQ(r.inserted[0].id, "h_input1_color");
  EXPECT_EQ(r.inserted[0].type, "gradient");
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.records[0].kind, RepairKind::GradientMap);
  expect_valid_after(g, r);
}

TEST(Repair, VariantInputsFollowTheFirstConnectedOne) {
  Graph g = base_graph();
  // blend's variant inputs in catalog order: source (gray here) decides the mode, so the
  // colour destination is converted to gray; the gray opacity input is fine as it is.
  auto r = repair_text(g,
                       "- {id: m, type: blend, in: {source: gray, destination: color, "
                       "opacity: gray}}");
  ASSERT_EQ(r.inserted.size(), 1u);
  EXPECT_EQ(r.inserted[0].type, "grayscaleconversion");
  EXPECT_EQ(r.node.inputs.at("destination").node, r.inserted[0].id);
  EXPECT_EQ(r.node.inputs.at("source").node, "gray");
  expect_valid_after(g, r);
}

TEST(Repair, ModeParameterDecidesVariantInputs) {
  Graph g = base_graph();
  // A gradient map in gray mode is not a variant-input case (its input is gray); a levels in
  // colour fed gray is variant without a mode param: nothing to repair.
  auto r = repair_text(g, "- {id: l, type: levels, in: {input1: gray}}");
  EXPECT_TRUE(r.records.empty());
  EXPECT_TRUE(r.inserted.empty());
}

TEST(Repair, IdsAreDeterministicAndFresh) {
  Graph g = base_graph();
  g.nodes.push_back(
      read_compact_node("- {id: n_input1_gray, type: uniform, params: {colorswitch: false}}"));
  auto r1 = repair_text(g, "- {id: n, type: normal, in: {input1: color}}");
  auto r2 = repair_text(g, "- {id: n, type: normal, in: {input1: color}}");
  ASSERT_EQ(r1.inserted.size(), 1u);
  EXPECT_EQ(r1.inserted[0].id, "n_input1_gray2");
  EXPECT_EQ(write_compact_node(r1.inserted[0]), write_compact_node(r2.inserted[0]));
}

TEST(Repair, SameSourceTwiceSharesOneConversion) {
  Graph g = base_graph();
  auto r = repair_text(g,
                       "- {id: m, type: blend, in: {source: gray, destination: color, "
                       "opacity: color}}");
  // destination -> gray and opacity (a gray port) -> gray: one conversion of 'color' serves both.
  ASSERT_EQ(r.inserted.size(), 1u);
  EXPECT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.node.inputs.at("opacity").node, r.inserted[0].id);
  expect_valid_after(g, r);
}

TEST(Repair, UnknownTypeIsLeftToTheChecks) {
  Graph g = base_graph();
  Node n;
  n.id = "x";
  n.type = "no_such_type";
  n.params["a"].value = 1.f;
  auto r = repair_node(g, infer_types(g, Catalog::builtin()), n);
  EXPECT_TRUE(r.records.empty());
  EXPECT_EQ(r.node.params.size(), 1u);
}

}  // namespace
}  // namespace mm
