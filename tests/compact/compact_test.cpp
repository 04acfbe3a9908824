// CompactSBS: exact text of the writer for hand-built graphs, and exact round trips.
#include "compact/compact.h"

#include <gtest/gtest.h>

#include "compact/compact_test_catalog.h"
#include "fn/fn_text.h"

namespace mm {
namespace {

const Catalog& cat() {
  return test::compact_test_catalog();
}

Param P(Value v) {
  return Param{std::move(v), nullptr, std::nullopt};
}

Node make(std::string id, std::string type) {
  Node n;
  n.id = std::move(id);
  n.type = std::move(type);
  return n;
}

// The round trip identities every test checks.
void expect_identity(const Graph& g) {
  std::string text = write_compact_graph(g, cat());
  Graph back = read_compact_graph(text, cat());
  EXPECT_EQ(back, g) << text;
  EXPECT_EQ(write_compact_graph(back, cat()), text);
  EXPECT_EQ(write_compact_graph(g, cat()), text) << "writer not deterministic";
}

Graph small_graph() {
  Graph g;
  g.name = "rusty";
  Node u = make("n1", "uniform");
  u.params["outputcolor"] = P(Float4{0.5f, 0.25f, 0.f, 1.f});
  Node b = make("n2", "blend");
  b.inputs["source"] = {"n1", ""};
  b.inputs["destination"] = {"n1", ""};
  b.params["blendingmode"] = P(int32_t{3});
  b.params["opacitymult"] = P(0.5f);
  Node o = make("out1", "output");
  o.inputs["inputNodeOutput"] = {"n2", ""};
  o.params["usage"] = P(std::string("baseColor"));
  o.params["identifier"] = P(std::string("basecolor"));
  g.nodes = {u, b, o};
  return g;
}

TEST(CompactWriter, ExactTextOfASmallGraph) {
  Graph g = small_graph();
  g.nodes[1].params["colorswitch"] = P(true);  // the default: elided
  EXPECT_EQ(write_compact_graph(g, cat()),
            "graph: rusty\n"
            "nodes:\n"
            "- {id: n1, type: uniform, params: {outputcolor: [0.5, 0.25, 0, 1]}}\n"
            "- {id: n2, type: blend, in: {source: n1, destination: n1}, params: {blendingmode: "
            "multiply, opacitymult: 0.5}}\n"
            "- {id: out1, type: output, usage: baseColor, identifier: basecolor, in: "
            "{inputNodeOutput: n2}}\n");
  // The explicit default is dropped: the graph reads back without it.
  Graph expected = g;
  expected.nodes[1].params.erase("colorswitch");
  Graph back = read_compact_graph(write_compact_graph(g, cat()), cat());
  EXPECT_EQ(back, expected);
  expect_identity(expected);
}

TEST(CompactWriter, GraphTextIsTheConcatenationOfNodeTexts) {
  Graph g = small_graph();
  std::string text = write_compact_graph(g, cat());
  std::string nodes;
  for (const auto& n : g.nodes) nodes += write_compact_node(n, cat());
  EXPECT_EQ(text, "graph: rusty\nnodes:\n" + nodes);
}

TEST(CompactWriter, HeaderExposedParamsAndBaseParams) {
  Graph g = small_graph();
  g.doc = "Rust: on metal";
  GraphParam a;
  a.id = "rust";
  a.type = ValueType::Float;
  a.default_value = 0.4f;
  a.min = 0;
  a.max = 1;
  a.step = 0.01;
  a.clamp = true;
  a.widget = "slider";
  a.label = "Rust amount";
  a.group = "Main";
  a.doc = "How much rust";
  GraphParam e;
  e.id = "style";
  e.type = ValueType::Int;
  e.default_value = int32_t{2};
  e.widget = "combobox";
  e.enum_items = {{0, "none"}, {2, "heavy rust"}};
  GraphParam z;
  z.id = "tint";
  z.type = ValueType::Float4;
  z.default_value = Float4{0, 0, 0, 0};
  g.params = {a, e, z};
  g.base_params["outputsize"] = Param{Int2{9, 9}, nullptr, Inherit::Absolute};
  g.base_params["format"] = P(int32_t{2});
  std::string text = write_compact_graph(g, cat());
  EXPECT_EQ(text.substr(0, text.find("nodes:")),
            "graph: rusty\n"
            "doc: \"Rust: on metal\"\n"
            "params:\n"
            "  rust: {type: float, default: 0.4, min: 0, max: 1, step: 0.01, clamp: true, "
            "widget: slider, label: \"Rust amount\", group: Main, doc: \"How much rust\"}\n"
            "  style: {type: int, default: 2, widget: combobox, items: [[0, none], [2, \"heavy "
            "rust\"]]}\n"
            "  tint: {type: float4}\n"
            "base_params: {outputsize: {absolute: [9, 9]}, format: float16}\n");
  Graph back = read_compact_graph(text, cat());
  EXPECT_EQ(back.params, g.params);
  EXPECT_EQ(back.base_params, g.base_params);
  EXPECT_EQ(back.doc, g.doc);
  expect_identity(g);
}

TEST(CompactWriter, OrdersTopologicallyAndStably) {
  Graph g = small_graph();
  // Output first, then the blend, then the uniform; plus an unrelated node in the middle.
  Node lone = make("lone", "uniform");
  g.nodes = {g.nodes[2], lone, g.nodes[1], g.nodes[0]};
  std::string text = write_compact_graph(g, cat());
  // lone has no inputs and came before n1: stable order keeps it first.
  auto pos = [&](const char* id) { return text.find(std::string("{id: ") + id + ","); };
  EXPECT_LT(pos("lone"), pos("n1"));
  EXPECT_LT(pos("n1"), pos("n2"));
  EXPECT_LT(pos("n2"), pos("out1"));
  Graph back = read_compact_graph(text, cat());
  std::vector<std::string> ids;
  for (const auto& n : back.nodes) ids.push_back(n.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"lone", "n1", "n2", "out1"}));
}

TEST(CompactWriter, CycleIsAClearError) {
  Graph g = small_graph();
  g.nodes[0] = make("n1", "blend");
  g.nodes[0].inputs["source"] = {"n2", ""};
  try {
    write_compact_graph(g, cat());
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
  }
}

TEST(CompactWriter, EveryValueKind) {
  Node n = make("e1", "every");
  n.params["b"] = P(true);
  n.params["i"] = P(int32_t{-7});
  n.params["i2"] = P(Int2{3, 4});
  n.params["i3"] = P(Int3{1, -2, 3});
  n.params["i4"] = P(Int4{1, 2, 3, 2147483647});
  n.params["f"] = P(0.1f);
  n.params["f2"] = P(Float2{1e-30f, -2.5f});
  n.params["f3"] = P(Float3{1.f / 3.f, 0.f, 100.f});
  n.params["f4"] = P(Float4{0.f, 0.f, 0.f, 0.f});
  n.params["s"] = P(std::string("say \"hi\"\n"));
  n.params["e"] = P(int32_t{9});
  EXPECT_EQ(write_compact_node(n, cat()),
            "- {id: e1, type: every, params: {b: true, i: -7, i2: [3, 4], i3: [1, -2, 3], i4: [1, "
            "2, 3, 2147483647], f: 0.1, f2: [1e-30, -2.5], f3: [0.33333334, 0, 100], f4: [0, 0, "
            "0, 0], s: \"say \\\"hi\\\"\\n\", e: high}}\n");
  EXPECT_EQ(read_compact_node(write_compact_node(n, cat()), cat()), n);
}

TEST(CompactWriter, GradientKeysElideTheCommonCase) {
  Node n = make("e1", "every");
  n.params["g"] = P(Gradient{{0.f, 0.f, {0.2f, 0.2f, 0.2f, 1.f}},
                             {0.5f, 0.25f, {1.f, 0.5f, 0.f, 1.f}},
                             {1.f, 0.f, {0.1f, 0.2f, 0.3f, 0.5f}}});
  EXPECT_EQ(write_compact_node(n, cat()),
            "- {id: e1, type: every, params: {g: [[0, 0.2], [0.5, [1, 0.5, 0], 0.25], [1, [0.1, "
            "0.2, 0.3, 0.5]]]}}\n");
  EXPECT_EQ(read_compact_node(write_compact_node(n, cat()), cat()), n);
}

TEST(CompactWriter, CurveKeysKeepEveryField) {
  Node n = make("e1", "every");
  CurveKey plain;
  plain.position = plain.left = plain.right = {0.25f, 0.75f};
  CurveKey handles;
  handles.position = {0.5f, 0.5f};
  handles.left = {0.4f, 0.3f};
  handles.right = {0.6f, 0.7f};
  handles.left_broken = true;
  handles.locked = false;
  CurveKey flags_only;
  flags_only.position = flags_only.left = flags_only.right = {1.f, 1.f};
  flags_only.right_broken = true;
  n.params["c"] = P(Curve{plain, handles, flags_only});
  EXPECT_EQ(write_compact_node(n, cat()),
            "- {id: e1, type: every, params: {c: [[0.25, 0.75], [0.5, 0.5, [0.4, 0.3], [0.6, "
            "0.7], lbroken, unlocked], [1, 1, rbroken]]}}\n");
  EXPECT_EQ(read_compact_node(write_compact_node(n, cat()), cat()), n);
}

TEST(CompactWriter, InheritanceModes) {
  Node n = make("n1", "uniform");
  n.params["outputsize"] = Param{Int2{9, 9}, nullptr, Inherit::Absolute};
  n.params["randomseed"] = Param{int32_t{4}, nullptr, Inherit::Absolute};
  n.params["tiling"] = Param{int32_t{0}, nullptr, std::nullopt};
  n.params["format"] = Param{int32_t{0}, nullptr, Inherit::Absolute};  // default value
  EXPECT_EQ(write_compact_node(n, cat()),
            "- {id: n1, type: uniform, params: {outputsize: {absolute: [9, 9]}, format: "
            "{absolute: uint8}, tiling: none, randomseed: {absolute: 4}}}\n");
  EXPECT_EQ(read_compact_node(write_compact_node(n, cat()), cat()), n);
  // The catalog's own mode is not written, and reads back as "unset".
  Node d = make("n1", "uniform");
  d.params["outputsize"] = Param{Int2{1, 1}, nullptr, Inherit::RelativeToInput};
  EXPECT_EQ(write_compact_node(d, cat()),
            "- {id: n1, type: uniform, params: {outputsize: [1, 1]}}\n");
  Node r = read_compact_node("{id: n1, type: uniform, params: {outputsize: [1, 1]}}", cat());
  EXPECT_FALSE(r.params.at("outputsize").inherit.has_value());
}

TEST(CompactWriter, OutputsOfMultiOutputNodes) {
  Graph g;
  g.name = "g";
  Node u = make("u", "uniform");
  Node s = make("s", "split");
  s.inputs["input"] = {"u", ""};
  Node b = make("b", "blend");
  b.inputs["source"] = {"s", "g"};
  b.inputs["destination"] = {"s", "r"};  // the first output, named: kept as written
  b.inputs["opacity"] = {"s", ""};
  g.nodes = {u, s, b};
  std::string text = write_compact_graph(g, cat());
  EXPECT_NE(text.find("in: {source: s.g, destination: s.r, opacity: s}"), std::string::npos)
      << text;
  expect_identity(g);
  // Naming the single output of a node reads as the IR's "" form.
  Graph r = read_compact_graph(
      "graph: g\nnodes:\n- {id: u, type: uniform}\n- {id: s, type: split, in: {input: "
      "u.output}}\n",
      cat());
  EXPECT_EQ(r.nodes[1].inputs.at("input"), (Connection{"u", ""}));
}

TEST(CompactWriter, LiteralStringsStartingWithEquals) {
  Node n = make("e1", "every");
  n.params["s"] = P(std::string("=not a function"));
  std::string text = write_compact_node(n, cat());
  EXPECT_EQ(text, "- {id: e1, type: every, params: {s: \"==not a function\"}}\n");
  EXPECT_EQ(read_compact_node(text, cat()), n);
  n.params["s"] = P(std::string("=="));
  EXPECT_EQ(read_compact_node(write_compact_node(n, cat()), cat()), n);
}

TEST(CompactWriter, CommentsAndQuotedIds) {
  Node n = make("node-1/a", "uniform");
  n.comment = "tweak me: later # maybe";
  EXPECT_EQ(write_compact_node(n, cat()),
            "- {id: node-1/a, type: uniform, comment: \"tweak me: later # maybe\"}\n");
  EXPECT_EQ(read_compact_node(write_compact_node(n, cat()), cat()), n);
  Node q = make("true", "uniform");  // would read as a bool unquoted
  EXPECT_EQ(write_compact_node(q, cat()), "- {id: \"true\", type: uniform}\n");
  EXPECT_EQ(read_compact_node(write_compact_node(q, cat()), cat()), q);
}

std::shared_ptr<const NodeDef> custom_def() {
  NodeDef d;
  d.name = "tile_generator";
  d.kind = NodeKind::Library;
  d.sbs_package = "sbs://pattern_tile_generator.sbs";
  d.sbs_graph = "tile_generator";
  d.inputs = {{"Pattern_Input", PortType::Gray, false, false, false, ""},
              {"Background", PortType::Variant, false, false, false, ""}};
  d.outputs = {{"Output", PortType::Gray, false, false, false, ""},
               {"Mask", PortType::Gray, false, false, false, ""}};
  ParamDef x;
  x.name = "X_Amount";
  x.type = ValueType::Int;
  x.default_value = int32_t{10};
  ParamDef s;
  s.name = "Scale";
  s.type = ValueType::Float2;
  s.default_value = Float2{0, 0};
  ParamDef m;
  m.name = "Pattern";
  m.type = ValueType::Int;
  m.default_value = int32_t{0};
  m.enum_labels = {"square", "disc"};
  d.params = {x, s, m};
  // As the .sbs reader builds it: the catalog's common parameters follow the type's own.
  for (const auto& c : cat().common_params()) d.params.push_back(c);
  return std::make_shared<const NodeDef>(d);
}

TEST(CompactWriter, CustomNodesCarryTheirInterfaceOnce) {
  Graph g;
  g.name = "g";
  Node a = make("t1", "tile_generator");
  a.custom_def = custom_def();
  a.params["X_Amount"] = P(int32_t{4});
  a.params["Pattern"] = P(int32_t{1});
  Node b = make("t2", "tile_generator");
  b.custom_def = custom_def();
  b.inputs["Pattern_Input"] = {"t1", "Mask"};
  b.params["Scale"] = P(Float2{2, 2});
  // Equal to the interface's default, but a custom interface's defaults are placeholders (the
  // library graph's own are unknown): an explicit value is kept.
  b.params["X_Amount"] = P(int32_t{10});
  // A common parameter equal to the catalog's default (default inheritance) is elided.
  b.params["randomseed"] = P(int32_t{0});
  g.nodes = {a, b};
  std::string text = write_compact_graph(g, cat());
  EXPECT_EQ(text,
            "graph: g\nnodes:\n"
            "- {id: t1, type: tile_generator, interface: {package: "
            "\"sbs://pattern_tile_generator.sbs\", graph: tile_generator, inputs: {Pattern_Input: "
            "gray, Background: variant}, outputs: {Output: gray, Mask: gray}, params: {X_Amount: "
            "{type: int, default: 10}, Scale: float2, Pattern: {type: int, enum: [square, "
            "disc]}}}, params: {X_Amount: 4, Pattern: disc}}\n"
            "- {id: t2, type: tile_generator, in: {Pattern_Input: t1.Mask}, params: {X_Amount: "
            "10, Scale: [2, 2]}}\n");
  Graph expected = g;
  expected.nodes[1].params.erase("randomseed");
  Graph back = read_compact_graph(text, cat());
  EXPECT_EQ(back, expected);
  EXPECT_EQ(back.nodes[1].custom_def->params[0].default_value, Value(int32_t{10}));
  expect_identity(expected);
  // Common parameters of custom nodes are elided against the catalog's defaults.
  Node c = expected.nodes[1];
  c.params["outputsize"] = Param{Int2{1, 1}, nullptr, std::nullopt};
  EXPECT_NE(write_compact_node(c, cat()).find("outputsize: [1, 1]"), std::string::npos);
  EXPECT_EQ(read_compact_node(write_compact_node(c, cat()), cat()), c);
  // A custom type without the common parameters says so.
  NodeDef bare = *custom_def();
  bare.params.resize(3);
  c.custom_def = std::make_shared<const NodeDef>(bare);
  c.params.erase("outputsize");
  EXPECT_NE(write_compact_node(c, cat()).find(", common: false}"), std::string::npos)
      << write_compact_node(c, cat());
  EXPECT_EQ(read_compact_node(write_compact_node(c, cat()), cat()), c);
  // On its own a custom node always carries its interface.
  EXPECT_EQ(read_compact_node(write_compact_node(expected.nodes[1], cat()), cat()),
            expected.nodes[1]);
}

// A catalog node after a custom interface of the same type name (a file's node with parameters
// the catalog lacks) says `interface: catalog`, or it would read back with the custom interface.
TEST(CompactWriter, CatalogNodeAfterCustomInterfaceOfItsName) {
  Graph g;
  g.name = "g";
  Node a = make("b1", "blend");
  NodeDef d = *cat().find("blend");
  ParamDef extra;
  extra.name = "extra";
  extra.type = ValueType::Float;
  extra.default_value = 0.f;
  extra.doc = "As found in the file";
  d.params.insert(d.params.begin(), extra);
  a.custom_def = std::make_shared<const NodeDef>(d);
  a.params["extra"] = P(0.5f);
  Node b = make("b2", "blend");
  b.inputs["source"] = {"b1", ""};
  b.params["opacitymult"] = P(0.25f);
  Node c = make("b3", "blend");
  c.custom_def = a.custom_def;
  c.inputs["source"] = {"b2", ""};
  g.nodes = {a, b, c};
  std::string text = write_compact_graph(g, cat());
  EXPECT_NE(text.find("- {id: b2, type: blend, interface: catalog, in: {source: b1}"),
            std::string::npos)
      << text;
  // The custom interface is declared again for the later custom node.
  EXPECT_NE(text.find("- {id: b3, type: blend, interface: {"), std::string::npos) << text;
  Graph back = read_compact_graph(text, cat());
  EXPECT_EQ(back, g);
  EXPECT_EQ(back.nodes[1].custom_def, nullptr);
  // `interface: catalog` needs a catalog type.
  EXPECT_THROW(
      read_compact_graph("graph: g\nnodes:\n- {id: x1, type: nosuch, interface: catalog}\n", cat()),
      UserError);
}

FunctionGraph fn(const char* text) {
  return parse_function(text);
}

TEST(CompactWriter, DynamicValues) {
  Graph g = small_graph();
  g.params.push_back(GraphParam{"rust", ValueType::Float, 0.4f});
  auto f = std::make_shared<const FunctionGraph>(fn("mul(get_float1('rust'), 0.5)"));
  g.nodes[1].params["opacitymult"] = Param{1.f, f, std::nullopt};
  g.nodes[0].params["outputsize"] =
      Param{Int2{0, 0}, std::make_shared<const FunctionGraph>(fn("[9, 9]")), Inherit::Absolute};
  std::string text = write_compact_graph(g, cat());
  EXPECT_NE(text.find("opacitymult: \"=" + format_function(*f) + "\""), std::string::npos) << text;
  EXPECT_NE(text.find("outputsize: {absolute: \"="), std::string::npos) << text;
  expect_identity(g);
}

TEST(CompactWriter, FxMapTreesWithSharingAndAnyNumbering) {
  auto m = std::make_shared<FxMap>();
  // Index order is not the pre-order (root last), child 0 is shared by all four outputs of
  // the root, and one node is not reachable.
  FxNode leaf;
  leaf.kind = FxNodeKind::Quadrant;
  leaf.params["patterntype"] = int32_t{3};
  leaf.params["patternsize"] = Float2{0.5f, 0.5f};
  leaf.params["opacity"] = 0.75f;  // a float where float4 is known: tagged
  leaf.dynamic["patternrotation"] =
      std::make_shared<const FunctionGraph>(fn("mul(get_float1('$number'), 0.1)"));
  FxNode it;
  it.kind = FxNodeKind::Iterate;
  it.params["numberadded"] = int32_t{8};
  it.children = {0, -1};
  FxNode sw;
  sw.kind = FxNodeKind::Switch;
  sw.params["switch"] = true;
  sw.params["custom"] = std::string("x");
  FxNode root;
  root.kind = FxNodeKind::Quadrant;
  root.children = {1, 1, 0, -1};
  m->nodes = {leaf, it, sw, root};
  m->root = 3;
  Node n = make("fx", "fxmaps");
  n.fxmap = m;
  std::string text = write_compact_node(n, cat());
  EXPECT_EQ(text,
            "- {id: fx, type: fxmaps, fxmap: {n: 3, quadrant: {}, out: [{iterate: "
            "{numberadded: 8}, out: [{n: 0, quadrant: {opacity: {float: 0.75}, patternrotation: "
            "\"=" +
                format_function(*leaf.dynamic["patternrotation"]) +
                "\", patternsize: [0.5, 0.5], patterntype: disc}}, ~]}, \"@1\", \"@0\", ~]}, "
                "fxmap_detached: [{n: 2, switch: {custom: {string: x}, switch: true}}]}\n");
  EXPECT_EQ(read_compact_node(text, cat()), n);
  // Pre-order numbering needs no n: keys.
  auto p = std::make_shared<FxMap>();
  FxNode q0;
  q0.children = {1, 1, 1, 1};
  FxNode q1;
  q1.params["patterntype"] = int32_t{5};
  p->nodes = {q0, q1};
  p->root = 0;
  n.fxmap = p;
  text = write_compact_node(n, cat());
  EXPECT_EQ(text,
            "- {id: fx, type: fxmaps, fxmap: {quadrant: {}, out: [{quadrant: {patterntype: bell}}, "
            "\"@1\", \"@1\", \"@1\"]}}\n");
  EXPECT_EQ(read_compact_node(text, cat()), n);
  // An empty FX-map is not the same as none.
  n.fxmap = std::make_shared<FxMap>();
  EXPECT_EQ(write_compact_node(n, cat()), "- {id: fx, type: fxmaps, fxmap: ~}\n");
  EXPECT_EQ(read_compact_node(write_compact_node(n, cat()), cat()), n);
}

TEST(CompactWriter, PackagesWithSeveralGraphs) {
  Package p;
  p.identifier = "metals";
  p.format_version = "1.1.0.202201";
  p.dependencies = {{"sbs://pattern_tile_generator.sbs", "1290776979"}, {"?himself", ""}};
  p.resources = {{"scratch", "bitmap", "textures/scratch.png", false}, {"logo", "svg", "", true}};
  FunctionDef f;
  f.identifier = "half";
  f.type = ValueType::Float;
  f.inputs = {GraphParam{"x", ValueType::Float, 1.f}};
  f.body = fn("mul(get_float1('x'), 0.5)");
  p.functions = {f};
  p.graphs = {small_graph(), small_graph()};
  p.graphs[1].name = "second";
  std::string text = write_compact_package(p, cat());
  EXPECT_EQ(text.substr(0, text.find("---")),
            "package: metals\nformat_version: \"1.1.0.202201\"\ndependencies:\n- {path: "
            "\"sbs://pattern_tile_generator.sbs\", uid: \"1290776979\"}\n- {path: \"?himself\"}\n"
            "resources:\n- {identifier: scratch, kind: bitmap, path: textures/scratch.png}\n"
            "- {identifier: logo, kind: svg, embedded: true}\nfunctions:\n- {identifier: half, "
            "type: float, inputs: {x: {type: float, default: 1}}, body: \"=" +
                format_function(f.body) + "\"}\n");
  EXPECT_EQ(read_compact_package(text, cat()), p);
  EXPECT_EQ(write_compact_package(read_compact_package(text, cat()), cat()), text);
  // One graph and no header: the package is written as a plain graph file.
  Package one;
  one.graphs = {p.graphs[0]};
  EXPECT_EQ(write_compact_package(one, cat()), write_compact_graph(p.graphs[0], cat()));
  EXPECT_EQ(read_compact_package(write_compact_package(one, cat()), cat()), one);
  // An empty package still has a header.
  Package empty;
  EXPECT_EQ(write_compact_package(empty, cat()), "package: \"\"\n");
  EXPECT_EQ(read_compact_package("package: \"\"\n", cat()), empty);
}

TEST(CompactReader, AcceptsHandWrittenVariants) {
  // Block style instead of flow, ints for floats, a node without "- ", comments.
  Node n = read_compact_node(
      "id: n2   # the blend\n"
      "type: blend\n"
      "in:\n  source: n1\n"
      "params:\n  opacitymult: 1e-1\n  blendingmode: 2\n",
      cat());
  EXPECT_EQ(n.inputs.at("source"), (Connection{"n1", ""}));
  EXPECT_EQ(n.params.at("opacitymult").value, Value(0.1f));
  EXPECT_EQ(n.params.at("blendingmode").value, Value(int32_t{2}));
  Node u =
      read_compact_node("- {id: u, type: uniform, params: {outputcolor: [1, 0, 0, 1]}}", cat());
  EXPECT_EQ(u.params.at("outputcolor").value, Value(Float4{1, 0, 0, 1}));
}

TEST(CompactReader, TheBuiltinCatalogReadsOutputAndInputNodes) {
  std::string text =
      "graph: g\nnodes:\n"
      "- {id: in1, type: input_color, params: {identifier: albedo, default: [1, 0, 0, 1]}}\n"
      "- {id: o, type: output, usage: baseColor, in: {inputNodeOutput: in1}}\n";
  Graph g = read_compact_graph(text);
  ASSERT_EQ(g.nodes.size(), 2u);
  EXPECT_EQ(output_file_stem(g.nodes[1]), "basecolor");
  EXPECT_EQ(write_compact_graph(g), text);
}

}  // namespace
}  // namespace mm
