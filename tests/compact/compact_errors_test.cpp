// CompactSBS reader errors: every bad input is a UserError naming where it is (file and line,
// graph, node, field) and what is wrong; limits stop huge or deeply nested input early.
#include <gtest/gtest.h>

#include <chrono>

#include "compact/compact.h"
#include "compact/compact_test_catalog.h"

namespace mm {
namespace {

const Catalog& cat() {
  return test::compact_test_catalog();
}

struct Expect {
  std::string file;     // "" or e.g. "g.yaml:3"
  std::string node;     // "" if not checked
  std::string field;    // "" if not checked
  std::string message;  // substring
};

void expect_error(const std::string& text, const Expect& e) {
  try {
    read_compact_package(text, cat(), "g.yaml");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const UserError& err) {
    const Diagnostic& d = err.diagnostic();
    if (!e.file.empty()) {
      EXPECT_EQ(d.file, e.file) << err.what();
    }
    if (!e.node.empty()) {
      EXPECT_EQ(d.node, e.node) << err.what();
    }
    if (!e.field.empty()) {
      EXPECT_EQ(d.field, e.field) << err.what();
    }
    EXPECT_NE(d.message.find(e.message), std::string::npos) << err.what();
  }
}

const std::string kHead = "graph: g\nnodes:\n- {id: n1, type: uniform}\n";

TEST(CompactErrors, MalformedYaml) {
  expect_error("graph: g\nnodes:\n- {id: n1, type: uniform\n", {"", "", "", "malformed YAML"});
  expect_error("graph: g\n  nodes: [\n", {"", "", "", "malformed YAML"});
  expect_error("", {"", "", "", "empty"});
  expect_error("- 1\n- 2\n", {"g.yaml:1", "", "", "expected a map"});
}

TEST(CompactErrors, UnknownTypeParamAndKey) {
  expect_error(kHead + "- {id: n2, type: blendd}\n",
               {"g.yaml:4", "n2", "type", "unknown node type 'blendd'"});
  expect_error(kHead + "- {id: n2, type: blend, params: {opacity: 1}}\n",
               {"g.yaml:4", "n2", "params.opacity", "has no parameter 'opacity'"});
  expect_error(kHead + "- {id: n2, type: blend, parms: {}}\n",
               {"g.yaml:4", "n2", "parms", "unknown key 'parms'"});
  expect_error(kHead + "- {id: n2, type: blend, in: {src: n1}}\n",
               {"g.yaml:4", "n2", "in.src", "has no input 'src'"});
  expect_error("graph: g\nnodez: []\n", {"g.yaml:2", "", "nodez", "unknown key"});
  expect_error("nodes: []\n", {"", "", "graph", "graph: <name>"});
}

TEST(CompactErrors, WrongValueShapes) {
  expect_error(kHead + "- {id: n2, type: blend, params: {opacitymult: high}}\n",
               {"g.yaml:4", "n2", "params.opacitymult", "expected a number, got 'high'"});
  expect_error(kHead + "- {id: n2, type: blend, params: {opacitymult: \"0.5\"}}\n",
               {"g.yaml:4", "n2", "params.opacitymult", "expected a number"});
  expect_error(kHead + "- {id: n2, type: every, params: {i: 1.5}}\n",
               {"g.yaml:4", "n2", "params.i", "expected an integer"});
  expect_error(kHead + "- {id: n2, type: every, params: {i: 99999999999}}\n",
               {"g.yaml:4", "n2", "params.i", "expected an integer"});
  expect_error(kHead + "- {id: n2, type: every, params: {f2: [1, 2, 3]}}\n",
               {"g.yaml:4", "n2", "params.f2", "list of 2 numbers"});
  expect_error(kHead + "- {id: n2, type: every, params: {f4: 1}}\n",
               {"g.yaml:4", "n2", "params.f4", "list of 4 numbers"});
  expect_error(kHead + "- {id: n2, type: every, params: {b: 1}}\n",
               {"g.yaml:4", "n2", "params.b", "true or false"});
  expect_error(kHead + "- {id: n2, type: every, params: {s: [a]}}\n",
               {"g.yaml:4", "n2", "params.s", "expected a string"});
  expect_error(kHead + "- {id: n2, type: every, params: {g: [[0, [1, 1]]]}}\n",
               {"g.yaml:4", "n2", "params.g", "gradient color"});
  expect_error(kHead + "- {id: n2, type: every, params: {c: [[0, 0, [1, 1]]]}}\n",
               {"g.yaml:4", "n2", "params.c", "both handles or none"});
  expect_error(kHead + "- {id: n2, type: every, params: {c: [[0, 0, bent]]}}\n",
               {"g.yaml:4", "n2", "params.c", "unknown curve key flag 'bent'"});
  expect_error(kHead + "- {id: n2, type: every, params: {f: {absolutely: 1}}}\n",
               {"g.yaml:4", "n2", "params.f", "only sets the inheritance"});
  expect_error(kHead + "- {id: n2, type: every, params: {f: .inf1}}\n",
               {"g.yaml:4", "n2", "params.f", "expected a number"});
  expect_error(kHead + "- {id: n2, type: every, params: {f: inf}}\n",
               {"g.yaml:4", "n2", "params.f", "expected a number"});
  expect_error(kHead + "- {id: n2, type: every, params: {f: 1e99}}\n",
               {"g.yaml:4", "n2", "params.f", "expected a number"});
  // Line numbers follow block-style input too.
  expect_error(kHead + "- id: n2\n  type: every\n  params:\n    f2: [1]\n",
               {"g.yaml:7", "n2", "params.f2", "list of 2 numbers"});
}

TEST(CompactErrors, BadEnumLabel) {
  expect_error(kHead + "- {id: n2, type: blend, params: {blendingmode: multiplyy}}\n",
               {"g.yaml:4", "n2", "params.blendingmode",
                "unknown value 'multiplyy'; expected one of: copy, add, subtract, multiply"});
}

TEST(CompactErrors, References) {
  expect_error(kHead + "- {id: n2, type: blend, in: {source: n9}}\n",
               {"g.yaml:4", "n2", "in.source", "'n9', which is not defined"});
  expect_error(kHead + "- {id: n2, type: blend, in: {source: n3}}\n- {id: n3, type: uniform}\n",
               {"g.yaml:4", "n2", "in.source", "'n3', which is defined later"});
  expect_error(kHead + "- {id: n2, type: blend, in: {source: n2}}\n",
               {"g.yaml:4", "n2", "in.source", "its own output"});
  expect_error(kHead + "- {id: n2, type: blend, in: {source: n1.alpha}}\n",
               {"g.yaml:4", "n2", "in.source", "has no output 'alpha'"});
  expect_error(kHead + "- {id: n2, type: blend, in: {source: \"n1.\"}}\n",
               {"g.yaml:4", "n2", "in.source", "missing output name"});
  expect_error(kHead + "- {id: n1, type: uniform}\n",
               {"g.yaml:4", "n1", "id", "duplicate node id 'n1'"});
  expect_error(kHead + "- {id: \"a b\", type: uniform}\n",
               {"g.yaml:4", "", "id", "invalid node id"});
  expect_error(kHead + "- {type: uniform}\n", {"g.yaml:4", "", "id", "without an id"});
  expect_error(kHead + "- {id: n2, id: n3, type: uniform}\n", {"", "", "", "duplicate key 'id'"});
}

TEST(CompactErrors, StringsAndDynamicValues) {
  expect_error(kHead + "- {id: n2, type: every, params: {f: \"=mul(\"}}\n",
               {"g.yaml:4", "n2", "params.f", "bad function expression"});
  expect_error("graph: g\nparams:\n  x: {type: string, default: \"=a\"}\n",
               {"g.yaml:3", "", "params.x.default", "not allowed here"});
}

TEST(CompactErrors, OutputKeysAndInterfaces) {
  expect_error(kHead + "- {id: n2, type: uniform, usage: baseColor}\n",
               {"g.yaml:4", "n2", "usage", "output nodes only"});
  expect_error(kHead + "- {id: o, type: output, usage: a, params: {usage: b}}\n",
               {"g.yaml:4", "o", "params.usage", "given twice"});
  expect_error(kHead + "- {id: t, type: tile, interface: {inputs: {a: grey}}}\n",
               {"g.yaml:4", "t", "interface.inputs.a", "unknown port type 'grey'"});
  expect_error(kHead + "- {id: t, type: tile, interface: {params: {a: vec9}}}\n",
               {"g.yaml:4", "t", "interface.params.a", "unknown type 'vec9'"});
}

TEST(CompactErrors, FxMaps) {
  expect_error(kHead + "- {id: f, type: fxmaps, fxmap: {quadrant: {}, out: [\"@5\"]}}\n",
               {"g.yaml:4", "f", "fxmap.out", "'@5' is not a reference"});
  expect_error(kHead + "- {id: f, type: fxmaps, fxmap: {quadrant: {size: 1}}}\n",
               {"g.yaml:4", "f", "fxmap.size", "give its type"});
  expect_error(kHead + "- {id: f, type: fxmaps, fxmap: {quadrant: {patterntype: blob}}}\n",
               {"g.yaml:4", "f", "fxmap.patterntype", "unknown value 'blob'"});
  expect_error(kHead + "- {id: f, type: fxmaps, fxmap: {n: 7, quadrant: {}}}\n",
               {"g.yaml:4", "f", "fxmap", "out of range"});
  expect_error(kHead + "- {id: f, type: fxmaps, fxmap: {quadrant: {}, switch: {}}}\n",
               {"g.yaml:4", "f", "fxmap", "one kind"});
  expect_error(kHead + "- {id: f, type: fxmaps, fxmap: {out: []}}\n",
               {"g.yaml:4", "f", "fxmap", "without a kind"});
  std::string deep = "{quadrant: {}}";
  for (int i = 0; i < 60; ++i) deep = "{quadrant: {}, out: [" + deep + "]}";
  expect_error(kHead + "- {id: f, type: fxmaps, fxmap: " + deep + "}\n",
               {"g.yaml:4", "f", "fxmap", "FX-map tree deeper than 48 levels"});
}

TEST(CompactErrors, LimitsOnSizeAndNesting) {
  std::string deep(100000, '[');
  expect_error("graph: " + deep, {"g.yaml:1", "", "", "nesting deeper than"});
  std::string indented = "graph: g\ndoc:\n" + std::string(1000, ' ') + "x\n";
  expect_error(indented, {"g.yaml:3", "", "", "indentation deeper"});
  std::string dashes = "graph: g\nnodes:\n";
  for (int i = 0; i < 5000; ++i) dashes += "- ";
  dashes += "x\n";
  auto t0 = std::chrono::steady_clock::now();
  expect_error(dashes, {"", "", "", ""});
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  std::string huge(65u << 20, ' ');
  expect_error(huge, {"g.yaml:1", "", "", "too large"});
}

TEST(CompactErrors, AliasBombsStayCheap) {
  // An FX-map tree whose first child defines an anchor its three siblings repeat: 4^16 nodes
  // if expanded, from a few hundred bytes of text.
  std::string t = "&t0 {quadrant: {}}";
  for (int k = 1; k <= 16; ++k) {
    std::string prev = "*t" + std::to_string(k - 1);
    t = "&t" + std::to_string(k) + " {quadrant: {}, out: [" + t + ", " + prev + ", " + prev + ", " +
        prev + "]}";
  }
  auto t0 = std::chrono::steady_clock::now();
  expect_error(kHead + "- {id: f, type: fxmaps, fxmap: " + t + "}\n", {"", "f", "", "too complex"});
  // Aliases where the schema wants a small fixed shape fail on the shape at once.
  std::string chain =
      "graph: g\nnodes:\n- {id: n1, type: every, params: {g: &g0 [[0, 0], [1, 1]]}}\n";
  chain += "- {id: n2, type: every, params: {g: [*g0, *g0, *g0]}}\n";
  expect_error(chain, {"g.yaml:3", "n2", "params.g", "expected a number"});
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

TEST(CompactErrors, ReadCompactGraphWantsOneGraph) {
  std::string two = "package: p\n---\n" + kHead + "---\ngraph: h\n";
  EXPECT_EQ(read_compact_package(two, cat()).graphs.size(), 2u);
  expect_error("graph: h\n---\npackage: p\n", {"", "", "package", "must come first"});
  try {
    read_compact_graph(two, cat(), "g.yaml");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("holds 2"), std::string::npos);
  }
}

TEST(CompactErrors, SingleNodes) {
  EXPECT_THROW(read_compact_node("- {id: a, type: uniform}\n- {id: b, type: uniform}\n", cat()),
               UserError);
  EXPECT_THROW(read_compact_node("{id: a, type: nope}", cat()), UserError);
  EXPECT_THROW(read_compact_node("", cat()), UserError);
  EXPECT_THROW(read_compact_node("[", cat()), UserError);
}

TEST(CompactErrors, WriterRefusesWhatCannotBeRead) {
  Node n;
  n.id = "a.b";
  n.type = "uniform";
  EXPECT_THROW(write_compact_node(n, cat()), UserError);
  n.id = "a";
  n.params["nope"] = Param{1.f, nullptr, std::nullopt};
  EXPECT_THROW(write_compact_node(n, cat()), UserError);
  n.params.clear();
  n.params["outputcolor"] = Param{std::string("red"), nullptr, std::nullopt};
  EXPECT_THROW(write_compact_node(n, cat()), UserError);
  n.params.clear();
  n.type = "unknown_type";
  EXPECT_THROW(write_compact_node(n, cat()), UserError);
  Graph g;
  g.name = "g";
  Node b;
  b.id = "b";
  b.type = "blend";
  b.inputs["source"] = {"missing", ""};
  g.nodes = {b};
  EXPECT_THROW(write_compact_graph(g, cat()), UserError);
}

}  // namespace
}  // namespace mm
