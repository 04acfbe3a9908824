// Bad and hostile .sbs input: every case gives a precise UserError (file, graph, node, field),
// never a crash; and small hand-written packages read to exactly the expected IR.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sbs/sbs_reader.h"
#include "sbs/sbs_writer.h"

using namespace mm;
namespace fs = std::filesystem;

namespace {

// A minimal package around the given graph body (inside <graph>) and dependencies.
std::string package(const std::string& graph_body, const std::string& deps = "",
                    const std::string& extra_content = "") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?><package><identifier v=\"t\"/>"
         "<formatVersion v=\"1.1.0.202401\"/><dependencies>" +
         deps + "</dependencies><content><graph><identifier v=\"g\"/><uid v=\"1\"/>" + graph_body +
         "</graph>" + extra_content + "</content></package>";
}

const char* kUniform =
    "<compNode><uid v=\"100\"/><GUILayout><gpos v=\"10 20 0\"/></GUILayout>"
    "<compOutputs><compOutput><uid v=\"101\"/><comptype v=\"2\"/></compOutput></compOutputs>"
    "<compImplementation><compFilter><filter v=\"uniform\"/><parameters>"
    "<parameter><name v=\"outputsize\"/><relativeTo v=\"0\"/><paramValue><constantValueInt2 v=\"1 "
    "1\"/></paramValue></parameter>"
    "</parameters></compFilter></compImplementation></compNode>";

const char* kOutputs =
    "<graphOutputs><graphoutput><identifier v=\"rough\"/><uid v=\"20\"/><usages><usage>"
    "<components v=\"RGBA\"/><name v=\"roughness\"/></usage></usages><group v=\"Material\"/>"
    "</graphoutput></graphOutputs>";

std::string output_bridge(const std::string& src_node, const std::string& src_out,
                          const std::string& output_uid = "20") {
  return "<compNode><uid v=\"300\"/><connections><connection><identifier v=\"inputNodeOutput\"/>"
         "<connRef v=\"" +
         src_node + "\"/><connRefOutput v=\"" + src_out +
         "\"/></connection></connections><compImplementation><compOutputBridge><output v=\"" +
         output_uid + "\"/></compOutputBridge></compImplementation></compNode>";
}

// Runs the reader and returns the error (fails the test if none).
Diagnostic read_error(const std::string& xml, const SbsReadOptions& o = {}) {
  try {
    read_sbs(xml, "bad.sbs", o);
  } catch (const UserError& e) {
    EXPECT_EQ(e.diagnostic().file, "bad.sbs");
    return e.diagnostic();
  }
  ADD_FAILURE() << "no error";
  return {};
}

}  // namespace

TEST(SbsRead, SmallGraphReadsExactly) {
  std::string xml = package(std::string(kOutputs) + "<compNodes>" + kUniform +
                            output_bridge("100", "101") + "</compNodes>");
  Diagnostics notes;
  SbsReadOptions o;
  o.notes = &notes;
  Package p = read_sbs(xml, "ok.sbs", o);
  ASSERT_EQ(p.graphs.size(), 1u);
  const Graph& g = p.graphs[0];
  ASSERT_EQ(g.nodes.size(), 2u);
  const Node& u = g.nodes[0];
  EXPECT_EQ(u.id, u.type + "_1");
  ASSERT_TRUE(u.gui_pos);
  EXPECT_EQ(*u.gui_pos, (Float2{10, 20}));
  ASSERT_TRUE(u.params.count("outputsize"));
  EXPECT_EQ(u.params.at("outputsize").value, Value(Int2{1, 1}));
  // relativeTo 0 (absolute) differs from outputsize's default (relative to input): kept.
  ASSERT_TRUE(u.params.at("outputsize").inherit);
  EXPECT_EQ(*u.params.at("outputsize").inherit, Inherit::Absolute);
  const Node& out = g.nodes[1];
  EXPECT_EQ(out.type, "output");
  EXPECT_EQ(out.id, "output_1");
  EXPECT_EQ(out.inputs.at("inputNodeOutput"), (Connection{u.id, ""}));
  EXPECT_EQ(out.params.at("identifier").value, Value(std::string("rough")));
  EXPECT_EQ(out.params.at("usage").value, Value(std::string("roughness")));
  EXPECT_EQ(out.params.at("group").value, Value(std::string("Material")));
  // Writing and reading back gives the same graph.
  Package back = read_sbs(write_sbs(p), "back.sbs");
  EXPECT_EQ(back.graphs[0], g);
}

TEST(SbsRead, OldNestedValueSyntaxAndConnexions) {
  std::string body =
      std::string(kOutputs) +
      "<compNodes><compNode><uid v=\"100\"/><compOutputs><compOutput><uid v=\"101\"/>"
      "<comptype><value v=\"2\"/></comptype></compOutput></compOutputs><compImplementation>"
      "<compFilter><filter v=\"uniform\"/><parameters><parameter><name v=\"randomseed\"/>"
      "<relativeTo v=\"1\"/><paramValue><constantValueInt32><value v=\"3000000000\"/>"
      "</constantValueInt32></paramValue></parameter></parameters></compFilter>"
      "</compImplementation></compNode>"
      "<compNode><uid v=\"300\"/><connexions><connexion><identifier v=\"inputNodeOutput\"/>"
      "<connRef><value v=\"100\"/></connRef><connRefOutput><value v=\"101\"/></connRefOutput>"
      "</connexion></connexions><compImplementation><compOutputBridge><output v=\"20\"/>"
      "</compOutputBridge></compImplementation></compNode></compNodes>";
  Package p = read_sbs(package(body), "old.sbs");
  const Graph& g = p.graphs[0];
  ASSERT_EQ(g.nodes.size(), 2u);
  // Unsigned values >= 2^31 wrap to int32 like Substance reads them: 3000000000 - 2^32.
  EXPECT_EQ(g.nodes[0].params.at("randomseed").value, Value(int32_t(-1294967296)));
  // relativeTo 1 (relative to parent) is randomseed's default inheritance: left unset.
  EXPECT_FALSE(g.nodes[0].params.at("randomseed").inherit);
  EXPECT_EQ(g.nodes[1].inputs.at("inputNodeOutput").node, g.nodes[0].id);
}

TEST(SbsRead, UnknownLibraryNodeKeepsItsInterface) {
  std::string deps =
      "<dependency><filename v=\"sbs://made_up_lib.sbs\"/><uid v=\"700\"/><type "
      "v=\"package\"/></dependency>";
  std::string body =
      std::string(kOutputs) + "<compNodes>" + kUniform +
      "<compNode><uid v=\"200\"/><compOutputs><compOutput><uid v=\"201\"/><comptype "
      "v=\"1\"/></compOutput>"
      "<compOutput><uid v=\"202\"/><comptype v=\"2\"/></compOutput></compOutputs>"
      "<connections><connection><identifier v=\"Zin\"/><connRef v=\"100\"/><connRefOutput "
      "v=\"101\"/></connection>"
      "<connection><identifier v=\"Ain\"/><connRef v=\"100\"/></connection></connections>"
      "<compImplementation><compInstance><path "
      "v=\"pkg://made_up_graph?dependency=700\"/><parameters>"
      "<parameter><name v=\"amount\"/><paramValue><constantValueFloat1 "
      "v=\"0.25\"/></paramValue></parameter>"
      "</parameters><outputBridgings><outputBridging><uid v=\"201\"/><identifier "
      "v=\"Color\"/></outputBridging>"
      "<outputBridging><uid v=\"202\"/><identifier v=\"Mask\"/></outputBridging></outputBridgings>"
      "</compInstance></compImplementation></compNode>" +
      output_bridge("200", "202") + "</compNodes>";
  Package p = read_sbs(package(body, deps), "lib.sbs");
  const Graph& g = p.graphs[0];
  ASSERT_EQ(g.nodes.size(), 3u);
  const Node& n = g.nodes[1];
  ASSERT_TRUE(n.custom_def);
  EXPECT_EQ(n.type, "sbs://made_up_lib.sbs/made_up_graph");
  EXPECT_EQ(n.id, "made_up_graph_1");
  EXPECT_EQ(n.custom_def->kind, NodeKind::Library);
  ASSERT_EQ(n.custom_def->inputs.size(), 2u);
  EXPECT_EQ(n.custom_def->inputs[0].name, "Ain");  // sorted: independent of file order
  ASSERT_EQ(n.custom_def->outputs.size(), 2u);
  EXPECT_EQ(n.custom_def->outputs[0].name, "Color");
  EXPECT_EQ(n.custom_def->outputs[0].type, PortType::Color);
  EXPECT_EQ(n.custom_def->outputs[1].type, PortType::Gray);
  ASSERT_TRUE(n.custom_def->find_param("amount"));
  EXPECT_EQ(n.custom_def->find_param("amount")->type, ValueType::Float);
  EXPECT_EQ(n.params.at("amount").value, Value(0.25f));
  EXPECT_EQ(g.nodes[2].inputs.at("inputNodeOutput"), (Connection{n.id, "Mask"}));
  Package back = read_sbs(write_sbs(p), "back.sbs");
  EXPECT_EQ(back.graphs[0], g);
  EXPECT_EQ(back.dependencies, p.dependencies);
}

TEST(SbsRead, FunctionGraphGradientAndFxMapKept) {
  std::string body =
      "<paraminputs><paraminput><identifier v=\"k\"/><uid v=\"10\"/><type v=\"256\"/>"
      "<defaultValue><constantValueFloat1 v=\"0.3\"/></defaultValue><defaultWidget><name "
      "v=\"slider\"/>"
      "<options><option><name v=\"min\"/><value v=\"0\"/></option><option><name v=\"max\"/><value "
      "v=\"2\"/>"
      "</option></options></defaultWidget></paraminput></paraminputs>"
      "<compNodes><compNode><uid v=\"100\"/><compOutputs><compOutput><uid v=\"101\"/><comptype "
      "v=\"1\"/>"
      "</compOutput></compOutputs><compImplementation><compFilter><filter "
      "v=\"gradient\"/><parameters>"
      "<parameter><name v=\"addressingrepeat\"/><paramValue><dynamicValue><rootnode "
      "v=\"3\"/><paramNodes>"
      "<paramNode><uid v=\"1\"/><function v=\"get_float1\"/><type v=\"256\"/><funcDatas><funcData>"
      "<name v=\"get_float1\"/><constantValue><constantValueString "
      "v=\"k\"/></constantValue></funcData>"
      "</funcDatas></paramNode><paramNode><uid v=\"3\"/><function v=\"mul\"/><type "
      "v=\"256\"/><connections>"
      "<connection><identifier v=\"a\"/><connRef v=\"1\"/></connection><connection><identifier "
      "v=\"b\"/>"
      "<connRef "
      "v=\"1\"/></connection></connections></paramNode></paramNodes></dynamicValue></paramValue>"
      "</parameter></parameters><paramsArrays><paramsArray><name v=\"gradientrgba\"/><uid v=\"5\"/>"
      "<paramsArrayCells><paramsArrayCell><uid v=\"6\"/><parameters><parameter><name "
      "v=\"position\"/>"
      "<paramValue><constantValueFloat1 v=\"0.5\"/></paramValue></parameter><parameter><name "
      "v=\"value\"/>"
      "<paramValue><constantValueFloat4 v=\"1 0 0 1\"/></paramValue></parameter></parameters>"
      "</paramsArrayCell></paramsArrayCells></paramsArray></paramsArrays></compFilter></"
      "compImplementation>"
      "</compNode>"
      "<compNode><uid v=\"400\"/><compOutputs><compOutput><uid v=\"401\"/><comptype "
      "v=\"2\"/></compOutput>"
      "</compOutputs><compImplementation><compFilter><filter "
      "v=\"fxmaps\"/><parameters/><paramsGraphs>"
      "<paramsGraph><uid v=\"50\"/><rootnode v=\"61\"/><paramsGraphDatas><paramsGraphData><uid "
      "v=\"70\"/>"
      "<type v=\"paramset\"/><parameters><parameter><name v=\"patterntype\"/><paramValue>"
      "<constantValueInt32 v=\"3\"/></paramValue></parameter></parameters></paramsGraphData>"
      "<paramsGraphData><uid v=\"71\"/><type v=\"addnode\"/><parameters><parameter><name "
      "v=\"numberadded\"/>"
      "<paramValue><constantValueInt32 "
      "v=\"4\"/></paramValue></parameter></parameters></paramsGraphData>"
      "</paramsGraphDatas><paramsGraphNodes><paramsGraphNode><uid v=\"60\"/><data "
      "v=\"70\"/></paramsGraphNode>"
      "<paramsGraphNode><uid v=\"61\"/><data v=\"71\"/><connections><connection><identifier "
      "v=\"output1\"/>"
      "<connRef "
      "v=\"60\"/></connection></connections></paramsGraphNode></paramsGraphNodes></paramsGraph>"
      "</paramsGraphs></compFilter></compImplementation></compNode></compNodes>";
  Package p = read_sbs(package(body), "fn.sbs");
  const Graph& g = p.graphs[0];
  ASSERT_EQ(g.params.size(), 1u);
  EXPECT_EQ(g.params[0].id, "k");
  EXPECT_EQ(g.params[0].default_value, Value(0.3f));
  EXPECT_EQ(g.params[0].min, 0.0);
  EXPECT_EQ(g.params[0].max, 2.0);
  const Param& dyn = g.nodes[0].params.at("addressingrepeat");
  ASSERT_TRUE(dyn.function);
  ASSERT_EQ(dyn.function->nodes.size(), 2u);
  EXPECT_EQ(dyn.function->root, 1);
  EXPECT_EQ(dyn.function->nodes[1].op, "mul");
  EXPECT_EQ(dyn.function->nodes[1].inputs.at("a"), 0);
  EXPECT_EQ(dyn.function->nodes[0].data.at("get_float1"), Value(std::string("k")));
  const auto* grad = std::get_if<Gradient>(&g.nodes[0].params.at("gradientrgba").value);
  ASSERT_TRUE(grad);
  ASSERT_EQ(grad->size(), 1u);
  EXPECT_EQ((*grad)[0].position, 0.5f);
  EXPECT_EQ((*grad)[0].color, (Float4{1, 0, 0, 1}));
  ASSERT_TRUE(g.nodes[1].fxmap);
  const FxMap& fx = *g.nodes[1].fxmap;
  ASSERT_EQ(fx.nodes.size(), 2u);
  EXPECT_EQ(fx.root, 1);
  EXPECT_EQ(fx.nodes[1].kind, FxNodeKind::Iterate);
  EXPECT_EQ(fx.nodes[1].children, (std::vector<int>{-1, 0}));
  EXPECT_EQ(fx.nodes[0].kind, FxNodeKind::Quadrant);
  EXPECT_EQ(fx.nodes[0].params.at("patterntype"), Value(int32_t(3)));
  Package back = read_sbs(write_sbs(p), "back.sbs");
  EXPECT_EQ(back.graphs[0], g);
}

TEST(SbsErrors, MalformedAndTruncatedXml) {
  auto d = read_error("<package><identifier v=\"x\"/><content>");
  EXPECT_NE(d.message.find("malformed XML at line 1"), std::string::npos) << d.message;
  std::string full = package(std::string(kOutputs) + "<compNodes>" + kUniform + "</compNodes>");
  d = read_error(full.substr(0, full.size() / 2));
  EXPECT_NE(d.message.find("malformed XML"), std::string::npos) << d.message;
  d = read_error("<notapackage/>");
  EXPECT_NE(d.message.find("no <package>"), std::string::npos);
  d = read_error("");
  EXPECT_NE(d.message.find("malformed XML"), std::string::npos);
}

TEST(SbsErrors, DanglingUids) {
  // Connection to a node that does not exist.
  auto d = read_error(package(std::string(kOutputs) + "<compNodes>" + kUniform +
                              output_bridge("999", "101") + "</compNodes>"));
  EXPECT_EQ(d.graph, "g");
  EXPECT_EQ(d.node, "output_1");
  EXPECT_EQ(d.field, "inputNodeOutput");
  EXPECT_NE(d.message.find("missing node uid 999"), std::string::npos) << d.message;
  // Connection to an output uid the source does not have.
  d = read_error(package(std::string(kOutputs) + "<compNodes>" + kUniform +
                         output_bridge("100", "555") + "</compNodes>"));
  EXPECT_NE(d.message.find("missing output uid 555"), std::string::npos) << d.message;
  // Output bridge to a graph output that does not exist.
  d = read_error(package(std::string(kOutputs) + "<compNodes>" + kUniform +
                         output_bridge("100", "101", "77") + "</compNodes>"));
  EXPECT_NE(d.message.find("missing graph output uid 77"), std::string::npos) << d.message;
  EXPECT_EQ(d.field, "output");
  // Instance of a dependency that is not declared.
  d = read_error(
      package("<compNodes><compNode><uid v=\"5\"/><compImplementation><compInstance><path "
              "v=\"pkg:///x?dependency=123\"/></compInstance></compImplementation></compNode></"
              "compNodes>"));
  EXPECT_NE(d.message.find("missing dependency uid 123"), std::string::npos) << d.message;
  // Function graph operand to a missing function node.
  d = read_error(package(
      "<compNodes><compNode><uid v=\"5\"/><compOutputs><compOutput><uid "
      "v=\"6\"/></compOutput></compOutputs>"
      "<compImplementation><compFilter><filter v=\"uniform\"/><parameters><parameter><name "
      "v=\"outputcolor\"/>"
      "<paramValue><dynamicValue><rootnode v=\"1\"/><paramNodes><paramNode><uid v=\"1\"/><function "
      "v=\"add\"/>"
      "<type v=\"256\"/><connections><connection><identifier v=\"a\"/><connRef "
      "v=\"42\"/></connection>"
      "</connections></paramNode></paramNodes></dynamicValue></paramValue></parameter></parameters>"
      "</compFilter></compImplementation></compNode></compNodes>"));
  EXPECT_EQ(d.field, "outputcolor");
  EXPECT_NE(d.message.find("missing node uid 42"), std::string::npos) << d.message;
}

TEST(SbsErrors, BadValuesAndUnknownImplementation) {
  auto d = read_error(package(
      "<compNodes><compNode><uid v=\"5\"/><compImplementation><compFilter><filter "
      "v=\"uniform\"/><parameters>"
      "<parameter><name v=\"outputcolor\"/><paramValue><constantValueFloat4 v=\"1 0 zz "
      "1\"/></paramValue>"
      "</parameter></parameters></compFilter></compImplementation></compNode></compNodes>"));
  EXPECT_EQ(d.field, "outputcolor");
  EXPECT_NE(d.message.find("not a number"), std::string::npos) << d.message;
  d = read_error(package(
      "<compNodes><compNode><uid v=\"5\"/><compImplementation><compTeleport/></compImplementation>"
      "</compNode></compNodes>"));
  EXPECT_NE(d.message.find("unknown implementation <compTeleport>"), std::string::npos)
      << d.message;
}

TEST(SbsErrors, UnknownElementsAreToleratedWithANote) {
  Diagnostics notes;
  SbsReadOptions o;
  o.notes = &notes;
  std::string xml = package(std::string(kOutputs) + "<futureThing v=\"1\"/><compNodes>" + kUniform +
                            "</compNodes>");
  Package p = read_sbs(xml, "future.sbs", o);
  EXPECT_EQ(p.graphs[0].nodes.size(), 1u);
  bool noted = false;
  for (const auto& n : notes) noted |= n.message.find("graph/futureThing") != std::string::npos;
  EXPECT_TRUE(noted);
}

// References to dependencies and resources are transcribed, wherever they lead: the reader
// opens no file but the package, so a path cannot make it read anything.
TEST(SbsErrors, ReferencesAreTranscribedNotFollowed) {
  auto dep = [](const std::string& path) {
    return "<dependency><filename v=\"" + path +
           "\"/><uid v=\"9\"/><type v=\"package\"/></dependency>";
  };
  for (std::string path :
       {"../other.sbs", "a/../../other.sbs", "/etc/passwd", "C:/x.sbs", "..\\x.sbs",
        "file:///etc/x.sbs", "sub/other.sbs", "sbs://pattern_shape.sbs", "?himself"}) {
    SCOPED_TRACE(path);
    Package p = read_sbs(package("", dep(path)), "x.sbs");
    ASSERT_EQ(p.dependencies.size(), 1u);
    EXPECT_EQ(p.dependencies[0].path, path);
  }
  Package p = read_sbs(package("", "",
                               "<resource><identifier v=\"r\"/><type v=\"bitmap\"/>"
                               "<filepath v=\"../../img.png\"/></resource>"),
                       "x.sbs");
  ASSERT_EQ(p.resources.size(), 1u);
  EXPECT_EQ(p.resources[0].path, "../../img.png");
}

TEST(SbsErrors, SizeAndDepthLimitsAndDoctype) {
  SbsReadOptions small;
  small.max_bytes = 100;
  auto d = read_error(package(""), small);
  EXPECT_NE(d.message.find("over the limit of 100"), std::string::npos) << d.message;
  std::string deep = "<package>";
  for (int i = 0; i < 300; ++i) deep += "<a>";
  for (int i = 0; i < 300; ++i) deep += "</a>";
  deep += "</package>";
  d = read_error(deep);
  EXPECT_NE(d.message.find("nesting deeper than 128"), std::string::npos) << d.message;
  // An external entity is never resolved: the DOCTYPE itself is refused.
  d = read_error(
      "<?xml version=\"1.0\"?><!DOCTYPE package [<!ENTITY xxe SYSTEM \"file:///etc/passwd\">]>"
      "<package><identifier v=\"&xxe;\"/></package>");
  EXPECT_NE(d.message.find("DOCTYPE"), std::string::npos) << d.message;
}

TEST(SbsErrors, FileVariantNamesTheFile) {
  fs::path dir = fs::temp_directory_path() / "mm_sbs_file_test";
  fs::create_directories(dir / "pkg");
  {
    std::ofstream(dir / "pkg" / "a.sbs")
        << package("", "<dependency><filename v=\"../lib/b.sbs\"/><uid v=\"9\"/></dependency>");
  }
  EXPECT_NO_THROW(read_sbs_file(dir / "pkg" / "a.sbs"));  // ../lib/b.sbs is not opened
  try {
    read_sbs_file(dir / "missing.sbs");
    ADD_FAILURE() << "no error";
  } catch (const UserError& e) {
    EXPECT_NE(e.diagnostic().to_string().find("missing.sbs"), std::string::npos);
  }
  fs::remove_all(dir);
}
