// Older forms of library graphs (catalog `versions`, docs/catalog_versions.md): hand-made
// packages in each legacy form read onto the current implementation, render the same maps as
// the modern form of the same graph, and are written back in their own form.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/package_open.h"
#include "catalog/catalog.h"
#include "catalog/catalog_versions.h"
#include "compact/compact.h"
#include "core/thread_pool.h"
#include "engine/engine.h"
#include "graph/validate.h"
#include "io/image_io.h"
#include "sbs/sbs_reader.h"
#include "sbs/sbs_writer.h"
#include "support/run_cli.h"

namespace mm {
namespace {
namespace fs = std::filesystem;

std::string param(const std::string& name, const std::string& tag, const std::string& v) {
  return "<parameter><name v=\"" + name + "\"/><paramValue><" + tag + " v=\"" + v +
         "\"/></paramValue></parameter>";
}

// A package of one graph: one library instance (graph `graph` of dependency `dep`, output
// bridged as `out_name`, parameters `params`) feeding a height output.
std::string instance_package(const std::string& dep, const std::string& graph,
                             const std::string& out_name, const std::string& params,
                             const std::string& format = "1.1.0.15151") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?><package><identifier v=\"t\"/>"
         "<formatVersion v=\"" +
         format + "\"/><dependencies><dependency><filename v=\"" + dep +
         "\"/><uid v=\"7\"/><type v=\"package\"/></dependency></dependencies><content><graph>"
         "<identifier v=\"g\"/><uid v=\"1\"/><graphOutputs><graphoutput><identifier "
         "v=\"height\"/><uid v=\"20\"/><usages><usage><components v=\"RGBA\"/><name "
         "v=\"height\"/></usage></usages></graphoutput></graphOutputs><compNodes>"
         "<compNode><uid v=\"100\"/><compOutputs><compOutput><uid v=\"101\"/><comptype "
         "v=\"2\"/></compOutput></compOutputs><compImplementation><compInstance><path "
         "v=\"pkg:///" +
         graph + "?dependency=7\"/><parameters>" + params +
         "</parameters><outputBridgings><outputBridging><uid v=\"101\"/><identifier v=\"" +
         out_name +
         "\"/></outputBridging></outputBridgings></compInstance></compImplementation></compNode>"
         "<compNode><uid v=\"300\"/><connections><connection><identifier "
         "v=\"inputNodeOutput\"/><connRef v=\"100\"/><connRefOutput v=\"101\"/></connection>"
         "</connections><compImplementation><compOutputBridge><output v=\"20\"/>"
         "</compOutputBridge></compImplementation></compNode></compNodes></graph></content>"
         "</package>";
}

ImagePtr render_height(const Graph& g) {
  ThreadPool pool(1);
  EvalOptions eo;
  eo.size_log2 = Int2{6, 6};
  eo.pool = &pool;
  EvalResult r = Engine(Catalog::builtin()).evaluate(g, eo);
  EXPECT_TRUE(r.ok()) << to_string(r.diagnostics);
  return r.image(g, g.outputs().at(0)->id);
}

void expect_same_pixels(const ImagePtr& a, const ImagePtr& b) {
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->size(), b->size());
  for (size_t i = 0; i < a->size(); ++i) ASSERT_EQ(a->data()[i], b->data()[i]) << i;
}

// The legacy Tile Generator (sbs://tile_generator.sbs, 2015): Nb_X, rotations in degrees, the
// fixed rotation as an index, output TileGenerator.
const std::string kLegacyTiles = instance_package(
    "sbs://tile_generator.sbs", "tile_generator", "TileGenerator",
    param("Nb_X", "constantValueInt32", "4") + param("Nb_Y", "constantValueInt32", "3") +
        param("Free_Rotation", "constantValueFloat1", "45") +
        param("Fixed_Rotation", "constantValueInt32", "1") +
        param("Luminance_Variation-Contrast", "constantValueFloat2", "0.25 0.5"));
const std::string kModernTiles = instance_package(
    "sbs://pattern_tile_generator.sbs", "tile_generator", "output",
    param("x_amount", "constantValueInt32", "4") + param("y_amount", "constantValueInt32", "3") +
        param("rotation", "constantValueFloat1", "0.125") +
        param("pattern_rotation", "constantValueInt32", "1"),
    "1.1.0.202401");

TEST(SbsVersions, LegacyTileGeneratorReadsOntoTheCurrentEntry) {
  Package legacy = read_sbs(kLegacyTiles, "legacy.sbs");
  Package modern = read_sbs(kModernTiles, "modern.sbs");
  const Node& l = legacy.graphs[0].nodes[0];
  const Node& m = modern.graphs[0].nodes[0];
  EXPECT_EQ(l.type, "tile_generator");
  EXPECT_EQ(l.version, "legacy_package");
  EXPECT_EQ(m.type, "tile_generator");
  EXPECT_EQ(m.version, "");
  // Current names and units: 45 degrees is 0.125 turn, index 1 is deg90.
  EXPECT_EQ(std::get<int32_t>(l.params.at("x_amount").value), 4);
  EXPECT_FLOAT_EQ(std::get<float>(l.params.at("rotation").value), 0.125f);
  const ParamDef* pr = Catalog::builtin().find("tile_generator")->find_param("pattern_rotation");
  EXPECT_EQ(*pr->enum_label(std::get<int32_t>(l.params.at("pattern_rotation").value)), "deg90");
  // The legacy contrast has no equivalent: kept as read, accepted by validation.
  EXPECT_EQ(std::get<Float2>(l.params.at("Luminance_Variation-Contrast").value),
            (Float2{0.25f, 0.5f}));
  EXPECT_FALSE(has_errors(validate(legacy.graphs[0], Catalog::builtin())));
  // The same maps as the modern form of the graph.
  expect_same_pixels(render_height(legacy.graphs[0]), render_height(modern.graphs[0]));
}

TEST(SbsVersions, WriterGivesBackTheFilesOwnFormAndTheRoundTripIsIdentity) {
  Package legacy = read_sbs(kLegacyTiles, "legacy.sbs");
  const std::string xml = write_sbs(legacy);
  EXPECT_NE(xml.find("sbs://tile_generator.sbs"), std::string::npos);
  EXPECT_EQ(xml.find("pattern_tile_generator"), std::string::npos);
  EXPECT_NE(xml.find("<name v=\"Nb_X\" />"), std::string::npos);
  EXPECT_NE(xml.find("<name v=\"Free_Rotation\" />"), std::string::npos);
  EXPECT_NE(xml.find("<constantValueFloat1 v=\"45\" />"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<identifier v=\"TileGenerator\" />"), std::string::npos);
  EXPECT_EQ(xml.find("x_amount"), std::string::npos);
  Package back = read_sbs(xml, "back.sbs");
  EXPECT_EQ(back.graphs, legacy.graphs);
  // CompactSBS keeps the form; the .sbs written from it is the same.
  const std::string yaml = write_compact_package(legacy);
  EXPECT_NE(yaml.find("version: legacy_package"), std::string::npos) << yaml;
  Package from_yaml = read_compact_package(yaml, Catalog::builtin(), "t.yaml");
  EXPECT_EQ(from_yaml.graphs[0].nodes[0], legacy.graphs[0].nodes[0]);
  EXPECT_EQ(read_sbs(write_sbs(from_yaml), "y.sbs").graphs[0].nodes[0].version, "legacy_package");
}

// A dynamic parameter in the file's units: a function of an exposed float, in degrees.
std::string dynamic_param(const std::string& name, const std::string& get_op, int type,
                          const std::string& variable) {
  return "<parameter><name v=\"" + name +
         "\"/><paramValue><dynamicValue><rootnode v=\"5\"/><paramNodes><paramNode><uid "
         "v=\"5\"/><function v=\"" +
         get_op + "\"/><type v=\"" + std::to_string(type) + "\"/><funcDatas><funcData><name v=\"" +
         get_op + "\"/><constantValue><constantValueString v=\"" + variable +
         "\"/></constantValue></funcData></funcDatas></paramNode></paramNodes></dynamicValue>"
         "</paramValue></parameter>";
}

TEST(SbsVersions, FunctionsInTheFilesUnitsAreWrappedAndUnwrapped) {
  // Free_Rotation (degrees) and Fixed_Rotation (an index) computed by functions.
  const std::string xml =
      instance_package("sbs://tile_generator.sbs", "tile_generator", "TileGenerator",
                       dynamic_param("Free_Rotation", "get_float1", 256, "deg") +
                           dynamic_param("Fixed_Rotation", "get_integer1", 16, "quarter"));
  Package p = read_sbs(xml, "f.sbs");
  const Node& n = p.graphs[0].nodes[0];
  ASSERT_EQ(n.version, "legacy_package");
  // rotation = deg * (1/360): the function gained a multiplication by the scale.
  const FunctionGraph& rot = *n.params.at("rotation").function;
  EXPECT_EQ(rot.nodes[rot.root].op, "mul");
  const FunctionGraph& quarter = *n.params.at("pattern_rotation").function;
  EXPECT_EQ(quarter.nodes[quarter.root].op, "ifelse");
  // Written back: the file's own one-node functions, and the IR again after reading.
  const std::string back = write_sbs(p);
  Package again = read_sbs(back, "b.sbs");
  EXPECT_EQ(again.graphs, p.graphs);
  EXPECT_EQ(back.find("<function v=\"mul\" />"), std::string::npos) << back;
  EXPECT_EQ(back.find("<function v=\"ifelse\" />"), std::string::npos);
  // Evaluated: the wrapped function gives the current units (90 degrees = a quarter turn).
  Graph g = p.graphs[0];
  g.params.push_back(GraphParam{"deg", ValueType::Float, 90.f});
  g.params.push_back(GraphParam{"quarter", ValueType::Int, int32_t{2}});
  Graph m = g;
  Node& mn = m.nodes[0];
  mn.version.clear();
  mn.params.erase("rotation");
  mn.params.erase("pattern_rotation");
  mn.params["rotation"].value = 0.25f;
  mn.params["pattern_rotation"].value = int32_t{2};
  expect_same_pixels(render_height(g), render_height(m));
}

TEST(SbsVersions, ANodeEditedOutOfItsFormIsWrittenInTheCurrentForm) {
  Package legacy = read_sbs(kLegacyTiles, "legacy.sbs");
  Node& n = legacy.graphs[0].nodes[0];
  // A function of its own on a rotation stored in degrees there (not a wrapper the reader
  // made) cannot be written in that form.
  FunctionGraph f;
  FnNode c;
  c.op = "const_float1";
  c.type = ValueType::Float;
  c.data["const_float1"] = 0.25f;
  f.nodes.push_back(c);
  f.root = 0;
  n.params["rotation"].function = std::make_shared<const FunctionGraph>(f);
  Diagnostics notes;
  SbsWriteOptions o;
  o.notes = &notes;
  const std::string xml = write_sbs(legacy, o);
  EXPECT_NE(xml.find("sbs://pattern_tile_generator.sbs"), std::string::npos);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].message.find("written in the current form of tile_generator"),
            std::string::npos)
      << notes[0].message;
  EXPECT_EQ(notes[0].node, n.id);
}

TEST(SbsVersions, OldPackageNameAndOutputOfANoise) {
  // Clouds 1 before the noise_ packages: sbs://clouds_1.sbs, output Clouds, Disorder.
  const std::string old_xml = instance_package("sbs://clouds_1.sbs", "clouds_1", "Clouds",
                                               param("Disorder", "constantValueFloat1", "0.3"));
  const std::string new_xml =
      instance_package("sbs://noise_clouds_1.sbs", "clouds_1", "output",
                       param("disorder", "constantValueFloat1", "0.3"), "1.1.0.202401");
  Package a = read_sbs(old_xml, "a.sbs"), b = read_sbs(new_xml, "b.sbs");
  EXPECT_EQ(a.graphs[0].nodes[0].type, "clouds_1");
  EXPECT_EQ(a.graphs[0].nodes[0].version, "legacy_package");
  EXPECT_EQ(b.graphs[0].nodes[0].version, "");
  expect_same_pixels(render_height(a.graphs[0]), render_height(b.graphs[0]));
  EXPECT_EQ(read_sbs(write_sbs(a), "a2.sbs").graphs, a.graphs);
}

TEST(SbsVersions, AnInterfaceThatFitsNoFormIsReportedWithTheNamesThatDiffer) {
  const std::string xml = instance_package(
      "sbs://tile_generator.sbs", "tile_generator", "TileGenerator",
      param("Nb_X", "constantValueInt32", "4") + param("Frobnication", "constantValueFloat1", "1"));
  Diagnostics notes;
  SbsReadOptions ro;
  ro.notes = &notes;
  Package p = read_sbs(xml, "x.sbs", ro);
  const Node& n = p.graphs[0].nodes[0];
  ASSERT_TRUE(n.custom_def);
  EXPECT_NE(n.custom_def->unavailable.find("fits no form of catalog type tile_generator (form "
                                           "legacy_package) (parameter Frobnication differ)"),
            std::string::npos)
      << n.custom_def->unavailable;
  bool noted = false;
  for (const auto& d : notes) noted |= d.message.find("fits no form") != std::string::npos;
  EXPECT_TRUE(noted);
  // An enum value the form does not map fits no form either.
  Package q =
      read_sbs(instance_package("sbs://tile_generator.sbs", "tile_generator", "TileGenerator",
                                param("Fixed_Rotation", "constantValueInt32", "7")),
               "y.sbs");
  EXPECT_TRUE(q.graphs[0].nodes[0].custom_def);
  // Executing it says why.
  ThreadPool pool(1);
  EvalOptions eo;
  eo.size_log2 = Int2{4, 4};
  eo.pool = &pool;
  EvalResult r = Engine(Catalog::builtin()).evaluate(p.graphs[0], eo);
  EXPECT_NE(to_string(r.diagnostics).find("cannot be executed: its interface fits no form"),
            std::string::npos)
      << to_string(r.diagnostics);
}

TEST(SbsVersions, ValueConversionsAreExactInverses) {
  const Catalog& cat = Catalog::builtin();
  const NodeDef* tg = cat.find("tile_generator");
  const NodeVersion* v = tg->find_version("legacy_package");
  ASSERT_NE(v, nullptr);
  const ParamMapping* rot = v->from_file("Free_Rotation");
  ASSERT_NE(rot, nullptr);
  const ParamDef* cur = tg->find_param("rotation");
  for (float deg : {0.f, 1.f, 45.f, 90.f, 123.456f, 359.9f, 360.f}) {
    auto c = value_from_file(*rot, *cur, Value{deg});
    ASSERT_TRUE(c);
    auto back = value_to_file(*rot, *cur, *c);
    ASSERT_TRUE(back);
    EXPECT_EQ(*value_from_file(*rot, *cur, *back), *c) << deg;
  }
  // Every current value of a scaled parameter has a file value that reads back exactly.
  for (float t : {0.1f, 0.3f, 0.7f, 0.33333334f}) {
    auto back = value_to_file(*rot, *cur, Value{t});
    ASSERT_TRUE(back) << t;
    EXPECT_EQ(*value_from_file(*rot, *cur, *back), Value{t});
  }
  const ParamMapping* fixed = v->from_file("Fixed_Rotation");
  const ParamDef* pr = tg->find_param("pattern_rotation");
  EXPECT_EQ(*value_to_file(*fixed, *pr, *value_from_file(*fixed, *pr, Value{int32_t{3}})),
            Value{int32_t{3}});
  EXPECT_FALSE(value_from_file(*fixed, *pr, Value{int32_t{9}}));
}

TEST(SbsVersions, CatalogChecksEveryVersionRule) {
  auto load_error = [](const std::string& versions) {
    const std::string entry =
        "name: t\nkind: library\npackage: sbs://pattern_t.sbs\ngraph: t\ndoc: A test node.\n"
        "outputs:\n  - {name: output, type: gray}\nparams:\n  - {name: amount, type: float}\n"
        "  - {name: mode, type: enum, enum: [a, b]}\nversions:\n" +
        versions;
    try {
      Catalog::from_yaml({{"t.yaml", entry}});
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(load_error("  - {id: v1, package: sbs://t.sbs}\n").find("names its source"),
            std::string::npos);
  EXPECT_NE(load_error("  - {id: v1, package: sbs://t.sbs, source: x, params: {Amt: nothing}}\n")
                .find("'nothing' is not a parameter of t"),
            std::string::npos);
  EXPECT_NE(load_error("  - {id: v1, package: sbs://t.sbs, source: x, params: {M: {to: mode, "
                       "enum: {0: c}}}}\n")
                .find("'c' is not a label of 'mode'"),
            std::string::npos);
  EXPECT_NE(load_error("  - {id: v1, package: sbs://t.sbs, source: x, params: {A: amount, B: "
                       "amount}}\n")
                .find("'amount' is reached by two names"),
            std::string::npos);
  EXPECT_NE(load_error("  - {id: v1, package: sbs://t.sbs, source: x, outputs: {O: nope}}\n")
                .find("'nope' is not an output of t"),
            std::string::npos);
  EXPECT_NE(load_error("  - {id: v1, package: sbs://t.sbs, source: x, params: {S: {to: amount, "
                       "scale: 0}}}\n")
                .find("scale must not be 0"),
            std::string::npos);
  EXPECT_NE(load_error("  - {id: v1, package: sbs://pattern_t.sbs, source: x}\n")
                .find("must change some name"),
            std::string::npos);
  EXPECT_NE(load_error("  - {id: v1, package: t.sbs, source: x}\n").find("an sbs:// path"),
            std::string::npos);
  EXPECT_EQ(load_error("  - {id: v1, package: sbs://t.sbs, source: x, params: {A: amount}}\n"),
            "no error");
  // Every version of the built-in catalog loads (its rules hold) and names a source.
  int versions = 0;
  for (const auto& n : Catalog::builtin().nodes())
    for (const auto& v : n->versions) {
      ++versions;
      EXPECT_FALSE(v.source.empty()) << n->name << "/" << v.id;
    }
  EXPECT_GT(versions, 100);
}

// Dependencies and bitmaps as Designer finds them, through the library service that opens
// packages: a compiled .sbsar with its .sbs beside it, and a bitmap saved on another machine.
TEST(SbsVersions, SbsarDependencyAndForeignBitmapRenderLikeTheirModernForms) {
  test::TempDir dir("mm_versions");
  // A sub-graph package: one uniform grey of 0.25 as output "out".
  const std::string sub =
      "<?xml version=\"1.0\"?><package><identifier v=\"sub\"/><formatVersion "
      "v=\"1.1.0.202401\"/><dependencies/><content><graph><identifier v=\"Sub\"/><uid v=\"1\"/>"
      "<graphOutputs><graphoutput><identifier v=\"out\"/><uid v=\"20\"/></graphoutput>"
      "</graphOutputs><compNodes><compNode><uid v=\"100\"/><compOutputs><compOutput><uid "
      "v=\"101\"/><comptype v=\"2\"/></compOutput></compOutputs><compImplementation><compFilter>"
      "<filter v=\"uniform\"/><parameters>" +
      param("outputcolor", "constantValueFloat4", "0.25 0.25 0.25 1") +
      param("colorswitch", "constantValueBool", "0") +
      "</parameters></compFilter></compImplementation></compNode><compNode><uid v=\"300\"/>"
      "<connections><connection><identifier v=\"inputNodeOutput\"/><connRef v=\"100\"/>"
      "<connRefOutput v=\"101\"/></connection></connections><compImplementation>"
      "<compOutputBridge><output v=\"20\"/></compOutputBridge></compImplementation></compNode>"
      "</compNodes></graph></content></package>";
  fs::create_directories(dir / "lib");
  std::ofstream(dir / "lib/Sub.sbs") << sub;
  auto parent = [&](const std::string& dep) {
    return "<?xml version=\"1.0\"?><package><identifier v=\"p\"/><formatVersion "
           "v=\"1.1.0.202401\"/><dependencies><dependency><filename v=\"" +
           dep +
           "\"/><uid v=\"5\"/></dependency></dependencies><content><graph><identifier "
           "v=\"P\"/><uid v=\"1\"/><graphOutputs><graphoutput><identifier v=\"height\"/><uid "
           "v=\"20\"/></graphoutput></graphOutputs><compNodes><compNode><uid v=\"100\"/>"
           "<compOutputs><compOutput><uid v=\"101\"/><comptype v=\"2\"/></compOutput>"
           "</compOutputs><compImplementation><compInstance><path "
           "v=\"pkg:///Sub?dependency=5\"/><outputBridgings><outputBridging><uid v=\"101\"/>"
           "<identifier v=\"out\"/></outputBridging></outputBridgings></compInstance>"
           "</compImplementation></compNode><compNode><uid v=\"300\"/><connections>"
           "<connection><identifier v=\"inputNodeOutput\"/><connRef v=\"100\"/><connRefOutput "
           "v=\"101\"/></connection></connections><compImplementation><compOutputBridge>"
           "<output v=\"20\"/></compOutputBridge></compImplementation></compNode></compNodes>"
           "</graph></content></package>";
  };
  std::ofstream(dir / "modern.sbs") << parent("lib/Sub.sbs");
  std::ofstream(dir / "compiled.sbs") << parent("lib/Sub.sbsar");
  auto render = [&](const fs::path& file) {
    app::OpenedPackage pkg = app::open_package(file);
    app::RunnableGraph rg = app::runnable_graph(pkg, 0);
    EXPECT_TRUE(rg.diagnostics.empty()) << to_string(rg.diagnostics);
    ThreadPool pool(1);
    EvalOptions eo;
    eo.size_log2 = Int2{4, 4};
    eo.pool = &pool;
    app::bind_sources(eo, pkg, rg);
    EvalResult r = Engine(Catalog::builtin()).evaluate(rg.graph, eo);
    EXPECT_TRUE(r.ok()) << to_string(r.diagnostics);
    return r.image(rg.graph, rg.graph.outputs().at(0)->id);
  };
  ImagePtr modern = render(dir / "modern.sbs");
  EXPECT_NEAR(modern->data()[0], 0.25f, 1e-6f);
  expect_same_pixels(render(dir / "compiled.sbs"), modern);

  // A bitmap resource saved as C:/Users/... on another machine: found by its file name.
  Image tex(4, 4, 1, 0.6f);
  write_image(dir / "tex/wood.png", tex);
  auto with_bitmap = [&](const std::string& path) {
    return "<?xml version=\"1.0\"?><package><identifier v=\"b\"/><formatVersion "
           "v=\"1.1.0.202401\"/><dependencies/><content><graph><identifier v=\"B\"/><uid "
           "v=\"1\"/><graphOutputs><graphoutput><identifier v=\"height\"/><uid v=\"20\"/>"
           "</graphoutput></graphOutputs><compNodes><compNode><uid v=\"100\"/><compOutputs>"
           "<compOutput><uid v=\"101\"/><comptype v=\"2\"/></compOutput></compOutputs>"
           "<compImplementation><compFilter><filter v=\"bitmap\"/><parameters>" +
           param("bitmapresourcepath", "constantValueString", "pkg:///wood?dependency=1") +
           param("colorswitch", "constantValueBool", "0") +
           "</parameters></compFilter></compImplementation></compNode><compNode><uid "
           "v=\"300\"/><connections><connection><identifier v=\"inputNodeOutput\"/><connRef "
           "v=\"100\"/><connRefOutput v=\"101\"/></connection></connections>"
           "<compImplementation><compOutputBridge><output v=\"20\"/></compOutputBridge>"
           "</compImplementation></compNode></compNodes></graph><resource><identifier "
           "v=\"wood\"/><uid v=\"9\"/><type v=\"bitmap\"/><filepath v=\"" +
           path + "\"/></resource></content></package>";
  };
  std::ofstream(dir / "relative.sbs") << with_bitmap("tex/wood.png");
  std::ofstream(dir / "foreign.sbs") << with_bitmap("C:/Users/artist/Projects/tex/wood.png");
  ImagePtr rel = render(dir / "relative.sbs");
  EXPECT_NEAR(rel->data()[5], 0.6f, 1.f / 255.f);
  expect_same_pixels(render(dir / "foreign.sbs"), rel);
}

}  // namespace
}  // namespace mm
