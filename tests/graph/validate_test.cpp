// validate(): every problem is reported at once, each naming node and field.
#include "graph/validate.h"

#include <gtest/gtest.h>

namespace mm {
namespace {

const Catalog& cat() {
  static const Catalog c = Catalog::from_yaml({{"t.yaml", R"(
common_params:
  - {name: outputsize, type: int2, default: [0, 0], inherit: relative_to_input, doc: s}
nodes:
- name: gen
  kind: atomic
  filter: gen
  label: Gen
  doc: generator with a color switch
  mode: {param: colorswitch}
  outputs: [{name: output, type: variant}]
  params:
    - {name: colorswitch, type: bool, default: false, doc: c}
    - {name: amount, type: float, default: 0.5, min: 0, max: 1, hard_min: 0, doc: a}
    - {name: mode, type: enum, enum: [one, two, three], default: one, doc: m}
- name: filt
  kind: atomic
  filter: filt
  label: Filt
  doc: variant filter
  inputs: [{name: input1, type: variant, primary: true}, {name: input2, type: variant}, {name: mask, type: gray}]
  outputs: [{name: output, type: variant}]
- name: split
  kind: atomic
  filter: split
  label: Split
  doc: two outputs
  inputs: [{name: input, type: color}]
  outputs: [{name: r, type: gray}, {name: rgb, type: color}]
- name: val
  kind: atomic
  filter: val
  label: Val
  doc: a value source (a 1x1 colour image of its components)
  outputs: [{name: output, type: color, value: true}]
- name: output
  kind: output
  label: Output
  doc: out
  common: false
  inputs: [{name: inputNodeOutput, type: variant, required: true}]
  outputs: [{name: output, type: variant}]
  params:
    - {name: identifier, type: string, default: "", doc: i}
    - {name: usage, type: string, default: "", doc: u}
)"}});
  return c;
}

Node node(std::string id, std::string type) {
  Node n;
  n.id = std::move(id);
  n.type = std::move(type);
  return n;
}

Node out(std::string id, std::string src, std::string usage) {
  Node n = node(id, "output");
  n.inputs["inputNodeOutput"] = {std::move(src), ""};
  n.params["identifier"].value = id;
  if (!usage.empty()) n.params["usage"].value = usage;
  return n;
}

bool has(const Diagnostics& d, const std::string& node, const std::string& field,
         const std::string& text, Severity sev = Severity::Error) {
  for (const auto& x : d)
    if (x.node == node && x.field == field && x.severity == sev &&
        x.message.find(text) != std::string::npos)
      return true;
  return false;
}

TEST(Validate, ValidGraphHasNoErrors) {
  Graph g;
  g.name = "ok";
  g.nodes.push_back(node("g1", "gen"));
  Node f = node("f", "filt");
  f.inputs["input1"] = {"g1", ""};
  g.nodes.push_back(f);
  g.nodes.push_back(out("o", "f", "height"));
  GraphTypes t;
  auto d = validate(g, cat(), &t);
  EXPECT_FALSE(has_errors(d)) << to_string(d);
  EXPECT_EQ(t.outputs[1][0], PortType::Gray);  // follows the gray generator
}

// Value outputs carry values, not images: they neither decide nor contradict a variant node's
// gray/colour mode, and a gray port reads them (through the mean of their components).
TEST(Validate, ValueOutputsTakeNoPartInColourInference) {
  Graph g;
  g.name = "values";
  g.nodes.push_back(node("v", "val"));
  g.nodes.push_back(node("g1", "gen"));  // gray
  Node f = node("f", "filt");
  f.inputs["input1"] = {"g1", ""};
  f.inputs["input2"] = {"v", ""};  // colour-typed value next to a gray image
  f.inputs["mask"] = {"v", ""};    // a gray port
  g.nodes.push_back(f);
  Node f2 = node("f2", "filt");  // fed by the value only: its default mode
  f2.inputs["input1"] = {"v", ""};
  g.nodes.push_back(f2);
  g.nodes.push_back(out("o", "f", "height"));
  g.nodes.push_back(out("o2", "f2", "roughness"));
  GraphTypes t;
  auto d = validate(g, cat(), &t);
  EXPECT_FALSE(has_errors(d)) << to_string(d);
  EXPECT_EQ(t.mode[2], PortType::Gray);
  EXPECT_EQ(t.outputs[2][0], PortType::Gray);
  const NodeDef* filt = cat().find("filt");
  ASSERT_NE(filt, nullptr);
  EXPECT_EQ(t.mode[3], filt->variant_default);
  // An image of the same colour type is still a mismatch.
  Node c = node("c", "gen");
  c.params["colorswitch"].value = true;
  g.nodes.push_back(c);
  g.nodes[2].inputs["input2"] = {"c", ""};
  EXPECT_TRUE(has(validate(g, cat()), "f", "inputs.input2", "gray/color mismatch"));
}

TEST(Validate, ReportsEveryProblemAtOnce) {
  Graph g;
  g.name = "bad";
  Node a = node("a", "gen");
  a.params["amount"].value = int32_t{3};  // wrong type
  a.params["nosuch"].value = 1.f;         // unknown parameter
  a.params["mode"].value = int32_t{7};    // enum out of range
  g.nodes.push_back(a);
  Node b = node("b", "gen");
  b.params["amount"].value = -1.f;       // below hard min
  b.params["colorswitch"].value = true;  // color
  g.nodes.push_back(b);
  g.nodes.push_back(node("a", "gen"));   // duplicate id
  g.nodes.push_back(node("u", "nope"));  // unknown type
  Node f = node("f", "filt");
  f.inputs["input1"] = {"a", ""};
  f.inputs["input2"] = {"b", ""};  // gray vs color on variant inputs
  f.inputs["mask"] = {"b", ""};    // color into gray slot
  f.inputs["zzz"] = {"a", ""};     // unknown slot
  g.nodes.push_back(f);
  Node h = node("h", "filt");
  h.inputs["input1"] = {"ghost", ""};  // dangling
  g.nodes.push_back(h);
  Node s = node("s", "split");
  s.inputs["input"] = {"b", ""};
  g.nodes.push_back(s);
  Node t = node("t", "filt");
  t.inputs["input1"] = {"s", "nope"};  // no such output
  g.nodes.push_back(t);
  g.nodes.push_back(out("o1", "f", ""));  // missing usage
  Node o2 = node("o2", "output");         // missing connection and identifier
  o2.params["usage"].value = std::string("normal");
  g.nodes.push_back(o2);
  auto d = validate(g, cat());
  EXPECT_TRUE(has(d, "a", "params.amount", "wrong value type")) << to_string(d);
  EXPECT_TRUE(has(d, "a", "params.nosuch", "no parameter 'nosuch'"));
  EXPECT_TRUE(has(d, "a", "params.mode", "not one of one, two, three"));
  EXPECT_TRUE(has(d, "b", "params.amount", "outside the allowed range"));
  EXPECT_TRUE(has(d, "a", "id", "duplicate node id"));
  EXPECT_TRUE(has(d, "u", "type", "unknown node type 'nope'"));
  EXPECT_TRUE(has(d, "f", "inputs.input2", "gray/color mismatch"));
  EXPECT_TRUE(has(d, "f", "inputs.mask", "gray/color mismatch"));
  EXPECT_TRUE(has(d, "f", "inputs.zzz", "no input 'zzz'"));
  EXPECT_TRUE(has(d, "h", "inputs.input1", "not a node of this graph"));
  EXPECT_TRUE(has(d, "t", "inputs.input1", "no output 'nope'"));
  // Designer renders both: an output without usage is written by identifier, an open one is
  // black. Warnings, not errors.
  EXPECT_TRUE(has(d, "o1", "params.usage", "no usage", Severity::Warning));
  EXPECT_TRUE(has(d, "o2", "inputs.inputNodeOutput", "renders as black", Severity::Warning));
  EXPECT_FALSE(has(d, "o1", "params.usage", "no usage"));
  EXPECT_FALSE(has(d, "o2", "inputs.inputNodeOutput", "not connected"));
  EXPECT_TRUE(has(d, "o2", "params.identifier", "no identifier"));
  for (const auto& x : d) EXPECT_EQ(x.graph, "bad");
}

TEST(Validate, SoftRangeIsAWarning) {
  Graph g;
  g.name = "w";
  Node a = node("a", "gen");
  a.params["amount"].value = 1.5f;
  g.nodes.push_back(a);
  g.nodes.push_back(out("o", "a", "height"));
  auto d = validate(g, cat());
  EXPECT_FALSE(has_errors(d));
  EXPECT_TRUE(has(d, "a", "params.amount", "usual range", Severity::Warning));
}

TEST(Validate, NanIsAnError) {
  Graph g;
  g.name = "nan";
  Node a = node("a", "gen");
  a.params["amount"].value = std::numeric_limits<float>::quiet_NaN();
  g.nodes.push_back(a);
  g.nodes.push_back(out("o", "a", "height"));
  EXPECT_TRUE(has(validate(g, cat()), "a", "params.amount", "not a finite number"));
}

TEST(Validate, Cycle) {
  Graph g;
  g.name = "c";
  Node a = node("a", "filt");
  a.inputs["input1"] = {"b", ""};
  Node b = node("b", "filt");
  b.inputs["input1"] = {"a", ""};
  g.nodes = {a, b, out("o", "b", "height")};
  auto d = validate(g, cat());
  bool found = false;
  for (const auto& x : d)
    if (x.message.find("cycle: ") != std::string::npos) found = true;
  EXPECT_TRUE(found) << to_string(d);
}

TEST(Validate, GraphWithoutOutput) {
  Graph g;
  g.name = "none";
  g.nodes.push_back(node("a", "gen"));
  EXPECT_TRUE(has(validate(g, cat()), "", "outputs", "no output node"));
  ValidateOptions o;
  o.require_outputs = false;
  EXPECT_FALSE(has_errors(validate(g, cat(), nullptr, o)));
}

TEST(Validate, DuplicateOutputIdentifier) {
  Graph g;
  g.name = "dup";
  g.nodes.push_back(node("a", "gen"));
  Node o1 = out("o1", "a", "height");
  Node o2 = out("o2", "a", "roughness");
  o2.params["identifier"].value = std::string("o1");
  g.nodes = {g.nodes[0], o1, o2};
  EXPECT_TRUE(has(validate(g, cat()), "o2", "params.identifier", "also used"));
}

TEST(Validate, TopologicalOrderPutsSourcesFirst) {
  Graph g;
  g.name = "topo";
  Node f = node("f", "filt");
  f.inputs["input1"] = {"a", ""};
  g.nodes = {out("o", "f", "height"), f, node("a", "gen")};
  auto order = topological_order(g);
  ASSERT_TRUE(order);
  EXPECT_EQ(*order, (std::vector<int>{2, 1, 0}));
}

TEST(Usage, Aliases) {
  EXPECT_EQ(canonical_usage("diffuse"), "baseColor");
  EXPECT_EQ(canonical_usage("Albedo"), "baseColor");
  EXPECT_EQ(canonical_usage("metalness"), "metallic");
  EXPECT_EQ(canonical_usage("ambientOcclusion"), "ambientOcclusion");
  EXPECT_TRUE(is_pbr_usage("height"));
  EXPECT_FALSE(is_pbr_usage("opacity"));
}

}  // namespace
}  // namespace mm
