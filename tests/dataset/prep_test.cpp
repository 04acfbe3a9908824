// Unit tests of dataset preprocessing on small hand-built packages.
#include <gtest/gtest.h>

#include <filesystem>

#include "compact/compact.h"
#include "core/file_util.h"
#include "dataset/prep.h"
#include "engine/engine.h"
#include "fn/fn_text.h"
#include "graph/validate.h"
#include "sbs/sbs_writer.h"
#include "support/run_cli.h"

namespace mm {
namespace {

Node uniform(const std::string& id, Float4 c) {
  Node n;
  n.id = id;
  n.type = "uniform";
  n.params["outputcolor"].value = c;
  return n;
}

Node output(const std::string& id, const std::string& usage, const std::string& src) {
  Node n;
  n.id = id;
  n.type = "output";
  n.params["identifier"].value = id;
  n.params["usage"].value = usage;
  if (!src.empty()) n.inputs["inputNodeOutput"] = {src, ""};
  return n;
}

std::shared_ptr<const FunctionGraph> fn(const char* text) {
  return std::make_shared<const FunctionGraph>(parse_function(text));
}

// Sub-graph "mix": blend(fg over bg) with opacity read from exposed parameter `k`.
Graph mix_subgraph() {
  Graph s;
  s.name = "mix";
  GraphParam k;
  k.id = "k";
  k.type = ValueType::Float;
  k.default_value = 0.25f;
  s.params.push_back(k);
  Node fg, bg;
  fg.id = "input_color_1";
  fg.type = "input_color";
  fg.params["identifier"].value = std::string("fg");
  bg.id = "input_color_2";
  bg.type = "input_color";
  bg.params["identifier"].value = std::string("bg");
  Node b;
  b.id = "blend_1";
  b.type = "blend";
  b.inputs["source"] = {"input_color_1", ""};
  b.inputs["destination"] = {"input_color_2", ""};
  b.params["opacitymult"].value = 1.f;
  b.params["opacitymult"].function = fn("get_float1('k')");
  s.nodes = {fg, bg, b, output("out", "", "blend_1")};
  return s;
}

// The definition an instance node of graph `graph` of `package` carries: the given inputs,
// colour outputs and parameters, then the common parameters.
std::shared_ptr<NodeDef> sub_graph_def(const std::string& package, const std::string& graph,
                                       const std::vector<std::string>& inputs,
                                       const std::vector<std::string>& outputs,
                                       const std::vector<ParamDef>& params = {}) {
  auto d = std::make_shared<NodeDef>();
  d->name = package + "/" + graph;
  d->kind = NodeKind::Library;
  d->sbs_package = package;
  d->sbs_graph = graph;
  d->label = graph;
  d->category = "custom";
  d->doc = "test";
  for (const std::string& in : inputs) {
    PortDef port;
    port.name = in;
    d->inputs.push_back(port);
  }
  for (const std::string& out : outputs) {
    PortDef port;
    port.name = out;
    port.type = PortType::Color;
    d->outputs.push_back(port);
  }
  d->params = params;
  for (const auto& c : Catalog::builtin().common_params()) d->params.push_back(c);
  return d;
}

// Instance node of graph "mix" of the same package.
Node mix_instance(const std::string& id) {
  ParamDef k;
  k.name = "k";
  k.type = ValueType::Float;
  k.default_value = 0.f;
  k.doc = "test";
  auto d = sub_graph_def("?himself", "mix", {"fg", "bg"}, {"out"}, {k});
  Node n;
  n.id = id;
  n.type = d->name;
  n.custom_def = d;
  n.inputs["fg"] = {"red", ""};
  n.inputs["bg"] = {"blue", ""};
  return n;
}

// Package: graph "main" = red/blue uniforms through an instance of "mix" into a baseColor output.
Package mix_package(std::optional<Param> k) {
  Package p;
  p.identifier = "pkg";
  p.dependencies.push_back({"?himself", "1"});
  Graph m;
  m.name = "main";
  Node inst = mix_instance("mix_1");
  if (k) inst.params["k"] = *k;
  m.nodes = {uniform("red", {1, 0, 0, 1}), uniform("blue", {0, 0, 1, 1}), inst,
             output("basecolor", "baseColor", "mix_1")};
  p.graphs = {m, mix_subgraph()};
  return p;
}

PrepGraphResult prep(const Package& p, const Graph& g, PrepLoader loader = {}) {
  PrepPackage pp;
  pp.package = &p;
  pp.key = "pkg.sbs";
  return prep_graph(pp, g, loader);
}

// Pixel (0, 0) of the graph's output node `id`.
Float4 render_pixel(const Graph& g, const std::string& id) {
  Engine e;
  EvalOptions o;
  o.size_log2 = Int2{4, 4};
  EvalResult r = e.evaluate(g, o);
  EXPECT_TRUE(r.ok()) << to_string(r.diagnostics);
  ImagePtr img = r.image(g, id);
  if (!img) return {-1, -1, -1, -1};
  const float* px = img->at(0, 0);
  return {rgba_channel(*img, px, 0), rgba_channel(*img, px, 1), rgba_channel(*img, px, 2),
          rgba_channel(*img, px, 3)};
}

TEST(Prep, PrunesAndCanonicalizesUsages) {
  Package p;
  Graph g;
  g.name = "g";
  g.nodes = {uniform("a", {1, 0, 0, 1}),
             uniform("b", {0, 1, 0, 1}),
             uniform("unused", {0, 0, 0, 1}),
             output("o1", "diffuse", "a"),
             output("o2", "ambientOcclusion", "b"),
             output("o3", "Metalness", "a"),
             output("o4", "albedo", "b")};
  p.graphs = {g};
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  EXPECT_EQ(r.nodes_before, 7);
  EXPECT_EQ(r.nodes_after, 3);  // a, o1 and o3; o4 repeats baseColor and is dropped with b
  std::vector<std::string> ids;
  for (const auto& n : r.graph.nodes) ids.push_back(n.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"a", "o1", "o3"}));
  EXPECT_EQ(r.outputs, (std::vector<std::string>{"baseColor", "metallic"}));
  EXPECT_EQ(std::get<std::string>(r.graph.find("o3")->params.at("usage").value), "metallic");
}

TEST(Prep, InlinesHimselfSubgraphWithConstantParameter) {
  Param k;
  k.value = 0.75f;
  Package p = mix_package(k);
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  std::vector<std::string> ids;
  for (const auto& n : r.graph.nodes) ids.push_back(n.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"red", "blue", "mix_1__blend_1", "basecolor"}));
  const Node* b = r.graph.find("mix_1__blend_1");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->inputs.at("source"), (Connection{"red", ""}));
  EXPECT_EQ(b->inputs.at("destination"), (Connection{"blue", ""}));
  EXPECT_EQ(r.graph.find("basecolor")->inputs.at("inputNodeOutput"),
            (Connection{"mix_1__blend_1", ""}));
  const FunctionGraph& f = *b->params.at("opacitymult").function;
  ASSERT_EQ(f.nodes.size(), 1u);
  EXPECT_EQ(f.nodes[0].op, "const_float1");
  // Copy blend: fg * k + bg * (1 - k).
  Float4 px = render_pixel(r.graph, "basecolor");
  EXPECT_NEAR(px[0], 0.75f, 1e-3f);
  EXPECT_NEAR(px[1], 0.f, 1e-3f);
  EXPECT_NEAR(px[2], 0.25f, 1e-3f);
}

TEST(Prep, BoundStringParameterBecomesAParentParameter) {
  // Function graphs have no string constant: a string bound to a sub-graph parameter that a
  // function reads (a text node's text, as in GBT_Debug_Map) is read from a new parameter of
  // the parent graph, one per instance and name.
  Param k;
  k.value = 0.75f;
  Package p = mix_package(k);
  Graph& sub = p.graphs[1];
  GraphParam label;
  label.id = "label";
  label.type = ValueType::String;
  label.default_value = std::string("default");
  sub.params.push_back(label);
  Node t;
  t.id = "text_1";
  t.type = "text";
  t.params["text"].value = std::string();
  t.params["text"].function = fn("get_string('label')");
  sub.nodes.insert(sub.nodes.begin(), t);
  p.graphs[0].nodes[2].params["label"].value = std::string("hello");
  PrepPackage pp;
  pp.package = &p;
  pp.key = "pkg.sbs";
  PrepGraphResult r = inline_sub_graphs(pp, p.graphs[0], {});
  ASSERT_TRUE(r.kept) << r.reason;
  const GraphParam* gp = r.graph.find_param("mix_1__label");
  ASSERT_NE(gp, nullptr);
  EXPECT_EQ(gp->type, ValueType::String);
  EXPECT_EQ(gp->default_value, Value(std::string("hello")));
  const Node* tn = r.graph.find("mix_1__text_1");
  ASSERT_NE(tn, nullptr);
  const FunctionGraph& f = *tn->params.at("text").function;
  ASSERT_EQ(f.nodes.size(), 1u);
  EXPECT_EQ(f.nodes[0].op, "get_string");
  EXPECT_EQ(f.nodes[0].data.at("get_string"), Value(std::string("mix_1__label")));
  // Unbound, the sub-graph's default is the parent parameter's value.
  p.graphs[0].nodes[2].params.erase("label");
  r = inline_sub_graphs(pp, p.graphs[0], {});
  ASSERT_TRUE(r.kept) << r.reason;
  ASSERT_NE(r.graph.find_param("mix_1__label"), nullptr);
  EXPECT_EQ(r.graph.find_param("mix_1__label")->default_value, Value(std::string("default")));
}

TEST(Prep, UnsetParameterTakesSubgraphDefault) {
  Package p = mix_package(std::nullopt);
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  Float4 px = render_pixel(r.graph, "basecolor");
  EXPECT_NEAR(px[0], 0.25f, 1e-3f);
  EXPECT_NEAR(px[2], 0.75f, 1e-3f);
}

TEST(Prep, DynamicInstanceValueIsSubstituted) {
  Param k;
  k.value = 0.f;
  k.function = fn("mul(get_float1('amount'), 0.5)");
  Package p = mix_package(k);
  GraphParam amount;
  amount.id = "amount";
  amount.type = ValueType::Float;
  amount.default_value = 0.8f;
  p.graphs[0].params.push_back(amount);
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  const FunctionGraph& f = *r.graph.find("mix_1__blend_1")->params.at("opacitymult").function;
  EXPECT_EQ(format_function(f), format_function(parse_function("mul(get_float1('amount'), 0.5)")));
  Float4 px = render_pixel(r.graph, "basecolor");  // k = 0.8 * 0.5
  EXPECT_NEAR(px[0], 0.4f, 1e-3f);
  EXPECT_NEAR(px[2], 0.6f, 1e-3f);
}

TEST(Prep, DynamicValueReadingParentParameterOfSameName) {
  // The instance passes the parent's own `k` down: spliced reads must stay reads of the parent.
  Param k;
  k.value = 0.f;
  k.function = fn("get_float1('k')");
  Package p = mix_package(k);
  GraphParam pk;
  pk.id = "k";
  pk.type = ValueType::Float;
  pk.default_value = 0.6f;
  p.graphs[0].params.push_back(pk);
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  Float4 px = render_pixel(r.graph, "basecolor");
  EXPECT_NEAR(px[0], 0.6f, 1e-3f);
  EXPECT_NEAR(px[2], 0.4f, 1e-3f);
}

TEST(Prep, UnboundSubgraphInputBecomesItsDefault) {
  Param k;
  k.value = 1.f;
  Package p = mix_package(k);
  p.graphs[0].find("mix_1")->inputs.erase("fg");
  p.graphs[1].find("input_color_1")->params["default"].value = Float4{0, 1, 0, 1};
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  EXPECT_EQ(r.graph.find("mix_1__input_color_1")->type, "uniform");
  Float4 px = render_pixel(r.graph, "basecolor");
  EXPECT_NEAR(px[1], 1.f, 1e-3f);
  EXPECT_NEAR(px[2], 0.f, 1e-3f);
}

TEST(Prep, InstanceSeedIsAddedToTheInlinedNodes) {
  Param k;
  k.value = 0.5f;
  Package p = mix_package(k);
  p.graphs[0].find("mix_1")->params["randomseed"].value = int32_t(7);
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  const Param& s = r.graph.find("mix_1__blend_1")->params.at("randomseed");
  EXPECT_EQ(s.value, Value(int32_t(7)));
  EXPECT_EQ(s.inherit, Inherit::RelativeToParent);
  // An absolute instance seed makes the nodes' relative seeds absolute, offsets added.
  p.graphs[0].find("mix_1")->params["randomseed"].inherit = Inherit::Absolute;
  p.graphs[1].find("blend_1")->params["randomseed"].value = int32_t(2);
  r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  const Param& a = r.graph.find("mix_1__blend_1")->params.at("randomseed");
  EXPECT_EQ(a.value, Value(int32_t(9)));
  EXPECT_EQ(a.inherit, Inherit::Absolute);
}

// Sub-graph "sizes": u_rel (a uniform: relative to an input it does not have, so to the
// parent), u_abs (absolute 2^3) and a blend of them (relative to its input u_abs).
Graph sizes_subgraph() {
  Graph s;
  s.name = "sizes";
  Node rel = uniform("u_rel", {1, 0, 0, 1});
  Node abs = uniform("u_abs", {0, 1, 0, 1});
  abs.params["outputsize"].value = Int2{3, 3};
  abs.params["outputsize"].inherit = Inherit::Absolute;
  Node b;
  b.id = "b";
  b.type = "blend";
  b.inputs["source"] = {"u_rel", ""};
  b.inputs["destination"] = {"u_abs", ""};
  s.nodes = {rel,
             abs,
             b,
             output("o_rel", "", "u_rel"),
             output("o_abs", "", "u_abs"),
             output("o_b", "", "b")};
  return s;
}

Package sizes_package(Param size) {
  Package p;
  p.identifier = "pkg";
  p.dependencies.push_back({"?himself", "1"});
  auto d = sub_graph_def("?himself", "sizes", {}, {"o_rel", "o_abs", "o_b"});
  Node inst;
  inst.id = "sizes_1";
  inst.type = d->name;
  inst.custom_def = d;
  inst.params["outputsize"] = size;
  Graph m;
  m.name = "main";
  m.nodes = {inst, output("r", "baseColor", ""), output("a", "roughness", ""),
             output("bl", "metallic", "")};
  m.nodes[1].inputs["inputNodeOutput"] = {"sizes_1", "o_rel"};
  m.nodes[2].inputs["inputNodeOutput"] = {"sizes_1", "o_abs"};
  m.nodes[3].inputs["inputNodeOutput"] = {"sizes_1", "o_b"};
  p.graphs = {m, sizes_subgraph()};
  return p;
}

// Output widths of the three outputs of `sizes_package` at a parent of 2^4.
std::vector<int> output_widths(const Graph& g) {
  Engine e;
  EvalOptions o;
  o.size_log2 = Int2{4, 4};
  EvalResult r = e.evaluate(g, o);
  EXPECT_TRUE(r.ok()) << to_string(r.diagnostics);
  std::vector<int> w;
  for (const char* id : {"r", "a", "bl"}) w.push_back(r.image(g, id) ? r.image(g, id)->width() : 0);
  return w;
}

TEST(Prep, RelativeInstanceSizeIsComposedWithTheInlinedNodes) {
  Param size;
  size.value = Int2{1, 1};
  size.inherit = Inherit::RelativeToParent;
  Package p = sizes_package(size);
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  const Param& rel = r.graph.find("sizes_1__u_rel")->params.at("outputsize");
  EXPECT_EQ(rel.value, Value(Int2{1, 1}));
  EXPECT_EQ(rel.inherit, Inherit::RelativeToParent);
  const Param& abs = r.graph.find("sizes_1__u_abs")->params.at("outputsize");
  EXPECT_EQ(abs.value, Value(Int2{3, 3}));
  EXPECT_EQ(abs.inherit, Inherit::Absolute);
  EXPECT_FALSE(r.graph.find("sizes_1__b")->params.count("outputsize"));
  // Parent 16 px: the instance is 32 px; u_abs stays 8 px and the blend follows its input.
  EXPECT_EQ(output_widths(r.graph), (std::vector<int>{32, 8, 8}));
}

TEST(Prep, AbsoluteInstanceSizeMakesRelativeNodesAbsolute) {
  Param size;
  size.value = Int2{6, 6};
  size.inherit = Inherit::Absolute;
  Package p = sizes_package(size);
  p.graphs[1].find("u_rel")->params["outputsize"].value = Int2{-1, -1};
  p.graphs[1].find("u_rel")->params["outputsize"].inherit = Inherit::RelativeToParent;
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  const Param& rel = r.graph.find("sizes_1__u_rel")->params.at("outputsize");
  EXPECT_EQ(rel.value, Value(Int2{5, 5}));
  EXPECT_EQ(rel.inherit, Inherit::Absolute);
  EXPECT_EQ(output_widths(r.graph), (std::vector<int>{32, 8, 8}));
}

TEST(Prep, SubgraphBaseParameterIsTheInstanceDefault) {
  // Unset on the instance, the sub-graph's own base parameter applies (here absolute float32).
  Param size;
  size.value = Int2{0, 0};
  size.inherit = Inherit::RelativeToParent;
  Package p = sizes_package(size);
  p.graphs[1].base_params["format"].value = int32_t(3);
  p.graphs[1].base_params["format"].inherit = Inherit::Absolute;
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  for (const char* id : {"sizes_1__u_rel", "sizes_1__u_abs", "sizes_1__b"}) {
    const Param& f = r.graph.find(id)->params.at("format");
    EXPECT_EQ(f.value, Value(int32_t(3))) << id;
    EXPECT_EQ(f.inherit, Inherit::Absolute) << id;
  }
  // A node with its own absolute format keeps it.
  p.graphs[1].find("u_abs")->params["format"].value = int32_t(1);
  p.graphs[1].find("u_abs")->params["format"].inherit = Inherit::Absolute;
  r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  EXPECT_EQ(r.graph.find("sizes_1__u_abs")->params.at("format").value, Value(int32_t(1)));
}

TEST(Prep, InstanceSizeRelativeToItsInputWithAnOffsetIsRejected) {
  // The instance's size would be its input's size plus one: inlined nodes without that input
  // cannot say so.
  Param k;
  k.value = 0.5f;
  Package p = mix_package(k);
  p.graphs[0].find("mix_1")->params["outputsize"].value = Int2{1, 1};
  p.graphs[0].find("mix_1")->params["outputsize"].inherit = Inherit::RelativeToInput;
  auto r = prep(p, p.graphs[0]);
  EXPECT_FALSE(r.kept);
  EXPECT_EQ(r.category, "cannot bind");
  EXPECT_NE(r.reason.find("base parameter 'outputsize' is relative to the instance's input"),
            std::string::npos)
      << r.reason;
  // A dynamic base parameter cannot be inherited either.
  p = mix_package(k);
  p.graphs[0].find("mix_1")->params["randomseed"].function = fn("3");
  r = prep(p, p.graphs[0]);
  EXPECT_FALSE(r.kept);
  EXPECT_NE(r.reason.find("base parameter 'randomseed' is a function"), std::string::npos)
      << r.reason;
}

// The bool `t` of "mix" selects fg (true) or bg: opacity = ifelse(t, 1, 0).
Package toggle_package(std::shared_ptr<const FunctionGraph> t, Float4 compared) {
  Package p = mix_package(std::nullopt);
  Graph& sub = p.graphs[1];
  GraphParam tp;
  tp.id = "t";
  tp.type = ValueType::Bool;
  tp.default_value = false;
  sub.params.push_back(tp);
  sub.find("blend_1")->params["opacitymult"].function = fn("ifelse(get_bool('t'), 1.0, 0.0)");
  Node& inst = p.graphs[0].nodes[2];
  inst.params["t"].value = false;
  inst.params["t"].function = std::move(t);
  // A value processor of the parent feeds the instance's value input "#v".
  Node vp;
  vp.id = "val";
  vp.type = "valueprocessor";
  vp.params["function"].value = std::string();
  FunctionGraph c;
  FnNode k;
  k.op = "const_float4";
  k.type = ValueType::Float4;
  k.data["const_float4"] = compared;
  c.nodes = {k};
  c.root = 0;
  vp.params["function"].function = std::make_shared<const FunctionGraph>(c);
  inst.inputs["#v"] = {"val", ""};
  inst.value_inputs["#v"] = ValueType::Float4;
  p.graphs[0].nodes.insert(p.graphs[0].nodes.begin(), vp);
  return p;
}

// Equality_Float4(#v, 0) of the function library, through an `instance` node that declares the
// "any" type mask as .sbs files do.
std::shared_ptr<const FunctionGraph> equality_instance() {
  FunctionGraph f = parse_function(
      "instance:float(A=get_float4('#v'), B=[0.0, 0.0, 0.0, 0.0]; "
      "'pkg:///Functions/Math/Equality_Float4?dependency=1')");
  f.nodes[f.root].data["#type"] = int32_t(118772);
  return std::make_shared<const FunctionGraph>(std::move(f));
}

TEST(Prep, DynamicValueThroughAnInstanceTakesTheCalleeType) {
  // The instance node's declared type is a mask; Equality_Float4 returns a bool, the type of
  // the get_bool it replaces. Its value input "#v" moves to the inlined blend.
  for (bool equal : {true, false}) {
    Package p =
        toggle_package(equality_instance(), equal ? Float4{0, 0, 0, 0} : Float4{1, 0, 0, 0});
    auto r = prep(p, p.graphs[0]);
    ASSERT_TRUE(r.kept) << r.reason;
    const Node* b = r.graph.find("mix_1__blend_1");
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->inputs.at("#v"), (Connection{"val", ""}));
    EXPECT_EQ(b->value_inputs.at("#v"), ValueType::Float4);
    Float4 px = render_pixel(r.graph, "basecolor");
    EXPECT_NEAR(px[0], equal ? 1.f : 0.f, 1e-3f) << equal;  // fg red when #v == 0
    EXPECT_NEAR(px[2], equal ? 0.f : 1.f, 1e-3f) << equal;
  }
}

TEST(Prep, InstanceValueInputOfTheNodesOwnNameIsRenamed) {
  // The inlined blend has a value input "#v" of its own (from a value processor of the
  // sub-graph, read by its opacity): the instance's "#v" arrives as "#mix_1__v".
  Package p = toggle_package(equality_instance(), Float4{0, 0, 0, 0});
  Graph& sub = p.graphs[1];
  Node inner;
  inner.id = "inner";
  inner.type = "valueprocessor";
  inner.params["function"].value = std::string();
  inner.params["function"].function = fn("0.5");
  sub.nodes.insert(sub.nodes.begin(), inner);
  Node* b = sub.find("blend_1");
  b->inputs["#v"] = {"inner", ""};
  b->value_inputs["#v"] = ValueType::Float;
  b->params["opacitymult"].function = fn("ifelse(get_bool('t'), get_float1('#v'), 0.0)");
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  const Node* m = r.graph.find("mix_1__blend_1");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->inputs.at("#v"), (Connection{"mix_1__inner", ""}));
  EXPECT_EQ(m->inputs.at("#mix_1__v"), (Connection{"val", ""}));
  EXPECT_EQ(m->value_inputs.at("#mix_1__v"), ValueType::Float4);
  Float4 px = render_pixel(r.graph, "basecolor");  // #v == 0: opacity 0.5 from the inner value
  EXPECT_NEAR(px[0], 0.5f, 1e-3f);
  EXPECT_NEAR(px[2], 0.5f, 1e-3f);
}

TEST(Prep, DynamicValueOfAnotherTypeIsRejected) {
  // Function graphs do not convert: a float bound to a bool read is an error naming both.
  Package p = toggle_package(fn("get_float1('x')"), Float4{0, 0, 0, 0});
  auto r = prep(p, p.graphs[0]);
  EXPECT_FALSE(r.kept);
  EXPECT_EQ(r.category, "cannot bind");
  EXPECT_NE(r.reason.find("parameter 't' is float, the read is bool"), std::string::npos)
      << r.reason;
  // An instance calling a function with another result type is rejected the same way.
  FunctionGraph f = parse_function(
      "instance:float(x=get_float1('x'); 'pkg:///Functions/Math/oneminus?dependency=1')");
  f.nodes[f.root].data["#type"] = int32_t(118772);
  p = toggle_package(std::make_shared<const FunctionGraph>(f), Float4{0, 0, 0, 0});
  r = prep(p, p.graphs[0]);
  EXPECT_FALSE(r.kept);
  EXPECT_NE(r.reason.find("parameter 't' is float, the read is bool"), std::string::npos)
      << r.reason;
}

TEST(Prep, DropsUnconnectedOutputs) {
  Package p;
  Graph g;
  g.name = "g";
  g.nodes = {uniform("a", {1, 0, 0, 1}), output("o1", "normal", ""), output("o2", "height", "a")};
  p.graphs = {g};
  auto r = prep(p, p.graphs[0]);
  ASSERT_TRUE(r.kept) << r.reason;
  EXPECT_EQ(r.outputs, (std::vector<std::string>{"height"}));
  EXPECT_EQ(r.graph.find("o1"), nullptr);
  // With nothing connected there is no PBR output left.
  p.graphs[0].nodes = {output("o1", "normal", "")};
  EXPECT_EQ(prep(p, p.graphs[0]).category, "no PBR output");
}

TEST(Prep, RejectsNoPbrOutput) {
  Package p;
  Graph g;
  g.name = "g";
  g.nodes = {uniform("a", {1, 0, 0, 1}), output("o", "mask", "a")};
  p.graphs = {g};
  auto r = prep(p, p.graphs[0]);
  EXPECT_FALSE(r.kept);
  EXPECT_EQ(r.category, "no PBR output");
}

TEST(Prep, RejectsBitmap) {
  Package p;
  Graph g;
  g.name = "g";
  Node b;
  b.id = "bitmap_1";
  b.type = "bitmap";
  g.nodes = {b, output("o", "height", "bitmap_1")};
  p.graphs = {g};
  auto r = prep(p, p.graphs[0]);
  EXPECT_FALSE(r.kept);
  EXPECT_EQ(r.category, "bitmap or SVG node");
  EXPECT_NE(r.reason.find("bitmap_1"), std::string::npos);
}

TEST(Prep, RejectsTooManyNodes) {
  Package p;
  Graph g;
  g.name = "g";
  g.nodes.push_back(uniform("u", {1, 1, 1, 1}));
  std::string prev = "u";
  for (int i = 0; i < 128; ++i) {
    Node n;
    n.id = "lv" + std::to_string(i);
    n.type = "levels";
    n.inputs["input1"] = {prev, ""};
    g.nodes.push_back(n);
    prev = n.id;
  }
  g.nodes.push_back(output("o", "roughness", prev));
  p.graphs = {g};
  auto r = prep(p, p.graphs[0]);
  EXPECT_FALSE(r.kept);
  EXPECT_EQ(r.category, "too many nodes");
  EXPECT_NE(r.reason.find("130"), std::string::npos) << r.reason;
}

TEST(Prep, RejectsMissingDependency) {
  Param k;
  k.value = 0.5f;
  Package p = mix_package(k);
  auto d = std::make_shared<NodeDef>(*p.graphs[0].find("mix_1")->custom_def);
  d->sbs_package = "libs/missing.sbs";
  p.graphs[0].find("mix_1")->custom_def = d;
  PrepLoader loader = [](const PrepPackage&, const std::string& path,
                         std::string& err) -> const PrepPackage* {
    err = "dependency '" + path + "' cannot be found";
    return nullptr;
  };
  auto r = prep(p, p.graphs[0], loader);
  EXPECT_FALSE(r.kept);
  EXPECT_EQ(r.category, "dependency not found");
  EXPECT_NE(r.reason.find("libs/missing.sbs"), std::string::npos) << r.reason;
}

// Graph "main": a library instance of `package`/`graph` (not in the catalog) into baseColor.
Package library_reference_package(const std::string& package, const std::string& graph) {
  auto d = sub_graph_def(package, graph, {}, {"basecolor"});
  Node n;
  n.id = "ref_1";
  n.type = d->name;
  n.custom_def = d;
  Package p;
  p.identifier = "pkg";
  Graph m;
  m.name = "main";
  m.nodes = {n, output("basecolor", "baseColor", "ref_1")};
  p.graphs = {m};
  return p;
}

TEST(Prep, KeepsStandardLibraryReferenceAndDropsOtherPackages) {
  // A standard-library node stays a reference, even one the catalog lacks (a missing type).
  Package lib = library_reference_package("sbs://not_yet_in_catalog.sbs", "not_yet_in_catalog");
  auto kept = prep(lib, lib.graphs[0]);
  EXPECT_TRUE(kept.kept) << kept.reason;
  // Substance's bundled materials live outside the node library: nothing to inline.
  Package mat = library_reference_package("sbs://materials/pbr/concrete_044.sbs", "concrete_044");
  auto r = prep(mat, mat.graphs[0]);
  EXPECT_FALSE(r.kept);
  EXPECT_EQ(r.category, "dependency not inlinable");
  EXPECT_NE(r.reason.find("node ref_1"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("sbs://materials/pbr/concrete_044.sbs"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("bundled material"), std::string::npos) << r.reason;
  // Any other scheme is no standard-library package either.
  Package other = library_reference_package("https://example.com/x.sbs", "x");
  auto o = prep(other, other.graphs[0]);
  EXPECT_FALSE(o.kept);
  EXPECT_EQ(o.category, "dependency not inlinable");
  // Only what the PBR outputs reach counts: an unused bundled material does not drop the graph.
  mat.graphs[0].nodes.push_back(uniform("red", {1, 0, 0, 1}));
  mat.graphs[0].find("basecolor")->inputs["inputNodeOutput"] = {"red", ""};
  auto unused = prep(mat, mat.graphs[0]);
  EXPECT_TRUE(unused.kept) << unused.reason;
}

TEST(Prep, RejectsRecursiveSubgraph) {
  Param k;
  k.value = 0.5f;
  Package p = mix_package(k);
  // "mix" instances itself.
  Node self = mix_instance("self_1");
  self.inputs = {{"fg", {"input_color_1", ""}}, {"bg", {"input_color_2", ""}}};
  p.graphs[1].nodes.insert(p.graphs[1].nodes.begin() + 2, self);
  p.graphs[1].find("out")->inputs["inputNodeOutput"] = {"self_1", ""};
  auto r = prep(p, p.graphs[0]);
  EXPECT_FALSE(r.kept);
  EXPECT_EQ(r.category, "recursive sub-graph");
}

TEST(Prep, RejectsValidationErrorWithFirstError) {
  Package p;
  Graph g;
  g.name = "g";
  Node lv;
  lv.id = "lv";
  lv.type = "levels";
  lv.inputs["input1"] = {"u", ""};
  lv.params["no_such_param"].value = 1.f;
  g.nodes = {uniform("u", {1, 1, 1, 1}), lv, output("o", "height", "lv")};
  p.graphs = {g};
  auto r = prep(p, p.graphs[0]);
  EXPECT_FALSE(r.kept);
  EXPECT_EQ(r.category, "validation error");
  EXPECT_NE(r.reason.find("no_such_param"), std::string::npos) << r.reason;
}

TEST(Prep, SanitizesNames) {
  EXPECT_EQ(prep_sanitize("My Material (v2)"), "my_material_v2");
  EXPECT_EQ(prep_sanitize("folder/Graph-1"), "folder_graph_1");
  EXPECT_EQ(prep_sanitize("???"), "graph");
}

TEST(Prep, RunIsDeterministicWithUniqueNames) {
  test::TempDir dir("mm_prep");
  Package p;
  Graph g;
  g.name = "Mat";
  g.nodes = {uniform("a", {1, 0, 0, 1}), output("o", "diffuse", "a")};
  p.graphs = {g};
  std::string sbs = write_sbs(p);
  dir.write("in/My Mat.sbs", sbs);
  dir.write("in/sub/my_mat.sbs", sbs);  // same sanitized stem: needs a unique name
  Package none;
  Graph g2 = g;
  g2.nodes[1] = output("o", "mask", "a");
  none.graphs = {g2};
  dir.write("in/zz.sbs", write_sbs(none));
  for (const char* out : {"out1", "out2"}) {
    PrepOptions o;
    o.inputs = {dir / "in"};
    o.out_dir = dir / out;
    PrepReport r = run_prep(o);
    EXPECT_EQ(r.files, 3);
    ASSERT_EQ(r.entries.size(), 3u);
    EXPECT_EQ(r.kept(), 2);
    EXPECT_EQ(r.entries[0].output_file, "my_mat__mat.yaml");
    EXPECT_EQ(r.entries[1].output_file, "my_mat__mat_2.yaml");
    EXPECT_EQ(r.entries[2].category, "no PBR output");
    Graph back = read_compact_graph(read_file(dir / out / "my_mat__mat.yaml"));
    EXPECT_FALSE(has_errors(validate(back, Catalog::builtin())));
    EXPECT_EQ(std::get<std::string>(back.outputs()[0]->params.at("usage").value), "baseColor");
  }
  for (const char* f : {"my_mat__mat.yaml", "my_mat__mat_2.yaml", "report.md"})
    EXPECT_EQ(read_file(dir / "out1" / f), read_file(dir / "out2" / f)) << f;
}

}  // namespace
}  // namespace mm

namespace mm {
namespace {

TEST(PrepCli, WritesReportAndRejectsMissingOutput) {
  test::TempDir dir("mm_prep_cli");
  Package p;
  Graph g;
  g.name = "G";
  g.nodes = {uniform("a", {1, 0, 0, 1}), output("o", "roughness", "a")};
  p.graphs = {g};
  auto in = dir.write("in/x.sbs", write_sbs(p));
  auto run = test::run_multimat({"prep", in.string(), "-o", (dir / "out").string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "x__g.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report.json"));
  auto usage = test::run_multimat({"prep", in.string()});
  EXPECT_EQ(usage.exit_code, 2);
  EXPECT_NE(usage.err.find("-o DIR"), std::string::npos) << usage.err;
  auto missing = test::run_multimat({"prep", (dir / "nope").string(), "-o", (dir / "o2").string()});
  EXPECT_EQ(missing.exit_code, 1);
}

}  // namespace
}  // namespace mm
